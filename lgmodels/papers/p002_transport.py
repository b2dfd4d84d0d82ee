"""Paper 002: transport-aircraft main gear, analytic substitute damping and a 2D multibody drop.

The gear is the trailing-arm linkage of :mod:`lgmodels.sim.trailing_arm` (the
paper's Fig. 4) with a linear spring-damper strut; quoted values are in
``data/002/``, every other input is a field of :class:`Assumptions`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy.optimize import brentq

from lgmodels.calibrate import calibrate_scalar
from lgmodels.components import LinearStrut, Tyre
from lgmodels.components.trailing_arm import TrailingArmGeometry
from lgmodels.laws.hydraulics import annular_shear_damping, poiseuille_damping
from lgmodels.papers.assumptions import AssumptionSet
from lgmodels.papers.quoted import QuotedValues
from lgmodels.sim.trailing_arm import TrailingArmGear

SEED = "002"


@dataclass(frozen=True)
class Assumptions(AssumptionSet):
    """Inputs paper 002 does not give, each with its reason (``REASONS``)."""

    lever_length: float = 0.55
    lever_angle_deg: float = -45.0
    strut_top: tuple = (-0.10, 0.60)
    wheel_radius: float = 0.36
    motion_ratio: float | None = None     # None: sqrt(Cz / C of Table 1, row 3)
    stroke_max: float = 0.15
    tyre_stiffness: float = 9e5
    body_mass: float = 60.0
    lever_mass: float = 30.0
    wheel_mass: float = 60.0
    viscosity: float = 0.017
    nozzle_length: float = 0.010
    nozzles: int = 4
    cylinder_diameter: float = 0.060
    piston_length: float = 0.080
    piston_gap: float = 1e-4
    damping_bounds: tuple = (1e3, 1e6)

    REASONS = {
        "lever_length": "pivot-to-axle length of a light-transport trailing arm",
        "lever_angle_deg": "lever 45 deg below horizontal at touchdown",
        "strut_top": "strut's upper pin on the gear body, from the lever pivot",
        "wheel_radius": "tyre of a 7500 kg transport's main gear",
        "motion_ratio": "strut pin placed so ds/dy = sqrt(Cz / C) = sqrt(14000/106700): the "
                        "ratio that makes the paper's wheel-referred Cz and strut C agree",
        "stroke_max": "150 mm of strut stroke (the rig measured 82 mm at 3750 kg, sec. 4)",
        "tyre_stiffness": "linear tyre 900 N/mm (0.55 MPa inflation, sec. 4)",
        "body_mass": "gear body with sleeve, added to the reduced mass on the runner",
        "lever_mass": "rocking lever",
        "wheel_mass": "wheel, tyre and brake",
        "viscosity": "hydraulic oil (MIL-PRF-5606) at 20 C, 0.017 Pa s",
        "nozzle_length": "flange thickness 10 mm (nozzle length in eq. 9)",
        "nozzles": "4 nozzles in the flange",
        "cylinder_diameter": "damper cylinder bore 60 mm (also sets the 5 MPa filling preload)",
        "piston_length": "wetted piston length 80 mm (eq. 12)",
        "piston_gap": "piston-sleeve radial gap 0.1 mm (eq. 12)",
        "damping_bounds": "calibration range of the strut damping [N s/m]",
    }



def quoted() -> QuotedValues:
    """Paper 002's quoted values."""
    return QuotedValues.load(SEED)


def implied_motion_ratio(q: QuotedValues) -> float:
    """``sqrt(Cz / C)``: the strut-to-wheel ratio that reconciles sec. 3.3's Cz with Table 1 [-]."""
    return math.sqrt(q.si("text_values/cz") / q.si("table1/c3"))


def geometry(q: QuotedValues, a: Assumptions = Assumptions()) -> TrailingArmGeometry:
    """The trailing arm, with the strut pin placed for the assumed motion ratio."""
    target = implied_motion_ratio(q) if a.motion_ratio is None else a.motion_ratio
    phi = math.radians(a.lever_angle_deg)

    def build(point):
        return TrailingArmGeometry(a.lever_length, phi, point, a.strut_top, a.wheel_radius)

    lo, hi = 0.05 * a.lever_length, a.lever_length
    gap = [float(build(x).motion_ratio()) - target for x in (lo, hi)]
    if gap[0] * gap[1] > 0:
        raise ValueError(f"no strut pin on the lever gives motion_ratio = {target:.4g} [-] with "
                         f"strut_top = {a.strut_top!r} [m]")
    return build(brentq(lambda x: float(build(x).motion_ratio()) - target, lo, hi))


def gear(stiffness: float, damping: float, mass: float, sink_speed: float,
         a: Assumptions = Assumptions(), q: QuotedValues | None = None,
         elements: int = 1, duration: float = 0.6) -> TrailingArmGear:
    """The drop of paper 002's 2D model: a linear strut ``K`` [N/m], ``C`` [N s/m] with the
    filling-pressure preload (sec. 3.2: "the pressure of the chamber filling equal to 5 MPa is
    also considered")."""
    q = q or quoted()
    strut = LinearStrut(stiffness, damping, stroke_max=a.stroke_max, preload=preload(q, a),
                        stop_stiffness=1e7, stop_damping=1e5)
    return TrailingArmGear(geometry(q, a), strut, Tyre.linear(a.tyre_stiffness),
                           mass + a.body_mass, a.lever_mass, a.wheel_mass, sink_speed,
                           duration=duration, elements=elements)


def preload(q: QuotedValues, a: Assumptions = Assumptions()) -> float:
    """Strut preload [N]: the 5 MPa filling pressure (sec. 3.2) on the assumed bore."""
    return q.si("text_values/filling_pressure") * math.pi / 4 * a.cylinder_diameter**2


def analytic_damping(diameter: float, a: Assumptions = Assumptions()) -> dict:
    """Substitute damping of sec. 3.1 for a flange orifice ``diameter`` [m]: [N s/m] each."""
    nozzle = poiseuille_damping(a.viscosity, a.nozzle_length, diameter, a.cylinder_diameter,
                                a.nozzles)
    shear = annular_shear_damping(a.cylinder_diameter / 2, a.piston_length, a.viscosity,
                                  a.piston_gap)
    return {"nozzles": nozzle, "shear": shear, "total": nozzle + shear}


def calibrate_damping(stiffness: float, target_force: float, mass: float, sink_speed: float,
                      a: Assumptions = Assumptions(), q: QuotedValues | None = None):
    """Strut damping [N s/m] that gives ``target_force`` [N] at the wheel axis (scipy model).

    The peak falls with damping while the strut bottoms and rises once the
    damper carries the load, so two dampings can give the target: the higher
    one, where the strut does not bottom, is kept.

    Raises
    ------
    ValueError  if no damping in ``a.damping_bounds`` reaches the target
    """
    q = q or quoted()
    cal = calibrate_scalar(
        lambda c: gear(stiffness, c, mass, sink_speed, a, q).run_reference(rtol=1e-7)
        .peak_wheel_force, target_force, a.damping_bounds, "strut damping C", "N s/m",
        points=13, prefer="high")
    if not cal.reachable:
        raise ValueError(f"calibration: {cal.message}")
    return cal
