"""Brake and actuator sizing laws against hand values.

Hand values are written out from the power and energy balances; ``pytest.approx``'s
default ``rel=1e-6`` is far below any wrong factor (2π, a gear ratio, an efficiency).
"""

import math

import pytest

from lgmodels.laws import systems as s


def test_brake_energy_and_heat_pack_hand_calculation():
    e = s.brake_energy(95000.0, 50.0, 8, 0.9)
    assert e == pytest.approx(0.9 * 95000 * 2500 / 16)
    assert s.heat_pack_mass(e, 1400.0, 500.0) == pytest.approx(e / 7e5)


def test_screw_actuator_table5_hand_calculation():
    # 100 kN, 5 mm lead, 0.75 screw, ratio 3, 0.97 gearbox
    t = s.screw_motor_torque(1e5, 0.005, 0.75, 3.0, 0.97)
    assert t == pytest.approx(1e5 * 0.005 / (2 * math.pi * 0.75) / 2.91)
    w = s.screw_motor_speed(0.07, 0.005, 3.0)
    assert w * 60 / (2 * math.pi) == pytest.approx(2520.0)
    assert s.motor_corner_power(t, w) == pytest.approx(t * w)
