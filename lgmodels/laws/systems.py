"""Sizing laws for landing-gear subsystems: brakes and electro-mechanical actuators."""

from __future__ import annotations

import math

__all__ = ["brake_energy", "heat_pack_mass", "screw_motor_torque", "screw_motor_speed",
           "motor_corner_power"]


def brake_energy(mass, speed, braked_wheels, kinetic_fraction):
    """Energy absorbed by each brake, ``E = γ W V^2 / (2 g N_w)``.

    Paper 004, section 4.2 (``W/g`` is the mass; ``V = V_ref/1.3`` for the
    design landing stop, CS 25.735).

    Parameters
    ----------
    mass : [kg]; speed : [m/s]; braked_wheels : [-] ``N_w``;
    kinetic_fraction : [-] ``γ``

    Returns
    -------
    float [J] per brake
    """
    return kinetic_fraction * mass * speed**2 / (2.0 * braked_wheels)


def heat_pack_mass(energy, specific_heat, temperature_rise):
    """Heat-sink mass that absorbs ``energy`` with a temperature rise: ``m = E/(c ΔT)``.

    Parameters
    ----------
    energy : [J]; specific_heat : [J/kg/K]; temperature_rise : [K]

    Returns
    -------
    float [kg]
    """
    return energy / (specific_heat * temperature_rise)


def screw_motor_torque(force, lead, screw_efficiency, gear_ratio, gear_efficiency):
    """Motor torque of a screw actuator behind a reduction gear.

    Screw torque ``T_s = F p / (2π η_s)``; motor torque ``T_m = T_s / (i η_g)``
    (power balance of the screw and the gearbox; paper 004, Table 5).

    Parameters
    ----------
    force : [N]; lead : [m] travel per revolution; screw_efficiency : [-];
    gear_ratio : [-] motor speed / screw speed; gear_efficiency : [-]

    Returns
    -------
    float [N m]
    """
    return force * lead / (2.0 * math.pi * screw_efficiency) / (gear_ratio * gear_efficiency)


def screw_motor_speed(linear_speed, lead, gear_ratio):
    """Motor speed that drives a screw actuator at ``linear_speed``: ``ω = 2π v i / p`` [rad/s].

    Parameters
    ----------
    linear_speed : [m/s] ``v``; lead : [m] ``p``, travel per revolution;
    gear_ratio : [-] ``i``, motor speed / screw speed
    """
    return 2.0 * math.pi * linear_speed / lead * gear_ratio


def motor_corner_power(torque, speed):
    """Motor power rating from stall torque and no-load speed, ``P = T ω`` [W].

    Parameters
    ----------
    torque : [N m] stall torque ``T``; speed : [rad/s] no-load speed ``ω``
    """
    return torque * speed
