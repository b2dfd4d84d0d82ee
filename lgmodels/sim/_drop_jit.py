"""The drop test's compiled entry points: its own float laws, compiled (numba).

Imported by :mod:`lgmodels.sim.drop` only when :func:`lgmodels.sim.integrate.available`.
Nothing here is a law: every function it compiles is the plain float code the
Python path runs (:func:`lgmodels.sim.drop.drop_rhs`, the components'
``*_scalar`` functions, the laws they call), registered by
:func:`~lgmodels.sim.integrate.jitable`.
"""

from __future__ import annotations

import numpy as np

from lgmodels.components import gas_spring, lift, orifice, strut, tyre
from lgmodels.laws import gas, hydraulics
from lgmodels.laws import lift as lift_laws
from lgmodels.laws import strut as strut_laws
from lgmodels.laws import tyre as tyre_laws
from lgmodels.sim import drop
from lgmodels.sim.integrate import dense_states, dopri5, jitable, njit

for _fn in (gas.polytropic_pressure, gas.polytropic_work, gas.polytropic_work_at, gas.two_stage_engagement_volume,
            gas.two_stage_energy, hydraulics.orifice_pressure_drop,
            strut_laws.two_chamber_strut_force, strut_laws.end_stop_force,
            strut_laws.end_stop_energy, strut_laws.coulomb_friction,
            tyre_laws.power_law_tyre_force, tyre_laws.power_law_tyre_energy,
            tyre_laws.power_law_tyre_energy_at, tyre.tyre_energy_at, gas_spring.gas_energy_at,
            strut.strut_energy_at,
            tyre_laws.magic_formula_friction, tyre_laws.slip_ratio,
            lift_laws.dumped_lift_fraction,
            gas_spring.gas_pressures_scalar, gas_spring.gas_energy_scalar,
            orifice.orifice_drop_scalar, strut.stop_elastic_force, strut.linear_spring_force,
            strut.linear_spring_energy, strut.strut_forces_scalar,
            strut.strut_energy_scalar, tyre.tyre_force_scalar, tyre.tyre_energy_scalar,
            lift.lift_fraction_scalar, drop._tyre_force, drop._lift, drop._spin_up_mu,
            drop.drop_motion, drop.drop_rhs, drop.drop_series):
    jitable(_fn)

_rhs = drop.drop_rhs
_series = drop.drop_series
_N_SERIES = len(drop.SERIES)


@njit
def solve(y0, t_out, p, q, rtol, atol, max_step, max_steps):
    """:func:`~lgmodels.sim.integrate.dopri5` on :func:`~lgmodels.sim.drop.drop_rhs`."""
    return dopri5(_rhs, y0, t_out, p, q, rtol, atol, max_step, max_steps)


@njit
def series(t, y, p, q):
    """:func:`~lgmodels.sim.drop.drop_series` at every sample: ``(len(t), 10)``."""
    out = np.empty((t.size, _N_SERIES))
    for j in range(t.size):
        _series(t[j], y[j], p, q, out[j])
    return out


@njit
def window(t_steps, y_steps, q_steps, times, p, q):
    """States ``(len(times), 8)`` from the dense output and their series ``(len(times), 10)``."""
    y = dense_states(t_steps, y_steps, q_steps, times)
    out = np.empty((times.size, _N_SERIES))
    for j in range(times.size):
        _series(times[j], y[j], p, q, out[j])
    return y, out


@njit
def rhs(t, y, p, q):
    """:func:`~lgmodels.sim.drop.drop_rhs` compiled, returning ``dy/dt`` (for tests)."""
    dy = np.empty(y.size)
    _rhs(t, y, p, q, dy)
    return dy
