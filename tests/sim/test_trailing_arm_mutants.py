"""Physics checks of the trailing arm's step loop and result that its mutation survivors
showed missing (issue 16): the step loop's force pair and strut rate with a runner moved in
x (the scene's groove keeps it at x = 0, so the runner's x terms were never exercised), a
non-linear tyre, and the result's gravity work, energy terms and acceleration on a hand
series."""

import math

import numpy as np
import pytest

from lgmodels.components import LinearStrut, Tyre
from lgmodels.sim import _pymunk as pm
from lgmodels.sim import trailing_arm as ta

from tests.sim.test_trailing_arm import GEO, gear

B = pm.BODY


def _rot(a, x):
    return math.cos(a) * x, math.sin(a) * x


def test_the_step_loop_force_pair_and_rate_with_a_runner_moved_in_x():
    """One step of the loop on hand states (the runner off x = 0 and moving in x, the tyre a
    stiffening power law): the strut force is the strut law at the pins' distance after the
    position update and at minus the finite-difference rate of the pins' distance before it;
    equal and opposite along the pins' line; the tyre force is its law at the axle."""
    tyre = Tyre(rated_load=1.2e5, rated_deflection=0.12, exponent=1.4)
    g = gear(tyre=tyre)
    m_l, lc, i_c = g.lever_inertia
    dt, pin, la = 1e-3, GEO.strut_lever_point, GEO.lever_length
    top_x, top_y = GEO.strut_top
    length0 = float(GEO.strut_length(GEO.lever_angle))
    surface = g._ground() + GEO.wheel_radius
    # runner: origin = c.g. (it does not turn); lever: origin at the pivot, c.g. at lc
    xb, yb, vxb, vyb = 0.03, -0.05, 0.4, -1.7
    al, wl, vxl, vyl = GEO.lever_angle + 0.08, 1.3, -0.25, -1.5
    body, lever = np.zeros(B.SIZE), np.zeros(B.SIZE)
    body[[B.X, B.Y, B.ORIGIN_X, B.ORIGIN_Y, B.VX, B.VY]] = xb, yb, xb, yb, vxb, vyb
    ox, oy = 0.02, -0.07                          # the lever's pivot, away from the runner's
    cgx, cgy = ox + math.cos(al) * lc, oy + math.sin(al) * lc
    lever[[B.X, B.Y, B.ORIGIN_X, B.ORIGIN_Y, B.VX, B.VY, B.ANGLE, B.OMEGA]] = (
        cgx, cgy, ox, oy, vxl, vyl, al, wl)
    p = np.array([1, dt, 1, surface, lc, top_x, top_y, pin, pin - lc, la, length0])
    seen = []

    def step(space, h):
        seen.append((body[[B.FX, B.FY]].copy(), lever[[B.FX, B.FY, B.TORQUE]].copy(), h))

    out = np.zeros((6, 2))
    ta._scene_loop(body, lever, out, p, tuple(g.strut.kernel_params()),
                   tuple(tyre.kernel_params()), step, 0)
    assert len(seen) == 1 and seen[0][2] == dt

    def pins(h):
        """The runner's top pin and the lever's pin with both bodies moved on by h [s]."""
        a = (xb + vxb * h + top_x, yb + vyb * h + top_y)
        rx, ry = _rot(al + wl * h, pin - lc)
        return a, (cgx + vxl * h + rx, cgy + vyl * h + ry)

    def distance(h):
        a, b = pins(h)
        return math.hypot(b[0] - a[0], b[1] - a[1])

    e = 1e-6
    rate = -(distance(e) - distance(-e)) / (2 * e)   # stroke rate: the pins closing
    (a1, b1), d1 = pins(dt), distance(dt)
    fs = float(g.strut.force(length0 - d1, rate))
    ux, uy = (b1[0] - a1[0]) / d1, (b1[1] - a1[1]) / d1
    axle_x, axle_y = ox + math.cos(al) * la, oy + math.sin(al) * la
    ft = float(tyre.force(surface - axle_y))
    assert surface - axle_y > 0.01 and ft > 0 and abs(fs) > 1e3 and abs(rate) > 0.1
    assert out[5, 0] == pytest.approx(fs, rel=1e-9)
    assert out[4, 0] == pytest.approx(ft, rel=1e-12)
    f_body, f_lever, _ = seen[0]
    np.testing.assert_allclose(f_body, [-fs * ux, -fs * uy], rtol=1e-9)
    np.testing.assert_allclose(f_lever[:2], [fs * ux, ft + fs * uy], rtol=1e-9)
    # the moment about the lever's c.g.: the tyre's at the axle, the strut's at its moved pin
    torque = (axle_x - cgx) * ft + ((b1[0] - cgx - vxl * dt) * fs * uy
                                    - (b1[1] - cgy - vyl * dt) * fs * ux)
    assert f_lever[2] == pytest.approx(torque, rel=1e-9)
    # the recorded state is the one before the step
    np.testing.assert_array_equal(out[:4, 0], [yb, vyb, al, wl])


def test_run_pymunk_runs_the_compiled_loop_where_numba_is_importable(monkeypatch):
    """The speed path is taken: with numba importable, the drop runs the compiled kernel
    (its output is the Python loop's bit for bit: test_trailing_arm)."""
    from lgmodels.sim import integrate

    if not integrate.AVAILABLE:
        pytest.skip("numba is not importable")
    from lgmodels.sim import _trailing_arm_jit as jit

    calls = []
    kernel = jit.loop_kernel

    def counted(*args):
        calls.append(args[3][0])
        return kernel(*args)

    monkeypatch.setattr(jit, "loop_kernel", counted)
    r = gear(duration=0.01).run_pymunk()
    assert calls == [100.0] and len(r.time) == 101


def test_the_result_of_a_hand_free_fall():
    """LinkageResult on a hand series: the runner falls freely from 5 cm below its touchdown
    height while the lever turns at a constant rate. Gravity's work is m g Δy of both c.g.s,
    the acceleration the free fall's -g, the kinetic energy that of the c.g. velocities
    (finite differences of the c.g. positions), the stored energies the strut's and the
    tyre's laws by hand, named as the audit reads them."""
    k, f0, kt = 4.3e5, 1.4e4, 9e5
    g = gear(strut=LinearStrut(k, 2.2e5, stroke_max=0.15, preload=f0), tyre=Tyre.linear(kt))
    m_l, lc, i_c = g.lever_inertia
    grav, v0, y0, w0 = g.gravity, -1.1, -0.05, 5.0
    t = np.linspace(0.0, 0.03, 31)
    y, vy = y0 + v0 * t - 0.5 * grav * t**2, v0 - grav * t
    phi, w = GEO.lever_angle + w0 * t, np.full_like(t, w0)
    f_t, f_s = np.full_like(t, 1.0), np.full_like(t, 2.0)
    r = ta.LinkageResult._build(g, "hand", t, y, vy, phi, w, f_t, f_s)
    # gravity: m g times the fall of each c.g. (the lever's also drops lc Δsin φ)
    drop = y0 - y
    lever_drop = drop + lc * (math.sin(phi[0]) - np.sin(phi))
    np.testing.assert_allclose(r.audit.work_gravity, grav * (g.mass * drop + m_l * lever_drop),
                               rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(r.acceleration, -grav, rtol=1e-9)
    # kinetic: the lever's c.g. velocity by central differences of its position
    h = 1e-7
    cg = lambda tt: (lc * np.cos(GEO.lever_angle + w0 * tt),
                     y0 + v0 * tt - 0.5 * grav * tt**2 + lc * np.sin(GEO.lever_angle + w0 * tt))
    (xp, yp), (xm, ym) = cg(t + h), cg(t - h)
    vcx, vcy = (xp - xm) / (2 * h), (yp - ym) / (2 * h)
    kin = 0.5 * g.mass * vy**2 + 0.5 * m_l * (vcx**2 + vcy**2) + 0.5 * i_c * w0**2
    np.testing.assert_allclose(r.audit.kinetic, kin, rtol=1e-7)
    # the stroke and the stored energies by hand (linear strut and tyre, no stop reached)
    stroke = float(GEO.strut_length(GEO.lever_angle)) - GEO.strut_length(phi)
    assert 0.01 < stroke[-1] < 0.15
    deflection = g._ground() + GEO.wheel_radius - (y + GEO.lever_length * np.sin(phi))
    assert deflection.min() > 0.01
    assert sorted(r.audit.stored) == ["strut", "tyre"]
    assert list(r.audit.dissipated) == ["strut"]
    np.testing.assert_allclose(r.audit.stored["strut"], f0 * stroke + 0.5 * k * stroke**2,
                               rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(r.audit.stored["tyre"],
                               0.5 * kt * np.clip(deflection, 0.0, None) ** 2, atol=1e-9)
    assert {"stored_strut_J", "stored_tyre_J", "dissipated_strut_J"} <= set(r.audit.final())
    np.testing.assert_array_equal(r.audit.time, t)
    np.testing.assert_array_equal(r.stroke, stroke)
