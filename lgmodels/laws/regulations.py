"""Certification drop-test conditions (helpers for specs and studies).

Each function cites its rule. Values are returned in SI.
"""

from __future__ import annotations

import math

from lgmodels import units as u

__all__ = ["transport_sink_speed", "small_aeroplane_drop_height", "rotorcraft_drop_height",
           "effective_drop_weight_ratio"]

#: 14 CFR 25.473(a)(2) limit descent velocities and 25.723(b) reserve energy, [m/s]
TRANSPORT_SINK_SPEED = {"landing": 10.0 * u.ft_s, "takeoff": 6.0 * u.ft_s,
                        "reserve": 12.0 * u.ft_s}


def transport_sink_speed(condition: str) -> float:
    """Transport-category sink speed [m/s].

    ``landing``: 10 ft/s at the design landing weight, ``takeoff``: 6 ft/s at
    the design take-off weight (14 CFR / CS 25.473(a)(2)); ``reserve``: 12 ft/s
    at the design landing weight (25.723(b)).

    Parameters
    ----------
    condition : str, ``"landing"``, ``"takeoff"`` or ``"reserve"``
    """
    try:
        return TRANSPORT_SINK_SPEED[condition]
    except KeyError:
        raise ValueError(f"condition = {condition!r}: use one of "
                         f"{', '.join(TRANSPORT_SINK_SPEED)}") from None


def small_aeroplane_drop_height(wing_loading: float) -> float:
    """Limit free-drop height of a small aeroplane [m] from its wing loading [Pa].

    ``h = 3.6 (W/S)^(1/2)`` inches with ``W/S`` in lb/ft^2, not more than 18.7 in
    and not less than 9.2 in (14 CFR 23.725(a), before amendment 23-64).

    Parameters
    ----------
    wing_loading : float [Pa] ``W/S``
    """
    if not wing_loading > 0:
        raise ValueError(f"wing_loading = {wing_loading!r} [Pa] must be > 0")
    psf = wing_loading / (u.lbf / u.ft**2)
    h_in = min(max(3.6 * math.sqrt(psf), 9.2), 18.7)
    return h_in * u.inch


def rotorcraft_drop_height(reserve: bool = False) -> float:
    """Rotorcraft drop height [m]: at least 8 in (14 CFR 27.725(a), 29.725(a));
    1.5 times that for the reserve-energy test (27.727(a), 29.727(a)).

    Parameters
    ----------
    reserve : bool, True for the reserve-energy test
    """
    return (1.5 if reserve else 1.0) * 8.0 * u.inch


def effective_drop_weight_ratio(height: float, travel: float, lift_ratio: float) -> float:
    """``W_e / W = (h + (1 - L) d) / (h + d)`` (14 CFR 23.725(b), 27.725(d), 29.725(d)) [-].

    The same law as :func:`lgmodels.laws.energy.equivalent_drop_mass` per unit mass.

    Parameters
    ----------
    height : float [m] drop height ``h``; travel : float [m] ``d``, tyre deflection plus
    strut stroke; lift_ratio : float [-] ``L = L/W``
    """
    from lgmodels.laws.energy import equivalent_drop_mass

    return equivalent_drop_mass(1.0, height, travel, lift_ratio)
