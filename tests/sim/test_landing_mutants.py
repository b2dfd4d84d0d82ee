"""Planar-landing checks the energy audit cannot make (issue 16): the root stress by
hand from the leg's own series, and the audit's named terms."""

import math

import numpy as np
import pytest

from lgmodels.components import GearLeg, Tyre, Wheel
from lgmodels.sim.landing import LegSeries
from lgmodels.units import g0
from tests.sim.test_landing import landing, leg


def test_leg_root_stress_is_axial_plus_bending_by_hand():
    """F_ax / A + |F_cross| l / Z on a series with no window (peak from the grid, refined by
    the parabola): 2e3 N over 4e-4 m^2 is 5 MPa, 300 N at 0.3 m over 1e-6 m^3 is 90 MPa."""
    t = np.array([0.0, 0.1, 0.2, 0.3])
    leg = LegSeries(time=t, stroke=np.zeros(4), axial_force=np.array([0.0, 1e3, 2e3, 0.0]),
                    cross_force=np.array([0.0, -150.0, -300.0, 0.0]), tyre_force=np.zeros(4),
                    drag=np.zeros(4), exposed_length=np.array([0.35, 0.33, 0.3, 0.35]),
                    tyre_deflection=np.zeros(4))
    stress = leg.axial_force / 4e-4 + np.abs(leg.cross_force) * leg.exposed_length / 1e-6
    assert stress[2] == pytest.approx(5e6 + 90e6, rel=1e-14)
    # the parabola through the three samples around the grid maximum
    y0, y1, y2 = stress[1:4]
    a, b = (y0 - 2 * y1 + y2) / (2 * 0.01), (y2 - y0) / (2 * 0.1)
    expected = y1 - b * b / (4 * a)
    assert leg.peak_stress(4e-4, 1e-6) == pytest.approx(expected, rel=1e-12)
    assert leg.peak("root stress", lambda s: s.axial_force, "N").unit == "N"


def test_landing_audit_names_its_terms_and_the_horizontal_position():
    res = landing().run()
    assert set(res.audit.dissipated) == {"dampers", "tyre_slip"}
    assert all(res.audit.dissipated[k][-1] > 0.0 for k in ("dampers", "tyre_slip"))
    assert res.audit.time is res.time or np.array_equal(res.audit.time, res.time)
    # the airframe runs forward at about its 30 m/s: x is its own row, not the height's
    assert res.x[0] == 0.0 and res.x[-1] == pytest.approx(30.0 * res.time[-1], rel=0.05)
    assert not np.allclose(res.x, res.z)


@pytest.mark.parametrize("compiled", [True, False])
def test_rhs_function_hand_values_at_a_deflected_state(compiled, monkeypatch):
    """The right-hand side the LSODA path integrates (compiled, or the Python fallback) at a
    state off every special point: one vertical leg 1 m behind the c.g. (x_a = -1, z_a = -0.3,
    length 0.35, wheel radius 0.12), stroke 0.02 m, tyre deflected 0.01 m, the wheel turning at
    90 % of rolling speed, a 400 N strut preload, lift 2000 N, sinking at 1.5 m/s.

    By hand: axle height z_a - (0.35 - 0.02) = -0.63 m, so z = 0.12 + 0.63 - 0.01 = 0.74 m;
    tyre force F_t = 2e5 * 0.01 = 2000 N; on the vertical axis (d = (0, -1)) the axial force is
    F_t = 2000 N against the spring's 400 + 5e4 * 0.02 = 1400 N, so the stroke rate is
    600 / 2000 = 0.3 m/s and the damper takes 600 * 0.3 = 180 W; vertical acceleration
    (2000 + 2000) / 300 - g; the lift does 2000 * (-1.5) = -3000 W; drag D from the Magic
    Formula at the slip ratio 0.1 decelerates the airframe (-D/m), spins the wheel up
    (D r / I) and pitches it by (x F_t + z D) / I_y = (-2000 - 0.63 D) / 250."""
    from lgmodels.components import LinearStrut
    from lgmodels.laws.tyre import magic_formula_friction, slip_ratio
    from lgmodels.sim import integrate
    from lgmodels.units import g0

    if compiled and not integrate.AVAILABLE:
        pytest.skip("numba is not importable")
    if not compiled:
        monkeypatch.setattr(integrate, "available", lambda: False)
    strut = LinearStrut(5e4, 2e3, stroke_max=0.15, preload=400.0)
    one = GearLeg(strut, Tyre.linear(2e5), Wheel(0.12, 0.01), attach=(-1.0, -0.3), length=0.35)
    model = landing(legs=(("main", one),), pitch=0.0)
    omega = 0.9 * 30.0 / 0.12
    y = [0.0, 0.74, 0.0, 30.0, -1.5, 0.0, 0.02, omega, 0.0, 0.0, 0.0]
    dy = np.asarray(model.rhs_function()(0.0, y), dtype=float)
    w = one.wheel
    drag = magic_formula_friction(slip_ratio(30.0, omega, 0.12), w.mu_peak, w.shape,
                                  w.stiffness) * 2000.0
    assert drag > 100.0          # a real drag: the slip terms are not zero
    v_slip = 30.0 - omega * 0.12
    expected = [30.0, -1.5, 0.0, -drag / 300.0, 4000.0 / 300.0 - g0,
                (-1.0 * 2000.0 - 0.63 * drag) / 250.0, 0.3, drag * 0.12 / 0.01,
                180.0, drag * v_slip, -3000.0]
    np.testing.assert_allclose(dy, expected, rtol=1e-9, atol=1e-9)


def test_lsoda_fallback_resolves_touchdown_and_peaks_between_samples(monkeypatch):
    """Without numba, run() integrates with LSODA and its result re-integrates between the
    samples around a peak or a touchdown: sampled every 1 ms it must give what the same
    fallback sampled every 20 us gives. Measured: the nose touchdown 1.5e-8 s from it
    (the 1 ms grid alone: 6.5e-6 s), the root-stress peaks 4.9e-4 and 2.7e-4 from it
    (the grid's parabola alone: 1.0e-2 and 3.8e-2, the stress has a kink at |F_cross| = 0)."""
    from lgmodels.sim import integrate

    monkeypatch.setattr(integrate, "available", lambda: False)
    coarse = landing(output_step=1e-3, duration=0.2).run()
    fine = landing(output_step=2e-5, duration=0.2).run()
    assert coarse.solution is None and fine.solution is None          # the LSODA path
    assert coarse.touchdown_time("nose") == pytest.approx(fine.touchdown_time("nose"), abs=2e-7)
    for name in ("main", "nose"):
        assert coarse.legs[name].peak_stress(4e-4, 1e-6) == pytest.approx(
            fine.legs[name].peak_stress(4e-4, 1e-6), rel=2e-3)


def test_landing_series_hand_values_raked_leg_in_its_bump_stop():
    """landing_series at one state off the special points: a leg raked 20 deg (axis
    d = (sin 20, -cos 20)), 0.01 m into its bump stop (stroke 0.16, stroke_max 0.15, stop
    1e6 N/m), a 400 N preload, two power-law tyres (9 kN at 0.05 m each, m = 1.5) deflected
    0.02 m, the wheel slipping, pitching at 0.2 rad/s.

    By hand: exposed length 0.35 - 0.16 = 0.19 m; axle height z_a + 0.19 d_z; tyre force
    2 * 9000 (0.02/0.05)^1.5; on the strut axis f_t (-d_z) + D d_x, across it D d_z + f_t d_x;
    strut energy F_0 s + k s^2/2 + k_stop 0.01^2/2; tyre energy F delta / (m + 1);
    kinetic energy of the airframe (translation and pitch) and the wheel."""
    from lgmodels.components import LinearStrut
    from lgmodels.laws.tyre import magic_formula_friction, slip_ratio
    from lgmodels.sim.landing import LEG_SERIES, landing_series

    rake = math.radians(20.0)
    strut = LinearStrut(5e4, 2e3, stroke_max=0.15, preload=400.0, stop_stiffness=1e6)
    tyre = Tyre(rated_load=9000.0, rated_deflection=0.05, exponent=1.5, count=2)
    one = GearLeg(strut, tyre, Wheel(0.12, 0.01), attach=(-1.0, -0.3), length=0.35,
                  angle=rake)
    model = landing(legs=(("main", one),), pitch=0.0)
    dx, dz = math.sin(rake), -math.cos(rake)
    s, vx, vz, q, omega = 0.16, 30.0, -1.5, 0.2, 200.0
    rz = -0.3 + (0.35 - s) * dz
    z = 0.12 - rz - 0.02
    y = [0.0, z, 0.0, vx, vz, q, s, omega, 0.0, 0.0, 0.0]
    p, legs = model._kernel_params()
    out = [None] * (len(LEG_SERIES) + 1)
    landing_series(y, p, legs, out)
    f_t = 2 * 9000.0 * (0.02 / 0.05) ** 1.5
    w = one.wheel
    drag = magic_formula_friction(slip_ratio(vx - q * rz, omega, 0.12), w.mu_peak, w.shape,
                                  w.stiffness) * f_t
    assert abs(drag) > 100.0
    expected = [s, drag * dx - f_t * dz, drag * dz + f_t * dx, f_t, drag, 0.19, 0.02,
                400.0 * s + 0.5 * 5e4 * s * s + 0.5 * 1e6 * 0.01 ** 2,
                f_t * 0.02 / 2.5,
                0.5 * 300.0 * (vx * vx + vz * vz) + 0.5 * 250.0 * q * q + 0.5 * 0.01 * omega ** 2]
    np.testing.assert_allclose(out, expected, rtol=1e-9)


def test_lift_law_applies_at_a_negative_touchdown_angle_of_attack():
    """A nose-down touchdown (pitch -0.1 rad, sinking 2 m/s at 30 m/s: alpha_td = -0.1 +
    atan(2/30) = -0.033 rad) with the zero-lift angle at -0.2 rad: the law is on although
    alpha_td < 0. With the legs 1 m above the ground (no leg force) at pitch 0.05 rad, vx 30,
    vz -1 m/s: alpha = 0.05 + atan(1/30), L = 2000 (alpha + 0.2)/(alpha_td + 0.2) = 3.4 kN, so
    vz' = L/m - g; the pitch, the strokes and the wheels feel nothing."""
    # nose down: the nose leg touches first (the first leg is the one that touches at t = 0)
    one = landing(pitch=-0.1, lift_zero_aoa=-0.2,
                  legs=(("nose", leg(0.5)), ("main", leg(-1.0))))
    a_td = -0.1 + math.atan(2.0 / 30.0)
    assert one.touchdown_aoa == pytest.approx(a_td, rel=1e-12) and a_td < 0.0
    y = list(one._initial_state())
    y[1] += 1.0                                   # 1 m up: every tyre in the air
    y[2], y[3], y[4] = 0.05, 30.0, -1.0
    alpha = 0.05 + math.atan(1.0 / 30.0)
    lift = 2000.0 * (alpha + 0.2) / (a_td + 0.2)
    dy = np.asarray(one.rhs_function()(0.1, y), float)
    assert lift > 3e3
    assert dy[4] == pytest.approx(lift / 300.0 - g0, rel=1e-12)
    assert dy[3] == 0.0 and dy[5] == 0.0


def test_a_level_touchdown_puts_both_legs_down_at_once():
    """At zero pitch both legs (the same length at the same attachment height) touch at
    t = 0: a leg exactly on the ground is not below it."""
    res = landing(pitch=0.0, duration=0.05).run()
    assert res.touchdown_time("main") == 0.0 and res.touchdown_time("nose") == 0.0
    assert res.legs["main"].tyre_force[0] == 0.0 and res.legs["nose"].tyre_force[0] == 0.0


def test_result_pitch_and_sink_speed_are_their_own_state_rows():
    """The result's pitch starts at the landing's pitch (5 deg) and its vertical speed at the
    sink speed (-2 m/s; vx is 30 m/s and the pitch rate 0 there), and vz is the derivative of
    z: against central differences of the samples (1e-3 s apart over 0.3 s: measured 2e-4
    m/s apart, the tolerance 2e-3 m/s, while vz changes by 3 m/s)."""
    res = landing(duration=0.3, output_step=1e-3).run()
    assert res.pitch[0] == pytest.approx(math.radians(5), rel=1e-12)
    assert res.vz[0] == pytest.approx(-2.0, rel=1e-12)
    np.testing.assert_array_equal(res.pitch, res.states[2])
    dz = np.gradient(res.z, res.time)
    np.testing.assert_allclose(res.vz[1:-1], dz[1:-1], atol=2e-3)
    assert np.ptp(res.vz) > 1.0
