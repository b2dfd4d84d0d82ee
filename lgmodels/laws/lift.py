"""Aerodynamic lift on a landing aircraft as a fraction of its weight."""

from __future__ import annotations

from lgmodels.laws import _xp as xp

__all__ = ["dumped_lift_fraction", "decelerating_lift_factor", "angle_of_attack", "linear_lift"]


def dumped_lift_fraction(t, ratio, dump_ratio, dump_delay, dump_time):
    """Lift ratio ``L/W`` with lift dumping by the ground spoilers.

    ``L/W = r`` until ``t_d`` after touchdown, then a linear ramp to ``r_d``
    over ``t_r``: ``r + (r_d - r) clip((t - t_d)/t_r, 0, 1)`` (paper 004,
    section 6.5: the spoilers deploy shortly after touchdown and dump the
    lift within a fraction of a second).

    Parameters
    ----------
    t : float or array [s]   time after touchdown
    ratio : float [-]        ``r``, the lift ratio at touchdown
    dump_ratio : float [-]   ``r_d``, the lift ratio with the spoilers deployed
    dump_delay : float [s]   ``t_d``, delay of the spoiler deployment
    dump_time : float [s]    ``t_r``, duration of the ramp (> 0)

    Returns
    -------
    float or array [-]
    """
    ramp = xp.minimum(xp.maximum((t - dump_delay) / dump_time, 0.0), 1.0)
    return ratio + (dump_ratio - ratio) * ramp


def decelerating_lift_factor(t, touchdown_speed, deceleration):
    """Lift over its touchdown value at a fixed lift coefficient while the aircraft decelerates.

    ``L = ½ ρ V² S C_L``: at a fixed ``C_L`` the lift scales as ``(V/V_0)²``,
    with the ground speed ``V = max(V_0 - a t, 0)`` of a constant deceleration
    ``a`` (paper 004: lift about equal to the weight at touchdown, sec. 6.5; a
    constant-deceleration ground roll, sec. 5).

    Parameters
    ----------
    t : float or array [s]         time after touchdown
    touchdown_speed : float [m/s]  ``V_0`` (> 0)
    deceleration : float [m/s^2]   ``a`` (>= 0)

    Returns
    -------
    float or array [-]
    """
    ratio = xp.maximum(touchdown_speed - deceleration * t, 0.0) / touchdown_speed
    return ratio * ratio


def angle_of_attack(pitch, vx, vz):
    """Angle of attack of an airframe in still air: ``α = θ - γ``, ``γ = atan(v_z / v_x)``.

    The flight-path angle ``γ`` is negative in a descent, so a sinking airframe
    meets the air at more than its pitch (Anderson, *Introduction to Flight*,
    sec. 6.2: the angle between the chord line and the relative wind).

    Parameters
    ----------
    pitch : float or array [rad]  ``θ``, nose-up positive
    vx : float or array [m/s]     forward speed (> 0)
    vz : float or array [m/s]     vertical speed, up positive

    Returns
    -------
    float or array [rad]
    """
    return pitch - xp.arctan(vz / vx)


def linear_lift(alpha, lift_ref, alpha_ref, alpha_zero):
    """Lift linear in the angle of attack: ``L = L_ref (α - α_0) / (α_ref - α_0)``.

    Thin-aerofoil theory: ``c_l = 2π (α - α_{L=0})`` below the stall (Anderson,
    *Fundamentals of Aerodynamics*, eq. 4.60); a finite wing keeps the form with a
    smaller slope, so a lift ``L_ref`` known at ``α_ref`` and the zero-lift angle
    ``α_0`` fix the line (the dynamic pressure held at its touchdown value).

    Parameters
    ----------
    alpha : float or array [rad]  angle of attack
    lift_ref : float [N]          lift at ``alpha_ref``
    alpha_ref : float [rad]       reference angle of attack (> ``alpha_zero``)
    alpha_zero : float [rad]      zero-lift angle of attack

    Returns
    -------
    float or array [N]  (negative below ``α_0``)
    """
    return lift_ref * (alpha - alpha_zero) / (alpha_ref - alpha_zero)
