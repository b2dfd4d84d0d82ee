"""Wheels: rolling radius, rotating inertia and Magic-Formula tyre friction.

One wheel model serves every simulation: the drop test's spin-up
(:class:`SpinUp`, a wheel with its touchdown ground speed) and the planar
landing's gear legs (:class:`Wheel`).
"""

from __future__ import annotations

from dataclasses import dataclass

from lgmodels.laws.tyre import magic_formula_friction, slip_ratio
from lgmodels.validation import require_in_range, require_positive

__all__ = ["Wheel", "SpinUp"]


@dataclass(frozen=True)
class Wheel:
    """The wheels of one gear: rolling radius, rotating inertia, friction curve.

    Friction follows the simplified Magic Formula ``μ = D sin(C atan(B κ))``
    of the slip ratio ``κ = (V - ω R)/V`` (Pacejka, *Tire and Vehicle
    Dynamics*, ch. 4; papers 003 and 004 use the MF-Tyre).

    Parameters
    ----------
    radius : float [m]          rolling radius ``R``
    inertia : float [kg m^2]    rotating inertia of all wheels of the gear
    mu_peak : float [-]         ``D``, peak friction coefficient
    shape : float [-]           ``C``, shape factor
    stiffness : float [-]       ``B``, stiffness factor
    """

    radius: float
    inertia: float
    mu_peak: float = 0.8
    shape: float = 1.9
    stiffness: float = 10.0

    def __post_init__(self):
        require_positive("radius", self.radius, "m")
        require_positive("inertia", self.inertia, "kg m^2")
        require_in_range("mu_peak", self.mu_peak, "-", 0.0, 2.0, low_open=True)
        require_positive("shape", self.shape, "-")
        require_positive("stiffness", self.stiffness, "-")

    def slip(self, ground_speed, omega):
        """Slip ratio [-] at a wheel-centre ground speed and a wheel speed.

        ground_speed : float or array [m/s]; omega : float or array [rad/s]
        """
        return slip_ratio(ground_speed, omega, self.radius)

    def friction(self, slip):
        """Friction coefficient [-] at a slip ratio.

        slip : float or array [-]
        """
        return magic_formula_friction(slip, self.mu_peak, self.shape, self.stiffness)


@dataclass(frozen=True, kw_only=True)
class SpinUp(Wheel):
    """Wheel spin-up at touchdown: a :class:`Wheel` meeting the ground at ``forward_speed``.

    Parameters
    ----------
    radius : float [m]; inertia : float [kg m^2]; mu_peak, shape, stiffness : float [-]
        as :class:`Wheel`
    forward_speed : float [m/s]  ground speed at touchdown
    """

    forward_speed: float

    def __post_init__(self):
        super().__post_init__()
        require_positive("forward_speed", self.forward_speed, "m/s")

    def mu(self, omega):
        """Friction coefficient [-] at a wheel speed.

        omega : float or array [rad/s]
        """
        return self.friction(self.slip(self.forward_speed, omega))
