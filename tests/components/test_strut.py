"""Shock struts: hand values with three different areas, n = 1.3, both flow directions.

Tolerances ``rel=1e-12``: hand values of the same arithmetic in another order;
``rtol=1e-5`` for a central difference (h = 1e-8 m: truncation ~1e-14, rounding
~1e-16 E/(h F) ~ 1e-7; a force off its energy is off by 1e-2 or more).
"""

import math

import numpy as np
import pytest

from lgmodels.components import GasSpring, LinearStrut, OleoStrut, Orifice


@pytest.fixture
def strut():
    gas = GasSpring(p0=50e5, v0=0.02, area=0.03, n=1.3)
    return OleoStrut(gas=gas, area_inner=0.03, area_recoil=0.005,
                     main_orifice=Orifice(1e-3), recoil_orifice=Orifice(2e-4, 2e-5),
                     stroke_max=0.5)


def test_static_force_is_gas_pressure_times_pneumatic_area(strut):
    for s in (0.0, 0.2, 0.45):
        assert strut.force(s, 0.0) == pytest.approx(strut.gas.pressure(s) * 0.03, rel=1e-12)
    assert strut.area_low == pytest.approx(0.035, rel=1e-12)


def test_damping_resists_motion_both_ways_and_recoil_is_stiffer(strut):
    comp = strut.forces(0.2, 2.0).damping
    rec = strut.forces(0.2, -2.0).damping
    assert comp > 0 > rec
    assert abs(rec) > comp


def test_conservative_force_is_derivative_of_stored_energy(strut):
    s = np.array([-0.0005, 0.1, 0.3, 0.49, 0.5005])
    h = 1e-8
    de = (strut.stored_energy(s + h) - strut.stored_energy(s - h)) / (2 * h)
    np.testing.assert_allclose(de, strut.conservative_force(s), rtol=1e-5)


def test_dissipation_is_never_negative(strut):
    for s in (0.1, 0.3):
        for v in (-3.0, -0.1, 0.1, 3.0):
            assert strut.force_and_dissipation(s, v)[1] >= 0.0


def test_simple_form_has_one_area():
    gas = GasSpring(p0=50e5, v0=0.02, area=0.03)
    s = OleoStrut.simple(gas, Orifice(1e-3), stroke_max=0.4)
    assert s.area_inner == 0.03 and s.area_recoil == 0.0


def test_stroke_beyond_gas_volume_is_rejected():
    gas = GasSpring(p0=50e5, v0=0.01, area=0.03)
    with pytest.raises(ValueError, match=r"stroke_max = 0.5 \[m\] reaches the gas"):
        OleoStrut.simple(gas, Orifice(1e-3), stroke_max=0.5)


def test_linear_strut_and_errors():
    s = LinearStrut(stiffness=1e5, damping=1e3, stroke_max=0.3, preload=10.0)
    assert s.force(0.1, 0.5) == pytest.approx(10 + 1e4 + 500, rel=1e-12)
    with pytest.raises(ValueError, match=r"stiffness = -1.0 \[N/m\]"):
        LinearStrut(stiffness=-1.0, damping=0.0, stroke_max=0.3)
    with pytest.raises(ValueError, match=r"stroke_max = 0.0 \[m\]"):
        LinearStrut(stiffness=1.0, damping=0.0, stroke_max=0.0)


# -- independent hand values at a non-special point ---------------------------------------
# Paper 004, sec. 6.4: F = P_L (A_L - A_I) + (P_H + ΔP_I) A_I - (P_L + ΔP_E) A_E with
# A_L = A_p + A_E and P_H = P_L at zero flow, so F = P_L A_p + ΔP_I A_I - ΔP_E A_E. Each
# orifice drop from the orifice equation Q = Cd a sqrt(2 ΔP/ρ) (White, sec. 6.12) solved
# for ΔP. The areas all differ (A_p 0.03, A_I 0.012, A_E 0.004 m^2) and n = 1.3, so a law
# that swaps the piston and the inner area, or Cd and 1/Cd^2, or drops n, is seen.
AP, AI, AE, RHO, CD = 0.03, 0.012, 0.004, 850.0, 0.7
MAIN_C, MAIN_R, REC_C, REC_R = 1e-3, 6e-4, 2e-4, 2e-5       # orifice areas [m^2]


@pytest.fixture
def split_strut():
    gas = GasSpring(p0=50e5, v0=0.02, area=AP, n=1.3)
    return OleoStrut(gas=gas, area_inner=AI, area_recoil=AE,
                     main_orifice=Orifice(MAIN_C, MAIN_R, discharge_coefficient=CD),
                     recoil_orifice=Orifice(REC_C, REC_R, discharge_coefficient=CD),
                     stroke_max=0.5)


def hand_drop(flow, area):
    """ΔP [Pa] of the orifice equation solved for the pressure, signed like ``flow``."""
    return math.copysign(0.5 * RHO * (flow / (CD * area)) ** 2, flow)


def hand_gas_pressure(stroke):
    """P0 (V0 / (V0 - A_p s))^1.3 [Pa] (polytropic, paper 004 sec. 6.4)."""
    return 50e5 * (0.02 / (0.02 - AP * stroke)) ** 1.3


@pytest.mark.parametrize("rate", [2.5, -1.5])
def test_oleo_force_hand_value_with_three_areas(split_strut, rate):
    s = 0.2
    main_area = MAIN_C if rate > 0 else MAIN_R
    # the recoil chamber fills in compression (its compression area) and empties through
    # the small recoil area in rebound; its ΔP_E opposes the motion like ΔP_I
    rec_area = REC_C if rate > 0 else REC_R
    dp_i = hand_drop(AI * rate, main_area)
    dp_e = -hand_drop(AE * rate, rec_area)
    p = hand_gas_pressure(s)
    f = split_strut.forces(s, rate)
    assert f.spring == pytest.approx(p * AP, rel=1e-12)
    assert f.damping == pytest.approx(dp_i * AI - dp_e * AE, rel=1e-12)
    assert f.total == pytest.approx(p * AP + dp_i * AI - dp_e * AE, rel=1e-12)
    assert f.p_low == pytest.approx(p, rel=1e-12) and f.p_high == pytest.approx(p, rel=1e-12)


def test_recoil_flow_damping_hand_value(split_strut):
    # in rebound at 1.5 m/s the recoil orifice (2e-5 m^2) passes A_E 1.5 = 6e-3 m^3/s:
    # ΔP = ½ 850 (6e-3 / (0.7 2e-5))^2 = 78.1 MPa on 0.004 m^2 = 312 kN, the dominant term
    f = split_strut.forces(0.2, -1.5)
    rec = 0.5 * RHO * (AE * 1.5 / (CD * REC_R)) ** 2 * AE
    main = 0.5 * RHO * (AI * 1.5 / (CD * MAIN_R)) ** 2 * AI
    assert f.damping == pytest.approx(-(rec + main), rel=1e-12)


def test_oleo_stops_and_friction_add_to_the_force():
    gas = GasSpring(p0=50e5, v0=0.02, area=AP, n=1.3)
    strut = OleoStrut.simple(gas, Orifice(MAIN_C), stroke_max=0.5, seal_friction=800.0,
                             friction_speed=0.01, stop_stiffness=2e8, stop_damping=5e5)
    # 2 mm into the bump stop at 0.05 m/s: stop 2e8 0.002 + 5e5 0.05 = 425 kN; friction
    # 800 tanh(5) (Coulomb, smoothed); the gas is frozen at stroke_max
    f = strut.forces(0.502, 0.05)
    assert f.stops == pytest.approx(2e8 * 0.002 + 5e5 * 0.05, rel=1e-12)
    assert f.friction == pytest.approx(800.0 * math.tanh(5.0), rel=1e-12)
    assert f.spring == pytest.approx(hand_gas_pressure(0.5) * AP, rel=1e-12)
    assert f.total == pytest.approx(f.spring + f.damping + f.friction + f.stops, rel=1e-12)
    # the elastic part of the stop is what the stored energy derives from (½ k p^2)
    assert strut.stop_elastic_force(0.502) == pytest.approx(2e8 * 0.002, rel=1e-12)
    assert strut.stop_elastic_force(-0.002) == pytest.approx(-2e8 * 0.002, rel=1e-12)
    assert strut.stored_energy(0.502) - strut.stored_energy(0.5) == pytest.approx(
        hand_gas_pressure(0.5) * AP * 0.002 + 0.5 * 2e8 * 0.002**2, rel=1e-12)
    # dissipation: (F - F_conservative) ṡ = (damping + friction + stop damping) ṡ
    total, power = strut.force_and_dissipation(0.502, 0.05)
    assert power == pytest.approx((f.damping + f.friction + 5e5 * 0.05) * 0.05, rel=1e-12)


def test_two_stage_strut_reports_both_pressures():
    from lgmodels.components import TwoStageGasSpring

    gas = TwoStageGasSpring(p_low0=2e6, v_low0=0.01, p_high0=5e6, v_high0=0.004, area=0.01)
    strut = OleoStrut.simple(gas, Orifice(1e-3), stroke_max=1.2)
    f = strut.forces(0.2, 0.0)                 # stage 1: the high chamber still at 5 MPa
    assert f.p_low == pytest.approx(2e6 * (0.01 / 0.008) ** 1.3, rel=1e-12)
    assert f.p_high == 5e6
    assert f.spring == pytest.approx(f.p_low * 0.01, rel=1e-12) and f.damping == 0.0
    # past stroke_max the gas is frozen, the stop takes the excess
    assert strut.spring_force(1.3) == pytest.approx(gas.force(1.2), rel=1e-12)
    assert strut.spring_energy(1.3) == pytest.approx(gas.energy(1.2) + gas.force(1.2) * 0.1,
                                                     rel=1e-12)


def test_linear_strut_energy_and_breakdown():
    s = LinearStrut(stiffness=1e5, damping=1e3, stroke_max=0.3, preload=10.0)
    # F_0 s + ½ k s^2 at s = 0.2: 2 + 2000 J
    assert s.spring_energy(0.2) == pytest.approx(2.0 + 2000.0, rel=1e-12)
    f = s.forces(0.1, -0.5)
    assert (f.spring, f.damping, f.friction, f.stops) == (
        pytest.approx(10 + 1e4, rel=1e-12), pytest.approx(-500.0, rel=1e-12), 0.0, 0.0)
    assert (f.p_low, f.p_high) == (0.0, 0.0)
    assert s.conservative_force(0.1) == pytest.approx(10 + 1e4, rel=1e-12)


@pytest.mark.parametrize("kw,match", [
    ({"area_inner": 0.0}, r"area_inner = 0.0 \[m\^2\]"),
    ({"area_recoil": -1e-3}, r"area_recoil = -0.001 \[m\^2\]"),
    ({"oil_density": 0.0}, r"oil_density = 0.0 \[kg/m\^3\]"),
    ({"recoil_orifice": None}, r"area_recoil = 0.005 \[m\^2\] needs a recoil_orifice"),
    ({"seal_friction": -1.0}, r"seal_friction = -1.0 \[N\]"),
    ({"friction_speed": 0.0}, r"friction_speed = 0.0 \[m/s\]"),
    ({"stop_stiffness": 0.0}, r"stop_stiffness = 0.0 \[N/m\]"),
    ({"stop_damping": -1.0}, r"stop_damping = -1.0 \[N s/m\]"),
    ({"stroke_max": 0.0}, r"stroke_max = 0.0 \[m\]"),
])
def test_invalid_oleo_strut_names_parameter(kw, match):
    gas = GasSpring(p0=50e5, v0=0.02, area=0.03)
    base = dict(gas=gas, area_inner=0.03, area_recoil=0.005, main_orifice=Orifice(1e-3),
                recoil_orifice=Orifice(2e-4), stroke_max=0.5)
    with pytest.raises(ValueError, match=match):
        OleoStrut(**{**base, **kw})


def test_oleo_strut_defaults():
    gas = GasSpring(p0=50e5, v0=0.02, area=0.03)
    s = OleoStrut.simple(gas, Orifice(1e-3), stroke_max=0.5)
    assert (s.oil_density, s.seal_friction, s.friction_speed, s.stop_stiffness,
            s.stop_damping) == (850.0, 0.0, 1e-3, 1e9, 1e6)
    assert s.recoil_orifice is None and s.forces(0.1, 1.0).friction == 0.0


def test_metering_pins_act_at_the_current_stroke():
    # both orifices pinned to half their area at 0.4 m: the damping grows 4x (ΔP ∝ 1/a^2)
    pin = dict(pin_stroke=(0.0, 0.4), pin_factor=(1.0, 0.5))
    gas = GasSpring(p0=50e5, v0=0.02, area=AP, n=1.3)
    strut = OleoStrut(gas=gas, area_inner=AI, area_recoil=AE,
                      main_orifice=Orifice(MAIN_C, MAIN_R, CD, **pin),
                      recoil_orifice=Orifice(REC_C, REC_R, CD, **pin), stroke_max=0.5)
    open_, pinned = strut.forces(0.0, 2.0).damping, strut.forces(0.4, 2.0).damping
    assert pinned == pytest.approx(4 * open_, rel=1e-12)
    hand = (0.5 * RHO * (AI * 2.0 / (CD * 0.5 * MAIN_C)) ** 2 * AI
            + 0.5 * RHO * (AE * 2.0 / (CD * 0.5 * REC_C)) ** 2 * AE)
    assert pinned == pytest.approx(hand, rel=1e-12)


def test_small_seal_friction_is_not_dropped():
    gas = GasSpring(p0=50e5, v0=0.02, area=AP)
    strut = OleoStrut.simple(gas, Orifice(MAIN_C), stroke_max=0.5, seal_friction=1.0)
    assert strut.forces(0.1, 1.0).friction == pytest.approx(math.tanh(1e3), rel=1e-12)


def test_stroke_max_at_the_gas_volume_end_is_rejected():
    gas = GasSpring(p0=50e5, v0=0.015, area=0.03)           # max stroke 0.5 m
    with pytest.raises(ValueError, match=r"stroke_max = 0.5 \[m\] reaches the gas"):
        OleoStrut.simple(gas, Orifice(1e-3), stroke_max=0.5)


def test_linear_strut_with_friction_and_stops():
    s = LinearStrut(stiffness=1e5, damping=1e3, stroke_max=0.3, seal_friction=200.0,
                    friction_speed=0.01, stop_stiffness=1e8, stop_damping=1e5)
    # 1 mm in the bump stop at 0.02 m/s: spring 3.01e4, damper 20, friction 200 tanh 2,
    # stop 1e5 + 2e3 N
    f = s.forces(0.301, 0.02)
    assert f.friction == pytest.approx(200.0 * math.tanh(2.0), rel=1e-12)
    assert f.stops == pytest.approx(1e8 * 0.001 + 1e5 * 0.02, rel=1e-12)
    assert f.total == pytest.approx(1e5 * 0.301 + 20.0 + 200.0 * math.tanh(2.0) + 1.02e5,
                                    rel=1e-12)
    # at zero stroke (fully extended, at rest) the pressures are zeros, not NaN
    f0 = s.forces(0.0, 0.0)
    assert (f0.p_low, f0.p_high, f0.total) == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("field,unit", [("damping", "N s/m"), ("preload", "N")])
def test_linear_strut_negative_inputs_are_named(field, unit):
    kw = dict(stiffness=1e5, damping=1e3, stroke_max=0.3)
    with pytest.raises(ValueError, match=rf"^{field} = -1.0 \[{unit}\] must be >= 0$"):
        LinearStrut(**{**kw, field: -1.0})
