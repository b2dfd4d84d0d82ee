"""Skid-soil contact of a skid gear: a penalty normal force and Coulomb friction."""

from __future__ import annotations

from dataclasses import dataclass

from lgmodels.laws.soil import skid_friction_force, soil_normal_force
from lgmodels.validation import require_non_negative, require_positive

__all__ = ["SoilContact"]


@dataclass(frozen=True)
class SoilContact:
    """The soil under the skids (paper 001, sec. 3: about 2 mm penetration, towing friction 0.40).

    Parameters
    ----------
    stiffness : float [N/m]; damping : float [N s/m]
    mu_static : float [-]; mu_dynamic : float [-]
    slip_speed : float [m/s]  sliding speed below which the static coefficient applies
    """

    stiffness: float
    damping: float
    mu_static: float
    mu_dynamic: float
    slip_speed: float = 0.01

    def __post_init__(self):
        require_positive("soil_stiffness", self.stiffness, "N/m")
        require_non_negative("soil_damping", self.damping, "N s/m")
        for name in ("mu_static", "mu_dynamic"):
            v = getattr(self, name)
            if not (0.0 <= v <= 2.0):
                raise ValueError(f"{name} = {v!r} [-] must be in [0, 2]")
        if self.mu_dynamic > self.mu_static:
            raise ValueError(f"mu_dynamic = {self.mu_dynamic!r} [-] exceeds mu_static = "
                             f"{self.mu_static!r} [-]")
        require_positive("slip_speed", self.slip_speed, "m/s")

    def normal(self, penetration, penetration_rate):
        """Normal force [N] at ``penetration`` [m] and its rate [m/s] (zero out of contact)."""
        return soil_normal_force(penetration, penetration_rate, self.stiffness, self.damping)

    def friction(self, sliding_speed, normal_force, mass, dt):
        """Friction force [N] on a skid of ``mass`` [kg] sliding at [m/s] for one step ``dt`` [s]."""
        return skid_friction_force(sliding_speed, normal_force, self.mu_static, self.mu_dynamic,
                                   self.slip_speed, mass, dt)

    def stored_energy(self, penetration):
        """Elastic energy ``½ k p²`` [J] in the soil spring (zero out of contact)."""
        p = penetration * (penetration > 0.0)
        return 0.5 * self.stiffness * p * p
