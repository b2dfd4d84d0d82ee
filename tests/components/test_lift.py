import pytest

from lgmodels.components import Lift


def test_lift_dumping_ramps_between_the_two_ratios():
    lift = Lift(1.0, 0.2, dump_delay=0.1, dump_time=0.3)
    assert lift.fraction(0.05) == 1.0
    assert lift.fraction(0.25) == pytest.approx(0.6)
    assert lift.fraction(1.0) == pytest.approx(0.2)
    assert Lift(0.7).fraction(5.0) == 0.7


@pytest.mark.parametrize("kw,match", [({"ratio": 2.0}, r"ratio = 2.0 \[-\]"),
                                      ({"dump_time": 0.0}, r"dump_time = 0.0 \[s\]")])
def test_invalid_lift(kw, match):
    with pytest.raises(ValueError, match=match):
        Lift(**kw)
