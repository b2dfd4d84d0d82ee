"""Shared pymunk scene helpers: the only module in lgmodels that imports pymunk.

The linkage models (:mod:`lgmodels.sim.trailing_arm`, :mod:`lgmodels.sim.skid`)
build their scenes from these small functions, which apply DESIGN.md's pymunk
checklist in one place: gravity set (pymunk's default is zero), a fixed
number of solver iterations, ``space.damping`` given explicitly, sleeping off
(a sleeping body tied to the static body has crashed the interpreter at exit).

:class:`BodyBatch` reads every body's state and writes every body's force and
torque with ``pymunk.batch`` in one call each: per-body property access from
Python costs more than pymunk's own step (34 hinges: about 120 µs against
21 µs per step).
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import numpy as np
import pymunk
import pymunk.batch as _batch

__all__ = ["Space", "Body", "new_space", "add_body", "pin_joint", "pivot_joint", "groove_joint",
           "strut_spring", "fuselage_constraints", "BodyBatch", "STATE_COLUMNS", "body_struct",
           "native_step", "BODY", "NativeLoop", "native_loop", "native_step_pointer"]

#: pymunk's types, for annotations in the modules that build scenes
Space = pymunk.Space
Body = pymunk.Body

_F = _batch.BodyFields
_READ = _F.BODY_ID | _F.ANGLE | _F.POSITION | _F.VELOCITY | _F.ANGULAR_VELOCITY
_WRITE = _F.FORCE | _F.TORQUE
#: Columns of :meth:`BodyBatch.read` (pymunk.batch's packing order, checked at import).
STATE_COLUMNS = ("angle", "x", "y", "vx", "vy", "omega")
_layout = _batch.get_body_layout(_READ)
assert (_layout[_F.ANGLE], _layout[_F.POSITION], _layout[_F.VELOCITY],
        _layout[_F.ANGULAR_VELOCITY]) == ((0, 1), (1, 2), (3, 2), (5, 1))
_wlayout = _batch.get_body_layout(_WRITE)
assert (_wlayout[_F.FORCE], _wlayout[_F.TORQUE]) == ((0, 2), (2, 1))


def new_space(gravity: float, iterations: int, damping: float = 1.0) -> pymunk.Space:
    """A space with ``gravity`` [m/s^2] downwards (-y), ``iterations`` [-] and no sleeping.

    ``damping`` [-] is pymunk's share of velocity kept per second (1: none).
    """
    space = pymunk.Space()
    space.gravity = (0.0, -gravity)
    space.iterations = iterations
    space.damping = damping
    space.sleep_time_threshold = float("inf")
    return space


def add_body(space: pymunk.Space, mass: float, moment: float, position, velocity=(0.0, 0.0),
             angle: float = 0.0, center_of_gravity=(0.0, 0.0)) -> pymunk.Body:
    """A dynamic body of ``mass`` [kg], ``moment`` [kg m^2] (``inf``: no rotation) in ``space``.

    pymunk rotates a body about its centre of gravity, so the c.g. [m, local]
    and the ``angle`` [rad] are set before the ``position`` [m] of the body's
    origin; ``velocity`` [m/s] is the origin's (and the c.g.'s: no spin at start).
    """
    body = pymunk.Body(mass, moment)
    body.center_of_gravity = tuple(center_of_gravity)
    body.angle = angle
    body.position = tuple(position)
    body.velocity = tuple(velocity)
    space.add(body)
    return body


def pin_joint(space: pymunk.Space, a: pymunk.Body, b: pymunk.Body, point) -> pymunk.PivotJoint:
    """A moment-free pin between ``a`` and ``b`` at the world ``point`` [m]."""
    joint = pymunk.PivotJoint(a, b, tuple(point))
    space.add(joint)
    return joint


def pivot_joint(space: pymunk.Space, a: pymunk.Body, b: pymunk.Body, anchor_a,
                anchor_b) -> pymunk.PivotJoint:
    """A pin between local anchors ``anchor_a`` of ``a`` and ``anchor_b`` of ``b`` [m]."""
    joint = pymunk.PivotJoint(a, b, tuple(anchor_a), tuple(anchor_b))
    space.add(joint)
    return joint


def groove_joint(space: pymunk.Space, a: pymunk.Body, b: pymunk.Body, groove_a, groove_b,
                 anchor_b) -> pymunk.GrooveJoint:
    """``anchor_b`` [m, local to ``b``] slides on the groove ``groove_a``-``groove_b`` of ``a``."""
    joint = pymunk.GrooveJoint(a, b, tuple(groove_a), tuple(groove_b), tuple(anchor_b))
    space.add(joint)
    return joint


def strut_spring(space: pymunk.Space, a: pymunk.Body, b: pymunk.Body, anchor_a, anchor_b,
                 rest_length: float, force_func) -> pymunk.DampedSpring:
    """A spring whose whole law is ``force_func(spring, length)`` [N] (pushing apart when > 0).

    pymunk's built-in stiffness and damping are zero: the law, damping
    included, is the callback's (DESIGN.md checklist).
    """
    spring = pymunk.DampedSpring(a, b, tuple(anchor_a), tuple(anchor_b), rest_length, 0.0, 0.0)
    spring.force_func = force_func
    space.add(spring)
    return spring


def fuselage_constraints(space: pymunk.Space, body: pymunk.Body) -> list:
    """Pins and grooves of ``space`` that hold ``body``, in the order they were added."""
    return [j for j in space.constraints
            if isinstance(j, (pymunk.PivotJoint, pymunk.GrooveJoint)) and body in (j.a, j.b)]


class BodyBatch:
    """All bodies' states read, and forces and torques written, in one call each.

    Rows follow pymunk's native body order; :meth:`row` gives a body's row.
    """

    def __init__(self, space: pymunk.Space):
        self.space = space
        self._in = _batch.Buffer()
        _batch.get_space_bodies(space, _READ, self._in)
        ids = np.frombuffer(self._in.int_buf(), dtype=np.uintp)
        self._rows = {int(i): r for r, i in enumerate(ids)}
        self.size = len(self._rows)
        self.forces = np.zeros((self.size, 3))        # fx [N], fy [N], torque [N m] per row
        self._out = _batch.Buffer()
        self._out.set_float_buf(self.forces)
        self._calls = _NativeCalls(space, self._in, self._out)
        self._view = self._view_at = None

    def row(self, body: pymunk.Body) -> int:
        """Row of ``body`` in :meth:`read` and :attr:`forces`."""
        return self._rows[body.id]

    def read(self) -> np.ndarray:
        """``(n, 6)`` array of angle [rad], x, y [m], vx, vy [m/s], omega [rad/s] per body.

        Positions are the bodies' origins (``Body.position``). A fresh array:
        the next call does not overwrite it.
        """
        self._calls.get()
        return np.frombuffer(self._in.float_buf()).reshape(self.size, 6).copy()

    def view(self) -> np.ndarray:
        """The states of :meth:`read` in pymunk's own buffer, without a copy.

        The next :meth:`view` or :meth:`read` overwrites them (a loop that reads
        the state once a step and keeps no earlier one saves the copy, about a
        microsecond a step).
        """
        self._calls.get()
        arr = getattr(self._in, "_float_arr", None)
        if arr is None:                        # another pymunk: a copy
            return np.frombuffer(self._in.float_buf()).reshape(self.size, 6).copy()
        if self._view is None or arr.arr != self._view_at:
            # first call, or pymunk moved its buffer (it grows it when it must)
            self._view_at = arr.arr
            self._view = np.frombuffer(self._in.float_buf()).reshape(self.size, 6)
        return self._view

    def read_flat(self) -> list:
        """The same states as Python floats, row after row (``6 n`` values): for a scene of
        a few bodies, where numpy's per-call cost outweighs its vector arithmetic."""
        self._calls.get()
        return memoryview(self._in.float_buf()).cast("d").tolist()

    def write(self) -> None:
        """Set every body's force and torque to :attr:`forces` (pymunk clears them each step)."""
        self._calls.set()


class _NativeCalls:
    """``pymunk.batch``'s get and set with their request structures made once.

    ``get_space_bodies``/``set_space_bodies`` build a cffi request on every
    call (a few µs, a tenth of a skid-gear step). This makes the same native
    calls with requests built once, from pymunk.batch's own ``ffi`` and
    ``lib`` (pymunk 7.4, pinned in environment.txt); where those internals are
    missing it falls back to the public functions.
    """

    def __init__(self, space, buf_in, buf_out):
        self.space, self._in, self._out = space, buf_in, buf_out
        try:
            ffi, lib = _batch.ffi, _batch.lib
            self._get_req = self._request(ffi, _READ, buf_in)
            self._set_req = self._request(ffi, _WRITE, buf_out)
            self._each = lib.cpSpaceEachBody
            self._getter = ffi.addressof(lib, "pmSpaceBodyGetIteratorFuncBatched")
            self._setter = ffi.addressof(lib, "pmSpaceBodySetIteratorFuncBatched")
            self._cspace = space._space
        except AttributeError:                 # another pymunk: the public path
            self._each = None

    @staticmethod
    def _request(ffi, fields, buf):
        req = ffi.new("pmBatchedData *")
        req.fields = fields.value
        req.floatArray = buf._float_arr
        req.intArray = buf._int_arr
        return req

    def get(self) -> None:
        self._in.clear()
        if self._each is None:
            _batch.get_space_bodies(self.space, _READ, self._in)
        else:
            self._each(self._cspace, self._getter, self._get_req)

    def set(self) -> None:
        if self._each is None:
            _batch.set_space_bodies(self.space, _WRITE, self._out)
            return
        # as set_space_bodies: iterate from the start of the array, then restore its size
        arr = self._out._float_arr
        n, arr.num = arr.num, 0
        self._each(self._cspace, self._setter, self._set_req)
        arr.num = n


class NativeLoop(NamedTuple):
    """pymunk's step and :class:`BodyBatch`'s get and set as C calls for compiled code.

    ``step(space, dt)`` and ``each(space, iterator, request)`` are ctypes function
    pointers of ``cpSpaceStep`` and ``cpSpaceEachBody`` (their pointer arguments as
    addresses, ``uint64``: one register either way on the 64-bit ABIs); ``getter`` and
    ``setter`` are the batched iterators, ``get_request``/``set_request`` the
    :class:`BodyBatch`'s requests; ``in_float``, ``in_int`` and ``out_float`` are the
    ``(num, max)`` header of its three arrays as ``int32`` views (a get starts at
    ``num = 0``; a set iterates from 0 and restores ``num``). A compiled loop that
    calls these does what :meth:`BodyBatch.write`, ``native_step`` and
    :meth:`BodyBatch.view` do, the same C functions on the same buffers.
    """

    step: object
    each: object
    space: int
    getter: int
    get_request: int
    setter: int
    set_request: int
    in_float: np.ndarray
    in_int: np.ndarray
    out_float: np.ndarray


def native_loop(batch: "BodyBatch") -> "NativeLoop | None":
    """The :class:`NativeLoop` of ``batch``'s space, or None where pymunk's internals (7.4)
    are not reachable, the space is threaded or has shapes (``native_step``'s conditions).

    batch : BodyBatch  its :meth:`~BodyBatch.view` must have been called once (the
        buffer it reads into is then allocated for good)
    """
    import ctypes

    calls = batch._calls
    space = batch.space
    if calls._each is None or space.threaded or space.shapes or batch._view is None:
        return None
    ffi, lib = _batch.ffi, _batch.lib

    def address(cdata) -> int:
        return int(ffi.cast("uintptr_t", cdata))

    def header(arr) -> np.ndarray:
        return np.frombuffer(ffi.buffer(arr, ffi.sizeof(ffi.typeof(arr).item)), np.int32)[:2]

    u64 = ctypes.c_uint64
    step, _ = native_step_pointer(space)
    each = ctypes.CFUNCTYPE(None, u64, u64, u64)(address(ffi.addressof(lib, "cpSpaceEachBody")))
    return NativeLoop(step, each, address(space._space), address(calls._getter),
                      address(calls._get_req), address(calls._setter), address(calls._set_req),
                      header(batch._in._float_arr), header(batch._in._int_arr),
                      header(batch._out._float_arr))


# -- a few bodies read and written in place (the trailing arm) ----------------------------

def native_step_pointer(space: pymunk.Space):
    """``(cpSpaceStep, space)`` for compiled code: the C function as a ctypes pointer
    ``step(space, dt)`` and the space's address (``uint64``), or None where pymunk's
    internals (7.4) are not reachable or the space is threaded or has shapes (the
    conditions of :func:`native_step`; call that once first, for its zero step)."""
    import ctypes

    try:
        ffi, lib, handle = _batch.ffi, _batch.lib, space._space
    except AttributeError:
        return None
    if space.threaded or space.shapes:
        return None
    step = ctypes.CFUNCTYPE(None, ctypes.c_uint64, ctypes.c_double)(
        int(ffi.cast("uintptr_t", ffi.addressof(lib, "cpSpaceStep"))))
    return step, int(ffi.cast("uintptr_t", handle))


class BODY:
    """Indices of :func:`body_struct`: Chipmunk's ``struct cpBody`` as doubles (pymunk 7.4).

    ``X, Y`` [m] and ``VX, VY`` [m/s] are the centre of gravity's (Chipmunk's own
    state), ``ORIGIN_X, ORIGIN_Y`` [m] the body's origin (``Body.position``),
    ``ANGLE`` [rad], ``OMEGA`` [rad/s]; ``FX, FY`` [N] and ``TORQUE`` [N m] are the
    applied loads of the next step (cleared by every step).
    """

    MASS, MOMENT, COG_X, COG_Y = 2, 4, 6, 7
    X, Y, VX, VY, FX, FY, ANGLE, OMEGA, TORQUE = 8, 9, 10, 11, 12, 13, 14, 15, 16
    ORIGIN_X, ORIGIN_Y = 21, 22
    SIZE = 27


def body_struct(body: pymunk.Body):
    """The state of ``body`` read and its loads written in place, indexed by :class:`BODY`.

    For a scene of two bodies even ``pymunk.batch`` costs more per step than the
    arithmetic (a native call and a copy, about 2 µs): this is a live view of the
    body's ``cpBody`` (floats read and written at about 30 ns each, no call). The
    layout is pymunk 7.4's (pinned in environment.txt) and is checked here against
    the public properties, a probe load included; where it differs (another pymunk)
    the same indices go through the public properties, slower but equal.
    """
    view = _struct_view(body)
    return view if view is not None and _layout_holds(view, body) else _BodyProperties(body)


def _struct_view(body):
    try:
        ffi = _batch.ffi
        raw = ffi.buffer(ffi.cast("double *", body._body), BODY.SIZE * 8)
    except (AttributeError, TypeError):
        return None
    return memoryview(raw).cast("d")


def _layout_holds(view, body) -> bool:
    """Every index of :class:`BODY` reads what the public property says (a probe load set)."""
    f0, t0 = tuple(body.force), body.torque
    body.force, body.torque = (1.25, -2.5), 3.75
    cg = body.local_to_world(body.center_of_gravity)
    try:
        exact = ((view[BODY.MASS], view[BODY.MOMENT], view[BODY.COG_X], view[BODY.COG_Y],
                  view[BODY.VX], view[BODY.VY], view[BODY.FX], view[BODY.FY], view[BODY.ANGLE],
                  view[BODY.OMEGA], view[BODY.TORQUE], view[BODY.ORIGIN_X], view[BODY.ORIGIN_Y])
                 == (body.mass, body.moment, *body.center_of_gravity, *body.velocity, 1.25, -2.5,
                     body.angle, body.angular_velocity, 3.75, *body.position))
        near = all(abs(view[i] - c) <= 1e-12 * (1.0 + abs(c))
                   for i, c in ((BODY.X, cg[0]), (BODY.Y, cg[1])))
    finally:
        body.force, body.torque = f0, t0
    return exact and near


class _BodyProperties:
    """:func:`body_struct`'s indices through pymunk's public properties (the fallback)."""

    _READ = {BODY.MASS: lambda b: b.mass, BODY.MOMENT: lambda b: b.moment,
             BODY.COG_X: lambda b: b.center_of_gravity[0],
             BODY.COG_Y: lambda b: b.center_of_gravity[1],
             BODY.X: lambda b: b.local_to_world(b.center_of_gravity)[0],
             BODY.Y: lambda b: b.local_to_world(b.center_of_gravity)[1],
             BODY.VX: lambda b: b.velocity[0], BODY.VY: lambda b: b.velocity[1],
             BODY.FX: lambda b: b.force[0], BODY.FY: lambda b: b.force[1],
             BODY.ANGLE: lambda b: b.angle, BODY.OMEGA: lambda b: b.angular_velocity,
             BODY.TORQUE: lambda b: b.torque, BODY.ORIGIN_X: lambda b: b.position[0],
             BODY.ORIGIN_Y: lambda b: b.position[1]}

    def __init__(self, body: pymunk.Body):
        self.body = body

    def __getitem__(self, index: int) -> float:
        return float(self._READ[index](self.body))

    def __setitem__(self, index: int, value: float) -> None:
        b = self.body
        if index == BODY.FX:
            b.force = (value, b.force[1])
        elif index == BODY.FY:
            b.force = (b.force[0], value)
        elif index == BODY.TORQUE:
            b.torque = value
        else:
            raise IndexError(f"body_struct index {index} is read-only")


def native_step(space: pymunk.Space):
    """``step(dt)`` for ``space`` without ``Space.step``'s Python bookkeeping (about 1 µs).

    ``Space.step`` also checks new bodies and runs adds, removals and post-step
    callbacks queued from collision callbacks; a scene without shapes or callbacks
    queues none, so after one zero step (which runs those checks once; Chipmunk
    does nothing for ``dt = 0``) the native step is the same step. Falls back to
    ``space.step`` where pymunk's ``lib`` is not reachable or the space is threaded.
    """
    space.step(0.0)
    try:
        native, handle = _batch.lib.cpSpaceStep, space._space
    except AttributeError:
        return space.step
    if space.threaded or space.shapes:
        return space.step
    return functools.partial(native, handle)
