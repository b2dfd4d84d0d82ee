import dataclasses
import math

import numpy as np
import pytest

from lgmodels.components import LinearStrut, Tyre
from lgmodels.sim.result import SimulationResult
from lgmodels.components.trailing_arm import TrailingArmGeometry
from lgmodels.sim.trailing_arm import TrailingArmGear

GEO = TrailingArmGeometry(0.55, math.radians(-45), 0.37, (-0.1, 0.6), 0.36)


def gear(**kw):
    base = dict(geometry=GEO, strut=LinearStrut(4.3e5, 2.2e5, stroke_max=0.15, preload=1.4e4,
                                                stop_stiffness=1e7, stop_damping=1e5),
                tyre=Tyre.linear(9e5), mass=2338.0, lever_mass=30.0, wheel_mass=60.0,
                sink_speed=2.13, duration=0.4)
    return TrailingArmGear(**{**base, **kw})


def test_geometry_derivative_and_motion_ratio():
    phi = GEO.lever_angle
    h = 1e-7
    num = (GEO.strut_length(phi + h) - GEO.strut_length(phi - h)) / (2 * h)
    assert GEO.dl_dphi(phi) == pytest.approx(num, rel=1e-6)
    # ds/dy by finite differences of stroke over axle height
    dy = GEO.lever_length * (math.sin(phi + h) - math.sin(phi - h))
    ds = -(GEO.strut_length(phi + h) - GEO.strut_length(phi - h))
    assert GEO.motion_ratio() == pytest.approx(ds / dy, rel=1e-6)


def test_pymunk_matches_the_scipy_reference_at_the_default_step():
    """pymunk is first order in dt = 1e-4 s. Measured (14 Dec 2026): peak force 7.6e-4,
    stroke 8.8e-5, history 9.4e-4 of the peak, audit 8.1e-4 (pymunk) and 1.8e-7 (scipy,
    rtol 1e-9); each band is two to six times that. A dropped energy term or a lever
    of the wrong length moves these by per cents."""
    g = gear()
    pm, ref = g.run_pymunk(), g.run_reference()
    assert pm.peak_wheel_force == pytest.approx(ref.peak_wheel_force, rel=2e-3)
    assert pm.max_stroke == pytest.approx(ref.max_stroke, rel=5e-4)
    assert pm.audit.rel_error < 2e-3
    assert ref.audit.rel_error < 1e-6
    # the whole time history, not only the peak
    assert np.max(np.abs(pm.wheel_force - ref.wheel_force)) < 3e-3 * ref.peak_wheel_force


def test_forty_parallel_elements_equal_one():
    one = gear().run_pymunk()
    forty = gear(elements=40).run_pymunk()
    np.testing.assert_allclose(forty.wheel_force, one.wheel_force, rtol=1e-9, atol=1e-6)


def test_results_table_events_and_plot():
    r = gear().run_reference()
    df = r.to_dataframe()
    assert {"time_s", "wheel_force_N", "stroke_m", "mass_acceleration_m_s2"} <= set(df.columns)
    assert [e.name for e in r.events][0] == "touchdown"
    assert len(r.plot().axes) == 4
    assert isinstance(r, SimulationResult)
    p = r.peaks
    # refined between samples: at least the grid maximum, and within a step of it
    assert p["wheel_force"].value >= r.peak_wheel_force
    assert p["wheel_force"].value == pytest.approx(r.peak_wheel_force, rel=1e-4)
    assert abs(p["stroke"].time - r.time[np.argmax(r.stroke)]) <= r.gear.dt
    assert p["stroke"].unit == "m"


def test_bad_inputs_are_named():
    with pytest.raises(ValueError, match=r"dt = 0.01 \[s\] is too large"):
        gear(dt=1e-2).run_pymunk()
    with pytest.raises(ValueError, match="coincide"):
        TrailingArmGeometry(0.55, -0.5, 0.3, (0.3 * math.cos(-0.5), 0.3 * math.sin(-0.5)), 0.36)
    with pytest.raises(ValueError, match="not reached before the lever"):
        gear(strut=LinearStrut(4.3e5, 2.2e5, stroke_max=0.5))
    with pytest.raises(ValueError, match=r"lever_length = 0.0 \[m\]"):
        dataclasses.replace(GEO, lever_length=0.0)
    with pytest.raises(ValueError, match="elements"):
        gear(elements=0)


def test_an_oleo_strut_in_the_linkage_matches_the_reference():
    from lgmodels.components import GasSpring, OleoStrut, Orifice

    gas = GasSpring(p0=50e5, v0=0.004, area=2.8e-3, n=1.3)
    strut = OleoStrut.simple(gas, Orifice(3e-5), stroke_max=0.15, stop_stiffness=1e7,
                             stop_damping=1e5)
    g = gear(strut=strut)
    pm, ref = g.run_pymunk(), g.run_reference()
    # measured 6.7e-4 (peak), 2.1e-4 (stroke), 2.9e-3 (pymunk audit): bands 2 to 5 times that
    assert pm.peak_wheel_force == pytest.approx(ref.peak_wheel_force, rel=2e-3)
    assert pm.max_stroke == pytest.approx(ref.max_stroke, rel=1e-3)
    assert pm.audit.rel_error < 6e-3


def _spring_callback_run(g):
    """Reference: the strut as pymunk's ``DampedSpring`` with the whole law in ``force_func``.

    DESIGN.md's checklist form (zero built-in stiffness and damping, the strut rate
    read once before each step with pymunk's own ``velocity_at_world_point``), with
    pymunk's public API only; returns the wheel and strut forces of each step.
    """
    from lgmodels.sim import _pymunk as pm
    from lgmodels.sim import trailing_arm as ta

    sc = ta._build_scene(g)
    body, lever = sorted(sc.space.bodies, key=lambda b: b.mass != g.mass)
    geo, strut, rate, force = g.geometry, g.strut, [0.0], [0.0]
    surface = g._ground() + geo.wheel_radius

    def force_func(spring, dist):
        f = float(strut.force(sc.length0 - dist, rate[0]))
        force[0] += f
        return f

    pm.strut_spring(sc.space, body, lever, geo.strut_top, (geo.strut_lever_point, 0.0),
                    sc.length0, force_func)
    wheel, strut_force = [], []
    for _ in range(int(round(g.duration / g.dt))):
        top = body.local_to_world(geo.strut_top)
        pin = lever.local_to_world((geo.strut_lever_point, 0.0))
        axle = lever.local_to_world((geo.lever_length, 0.0))
        d = pin - top
        rate[0] = -(lever.velocity_at_world_point(pin) - body.velocity_at_world_point(top)).dot(
            d) / d.length
        ft = float(g.tyre.force(surface - axle.y))
        lever.apply_force_at_world_point((0.0, ft), axle)
        force[0] = 0.0
        sc.space.step(g.dt)
        wheel.append(ft)
        strut_force.append(force[0])
    return np.array(wheel), np.array(strut_force)


def test_the_strut_force_pair_equals_pymunks_spring_with_the_law_in_force_func():
    g = gear(duration=0.25)
    wheel, strut_force = _spring_callback_run(g)
    r = g.run_pymunk()
    assert r.strut_force.max() > 1e5 and r.stroke.max() > 0.05     # a real compression
    np.testing.assert_allclose(r.wheel_force[:-1], wheel, rtol=1e-9, atol=1e-6)
    np.testing.assert_allclose(r.strut_force[:-1], strut_force, rtol=1e-9, atol=1e-6)


def test_body_struct_is_the_live_body_and_its_fallback_agrees():
    from lgmodels.sim import _pymunk as pm

    space = pm.new_space(9.81, iterations=10)
    b = pm.add_body(space, 2.0, 0.5, (1.0, 2.0), (0.3, -0.4), angle=0.2,
                    center_of_gravity=(0.1, 0.05))
    b.angular_velocity = 0.7
    view, slow, B = pm.body_struct(b), pm._BodyProperties(b), pm.BODY
    assert isinstance(view, memoryview)                  # pymunk 7.4: the in-place path
    cg = b.local_to_world(b.center_of_gravity)
    for i, value in ((B.ANGLE, 0.2), (B.ORIGIN_X, 1.0), (B.ORIGIN_Y, 2.0), (B.VX, 0.3),
                     (B.VY, -0.4), (B.OMEGA, 0.7), (B.X, cg.x), (B.Y, cg.y), (B.MASS, 2.0)):
        assert view[i] == pytest.approx(value, rel=1e-15)
        assert slow[i] == pytest.approx(value, rel=1e-15)
    view[B.FX], slow[B.FY], view[B.TORQUE] = 3.0, -4.0, 0.5
    assert tuple(b.force) == (3.0, -4.0) and b.torque == 0.5
    step = pm.native_step(space)
    x0, y0, w0 = view[B.X], view[B.Y], view[B.OMEGA]
    vx, vy, a0 = view[B.VX], view[B.VY], view[B.ANGLE]
    step(1e-3)
    # pymunk moves the bodies first, by the velocities of the state before the step
    # (no bias velocities without shapes): what the strut's new length is taken from
    assert (view[B.X], view[B.Y], view[B.ANGLE]) == (x0 + vx * 1e-3, y0 + vy * 1e-3, a0 + w0 * 1e-3)
    assert view[B.OMEGA] == pytest.approx(w0 + 0.5 / 0.5 * 1e-3, rel=1e-12)
    assert b.torque == 0.0 and view[B.TORQUE] == 0.0     # the step cleared the loads
    with pytest.raises(IndexError, match="read-only"):
        slow[B.VX] = 1.0


def test_the_public_property_fallback_gives_the_same_drop(monkeypatch):
    from lgmodels.sim import _pymunk as pm

    g = gear(duration=0.15)
    fast = g.run_pymunk()
    monkeypatch.setattr(pm, "_struct_view", lambda body: None)
    monkeypatch.setattr(pm, "native_step", lambda space: space.step)
    slow = g.run_pymunk()
    np.testing.assert_allclose(slow.wheel_force, fast.wheel_force, rtol=1e-9, atol=1e-6)
    np.testing.assert_allclose(slow.stroke, fast.stroke, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("elements", [1, 40])
def test_the_compiled_step_loop_is_the_python_loop(monkeypatch, elements):
    """The compiled scene loop (numba, pymunk's C step on the cpBody memory) gives the Python
    loop's time series bit for bit: one source, two paths."""
    from lgmodels.sim import integrate
    from lgmodels.sim import trailing_arm as ta

    if not integrate.AVAILABLE:
        pytest.skip("numba is not importable")
    g = gear(elements=elements)
    assert ta._compiled_loop(ta._build_scene(g)) is not None
    compiled = g.run_pymunk()
    monkeypatch.setattr(ta, "_compiled_loop", lambda sc: None)
    python = g.run_pymunk()
    for name in ("y", "vy", "phi", "omega", "wheel_force", "strut_force"):
        np.testing.assert_array_equal(getattr(compiled, name), getattr(python, name))
