"""Tyre laws at a deflected, non-rated point (where a wrong exponent or energy shows).

Tolerances: ``rel=1e-12`` for the same arithmetic written out; ``quad``'s 1e-10;
1e-6 for a central difference with h = 1e-7 m (truncation ~h^2 F''/F ~ 1e-10).
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from lgmodels.laws.tyre import (magic_formula_friction, power_law_tyre_energy,
                                power_law_tyre_force)

F_R, D_R, M = 1e5, 0.08, 1.2    # rated load [N], rated deflection [m], exponent [-]


def test_no_force_in_the_air():
    assert power_law_tyre_force(-0.01, F_R, D_R, M) == 0.0
    assert power_law_tyre_energy(-0.01, F_R, D_R, M) == 0.0
    assert power_law_tyre_force(0.0, F_R, D_R, M) == 0.0


def test_force_hand_value_off_the_rated_point():
    # F = F_r (δ/δ_r)^m (Currey, ch. 6) at δ = 5 cm: 1e5 0.625^1.2 = 56,927 N
    d = 0.05
    assert power_law_tyre_force(d, F_R, D_R, M) == pytest.approx(
        F_R * math.exp(M * math.log(d / D_R)), rel=1e-12)
    assert power_law_tyre_force(D_R, F_R, D_R, M) == pytest.approx(F_R, rel=1e-12)


def test_energy_is_the_integral_of_force():
    d = 0.05
    numeric, _ = quad(lambda x: F_R * (x / D_R) ** M, 0.0, d)
    assert power_law_tyre_energy(d, F_R, D_R, M) == pytest.approx(numeric, rel=1e-10)


def test_energy_derivative_is_force():
    d = np.linspace(0.01, 0.1, 10)
    h = 1e-7
    de = (power_law_tyre_energy(d + h, F_R, D_R, M)
          - power_law_tyre_energy(d - h, F_R, D_R, M)) / (2 * h)
    np.testing.assert_allclose(de, power_law_tyre_force(d, F_R, D_R, M), rtol=1e-6)


def test_magic_formula_hand_value():
    # μ = D sin(C atan(B κ)) (Pacejka, ch. 4) at κ = 0.1, D = 0.9, C = 1.9, B = 10:
    # atan(1) = π/4, 0.9 sin(1.9 π/4) = 0.8889
    assert magic_formula_friction(0.1, 0.9, 1.9, 10.0) == pytest.approx(
        0.9 * math.sin(1.9 * math.pi / 4), rel=1e-12)
    assert magic_formula_friction(-0.1, 0.9, 1.9, 10.0) == pytest.approx(
        -0.9 * math.sin(1.9 * math.pi / 4), rel=1e-12)
