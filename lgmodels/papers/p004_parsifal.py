"""Paper 004: fuselage-mounted two-stage oleo main gear of the PARSIFAL PrandtlPlane.

Inputs are read from ``data/004/`` (the paper's tables and text values);
everything the paper does not give is a field of :class:`Assumptions`, each
with its reason. The model is one main gear: two masses, the two-stage strut
of section 6.4 and four tyres in parallel (dual tandem bogie, no pitch).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from lgmodels import units as u
from lgmodels.calibrate import Calibration, calibrate_scalar
from lgmodels.components import Lift, OleoStrut, Orifice, SpinUp, Tyre, TwoStageGasSpring
from lgmodels.laws.energy import (equivalent_drop_mass, free_drop_height,
                                  reaction_factor_from_stroke)
from lgmodels.laws.systems import (brake_energy, heat_pack_mass, motor_corner_power,
                                   screw_motor_speed, screw_motor_torque)
from lgmodels.papers.assumptions import AssumptionSet
from lgmodels.papers.quoted import QuotedValues
from lgmodels.sim.drop import DropResult, DropTest
from lgmodels.validation import require_in_range, require_positive

SEED = "004"
G = u.g0


@dataclass(frozen=True)
class Assumptions(AssumptionSet):
    """Inputs paper 004 does not give, each with the reason for its value.

    Parameters
    ----------
    main_gear_share : [-]    share of the aircraft weight on the two main gears
    main_gears : [-]         number of main gears
    n_static : [-]           exponent of the static curve Table 3 describes
    recoil_area_ratio : [-]  ``A_E / A_p``
    oil_density : [kg/m^3]; discharge_coefficient : [-]
    recoil_check_ratio : [-] recoil-chamber orifice area in compression over ``A_E``
    recoil_orifice_area : [m^2]  recoil-chamber orifice area in recoil
    tyre_rated_deflection : [-]  tyre deflection at rated load / section height
    tyre_exponent : [-]          tyre curve exponent
    tyre_bottoming : [-]         deflection at rim contact / section height
    unsprung_strut_share : [-]   share of the shock-absorber mass below the strut
    v_ref : [m/s]                reference landing speed (brakes; spin-up ground speed)
    wheel_gyration : [m]         radius of gyration of tyre+rim+rotors
    lift_dump_ratio, lift_dump_delay [s], lift_dump_time [s]: lift dumping
    strut_efficiency, tyre_efficiency : [-]  energy-method efficiencies
    orifice_bounds : (float, float) [m^2]   calibration range of the main orifice
    """

    main_gear_share: float = 0.92
    main_gears: int = 2
    n_static: float = 1.0
    recoil_area_ratio: float = 0.15
    oil_density: float = 850.0
    discharge_coefficient: float = 0.7
    recoil_check_ratio: float = 0.05
    recoil_orifice_area: float = 1.5e-5
    tyre_rated_deflection: float = 0.32
    tyre_exponent: float = 1.2
    tyre_bottoming: float = 0.9
    unsprung_strut_share: float = 1.0 / 3.0
    v_ref: float = 140 * u.knot
    wheel_gyration: float = 0.36
    lift_dump_ratio: float = 0.3
    lift_dump_delay: float = 0.2
    lift_dump_time: float = 1.0
    strut_efficiency: float = 0.85
    tyre_efficiency: float = 0.47
    orifice_bounds: tuple = (3e-4, 6e-3)

    def __post_init__(self):
        require_in_range("main_gear_share", self.main_gear_share, "-", 0.0, 1.0, low_open=True)
        if int(self.main_gears) != self.main_gears or self.main_gears < 1:
            raise ValueError(f"main_gears = {self.main_gears!r} [-] must be a whole number >= 1")
        for name, unit in (("recoil_orifice_area", "m^2"), ("v_ref", "m/s"),
                           ("wheel_gyration", "m"), ("lift_dump_time", "s")):
            require_positive(name, getattr(self, name), unit)
        for name in ("strut_efficiency", "tyre_efficiency", "discharge_coefficient",
                     "tyre_rated_deflection", "tyre_bottoming", "unsprung_strut_share"):
            require_in_range(name, getattr(self, name), "-", 0.0, 1.0, low_open=True)

    #: why each value was chosen (shown in the notebook's assumption table)
    REASONS = {
        "main_gear_share": "nose gear takes 8 % of the weight, inside the 6-20 % band of sec. 3.1",
        "main_gears": "two main gears of four wheels each (Table 2: 8 = 4 x 2 tyres)",
        "n_static": "Table 3's static pressures read as the isothermal (slow) curve",
        "recoil_area_ratio": "recoil annulus about 15 % of the pneumatic area (typical strut "
                             "proportions; paper gives no section)",
        "oil_density": "MIL-PRF-5606 hydraulic oil, 850 kg/m^3",
        "discharge_coefficient": "sharp-edged orifice, Cd = 0.7 (Currey ch. 5: 0.6-0.9)",
        "recoil_check_ratio": "check valve of the recoil chamber opens wide in compression",
        "recoil_orifice_area": "tuned (stated here, not fitted to a record row): the smallest "
                               "rebound that lets the MLW drop settle without lift-off in 0.8 s, "
                               "as Fig. 14's loop ends at a steady load (sec. 4.1: recoil "
                               "orifices limit the rebound)",
        "tyre_rated_deflection": "radial aircraft tyre at rated load deflects about 32 % of "
                                 "its section height",
        "tyre_exponent": "mildly stiffening aircraft-tyre curve (Currey ch. 6)",
        "tyre_bottoming": "rim contact at 90 % of the section height",
        "unsprung_strut_share": "sliding tube and piston: a third of the shock-absorber mass",
        "v_ref": "140 kt, a typical reference speed of a 300-seat transport (paper gives none)",
        "wheel_gyration": "radius of gyration of tyre, rim and rotor disks about the axle",
        "lift_dump_ratio": "ground spoilers leave 30 % of the lift (sec. 6.5 gives no value)",
        "lift_dump_delay": "spoilers deploy 0.2 s after touchdown",
        "lift_dump_time": "spoilers take 1 s to act fully",
        "strut_efficiency": "oleo with metering pin, 0.8-0.9 (Currey ch. 2)",
        "tyre_efficiency": "tyre efficiency 0.47 (Currey ch. 2)",
        "orifice_bounds": "main orifice area range of the calibration scan",
    }



@dataclass(frozen=True)
class Gear:
    """One main gear of paper 004 built from its quoted values and the assumptions."""

    quoted: QuotedValues
    assumptions: Assumptions
    gas: TwoStageGasSpring
    tyre: Tyre
    mass_unsprung: float

    @classmethod
    def build(cls, assumptions: Assumptions = Assumptions(),
              quoted: QuotedValues | None = None) -> "Gear":
        """Size the gas spring from Table 3, the tyres from Table 2, the unsprung mass from Table 6."""
        q = quoted or QuotedValues.load(SEED)
        a = assumptions
        stroke_max = q.si("table3_shock_absorber/stroke_max")
        gas = TwoStageGasSpring.from_sizing(
            p_low0=q.si("table3_shock_absorber/p_low0"),
            p_high0=q.si("table3_shock_absorber/p_high0"),
            static_load=static_load(q, a, "mtow"),
            p_static=q.si("table3_shock_absorber/p_static"),
            static_stroke=q.si("table3_shock_absorber/static_stroke_ratio") * stroke_max,
            p_max=q.si("table3_shock_absorber/p_max"), max_stroke=stroke_max,
            n=q.si("text_values/polytropic_n"), n_static=a.n_static)
        section = 0.5 * (q.si("table2_tyres/main_tyre_diameter")
                         - q.si("table2_tyres/main_tyre_rim"))
        per_gear = int(q.si("table2_tyres/main_tyre_count")) // a.main_gears
        tyre = Tyre(rated_load=q.si("table2_tyres/main_tyre_max_static") * G,
                    rated_deflection=a.tyre_rated_deflection * section,
                    exponent=a.tyre_exponent, count=per_gear,
                    max_deflection=a.tyre_bottoming * section)
        return cls(q, a, gas, tyre, unsprung_mass(q, a))

    @property
    def stroke_max(self) -> float:
        """Maximum stroke [m] (Table 3)."""
        return self.quoted.si("table3_shock_absorber/stroke_max")

    def strut(self, orifice_area: float) -> OleoStrut:
        """The strut with a main orifice of ``orifice_area`` [m^2]."""
        a = self.assumptions
        area_e = a.recoil_area_ratio * self.gas.area
        return OleoStrut(
            gas=self.gas, area_inner=self.gas.area, area_recoil=area_e,
            main_orifice=Orifice(orifice_area, discharge_coefficient=a.discharge_coefficient),
            recoil_orifice=Orifice(a.recoil_check_ratio * area_e, a.recoil_orifice_area,
                                   discharge_coefficient=a.discharge_coefficient),
            oil_density=a.oil_density, stroke_max=self.stroke_max)

    def aircraft_mass(self, weight: str) -> float:
        """Aircraft mass carried by one main gear at ``"mtow"`` or ``"mlw"`` [kg]."""
        return static_load(self.quoted, self.assumptions, weight) / G

    def spin_up(self) -> SpinUp:
        """Spin-up of the four wheels at the assumed touchdown ground speed."""
        q, a = self.quoted, self.assumptions
        wheel_mass = (q.frame.set_index("key").loc[["tyre", "rim"], "si_value"].sum()
                      + 0.5 * q.si("text_values/heat_pack_mass"))
        inertia = self.tyre.count * wheel_mass * a.wheel_gyration**2
        radius = 0.5 * q.si("table2_tyres/main_tyre_diameter") - self.tyre.rated_deflection
        return SpinUp(inertia=inertia, radius=radius, forward_speed=a.v_ref)

    def drop(self, orifice_area: float, weight: str, sink_speed: float,
             spin_up: bool = False) -> DropResult:
        """Drop test with the equivalent reduced mass (sec. 6.6.1, ``L/W = 1``), run.

        Parameters
        ----------
        orifice_area : float [m^2]; weight : ``"mtow"`` or ``"mlw"``; sink_speed : float [m/s]
        spin_up : bool  spin the wheels up at touchdown
        """
        return DropTest.with_equivalent_mass(
            self.strut(orifice_area), self.tyre, self.aircraft_mass(weight),
            self.mass_unsprung, sink_speed, lift_ratio=1.0,
            spin_up=self.spin_up() if spin_up else None)

    def drop_test(self, orifice_area: float, weight: str, sink_speed: float,
                  spin_up: bool = False) -> tuple[DropTest, DropResult]:
        """``(result.test, result)`` of :meth:`drop`: the pair the committed notebook unpacks."""
        res = self.drop(orifice_area, weight, sink_speed, spin_up)
        return res.test, res

    def landing(self, orifice_area: float, weight: str, sink_speed: float,
                lift_dumping: bool, duration: float = 3.0) -> DropResult:
        """Vertical landing: the full aircraft share with lift ``L = W``, dumped or not."""
        a = self.assumptions
        lift = Lift(1.0, a.lift_dump_ratio, a.lift_dump_delay, a.lift_dump_time) \
            if lift_dumping else Lift(1.0)
        m = self.aircraft_mass(weight)
        return DropTest(self.strut(orifice_area), self.tyre, m - self.mass_unsprung,
                        self.mass_unsprung, sink_speed, lift=lift, duration=duration,
                        output_step=1e-3, spin_up=self.spin_up()).run()

    def calibrate_orifice(self, target_n: float, sink_speed: float) -> Calibration:
        """Main orifice area giving reaction factor ``target_n`` in the MLW drop.

        When the target is out of reach (the Table 3 gas curve alone exceeds it),
        the returned calibration is the closest approach, flagged unreachable.
        """
        def response(area):
            return self.drop(area, "mlw", sink_speed).reaction_factor

        return calibrate_scalar(response, target_n, self.assumptions.orifice_bounds,
                                "main orifice area", "m^2", points=7)


def static_load(q: QuotedValues, a: Assumptions, weight: str) -> float:
    """Static load on one main gear at ``"mtow"`` or ``"mlw"`` [N]."""
    return q.si(f"table1_aircraft/{weight}") * G * a.main_gear_share / a.main_gears


def unsprung_mass(q: QuotedValues, a: Assumptions) -> float:
    """Mass below the strut from Table 6 [kg]: wheels, brakes, rods, bogie, sliding tube."""
    t6 = q.frame[q.frame["table"] == "table6_weights"].set_index("key")
    below = ["tyre", "rim", "brake", "brake_rods", "bogie"]
    total = float((t6.loc[below, "si_value"] * t6.loc[below, "count"]).sum())
    return total + a.unsprung_strut_share * float(t6.loc["shock_absorber", "si_value"])


def table6_total(q: QuotedValues) -> float:
    """Sum of the Table 6 breakdown (without its total row) [kg]."""
    t6 = q.frame[(q.frame["table"] == "table6_weights") & (q.frame["key"] != "total")]
    return float((t6["si_value"] * t6["count"]).sum())


def actuator(q: QuotedValues) -> dict:
    """Motor torque [N m], speed [rad/s], power [W] and retraction time [s] from Table 5."""
    t = lambda k: q.si(f"table5_actuator/{k}")  # noqa: E731
    torque = screw_motor_torque(t("max_force"), t("screw_lead"), t("screw_efficiency"),
                                t("gear_ratio"), t("gearbox_efficiency"))
    speed = screw_motor_speed(t("max_speed"), t("screw_lead"), t("gear_ratio"))
    return {"torque": torque, "speed": speed, "power": motor_corner_power(torque, speed),
            "retraction_time": t("total_stroke") / t("max_speed"),
            "mass": t("linear_unit_mass") + t("motor_gearbox_mass") + t("electronics_mass")}


def brake(q: QuotedValues, a: Assumptions, v_ref: float | None = None) -> dict:
    """Brake energy [J] and heat-pack mass [kg] for the design landing stop at MLW."""
    v = (a.v_ref if v_ref is None else v_ref) / 1.3
    n_w = q.si("table2_tyres/main_tyre_count")
    e = brake_energy(q.si("table1_aircraft/mlw"), v, n_w, q.si("text_values/gamma"))
    m = heat_pack_mass(e, q.si("table4_brake_material/specific_heat"),
                       q.si("text_values/brake_temperature_rise"))
    return {"energy": e, "heat_pack_mass": m, "speed": v}


def implied_v_ref(q: QuotedValues, a: Assumptions) -> float:
    """Reference speed [m/s] at which the brake sizing gives the paper's 35 kg heat pack."""
    target = q.si("text_values/heat_pack_mass")
    return brentq(lambda v: brake(q, a, v)["heat_pack_mass"] - target, 10.0, 300.0)


def energy_method_reaction_factor(gear: Gear, sink_speed: float) -> float:
    """``N`` implied by the 550 mm stroke (work-energy theorem, sec. 4.1).

    The tyre deflection is the one at ``N W`` on the four tyres, solved together with ``N``.
    """
    a = gear.assumptions
    w = gear.aircraft_mass("mlw") * G

    def gap(n):
        d_t = gear.tyre.rated_deflection * (n * w / gear.tyre.force(gear.tyre.rated_deflection)) \
            ** (1.0 / gear.tyre.exponent)
        return reaction_factor_from_stroke(sink_speed, gear.stroke_max, a.strut_efficiency,
                                           a.tyre_efficiency, d_t, G) - n

    return brentq(gap, 0.1, 10.0)


def drop_height_and_mass(gear: Gear, weight: str, sink_speed: float, travel: float) -> dict:
    """Free-drop height [m] and equivalent reduced mass [kg] for a travel ``d`` [m]."""
    h = free_drop_height(sink_speed, G)
    return {"height": h, "mass": equivalent_drop_mass(gear.aircraft_mass(weight), h, travel, 1.0)}


def final_stroke(result: DropResult, window: float = 0.3) -> float:
    """Mean stroke over the last ``window`` [s] of a run (the settling stroke) [m]."""
    return float(np.mean(result.stroke[result.time >= result.time[-1] - window]))


def reaction_factor_bound(gear: Gear, weight: str, sink_speed: float) -> float:
    """Smallest reaction factor any orifice could give with this gas spring and tyre.

    While the strut compresses its force is at least the (polytropic) gas
    force, so a peak force ``F`` limits the stroke to ``s(F) = F_gas^-1(F)``
    and the strut's work to ``F s(F)``; the tyre stores at most its energy at
    ``F``. The drop's energy ``W h`` (equal for the landing with ``L = W`` and
    for the equivalent-mass drop) must fit: the smallest ``F`` with
    ``F s(F) + E_tyre(F) >= W g h`` bounds the peak from below [-].
    """
    w = gear.aircraft_mass(weight) * G
    energy = w * free_drop_height(sink_speed, G)
    tyre = gear.tyre

    def deflection(force):
        return tyre.rated_deflection * (force / tyre.force(tyre.rated_deflection)) \
            ** (1.0 / tyre.exponent)

    def stroke(force):
        if force <= float(gear.gas.force(0.0)):
            return 0.0
        if force >= float(gear.gas.force(gear.stroke_max)):
            return gear.stroke_max
        return brentq(lambda s: float(gear.gas.force(s)) - force, 0.0, gear.stroke_max)

    def surplus(force):
        return force * stroke(force) + float(tyre.energy(deflection(force))) - energy

    return brentq(surplus, 1e-3 * w, 20.0 * w) / w
