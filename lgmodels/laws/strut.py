"""Shock-strut force balance and end stops."""

from __future__ import annotations

from lgmodels.laws import _xp as xp

__all__ = ["two_chamber_strut_force", "end_stop_force", "end_stop_energy", "coulomb_friction"]


def two_chamber_strut_force(p_low, p_inner, dp_inner, dp_recoil,
                            area_low, area_inner, area_recoil):
    """Strut force ``F = P_L (A_L - A_I) + (P_H + ΔP_I) A_I - (P_L + ΔP_E) A_E``.

    Paper 004, section 6.4 (``P_H`` there is the oil pressure on the inner
    area ``A_I``, written ``p_inner`` here). Positive force resists compression.

    Parameters
    ----------
    p_low : [Pa]     low-pressure chamber pressure ``P_L``
    p_inner : [Pa]   pressure on the inner area at zero flow
    dp_inner : [Pa]  pressure drop across the inner (main) orifice ``ΔP_I``
    dp_recoil : [Pa] pressure drop across the recoil orifice ``ΔP_E``
    area_low, area_inner, area_recoil : [m^2]  ``A_L``, ``A_I``, ``A_E``

    Returns
    -------
    float or array [N]
    """
    return (p_low * (area_low - area_inner)
            + (p_inner + dp_inner) * area_inner
            - (p_low + dp_recoil) * area_recoil)


def end_stop_force(stroke, rate, stroke_max, stiffness, damping):
    """Unilateral penalty force of the top-out (stroke < 0) and bump stop.

    A stiff spring-damper acting only while penetrating, like the paper's
    Simpack *Bump Stop* (paper 004, section 6.2); the damping part never pulls
    (``max(k p + c ṗ, 0)``) so the stop cannot stick.

    Parameters
    ----------
    stroke : [m]; rate : [m/s]; stroke_max : [m]
    stiffness : [N/m]; damping : [N s/m]

    Returns
    -------
    float or array [N]  positive in the bump stop, negative in the top-out
    """
    bump = xp.maximum(stroke - stroke_max, 0.0)
    top = xp.maximum(-stroke, 0.0)
    # (p > 0) multiplies as 0/1 for floats and arrays alike
    return (xp.maximum(stiffness * bump + damping * rate, 0.0) * (bump > 0.0)
            - xp.maximum(stiffness * top - damping * rate, 0.0) * (top > 0.0))


def end_stop_energy(stroke, stroke_max, stiffness):
    """Elastic energy ``½ k p^2`` stored in the end stops [J].

    The potential of the spring part of :func:`end_stop_force`.

    Parameters
    ----------
    stroke : float or array [m]; stroke_max : [m]; stiffness : [N/m]
    """
    pen = xp.maximum(stroke - stroke_max, 0.0) + xp.maximum(-stroke, 0.0)
    return 0.5 * stiffness * pen**2


def coulomb_friction(rate, force, smoothing_speed):
    """Seal friction ``F_f tanh(ṡ / v_s)``: Coulomb, smoothed at zero speed.

    Parameters
    ----------
    rate : [m/s]; force : [N] friction level; smoothing_speed : [m/s]

    Returns
    -------
    float or array [N]  opposing the motion
    """
    return force * xp.tanh(rate / smoothing_speed)
