"""Energy methods at non-special points (tyre deflected, lift neither 0 nor 1, η != 1).

Hand values come from the work-energy balance written out here (Currey,
*Aircraft Landing Gear Design*, ch. 2; CS 25.723), not from the law under
test. Tolerances ``rel=1e-12``: the same arithmetic in another order.
"""

import math

import pytest

from lgmodels.laws import energy as e
from lgmodels.units import g0 as G


def test_free_drop_height_hand_calculation():
    # 10 ft/s = 3.048 m/s -> h = V^2 / 2g = 0.4737 m (about 18.6 in)
    assert e.free_drop_height(3.048, G) == pytest.approx(3.048**2 / (2 * G), rel=1e-12)
    # and back: V = sqrt(2 g h)
    assert e.sink_speed_from_height(0.4737, G) == pytest.approx(math.sqrt(2 * G * 0.4737),
                                                                rel=1e-12)


def test_required_stroke_balances_the_energy_with_the_tyre_deflected():
    # ½ m V^2 = N m g (η S + η_t S_t): the kinetic energy absorbed at a peak load N W by the
    # strut (efficiency η over stroke S) and the tyre (η_t over S_t), with lift = weight
    v, n, eta, eta_t, s_t = 3.05, 1.8, 0.82, 0.47, 0.06
    s = e.required_stroke(v, n, eta, eta_t, s_t, G)
    assert 0.5 * v**2 == pytest.approx(n * G * (eta * s + eta_t * s_t), rel=1e-12)
    assert e.reaction_factor_from_stroke(v, s, eta, eta_t, s_t, G) == pytest.approx(n, rel=1e-12)
    # hand value: 9.3025 / (2 9.80665 0.82 1.8) - 0.47 0.06 / 0.82 = 0.31697 m
    assert s == pytest.approx(3.05**2 / (2 * G * 0.82 * 1.8) - 0.47 * 0.06 / 0.82, rel=1e-12)


def test_equivalent_drop_mass_balances_the_work():
    # W_e (h + d) = W h + W (1 - L/W) d (paper 004, sec. 6.6.1; CS 25.723) at L/W = 0.6
    w, h, d, lift = 1000.0, 0.4, 0.3, 0.6
    w_e = e.equivalent_drop_mass(w, h, d, lift)
    assert w_e * (h + d) == pytest.approx(w * h + w * (1 - lift) * d, rel=1e-12)
    assert w_e == pytest.approx(520 / 0.7, rel=1e-12)
    # limits: full lift leaves only the free-drop share, no lift the whole mass
    assert e.equivalent_drop_mass(1000.0, 0.5, 0.5, 1.0) == pytest.approx(500.0, rel=1e-12)
    assert e.equivalent_drop_mass(1000.0, 0.5, 0.5, 0.0) == pytest.approx(1000.0, rel=1e-12)


def test_efficiency_and_reaction_factor():
    # η = ∫F ds / (F_max S_max): 12 kJ absorbed over 0.4 m at a 50 kN peak is 0.6
    assert e.shock_absorber_efficiency(12e3, 50e3, 0.4) == pytest.approx(0.6, rel=1e-12)
    assert e.reaction_factor(2e5, 8e4) == pytest.approx(2.5, rel=1e-12)
