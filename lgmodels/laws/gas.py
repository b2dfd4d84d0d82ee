"""Gas-spring laws: polytropic compression of one or two gas chambers."""

from __future__ import annotations

from lgmodels.laws import _xp as xp

__all__ = ["polytropic_pressure", "polytropic_work", "polytropic_work_at",
           "two_stage_engagement_volume", "two_stage_pressures", "two_stage_energy"]


def polytropic_pressure(p0, v0, v, n):
    """Pressure after a polytropic change ``P V^n = P0 V0^n``.

    Paper 004, section 6.4 (``n = 1.3`` dynamic, ``n = 1`` isothermal/static).

    Parameters
    ----------
    p0 : float or array [Pa]   initial absolute pressure
    v0 : float or array [m^3]  initial gas volume
    v : float or array [m^3]   current gas volume (> 0)
    n : float [-]              polytropic exponent

    Returns
    -------
    float or array [Pa]
    """
    return p0 * (v0 / v) ** n


def polytropic_work(p0, v0, v, n):
    """Work done on the gas compressing it from ``v0`` to ``v``, ``-∫ P dV``.

    Closed form of the polytropic law: ``(P V - P0 V0)/(n - 1)``, and
    ``P0 V0 ln(V0/V)`` for the isothermal case ``n = 1``.

    Parameters
    ----------
    p0 : float or array [Pa]; v0 : float or array [m^3]; v : float or array [m^3]
    n : float [-]

    Returns
    -------
    float or array [J]  energy stored in the gas (negative if it expanded)
    """
    if n == 1.0:
        return p0 * v0 * xp.log(v0 / v)
    return polytropic_work_at(p0, v0, polytropic_pressure(p0, v0, v, n), v, n)


def polytropic_work_at(p0, v0, p, v, n):
    """:func:`polytropic_work` when the pressure ``p`` [Pa] at ``v`` is already known.

    ``(P V - P0 V0)/(n - 1)``, and ``P0 V0 ln(V0/V)`` for ``n = 1`` (``p`` unused):
    a simulation that has the gas pressure saves evaluating ``(V0/V)^n`` again.

    Parameters
    ----------
    p0 : [Pa]; v0 : [m^3]; p : [Pa] pressure at ``v``; v : [m^3]; n : [-]

    Returns
    -------
    float or array [J]
    """
    if n == 1.0:
        return p0 * v0 * xp.log(v0 / v)
    return (p * v - p0 * v0) / (n - 1.0)


def two_stage_engagement_volume(p_low0, v_low0, p_high0, n):
    """Low-pressure gas volume at which the high-pressure stage engages.

    The floating piston of the high-pressure chamber moves once the low-pressure
    gas reaches the high chamber's initial pressure (paper 004, section 4.1):
    ``V_e = V_L0 (P_L0 / P_H0)^(1/n)``.

    Parameters
    ----------
    p_low0, p_high0 : float [Pa]  initial pressures of the low and high chambers
    v_low0 : float [m^3]          initial gas volume of the low chamber
    n : float [-]                 polytropic exponent

    Returns
    -------
    float [m^3]
    """
    return v_low0 * (p_low0 / p_high0) ** (1.0 / n)


def two_stage_pressures(swept, p_low0, v_low0, p_high0, v_high0, n):
    """Chamber pressures of a two-stage gas spring after a swept volume.

    Stage 1 (``swept < V_L0 - V_e``): the low chamber alone compresses,
    ``P_L = P_L0 (V_L0 / (V_L0 - swept))^n``, the high chamber keeps ``P_H0``.
    Stage 2: both chambers share one pressure; two polytropic gases at a common
    pressure behave as one with ``P V^n = P_H0 (V_e + V_H0)^n`` where ``V`` is
    the total gas volume (paper 004, section 4.1 and Table 3).

    Parameters
    ----------
    swept : float or array [m^3]  volume swept by the piston (area x stroke)
    p_low0, p_high0 : float [Pa]  initial pressures of the low and high chambers
    v_low0, v_high0 : float [m^3] initial gas volumes
    n : float [-]                 polytropic exponent

    Returns
    -------
    (p_low, p_high) : floats or arrays [Pa]
    """
    v_e = two_stage_engagement_volume(p_low0, v_low0, p_high0, n)
    v_low = v_low0 - swept
    stage2 = v_low < v_e
    # xp.where evaluates both branches: keep the unused one's volume positive.
    v_total = xp.where(stage2, v_low + v_high0, v_e + v_high0)
    p2 = polytropic_pressure(p_high0, v_e + v_high0, v_total, n)
    p1 = polytropic_pressure(p_low0, v_low0, xp.where(stage2, v_e, v_low), n)
    p_low = xp.where(stage2, p2, p1)
    p_high = xp.where(stage2, p2, p_high0)
    return p_low, p_high


def two_stage_energy(swept, p_low0, v_low0, p_high0, v_high0, n):
    """Energy stored in a two-stage gas spring after a swept volume.

    Piecewise sum of :func:`polytropic_work` over the two stages of
    :func:`two_stage_pressures`.

    Parameters
    ----------
    swept : float or array [m^3]  volume swept by the piston (area x stroke)
    p_low0, p_high0 : float [Pa]  initial pressures of the low and high chambers
    v_low0, v_high0 : float [m^3] initial gas volumes
    n : float [-]                 polytropic exponent

    Returns
    -------
    float or array [J]
    """
    v_e = two_stage_engagement_volume(p_low0, v_low0, p_high0, n)
    v_low = v_low0 - swept
    stage2 = v_low < v_e
    e1 = polytropic_work(p_low0, v_low0, xp.where(stage2, v_e, v_low), n)
    e2 = polytropic_work(p_high0, v_e + v_high0,
                         xp.where(stage2, v_low, v_e) + v_high0, n)
    return e1 + e2
