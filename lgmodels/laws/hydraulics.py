"""Hydraulic damping laws."""

from __future__ import annotations

import math

__all__ = ["pressure_drop_coefficient", "orifice_pressure_drop", "poiseuille_pressure_drop",
           "nozzle_velocity", "poiseuille_damping", "annular_shear_damping"]


def pressure_drop_coefficient(discharge_coefficient):
    """Orifice pressure-drop coefficient ``k_s = 1 / Cd^2`` [-].

    Parameters
    ----------
    discharge_coefficient : float [-]  ``Cd``
    """
    return 1.0 / discharge_coefficient**2


def orifice_pressure_drop(flow, area, density, k_s):
    """Turbulent orifice pressure drop ``ΔP = ½ ρ k_s (Q/A_s)^2 sgn(Q)``.

    Paper 004, section 6.4. Written as ``Q|Q|`` so that it is smooth at
    ``Q = 0`` and works on floats and arrays alike.

    Parameters
    ----------
    flow : float or array [m^3/s]  volume flow through the orifice
    area : float or array [m^2]    orifice cross-section ``A_s`` (> 0)
    density : float [kg/m^3]       oil density ``ρ_h``
    k_s : float [-]                pressure-drop coefficient

    Returns
    -------
    float or array [Pa]  signed like ``flow``
    """
    return 0.5 * density * k_s * flow * abs(flow) / area**2


def poiseuille_pressure_drop(flow, viscosity, length, diameter):
    """Laminar (Hagen-Poiseuille) pressure drop ``Δp = 128 μ l Q / (π d^4)``.

    Paper 002, eq. (9).

    Parameters
    ----------
    flow : [m^3/s]  flow through one nozzle; viscosity : [Pa s] ``μ``;
    length : [m] nozzle length ``l``; diameter : [m] nozzle diameter ``d``

    Returns
    -------
    float or array [Pa]
    """
    return 128.0 * viscosity * length * flow / (math.pi * diameter**4)


def nozzle_velocity(piston_speed, cylinder_diameter, nozzle_diameter, count):
    """Outflow velocity from continuity, ``u = (1/n) (D/d)^2 v`` [m/s] (paper 002, eqs. 10-11).

    Parameters
    ----------
    piston_speed : float or array [m/s]  ``v``
    cylinder_diameter : float [m]        ``D``
    nozzle_diameter : float [m]          ``d``
    count : float [-]                    number of nozzles ``n``
    """
    return (cylinder_diameter / nozzle_diameter) ** 2 * piston_speed / count


def poiseuille_damping(viscosity, length, nozzle_diameter, cylinder_diameter, count):
    """Linear damping coefficient of ``count`` laminar nozzles in a piston [N s/m].

    The flow of one nozzle is ``Q = (π d^2/4) u`` with ``u`` from eq. (11);
    its Poiseuille drop (eq. 9) acts on the piston area ``π D^2/4``:
    ``c = 8 π μ l (D/d)^4 / n`` (paper 002, sec. 3.1).

    Parameters
    ----------
    viscosity : float [Pa s]       dynamic viscosity ``μ``
    length : float [m]             nozzle length ``l``
    nozzle_diameter : float [m]    ``d``
    cylinder_diameter : float [m]  ``D``
    count : float [-]              number of nozzles ``n``
    """
    return 8.0 * math.pi * viscosity * length * (cylinder_diameter / nozzle_diameter) ** 4 / count


def annular_shear_damping(radius, length, viscosity, gap):
    """Shear damping of a piston sliding in a sleeve, ``C_b = 2 π r l μ / e`` [N s/m].

    Paper 002, eqs. (12)-(13).

    Parameters
    ----------
    radius : [m] piston radius ``r``; length : [m] wetted length ``l``;
    viscosity : [Pa s]; gap : [m] radial gap ``e``
    """
    return 2.0 * math.pi * radius * length * viscosity / gap
