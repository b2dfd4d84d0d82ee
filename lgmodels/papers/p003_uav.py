"""Paper 003: UAV nose landing gear optimised by response surface and SLSQP.

The landing model is :class:`lgmodels.sim.landing.PlanarLanding`: a
300 kg airframe in the vertical plane, the two main legs lumped into one, the
nose leg with the design variables (stiffness, damping, inclination). The
response is the nose strut's peak axial load and the root stress of a stated
tube section (axial plus bending). Quoted values are in ``data/003/``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from lgmodels import units as u
from lgmodels.components import GearLeg, LinearStrut, Tyre, Wheel
from lgmodels.papers.assumptions import AssumptionSet
from lgmodels.papers.quoted import QuotedValues
from lgmodels.sim.landing import PlanarLanding
from lgmodels.validation import require_positive

SEED = "003"
VARIABLES = ("stiffness", "damping", "angle")


@dataclass(frozen=True)
class Assumptions(AssumptionSet):
    """Inputs paper 003 does not give, each with its reason (``REASONS``)."""

    wheelbase: float = 1.5
    attach_height: float = -0.30
    strut_length: float = 0.35
    main_stiffness: float = 1.2e5
    main_damping: float = 3.0e3
    stroke_max: float = 0.15
    nose_tyre_radius: float = 0.10
    nose_tyre_stiffness: float = 1.5e5
    main_tyre_radius: float = 0.15
    main_tyre_stiffness: float = 2.5e5
    pitch_radius_of_gyration: float = 0.9
    tube_outer_diameter: float = 0.050
    tube_wall: float = 0.005
    use_quoted_lift: bool = True
    duration: float = 0.6

    REASONS = {
        "wheelbase": "main-to-nose distance of a 300 kg UAV; split 2:1 (main farther) per sec. 3.1",
        "attach_height": "strut attachments 0.30 m below the c.g.",
        "strut_length": "strut length attachment-to-axle at full extension",
        "main_stiffness": "both main legs together, 60 N/mm each",
        "main_damping": "both main legs together, 1.5 N s/mm each",
        "stroke_max": "150 mm of stroke on every leg",
        "nose_tyre_radius": "nose tyre radius (paper gives only its mass and inertia)",
        "nose_tyre_stiffness": "nose tyre vertical stiffness 150 N/mm",
        "main_tyre_radius": "main tyre radius",
        "main_tyre_stiffness": "each of two main tyres 250 N/mm",
        "pitch_radius_of_gyration": "pitch inertia = mass x (0.9 m)^2",
        "tube_outer_diameter": "nose strut root: aluminium tube 50 mm outer diameter (no section "
                               "in the paper; stresses scale with it, their ratios hardly)",
        "tube_wall": "5 mm wall",
        "use_quoted_lift": "lift = the 2350 N of sec. 3.3 (True) or the weight, eq. (7) (False)",
        "duration": "0.6 s after main-gear touchdown covers the nose impact",
    }


    @property
    def section(self) -> tuple[float, float]:
        """Tube area [m^2] and elastic section modulus [m^3]."""
        do, di = self.tube_outer_diameter, self.tube_outer_diameter - 2 * self.tube_wall
        area = math.pi / 4 * (do**2 - di**2)
        modulus = math.pi / 32 * (do**4 - di**4) / do
        return area, modulus


def landing(stiffness: float, damping: float, angle_deg: float,
            assumptions: Assumptions = Assumptions(),
            quoted: QuotedValues | None = None) -> PlanarLanding:
    """The paper's landing (sec. 3.3) with one nose-gear design.

    Parameters
    ----------
    stiffness : [N/m]; damping : [N s/m]; angle_deg : [deg] nose strut inclination
    """
    require_positive("stiffness", stiffness, "N/m")
    require_positive("damping", damping, "N s/m")
    q = quoted or _quoted()
    a = assumptions
    ratio = q.si("text_values/gear_ratio")
    d_nose = a.wheelbase / (1.0 + ratio)
    d_main = a.wheelbase - d_nose
    mass = q.si("text_values/mass")
    g = u.g0
    main = GearLeg(
        strut=LinearStrut(a.main_stiffness, a.main_damping, stroke_max=a.stroke_max),
        tyre=Tyre.linear(a.main_tyre_stiffness, count=2),
        wheel=Wheel(a.main_tyre_radius, 2 * q.si("text_values/main_wheel_izz")),
        attach=(-d_main, a.attach_height), length=a.strut_length)
    nose = GearLeg(
        strut=LinearStrut(stiffness, damping, stroke_max=a.stroke_max),
        tyre=Tyre.linear(a.nose_tyre_stiffness),
        wheel=Wheel(a.nose_tyre_radius, q.si("text_values/nose_wheel_izz")),
        attach=(d_nose, a.attach_height), length=a.strut_length, angle=math.radians(angle_deg))
    lift = q.si("text_values/lift") if a.use_quoted_lift else mass * g
    return PlanarLanding(mass=mass, pitch_inertia=mass * a.pitch_radius_of_gyration**2,
                         legs=(("main", main), ("nose", nose)),
                         pitch=q.si("text_values/pitch"),
                         forward_speed=q.si("text_values/forward_speed"),
                         sink_speed=q.si("text_values/sink_speed"), lift=lift,
                         duration=a.duration)


_CACHE: dict = {}


def _quoted() -> QuotedValues:
    if "q" not in _CACHE:
        _CACHE["q"] = QuotedValues.load(SEED)
    return _CACHE["q"]


def nose_response(stiffness: float, damping: float, angle: float,
                  assumptions: Assumptions = Assumptions()) -> dict:
    """Nose strut responses of one landing: the sweep's model function.

    Parameters
    ----------
    stiffness : [N/m]; damping : [N s/m]; angle : [deg]

    Returns
    -------
    dict  ``peak_axial_load_N``, ``peak_stress_Pa``, ``nose_max_stroke_m``,
          ``nose_touchdown_s``, ``energy_error``

    Raises
    ------
    RuntimeError  if the nose gear never touches down in the run
    """
    res = landing(stiffness, damping, angle, assumptions).run()
    td = res.touchdown_time("nose")
    if td is None:
        raise RuntimeError(f"nose gear never touched down within {assumptions.duration} s")
    leg = res.legs["nose"]
    area, modulus = assumptions.section
    return {"peak_axial_load_N": leg.peak_axial_force,
            "peak_stress_Pa": leg.peak_stress(area, modulus),
            "nose_max_stroke_m": float(np.max(leg.stroke)),
            "nose_touchdown_s": td, "energy_error": res.audit.rel_error}


def table3(q: QuotedValues) -> pd.DataFrame:
    """Table 3's 30 one-factor-at-a-time points, SI: stiffness, damping, angle [deg], stress [Pa].

    The two factors a row does not vary are not printed in the paper; they
    are taken at the pre-optimisation design of Table 4 (an assumption).
    """
    f = q.frame
    levels = f[f["table"] == "table3_ofat"].set_index("key")
    stress = f[f["table"] == "table3_stress"].set_index("key")
    base = {"stiffness": q.si("text_values/pre_stiffness"),
            "damping": q.si("text_values/pre_damping"),
            "angle": q.si("text_values/pre_angle") / u.deg}
    rows = []
    for key, row in levels.iterrows():
        point = dict(base)
        value = row["si_value"] / u.deg if row["sweep"] == "angle" else row["si_value"]
        point[row["sweep"]] = value
        rows.append({"key": key, "sweep": row["sweep"], **point,
                     "stress_Pa": stress.loc[key, "si_value"]})
    return pd.DataFrame(rows)


EQ18_READINGS = ("as printed", "per mm, MPa", "coded [-1, 1], MPa", "unit interval, MPa")


def eq18(x1, x2, x3, q: QuotedValues, reading: str = "as printed"):
    """The paper's eq. (18) under a reading of its units; returns [Pa].

    ``as printed``: x in the units of bounds (19) (N/m, N s/m, deg), the
    constant ``62.85e6`` read as Pa; ``per mm, MPa``: stiffness in N/mm,
    damping in N s/mm, every term in MPa; ``coded [-1, 1], MPa``: each variable
    scaled to [-1, 1] over the bounds (19), terms in MPa; ``unit interval, MPa``:
    scaled to [0, 1] instead.
    """
    c = {k: q.si(f"eq18_coefficients/{k}") for k in
         ("x1x1", "x2x2", "x3x3", "x1x2", "x1x3", "x2x3", "x1", "x2", "x3", "const")}
    to_pa = 1.0
    if reading != "as printed":
        c["const"] /= 1e6
        to_pa = 1e6
    b = eq19_bounds(q)
    xs = [x1, x2, x3]
    if reading == "per mm, MPa":
        xs = [x1 / 1e3, x2 / 1e3, x3]
    elif reading in ("coded [-1, 1], MPa", "unit interval, MPa"):
        lows = [b[v][0] for v in VARIABLES]
        highs = [b[v][1] for v in VARIABLES]
        xs = [(x - lo) / (hi - lo) for x, lo, hi in zip(xs, lows, highs)]
        if reading.startswith("coded"):
            xs = [2 * z - 1 for z in xs]
    elif reading != "as printed":
        raise ValueError(f"reading = {reading!r}: use one of {EQ18_READINGS}")
    x1, x2, x3 = xs
    y = (c["x1x1"] * x1**2 + c["x2x2"] * x2**2 + c["x3x3"] * x3**2 + c["x1x2"] * x1 * x2
         + c["x1x3"] * x1 * x3 + c["x2x3"] * x2 * x3 + c["x1"] * x1 + c["x2"] * x2
         + c["x3"] * x3 + c["const"])
    return y * to_pa


def eq19_bounds(q: QuotedValues) -> dict:
    """Bounds (19) as ``{variable: (low, high)}`` in N/m, N s/m, deg."""
    return {v: (q.si(f"eq19_bounds/x{i}_low"), q.si(f"eq19_bounds/x{i}_high"))
            for i, v in enumerate(VARIABLES, 1)}
