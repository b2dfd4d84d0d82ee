"""The planar landing's compiled right-hand side: its own float laws, compiled (numba).

Imported by :mod:`lgmodels.sim.landing` only when numba is importable. It
compiles :func:`lgmodels.sim.landing.landing_rhs` and the legs'
:func:`~lgmodels.components.leg.leg_forces_kernel` (with the laws they call,
registered by :mod:`lgmodels.sim._drop_jit`): no law is written here. LSODA
integrates it: the nose strut's penalty end stop is stiff (``k_stop / c`` about
1.7e6 1/s), too stiff for the explicit DOPRI5 of the drop test.
"""

from __future__ import annotations

import numpy as np

from lgmodels.components import leg
from lgmodels.sim import _drop_jit  # noqa: F401  (registers the shared laws)
from lgmodels.sim import landing
from lgmodels.sim.integrate import jitable, njit

jitable(leg.leg_forces_kernel)
jitable(landing.landing_rhs)
_rhs = landing.landing_rhs


@njit
def rhs(t, y, p, legs):
    """:func:`~lgmodels.sim.landing.landing_rhs` compiled, returning ``dy/dt``."""
    dy = np.empty(y.size)
    _rhs(t, y, p, legs, dy)
    return dy
