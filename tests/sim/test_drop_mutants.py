"""Drop checks that do not close by construction (issue 16): the free-fall state at
touchdown read directly, and the linear closed form through the whole event.

The energy audit integrates the strut's dissipation from the force it checks, so it
closes whatever the force law says; these compare with values worked outside the code.
"""

import dataclasses

import numpy as np
import pytest

from lgmodels.components import (GasSpring, LinearStrut, OleoStrut, Orifice, SpinUp, Tyre,
                                 TwoStageGasSpring)
from lgmodels.sim import DropTest, Lift
from lgmodels.units import g0 as G
from tests.sim.closed_forms import linear_reference

M1, M2 = 800.0, 80.0


def oleo():
    """A preloaded oleo (20 bar on 0.01 m^2: 20 kN at full extension) with different piston
    and inner areas and a recoil orifice, so no term of the strut law vanishes."""
    gas = GasSpring(p0=20e5, v0=0.012, area=0.01, n=1.3)
    return OleoStrut(gas=gas, area_inner=0.008, area_recoil=0.002, main_orifice=Orifice(2e-4),
                     recoil_orifice=Orifice(1e-4, 5e-6), stroke_max=0.4)


def tyre():
    return Tyre(rated_load=6e4, rated_deflection=0.06, exponent=1.2, count=2,
                max_deflection=0.15)


@pytest.mark.parametrize("lift_ratio", [0.0, 0.7])
def test_touchdown_is_the_free_fall_state(lift_ratio):
    """At t = 0 the gear has just touched: both masses at their touchdown heights and at
    the sink speed, the tyre undeflected and unloaded, and, in free fall, both masses with
    one acceleration, -g + L / (m1 + m2) (a lift L on the sprung mass). The strut then
    carries only what keeps the masses together, -L m2 / (m1 + m2) (a pull: the top-out
    stop holds the 20 kN gas preload, compressed a little, s0 < 0). A preload let through
    to the masses would accelerate them apart by 20 kN / 80 kg = 250 m/s^2."""
    lift = Lift(lift_ratio)
    test = DropTest(oleo(), tyre(), M1, M2, 2.5, lift=lift, duration=0.05)
    r = test.run()
    weight_lift = lift_ratio * (M1 + M2) * G
    assert (r.time[0], r.z_sprung[0], r.z_unsprung[0]) == (0.0, 0.0, 0.0)
    assert (r.v_sprung[0], r.v_unsprung[0]) == (-2.5, -2.5)
    assert r.tyre_force[0] == 0.0 and r.tyre_deflection[0] == 0.0
    a_free = -G + weight_lift / (M1 + M2)
    assert r.acc_sprung[0] == pytest.approx(a_free, abs=1e-6 * G)
    assert r.acc_unsprung[0] == pytest.approx(a_free, abs=1e-6 * G)
    assert r.strut_force[0] == pytest.approx(-weight_lift * M2 / (M1 + M2), abs=1e-6 * G * M2)
    s0 = test.initial_stroke()
    assert -1e-3 < s0 < 0.0
    assert r.stroke[0] == pytest.approx(s0, abs=1e-15)       # the run starts there


def test_linear_drop_follows_the_closed_form_through_compression_and_rebound():
    """The linear two-mass drop against its matrix exponential over 1.2 s: the compression
    (0.216 m at 0.2 s), the rebound to the first minimum of the stroke (0.048 m at 0.54 s)
    and the second compression. The gear is chosen so the closed form holds throughout
    (strut damping ratio 0.3: the rebound never reaches full extension; the tyre keeps
    44 % of the static load), which the test checks. Tolerances: about 20 times the
    measured error of the rtol = 1e-9 solution (3.5e-11 m on the stroke, 6e-6 N on the
    forces, 3.5e-10 m/s); a rebound that took another law would differ by millimetres."""
    m1, m2, k, c, kt, v = 1000.0, 100.0, 1e5, 6e3, 1e6, 2.0
    test = DropTest(LinearStrut(k, c, stroke_max=0.5), Tyre.linear(kt), m1, m2, v,
                    duration=1.2, rtol=1e-9)
    r = test.run()
    ref = linear_reference(m1, m2, k, c, kt, v, r.time)
    stroke_ref = ref[:, 2] - ref[:, 0]
    tyre_ref = -kt * ref[:, 2]
    # the closed form holds everywhere after touchdown: stroke > 0, tyre loaded (once
    # loaded, it keeps a third of the static load through the rebound)
    i_max = int(np.argmax(stroke_ref))
    assert stroke_ref[1:].min() > 0.0 and tyre_ref[i_max:].min() > 0.3 * (m1 + m2) * G
    i_min = i_max + int(np.argmin(stroke_ref[i_max:]))
    assert stroke_ref[i_min] < 0.5 * stroke_ref[i_max]          # a real rebound
    assert i_min < len(r.time) - 100                           # and a second compression
    np.testing.assert_allclose(r.stroke, stroke_ref, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r.tyre_force, tyre_ref, rtol=0, atol=1e-4)
    np.testing.assert_allclose(r.v_sprung, ref[:, 1], rtol=0, atol=1e-8)
    np.testing.assert_allclose(r.z_unsprung, ref[:, 2], rtol=0, atol=1e-9)
    # the strut's force at the state, not only the motion: F = k s + c s'
    np.testing.assert_allclose(r.strut_force, k * stroke_ref + c * (ref[:, 3] - ref[:, 1]),
                               rtol=0, atol=1e-4)


# -- the float kernels at one state, by hand (fast: no integration) --------------------------
# A state off every special point: stroke 0.11 m (mid-stroke, compressing at 0.9 m/s), the tyre
# deflected 4 cm (not its rated 6 cm, exponent 1.2), the lift half-way down its dumping ramp
# while the aircraft decelerates, the wheel half spun up, a touchdown stroke s0 that is not 0,
# two masses of different size and a lift weight that is not the drop's weight. No two
# parameters next to each other in the kernel's vector are equal (a wheel radius of 0.3 m beside
# a dump time of 0.3 s would hide an index off by one).
S0 = -3e-4
STATE = [-0.15, -1.2, -0.04, -0.3, 123.0, -45.0, 80.0, 7.0]  # z1, v1, z2, v2, E_d, W_L, ω, E_s
T = 0.17
W_LIFT = 8000.0


def two_stage_oleo():
    """Two-stage gas (p_low != p_high), three different areas, a recoil orifice, seal
    friction: no term of the strut law vanishes."""
    gas = TwoStageGasSpring(p_low0=20e5, v_low0=0.02, p_high0=60e5, v_high0=0.01, area=0.02)
    return OleoStrut(gas=gas, area_inner=0.015, area_recoil=0.004,
                     main_orifice=Orifice(5e-4, 3e-4), recoil_orifice=Orifice(1e-4, 2e-5),
                     stroke_max=0.9, seal_friction=2e3)


def kernel_test():
    lift = Lift(0.9, 0.2, 0.05, 0.3, touchdown_speed=60.0, deceleration=3.0)
    return DropTest(two_stage_oleo(), tyre(), 900.0, 90.0, 2.5, lift=lift, lift_weight=W_LIFT,
                    spin_up=SpinUp(inertia=2.0, radius=0.35, forward_speed=60.0), gravity=9.7)


def by_hand(test):
    """The drop's terms at STATE from the textbook forms and the components' array laws
    (not drop.py): stroke s = s0 + z2 - z1; tyre F = count F_r (δ/δ_r)^m, E = F δ/(m + 1);
    lift L/W = 0.9 + (0.2 - 0.9)(t - 0.05)/0.3, times ((V - a t)/V)^2; spin-up drag
    μ(κ) F_tyre, wheel acceleration F_x R/I, slip power F_x (V - ω R)."""
    z1, v1, z2, v2, _, _, omega, _ = STATE
    s, rate, defl = S0 + z2 - z1, v2 - v1, -z2
    f_tyre = 2 * 6e4 * (defl / 0.06) ** 1.2
    e_tyre = f_tyre * defl / 2.2
    lift = W_LIFT * (0.9 + (0.2 - 0.9) * (T - 0.05) / 0.3) * ((60.0 - 3.0 * T) / 60.0) ** 2
    su = test.spin_up
    f_x = float(su.mu(omega)) * f_tyre
    fs = test.strut.forces(s, rate)
    _, power = test.strut.force_and_dissipation(s, rate)
    return dict(s=s, rate=rate, defl=defl, f_tyre=f_tyre, e_tyre=e_tyre, lift=lift, f_x=f_x,
                fs=fs, power=float(power), omega=omega)


def test_drop_rhs_at_a_deflected_mid_stroke_state_by_hand():
    """m1 a1 = F + L - m1 g, m2 a2 = F_tyre - F - m2 g (g = 9.7 here), the strut's dissipated
    power, the lift's power L v1, the wheel's spin-up; both the kernel (drop_rhs on
    kernel_params) and the assembled right-hand side (rhs_function)."""
    from lgmodels.sim.drop import drop_rhs

    test = kernel_test()
    h = by_hand(test)
    m1, m2, g = 900.0, 90.0, 9.7
    f = float(h["fs"].total)
    su = test.spin_up
    want = [STATE[1], (f + h["lift"]) / m1 - g, STATE[3], (h["f_tyre"] - f) / m2 - g,
            h["power"], h["lift"] * STATE[1], h["f_x"] * su.radius / su.inertia,
            h["f_x"] * (su.forward_speed - h["omega"] * su.radius)]
    assert 0.1 < h["s"] < 0.9 and h["rate"] > 0.5 and abs(h["f_x"]) > 100.0   # off the stops
    dy = [0.0] * 8
    drop_rhs(T, STATE, test.kernel_params(S0), test.strut.kernel_params(), dy)
    np.testing.assert_allclose(dy, want, rtol=1e-12)
    np.testing.assert_allclose(test.rhs_function(S0)(T, STATE), want, rtol=1e-12)


def test_rhs_function_of_a_strut_without_kernel_parameters_by_hand():
    """A metering pin (no float kernel parameters): rhs_function assembles the strut's own
    float law with the same equations of motion, at the time it is given (the lift being
    dumped); no spin-up (its rows are 0)."""
    gas = GasSpring(p0=20e5, v0=0.012, area=0.01, n=1.3)
    pin = Orifice(2e-4, pin_stroke=(0.0, 0.4), pin_factor=(1.0, 0.4))
    strut = OleoStrut(gas=gas, area_inner=0.008, area_recoil=0.002, main_orifice=pin,
                      recoil_orifice=Orifice(1e-4, 5e-6), stroke_max=0.4)
    assert not strut.has_kernel()
    test = DropTest(strut, tyre(), 900.0, 90.0, 2.5, lift=Lift(0.5, 0.1, 0.05, 0.3),
                    gravity=9.7)
    z1, v1, z2, v2 = STATE[:4]
    s, rate = S0 + z2 - z1, v2 - v1
    f, power = (float(x) for x in strut.force_and_dissipation(s, rate))
    # the lift at t = 0.17 s, 0.4 of the way down its ramp from 0.5 to 0.1
    f_tyre, lift = 2 * 6e4 * (-z2 / 0.06) ** 1.2, (0.5 - 0.4 * 0.4) * 990.0 * 9.7
    want = [v1, (f + lift) / 900.0 - 9.7, v2, (f_tyre - f) / 90.0 - 9.7, power, lift * v1,
            0.0, 0.0]
    np.testing.assert_allclose(test.rhs_function(S0)(T, STATE), want, rtol=1e-12)


def test_drop_series_peaked_and_energy_at_the_state_by_hand():
    """The recorded series (strut breakdown, pressures, tyre, lift, drag, the strut's energy
    from zero stroke, the tyre's), the peaked quantities (travel = s - s0 + δ) and the energy
    audit's terms: kinetic, -g (m1 z1 + m2 z2), the lift's work and the dissipation as
    integrated (rows 5 and 4 of the state), the strut's energy from s0."""
    from lgmodels.sim.drop import drop_energy, drop_peaked, drop_series

    test = kernel_test()
    h = by_hand(test)
    p, q = test.kernel_params(S0), test.strut.kernel_params()
    fs, strut = h["fs"], test.strut
    assert float(fs.p_high) > 1.01 * float(fs.p_low) > 0.0      # the two pressures differ
    out = [0.0] * 10
    drop_series(T, STATE, p, q, out)
    np.testing.assert_allclose(
        out, [fs.total, fs.spring, fs.damping, fs.p_low, fs.p_high, h["f_tyre"], h["lift"],
              h["f_x"], strut.stored_energy(h["s"]), h["e_tyre"]], rtol=1e-12)
    out = [0.0] * 6
    drop_peaked(T, STATE, p, q, out)
    np.testing.assert_allclose(out, [h["f_tyre"], fs.total, h["s"], h["defl"],
                                     h["s"] - S0 + h["defl"], h["f_x"]], rtol=1e-12)
    z1, v1, z2, v2, e_diss, w_lift = STATE[:6]
    e0 = float(strut.stored_energy(S0))
    out = [0.0] * 6
    drop_energy(STATE, p, q, e0, out)
    np.testing.assert_allclose(
        out, [0.5 * 900.0 * v1**2 + 0.5 * 90.0 * v2**2, -9.7 * (900.0 * z1 + 90.0 * z2),
              w_lift, strut.stored_energy(h["s"]) - e0, h["e_tyre"], e_diss], rtol=1e-12)


def test_no_spin_up_no_drag_and_a_dumped_lift_without_the_speed_law():
    """Without a spin-up the drag series and peak are 0; a dumped lift without a touchdown
    speed is the ramp alone, 0.9 + (0.2 - 0.9) 0.4 of W at t = 0.17 s (the dumping flag and
    the speed are separate parameters: either one alone changes the lift)."""
    from lgmodels.sim.drop import drop_peaked, drop_series

    test = dataclasses.replace(kernel_test(), spin_up=None, lift=Lift(0.9, 0.2, 0.05, 0.3))
    p, q = test.kernel_params(S0), test.strut.kernel_params()
    out = [1.0] * 10
    drop_series(T, STATE, p, q, out)
    peaked = [1.0] * 6
    drop_peaked(T, STATE, p, q, peaked)
    assert out[7] == 0.0 and peaked[5] == 0.0 and out[5] > 1e4
    assert out[6] == pytest.approx(W_LIFT * (0.9 - 0.7 * 0.4), rel=1e-12)
    constant = dataclasses.replace(test, lift=Lift(0.9, touchdown_speed=60.0, deceleration=3.0))
    drop_series(T, STATE, constant.kernel_params(S0), q, out)
    assert out[6] == pytest.approx(W_LIFT * 0.9 * ((60.0 - 3.0 * T) / 60.0) ** 2, rel=1e-12)


@pytest.mark.parametrize("lift_ratio", [0.0, 0.6])
def test_initial_stroke_of_a_strut_without_kernel_holds_the_free_fall_force(lift_ratio):
    """The metering-pin strut (its own float law) at s0 carries -L m2 / (m1 + m2), the gas
    preload held by the top-out stop (s0 < 0)."""
    gas = GasSpring(p0=20e5, v0=0.012, area=0.01, n=1.3)
    pin = Orifice(2e-4, pin_stroke=(0.0, 0.4), pin_factor=(1.0, 0.4))
    strut = OleoStrut.simple(gas, pin, stroke_max=0.4, stop_stiffness=1e7)
    test = DropTest(strut, tyre(), 900.0, 90.0, 2.5, lift=Lift(lift_ratio))
    s0 = test.initial_stroke()
    target = -lift_ratio * 990.0 * G * 90.0 / 990.0
    assert float(strut.force(s0, 0.0)) == pytest.approx(target, abs=1e-3)
    # the 20 kN preload (the gas a little expanded, p0 (v0/(v0 - A s0))^1.3) on a 1e7 N/m
    # stop: about 2 mm in
    gas_force = 20e5 * 0.01 * (0.012 / (0.012 - 0.01 * s0)) ** 1.3
    assert -1e7 * s0 == pytest.approx(gas_force - target, rel=1e-9)


def test_initial_stroke_of_an_unloaded_linear_strut_is_zero_and_a_preloaded_one_in_its_stop():
    """A linear strut without preload in free fall without lift carries nothing at s = 0;
    with preload F0 and lift L it sits in its top-out stop (k_stop 1e7 N/m) at
    (-L m2/(m1 + m2) - F0) / (k + k_stop), L the lift at touchdown (0.8 W here, dumped to
    0.1 W later); a preload of 0.5 N (below 1 N: no threshold but zero) too."""
    free = DropTest(LinearStrut(1e5, 4e3, stroke_max=0.5), tyre(), 900.0, 90.0, 2.0)
    assert free.initial_stroke() == 0.0
    strut = LinearStrut(1e5, 4e3, stroke_max=0.5, preload=3e3, stop_stiffness=1e7)
    test = DropTest(strut, tyre(), 900.0, 90.0, 2.0, lift=Lift(0.8, 0.1, 0.05, 0.3))
    want = (-0.8 * 990.0 * G * 90.0 / 990.0 - 3e3) / (1e5 + 1e7)
    assert test.initial_stroke() == pytest.approx(want, rel=1e-9)
    light = DropTest(LinearStrut(1e5, 4e3, stroke_max=0.5, preload=0.5, stop_stiffness=1e7),
                     tyre(), 900.0, 90.0, 2.0)
    assert light.initial_stroke() == pytest.approx(-0.5 / (1e5 + 1e7), rel=1e-9)


S0_SYNTHETIC = 0.005


def synthetic_result():
    """A made-up state history of a linear spring strut (k 1e5 N/m, no damping) on an
    undeflected tyre: the stroke goes 0.02 -> 0.2 -> 0.1 m over 7 samples (z2 = 0, so
    s = s0 + 0 - z1, with s0 = 0.005 m). By hand: work to the maximum (trapezoids of a linear F(s): exact)
    k (0.2^2 - 0.02^2)/2, F_max = k 0.2, stroke from the first sample 0.18 m: efficiency
    (0.2 + 0.02)/(2 0.2) = 0.55."""
    from lgmodels.sim.drop import DropResult

    test = DropTest(LinearStrut(1e5, 0.0, stroke_max=0.5), tyre(), 900.0, 90.0, 2.0)
    stroke = np.array([0.02, 0.08, 0.14, 0.2, 0.17, 0.13, 0.1])
    t = np.arange(stroke.size) * 0.01
    y = np.zeros((8, t.size))
    y[0] = S0_SYNTHETIC - stroke               # z1
    y[1] = np.gradient(y[0], t)
    y[4] = np.linspace(0.0, 50.0, t.size)       # dissipated, as integrated
    y[5] = np.linspace(0.0, -5.0, t.size)       # lift work
    return DropResult.from_states(test, t, y, S0_SYNTHETIC), stroke, test, t


def test_efficiency_of_a_sampled_history_by_hand():
    """The LSODA branch of the efficiency (trapezoids on the samples, from the first sample
    to the maximum stroke) and the series and audit of DropResult.from_states."""
    r, stroke, test, t = synthetic_result()
    assert r.solution is None and r.test is test and r.s0 == S0_SYNTHETIC
    np.testing.assert_array_equal(r.time, t)
    assert r.efficiency == pytest.approx(0.55, rel=1e-12)
    np.testing.assert_allclose(r.stroke, stroke, rtol=1e-12)
    np.testing.assert_allclose(r.strut_force, 1e5 * stroke, rtol=1e-12)
    np.testing.assert_allclose(r.audit.stored["strut"],
                               0.5 * 1e5 * (stroke**2 - S0_SYNTHETIC**2), rtol=1e-12)
    np.testing.assert_allclose(r.audit.dissipated["strut"], np.linspace(0.0, 50.0, 7))
    np.testing.assert_allclose(r.audit.work_external, np.linspace(0.0, -5.0, 7))
    np.testing.assert_allclose(r.audit.work_gravity, -G * 900.0 * (S0_SYNTHETIC - stroke),
                               rtol=1e-12)


def test_compiled_run_efficiency_reaction_factor_and_audit_from_the_samples():
    """A preloaded oleo whose top-out stop (1e7 N/m) holds it 2.5 mm in (s0 far from 0) under
    a lift of 0.6: the efficiency (work to the maximum stroke over F_max (s_max - s0)) against
    trapezoids of the sampled force over the sampled stroke (5e-5 s apart: measured 5e-6
    apart, the tolerance 2e-4, while s0 is 4.5 % of the 5.4 cm stroke); the reaction factor
    against the largest sampled tyre force over the given reference weight (measured 7e-7
    apart, the tolerance 1e-5); the audit's terms against the masses' energies, the tyre's
    F δ / (m + 1) and the strut's energy from s0, and its dissipation against trapezoids of
    the sampled damping and friction forces times the stroke rate (away from the stops,
    the strut's non-conservative force), not the integrated state."""
    strut = OleoStrut(gas=GasSpring(p0=25e5, v0=0.012, area=0.01, n=1.3), area_inner=0.008,
                      area_recoil=0.002, main_orifice=Orifice(2e-4),
                      recoil_orifice=Orifice(1e-4, 5e-6), stroke_max=0.4,
                      stop_stiffness=1e7, seal_friction=1e3)
    test = DropTest(strut, tyre(), 800.0, 80.0, 2.5, lift=Lift(0.6), reference_weight=9e3,
                    duration=0.12, output_step=5e-5)
    r = test.run()
    s0 = test.initial_stroke()
    assert r.solution is not None and -4e-3 < s0 < -1e-3
    i = int(np.argmax(r.stroke))
    assert 0 < i < len(r.time) - 10                     # the maximum inside the window
    work = np.trapezoid(r.strut_force[: i + 1], r.stroke[: i + 1])
    f_max = np.max(r.strut_force[: i + 1])
    assert r.efficiency == pytest.approx(work / (f_max * (r.stroke[i] - s0)), rel=2e-4)
    assert r.reaction_factor == pytest.approx(np.max(r.tyre_force) / 9e3, rel=1e-5)
    a = r.audit
    np.testing.assert_array_equal(a.time, r.time)
    # a constant lift's work is L z1 (the integrated state row against the position)
    np.testing.assert_allclose(a.work_external, 0.6 * 880.0 * G * r.z_sprung, rtol=1e-5,
                               atol=1e-6)
    np.testing.assert_allclose(a.kinetic, 0.5 * 800.0 * r.v_sprung**2
                               + 0.5 * 80.0 * r.v_unsprung**2, rtol=1e-12)
    np.testing.assert_allclose(a.work_gravity, -G * (800.0 * r.z_sprung
                                                     + 80.0 * r.z_unsprung), rtol=1e-12)
    np.testing.assert_allclose(a.stored["tyre"], r.tyre_force * np.maximum(r.tyre_deflection,
                                                                           0.0) / 2.2,
                               rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(a.stored["strut"],
                               strut.stored_energy(r.stroke) - strut.stored_energy(s0),
                               rtol=1e-9, atol=1e-6)
    inside = (r.stroke > 1e-3) & (r.stroke < 0.39)
    j = np.flatnonzero(inside)
    lo, hi = j[0], j[-1]
    assert np.all(inside[lo:hi + 1])
    f_nc = r.strut_force - r.gas_force                  # damping + friction, stops idle
    diss = np.trapezoid(f_nc[lo:hi + 1] * r.stroke_rate[lo:hi + 1], r.time[lo:hi + 1])
    got = a.dissipated["strut"][hi] - a.dissipated["strut"][lo]
    assert diss > 1e3 and got == pytest.approx(diss, rel=1e-4)


def test_each_recorded_attribute_reads_its_series_and_says_so():
    """DropResult's series attributes are properties made by _recorded_attribute (at import,
    where mutmut cannot switch a mutant on: called here again): each returns the run's series
    of that name and its docstring names it."""
    from lgmodels.sim.drop import _recorded_attribute, _Recorded

    r = synthetic_result()[0]
    for name in _Recorded._fields:
        prop = _recorded_attribute(name)
        assert prop.__get__(r) is getattr(r._recorded, name)
        assert f"``{name}``" in prop.__doc__
