import dataclasses

import numpy as np
import pytest

from lgmodels import units as u
from lgmodels.components.crash_gear import ConstantCrush, GearSpring, GearState, TwoStageCrashGear
from lgmodels.laws.rotation import (euler_rigid_body, quat_derivative, quat_from_axis_angle,
                                    quat_to_matrix)
from lgmodels.sim.crash import RigidCrash
from lgmodels.sim.result import SimulationResult

M = 1000.0
J = np.diag([500.0, 2000.0, 1800.0])


def crash(gears, **kw):
    base = dict(mass=M, inertia=J, gears=gears, lower_surface=np.array([[0.0, 0.0, -0.5]]),
                points={"cg": (0.0, 0.0, 0.0), "nose": (2.0, 0.0, 0.0)},
                attitude=np.array([1.0, 0.0, 0.0, 0.0]), velocity=(0.0, 0.0, -5.0),
                omega=(0.0, 0.0, 0.0), height=1.0, duration=0.3, dt=1e-4)
    return RigidCrash(**{**base, **kw})


def centre_crush(force=30e3, stroke=0.6):
    return GearSpring("centre", (0.0, 0.0, -0.2), (0.0, 0.0, -1.0), 0.8, ConstantCrush(force, stroke))


def test_constant_crush_under_the_cg_matches_the_closed_form():
    # a vertical drop on one constant-force column: decelerates at F/m - g until contact
    res = crash((centre_crush(stroke=0.7),), lower_surface=np.array([[0.0, 0.0, -0.2]])).run()
    a = 30e3 / M - u.g0
    t = res.time
    # the force switches on at t = 0, inside the first Runge-Kutta step: an O(a dt) offset
    before_stop = t < 5.0 / a - 2e-4
    assert before_stop.sum() > 2000
    np.testing.assert_allclose(res.cg_vertical_velocity[before_stop], -5.0 + a * t[before_stop],
                               atol=a * 1e-4 / 2)
    np.testing.assert_allclose(res.body_rates, 0.0, atol=1e-12)   # no rotation
    # the force switches off and on as the body stops and settles: first-order in dt there
    assert res.audit.rel_error < 1e-4
    # no fuselage contact: the column stops the body after 0.62 m (12.5 kJ / 20.2 kN), within its
    # 0.7 m stroke and above the 0.8 m belly clearance
    assert not res.reached_fuselage_contact
    assert "no fuselage contact" in [e.name for e in res.events]


def test_crush_column_does_not_push_on_rebound():
    # zero gravity: the column stops the body after m v^2 / (2 F) and then holds nothing; an
    # elastic column would throw it back up. Closed form: v = -v0 + F t / m until t = m v0 / F,
    # then v = 0 and the stroke stays at its maximum
    v0, force = 5.0, 30e3
    res = crash((centre_crush(force=force, stroke=0.7),), gravity=0.0, duration=0.5,
                lower_surface=np.zeros((0, 3))).run()
    t_stop = M * v0 / force
    vz = res.cg_vertical_velocity
    before = res.time < t_stop - 2e-4
    # bands (measured 14 Dec 2026, dt = 1e-4 s): velocity 5e-4 m/s (the fixed step's lag),
    # 8e-14 m/s at rest, stroke 8.3e-5 m of 0.417 m, work and audit 2e-8; a column that
    # pushed on rebound would throw the body back at metres per second
    np.testing.assert_allclose(vz[before], -v0 + force / M * res.time[before], atol=1e-3)
    after = res.time > t_stop + 2e-4
    assert after.sum() > 3000
    assert np.max(np.abs(vz[after])) < 1e-9
    np.testing.assert_allclose(res.gear_stroke[after, 0], M * v0**2 / (2 * force) + 0.0,
                               atol=2e-4)
    assert np.all(res.gear_force[after, 0] == 0.0)
    np.testing.assert_allclose(res.gear_work("centre")[-1], 0.5 * M * v0**2, rtol=1e-6)
    assert res.audit.rel_error < 1e-6


def test_two_stage_gear_rebounds_on_the_oleo_alone():
    # after the crush the oleo spring throws the body back; the crushed honeycomb stays crushed
    law = TwoStageCrashGear(stiffness=4e5, damping=5e3, oleo_stroke=0.3, pin_force=40e3,
                            crush_force=40e3, crush_stroke=0.4)
    gear = GearSpring("main", (0.0, 0.0, -0.2), (0.0, 0.0, -1.0), 0.8, law)
    res = crash((gear,), velocity=(0.0, 0.0, -6.0), gravity=0.0, duration=0.4,
                lower_surface=np.zeros((0, 3))).run()
    vz = res.cg_vertical_velocity
    rebound = (vz > 0.0) & (res.gear_force[:, 0] > 0.0)
    assert rebound.sum() > 50
    crushed = res.gear_stroke[:, 0] - res.oleo_stroke("main")
    np.testing.assert_allclose(crushed[rebound], crushed[rebound][0], atol=1e-12)
    s_o, f = res.oleo_stroke("main")[rebound], res.gear_force[rebound, 0]
    rate = np.gradient(res.gear_stroke[:, 0], res.time)[rebound]
    # the rate is differentiated from the stroke samples: measured 2.4e-4 relative, 6e-3 N
    # at most (the crush force the honeycomb would add is 40 kN); audit measured 6.7e-9
    np.testing.assert_allclose(f, 4e5 * s_o + 5e3 * rate, rtol=1e-3, atol=0.05)
    assert res.audit.rel_error < 1e-7


def test_free_rotation_conserves_energy_and_momentum():
    # no contact: a tumbling body (asymmetric inertia) keeps |L| and kinetic energy
    res = crash((centre_crush(),), velocity=(0.0, 0.0, 0.0), omega=(0.3, 1.0, 0.5), height=50.0,
                gravity=0.0, duration=2.0, dt=1e-3).run()
    omega = res.body_rates
    ke = 0.5 * np.einsum("ni,ij,nj->n", omega, J, omega)
    h_world = np.einsum("nij,nj->ni", res.rotations, omega @ J)
    assert np.ptp(ke) < 1e-9 * ke[0]
    np.testing.assert_allclose(h_world, np.broadcast_to(h_world[0], h_world.shape), rtol=1e-8,
                               atol=1e-8)
    np.testing.assert_allclose(np.linalg.norm(res.quaternion, axis=1), 1.0, atol=1e-12)


def test_shear_pins_then_crush():
    law = TwoStageCrashGear(stiffness=1e5, damping=2e4, oleo_stroke=0.3, pin_force=60e3,
                            crush_force=50e3, crush_stroke=0.4)
    gear = GearSpring("main", (0.0, 0.0, -0.2), (0.0, 0.0, -1.0), 0.8, law)
    res = crash((gear,), velocity=(0.0, 0.0, -8.0), lower_surface=np.zeros((0, 3))).run()
    names = [e.name for e in res.events]
    assert "main shear pins" in names
    assert res.gear_states[0] == GearState(pins_sheared=True)
    f = res.gear_force[:, 0]
    crushing = (res.cg_vertical_velocity < -1.0) & (np.arange(len(f)) > 5)
    crush_steps = crushing & (f < 55e3)
    assert crush_steps.sum() > 100        # not an empty selection (np.allclose of nothing is True)
    assert np.allclose(f[crush_steps], 50e3, rtol=1e-9)
    assert res.audit.rel_error < 1e-6


def test_right_hand_side_equals_the_numpy_laws_on_random_states():
    rng = np.random.default_rng(7)
    j = np.array([[500.0, 20.0, -30.0], [20.0, 2000.0, 10.0], [-30.0, 10.0, 1800.0]])
    law = TwoStageCrashGear(1e5, 2e4, 0.3, 60e3, 50e3, 0.4)
    gears = (GearSpring("a", (0.5, 0.8, -0.3), (0.0, -0.4, -1.0), 0.9, law),
             GearSpring("b", (-1.5, 0.0, -0.2), (0.1, 0.0, -1.0), 0.7, ConstantCrush(3e4, 0.3)))
    model = crash(gears, inertia=j, lower_surface=np.zeros((0, 3)))
    for _ in range(20):
        q = rng.normal(size=4)
        y = np.concatenate([rng.normal(size=3) * [1, 1, 0.1] + [0, 0, 0.8], q / np.linalg.norm(q),
                            rng.normal(size=3) * 5, rng.normal(size=3), rng.normal(size=2),
                            np.abs(rng.normal(size=2)) * 0.1])
        states = [GearState(pins_sheared=bool(rng.integers(2))), GearState()]
        got = model.derivatives(y, states)
        rot = quat_to_matrix(y[3:7])
        force, moment = np.array([0.0, 0.0, -M * model.gravity]), np.zeros(3)
        for i, ((s, rate), g) in enumerate(zip(model.gear_kinematics(y), gears)):
            f, _ = g.law.force_rate(s, rate, y[15 + i], states[i])
            fvec = -f * (rot @ np.asarray(g.axis))
            force += fvec
            moment += np.cross(g.attach, rot.T @ fvec)
        np.testing.assert_allclose(got[3:7], quat_derivative(y[3:7], y[10:13]), atol=1e-12)
        np.testing.assert_allclose(got[7:10], force / M, rtol=1e-12, atol=1e-9)
        np.testing.assert_allclose(got[10:13], euler_rigid_body(y[10:13], j, np.linalg.inv(j),
                                                                moment), rtol=1e-10, atol=1e-9)


def test_point_velocity_is_rigid_body_kinematics():
    q = quat_from_axis_angle((0, 1, 0), -0.1)
    res = crash((centre_crush(),), attitude=q, omega=(0.0, -0.2, 0.0), duration=0.01).run()
    v_nose = res.point_velocity("nose")[0]
    r = quat_to_matrix(q) @ np.array([2.0, 0.0, 0.0])
    expected = np.array([0.0, 0.0, -5.0]) + np.cross(quat_to_matrix(q) @ np.array([0, -0.2, 0]), r)
    np.testing.assert_allclose(v_nose, expected, atol=1e-12)
    assert res.vertical_velocity_at("nose", 0.0) == pytest.approx(expected[2], abs=1e-12)


def test_result_protocol_and_named_columns():
    soft_stop = GearSpring("centre", (0.0, 0.0, -0.2), (0.0, 0.0, -1.0), 0.8,
                           ConstantCrush(10e3, 0.1, bottom_stiffness=1e5))
    # crushed out after 0.1 m, then the belly (0.25 m above the tyre contact) touches
    res = crash((soft_stop,), velocity=(0.0, 0.0, -8.0),
                lower_surface=np.array([[0.0, 0.0, -0.75]])).run()
    assert isinstance(res, SimulationResult)
    df = res.to_dataframe()
    assert {"time_s", "vz_m_s", "centre_force_N", "centre_stroke_m"} <= set(df.columns)
    peak = res.peaks["centre force"]
    assert peak.unit == "N" and peak.value >= res.gear_force.max() - 1e-6
    names = [e.name for e in res.events]
    assert "centre bottoming" in names and "fuselage contact" in names
    # interpolated between the steps, not the step after
    assert res.time[-2] <= res.fuselage_contact <= res.time[-1]
    with pytest.raises(ValueError, match="gear 'tail'"):
        res.gear_work("tail")


def test_touchdown_is_interpolated_to_zero_stroke():
    res = crash((dataclasses.replace(centre_crush(), length=0.7),), duration=0.05).run()
    # the tyre starts 0.1 m above the plane at 5 m/s, falling: 0.1 = 5 t + g t^2 / 2
    t_touch = (-5.0 + np.sqrt(25.0 + 2 * u.g0 * 0.1)) / u.g0
    assert res.touchdown_times()["centre"] == pytest.approx(t_touch, abs=1e-8)


def test_bad_inputs():
    with pytest.raises(ValueError, match="not positive definite"):
        crash((centre_crush(),), inertia=np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match="symmetric"):
        crash((centre_crush(),), inertia=np.array([[1.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0, 0, 1.0]]))
    with pytest.raises(ValueError, match="below the impact plane"):
        crash((centre_crush(),), height=0.3)
    with pytest.raises(ValueError, match="not a GearSpring"):
        crash(("a gear",))


def test_a_run_without_fuselage_points_ends_at_their_contact_when_they_are_added():
    # a point exerts no force: the run with it is the run without it, cut at its contact
    pts = np.array([[0.0, 0.0, -0.45], [1.0, 0.3, -0.5]])
    gear = GearSpring("centre", (0.0, 0.0, -0.2), (0.0, 0.0, -1.0), 0.8,
                      TwoStageCrashGear(1e5, 2e3, 0.2, 25e3, 30e3, 0.4))
    ref = crash((gear,), lower_surface=pts).run()
    free = crash((gear,), lower_surface=np.zeros((0, 3))).run()
    cut = free.with_lower_surface(pts)
    assert ref.reached_fuselage_contact and len(cut.time) < len(free.time)
    np.testing.assert_array_equal(cut.states, ref.states)
    np.testing.assert_array_equal(cut.gear_force, ref.gear_force)
    assert cut.fuselage_contact == ref.fuselage_contact
    assert cut.contact_point == ref.contact_point
    assert cut.gear_states == ref.gear_states and cut.pin_times == ref.pin_times
    with pytest.raises(ValueError, match="already had lower-surface points"):
        ref.with_lower_surface(pts)


def test_a_run_takes_over_the_steps_of_a_run_whose_extra_gear_was_not_yet_loaded():
    # a calibration's run (the second gear too short to touch) re-used up to its contact
    main = centre_crush(stroke=0.7)
    def side(length):
        return GearSpring("side", (1.0, 0.0, -0.2), (0.0, 0.0, -1.0), length,
                          ConstantCrush(10e3, 0.3))
    probe = crash((main, side(1e-3)), duration=0.05).run()
    model = crash((main, side(0.7)))
    ref = model.run()
    t_touch = ref.touchdown_times()["side"]
    assert 0.01 < t_touch < 0.05
    taken = model.run(start=probe, until=t_touch - model.dt)
    np.testing.assert_array_equal(taken.states, ref.states)
    np.testing.assert_array_equal(taken.gear_force, ref.gear_force)
    assert taken.fuselage_contact == ref.fuselage_contact
    # taking steps past the new gear's contact is caught
    with pytest.raises(ValueError, match="gear forces differ"):
        model.run(start=probe, until=t_touch + 10 * model.dt)
    with pytest.raises(ValueError, match="another initial state"):
        crash((main, side(0.7)), velocity=(0.0, 0.0, -4.0)).run(start=probe, until=0.01)


def test_compiled_integrator_equals_the_same_functions_run_as_python():
    # numba compiles the plain float functions of this module; run as Python they must give
    # the same floats (one source: no hand-copied kernel), shear pins and contact included
    from lgmodels.sim import crash as crash_module
    from lgmodels.sim.integrate import AVAILABLE

    if not AVAILABLE:
        pytest.skip("numba not importable: the Python functions are the only path")
    if not hasattr(crash_module._integrate, "py_func"):
        pytest.skip("NUMBA_DISABLE_JIT: nothing is compiled, the Python functions run")
    law = TwoStageCrashGear(stiffness=1e5, damping=2e4, oleo_stroke=0.3, pin_force=60e3,
                            crush_force=50e3, crush_stroke=0.4, relief_force=7e4)
    gears = (GearSpring("main", (0.3, 0.2, -0.2), (0.0, -0.2, -1.0), 0.8, law),
             GearSpring("nose", (2.0, 0.0, -0.2), (0.0, 0.0, -1.0), 0.7, ConstantCrush(3e4, 0.3)))
    model = crash(gears, velocity=(1.0, 0.0, -8.0), omega=(0.1, -0.3, 0.0), duration=0.2,
                  attitude=quat_from_axis_angle((0, 1, 0), -0.05))
    kinds, table, jac, inv, m, weight = model._packed
    args = (model.initial_state(), 2000, model.dt, kinds, table, jac, inv, m, weight,
            model._surface(), 0, np.zeros((0, 19)), np.zeros((0, 2)))
    compiled = crash_module._integrate(*args)
    python = crash_module._integrate.py_func(*args)
    assert compiled[1][:, 0].max() >= 60e3 and compiled[5][0] >= 0     # the pins sheared
    for a, b in zip(compiled, python):
        np.testing.assert_array_equal(a, b)
