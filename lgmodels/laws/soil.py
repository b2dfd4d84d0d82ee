"""Skid-soil contact and the skid gear's viscous dampers (paper 001).

Paper 001 characterises the skid-soil contact by "a maximum penetration of
2 mm into soil" and a towing friction of about 0.40 (sec. 3, skid-soil
contact), and the dampers "by their Force vs. velocity curve" (sec. 3): here a
penalty spring-damper normal force, Coulomb friction with a static and a
dynamic coefficient, and a linear damper. Vectorised: floats or arrays of one
shape (one entry per skid or damper); floats take the ``math`` path
(:mod:`lgmodels.laws._xp`), which a fixed-step loop over two skids needs.
"""

from __future__ import annotations

from lgmodels.laws import _xp as xp

__all__ = ["soil_normal_force", "skid_friction_force", "viscous_damper_force"]


def soil_normal_force(penetration, penetration_rate, stiffness, damping):
    """Penalty normal force of a skid on the soil, ``N = max(k p + c ṗ, 0)`` while ``p > 0``.

    A spring-damper acting only while the skid penetrates (paper 001, sec. 3:
    contact pressure growing with the penetration volume, about 2 mm at the
    peak reaction); the damping part never pulls, so the soil cannot hold the
    skid down.

    Parameters
    ----------
    penetration : float or array [m]   depth below the soil surface (positive: in contact)
    penetration_rate : float or array [m/s]  ``ṗ`` (positive: sinking)
    stiffness : float [N/m]; damping : float [N s/m]

    Returns
    -------
    float or array [N]  zero out of contact
    """
    force = xp.maximum(stiffness * penetration + damping * penetration_rate, 0.0)
    return xp.where(penetration > 0.0, force, 0.0)


def skid_friction_force(sliding_speed, normal_force, mu_static, mu_dynamic, slip_speed, mass,
                        dt):
    """Coulomb friction on a skid for one explicit step, opposing ``sliding_speed``.

    ``F = -sign(v) min(μ N, m |v| / Δt)`` with ``μ = μs`` below ``slip_speed``
    and ``μd`` above (paper 001, sec. 3 and Table 2: the friction coefficient
    of the skids on the soil). The cap ``m |v| / Δt`` lets an explicit step
    stop the skid but not reverse it (at most its momentum per step).

    Parameters
    ----------
    sliding_speed : float or array [m/s]; normal_force : float or array [N]
    mu_static, mu_dynamic : float [-]; slip_speed : float [m/s]
    mass : float or array [kg] skid mass; dt : float [s] time step

    Returns
    -------
    float or array [N]
    """
    mu = xp.where(abs(sliding_speed) < slip_speed, mu_static, mu_dynamic)
    level = xp.minimum(mu * normal_force, mass * abs(sliding_speed) / dt)
    # at zero speed the level is zero: the sign of zero does not matter
    return xp.where(sliding_speed < 0.0, level, -level)


def viscous_damper_force(rate, damping):
    """Linear damper force ``F = c v`` [N] (positive: the damper extends, ``rate > 0``).

    Paper 001 (sec. 3) characterises its two rear-tube dampers by a force-
    velocity curve that it does not tabulate; a line through the origin is the
    assumption.

    Parameters
    ----------
    rate : float or array [m/s] extension rate; damping : float or array [N s/m]
    """
    return damping * rate
