"""Tyres: a deflected set of tyres in parallel against the power law written out.

Tolerances ``rel=1e-12``: hand values of the same arithmetic in another order.
"""

import pytest

from lgmodels.components import Tyre


def test_tyres_in_parallel_off_the_rated_point():
    t = Tyre(rated_load=1e5, rated_deflection=0.08, exponent=1.2, count=4)
    # F = n F_r (δ/δ_r)^m at δ = 5 cm (Currey, ch. 6); energy ∫F dδ = F δ / (m + 1)
    f = 4 * 1e5 * (0.05 / 0.08) ** 1.2
    assert t.force(0.05) == pytest.approx(f, rel=1e-12)
    assert t.energy(0.05) == pytest.approx(f * 0.05 / 2.2, rel=1e-12)
    assert t.force(0.08) == pytest.approx(4e5, rel=1e-12)
    assert t.force(-0.01) == 0.0 and t.energy(-0.01) == 0.0


def test_linear_tyre():
    t = Tyre.linear(2e6, count=2, max_deflection=0.1)
    assert t.force(0.01) == pytest.approx(4e4, rel=1e-12)
    assert t.energy(0.01) == pytest.approx(0.5 * 4e6 * 0.01**2, rel=1e-12)
    assert (t.exponent, t.max_deflection) == (1.0, 0.1)
    assert Tyre.linear(2e6).count == 1 and Tyre.linear(2e6).max_deflection is None
    assert Tyre(rated_load=1e5, rated_deflection=0.08).count == 1
    with pytest.raises(ValueError, match=r"stiffness = 0.0 \[N/m\]"):
        Tyre.linear(0.0)


@pytest.mark.parametrize("kw,match", [({"rated_load": 0.0}, r"rated_load = 0.0 \[N\]"),
                                      ({"rated_deflection": 0.0}, r"rated_deflection = 0.0 \[m\]"),
                                      ({"count": 0}, r"count = 0 \[-\] must be a whole number"),
                                      ({"count": 1.5}, r"count = 1.5 \[-\] must be a whole"),
                                      ({"exponent": 5.0}, r"exponent = 5.0 \[-\]"),
                                      ({"exponent": 0.4}, r"exponent = 0.4 \[-\]"),
                                      ({"exponent": 3.5}, r"exponent = 3.5 \[-\]"),
                                      ({"max_deflection": 0.0}, r"max_deflection = 0.0 \[m\]")])
def test_invalid_tyre(kw, match):
    base = dict(rated_load=1e5, rated_deflection=0.08)
    with pytest.raises(ValueError, match=match):
        Tyre(**{**base, **kw})


def test_valid_edges():
    assert Tyre(1e5, 0.08, exponent=0.5).exponent == 0.5
    assert Tyre(1e5, 0.08, exponent=3.0).exponent == 3.0
    assert Tyre(1e5, 0.08, count=1).count == 1
