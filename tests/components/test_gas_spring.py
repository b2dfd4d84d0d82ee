"""Gas springs: hand values at n = 1.3 (where n and 1/n differ), the sizing table's points.

Tolerances ``rel=1e-12`` for the same arithmetic written out by hand.
"""

import dataclasses
import re

import pytest

from lgmodels import units as u
from lgmodels.components import GasSpring, TwoStageGasSpring

SIZING = dict(p_low0=55 * u.bar, p_high0=110 * u.bar, static_load=5.4e5, p_static=170 * u.bar,
              static_stroke=0.4675, p_max=220 * u.bar, max_stroke=0.55)


def test_from_sizing_gives_back_the_table_points():
    spring = TwoStageGasSpring.from_sizing(**SIZING, n=1.3)
    iso = dataclasses.replace(spring, n=1.0)
    assert spring.n == 1.3
    assert iso.pressure(0.0) == pytest.approx(55 * u.bar, rel=1e-12)
    assert iso.pressure(0.4675) == pytest.approx(170 * u.bar, rel=1e-12)
    assert iso.pressure(0.55) == pytest.approx(220 * u.bar, rel=1e-12)
    assert iso.static_stroke(5.4e5) == pytest.approx(0.4675, rel=1e-9)
    assert spring.area * 170 * u.bar == pytest.approx(5.4e5, rel=1e-12)


def test_isothermal_two_stage_engagement_hand_calculation():
    # isothermal: the first stage alone halves its volume from 55 to 110 bar
    spring = dataclasses.replace(TwoStageGasSpring.from_sizing(**SIZING), n=1.0)
    assert spring.engagement_stroke == pytest.approx(0.5 * spring.v_low0 / spring.area, rel=1e-12)


def test_force_is_derivative_of_energy():
    spring = TwoStageGasSpring.from_sizing(**SIZING)
    # central difference, h = 1e-7 m: truncation ~h^2 F''/6F < 1e-10, rounding ~1e-16 E/(h F)
    # ~1e-8; a force off its energy (a wrong area, a stage) is off by 1e-2 or more
    for s in (0.1, 0.3, 0.5):
        h = 1e-7
        de = (spring.energy(s + h) - spring.energy(s - h)) / (2 * h)
        assert de == pytest.approx(spring.force(s), rel=1e-6)


def test_single_chamber_static_stroke_is_boyle():
    spring = GasSpring(p0=10 * u.bar, v0=0.01, area=0.01, n=1.0)
    # 2x the preload needs half the volume: stroke = v0 / (2 area)
    assert spring.static_stroke(2 * 10 * u.bar * 0.01) == pytest.approx(0.5, rel=1e-9)


@pytest.mark.parametrize("field,value,unit", [("p0", 0.0, "Pa"), ("v0", -1.0, "m^3"),
                                              ("area", 0.0, "m^2")])
def test_invalid_single_chamber_names_parameter(field, value, unit):
    kw = dict(p0=1e6, v0=0.01, area=0.01)
    kw[field] = value
    with pytest.raises(ValueError, match=rf"{field} = .* \[{re.escape(unit)}\]"):
        GasSpring(**kw)


def test_inconsistent_sizing_is_reported():
    with pytest.raises(ValueError, match="p_high0 < p_static < p_max"):
        TwoStageGasSpring.from_sizing(**{**SIZING, "p_static": 100 * u.bar})
    with pytest.raises(ValueError, match="static_stroke"):
        TwoStageGasSpring.from_sizing(**{**SIZING, "static_stroke": 0.6})
    with pytest.raises(ValueError, match="p_high0 .* must exceed p_low0"):
        TwoStageGasSpring(p_low0=2e6, v_low0=0.01, p_high0=1e6, v_high0=0.01, area=0.01)


def test_load_beyond_full_compression_is_an_error():
    spring = GasSpring(p0=10 * u.bar, v0=0.01, area=0.01, n=1.0)
    with pytest.raises(ValueError, match="exceeds the gas force"):
        spring.static_stroke(1e12)


def test_from_sizing_on_a_polytropic_static_curve():
    # with n_static = 1.3 (where 1/n and n differ) the table's points must lie on the
    # returned curve at that exponent: P_L0 at zero stroke, P_static and P_max at their
    # strokes; with the exponent inverted P_max comes out 3 % off
    spring = TwoStageGasSpring.from_sizing(**SIZING, n=1.3, n_static=1.3)
    assert spring.pressure(0.0) == pytest.approx(55 * u.bar, rel=1e-12)
    assert spring.pressure(0.4675) == pytest.approx(170 * u.bar, rel=1e-12)
    assert spring.pressure(0.55) == pytest.approx(220 * u.bar, rel=1e-12)
    # total gas volume from P_s (V_T - A s_s)^n = P_m (V_T - A s_m)^n, solved by hand
    r = (170 / 220) ** (1 / 1.3)
    a = 5.4e5 / (170 * u.bar)
    assert spring.v_low0 + spring.v_high0 == pytest.approx(a * (0.55 - r * 0.4675) / (1 - r),
                                                           rel=1e-12)


def test_single_chamber_hand_values_at_n_1_3():
    # P = P0 (V0 / (V0 - A s))^1.3: a quarter of the volume swept at s = 0.25 m
    spring = GasSpring(p0=10 * u.bar, v0=0.01, area=0.01, n=1.3)
    p = 10 * u.bar * (0.01 / 0.0075) ** 1.3
    assert spring.pressure(0.25) == pytest.approx(p, rel=1e-12)
    assert spring.pressures(0.25) == (pytest.approx(p, rel=1e-12), pytest.approx(p, rel=1e-12))
    assert spring.force(0.25) == pytest.approx(p * 0.01, rel=1e-12)
    # stored energy (P V - P0 V0)/(n - 1), the polytropic boundary work (Çengel)
    assert spring.energy(0.25) == pytest.approx((p * 0.0075 - 10 * u.bar * 0.01) / 0.3,
                                                rel=1e-12)
    assert spring.max_stroke == pytest.approx(1.0, rel=1e-12)


def test_two_stage_hand_values():
    spring = TwoStageGasSpring(p_low0=2e6, v_low0=0.01, p_high0=5e6, v_high0=0.004,
                               area=0.01, n=1.3)
    # engagement when the low gas reaches 5 MPa: V_e = 0.01 (2/5)^(1/1.3) = 0.004942 m^3
    v_e = 0.01 * (2 / 5) ** (1 / 1.3)
    assert spring.engagement_stroke == pytest.approx((0.01 - v_e) / 0.01, rel=1e-12)
    assert spring.max_stroke == pytest.approx(1.4, rel=1e-12)
    # stage 2 at s = 0.8 m: P = P_H0 ((V_e + V_H0) / (V_total - A s))^n on both chambers
    p = 5e6 * ((v_e + 0.004) / (0.014 - 0.008)) ** 1.3
    assert spring.pressures(0.8) == (pytest.approx(p, rel=1e-12), pytest.approx(p, rel=1e-12))
    assert spring.force(0.8) == pytest.approx(p * 0.01, rel=1e-12)
    # stage 1 at s = 0.2 m: the high chamber keeps its 5 MPa
    assert spring.pressures(0.2) == (pytest.approx(2e6 * (0.01 / 0.008) ** 1.3, rel=1e-12),
                                     5e6)


def test_static_stroke_is_isothermal_at_any_dynamic_exponent():
    # the static curve is isothermal (slow compression): 2x the preload halves the volume;
    # rel 1e-9 covers brentq's xtol of 1e-12 m on the stroke
    spring = GasSpring(p0=10 * u.bar, v0=0.01, area=0.01, n=1.3)
    assert spring.static_stroke(2 * 10 * u.bar * 0.01) == pytest.approx(0.5, rel=1e-9)
    # a load below the preload leaves the strut extended
    assert spring.static_stroke(0.5 * 10 * u.bar * 0.01) == 0.0
    two = TwoStageGasSpring(p_low0=2e6, v_low0=0.01, p_high0=5e6, v_high0=0.004, area=0.01)
    # stage 2 isothermal: 5 MPa (V_e + V_H0) = P (V_total - A s) with V_e = 0.004 m^3
    s = two.static_stroke(1e5)                        # 10 MPa on 0.01 m^2
    assert 1e7 * (0.014 - 0.01 * s) == pytest.approx(5e6 * 0.008, rel=1e-9)


def test_gas_force_curve_samples_the_static_curve():
    from lgmodels.components.gas_spring import gas_force_curve

    spring = GasSpring(p0=10 * u.bar, v0=0.01, area=0.01, n=1.3)
    x, f = gas_force_curve(spring, 0.5, points=11)
    assert len(x) == 11 and x[0] == 0.0 and x[-1] == 0.5
    assert f[5] == pytest.approx(spring.force(0.25), rel=1e-12)


@pytest.mark.parametrize("field,value,unit", [("p_low0", 0.0, "Pa"), ("v_low0", 0.0, "m^3"),
                                              ("p_high0", -1.0, "Pa"), ("v_high0", 0.0, "m^3"),
                                              ("area", 0.0, "m^2"), ("n", 0.9, "-")])
def test_invalid_two_stage_names_parameter(field, value, unit):
    kw = dict(p_low0=2e6, v_low0=0.01, p_high0=5e6, v_high0=0.004, area=0.01)
    kw[field] = value
    with pytest.raises(ValueError, match=rf"{field} = .* \[{re.escape(unit)}\]"):
        TwoStageGasSpring(**kw)


@pytest.mark.parametrize("field,unit", [("p_low0", "Pa"), ("p_high0", "Pa"),
                                        ("static_load", "N"), ("p_static", "Pa"),
                                        ("static_stroke", "m"), ("p_max", "Pa"),
                                        ("max_stroke", "m")])
def test_from_sizing_names_a_non_positive_input(field, unit):
    with pytest.raises(ValueError, match=rf"^{field} = 0.0 \[{unit}\] must be > 0$"):
        TwoStageGasSpring.from_sizing(**{**SIZING, field: 0.0})


@pytest.mark.parametrize("change,match", [
    ({"p_static": 110 * u.bar}, "p_high0 < p_static < p_max"),
    ({"p_static": 220 * u.bar}, "p_high0 < p_static < p_max"),
    ({"static_stroke": 0.55}, r"static_stroke = 0.55 \[m\] must be below max_stroke"),
    # the static point too far down the stroke for the pressures: a negative high chamber
    ({"static_stroke": 0.54}, r"no positive chamber volumes \(v_low0 = 0.03278 m\^3, "
                              r"v_high0 = -0.01423 m\^3\)"),
    # a static point too early: a negative low chamber
    ({"static_stroke": 0.1}, r"no positive chamber volumes \(v_low0 = -0.06226 m\^3"),
])
def test_from_sizing_boundaries_are_errors(change, match):
    with pytest.raises(ValueError, match=match):
        TwoStageGasSpring.from_sizing(**{**SIZING, **change})


def test_from_sizing_equal_stage_pressures_is_a_value_error():
    with pytest.raises(ValueError, match="p_high0"):
        TwoStageGasSpring.from_sizing(**{**SIZING, "p_low0": 110 * u.bar})


@pytest.mark.parametrize("n", [0.99, 1.68])
def test_exponent_range_is_named(n):
    with pytest.raises(ValueError, match=rf"^n = {n} \[-\] must be in \[1.0, 1.67\]$"):
        GasSpring(p0=1e6, v0=0.01, area=0.01, n=n)
    with pytest.raises(ValueError, match=rf"^n = {n} \[-\] must be in \[1.0, 1.67\]$"):
        TwoStageGasSpring(p_low0=2e6, v_low0=0.01, p_high0=5e6, v_high0=0.004, area=0.01, n=n)


def test_exponent_range_ends_are_valid():
    assert GasSpring(p0=1e6, v0=0.01, area=0.01, n=1.67).n == 1.67
    assert TwoStageGasSpring(2e6, 0.01, 5e6, 0.004, 0.01, n=1.67).n == 1.67


def test_equal_stage_pressures_are_an_error():
    with pytest.raises(ValueError, match=r"p_high0 = 2000000.0 \[Pa\] must exceed p_low0"):
        TwoStageGasSpring(p_low0=2e6, v_low0=0.01, p_high0=2e6, v_high0=0.004, area=0.01)


def test_two_stage_pressure_is_the_low_chamber():
    spring = TwoStageGasSpring(p_low0=2e6, v_low0=0.01, p_high0=5e6, v_high0=0.004, area=0.01)
    # stage 1: the pneumatic area sees the low chamber, not the high one's 5 MPa
    assert spring.pressure(0.2) == pytest.approx(2e6 * (0.01 / 0.008) ** 1.3, rel=1e-12)
    assert spring.force(0.2) == pytest.approx(2e6 * (0.01 / 0.008) ** 1.3 * 0.01, rel=1e-12)


def test_static_stroke_needs_a_positive_load():
    with pytest.raises(ValueError, match=r"^load = 0.0 \[N\] must be > 0$"):
        GasSpring(p0=1e6, v0=0.01, area=0.01).static_stroke(0.0)


def test_gas_force_curve_default_resolution():
    from lgmodels.components.gas_spring import gas_force_curve

    x, f = gas_force_curve(GasSpring(p0=10 * u.bar, v0=0.01, area=0.01), 0.5)
    assert len(x) == len(f) == 200
