"""Components: frozen dataclasses holding one parameter set and calling the laws."""

from lgmodels.components.crash_gear import (ConstantCrush, CrashGearLaw, GearSpring, GearState,
                                           TwoStageCrashGear, packed_after_step,
                                           packed_force_rate, shear_pins, two_stage_force_rate)
from lgmodels.components.gas_spring import (GasSpring, TwoStageGasSpring, gas_energy_at,
                                            gas_energy_scalar, gas_force_curve,
                                            gas_pressures_scalar)
from lgmodels.components.leg import (LEG_INERTIA, LEG_RADIUS, LEG_STOP_STIFFNESS, LEG_STROKE_MAX,
                                     GearLeg, LegForces, leg_forces_kernel)
from lgmodels.components.lift import Lift, lift_fraction_scalar
from lgmodels.components.orifice import Orifice, orifice_drop_scalar
from lgmodels.components.strut import (LinearStrut, OleoStrut, Strut, StrutForces,
                                       linear_spring_energy, linear_spring_force,
                                       stop_elastic_force, strut_energy_at, strut_energy_scalar,
                                       strut_forces_scalar)
from lgmodels.components.soil import SoilContact
from lgmodels.components.trailing_arm import TrailingArmGeometry, strut_kinematics_scalar
from lgmodels.components.tube import HingeLaw, Material, Tube
from lgmodels.components.tube_chain import HingeSet, TubeChain
from lgmodels.components.tyre import Tyre, tyre_energy_at, tyre_energy_scalar, tyre_force_scalar
from lgmodels.components.wheel import SpinUp, Wheel

__all__ = [
    "GasSpring", "TwoStageGasSpring", "gas_force_curve",
    "Orifice", "Strut", "StrutForces", "OleoStrut", "LinearStrut",
    "Tyre", "Wheel", "SpinUp", "Lift", "GearLeg", "LegForces",
    "Material", "Tube", "HingeLaw", "TubeChain", "HingeSet", "SoilContact", "TrailingArmGeometry",
    "strut_kinematics_scalar",
    "ConstantCrush", "TwoStageCrashGear", "GearSpring", "GearState", "CrashGearLaw",
    # the components' float kernels (plain float code shared by the Python and the
    # compiled right-hand sides)
    "gas_pressures_scalar", "gas_energy_scalar", "gas_energy_at", "orifice_drop_scalar",
    "strut_forces_scalar", "strut_energy_scalar", "strut_energy_at", "stop_elastic_force",
    "linear_spring_force", "linear_spring_energy", "tyre_force_scalar", "tyre_energy_scalar",
    "tyre_energy_at", "lift_fraction_scalar", "leg_forces_kernel", "LEG_RADIUS", "LEG_INERTIA",
    "LEG_STROKE_MAX", "LEG_STOP_STIFFNESS",
    "two_stage_force_rate", "shear_pins", "packed_force_rate", "packed_after_step",
]
