"""Tyre vertical-force laws (contact only in compression)."""

from __future__ import annotations

from lgmodels.laws import _xp as xp

__all__ = ["power_law_tyre_force", "power_law_tyre_energy", "power_law_tyre_energy_at",
           "magic_formula_friction", "slip_ratio"]


def power_law_tyre_force(deflection, rated_load, rated_deflection, exponent):
    """Tyre force ``F = F_r (δ/δ_r)^m`` for ``δ > 0``, zero in the air.

    ``m = 1`` is the linear tyre; ``m > 1`` the stiffening of a real
    aircraft tyre's load-deflection curve (Currey, *Aircraft Landing Gear
    Design*, ch. 6).

    Parameters
    ----------
    deflection : float or array [m]; rated_load : [N]; rated_deflection : [m]
    exponent : [-]

    Returns
    -------
    float or array [N]
    """
    d = xp.maximum(deflection, 0.0)
    return rated_load * (d / rated_deflection) ** exponent


def power_law_tyre_energy(deflection, rated_load, rated_deflection, exponent):
    """Elastic energy ``∫F dδ = F δ / (m + 1)`` of :func:`power_law_tyre_force` [J].

    Parameters
    ----------
    deflection : float or array [m]; rated_load : [N]; rated_deflection : [m]
    exponent : [-]
    """
    d = xp.maximum(deflection, 0.0)
    return power_law_tyre_energy_at(power_law_tyre_force(d, rated_load, rated_deflection,
                                                         exponent), d, exponent)


def power_law_tyre_energy_at(force, deflection, exponent):
    """:func:`power_law_tyre_energy` from the force already known at ``deflection``.

    ``F max(δ, 0) / (m + 1)`` [J].

    Parameters
    ----------
    force : float or array [N]; deflection : float or array [m]; exponent : [-] ``m``
    """
    return force * xp.maximum(deflection, 0.0) / (exponent + 1.0)


def magic_formula_friction(slip, mu_peak, shape, stiffness):
    """Longitudinal friction coefficient ``μ = D sin(C atan(B κ))`` of the slip ratio ``κ``.

    Simplified Magic Formula (Pacejka, *Tire and Vehicle Dynamics*, ch. 4),
    the steady-state MF-Tyre that papers 003 and 004 use.

    Parameters
    ----------
    slip : float or array [-]  ``κ = (V - ω R)/V``
    mu_peak : [-] ``D``; shape : [-] ``C``; stiffness : [-] ``B``

    Returns
    -------
    float or array [-]
    """
    return mu_peak * xp.sin(shape * xp.arctan(stiffness * slip))


def slip_ratio(ground_speed, wheel_speed, radius, min_speed=1e-3):
    """Longitudinal slip ratio ``κ = (V - ω R) / max(|V|, V_min)``.

    Pacejka, *Tire and Vehicle Dynamics*, ch. 2 (the practical slip with the
    speed floored so the ratio stays finite near standstill).

    Parameters
    ----------
    ground_speed : float or array [m/s]  ``V``, speed of the wheel centre over the ground
    wheel_speed : float or array [rad/s] ``ω``
    radius : float [m]                   rolling radius ``R``
    min_speed : float [m/s]              ``V_min``, floor of the denominator

    Returns
    -------
    float or array [-]
    """
    return (ground_speed - wheel_speed * radius) / xp.maximum(abs(ground_speed), min_speed)
