"""Orifices: direction, metering pin and the pressure drop against the orifice equation.

Tolerances ``rel=1e-12``: hand values of the same arithmetic in another order.
"""

import math

import numpy as np
import pytest

from lgmodels.components import Orifice


def test_direction_dependent_area():
    o = Orifice(area_compression=1e-3, area_recoil=2e-4)
    assert o.area(0.1, 0.01) == 1e-3
    assert o.area(0.1, 0.0) == 1e-3
    assert o.area(0.1, -0.01) == 2e-4
    assert Orifice(1e-3).area(0.1, -0.01) == 1e-3
    np.testing.assert_array_equal(o.area(np.zeros(3), np.array([0.01, 0.0, -0.01])),
                                  [1e-3, 1e-3, 2e-4])


def test_metering_pin_scales_area_with_stroke():
    o = Orifice(1e-3, 4e-4, pin_stroke=(0.0, 0.5), pin_factor=(1.0, 0.5))
    assert o.area(0.25, 0.01) == pytest.approx(0.75e-3, rel=1e-12)
    assert o.area(0.25, -0.01) == pytest.approx(0.75 * 4e-4, rel=1e-12)
    assert o.area(0.6, 0.01) == pytest.approx(0.5e-3, rel=1e-12)       # held past the table
    # the pressure drop sees the pinned area at that stroke: ½ ρ (Q / (Cd a))^2, Cd 0.7
    assert o.pressure_drop(0.01, 0.25, 850.0) == pytest.approx(
        0.5 * 850.0 * (0.01 / (0.7 * 0.75e-3)) ** 2, rel=1e-12)


def test_pressure_drop_is_the_orifice_equation():
    # Q = Cd a sqrt(2 ΔP/ρ) (White, *Fluid Mechanics*, sec. 6.12) solved for ΔP, Cd = 0.8,
    # recoil area in recoil; handing Cd to the law as k_s (1/Cd^2) would give Cd^3 of this
    o = Orifice(1e-3, 5e-4, discharge_coefficient=0.8)
    for q, a in ((0.01, 1e-3), (-0.01, 5e-4)):
        hand = math.copysign(0.5 * 850.0 * (q / (0.8 * a)) ** 2, q)
        assert o.pressure_drop(q, 0.0, 850.0) == pytest.approx(hand, rel=1e-12)
    assert o.k_s == pytest.approx(1 / 0.64, rel=1e-12)
    assert Orifice(1e-3).discharge_coefficient == 0.7


@pytest.mark.parametrize("kw,match", [
    ({"area_compression": 0.0}, r"area_compression = 0.0 \[m\^2\]"),
    ({"area_compression": 1e-3, "area_recoil": -1.0}, r"area_recoil = -1.0 \[m\^2\]"),
    ({"area_compression": 1e-3, "area_recoil": 0.0}, r"area_recoil = 0.0 \[m\^2\]"),
    ({"area_compression": 1e-3, "discharge_coefficient": 0.0},
     r"discharge_coefficient = 0.0 \[-\] must be in \(0.0, 1.0\]"),
    ({"area_compression": 1e-3, "discharge_coefficient": 1.01}, "discharge_coefficient"),
    ({"area_compression": 1e-3, "pin_stroke": (0.0, 0.1), "pin_factor": (1.0,)},
     r"^pin_stroke and pin_factor \[m, -\] must have the same length$"),
    ({"area_compression": 1e-3, "pin_stroke": (0.0, 0.0), "pin_factor": (1.0, 0.5)},
     r"pin_stroke = \(0.0, 0.0\) \[m\] must increase"),
    ({"area_compression": 1e-3, "pin_stroke": (0.0, 0.1), "pin_factor": (1.0, 0.0)},
     r"pin_factor = 0.0 \[-\]"),
])
def test_invalid_orifice(kw, match):
    with pytest.raises(ValueError, match=match):
        Orifice(**kw)


def test_full_discharge_coefficient_is_allowed():
    assert Orifice(1e-3, discharge_coefficient=1.0).k_s == 1.0
