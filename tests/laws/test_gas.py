"""Gas-spring laws: closed forms at n != 1 and numerical integrals as independent checks.

Tolerances: ``rel=1e-12`` for the same arithmetic in another order; 1e-10 for
scipy's ``quad`` (its error estimate is below 1e-12 here); 1e-5 for a central
difference with h = 1e-8 m^3 (truncation ~h^2 p'' / p and rounding ~1e-16 E / (h p),
both below 1e-6; a wrong stage is off by 100 %).
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from lgmodels.laws import gas

P0, V0, PH, VH = 55e5, 0.017, 110e5, 0.0094


@pytest.mark.parametrize("n", [1.0, 1.3])
def test_polytropic_work_is_the_integral_of_pressure(n):
    v = 0.6 * V0
    numeric, _ = quad(lambda vv: gas.polytropic_pressure(P0, V0, vv, n), v, V0)
    assert gas.polytropic_work(P0, V0, v, n) == pytest.approx(numeric, rel=1e-10)


def test_isothermal_pressure_is_boyle():
    assert gas.polytropic_pressure(P0, V0, V0 / 2, 1.0) == pytest.approx(2 * P0, rel=1e-12)


def test_polytropic_pressure_hand_value_at_n_1_3():
    # P V^n = const (paper 004, sec. 6.4): halving the volume at n = 1.3 multiplies the
    # pressure by 2^1.3 = 2.4623 (exp(1.3 ln 2) written out), not 2 (isothermal)
    assert gas.polytropic_pressure(P0, V0, V0 / 2, 1.3) == pytest.approx(
        P0 * math.exp(1.3 * math.log(2.0)), rel=1e-12)


def test_polytropic_work_hand_value_at_n_1_3():
    # -∫P dV = P0 V0 ((V0/V)^(n-1) - 1)/(n - 1) (Çengel, *Thermodynamics*, polytropic
    # boundary work): V0 -> V0/2 at n = 1.3 stores P0 V0 (2^0.3 - 1)/0.3 = 0.7792 P0 V0
    assert gas.polytropic_work(P0, V0, V0 / 2, 1.3) == pytest.approx(
        P0 * V0 * (2.0**0.3 - 1.0) / 0.3, rel=1e-12)
    # and expansion releases energy (negative work done on the gas)
    assert gas.polytropic_work(P0, V0, 2 * V0, 1.3) < 0 and gas.polytropic_work(
        P0, V0, 2 * V0, 1.0) == pytest.approx(-P0 * V0 * math.log(2.0), rel=1e-12)


def test_engagement_volume_hand_value_at_n_1_3():
    # the low gas reaches P_H0 when V = V_L0 (P_L0/P_H0)^(1/n); at n = 1.3 and a pressure
    # ratio of 1/2: 0.5^(1/1.3) = 0.5867 V_L0 (the exponent n instead gives 0.4061)
    assert gas.two_stage_engagement_volume(P0, V0, 2 * P0, 1.3) == pytest.approx(
        V0 * math.exp(math.log(0.5) / 1.3), rel=1e-12)


def test_second_stage_hand_value_at_n_1_3():
    # past engagement both gases share one pressure: P (V_e + V_H0)^n is conserved with
    # V_e from the hand value above; sweep 12 litres of the 17 + 9.4 litre total
    n, swept = 1.3, 0.012
    v_e = V0 * (P0 / PH) ** (1 / n)
    p_hand = PH * ((v_e + VH) / (V0 + VH - swept)) ** n
    p_low, p_high = gas.two_stage_pressures(swept, P0, V0, PH, VH, n)
    assert p_low == pytest.approx(p_hand, rel=1e-12) and p_high == pytest.approx(p_hand,
                                                                                  rel=1e-12)


def test_second_stage_engages_at_its_initial_pressure_and_is_continuous():
    n = 1.3
    v_e = gas.two_stage_engagement_volume(P0, V0, PH, n)
    swept = V0 - v_e
    lo = gas.two_stage_pressures(swept * (1 - 1e-9), P0, V0, PH, VH, n)
    hi = gas.two_stage_pressures(swept * (1 + 1e-9), P0, V0, PH, VH, n)
    # 1e-9 of the swept volume either side moves the pressure by ~n 1e-9 V/V_e: 1e-6 is
    # 10^3 x that and 10^-5 of the jump a wrong engagement volume makes
    assert lo[0] == pytest.approx(PH, rel=1e-6) and hi[0] == pytest.approx(PH, rel=1e-6)
    assert lo[1] == PH and hi[1] == pytest.approx(hi[0], rel=1e-12)


def test_first_stage_leaves_high_chamber_untouched():
    p_low, p_high = gas.two_stage_pressures(0.001, P0, V0, PH, VH, 1.3)
    assert p_high == PH
    assert p_low == pytest.approx(P0 * (V0 / (V0 - 0.001)) ** 1.3, rel=1e-12)


@pytest.mark.parametrize("n", [1.0, 1.3])
def test_two_stage_energy_derivative_is_pressure(n):
    swept = np.linspace(0.0, 0.02, 41)
    h = 1e-8
    de = (gas.two_stage_energy(swept + h, P0, V0, PH, VH, n)
          - gas.two_stage_energy(swept - h, P0, V0, PH, VH, n)) / (2 * h)
    p = gas.two_stage_pressures(swept, P0, V0, PH, VH, n)[0]
    np.testing.assert_allclose(de, p, rtol=1e-5)


def test_floats_and_arrays_agree():
    xs = np.array([0.0, 0.005, 0.012, 0.02])
    arr = gas.two_stage_pressures(xs, P0, V0, PH, VH, 1.3)[0]
    flt = [gas.two_stage_pressures(float(x), P0, V0, PH, VH, 1.3)[0] for x in xs]
    np.testing.assert_allclose(arr, flt, rtol=1e-14)


def test_large_high_chamber_arrays_stay_finite():
    # xp.where evaluates both stages: with a high chamber larger than the engagement volume
    # the unused branch's volume must still be positive (a NaN there warns, and warnings
    # are errors here)
    vh = 3 * V0
    xs = np.array([0.0, 0.004, 0.012, 0.03])
    p_low, p_high = gas.two_stage_pressures(xs, P0, V0, PH, vh, 1.3)
    assert np.all(np.isfinite(p_low)) and np.all(np.isfinite(p_high))
    assert np.all(np.isfinite(gas.two_stage_energy(xs, P0, V0, PH, vh, 1.3)))
