"""Tyres: vertical force from deflection, contact only in compression."""

from __future__ import annotations

from dataclasses import dataclass

from lgmodels.laws.tyre import (power_law_tyre_energy, power_law_tyre_energy_at,
                                power_law_tyre_force)
from lgmodels.validation import require_in_range, require_positive

__all__ = ["Tyre", "tyre_force_scalar", "tyre_energy_scalar", "tyre_energy_at"]


def tyre_force_scalar(deflection, count, rated_load, rated_deflection, exponent):
    """Force [N] of ``count`` tyres at ``deflection``.

    :meth:`Tyre.force` as plain float code that the Python and the compiled
    right-hand sides share; the arguments after ``deflection`` are
    :meth:`Tyre.kernel_params`.

    Parameters
    ----------
    deflection : float [m]; count : float [-] number of tyres
    rated_load : float [N] of one tyre; rated_deflection : float [m]; exponent : float [-]
    """
    return count * power_law_tyre_force(deflection, rated_load, rated_deflection, exponent)


def tyre_energy_scalar(deflection, count, rated_load, rated_deflection, exponent):
    """Elastic energy [J] of :func:`tyre_force_scalar`.

    Parameters
    ----------
    deflection : float [m]; count : float [-] number of tyres
    rated_load : float [N] of one tyre; rated_deflection : float [m]; exponent : float [-]
    """
    return count * power_law_tyre_energy(deflection, rated_load, rated_deflection, exponent)


def tyre_energy_at(force, deflection, exponent):
    """:func:`tyre_energy_scalar` from the force of :func:`tyre_force_scalar`.

    The same law without a second power.

    Parameters
    ----------
    force : float or array [N] total force of the tyres at ``deflection``
    deflection : float or array [m]; exponent : float [-]
    """
    return power_law_tyre_energy_at(force, deflection, exponent)


@dataclass(frozen=True)
class Tyre:
    """A set of ``count`` identical tyres acting in parallel.

    ``F = count F_r (δ/δ_r)^m`` for ``δ > 0``: linear for ``m = 1``, a
    stiffening curve for ``m > 1``.

    Parameters
    ----------
    rated_load : float [N]         load of one tyre at ``rated_deflection``
    rated_deflection : float [m]   deflection at the rated load
    exponent : float [-]           curve exponent ``m`` (1 = linear)
    count : int [-]                number of tyres sharing the deflection
    max_deflection : float [m]     deflection at which the tyre bottoms on its rim
                                   (reported as an event; the curve continues)
    """

    rated_load: float
    rated_deflection: float
    exponent: float = 1.0
    count: int = 1
    max_deflection: float | None = None

    def __post_init__(self):
        require_positive("rated_load", self.rated_load, "N")
        require_positive("rated_deflection", self.rated_deflection, "m")
        require_in_range("exponent", self.exponent, "-", 0.5, 3.0)
        if int(self.count) != self.count or self.count < 1:
            raise ValueError(f"count = {self.count!r} [-] must be a whole number >= 1")
        if self.max_deflection is not None:
            require_positive("max_deflection", self.max_deflection, "m")

    @classmethod
    def linear(cls, stiffness: float, count: int = 1, **kw) -> "Tyre":
        """Linear tyre of ``stiffness`` each.

        Parameters
        ----------
        stiffness : float [N/m] of one tyre; count : int [-] number of tyres
        **kw  further :class:`Tyre` fields (``max_deflection``)
        """
        require_positive("stiffness", stiffness, "N/m")
        return cls(rated_load=stiffness, rated_deflection=1.0, exponent=1.0, count=count, **kw)

    def force(self, deflection):
        """Total vertical force [N] (zero in the air).

        deflection : float or array [m]
        """
        return self.count * power_law_tyre_force(deflection, self.rated_load,
                                                 self.rated_deflection, self.exponent)

    def energy(self, deflection):
        """Elastic energy [J] stored at ``deflection``.

        deflection : float or array [m]
        """
        return self.count * power_law_tyre_energy(deflection, self.rated_load,
                                                  self.rated_deflection, self.exponent)

    def scalar_force(self):
        """A float-only ``deflection [m] -> force [N]`` for an integrator (same law)."""
        count, load, ref, m = self.kernel_params()
        return lambda deflection: tyre_force_scalar(deflection, count, load, ref, m)

    def kernel_params(self) -> tuple:
        """``(count [-], rated_load [N], rated_deflection [m], exponent [-])`` as floats."""
        return (float(self.count), float(self.rated_load), float(self.rated_deflection),
                float(self.exponent))
