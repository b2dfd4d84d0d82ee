"""SI conversion constants for the units the papers use.

Every model in lgmodels works in SI floats. A paper's value is converted once,
where it is entered: ``stroke = 18 * u.inch``; a result is converted back only
for display: ``force / u.lbf``.
"""

from __future__ import annotations

import math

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

#: Spelling used in data files' ``unit`` column -> factor to SI.
UNIT_FACTORS: dict[str, float] = {
    "m": m, "mm": mm, "cm": cm, "in": inch, "ft": ft,
    "kg": kg, "lb": lb,
    "s": s, "ms": ms,
    "N": N, "kN": kN, "lbf": lbf,
    "Pa": Pa, "bar": bar, "MPa": MPa, "psi": psi,
    "J": J, "kJ": kJ, "MJ": MJ,
    "W": W, "kW": kW, "N m": N_m, "N·m": N_m,
    "rad": rad, "deg": deg, "rpm": rpm,
    "m/s": m_s, "mm/s": mm_s, "ft/s": ft_s, "kt": knot, "m/s^2": 1.0, "ft/s^2": ft,
    "m^2": m2, "cm^2": cm**2, "mm^2": mm2, "m^3": m3, "L": litre,
    "K": K, "degC": degC_delta,
    "kg/m^3": 1.0, "J/kg/K": 1.0, "N/m": 1.0, "N/mm": 1e3, "N*s/m": 1.0, "N*s/mm": 1e3,
    "kg m^2": 1.0, "in/s": inch, "deg/s": deg,
    "%": percent, "1": one, "-": one,
}

#: SI unit each data-file unit converts to (for display of converted values).
SI_UNIT: dict[str, str] = {
    "m": "m", "mm": "m", "cm": "m", "in": "m", "ft": "m",
    "kg": "kg", "lb": "kg", "s": "s", "ms": "s",
    "N": "N", "kN": "N", "lbf": "N",
    "Pa": "Pa", "bar": "Pa", "MPa": "Pa", "psi": "Pa",
    "J": "J", "kJ": "J", "MJ": "J", "W": "W", "kW": "W",
    "N m": "N m", "N·m": "N m", "rad": "rad", "deg": "rad", "rpm": "rad/s",
    "m/s": "m/s", "mm/s": "m/s", "ft/s": "m/s", "kt": "m/s", "m/s^2": "m/s^2", "ft/s^2": "m/s^2",
    "m^2": "m^2", "cm^2": "m^2", "mm^2": "m^2", "m^3": "m^3", "L": "m^3",
    "K": "K", "degC": "K", "kg/m^3": "kg/m^3", "J/kg/K": "J/kg/K",
    "N/m": "N/m", "N/mm": "N/m", "N*s/m": "N s/m", "N*s/mm": "N s/m", "kg m^2": "kg m^2", "in/s": "m/s", "deg/s": "rad/s",
    "%": "1", "1": "1", "-": "1",
}


def to_si(value: float, unit: str) -> float:
    """Convert ``value`` given in ``unit`` (a data-file spelling) to SI.

    Raises
    ------
    ValueError
        If ``unit`` is not a known spelling.
    """
    try:
        return float(value) * UNIT_FACTORS[unit]
    except KeyError:
        raise ValueError(
            f"unknown unit {unit!r}; known: {', '.join(sorted(UNIT_FACTORS))}"
        ) from None
