import pytest

from lgmodels.laws import energy as e
from lgmodels.units import g0 as G


def test_free_drop_height_hand_calculation():
    # 10 ft/s = 3.048 m/s -> 0.4737 m (about 18.6 in)
    assert e.free_drop_height(3.048, G) == pytest.approx(3.048**2 / (2 * G))
    assert e.sink_speed_from_height(e.free_drop_height(2.0, G), G) == pytest.approx(2.0)


def test_required_stroke_and_reaction_factor_are_inverse():
    s = e.required_stroke(3.05, 0.9, 0.85, 0.47, 0.06, G)
    assert e.reaction_factor_from_stroke(3.05, s, 0.85, 0.47, 0.06, G) == pytest.approx(0.9)


def test_required_stroke_hand_calculation():
    # Currey/Raymer example numbers: V = 3.05 m/s, N = 1, eta = 0.8, no tyre
    assert e.required_stroke(3.05, 1.0, 0.8, 0.47, 0.0, G) == pytest.approx(
        3.05**2 / (2 * G * 0.8))


def test_equivalent_drop_mass_limits():
    assert e.equivalent_drop_mass(1000.0, 0.5, 0.5, 1.0) == pytest.approx(500.0)
    assert e.equivalent_drop_mass(1000.0, 0.5, 0.5, 0.0) == pytest.approx(1000.0)
    # work balance W_e (h + d) = W h + W (1 - L/W) d
    w_e = e.equivalent_drop_mass(1000.0, 0.4, 0.3, 0.6)
    assert w_e * 0.7 == pytest.approx(1000 * 0.4 + 1000 * 0.4 * 0.3)


def test_efficiency_and_reaction_factor():
    assert e.shock_absorber_efficiency(80.0, 100.0, 1.0) == pytest.approx(0.8)
    assert e.reaction_factor(2e5, 1e5) == 2.0
