"""Aerodynamic lift on a landing aircraft as a fraction of its weight."""

from __future__ import annotations

from lgmodels.laws import _xp as xp

__all__ = ["dumped_lift_fraction"]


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
