"""The float/array helpers: numpy's values on arrays, and plain floats on floats.

The float path exists for speed (an ODE right-hand side calls the laws with
Python floats; numpy's ufuncs cost about a microsecond each on a scalar), so a
float in must give a ``float`` out, not a numpy scalar. Values are compared
exactly: ``math`` and numpy agree to the last bit on these functions here, and
where they might not the tolerance is 1 ulp (``rtol=2e-16``).
"""

import math

import numpy as np
import pytest

from lgmodels.laws import _xp as xp

X = np.array([-1.5, -0.25, 0.0, 0.3, 2.0])


@pytest.mark.parametrize("name,ref", [("tanh", np.tanh), ("sin", np.sin),
                                      ("arctan", np.arctan)])
def test_unary_helpers_on_floats_and_arrays(name, ref):
    f = getattr(xp, name)
    np.testing.assert_allclose(f(X), ref(X), rtol=2e-16, atol=0)
    for x in X:
        y = f(float(x))
        assert type(y) is float and y == pytest.approx(float(ref(x)), rel=2e-16, abs=0)


def test_log_on_floats_and_arrays():
    pos = np.array([0.1, 1.0, 2.5])
    np.testing.assert_allclose(xp.log(pos), np.log(pos), rtol=2e-16)
    assert type(xp.log(2.5)) is float and xp.log(2.5) == pytest.approx(math.log(2.5), rel=2e-16)


def test_maximum_and_minimum():
    assert type(xp.maximum(0.3, 0.2)) is float and xp.maximum(0.3, 0.2) == 0.3
    assert xp.maximum(0.2, 0.3) == 0.3 and xp.minimum(0.2, 0.3) == 0.2
    assert type(xp.minimum(0.3, 0.2)) is float and xp.minimum(0.3, 0.2) == 0.2
    np.testing.assert_array_equal(xp.maximum(X, 0.0), np.maximum(X, 0.0))
    np.testing.assert_array_equal(xp.minimum(X, 0.0), np.minimum(X, 0.0))
    # a float against an array broadcasts, as numpy does
    np.testing.assert_array_equal(xp.maximum(0.0, X), np.maximum(0.0, X))
    np.testing.assert_array_equal(xp.minimum(0.0, X), np.minimum(0.0, X))


def test_where():
    assert xp.where(True, 1.0, 2.0) == 1.0 and xp.where(False, 1.0, 2.0) == 2.0
    assert xp.where(np.bool_(False), 1.0, 2.0) == 2.0
    np.testing.assert_array_equal(xp.where(X > 0, X, -X), np.abs(X))
