"""Strut force balance, end stops and friction against hand values.

Tolerances: ``rel=1e-12`` (the hand value is the same arithmetic in another
order); end-stop values are exact binary fractions and compared exactly.
"""

import math

import numpy as np
import pytest

from lgmodels.laws.strut import (coulomb_friction, end_stop_energy, end_stop_force,
                                 two_chamber_strut_force)

K, C, S_MAX = 1e9, 1e6, 0.5     # stop stiffness [N/m], damping [N s/m], stroke [m]


def test_strut_force_balance_of_paper_004():
    # three different areas, P_H != P_L: each term of F = P_L (A_L - A_I) + (P_H + ΔP_I) A_I
    # - (P_L + ΔP_E) A_E (paper 004, sec. 6.4) written out
    f = two_chamber_strut_force(p_low=1e6, p_inner=2e6, dp_inner=5e5, dp_recoil=1e5,
                                area_low=0.04, area_inner=0.03, area_recoil=0.005)
    assert f == pytest.approx(1e6 * 0.01 + 2.5e6 * 0.03 - 1.1e6 * 0.005, rel=1e-12)


def test_end_stops_act_only_when_penetrated_and_never_pull():
    assert end_stop_force(0.3, 5.0, S_MAX, K, C) == 0.0
    assert end_stop_force(0.3, -5.0, S_MAX, K, C) == 0.0
    assert end_stop_force(0.501, 0.0, S_MAX, K, C) == pytest.approx(1e6, rel=1e-9)
    assert end_stop_force(-0.001, 0.0, S_MAX, K, C) == pytest.approx(-1e6, rel=1e-9)
    # leaving the bump stop fast: the damper would pull, the stop gives zero instead
    assert end_stop_force(0.5001, -10.0, S_MAX, K, C) == 0.0
    assert end_stop_energy(np.array([-0.001, 0.2, 0.502]), S_MAX, K) == pytest.approx(
        [500.0, 0.0, 2000.0], rel=1e-9)


def test_end_stops_in_rebound():
    # bump stop, 1 mm in and leaving at 0.4 m/s: spring 1e6 N less damper 4e5 N still pushes
    assert end_stop_force(0.501, -0.4, S_MAX, K, C) == pytest.approx(1e6 - 4e5, rel=1e-9)
    # bump stop, entering at 0.4 m/s: both push
    assert end_stop_force(0.501, 0.4, S_MAX, K, C) == pytest.approx(1e6 + 4e5, rel=1e-9)
    # top-out, 1 mm past full extension and still extending at 0.4 m/s: both pull back
    assert end_stop_force(-0.001, -0.4, S_MAX, K, C) == pytest.approx(-(1e6 + 4e5), rel=1e-9)
    # top-out, recompressing at 0.4 m/s: the damper eases the spring, never reverses it
    assert end_stop_force(-0.001, 0.4, S_MAX, K, C) == pytest.approx(-(1e6 - 4e5), rel=1e-9)
    assert end_stop_force(-0.001, 10.0, S_MAX, K, C) == 0.0


def test_end_stops_work_on_arrays_as_on_floats():
    s = np.array([-0.001, -0.001, 0.2, 0.501, 0.501])
    v = np.array([-0.4, 10.0, 1.0, -0.4, -10.0])
    expected = [end_stop_force(float(a), float(b), S_MAX, K, C) for a, b in zip(s, v)]
    np.testing.assert_array_equal(end_stop_force(s, v, S_MAX, K, C), expected)


def test_friction_opposes_motion():
    assert coulomb_friction(1.0, 100.0, 1e-3) == pytest.approx(100.0, rel=1e-12)
    assert coulomb_friction(-1.0, 100.0, 1e-3) == pytest.approx(-100.0, rel=1e-12)
    assert coulomb_friction(0.0, 100.0, 1e-3) == 0.0
    # inside the smoothing band: F tanh(v / v_s) at v = v_s / 2, tanh(0.5) = 0.46212
    assert coulomb_friction(0.5e-3, 100.0, 1e-3) == pytest.approx(
        100.0 * math.tanh(0.5), rel=1e-12)
