"""Components: frozen dataclasses holding one parameter set and calling the laws."""

from lgmodels.components.crash_gear import (ConstantCrush, CrashGearLaw, GearSpring, GearState,
                                           TwoStageCrashGear)
from lgmodels.components.gas_spring import GasSpring, TwoStageGasSpring, gas_force_curve
from lgmodels.components.leg import GearLeg, LegForces
from lgmodels.components.lift import Lift
from lgmodels.components.orifice import Orifice
from lgmodels.components.strut import LinearStrut, OleoStrut, Strut, StrutForces
from lgmodels.components.soil import SoilContact
from lgmodels.components.trailing_arm import TrailingArmGeometry
from lgmodels.components.tube import HingeLaw, Material, Tube
from lgmodels.components.tube_chain import HingeSet, TubeChain
from lgmodels.components.tyre import Tyre
from lgmodels.components.wheel import SpinUp, Wheel

__all__ = [
    "GasSpring", "TwoStageGasSpring", "gas_force_curve",
    "Orifice", "Strut", "StrutForces", "OleoStrut", "LinearStrut",
    "Tyre", "Wheel", "SpinUp", "Lift", "GearLeg", "LegForces",
    "Material", "Tube", "HingeLaw", "TubeChain", "HingeSet", "SoilContact", "TrailingArmGeometry",
    "ConstantCrush", "TwoStageCrashGear", "GearSpring", "GearState", "CrashGearLaw",
]
