import math

import pytest

from lgmodels.validation import (require_finite, require_in_range, require_non_negative,
                                 require_positive)


def test_messages_name_parameter_value_and_unit():
    with pytest.raises(ValueError, match=r"mass = -1.0 \[kg\] must be > 0"):
        require_positive("mass", -1.0, "kg")
    with pytest.raises(ValueError, match=r"damping = -2 \[N s/m\] must be >= 0"):
        require_non_negative("damping", -2, "N s/m")
    with pytest.raises(ValueError, match=r"cd = 1.5 \[-\] must be in \(0, 1\]"):
        require_in_range("cd", 1.5, "-", 0, 1, low_open=True)


@pytest.mark.parametrize("bad", [math.nan, math.inf, "abc", None])
def test_non_finite_and_non_numbers_are_rejected(bad):
    with pytest.raises(ValueError, match="area"):
        require_finite("area", bad, "m^2")


def test_valid_values_pass_through_as_float():
    assert require_positive("x", 2, "m") == 2.0
    assert require_in_range("x", 1.0, "-", 1.0, 2.0) == 1.0


@pytest.mark.parametrize("zero", [0.0, -0.0, 0])
def test_zero_is_not_positive_but_is_non_negative(zero):
    # the boundary the two sign checks share their code on: only the strict one rejects it
    with pytest.raises(ValueError, match=r"must be > 0"):
        require_positive("stroke", zero, "m")
    assert require_non_negative("stroke", zero, "m") == 0.0
