"""SI conversion constants for the units the papers use, and unit strings parsed at the edges.

Every model in lgmodels works in SI floats. A paper's value is converted once,
where it is entered: ``stroke = 18 * u.inch``; a result is converted back only
for display: ``force / u.lbf``.

Unit *strings* (a spec's ``"2500 N s/m"``, a ``data/`` file's ``unit`` column)
are parsed by pint (:func:`factor`, :func:`to_si`, :func:`parse_quantity`), which
knows every common engineering spelling (``kN/m``, ``lbf/in``, ``in^2``,
``cm^3``, ``ft/min``, ``t``, ``l``) and checks the dimension. pint stays at the
edges: it returns plain SI floats, and nothing inside the models sees a pint
quantity. Its registry costs about half a second to build, so it is built on
first use only.
"""

from __future__ import annotations

import functools
import math
import re

__all__ = ["m", "mm", "cm", "inch", "ft", "kg", "lb", "s", "ms", "minute", "N", "kN", "lbf", "Pa",
           "bar", "MPa", "psi", "J", "kJ", "MJ", "W", "kW", "N_m", "rad", "deg", "rpm", "m_s",
           "mm_s", "ft_s", "knot", "m2", "m3", "mm2", "litre", "K", "degC_delta", "percent", "one",
           "g0", "registry", "factor", "same_dimension", "si_unit", "SI_UNIT", "UNIT_FACTORS",
           "parse_quantity", "to_si"]

# length [m]
m = 1.0
mm = 1e-3
cm = 1e-2
inch = 0.0254
ft = 0.3048

# mass [kg]
kg = 1.0
lb = 0.45359237

# time [s]
s = 1.0
ms = 1e-3
minute = 60.0

# force [N]
N = 1.0
kN = 1e3
lbf = 4.4482216152605

# pressure [Pa]
Pa = 1.0
bar = 1e5
MPa = 1e6
psi = lbf / inch**2

# energy, power, torque
J = 1.0
kJ = 1e3
MJ = 1e6
W = 1.0
kW = 1e3
N_m = 1.0

# angle [rad], angular speed [rad/s]
rad = 1.0
deg = math.pi / 180.0
rpm = 2.0 * math.pi / 60.0

# speed [m/s]
m_s = 1.0
mm_s = 1e-3
ft_s = ft
knot = 1852.0 / 3600.0

# volume [m^3], area [m^2]
m2 = 1.0
m3 = 1.0
mm2 = 1e-6
litre = 1e-3

# temperature difference [K]
K = 1.0
degC_delta = 1.0

# dimensionless
percent = 1e-2
one = 1.0

#: standard gravity [m/s^2]
g0 = 9.80665

#: Display name of the SI unit of the spellings the data files use (any other
#: spelling pint knows gets the SI unit of its dimension, see :data:`SI_UNIT`).
_SI_DISPLAY: dict[str, str] = {
    "m": "m", "mm": "m", "cm": "m", "in": "m", "ft": "m",
    "kg": "kg", "lb": "kg", "s": "s", "ms": "s",
    "N": "N", "kN": "N", "lbf": "N",
    "Pa": "Pa", "bar": "Pa", "MPa": "Pa", "psi": "Pa",
    "J": "J", "kJ": "J", "MJ": "J", "W": "W", "kW": "W",
    "N m": "N m", "N·m": "N m", "rad": "rad", "deg": "rad", "rpm": "rad/s",
    "m/s": "m/s", "mm/s": "m/s", "ft/s": "m/s", "kt": "m/s",
    "m^2": "m^2", "cm^2": "m^2", "mm^2": "m^2", "m^3": "m^3", "L": "m^3",
    "K": "K", "degC": "K", "kg/m^3": "kg/m^3", "J/kg/K": "J/kg/K",
    "N/m": "N/m", "N/mm": "N/m", "N*s/m": "N s/m", "N*s/mm": "N s/m", "kg m^2": "kg m^2",
    "in/s": "m/s", "deg/s": "rad/s", "%": "1", "1": "1", "-": "1",
}

#: SI units in the order a dimension is named by (first match wins: J before N m)
_SI_NAMES = ("1", "m", "kg", "s", "N", "Pa", "J", "W", "m/s", "m/s^2", "m^2", "m^3",
             "kg/m^3", "N/m", "N s/m", "rad/s", "K", "J/kg/K", "kg m^2", "N s^2/m", "m^3/s")

#: spellings pint reads differently from the data files: a dimensionless mark, a
#: temperature *difference* (degC in the data is always a difference), the middle dot
_ALIASES = {"-": "dimensionless", "1": "dimensionless", "%": "percent", "degC": "delta_degC"}


@functools.lru_cache(maxsize=1)
def registry():
    """The pint unit registry (built once, on first use)."""
    import pint

    return pint.UnitRegistry()


def _pint_spelling(unit: str) -> str:
    unit = unit.strip()
    return _ALIASES.get(unit, unit.replace("·", " "))


@functools.lru_cache(maxsize=512)
def _parsed(unit: str):
    """``(factor to SI, dimensionality)`` of a unit spelling; ``ValueError`` if pint cannot read it."""
    import pint

    if not isinstance(unit, str) or not unit.strip():
        raise ValueError(f"unknown unit {unit!r}: give a unit such as 'm', 'N s/m' or '-'")
    try:
        q = registry().Quantity(1.0, _pint_spelling(unit))
        base = q.to_base_units()
    except (pint.errors.PintError, AttributeError, TypeError, ValueError, SyntaxError,
            KeyError, AssertionError):
        raise ValueError(f"unknown unit {unit!r}: not a unit pint can read "
                         "(e.g. 'm', 'kN/m', 'N s/m', 'lbf/in', 'in^2', '-')") from None
    if q.units == registry().Quantity(1.0, "delta_degC").units:
        return 1.0, base.dimensionality   # a temperature difference: 1 K per degC
    return float(base.magnitude), base.dimensionality


def factor(unit: str) -> float:
    """Factor that converts a value in ``unit`` to SI (``factor("lbf/in") == 175.13``).

    Parameters
    ----------
    unit : str, any spelling pint reads (``"lbf/in"``, ``"N s/m"``, ``"-"``)

    Raises
    ------
    ValueError  if pint cannot read ``unit``
    """
    return _parsed(unit)[0]


def same_dimension(unit: str, expected: str) -> bool:
    """True if ``unit`` measures the same kind of quantity as ``expected`` (an SI unit).

    Parameters
    ----------
    unit, expected : str, spellings pint reads (``"lbf/in"``, ``"N/m"``)
    """
    return _parsed(unit)[1] == _parsed(expected)[1]


def si_unit(unit: str) -> str:
    """The SI unit (display spelling) a value in ``unit`` converts to.

    Parameters
    ----------
    unit : str, any spelling pint reads (``"kN/m"`` -> ``"N/m"``)
    """
    if unit in _SI_DISPLAY:
        return _SI_DISPLAY[unit]
    dim = _parsed(unit)[1]
    for name in _SI_NAMES:
        if _parsed(name)[1] == dim:
            return name
    return str(registry().Quantity(1.0, _pint_spelling(unit)).to_base_units().units)


class _SIUnits(dict):
    """``SI_UNIT[spelling]``: the SI unit of any spelling pint reads (computed when asked)."""

    def __missing__(self, unit: str) -> str:
        try:
            name = si_unit(unit)
        except ValueError as exc:
            raise KeyError(str(exc)) from None
        self[unit] = name
        return name


#: SI unit each data-file unit converts to (for display of converted values).
SI_UNIT: dict[str, str] = _SIUnits(_SI_DISPLAY)

#: data-file spelling -> factor to SI for the spellings the data files use (kept for
#: callers that read the table; :func:`to_si` accepts every spelling pint reads).
UNIT_FACTORS: dict[str, float] = {
    "m": m, "mm": mm, "cm": cm, "in": inch, "ft": ft,
    "kg": kg, "lb": lb,
    "s": s, "ms": ms,
    "N": N, "kN": kN, "lbf": lbf,
    "Pa": Pa, "bar": bar, "MPa": MPa, "psi": psi,
    "J": J, "kJ": kJ, "MJ": MJ,
    "W": W, "kW": kW, "N m": N_m, "N·m": N_m,
    "rad": rad, "deg": deg, "rpm": rpm,
    "m/s": m_s, "mm/s": mm_s, "ft/s": ft_s, "kt": knot,
    "m^2": m2, "cm^2": cm**2, "mm^2": mm2, "m^3": m3, "L": litre,
    "K": K, "degC": degC_delta,
    "kg/m^3": 1.0, "J/kg/K": 1.0, "N/m": 1.0, "N/mm": 1e3, "N*s/m": 1.0, "N*s/mm": 1e3,
    "kg m^2": 1.0, "in/s": inch, "deg/s": deg,
    "%": percent, "1": one, "-": one,
}

_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?inf|nan)\s*(.*?)\s*$",
                     re.IGNORECASE)


def parse_quantity(text: str, expected: str) -> float:
    """``"<number> <unit>"`` in SI, the unit checked to measure what ``expected`` does.

    A bare number is taken as already in SI (``expected``).

    Parameters
    ----------
    text : str  e.g. ``"2500 N s/m"``, ``"18 in"``, ``"0.8"``
    expected : str  the SI unit of the quantity (``"N s/m"``; ``"1"`` for a ratio)

    Raises
    ------
    ValueError  naming the text, the unit and ``expected`` when the number or unit
                cannot be read or the unit measures something else
    """
    match = _NUMBER.match(text) if isinstance(text, str) else None
    if match is None:
        raise ValueError(f"{text!r}: expected '<number> <unit>' in {expected}")
    number, unit = float(match.group(1)), match.group(2)
    if not unit:
        return number
    try:
        f = factor(unit)
    except ValueError:
        raise ValueError(f"{text!r}: unknown unit {unit!r} (expected a unit of {expected}, "
                         f"e.g. '{expected}')") from None
    if not same_dimension(unit, expected):
        raise ValueError(f"{text!r}: {unit!r} is not a unit of {expected}")
    return number * f


def to_si(value: float, unit: str) -> float:
    """Convert ``value`` given in ``unit`` (any spelling pint reads) to SI.

    Parameters
    ----------
    value : float [``unit``]; unit : str, any spelling pint reads (``"bar"``, ``"in"``)

    Raises
    ------
    ValueError
        If pint cannot read ``unit``.
    """
    return float(value) * factor(unit)
