"""The forced strut of ``test_integrate_stiff.py`` in its stops, compiled once and cached.

c s' = F0 cos(w t) - k (max(s - s_max, 0) - max(-s, 0)): the stop solver specialised
for this right-hand side. Module-level functions with ``cache=True`` (a fixture's
closures were recompiled on every test run: about 25 s of CPU). The right-hand side
and the stop setter are ``register_jitable`` (inlined into ``solve``, as the library's
models do): a dispatcher passed as an argument makes ``solve`` uncacheable.
"""

import math

import numba
import numpy as np
from numba.extending import register_jitable

from lgmodels.components.strut import stop_elastic_force
from lgmodels.sim import _drop_jit  # noqa: F401  (registers the laws for compiled code)
from lgmodels.sim import integrate_stiff as stiff

C_STRUT, K_STOP, S_MAX, W, AMPLITUDE = 1000.0, 1e9, 0.1, 2 * math.pi, 0.15
F0 = AMPLITUDE * C_STRUT * W
BAND = 1e-9


@register_jitable
def rhs(t, y, p, q, dy):
    dy[0] = (p[0] * math.cos(p[1] * t) - stop_elastic_force(y[0], q[0, 0], q[0, 1])) / p[2]


@register_jitable
def set_stops(q, sides, out):
    out[0, 0] = q[0, 0]
    out[0, 1] = q[0, 1] if sides[0] != 0 else 0.0


@numba.njit(cache=True)
def solve(t, rtol):
    return stiff.solve_with_stops(
        rhs, set_stops, np.zeros(1), t, np.array([F0, W, C_STRUT]),
        np.array([[S_MAX, K_STOP]]), np.zeros(1, dtype=np.int64), np.zeros(1),
        np.full(1, S_MAX), np.full(1, BAND), rtol, np.full(1, 1e-12), 1.0, 100_000)
