"""Rigid-crash checks at points where the single-gear tests sit on special values
(issue 16): two gears (a second gear's columns), the state at t = 0 read directly."""

import math

import numpy as np
import pytest

from lgmodels.components.crash_gear import ConstantCrush, GearSpring
from lgmodels import units as u
from tests.sim.test_crash import J, M, crash


def two_gears():
    """Two columns of different strength side by side, both loaded from t = 0 + a little."""
    left = GearSpring("left", (0.0, 1.0, -0.2), (0.0, 0.0, -1.0), 0.8, ConstantCrush(20e3, 0.6))
    right = GearSpring("right", (0.0, -1.0, -0.2), (0.0, 0.0, -1.0), 0.8,
                       ConstantCrush(35e3, 0.6))
    return left, right


def test_initial_state_is_the_touchdown_configuration():
    """c.g. above the origin at ``height``, the given attitude, velocity and rates, and
    per gear zero work and zero oleo stroke."""
    q = [math.cos(0.1), 0.0, math.sin(0.1), 0.0]           # 0.2 rad nose up
    c = crash(two_gears(), attitude=np.array(q), velocity=(1.5, -0.5, -5.0),
              omega=(0.1, -0.2, 0.3), height=1.3)
    np.testing.assert_array_equal(
        c.initial_state(),
        [0.0, 0.0, 1.3, *q, 1.5, -0.5, -5.0, 0.1, -0.2, 0.3, 0.0, 0.0, 0.0, 0.0])
    r = c.run()
    np.testing.assert_array_equal(r.cg_position[0], [0.0, 0.0, 1.3])


def test_each_gear_work_is_its_own_force_over_its_own_stroke():
    """gear_work(name) integrates that gear's force over that gear's stroke: against the
    trapezoid rule on the recorded force and stroke (measured within 9e-3 of the work: the
    work is integrated inside each RK4 step, the record is sampled at its ends), band 2e-2.
    The body rolls onto the weaker column, whose work is 1.43 times the other's (measured),
    so a gear reading the other's column is 30 % off; together they absorb the kinetic
    energy lost (measured 7.5e-5)."""
    r = crash(two_gears(), gravity=0.0, duration=0.2, lower_surface=np.zeros((0, 3))).run()
    works = []
    for j, name in enumerate(("left", "right")):
        f, s = r.gear_force[:, j], r.gear_stroke[:, j]
        trapezoid = np.concatenate([[0.0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(s))])
        w = r.gear_work(name)
        assert w[-1] > 1e3
        np.testing.assert_allclose(w, trapezoid, rtol=0, atol=2e-2 * w[-1])
        works.append(w[-1])
    assert works[0] > 1.3 * works[1]
    assert np.sum(works) == pytest.approx(0.5 * M * 25.0 - r.kinetic_energy[-1], rel=1e-3)


def test_gear_kinematics_by_hand_on_a_pitched_rolling_body():
    """A gear off all three axes, the body pitched 0.2 rad and turning about every axis:
    the attachment's ground velocity v + R (w x r), the axis R d, the stroke L - l with
    l = -a_z / d_z the distance along the axis to the plane, and its rate v_a,z / d_z
    (rotation from lgmodels.laws.rotation.quat_to_matrix, not the crash's own)."""
    from lgmodels.laws.rotation import quat_to_matrix

    gear = GearSpring("g", (1.2, -0.7, -0.3), (0.1, 0.2, -1.0), 1.1, ConstantCrush(2e4, 0.5))
    q = np.array([math.cos(0.1), 0.0, math.sin(0.1), 0.0])
    v, w, z = np.array([1.5, -0.5, -5.0]), np.array([0.3, -0.6, 0.9]), 1.0
    c = crash((gear,), attitude=q, velocity=tuple(v), omega=tuple(w), height=z)
    rot = quat_to_matrix(q)
    r, d = np.array(gear.attach), np.array(gear.axis)
    v_a = v + rot @ np.cross(w, r)
    a_z, d_z = z + (rot @ r)[2], (rot @ d)[2]
    stroke, rate = c.gear_kinematics(c.initial_state())[0]
    assert stroke == pytest.approx(1.1 + a_z / d_z, rel=1e-12)
    assert rate == pytest.approx(v_a[2] / d_z, rel=1e-12)


def test_pin_times_are_the_first_step_at_the_pin_force_and_none_for_pins_that_hold():
    """Two gears at 8 m/s (spring 1e5 N/m, damping 2e3 N s/m: 16 kN at touchdown): the front
    one's pins (30 kN) shear at the first step whose gear force reaches 30 kN (the threshold
    is inclusive), well after the first step; the rear one's (1 GN) never do, its pin time is
    None, and only the front gear has a shear-pin event, at its pin time."""
    from lgmodels.components.crash_gear import GearSpring, TwoStageCrashGear
    from tests.sim.test_crash import crash

    def law(pin_force):
        return TwoStageCrashGear(stiffness=1e5, damping=2e3, oleo_stroke=0.3,
                                 pin_force=pin_force, crush_force=50e3, crush_stroke=0.4)

    gears = (GearSpring("front", (0.4, 0.0, -0.2), (0.0, 0.0, -1.0), 0.8, law(30e3)),
             GearSpring("rear", (-0.4, 0.0, -0.2), (0.0, 0.0, -1.0), 0.8, law(1e9)))
    res = crash(gears, velocity=(0.0, 0.0, -8.0), lower_surface=np.zeros((0, 3)),
                duration=0.1).run()
    f = res.gear_force[:, 0]
    first = int(np.flatnonzero(f >= 30e3)[0])
    assert first > 10
    assert res.pin_times[0] == res.time[first] and res.pin_times[1] is None
    pin_events = [e for e in res.events if "shear pins" in e.name]
    assert [e.name for e in pin_events] == ["front shear pins"]
    assert pin_events[0].time == res.time[first]


def test_derivatives_in_general_position_by_hand():
    """One crush column (30 kN) on an axis (0.2, -0.3, -1)/|.| at (0.6, 0.4, -0.2) in body
    axes, the fuselage rolled, pitched and yawed (a unit quaternion off every axis), turning
    at (0.3, -0.5, 0.2) rad/s and moving at (4, -2, -5) m/s: by hand with numpy, the c.g.
    rows are the velocity; the stroke is L - ℓ with ℓ = -(z + (R a)_z)/(R d)_z and its rate
    (v + R (ω × a))_z / (R d)_z; the force -F R d and the body moment a × (-F d) give the
    accelerations (Euler: J ω̇ = M - ω × J ω); the gear's work rate is F (R d) · v_attach. A
    gear whose axis lies level in ground axes does not touch: stroke -1 m, rate 0."""
    from lgmodels.components.crash_gear import GearState
    from lgmodels.laws.rotation import quat_to_matrix

    q = np.array([0.9, 0.2, -0.3, 0.25])
    q /= np.linalg.norm(q)
    a, axis = np.array([0.6, 0.4, -0.2]), np.array([0.2, -0.3, -1.0])
    d = axis / np.linalg.norm(axis)
    gear = GearSpring("g", tuple(a), tuple(axis), 0.8, ConstantCrush(30e3, 0.6))
    model = crash((gear,), attitude=q, height=0.9)
    y = model.initial_state().astype(float)
    v, w = np.array([4.0, -2.0, -5.0]), np.array([0.3, -0.5, 0.2])
    y[7:10], y[10:13] = v, w
    rot = quat_to_matrix(q)
    dw = rot @ d
    y[2] = -0.6 * dw[2] - (rot @ a)[2]                    # the c.g. height at 0.2 m stroke
    ell = -(y[2] + (rot @ a)[2]) / dw[2]
    v_att = v + rot @ np.cross(w, a)
    stroke, rate = 0.8 - ell, v_att[2] / dw[2]
    assert 0.0 < stroke < 0.6 and rate > 0.0                 # crushing
    np.testing.assert_allclose(model.gear_kinematics(y)[0], (stroke, rate), rtol=1e-12)
    out = model.derivatives(y, [GearState()])
    np.testing.assert_allclose(out[0:3], v, rtol=1e-12)
    f_world = np.array([0.0, 0.0, -M * u.g0]) - 30e3 * dw
    np.testing.assert_allclose(out[7:10], f_world / M, rtol=1e-12, atol=1e-9)
    moment = np.cross(a, -30e3 * d)
    jw = J @ w
    np.testing.assert_allclose(out[10:13], np.linalg.solve(J, moment - np.cross(w, jw)),
                               rtol=1e-10, atol=1e-9)
    assert out[13] == pytest.approx(30e3 * dw @ v_att, rel=1e-12)
    level = GearSpring("level", tuple(a), tuple(rot.T @ np.array([1.0, 0.0, 0.0])), 0.8,
                       ConstantCrush(30e3, 0.6))
    flat = crash((level,), attitude=q, height=0.9)
    assert flat.gear_kinematics(y[:13].tolist() + [0.0, 0.0])[0] == (-1.0, 0.0)


def test_each_gear_reads_and_writes_its_own_work_and_oleo_rows():
    """Two two-stage gears in general position (turning, moving sideways), the second one's
    oleo 5 cm in and 123 J of work done (not equal, so rows cannot be swapped unseen): the
    two-gear model's work and oleo rates of each gear are those of a model with that gear
    alone at the same body state, gear work and oleo stroke."""
    from lgmodels.components.crash_gear import GearState, TwoStageCrashGear

    law = TwoStageCrashGear(stiffness=1e5, damping=2e4, oleo_stroke=0.3, pin_force=60e3,
                            crush_force=50e3, crush_stroke=0.4)
    q = np.array([0.98, 0.05, -0.08, 0.15])              # tilted less: both gears touch
    q /= np.linalg.norm(q)
    gears = (GearSpring("a", (0.6, 0.4, -0.2), (0.2, -0.3, -1.0), 0.8, law),
             GearSpring("b", (-0.5, -0.3, -0.2), (-0.1, 0.2, -1.0), 0.8, law))
    both = crash(gears, attitude=q)
    body = both.initial_state()[:13].astype(float)
    body[2], body[7:10], body[10:13] = 0.7, (4.0, -2.0, -5.0), (0.3, -0.5, 0.2)
    work, oleo = (10.0, 123.0), (0.02, 0.05)
    out = both.derivatives(np.concatenate([body, work, oleo]), [GearState(), GearState()])
    assert all(s > 0.0 for s, _ in both.gear_kinematics(np.concatenate([body, work, oleo])))
    for i, g in enumerate(gears):
        alone = crash((g,), attitude=q).derivatives(
            np.concatenate([body, [work[i]], [oleo[i]]]), [GearState()])
        assert out[13 + i] == pytest.approx(alone[13], rel=1e-12)
        assert out[15 + i] == pytest.approx(alone[14], rel=1e-12)
        assert abs(alone[14]) > 1e-3


# -- the integration loop (_integrate): its record, its bounds and its restart ---------------
def test_a_steady_spin_records_the_closed_form_unit_quaternion_every_step():
    """Torque-free spin of a spherical body (J = 1000 I kg m^2: every axis principal) at
    ω = (8, -5, 4) rad/s, |ω| h = 0.1 per step (h = 10 ms): the attitude is the closed form
    q(t) = (cos(|ω| t / 2), sin(|ω| t / 2) ω / |ω|), all four components away from 0 (RK4's
    phase error measured 1.0e-7 after 50 steps, band 1e-6); the recorded quaternion is the
    normalised one, unit to 1e-14 at every step (an RK4 step alone drifts the norm by about
    1.3e-10, measured), and the c.g. flies on at its 1.5 m/s forward speed without gravity."""
    w = np.array([8.0, -5.0, 4.0])
    r = crash((), inertia=np.eye(3) * 1000.0, omega=tuple(w), velocity=(1.5, -0.5, -5.0),
              gravity=0.0, lower_surface=np.zeros((0, 3)), duration=0.5, dt=1e-2).run()
    q = r.quaternion
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, rtol=0, atol=1e-14)
    th = np.linalg.norm(w) * r.time
    closed = np.column_stack([np.cos(th / 2), np.outer(np.sin(th / 2), w / np.linalg.norm(w))])
    np.testing.assert_allclose(q, closed, rtol=0, atol=1e-6)
    np.testing.assert_allclose(r.body_rates, np.broadcast_to(w, r.body_rates.shape), atol=1e-12)
    np.testing.assert_allclose(r.cg_velocity, np.broadcast_to([1.5, -0.5, -5.0], (len(q), 3)),
                               rtol=0, atol=1e-12)


def test_the_recorded_stroke_is_the_hand_stroke_of_each_recorded_state():
    """A gear off every axis on a fuselage rolled, pitched and yawed (no two quaternion
    components equal) and turning: at every recorded step the gear stroke is L - ℓ, with
    ℓ = -(z + (R a)_z) / (R d)_z from that step's state and numpy's rotation
    (lgmodels.laws.rotation.quat_to_matrix; measured equal to 4e-16 m)."""
    from lgmodels.laws.rotation import quat_to_matrix

    q = np.array([0.95, 0.1, -0.2, 0.15])
    q /= np.linalg.norm(q)
    a, axis = np.array([0.6, 0.4, -0.2]), np.array([0.2, -0.3, -1.0])
    d = axis / np.linalg.norm(axis)
    gear = GearSpring("g", tuple(a), tuple(axis), 0.8, ConstantCrush(30e3, 0.6))
    r = crash((gear,), attitude=q, omega=(0.3, -0.5, 0.2), velocity=(4.0, -2.0, -5.0),
              duration=0.05).run()
    assert len(r.time) == 501
    hand = [0.8 + (y[2] + (quat_to_matrix(y[3:7]) @ a)[2]) / (quat_to_matrix(y[3:7]) @ d)[2]
            for y in r.states]
    np.testing.assert_allclose(r.gear_stroke[:, 0], hand, rtol=0, atol=1e-12)
    assert np.ptp(hand) > 0.2                              # the body falls 0.25 m meanwhile


def test_a_run_without_contact_ends_at_its_duration_with_every_step():
    """No fuselage contact (no lower-surface points): the record holds t = 0, h, ..., the
    duration, steps + 1 rows (0.3 s at 1 ms: 301)."""
    r = crash((), lower_surface=np.zeros((0, 3)), duration=0.3, dt=1e-3).run()
    assert len(r.time) == 301 and r.time[-1] == pytest.approx(0.3, rel=1e-12)
    assert not r.reached_fuselage_contact
    np.testing.assert_allclose(r.cg_vertical_velocity, -5.0 - u.g0 * r.time, rtol=1e-12)


def test_a_point_exactly_on_the_plane_is_contact_and_ends_the_run_there():
    """Constant descent at 1 m/s without gravity and h = 0.75 s (h / 6 = 0.125 exact, so
    every RK4 step moves the c.g. by exactly -0.75 m): the lowest point starts 2.25 m up
    and reaches Z = 0 exactly at the third step; the plane itself is contact (as the
    record's own test z <= 0), so the run ends at that step: 4 rows, t = 2.25 s."""
    r = crash((), gravity=0.0, velocity=(0.0, 0.0, -1.0), height=2.75, dt=0.75, duration=7.5,
              lower_surface=np.array([[0.0, 0.0, -0.5]])).run()
    np.testing.assert_array_equal(r.time, [0.0, 0.75, 1.5, 2.25])
    np.testing.assert_array_equal(r.cg_position[:, 2], [2.75, 2.0, 1.25, 0.5])
    assert r.reached_fuselage_contact and r.fuselage_contact == 2.25
    assert r.contact_point == 0


def test_the_recorded_force_after_the_pins_shear_is_the_crush_strength():
    """A two-stage gear at 8 m/s (oleo damping 2e4 N s/m: 160 kN at touchdown, pins at
    60 kN): once the pins have sheared, every recorded step at which the honeycomb goes on
    crushing (stroke - oleo grows to the next step, short of its 0.4 m) records the crush
    strength 50 kN exactly (954 such steps, measured); the law with the pins intact would
    give the oleo's force there, about 160 kN."""
    from lgmodels.components.crash_gear import TwoStageCrashGear

    law = TwoStageCrashGear(stiffness=1e5, damping=2e4, oleo_stroke=0.3, pin_force=60e3,
                            crush_force=50e3, crush_stroke=0.4)
    gear = GearSpring("main", (0.0, 0.0, -0.2), (0.0, 0.0, -1.0), 0.8, law)
    res = crash((gear,), velocity=(0.0, 0.0, -8.0), lower_surface=np.zeros((0, 3))).run()
    f = res.gear_force[:, 0]
    crushed = res.gear_stroke[:, 0] - res.oleo_stroke("main")
    k_pin = int(round(res.pin_times[0] / res.crash.dt))
    step = np.arange(len(f) - 1)
    crushing = (step > k_pin) & (np.diff(crushed) > 1e-9) & (crushed[:-1] < 0.39)
    assert crushing.sum() > 500
    np.testing.assert_array_equal(f[:-1][crushing], 50e3)


def test_a_restart_names_the_first_step_whose_gear_forces_differ():
    """A restart from a run whose second gear was 1 mm long: with that gear 0.9 m long it
    touches at t = 0 (its attachment 0.8 m above the plane), so the forces differ from the
    first step on (t = 0 s); 0.7 m long it first carries load at step 209 (t = 0.0209 s),
    the step the error names when steps past it are taken."""
    main = GearSpring("centre", (0.0, 0.0, -0.2), (0.0, 0.0, -1.0), 0.8, ConstantCrush(30e3, 0.7))

    def side(length):
        return GearSpring("side", (1.0, 0.0, -0.2), (0.0, 0.0, -1.0), length,
                          ConstantCrush(10e3, 0.3))

    probe = crash((main, side(1e-3)), duration=0.05).run()
    with pytest.raises(ValueError, match=r"differ from the start run at t = 0 s "):
        crash((main, side(0.9))).run(start=probe, until=0.02)
    model = crash((main, side(0.7)))
    first = int(np.flatnonzero(model.run().gear_force[:, 1] > 0.0)[0])
    assert first == 209
    with pytest.raises(ValueError, match=r"differ from the start run at t = 0\.0209 s "):
        model.run(start=probe, until=0.03)
