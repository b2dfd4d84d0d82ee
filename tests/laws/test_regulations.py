"""Certification drop-test conditions against the rules' own numbers.

The rules quote inches and ft/s to 2-3 digits, exact after conversion:
``pytest.approx``'s default ``rel=1e-6`` is rounding only.
"""

import pytest

from lgmodels import units as u
from lgmodels.laws import regulations as r


def test_transport_sink_speeds():
    assert r.transport_sink_speed("landing") == pytest.approx(3.048)
    assert r.transport_sink_speed("takeoff") == pytest.approx(1.8288)
    assert r.transport_sink_speed("reserve") == pytest.approx(3.6576)
    with pytest.raises(ValueError, match="condition = 'crash': use one of landing, takeoff, reserve"):
        r.transport_sink_speed("crash")


def test_small_aeroplane_drop_height_and_bounds():
    ws = 16.0 * u.lbf / u.ft**2                      # 16 psf -> 3.6 * 4 = 14.4 in
    assert r.small_aeroplane_drop_height(ws) / u.inch == pytest.approx(14.4)
    assert r.small_aeroplane_drop_height(1.0 * u.lbf / u.ft**2) / u.inch == pytest.approx(9.2)
    assert r.small_aeroplane_drop_height(100 * u.lbf / u.ft**2) / u.inch == pytest.approx(18.7)
    # any positive wing loading is valid (the 9.2 in floor applies), zero is not
    assert r.small_aeroplane_drop_height(0.5) / u.inch == pytest.approx(9.2)
    with pytest.raises(ValueError, match=r"wing_loading = 0.0 \[Pa\] must be > 0"):
        r.small_aeroplane_drop_height(0.0)


def test_rotorcraft_and_effective_mass():
    assert r.rotorcraft_drop_height() / u.inch == pytest.approx(8.0)
    assert r.rotorcraft_drop_height(reserve=True) / u.inch == pytest.approx(12.0)
    assert r.effective_drop_weight_ratio(0.2, 0.2, 2 / 3) == pytest.approx((0.2 + 0.2 / 3) / 0.4)
