"""Elementwise helpers that take Python floats or numpy arrays.

numpy's ufuncs cost about a microsecond each on a scalar; an ODE right-hand
side calls the laws thousands of times with floats. These helpers use the
``math`` module for floats (``np.float64`` is a float too) and numpy for
arrays, so one law serves a single run's integrator and a vectorised batch.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["where", "maximum", "minimum", "tanh", "log", "sin", "cos", "arctan"]


def where(cond, a, b):
    """``a`` where ``cond`` else ``b``."""
    if isinstance(cond, (bool, np.bool_)):
        return a if cond else b
    return np.where(cond, a, b)


def maximum(a, b):
    """Elementwise maximum."""
    if isinstance(a, float) and isinstance(b, float):
        return a if a > b else b
    return np.maximum(a, b)


def minimum(a, b):
    """Elementwise minimum."""
    if isinstance(a, float) and isinstance(b, float):
        return a if a < b else b
    return np.minimum(a, b)


def tanh(x):
    """Hyperbolic tangent."""
    return math.tanh(x) if isinstance(x, float) else np.tanh(x)


def log(x):
    """Natural logarithm."""
    return math.log(x) if isinstance(x, float) else np.log(x)


def sin(x):
    """Sine."""
    return math.sin(x) if isinstance(x, float) else np.sin(x)


def arctan(x):
    """Arc tangent."""
    return math.atan(x) if isinstance(x, float) else np.arctan(x)


def cos(x):
    """Cosine."""
    return math.cos(x) if isinstance(x, float) else np.cos(x)
