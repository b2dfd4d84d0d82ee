"""Crash-gear stage laws: a crushing column, a linear oleo stage, solid end stops.

Paper 000's main gear (Landing gear, text): an oleo-pneumatic stage for normal
landings, shear pins that fail at a predetermined force, then the stable
crushing of an aluminium honeycomb column (18 in). These are the force laws of
those stages; the stage logic (which one strokes) is
:class:`lgmodels.components.crash_gear.TwoStageCrashGear`.

Scalar laws: the rigid-crash integrator evaluates each once per gear and
Runge-Kutta stage, where a Python float is faster than a one-element array.
"""

from __future__ import annotations

import math

__all__ = ["solid_stop_force", "crush_column_force", "linear_oleo_force", "series_oleo_rate",
           "crush_stop_stroke", "crush_force_for_energy"]


def solid_stop_force(stroke: float, limit: float, stiffness: float) -> float:
    """Penalty force of a solid end stop, ``F = k (s - s_max)`` beyond ``s_max``, else 0 [N].

    A smooth-enough penalty (not a rate clamp) so that a fixed-step integrator does
    not chatter (DESIGN, speed rules).

    Parameters
    ----------
    stroke : float [m] current stroke
    limit : float [m] stroke at which the element goes solid
    stiffness : float [N/m] penalty stiffness beyond ``limit``
    """
    return stiffness * (stroke - limit) if stroke > limit else 0.0


def crush_column_force(stroke: float, rate: float, force: float, crush_stroke: float,
                       bottom_stiffness: float) -> float:
    """Force of a crushing column [N]: ``force`` while it compresses, nothing on rebound.

    A crushable honeycomb column (paper 000's nose gear tube, 8000 lbf) resists
    compression at its constant crush strength and does not recover: on rebound
    (``rate <= 0``) it carries no load. Beyond ``crush_stroke`` it is solid.

    Parameters
    ----------
    stroke : float [m] crushed length (<= 0: not in contact)
    rate : float [m/s] compression rate
    force : float [N] crush strength
    crush_stroke : float [m] available crush stroke
    bottom_stiffness : float [N/m] end-stop stiffness once crushed solid
    """
    if stroke <= 0.0:
        return 0.0
    solid = solid_stop_force(stroke, crush_stroke, bottom_stiffness)
    return (force if rate > 0.0 else 0.0) + solid


def linear_oleo_force(stroke: float, rate: float, stiffness: float, damping: float,
                      relief_force: float, oleo_stroke: float, bottom_stiffness: float) -> float:
    """Oleo stage ``F = k s + min(c ṡ, F_relief) + end stop`` [N].

    A linear spring-damper stand-in for the oleo-pneumatic stage (the paper gives
    no oleo law). ``relief_force`` caps the damping force, as a pressure-relief
    (blow-off) valve does; ``inf`` is the plain linear damper.

    Parameters
    ----------
    stroke : float [m] oleo stroke
    rate : float [m/s] oleo stroke rate
    stiffness : float [N/m] spring rate ``k``
    damping : float [N s/m] damping coefficient ``c``
    relief_force : float [N] cap on the damping force (``inf``: none)
    oleo_stroke : float [m] stroke at which the oleo bottoms
    bottom_stiffness : float [N/m] end-stop stiffness beyond ``oleo_stroke``
    """
    damp = damping * rate
    if damp > relief_force:
        damp = relief_force
    return stiffness * stroke + damp + solid_stop_force(stroke, oleo_stroke, bottom_stiffness)


def series_oleo_rate(force: float, stroke: float, stiffness: float, damping: float,
                     oleo_stroke: float, bottom_stiffness: float) -> float:
    """Stroke rate [m/s] of a linear oleo that carries ``force`` (a massless node in series).

    Solves ``force = k s + c ṡ + end stop`` for ``ṡ``: the oleo's share of the
    gear's stroke rate while a column in series crushes at ``force``.

    Parameters
    ----------
    force : float [N] force through the series pair
    stroke : float [m] oleo stroke
    stiffness : float [N/m]; damping : float [N s/m]
    oleo_stroke : float [m] bottoming stroke; bottom_stiffness : float [N/m]
    """
    return (force - stiffness * stroke
            - solid_stop_force(stroke, oleo_stroke, bottom_stiffness)) / damping


def crush_stop_stroke(mass: float, speed: float, force: float, gravity: float = 0.0) -> float:
    """Stroke [m] a constant-force column takes to stop a mass: ``m v² / (2 (F - m g))`` (inf if never).

    Work-energy balance of a body landing at ``speed`` on a column of constant
    crush ``force`` (the closed form the crash simulation is tested against).

    Parameters
    ----------
    mass : float [kg]; speed : float [m/s] closing speed at contact
    force : float [N] crush force; gravity : float [m/s^2] (0: no gravity)
    """
    net = force - mass * gravity
    # a column no stronger than the weight never stops the mass (laws do not validate)
    return mass * speed**2 / (2.0 * net) if net > 0.0 else math.inf


def crush_force_for_energy(energy: float, stroke: float) -> float:
    """Constant force [N] that absorbs ``energy`` [J] over ``stroke`` [m]: ``F = E / s``.

    Parameters
    ----------
    energy : float [J] energy to absorb; stroke : float [m] stroke it is absorbed over
    """
    return energy / stroke
