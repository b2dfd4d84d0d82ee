"""Paper 000: full-scale crash of the ACAP composite helicopter, gears as springs on a rigid fuselage.

Quoted values are in ``data/000/``. The paper gives no gear or point
locations, inertias or force levels beyond the nose gear's 8000 lb: those
are fields of :class:`Assumptions` (stations in inches: BS aft, BL right, WL up,
as the paper's c.g. x = 203.7 in, z = 87 in), each with a nominal value, a
plausible range and its reason (``RANGES``, ``REASONS``).

The record's numbers come from one call, :func:`record_values`, which re-does
the calibrations (nose gear length and keel water line from the test's contact
times; the crush force from the 80 % design goal) at the assumption set it is
given, so that a sensitivity study can vary every assumption.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from lgmodels import units as u
from lgmodels.components.crash_gear import ConstantCrush, GearSpring, TwoStageCrashGear
from lgmodels.laws.crush import crush_force_for_energy
from lgmodels.laws.rotation import quat_from_axis_angle, quat_multiply, quat_to_matrix
from lgmodels.papers.assumptions import AssumptionSet
from lgmodels.papers.quoted import QuotedValues
from lgmodels.sim.crash import CrashResult, RigidCrash

__all__ = ["SEED", "POINTS", "GROUPS", "ROWS", "ROW_RANGES", "FLOOR", "FIG20_TIMES",
           "Assumptions", "quoted", "body_point", "attitude", "crush_force", "nose_force",
           "crash", "design_drop", "design_share", "calibrate_geometry", "right_gear_contact",
           "range_scenarios", "velocity_changes", "squared_velocities", "text_implied_errors",
           "record_values", "plot_fig8", "plot_velocities", "plot_fig20"]

SEED = "000"

#: the 11 locations of Figs. 9-19 and 20: (BS, BL, WL) [in], assumed positions
POINTS = {
    "pilot seat floor": (105, 15, 40), "copilot seat floor": (105, -15, 40),
    "left troop seat floor": (190, -20, 40), "right troop seat floor": (190, 20, 40),
    "BS182": (182, 0, 40), "BS188": (188, 0, 100), "rotor head": (200, 0, 160),
    "top of right gear": (215, 38, 55), "right engine": (240, 20, 120),
    "left engine": (240, -20, 120), "roof BS255": (255, 0, 110),
}

#: the locations whose velocity change the text states, and its data key (Figs. 9-15, text)
GROUPS = {
    "crew": (("pilot seat floor", "copilot seat floor"), "text_values/dv_crew"),
    "troop": (("left troop seat floor", "right troop seat floor", "BS182"), "text_values/dv_troop"),
    "upper": (("BS188", "rotor head"), "text_values/dv_upper"),
}

#: the floor locations of Fig. 20 ("all of the floor locations ... are within 30 %")
FLOOR = ("pilot seat floor", "copilot seat floor", "left troop seat floor",
         "right troop seat floor", "BS182")

#: the two instants of Fig. 20 [s]
FIG20_TIMES = (0.065, 0.095)


#: what each :func:`record_values` key is compared with: (row id, paper value's data key, kind);
#: a row id listed twice compares one model number with two paper values (the second row is
#: a ``duplicate_of`` the first). Keys not listed (strokes, squared velocities, range ends) are
#: the figures' and the ranges' inputs.
ROWS = (
    ("vz_si", "text_values/vz", "derived"), ("vx_si", "text_values/vx", "derived"),
    ("design_speed_si", "text_values/design_speed_si", "derived"),
    ("gear_angle", "text_values/gear_angle", "derived"),
    ("nose_force_n", "text_values/nose_force_n", "derived"),
    ("cg_x_si", "statements/cg_x_si", "derived"), ("cg_z_si", "statements/cg_z_si", "derived"),
    ("test_cg_x_si", "statements/test_cg_x_si", "derived"),
    ("test_cg_z_si", "statements/test_cg_z_si", "derived"),
    ("elements_three_types", "statements/n_elements", "derived"),
    ("elements_with_impact_surface", "statements/n_elements", "derived"),
    ("cos_pitch", "statements/cos_pitch", "derived"),
    ("diff_right", "statements/diff_right", "derived"),
    ("diff_nose", "statements/diff_nose", "derived"),
    ("diff_fuse", "statements/diff_fuse", "derived"),
    ("max_timing_error", "statements/max_timing_error", "derived"),
    ("t_right", "text_values/t_right_test", "predicted"),
    ("t_right", "text_values/t_right_pred", "predicted"),
    ("t_nose", "text_values/t_nose_test", "calibrated"),
    ("t_nose", "text_values/t_nose_pred", "calibrated"),
    ("t_fuse", "text_values/t_fuse_test", "calibrated"),
    ("t_fuse", "text_values/t_fuse_pred", "calibrated"),
    ("t_fuse", "statements/main_force_removed", "calibrated"),
    ("design_share", "text_values/design_fraction", "calibrated"),
    ("dv_crew", "text_values/dv_crew", "predicted"),
    ("dv_troop", "text_values/dv_troop", "predicted"),
    ("dv_upper", "text_values/dv_upper", "predicted"),
    ("fig20_text_err_floor_max", "statements/fig20_floor_095", "predicted"),
)

#: per row id, the range ends :func:`record_values` computes beside it (issue 14: the
#: right-gear time is a range over the assumed track, not one prediction)
ROW_RANGES = {"t_right": ("t_right_track_low", "t_right_track_high")}


@dataclass(frozen=True)
class Assumptions(AssumptionSet):
    """Inputs paper 000 does not give, each with its reason and range. Lengths [in].

    ``CALIBRATED`` fields are fitted to Table 1 inside :func:`record_values`
    (their range is the search bracket, not something to vary).
    """

    main_bs: float = 215.0
    main_bl: float = 38.0
    main_wl: float = 55.0
    main_length: float = 44.0
    nose_bs: float = 55.0
    nose_wl: float = 40.0
    nose_length: float = 26.0
    nose_crush_stroke: float = 12.0
    keel_wl: float | None = 30.0
    keel_stations: tuple = (60.0, 100.0, 140.0, 180.0, 220.0)
    keel_half_width: float = 20.0
    gyration: tuple = (0.9, 1.9, 1.8)
    oleo_stiffness: float = 1.6e5
    oleo_damping: float = 2.3e4
    oleo_stroke: float = 20.0
    pin_to_crush: float = 1.0
    oleo_relief: float = math.inf
    nose_force_reading: str = "8000 lbf"
    dt: float = 1e-4

    CALIBRATED = ("nose_length", "keel_wl")

    REASONS = {
        "main_bs": "main gear attachment station BS 215 (c.g. BS 203.7: just aft of it)",
        "main_bl": "main gear attachment butt line +-38 in (half the track at the attachment)",
        "main_wl": "main gear attachment water line WL 55",
        "main_length": "attachment to tyre contact along the 21.8 deg axis",
        "nose_bs": "nose gear attachment station BS 55 on the centre line",
        "nose_wl": "nose gear attachment water line WL 40",
        "nose_length": "nose gear attachment to tyre contact (calibrated from Table 1)",
        "nose_crush_stroke": "crush stroke of the honeycomb-filled nose gear tube",
        "keel_wl": "keel water line (calibrated from Table 1; None: no fuselage points)",
        "keel_stations": "lower-surface points along the cabin keel, BS 60-220 (aft of it the "
                         "tail cone rises)",
        "keel_half_width": "lower-surface points at BL +-20 as well",
        "gyration": "radii of gyration roll, pitch, yaw [m] of a 3.6 t helicopter",
        "oleo_stiffness": "oleo stage [N/m]: 45 % of the weight at 4 in of static stroke",
        "oleo_damping": "oleo damping [N s/m], linear: about 2 g per gear in a 3 m/s landing",
        "oleo_stroke": "oleo stage stroke [in], tyre deflection lumped in: set so the gear does "
                       "not bottom before the test's fuselage contact (the c.g. falls ~1 m by "
                       "0.0975 s, more than 18 in of honeycomb alone)",
        "pin_to_crush": "shear pins fail at the honeycomb crush force (no force step)",
        "oleo_relief": "cap on the oleo damping force as a multiple of the crush force "
                       "(inf: a linear damper at any rate, which sets the force once the "
                       "honeycomb is crushed out)",
        "nose_force_reading": "8000 lbf (35.6 kN); the printed 355000 N is 80000 lbf",
        "dt": "fixed Runge-Kutta step [s]",
    }

    RANGES = {
        "main_bs": (205.0, 225.0, "the gear must sit near the c.g. for the pitch balance the "
                                  "crew-seat curves show; +-10 in"),
        "main_bl": (30.0, 46.0, "a 5-8 ft track of a utility helicopter; sets the right-gear "
                                "contact time (issue 14: 0.0122 s at 30 in, 0.0162 s at 46 in)"),
        "main_wl": (45.0, 65.0, "attachment at the lower cabin frame; +-10 in"),
        "main_length": (38.0, 50.0, "a fully deployed crashworthy main gear, 3-4 ft"),
        "nose_bs": (40.0, 70.0, "ahead of the cockpit floor (BS 105)"),
        "nose_wl": (30.0, 50.0, "lower nose structure"),
        "nose_length": (5.0, 40.0, "calibrated in every scenario: the search bracket"),
        "nose_crush_stroke": (8.0, 16.0, "a honeycomb insert in a standard nose gear tube"),
        "keel_wl": (15.0, 80.0, "calibrated in every scenario: the search bracket"),
        "keel_stations": ((60.0, 100.0, 140.0, 180.0, 220.0),
                          (60.0, 100.0, 140.0, 180.0, 220.0),
                          "the cabin floor's extent; held (the keel WL is calibrated)"),
        "keel_half_width": (15.0, 25.0, "keel beams under the cabin floor"),
        "gyration": ((0.75, 1.6, 1.5), (1.05, 2.2, 2.1),
                     "+-15 % about radii of a 3.6 t single-rotor helicopter"),
        "oleo_stiffness": (1.0e5, 2.5e5, "static stroke 6 to 2.5 in at 45 % of the weight"),
        "oleo_damping": (5.0e3, 4.0e4, "1 g to 3.5 g per gear in a 3 m/s landing; 5,000 N s/m "
                                       "is the value the issue found to give ~120 in/s"),
        "oleo_stroke": (17.0, 24.0, "up to an oleo that takes tyre and gear rotation as well; "
                                    "at 16 in and less the bottomed gear stops the fuselage "
                                    "before 0.0975 s and no keel WL gives the test's contact"),
        "pin_to_crush": (1.0, 1.5, "'a predetermined force': at the crush force, or a pin "
                                   "force step of up to 50 %"),
        "oleo_relief": (1.0, math.inf, "a relief valve that holds the oleo's damping force at "
                                       "the crush force (1) to none (inf)"),
        "nose_force_reading": ("8000 lbf", "355000 N", "the two printed values"),
        "dt": (5e-5, 1e-4, "halving the step"),
    }

    def table(self):
        """The assumptions as a DataFrame: value, reason, ``low``, ``high``, ``source``."""
        df = super().table()
        ranges = [self.RANGES[name] for name in df["assumption"]]
        df["low"] = [r[0] for r in ranges]
        df["high"] = [r[1] for r in ranges]
        df["source"] = [r[2] for r in ranges]
        df["calibrated"] = [name in self.CALIBRATED for name in df["assumption"]]
        return df


def quoted() -> QuotedValues:
    """Paper 000's quoted values."""
    return QuotedValues.load(SEED)


class _Indexed:
    """A :class:`QuotedValues` with its SI values in a dict: a DataFrame look-up per value
    cost more than the simulations of :func:`record_values` (about 2 ms, 400 times)."""

    def __init__(self, q: QuotedValues):
        f = q.frame
        self.quoted = q
        self.values = dict(zip(f["table"] + "/" + f["key"], f["si_value"].astype(float)))

    def si(self, ref: str) -> float:
        """The value of ``table/key`` in SI."""
        if ref not in self.values:
            raise KeyError(f"paper {SEED}: no quoted value {ref!r}")
        return self.values[ref]


def _indexed(q: QuotedValues | None):
    if isinstance(q, _Indexed):
        return q
    return _Indexed(q if q is not None else quoted())


def body_point(q: QuotedValues, bs: float, bl: float, wl: float) -> np.ndarray:
    """Station (BS aft, BL right, WL up) [in] -> body axes from the c.g. (x fwd, y left, z up) [m].

    Parameters
    ----------
    q : QuotedValues  paper 000's values (the c.g. station and water line)
    bs : float [in] body station; bl : float [in] butt line (right +); wl : float [in] water line
    """
    return np.array([(q.si("text_values/cg_x") / u.inch - bs) * u.inch, -bl * u.inch,
                     (wl - q.si("text_values/cg_z") / u.inch) * u.inch])


def attitude(pitch_up: float, roll_left: float) -> np.ndarray:
    """Body-to-ground quaternion for a nose-up pitch and a left-down roll.

    Parameters
    ----------
    pitch_up : float [rad]; roll_left : float [rad]
    """
    return quat_multiply(quat_from_axis_angle((0, 1, 0), -pitch_up),
                         quat_from_axis_angle((1, 0, 0), -roll_left))


def crush_force(q: QuotedValues, a: Assumptions) -> float:
    """Main-gear honeycomb crush force [N] sized by the design goal (a calibration).

    Both main gears at the crush force over their oleo and honeycomb strokes,
    and the nose gear over its stroke, remove 80 % of the kinetic energy of the
    38 ft/s vertical drop (Description of test).

    Parameters
    ----------
    q : QuotedValues; a : Assumptions  (``oleo_stroke`` [in], ``nose_crush_stroke`` [in])
    """
    m = q.si("text_values/weight")          # the data file's lb converts to kg
    goal = q.si("text_values/design_fraction") * 0.5 * m * q.si("text_values/design_speed") ** 2
    nose = nose_force(q, a) * a.nose_crush_stroke * u.inch
    stroke = q.si("text_values/crush_stroke") + a.oleo_stroke * u.inch
    if not stroke > 0.0:
        raise ValueError(f"oleo_stroke = {a.oleo_stroke!r} [in] leaves no main-gear stroke")
    if not goal > nose:
        raise ValueError(f"nose_crush_stroke = {a.nose_crush_stroke!r} [in]: the nose gear alone "
                         f"absorbs the design goal ({goal:.0f} J)")
    return crush_force_for_energy(goal - nose, 2.0 * stroke)


def nose_force(q: QuotedValues, a: Assumptions) -> float:
    """Nose gear crush force [N] under the chosen reading of "8000 lb (355000 N)".

    Parameters
    ----------
    q : QuotedValues; a : Assumptions  (``nose_force_reading``)
    """
    if a.nose_force_reading == "8000 lbf":
        return q.si("text_values/nose_force_lb")
    if a.nose_force_reading == "355000 N":
        return q.si("text_values/nose_force_n")
    raise ValueError(f"nose_force_reading = {a.nose_force_reading!r}: '8000 lbf' or '355000 N'")


def _main_gear(q: QuotedValues, a: Assumptions, side: str, sign: float, f_c: float) -> GearSpring:
    ang = q.si("text_values/gear_angle")
    # the axis leans outboard: the left gear towards +y (left), the right towards -y
    axis = (0.0, -sign * math.sin(ang), -math.cos(ang))
    law = TwoStageCrashGear(a.oleo_stiffness, a.oleo_damping, a.oleo_stroke * u.inch,
                            a.pin_to_crush * f_c, f_c, q.si("text_values/crush_stroke"),
                            relief_force=a.oleo_relief * f_c)
    return GearSpring(side, tuple(body_point(q, a.main_bs, sign * a.main_bl, a.main_wl)), axis,
                      a.main_length * u.inch, law)


def crash(a: Assumptions = Assumptions(), q: QuotedValues | None = None,
          pitch=None, roll=None, vz=None, vx=None, pitch_rate=None,
          duration: float = 0.15) -> RigidCrash:
    """The test's rigid phase (or another attitude and velocity, for the design drop).

    Parameters
    ----------
    a : Assumptions; q : QuotedValues (loaded when None)
    pitch, roll : float [rad] nose-up pitch and left roll (default: the test's)
    vz : float [m/s] vertical velocity, up positive; vx : float [m/s] forward velocity
    pitch_rate : float [rad/s] nose-up pitch rate; duration : float [s] longest run
    """
    q = _indexed(q)
    mass = q.si("text_values/weight")       # the data file's lb converts to kg
    kx, ky, kz = a.gyration
    inertia = mass * np.diag([kx**2, ky**2, kz**2])
    f_c = crush_force(q, a)
    gears = [_main_gear(q, a, "left main", -1.0, f_c), _main_gear(q, a, "right main", 1.0, f_c),
             GearSpring("nose", tuple(body_point(q, a.nose_bs, 0.0, a.nose_wl)), (0.0, 0.0, -1.0),
                        a.nose_length * u.inch,
                        ConstantCrush(nose_force(q, a), a.nose_crush_stroke * u.inch))]
    lower = np.array([body_point(q, bs, bl, a.keel_wl) for bs in a.keel_stations
                      for bl in (-a.keel_half_width, 0.0, a.keel_half_width)]
                     if a.keel_wl is not None else []).reshape(-1, 3)
    pts = {k: tuple(body_point(q, *v)) for k, v in POINTS.items()}
    pitch = q.si("text_values/pitch") if pitch is None else pitch
    roll = q.si("text_values/roll") if roll is None else roll
    quat = attitude(pitch, roll)
    left = gears[0]
    tip = quat_to_matrix(quat) @ (np.asarray(left.attach) + left.length * np.asarray(left.axis))
    vz = q.si("text_values/vz") if vz is None else vz
    vx = -q.si("text_values/vx") if vx is None else vx    # paper's x points aft
    rate = q.si("text_values/pitch_rate") if pitch_rate is None else pitch_rate
    return RigidCrash(mass=mass, inertia=inertia, gears=tuple(gears), lower_surface=lower,
                      points=pts, attitude=quat, velocity=(vx, 0.0, vz),
                      omega=(0.0, -rate, 0.0), height=-tip[2],   # left main tyre just touching
                      duration=duration, dt=a.dt)


def design_drop(a: Assumptions, q: QuotedValues) -> CrashResult:
    """The design condition: 38 ft/s vertical at 10 deg pitch and 10 deg roll, run to contact.

    Parameters
    ----------
    a : Assumptions (calibrated geometry); q : QuotedValues
    """
    return crash(a, q, pitch=q.si("text_values/design_pitch"),
                 roll=q.si("text_values/design_roll"), vz=-q.si("text_values/design_speed"),
                 vx=0.0, pitch_rate=0.0, duration=0.25).run()


def design_share(result: CrashResult) -> float:
    """Share [-] of the impact kinetic energy the gears removed when the c.g. stops.

    At the first instant the c.g. stops descending, or at fuselage contact if
    that comes first (gravity's work is counted in what the gears absorb).

    Parameters
    ----------
    result : CrashResult of :func:`design_drop`
    """
    vz = result.cg_vertical_velocity
    stopped = np.nonzero(vz >= 0.0)[0]
    if stopped.size:
        k = int(stopped[0])
        t_stop = float(np.interp(0.0, vz[k - 1:k + 1], result.time[k - 1:k + 1]))
    else:
        t_stop = result.fuselage_contact or float(result.time[-1])
    # interpolated, not the step's value: the design drop ends with the main gears solid
    # (over 1 MN), where one step of contact detection moves the share by 0.3 points
    audit = result.audit
    absorbed = sum(np.interp(t_stop, result.time, v) for v in audit.dissipated.values())
    return float(absorbed / audit.kinetic[0])


# -- calibration: each target solved from one run (a gear or keel point exerts nothing before it
# touches, so the trajectory up to the target time does not depend on the fitted length) ----------
def _nose_length(q: QuotedValues, a: Assumptions) -> float:
    """Nose gear length [in] at which its contact is the test's (Table 1, row 3)."""
    t_nose = q.si("text_values/t_nose_test")
    probe = 1e-3                                     # [in]: a nose gear that never touches
    res = crash(dataclasses.replace(a, keel_wl=None, nose_length=probe), q,
                duration=t_nose + 2 * a.dt).run()
    s = res.gear_stroke[:, [g.name for g in res.crash.gears].index("nose")]
    if res.time[-1] < t_nose or np.any(s > 0.0):
        raise ValueError(f"calibration: the nose gear axis does not reach the ground by "
                         f"{t_nose} s [s]")
    return probe - float(np.interp(t_nose, res.time, s)) / u.inch


def _keel_heights(res: CrashResult, q: QuotedValues, a: Assumptions, wl: float) -> np.ndarray:
    """Heights [m] of the keel points at water line ``wl`` [in] over the run, shape (n, p)."""
    pts = np.array([body_point(q, bs, bl, wl) for bs in a.keel_stations
                    for bl in (-a.keel_half_width, 0.0, a.keel_half_width)])
    w, x, y, z = res.quaternion.T
    row = np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=1)
    return res.cg_position[:, 2:3] + row @ pts.T


def _keel_wl(q: QuotedValues, a: Assumptions) -> float:
    """Keel water line [in] at which the fuselage touches at the test's time (Table 1, row 4)."""
    t_fuse = q.si("text_values/t_fuse_test")
    res = crash(dataclasses.replace(a, keel_wl=None), q, duration=t_fuse + 2 * a.dt).run()
    ref = 0.0
    z = _keel_heights(res, q, a, ref)
    z_at = np.array([np.interp(t_fuse, res.time, col) for col in z.T])
    w, x, y, _ = res.quaternion.T
    lever = float(np.interp(t_fuse, res.time, 1 - 2 * (x * x + y * y))) * u.inch   # dZ/dWL
    wl = ref + float(np.max(-z_at / lever))          # the first point to reach the plane
    before = res.time < t_fuse - 1e-12
    if np.any(_keel_heights(res, q, a, wl)[before] <= 0.0):
        raise ValueError(f"calibration: keel_wl = {wl:.3f} [in] touches before {t_fuse} s")
    lo, hi = Assumptions.RANGES["keel_wl"][:2]
    if not lo <= wl <= hi:
        raise ValueError(f"calibration: keel_wl = {wl:.3f} [in] outside [{lo}, {hi}] [in]")
    return wl


def calibrate_geometry(q: QuotedValues, a: Assumptions = Assumptions()) -> Assumptions:
    """Nose gear length from the test's nose contact time, then the keel WL from fuselage contact.

    The two parameters fitted to Table 1 (test column); the right gear time
    and everything else stay predictions. Each is solved from one run.

    Parameters
    ----------
    q : QuotedValues; a : Assumptions  (its ``nose_length`` and ``keel_wl`` are replaced)
    """
    q = _indexed(q)
    fitted = dataclasses.replace(a, nose_length=_nose_length(q, a))
    return dataclasses.replace(fitted, keel_wl=_keel_wl(q, fitted))


def right_gear_contact(q: QuotedValues, a: Assumptions, track: float | None = None) -> float:
    """Right main gear contact time [s] with the gears at BL +-``track`` [in] (default: ``a``'s).

    Parameters
    ----------
    q : QuotedValues; a : Assumptions; track : float [in] attachment butt line of each main gear
    """
    b = dataclasses.replace(a, keel_wl=None, main_bl=a.main_bl if track is None else track)
    res = crash(b, q, duration=0.03).run()
    t = res.touchdown_times()["right main"]
    if t is None:
        raise ValueError(f"the right gear does not touch within 0.03 s at track = {track!r} [in]")
    return t


def range_scenarios(base: Assumptions = Assumptions()) -> list[tuple[str, str, Assumptions]]:
    """One-at-a-time scenarios: ``(assumption, "low" or "high", assumptions)`` at each range end.

    Calibrated fields are left out (:func:`record_values` re-fits them in every
    scenario), and so are ends equal to the nominal. Feed them to the sweep
    tool (or a loop) with :func:`record_values` to find each row's
    deciding assumption.

    Parameters
    ----------
    base : Assumptions  the nominal set
    """
    out = []
    for name, (low, high, _) in Assumptions.RANGES.items():
        if name in Assumptions.CALIBRATED:
            continue
        for end, value in (("low", low), ("high", high)):
            if value != getattr(base, name):
                out.append((name, end, dataclasses.replace(base, **{name: value})))
    return out


# -- what the record compares ------------------------------------------------------------------
def velocity_changes(result: CrashResult) -> dict:
    """Vertical velocity change [m/s] of every location from left-gear to fuselage contact.

    Positive: the descent slowed. At the interpolated fuselage contact time (or
    the run's end).

    Parameters
    ----------
    result : CrashResult of the test's rigid phase
    """
    t_end = result.fuselage_contact if result.reached_fuselage_contact else result.time[-1]
    return {n: result.vertical_velocity_at(n, t_end) - result.vertical_velocity_at(n, 0.0)
            for n in POINTS}


def squared_velocities(result: CrashResult, t: float) -> dict:
    """Squared vertical velocity [m^2/s^2] of every location at ``t`` [s] (Fig. 20's quantity).

    Parameters
    ----------
    result : CrashResult; t : float [s] (clipped to the run's end)
    """
    t = min(t, float(result.time[-1]))
    return {n: result.vertical_velocity_at(n, t) ** 2 for n in POINTS}


def text_implied_errors(result: CrashResult, q: QuotedValues | None = None) -> dict:
    """Fig. 20's error ``(V_test^2 - V_pred^2)/V_test^2`` [-] at fuselage contact, per location.

    Only for the seven locations whose velocity change the text states, with
    ``V_test = v0 + stated change`` (our ``v0``): a reading of "approximately"
    and "nearly", not the test's curves, which the paper gives only as figures.

    Parameters
    ----------
    result : CrashResult; q : QuotedValues (loaded when None)
    """
    q = _indexed(q)
    t_end = result.fuselage_contact or float(result.time[-1])
    out = {}
    for names, key in GROUPS.values():
        for n in names:
            v_test = result.vertical_velocity_at(n, 0.0) + q.si(key)
            out[n] = (v_test**2 - result.vertical_velocity_at(n, t_end) ** 2) / v_test**2
    return out


def _arithmetic(q: QuotedValues) -> dict:
    """Rows that are arithmetic on the paper's own values (kind ``derived``)."""
    s = q.si
    diffs = {k: s(f"text_values/t_{k}_test") - s(f"text_values/t_{k}_pred")
             for k in ("right", "nose", "fuse")}
    return {
        "vz_si": s("text_values/vz_in"), "vx_si": s("text_values/vx_in"),
        "design_speed_si": s("text_values/design_speed"),
        "gear_angle": s("text_values/gear_angle_base") + 0.5 * s("text_values/gear_rotation"),
        "nose_force_n": s("text_values/nose_force_lb"),
        "cg_x_si": s("text_values/cg_x"), "cg_z_si": s("text_values/cg_z"),
        "test_cg_x_si": s("statements/test_cg_x"), "test_cg_z_si": s("statements/test_cg_z"),
        "elements_three_types": s("statements/n_beam") + s("statements/n_quad")
                                + s("statements/n_tria"),
        "elements_with_impact_surface": s("statements/n_beam") + s("statements/n_quad")
                                        + s("statements/n_tria") + s("statements/n_impact"),
        "cos_pitch": math.cos(s("text_values/pitch")),
        "diff_right": diffs["right"], "diff_nose": diffs["nose"], "diff_fuse": diffs["fuse"],
        "max_timing_error": max(abs(v) for v in diffs.values()),
    }


def _crush_only_dv(q, a: Assumptions, res: CrashResult) -> float:
    """Null model [m/s]: the c.g. velocity change if each gear pushed vertically at exactly its
    crush force (main gears: the axis's vertical share) from its contact to fuselage contact."""
    t_end = res.fuselage_contact
    td = res.touchdown_times()
    f_main = crush_force(q, a) * math.cos(q.si("text_values/gear_angle"))
    impulse = sum(f_main * (t_end - td[n]) for n in ("left main", "right main"))
    impulse += nose_force(q, a) * (t_end - td["nose"])
    return impulse / res.crash.mass - res.crash.gravity * t_end


def record_values(assumptions: Assumptions = Assumptions(), q: QuotedValues | None = None) -> dict:
    """Every model number a record row of paper 000 compares, at one assumption set.

    Calibrates first (nose gear length, keel water line; the crush force is sized
    from the 80 % goal inside :func:`crash`), then runs the test, the design drop
    and the right gear at both ends of the track range. Keys are stable row ids;
    values in SI. Rows comparing the same number against the paper's predicted
    and test columns (nose and fuselage contact) share one key (``duplicate_of``).

    Parameters
    ----------
    assumptions : Assumptions  (``nose_length`` and ``keel_wl`` are re-fitted)
    q : QuotedValues  (loaded when None)
    """
    q = _indexed(q)
    a = calibrate_geometry(q, assumptions)
    res = crash(a, q).run()
    out = dict(_arithmetic(q))
    td = res.touchdown_times()
    out.update(nose_length=a.nose_length * u.inch, keel_wl=a.keel_wl * u.inch,
               crush_force=crush_force(q, a), t_right=td["right main"], t_nose=td["nose"],
               t_fuse=res.fuselage_contact)
    lo, hi = Assumptions.RANGES["main_bl"][:2]
    out["t_right_track_low"] = right_gear_contact(q, a, lo)
    out["t_right_track_high"] = right_gear_contact(q, a, hi)
    for name, t in res.bottoming_times().items():
        out[f"bottoming_{name.replace(' ', '_')}"] = math.nan if t is None else t
    dv = velocity_changes(res)
    out.update({f"dv_{n}": v for n, v in dv.items()})
    out.update({f"dv_{g}": float(np.mean([dv[n] for n in names]))
                for g, (names, _) in GROUPS.items()})
    out["dv_cg"] = res.cg_vertical_velocity[-1] - res.cg_vertical_velocity[0]
    out["dv_cg_crush_only"] = _crush_only_dv(q, a, res)
    k = len(res.time) - 1
    absorbed = sum(v[k] for v in res.audit.dissipated.values())
    out.update(energy_removed_at_contact=float(absorbed),
               energy_share_at_contact=float(absorbed / res.kinetic_energy[0]),
               kinetic_at_contact=float(res.kinetic_energy[k]),
               peak_main_force=max(res.peaks["left main force"].value,
                                   res.peaks["right main force"].value))
    for t in FIG20_TIMES:
        out.update({f"v2_{t * 1e3:.0f}ms_{n}": v for n, v in squared_velocities(res, t).items()})
    err = text_implied_errors(res, q)
    out.update({f"fig20_text_err_{n}": v for n, v in err.items()})
    out["fig20_text_err_floor_max"] = max(abs(err[n]) for n in FLOOR)
    out["design_share"] = design_share(design_drop(a, q))
    return out


# -- figures (matplotlib imported where they are drawn) --------------------------------------------
def plot_fig8(result: CrashResult, locations=("pilot seat floor", "right engine")):
    """Fig. 8 analogue: vertical accelerations, raw and as the paper filters them (60 Hz, 3rd order).

    Parameters
    ----------
    result : CrashResult; locations : tuple of str  names in :data:`POINTS`
    """
    import matplotlib.pyplot as plt

    from lgmodels.signal import butterworth_filtfilt

    fig, axs = plt.subplots(1, len(locations), figsize=(5 * len(locations), 3.6),
                            constrained_layout=True, squeeze=False)
    fs = 1.0 / result.crash.dt
    for ax, name in zip(axs[0], locations):
        acc = result.point_acceleration(name)[:, 2] / u.g0
        ax.plot(result.time, acc, lw=0.8, alpha=0.6, label="model, raw")
        ax.plot(result.time, butterworth_filtfilt(acc, fs, 60.0, 3), label="60 Hz filtfilt")
        ax.set(xlabel="time [s]", ylabel="vertical acceleration [g]", title=name)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("Fig. 8 analogue: accelerations up to fuselage contact (the paper's peaks "
                 "come after it)", fontsize=9)
    return fig


def plot_velocities(result: CrashResult, q: QuotedValues | None = None):
    """Figs. 9-19 analogues: vertical velocity [in/s] at each location, the text's changes marked.

    Parameters
    ----------
    result : CrashResult; q : QuotedValues (loaded when None)
    """
    import matplotlib.pyplot as plt

    q = _indexed(q)
    stated = {n: (g, q.si(key)) for g, (names, key) in GROUPS.items() for n in names}
    fig, axs = plt.subplots(3, 4, figsize=(13, 8), sharex=True, constrained_layout=True)
    t_end = result.fuselage_contact or float(result.time[-1])
    for ax, (fig_no, name) in zip(axs.ravel(), enumerate(POINTS, start=9)):
        vz = result.point_velocity(name)[:, 2]
        ax.plot(result.time, vz / u.inch, label="model")
        if name in stated:
            g, dv = stated[name]
            ax.hlines((vz[0] + dv) / u.inch, 0.0, t_end, colors="k", linestyles="--",
                      label=f"v0 + {dv / u.inch:.0f} in/s (text, {g})")
        for t in FIG20_TIMES:
            ax.axvline(t, color="0.6", lw=0.8)
        ax.set(title=f"Fig. {fig_no}: {name}", xlabel="time [s]", ylabel="vz [in/s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    axs.ravel()[-1].set_axis_off()
    return fig


def plot_fig20(result: CrashResult, q: QuotedValues | None = None):
    """Fig. 20 analogue: our squared velocities with the paper's statements marked.

    The test velocities exist only as the curves of Figs. 9-19, so the paper's
    per-cent error cannot be formed for all eleven locations. Left: our
    ``vz^2`` at 0.065 and 0.095 s. Right: the paper's error measure
    ``(V_test^2 - V_pred^2)/V_test^2`` at fuselage contact for the seven
    locations whose change the text states, with ``V_test = v0 + stated change``
    (a reading of "approximately", not a test value), and the text's 5/15/30 %
    bands.

    Parameters
    ----------
    result : CrashResult; q : QuotedValues (loaded when None)
    """
    import matplotlib.pyplot as plt

    q = _indexed(q)
    fig, axs = plt.subplots(1, 2, figsize=(13, 4.2), constrained_layout=True)
    x = np.arange(len(POINTS))
    for j, t in enumerate(FIG20_TIMES):
        v2 = squared_velocities(result, t)
        axs[0].bar(x + 0.4 * j, [v2[n] / u.inch**2 for n in POINTS], width=0.4,
                   label=f"t = {min(t, result.time[-1]):.3f} s")
    axs[0].set_xticks(x + 0.2, list(POINTS), rotation=45, ha="right", fontsize=8)
    axs[0].set(ylabel="vz^2 [in^2/s^2]", title="our squared vertical velocities")
    axs[0].legend(fontsize=7)
    t_end = result.fuselage_contact or float(result.time[-1])
    err = text_implied_errors(result, q)
    names, errs = list(err), [100 * v for v in err.values()]
    axs[1].bar(np.arange(len(names)), errs)
    for band in (5, 15, 30):
        axs[1].axhspan(-band, band, color="g", alpha=0.07)
        axs[1].text(len(names) - 0.5, band, f"{band} %", fontsize=7, va="bottom", ha="right")
    axs[1].set_xticks(np.arange(len(names)), names, rotation=45, ha="right", fontsize=8)
    axs[1].set(ylabel="% error", title=f"% error at {t_end:.4f} s against v0 + the text's change")
    for ax in axs:
        ax.grid(alpha=0.3, axis="y")
    s = q.si
    fig.suptitle(f"Fig. 20 analogue. The paper: at 0.065 s {s('text_values/fig20_within5_065'):.0f}"
                 f" of 11 within 5 %, {s('statements/fig20_within15_065'):.0f} more within 15 %, "
                 f"largest {100 * s('statements/fig20_max_065'):.0f} % (roof BS255); at 0.095 s "
                 f"{s('statements/fig20_within15_095'):.0f} within 15 %, "
                 f"{s('statements/fig20_within30_095'):.0f} more within 30 %, "
                 f"{s('statements/fig20_off_095'):.0f} far off, every floor location within "
                 f"{100 * s('statements/fig20_floor_095'):.0f} %", fontsize=8)
    return fig
