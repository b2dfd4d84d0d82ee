"""Simulations: each returns a result object with time series, peaks, events and an energy audit.

One module per model: ``drop`` (a gear's drop test or vertical landing),
``landing`` (planar landing of an airframe on gear legs), ``crash`` (rigid
fuselage on gear springs), ``trailing_arm`` and ``skid`` (pymunk linkages,
through ``_pymunk``, the only module importing pymunk), ``cantilever`` (the
hinge-chain check); the result protocol
and shared peak/event code are in ``result``.
"""

from lgmodels.components.lift import Lift
from lgmodels.components.wheel import SpinUp
from lgmodels.sim.cantilever import cantilever, cantilever_reference
from lgmodels.sim.crash import CrashResult, RigidCrash
from lgmodels.sim.drop import DropResult, DropTest
from lgmodels.sim.landing import LandingResult, LegSeries, PlanarLanding
from lgmodels.sim.skid import SkidGear, SkidResult
from lgmodels.sim.trailing_arm import LinkageResult, TrailingArmGear
from lgmodels.sim.result import (EnergyAudit, Event, Peak, SimulationResult, TouchdownReport,
                                 first_crossing, peak_of)

__all__ = [
    # drop test
    "DropTest", "DropResult", "TouchdownReport", "Lift", "SpinUp",
    # planar landing
    "PlanarLanding", "LandingResult", "LegSeries",
    # rigid crash
    "RigidCrash", "CrashResult",
    # pymunk linkages
    "TrailingArmGear", "LinkageResult", "SkidGear", "SkidResult", "cantilever",
    "cantilever_reference",
    # shared result pieces
    "SimulationResult", "EnergyAudit", "Event", "Peak", "peak_of", "first_crossing",
]
