"""The trailing-arm main gear of paper 002 (Fig. 4) in pymunk, with its scipy reference.

The reduced mass and the gear body slide on a vertical runner; a lever pivots
on the body and carries the wheel axle; the spring-damper strut joins the body
to the lever; the tyre acts between the axle and the ground. Both models use
the same exact lever kinematics
(:class:`~lgmodels.components.trailing_arm.TrailingArmGeometry`); the pymunk
one follows DESIGN.md's checklist (gravity set, consistent initial
velocities, no sleeping, the whole strut law applied each step with the rate
read once before the step, a fixed step checked against the stiffest element).

Speed (issue 10): the strut is the force pair a zero-stiffness ``DampedSpring``
with the law in its ``force_func`` would apply, computed before the step at the
step's new positions (:func:`_run_scene`), so pymunk's step calls no Python; the
two bodies' states are read and their loads written in place
(:func:`~lgmodels.sim._pymunk.body_struct`); the laws are the components'
float-only ``scalar_*`` versions; the time series go into preallocated arrays.
A test checks the force pair against the spring with the callback (1e-9).

Read top to bottom: the gear and its checks, the pymunk scene
(:func:`_build_scene`), its step loop (:func:`_run_scene`), the scipy
reference, the result.

Coordinates: x aft, y up, origin at the lever pivot at t = 0; the lever angle
``φ`` is measured from the +x axis (negative: the axle below the pivot).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.integrate import solve_ivp

from lgmodels.components.strut import LinearStrut, OleoStrut, strut_forces_scalar
from lgmodels.components.trailing_arm import TrailingArmGeometry, strut_kinematics_scalar
from lgmodels.components.tyre import Tyre, tyre_force_scalar
from lgmodels.sim import _pymunk as pm
from lgmodels.sim.result import EnergyAudit, Event, Peak, peak_of
from lgmodels.units import g0
from lgmodels.validation import require_in_range, require_positive

__all__ = ["TrailingArmGear", "LinkageResult"]


@dataclass(frozen=True)
class TrailingArmGear:
    """A drop of the trailing-arm gear.

    Parameters
    ----------
    geometry : TrailingArmGeometry
    strut : LinearStrut or OleoStrut  its stops should be soft enough for ``dt``
    tyre : Tyre
    mass : float [kg]          reduced mass plus gear body, on the runner
    lever_mass : float [kg]    lever, uniform rod from pivot to axle
    wheel_mass : float [kg]    wheel, tyre and brake at the axle (free to spin: no spin inertia)
    sink_speed : float [m/s]
    duration : float [s]
    dt : float [s]             pymunk step
    gravity : float [m/s^2]
    elements : int [-]         strut split into this many parallel elements (K/n, C/n each)
    """

    geometry: TrailingArmGeometry
    strut: OleoStrut | LinearStrut
    tyre: Tyre
    mass: float
    lever_mass: float
    wheel_mass: float
    sink_speed: float
    duration: float = 0.6
    dt: float = 1e-4
    gravity: float = g0
    elements: int = 1

    def __post_init__(self):
        require_positive("mass", self.mass, "kg")
        require_positive("lever_mass", self.lever_mass, "kg")
        require_positive("wheel_mass", self.wheel_mass, "kg")
        require_in_range("sink_speed", self.sink_speed, "m/s", 0.0, 20.0)
        require_positive("duration", self.duration, "s")
        require_positive("dt", self.dt, "s")
        if int(self.elements) != self.elements or self.elements < 1:
            raise ValueError(f"elements = {self.elements!r} [-] must be a whole number >= 1")
        if self.strut.stroke_max >= self.geometry.strut_length(self.geometry.lever_angle):
            raise ValueError(f"stroke_max = {self.strut.stroke_max!r} [m] exceeds the strut "
                             "length: the lever would pass through the strut's upper pin")
        self.full_stroke_angle()

    def full_stroke_angle(self) -> float:
        """Lever angle at ``stroke_max`` [rad].

        Raises
        ------
        ValueError  if the strut cannot reach ``stroke_max`` while the lever turns
                    up to the pivot's level (the linkage toggles, or the lever is too
                    long for the space below the pivot)
        """
        g = self.geometry
        phis = np.linspace(g.lever_angle, 0.0, 400)
        stroke = float(g.strut_length(g.lever_angle)) - g.strut_length(phis)
        reached = np.nonzero(stroke >= self.strut.stroke_max)[0]
        falling = np.all(np.diff(stroke[: reached[0] + 1 if reached.size else None]) > 0)
        if not reached.size or not falling:
            raise ValueError(
                f"stroke_max = {self.strut.stroke_max!r} [m] is not reached before the lever "
                f"turns up to the pivot (largest stroke {stroke.max():.3f} m): the linkage "
                "toggles or the lever is too long for the space")
        return float(phis[reached[0]])

    # -- lumped lever ---------------------------------------------------------------
    @property
    def lever_inertia(self) -> tuple[float, float, float]:
        """Lever + wheel: mass [kg], c.g. distance from the pivot [m], inertia about it [kg m^2]."""
        la, ml, mw = self.geometry.lever_length, self.lever_mass, self.wheel_mass
        m = ml + mw
        lc = (ml * la / 2 + mw * la) / m
        i_c = ml * la**2 / 12 + ml * (la / 2 - lc) ** 2 + mw * (la - lc) ** 2
        return m, lc, i_c

    def max_frequency(self) -> float:
        """Highest natural frequency of the linearised gear [rad/s], plus its damping rate.

        Tyre, strut (the steepest slope of its conservative force over the stroke, end
        stops included) and strut damping (the slope of its force with the rate at the
        touchdown rate) seen at the lever, on the lever's inertia about the pivot: any
        strut component works, linear or oleo.
        """
        m, lc, i_c = self.lever_inertia
        g = self.geometry
        i_pivot = i_c + m * lc**2
        la, phi = g.lever_length, g.lever_angle
        s_max = self.strut.stroke_max
        s = np.linspace(-0.01 * s_max, 1.01 * s_max, 203)
        k_strut = float(np.max(np.abs(np.gradient(self.strut.conservative_force(s), s))))
        rate = self.sink_speed * abs(float(g.motion_ratio())) + 1e-3
        c_strut = abs(float(self.strut.force(0.5 * s_max, 1.01 * rate))
                      - float(self.strut.force(0.5 * s_max, rate))) / (0.01 * rate)
        dl = float(g.dl_dphi(phi))
        k_rot = (self.tyre.force(1e-3) / 1e-3) * (la * math.cos(phi)) ** 2 + k_strut * dl**2
        return math.sqrt(k_rot / i_pivot) + c_strut * dl**2 / i_pivot

    def check_time_step(self, limit: float = 0.2) -> float:
        """``dt ω_max`` [-]; raise ``ValueError`` above ``limit`` (first-order integrator).

        Parameters
        ----------
        limit : float [-]  largest accepted ``dt ω_max`` (:meth:`max_frequency`)
        """
        value = self.dt * self.max_frequency()
        if value > limit:
            raise ValueError(f"dt = {self.dt!r} [s] is too large for the stiffest element: "
                             f"dt * omega_max = {value:.3g} > {limit} (use dt < "
                             f"{limit / self.max_frequency():.2e} s)")
        return value

    def _ground(self) -> float:
        """Ground height: the tyre touches at t = 0."""
        return float(self.geometry.axle(self.geometry.lever_angle)[1]) - self.geometry.wheel_radius

    # -- pymunk ----------------------------------------------------------------------
    def run_pymunk(self) -> "LinkageResult":
        """Simulate with pymunk at the fixed step ``dt``."""
        self.check_time_step()
        return _run_scene(self, _build_scene(self))

    def _split_strut(self):
        """One of ``elements`` parallel strut elements (K/n, C/n: a linear strut only)."""
        n = int(self.elements)
        if n == 1:
            return self.strut
        if not hasattr(self.strut, "stiffness"):
            raise ValueError("elements > 1 needs a LinearStrut (K/n, C/n per element)")
        s = self.strut
        return dataclasses.replace(s, stiffness=s.stiffness / n, damping=s.damping / n,
                                   preload=s.preload / n, seal_friction=s.seal_friction / n,
                                   stop_stiffness=s.stop_stiffness / n,
                                   stop_damping=s.stop_damping / n)

    # -- scipy reference -------------------------------------------------------------
    def _reference_rhs(self):
        """``rhs(t, q)`` of the two-coordinate reference, q = (y [m], phi [rad], vy [m/s],
        w [rad/s], dissipated energy [J]): Lagrange's equations of the runner and the lever
        with the strut's and the tyre's scalar laws (tested equal to their array forms) and
        the lever kinematics on floats, all bound once per run."""
        g = self.geometry
        m_l, lc, i_c = self.lever_inertia
        grav, mass, la = self.gravity, self.mass, g.lever_length
        m11, m22 = mass + m_l, m_l * lc**2 + i_c
        s0 = float(g.strut_length(g.lever_angle))
        surface = self._ground() + g.wheel_radius
        kinematics = g.scalar_strut_kinematics()
        strut_law = self.strut.scalar_force_and_dissipation()
        tyre_force = self.tyre.scalar_force()
        cos, sin = math.cos, math.sin

        def rhs(t, q):
            y, phi, vy, w, _ = q
            c, s = cos(phi), sin(phi)
            m12 = m_l * lc * c
            ell, dl = kinematics(phi)
            f_s, p_diss = strut_law(s0 - ell, -dl * w)
            f_t = tyre_force(surface - (y + la * s))
            q_y = -(mass + m_l) * grav + f_t + m_l * lc * s * w**2
            q_phi = -m_l * grav * lc * c + f_t * la * c + f_s * dl
            det = m11 * m22 - m12**2
            return [vy, w, (q_y * m22 - m12 * q_phi) / det, (m11 * q_phi - m12 * q_y) / det,
                    p_diss]

        return rhs

    def run_reference(self, rtol: float = 1e-9) -> "LinkageResult":
        """Same gear as two generalised coordinates (runner height, lever angle), scipy.

        Parameters
        ----------
        rtol : float [-]  relative tolerance of scipy's DOP853 (absolute tolerance 1e-10)
        """
        t = np.arange(int(round(self.duration / self.dt)) + 1) * self.dt
        q0 = [0.0, self.geometry.lever_angle, -self.sink_speed, 0.0, 0.0]
        sol = solve_ivp(self._reference_rhs(), (0.0, float(t[-1])), q0, method="DOP853", t_eval=t,
                        rtol=rtol, atol=1e-10)
        if not sol.success:
            raise RuntimeError(f"linkage reference failed: {sol.message}")
        y, phi, vy, w, _ = sol.y
        g = self.geometry
        s = float(g.strut_length(g.lever_angle)) - g.strut_length(phi)
        f_s = self.strut.force(s, -g.dl_dphi(phi) * w)
        f_t = self.tyre.force(self._ground() + g.wheel_radius - (y + g.lever_length * np.sin(phi)))
        return LinkageResult._build(self, "scipy", t, y, vy, phi, w, f_t, f_s)


# -- the pymunk scene and its step loop ------------------------------------------------

@dataclass
class _Scene:
    """Handles of a built trailing-arm scene.

    ``body`` and ``lever`` are the two bodies' live states
    (:func:`~lgmodels.sim._pymunk.body_struct`, indexed by
    :class:`~lgmodels.sim._pymunk.BODY`), ``step(dt)`` pymunk's step,
    ``length0`` [m] the strut's pin-to-pin length at touchdown.
    """

    space: pm.Space
    body: object
    lever: object
    step: Callable[[float], None]
    length0: float


def _build_scene(gear: TrailingArmGear) -> _Scene:
    """Runner body on a groove, lever on a pivot; the strut is a force pair (:func:`_run_scene`)."""
    g = gear.geometry
    m_l, lc, i_c = gear.lever_inertia
    space = pm.new_space(gear.gravity, iterations=20, damping=1.0)
    v0 = (0.0, -gear.sink_speed)
    # infinite moment: the runner never turns (its angle and rate stay exactly 0)
    body = pm.add_body(space, gear.mass, float("inf"), (0.0, 0.0), v0)
    lever = pm.add_body(space, m_l, i_c, (0.0, 0.0), v0, angle=g.lever_angle,
                        center_of_gravity=(lc, 0.0))
    pm.groove_joint(space, space.static_body, body, (0.0, -10.0), (0.0, 10.0), (0.0, 0.0))
    pm.pivot_joint(space, body, lever, (0.0, 0.0), (0.0, 0.0))
    return _Scene(space, pm.body_struct(body), pm.body_struct(lever), pm.native_step(space),
                  float(g.strut_length(g.lever_angle)))


def _run_scene(gear: TrailingArmGear, sc: _Scene) -> "LinkageResult":
    """Fixed-step loop: tyre and strut loads from the state, applied, recorded, stepped.

    The tyre force acts at the axle of the state before the step (as
    ``apply_force_at_world_point``). The strut acts as a zero-stiffness pymunk
    ``DampedSpring`` with the whole law in its ``force_func`` would (DESIGN.md
    checklist), without a Python callback inside pymunk's step: the law is
    evaluated at the pin-to-pin length of the step's new positions (pymunk moves
    the bodies first, by ``v dt`` and ``ω dt``: a scene without shapes has no bias
    velocities) and at the strut rate read once before the step, then applied as
    an equal and opposite force pair along the pins' line, its moment on the lever
    included; a load enters the velocities of the same step as the spring's
    impulse ``f dt`` would (equal to rounding: within 4e-13 relative of the
    callback version on paper 002's cases). ``elements`` parallel elements at one
    stroke and rate sum to ``elements`` times one.

    The loop (:func:`_scene_loop`) runs compiled (numba, calling pymunk's C step on the
    two bodies' ``cpBody`` memory) where it can, else in Python on the same source.
    """
    g = gear.geometry
    steps = int(round(gear.duration / gear.dt))
    lc = gear.lever_inertia[1]
    pin = g.strut_lever_point                    # strut's pin on the lever, from the pivot
    p = np.array([steps, gear.dt, int(gear.elements), gear._ground() + g.wheel_radius, lc,
                  g.strut_top[0], g.strut_top[1], pin, pin - lc, g.lever_length, sc.length0],
                 dtype=float)
    q_strut = np.array(gear._split_strut().kernel_params(), dtype=float)
    q_tyre = np.array(gear.tyre.kernel_params(), dtype=float)
    out = np.empty((6, steps + 1))               # y, vy, φ, ω, tyre force, strut force
    native = _compiled_loop(sc)
    if native is not None:
        kernel, body, lever, step_fn, space = native
        kernel(body, lever, out, p, q_strut, q_tyre, step_fn, space)
    else:
        step = sc.step
        _scene_loop(sc.body, sc.lever, out, p, tuple(q_strut), tuple(q_tyre),
                   lambda space, dt: step(dt), 0)
    t = np.arange(steps + 1) * gear.dt
    return LinkageResult._build(gear, "pymunk", t, *out)


def _compiled_loop(sc: _Scene):
    """``(kernel, body, lever, step, space)`` for the compiled :func:`_scene_loop`, or None
    without numba or where the bodies are not ``cpBody`` views or the step not native."""
    from lgmodels.sim.integrate import AVAILABLE

    if not AVAILABLE or not isinstance(sc.body, memoryview) or not isinstance(sc.lever, memoryview):
        return None
    pointer = pm.native_step_pointer(sc.space)
    if pointer is None:
        return None
    from lgmodels.sim._trailing_arm_jit import loop_kernel

    return (loop_kernel, np.frombuffer(sc.body, dtype=np.float64),
            np.frombuffer(sc.lever, dtype=np.float64), *pointer)


def _scene_loop(body, lever, out, p, q_strut, q_tyre, step_fn, space):
    """The pymunk scene's steps (:func:`_run_scene`), as plain float code on the bodies'
    states: compiled by :mod:`lgmodels.sim._trailing_arm_jit`, or run in Python.

    Parameters
    ----------
    body, lever : array [-]  the two bodies' live ``cpBody`` states, indexed by
        :class:`~lgmodels.sim._pymunk.BODY`
    out : array (6, steps + 1)  y [m], vy [m/s], φ [rad], ω [rad/s], tyre force [N], strut
        force [N] at each step, written here
    p : array  steps [-], dt [s], elements [-], the tyre's surface height [m], the lever's
        c.g. from the pivot [m], the strut's top pin (x, y) [m], its lever pin from the pivot
        [m] and from the lever's c.g. [m], the lever length [m], the strut length at
        touchdown [m]
    q_strut : array [-]  the strut element's ``kernel_params()``
    q_tyre : array [-]  the tyre's ``kernel_params()``
    step_fn : callable [-]  ``step_fn(space, dt)``, pymunk's step
    space : int [-]  its first argument (the space's address for the C step)
    """
    steps, dt, n_el, surface, lc = int(p[0]), p[1], p[2], p[3], p[4]
    top_x, top_y, pin, arm, la, length0 = p[5], p[6], p[7], p[8], p[9], p[10]
    count, load, ref, exponent = q_tyre[0], q_tyre[1], q_tyre[2], q_tyre[3]
    for k in range(steps + 1):
        xb, yb, vxb, vyb = body[_OX], body[_OY], body[_VX], body[_VY]
        al, xl, yl = lever[_A], lever[_OX], lever[_OY]
        vxl, vyl, wl = lever[_VX], lever[_VY], lever[_W]
        c, s = math.cos(al), math.sin(al)
        axle_x, axle_y = c * la + xl, s * la + yl
        ft = tyre_force_scalar(surface - axle_y, count, load, ref, exponent)
        # strut rate: pymunk's velocity_at_world_point of both pins (the lever's about its c.g.)
        ax, ay = top_x + xb, top_y + yb
        bx, by = c * pin + xl, s * pin + yl
        cx, cy = c * lc + xl, s * lc + yl
        vbx, vby = vxl - (by - cy) * wl, vyl + (bx - cx) * wl
        dx, dy = bx - ax, by - ay
        rate = -((vbx - vxb) * dx + (vby - vyb) * dy) / math.sqrt(dx * dx + dy * dy)
        if k == steps:
            length = strut_kinematics_scalar(al, pin, top_x, top_y)[0]
            fs = n_el * strut_forces_scalar(length0 - length, rate, q_strut)[0]
        else:
            # the spring's pins after pymunk's position update (its preStep arithmetic)
            al1 = al + wl * dt
            r2x, r2y = math.cos(al1) * arm, math.sin(al1) * arm
            dx = (lever[_X] + vxl * dt + r2x) - (body[_X] + vxb * dt + top_x)
            dy = (lever[_Y] + vyl * dt + r2y) - (body[_Y] + vyb * dt + top_y)
            dist = math.sqrt(dx * dx + dy * dy)
            fs = n_el * strut_forces_scalar(length0 - dist, rate, q_strut)[0]
            fx, fy = fs * (dx * (1.0 / dist)), fs * (dy * (1.0 / dist))
            body[_FX], body[_FY] = -fx, -fy
            lever[_FX], lever[_FY] = fx, ft + fy
            lever[_TORQUE] = (axle_x - cx) * ft + (r2x * fy - r2y * fx)
            step_fn(space, dt)
        out[0, k], out[1, k], out[2, k], out[3, k], out[4, k], out[5, k] = yb, vyb, al, wl, ft, fs


# the cpBody indices as module constants: compile-time constants in the compiled loop
_X, _Y, _OX, _OY = pm.BODY.X, pm.BODY.Y, pm.BODY.ORIGIN_X, pm.BODY.ORIGIN_Y
_VX, _VY, _A, _W = pm.BODY.VX, pm.BODY.VY, pm.BODY.ANGLE, pm.BODY.OMEGA
_FX, _FY, _TORQUE = pm.BODY.FX, pm.BODY.FY, pm.BODY.TORQUE


@dataclass(frozen=True)
class LinkageResult:
    """Time series of a trailing-arm drop [SI], with peaks, events and an energy audit.

    Parameters
    ----------
    gear : TrailingArmGear  the drop that ran
    engine : str  ``"pymunk"`` or ``"scipy"`` (the reference)
    time : array [s]
    y : array [m]  runner (mass and lever pivot) height from its touchdown position, up
    vy : array [m/s]  its vertical velocity (up)
    phi : array [rad]  lever angle (from +x, negative: the axle below the pivot)
    omega : array [rad/s]  lever angular velocity
    wheel_force : array [N]  vertical tyre force at the wheel axis
    strut_force : array [N]  strut force from the strut law at the stroke and its rate
    stroke : array [m]  strut stroke (damper relative shift) from touchdown
    acceleration : array [m/s^2]  mass acceleration (differentiated ``vy``)
    audit : EnergyAudit  kinetic, gravity work, stored (strut, tyre), dissipated (strut)
    """

    gear: TrailingArmGear
    engine: str
    time: np.ndarray
    y: np.ndarray
    vy: np.ndarray
    phi: np.ndarray
    omega: np.ndarray
    wheel_force: np.ndarray
    strut_force: np.ndarray
    stroke: np.ndarray
    acceleration: np.ndarray
    audit: EnergyAudit

    @classmethod
    def _build(cls, gear, engine, t, y, vy, phi, w, f_t, f_s):
        g = gear.geometry
        m_l, lc, i_c = gear.lever_inertia
        s = float(g.strut_length(g.lever_angle)) - g.strut_length(phi)
        rate = -g.dl_dphi(phi) * w
        vcx = -lc * np.sin(phi) * w
        vcy = vy + lc * np.cos(phi) * w
        kin = 0.5 * gear.mass * vy**2 + 0.5 * m_l * (vcx**2 + vcy**2) + 0.5 * i_c * w**2
        ycm = y + lc * np.sin(phi)
        work_g = -gear.gravity * (gear.mass * (y - y[0]) + m_l * (ycm - ycm[0]))
        axle_y = y + g.lever_length * np.sin(phi)
        stored = {"strut": gear.strut.stored_energy(s) - gear.strut.stored_energy(0.0),
                  "tyre": gear.tyre.energy(gear._ground() + g.wheel_radius - axle_y)}
        p = (f_s - gear.strut.conservative_force(s)) * rate
        diss = np.concatenate([[0.0], np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(t))])
        audit = EnergyAudit(t, kin, work_g, 0.0 * t, stored, {"strut": diss})
        acc = np.gradient(vy, t)
        return cls(gear, engine, t, y, vy, phi, w, np.asarray(f_t, float), np.asarray(f_s, float),
                   s, acc, audit)

    @property
    def peak_wheel_force(self) -> float:
        """Largest vertical force at the wheel axis on the output grid [N] (:attr:`peaks` refines it)."""
        return float(np.max(self.wheel_force))

    @property
    def max_stroke(self) -> float:
        """Largest strut stroke (damper relative shift) on the output grid [m]."""
        return float(np.max(self.stroke))

    @property
    def peaks(self) -> dict[str, Peak]:
        """Wheel force, stroke, strut force and mass acceleration, refined between samples."""
        t = self.time
        return {"wheel_force": peak_of("wheel force", t, self.wheel_force, "N"),
                "stroke": peak_of("stroke", t, self.stroke, "m"),
                "strut_force": peak_of("strut force", t, self.strut_force, "N"),
                "acceleration": peak_of("mass acceleration", t, self.acceleration, "m/s^2",
                                        absolute=True)}

    @property
    def events(self) -> list[Event]:
        """Touchdown, peak wheel force, maximum stroke, bottoming."""
        p = self.peaks
        ev = [Event("touchdown", 0.0, self.gear.sink_speed, "m/s"),
              Event("peak wheel force", p["wheel_force"].time, p["wheel_force"].value, "N"),
              Event("maximum stroke", p["stroke"].time, p["stroke"].value, "m")]
        over = np.nonzero(self.stroke > self.gear.strut.stroke_max)[0]
        if over.size:
            ev.append(Event("bottoming", float(self.time[over[0]]), float(self.stroke[over[0]]),
                            "m", "strut reached its bump stop"))
        return sorted(ev, key=lambda e: e.time)

    def to_dataframe(self):
        """Time series with unit-suffixed columns."""
        import pandas as pd

        return pd.DataFrame({"time_s": self.time, "mass_height_m": self.y,
                             "lever_angle_rad": self.phi, "stroke_m": self.stroke,
                             "wheel_force_N": self.wheel_force, "strut_force_N": self.strut_force,
                             "mass_acceleration_m_s2": self.acceleration})

    def plot(self, instants=(0.0, 0.05, 0.1, 0.2)):
        """Wheel-axis force, damper shift, mass acceleration, and the linkage at ``instants`` [s].

        Parameters
        ----------
        instants : tuple of float [s]  times at which the linkage is drawn
        """
        import matplotlib.pyplot as plt

        fig, axs = plt.subplots(1, 4, figsize=(16, 3.8), constrained_layout=True)
        axs[0].plot(self.time, self.wheel_force / 1e3)
        axs[0].set(xlabel="time [s]", ylabel="force [kN]", title="Vertical force at wheel axis")
        axs[1].plot(self.time, self.stroke * 1e3)
        axs[1].set(xlabel="time [s]", ylabel="shift [mm]", title="Damper relative shift")
        axs[2].plot(self.time, self.acceleration / g0)
        axs[2].set(xlabel="time [s]", ylabel="acceleration [g]", title="Reduced-mass acceleration")
        g = self.gear.geometry
        for t0 in instants:
            i = min(int(np.searchsorted(self.time, t0)), len(self.time) - 1)
            y, phi = self.y[i], self.phi[i]
            ax_, ay_ = g.axle(phi)
            bx, by = g.strut_pin(phi)
            line = axs[3].plot([0, ax_], [y, y + ay_], "-o", label=f"t = {self.time[i]:.2f} s")
            c = line[0].get_color()
            axs[3].plot([g.strut_top[0], bx], [y + g.strut_top[1], y + by], "--", color=c)
            axs[3].add_patch(plt.Circle((ax_, y + ay_), g.wheel_radius, fill=False, color=c))
        axs[3].axhline(self.gear._ground(), color="k")
        axs[3].set(aspect="equal", xlabel="x [m]", ylabel="y [m]", title="Linkage (lever, strut, wheel)")
        axs[3].legend(fontsize=7)
        for a in axs[:3]:
            a.grid(alpha=0.3)
        return fig
