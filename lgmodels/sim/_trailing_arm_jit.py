"""The trailing-arm scene's step loop compiled (numba): :func:`lgmodels.sim.trailing_arm._scene_loop`.

Imported by :mod:`lgmodels.sim.trailing_arm` only when numba is available. Nothing
here is a law: the loop and the laws it calls (the strut's and the tyre's scalar
forms, the lever kinematics) are the plain float code the Python path runs,
registered by :func:`~lgmodels.sim.integrate.jitable`; the loop reads and writes
the two bodies' ``cpBody`` memory and calls pymunk's C step through a ctypes
pointer (:func:`lgmodels.sim._pymunk.native_step_pointer`).
"""

from __future__ import annotations

from lgmodels.components import trailing_arm as geometry
from lgmodels.sim import _drop_jit  # noqa: F401  (registers the strut's and tyre's laws)
from lgmodels.sim import trailing_arm
from lgmodels.sim.integrate import jitable, njit

jitable(geometry.strut_kinematics_scalar)
jitable(trailing_arm._scene_loop)

#: :func:`~lgmodels.sim.trailing_arm._scene_loop`, compiled
loop_kernel = njit(trailing_arm._scene_loop)
