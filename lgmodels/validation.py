"""Parameter checks shared by the components: one message format everywhere.

Every check raises ``ValueError`` naming the parameter, its value and its unit,
so that a wrong input is found where it is entered, not as a NaN downstream.
"""

from __future__ import annotations

import math

__all__ = ["require_finite", "require_positive", "require_non_negative", "require_in_range"]


def _fmt(name: str, value: float, unit: str) -> str:
    return f"{name} = {value!r} [{unit}]"


def require_finite(name: str, value: float, unit: str) -> float:
    """Return ``value`` as float if finite, else raise ``ValueError``.

    Parameters
    ----------
    name : str, the parameter's name for the message; value : float [``unit``];
    unit : str, the unit of ``value`` for the message (``"-"`` if dimensionless)
    """
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{_fmt(name, value, unit)} is not a number") from None
    if not math.isfinite(v):
        raise ValueError(f"{_fmt(name, value, unit)} must be finite")
    return v


def require_positive(name: str, value: float, unit: str) -> float:
    """Return ``value`` if finite and > 0, else raise ``ValueError``.

    Parameters
    ----------
    name : str, the parameter's name for the message; value : float [``unit``];
    unit : str, the unit of ``value`` for the message (``"-"`` if dimensionless)
    """
    return _require_sign(name, value, unit, zero_allowed=False)


def require_non_negative(name: str, value: float, unit: str) -> float:
    """Return ``value`` if finite and >= 0, else raise ``ValueError``.

    Parameters
    ----------
    name : str, the parameter's name for the message; value : float [``unit``];
    unit : str, the unit of ``value`` for the message (``"-"`` if dimensionless)
    """
    return _require_sign(name, value, unit, zero_allowed=True)


def _require_sign(name: str, value: float, unit: str, zero_allowed: bool) -> float:
    """The one check behind :func:`require_positive` and :func:`require_non_negative`."""
    v = require_finite(name, value, unit)
    if v < 0.0 or (v == 0.0 and not zero_allowed):
        raise ValueError(f"{_fmt(name, value, unit)} must be {'>=' if zero_allowed else '>'} 0")
    return v


def require_in_range(
    name: str, value: float, unit: str, low: float, high: float,
    *, low_open: bool = False, high_open: bool = False,
) -> float:
    """Return ``value`` if inside [low, high] (ends open as asked), else raise.

    Parameters
    ----------
    name : str, the parameter's name for the message; value : float [``unit``];
    unit : str, the unit of ``value`` for the message (``"-"`` if dimensionless)
    low, high : float [``unit``] ends of the range
    low_open, high_open : bool, exclude that end of the range
    """
    v = require_finite(name, value, unit)
    below = v <= low if low_open else v < low
    above = v >= high if high_open else v > high
    if below or above:
        lb, rb = ("(" if low_open else "["), (")" if high_open else "]")
        raise ValueError(f"{_fmt(name, value, unit)} must be in {lb}{low}, {high}{rb}")
    return v
