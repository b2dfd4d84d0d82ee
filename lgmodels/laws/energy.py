"""Energy methods for landing-gear sizing (work-energy theorem)."""

from __future__ import annotations

import numpy as np

__all__ = ["free_drop_height", "sink_speed_from_height", "required_stroke",
           "reaction_factor_from_stroke", "equivalent_drop_mass", "shock_absorber_efficiency",
           "reaction_factor"]


def free_drop_height(sink_speed, gravity):
    """Free-drop height giving a sink speed, ``h = V^2 / 2g``.

    Paper 004, section 6.6.1.

    Parameters
    ----------
    sink_speed : [m/s]; gravity : [m/s^2]

    Returns
    -------
    float or array [m]
    """
    return sink_speed**2 / (2.0 * gravity)


def sink_speed_from_height(height, gravity):
    """Sink speed after a free drop, ``V = sqrt(2 g h)`` [m/s].

    Parameters
    ----------
    height : [m]; gravity : [m/s^2]
    """
    return np.sqrt(2.0 * gravity * height)


def required_stroke(sink_speed, reaction_factor, strut_efficiency,
                    tyre_efficiency, tyre_deflection, gravity):
    """Shock-absorber stroke from the work-energy theorem.

    With lift equal to weight the kinetic energy ``½ (W/g) V^2`` is absorbed by
    the strut and tyre at a peak load ``N W``:
    ``S = V^2 / (2 g η N) - (η_t / η) S_t`` (Raymer, *Aircraft Design*,
    ch. 11, stroke sizing; Currey, *Aircraft Landing Gear Design*, ch. 2: the
    method paper 004 applies in section 4.1).

    Parameters
    ----------
    sink_speed : [m/s]; reaction_factor : [-] ``N``;
    strut_efficiency : [-] ``η``; tyre_efficiency : [-] ``η_t``;
    tyre_deflection : [m] ``S_t`` at the peak load; gravity : [m/s^2]

    Returns
    -------
    float or array [m]
    """
    return (sink_speed**2 / (2.0 * gravity * strut_efficiency * reaction_factor)
            - tyre_efficiency / strut_efficiency * tyre_deflection)


def reaction_factor_from_stroke(sink_speed, stroke, strut_efficiency,
                                tyre_efficiency, tyre_deflection, gravity):
    """Reaction factor ``N`` that a given stroke implies (inverse of :func:`required_stroke`).

    ``N = V^2 / (2 g (η S + η_t S_t))`` [-].

    Parameters
    ----------
    sink_speed : [m/s]; stroke : [m] ``S``; strut_efficiency : [-] ``η``;
    tyre_efficiency : [-] ``η_t``; tyre_deflection : [m] ``S_t``; gravity : [m/s^2]
    """
    return sink_speed**2 / (2.0 * gravity * (strut_efficiency * stroke
                                             + tyre_efficiency * tyre_deflection))


def equivalent_drop_mass(mass, drop_height, travel, lift_ratio):
    """Equivalent reduced test mass of a drop test with lift simulated.

    From ``W_e h + W_e d = W h + W (1 - L/W) d`` (paper 004, section 6.6.1;
    CS 25.723 / 14 CFR 25.723):
    ``W_e = W (h + (1 - L/W) d) / (h + d)``.

    Parameters
    ----------
    mass : [kg] aircraft mass on the gear ``W/g``; drop_height : [m] ``h``;
    travel : [m] ``d``, tyre deflection plus strut stroke; lift_ratio : [-] ``L/W``

    Returns
    -------
    float or array [kg]
    """
    return mass * (drop_height + (1.0 - lift_ratio) * travel) / (drop_height + travel)


def shock_absorber_efficiency(work, peak_force, stroke):
    """Shock-absorber efficiency ``η = ∫F ds / (F_max S_max)`` [-].

    Parameters
    ----------
    work : [J] ``∫F ds``; peak_force : [N] ``F_max``; stroke : [m] ``S_max``
    """
    return work / (peak_force * stroke)


def reaction_factor(peak_force, weight):
    """Reaction factor ``N = F_max / W`` (paper 004, section 4.1) [-].

    Parameters
    ----------
    peak_force : [N] ``F_max``; weight : [N] ``W``
    """
    return peak_force / weight
