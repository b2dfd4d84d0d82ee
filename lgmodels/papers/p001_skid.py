"""Paper 001: helicopter skid landing gear with elasto-plastic cross tubes, in various soils.

Front view of the gear (:class:`lgmodels.sim.skid.SkidGear`): two cross
tubes as chains of rigid segments with bilinear elasto-plastic hinges, two
skids on the soil with Coulomb friction, two viscous dampers on the rear tube,
the fuselage rigid. The paper gives the material (7075-T6), not the tube
sizes, the helicopter weight or the gear geometry: those are
:class:`Assumptions`; the wall thickness is calibrated on Table 2's 0.40 case.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from lgmodels import units as u
from lgmodels.components.tube import Material, Tube
from lgmodels.components.tube_chain import TubeChain
from lgmodels.laws.energy import equivalent_drop_mass, free_drop_height
from lgmodels.papers.assumptions import AssumptionSet
from lgmodels.papers.quoted import QuotedValues
from lgmodels.sim.skid import SkidGear

SEED = "001"


@dataclass(frozen=True)
class Assumptions(AssumptionSet):
    """Inputs paper 001 does not give, each with its reason (``REASONS``). Lengths [m]."""

    design_mass: float = 2850.0
    half_track: float = 1.10
    top_height: float = 0.55
    top_half_width: float = 0.62
    clamp_half_width: float = 0.40
    segment: float = 0.155
    forward_od: float = 0.065
    rear_od: float = 0.075
    wall_scale: float = 1.0
    forward_wall: float = 0.005
    rear_wall: float = 0.006
    skid_mass: float = 6.0
    damper_c: float = 3000.0
    soil_stiffness: float = 1.5e7
    soil_damping: float = 2e4
    roll_gyration: float = 0.9
    cg_height: float = 1.2

    REASONS = {
        "design_mass": "maximum design mass of a 3 t class helicopter (A109 class, Agusta tests)",
        "half_track": "skid half-track",
        "top_height": "height of the tubes' straight central part above the ground",
        "top_half_width": "half-width of the straight central part",
        "clamp_half_width": "forward-tube clamps at +-0.40 m",
        "segment": "segment length, near the paper's 115 mm",
        "forward_od": "forward tube outer diameter",
        "rear_od": "rear tube outer diameter (the more massive member)",
        "wall_scale": "scale on both walls: calibrated on Table 2's 0.40 c.g. displacement",
        "forward_wall": "forward tube wall before the scale",
        "rear_wall": "rear tube wall before the scale",
        "skid_mass": "each skid",
        "damper_c": "each rear-tube damper [N s/m]",
        "soil_stiffness": "soil contact [N/m]: about 2 mm penetration at the peak reaction",
        "soil_damping": "soil contact damping [N s/m]",
        "roll_gyration": "fuselage roll radius of gyration",
        "cg_height": "c.g. above the ground at touchdown",
    }


    def tubes(self) -> tuple[Tube, Tube]:
        """Forward and rear tubes (7075-T6) with the scaled walls."""
        m = Material.al7075_t6()
        f_wall, r_wall = self.wall_scale * self.forward_wall, self.wall_scale * self.rear_wall
        return (Tube(self.forward_od, self.forward_od - 2 * f_wall, m),
                Tube(self.rear_od, self.rear_od - 2 * r_wall, m))


def quoted() -> QuotedValues:
    """Paper 001's quoted values."""
    return QuotedValues.load(SEED)


def tube_nodes(a: Assumptions) -> np.ndarray:
    """Front-view polyline of a cross tube: skid, leg, straight top, leg, skid [m]."""
    corner = (a.top_half_width, a.top_height)
    skid = (a.half_track, 0.0)
    leg = math.hypot(skid[0] - corner[0], skid[1] - corner[1])
    n_leg = max(int(round(leg / a.segment)), 2)
    n_top = max(int(round(2 * a.top_half_width / a.segment)), 2)
    n_top += n_top % 2                      # a node at the centre
    left_leg = np.linspace((-skid[0], skid[1]), (-corner[0], corner[1]), n_leg + 1)
    top = np.linspace((-corner[0], corner[1]), (corner[0], corner[1]), n_top + 1)
    right_leg = np.linspace((corner[0], corner[1]), (skid[0], skid[1]), n_leg + 1)
    return np.vstack([left_leg, top[1:], right_leg[1:]])


def gear(a: Assumptions = Assumptions(), q: QuotedValues | None = None, mu: float | None = None,
         mass: float | None = None, sink_speed: float | None = None, roll: float = 0.0,
         lateral_speed: float = 0.0, travel: float = 0.17, duration: float = 0.5) -> SkidGear:
    """The drop of the equivalent mass (rotor lift 2/3 of the weight, sec. 4).

    ``travel`` [m] is the ``d`` of ``W_e = W (h + (1 - L/W) d)/(h + d)``.
    """
    q = q or quoted()
    mu = q.si("text_values/friction_towing") if mu is None else mu
    v = q.si("text_values/sink_speed") if sink_speed is None else sink_speed
    mass = a.design_mass if mass is None else mass
    m_e = equivalent_drop_mass(mass, free_drop_height(v, u.g0), travel,
                               q.si("text_values/lift_ratio"))
    fwd, rear = a.tubes()
    nodes = tube_nodes(a)
    centre = len(nodes) // 2
    clamp = [int(np.argmin(np.abs(nodes[:, 0] - s * a.clamp_half_width)
                           + 10 * (nodes[:, 1] < a.top_height - 1e-9))) for s in (-1, 1)]
    corner = int(np.argmin(np.abs(nodes[:, 0] + a.top_half_width) + np.abs(nodes[:, 1] - a.top_height)))
    seg = float(np.hypot(*(nodes[1] - nodes[0])))
    tubes = (
        # forward clamps: one pinned, one free along the tube (sec. 2: no axial reaction)
        TubeChain("forward", nodes, fwd.hinge(seg), fwd.material.density * fwd.section[0],
                  (clamp[0],), {"A": centre}, sliders=(clamp[1],)),
        TubeChain("rear", nodes, rear.hinge(seg), rear.material.density * rear.section[0],
                  (centre,), {"C": corner, "D": centre}),
    )
    gear_mass = sum(t.mass_per_length * seg * (len(nodes) - 1) for t in tubes) + 2 * a.skid_mass
    fus = m_e - gear_mass
    dampers = tuple(("rear", 2 if side < 0 else len(nodes) - 3,
                     (side * (a.top_half_width + 0.1), a.top_height + 0.35), a.damper_c)
                    for side in (-1, 1))
    return SkidGear(tubes=tubes, fuselage_mass=fus, fuselage_inertia=fus * a.roll_gyration**2,
                    cg=(0.0, a.cg_height), skid_mass=a.skid_mass, dampers=dampers,
                    soil_stiffness=a.soil_stiffness, soil_damping=a.soil_damping,
                    mu_static=mu, mu_dynamic=mu, sink_speed=v, roll=roll,
                    lateral_speed=lateral_speed, duration=duration)


def calibrate_walls(target: float, a: Assumptions = Assumptions(), q: QuotedValues | None = None,
                    duration: float = 0.3, bounds=(0.6, 1.6)) -> Assumptions:
    """Wall scale giving the c.g. displacement ``target`` [m] at friction 0.40 (Table 2).

    The equivalent mass uses ``d = target``: the drop rig's mass is one number
    for every test, fixed once.

    Raises
    ------
    ValueError  if no scale in ``bounds`` reaches the target
    """
    q = q or quoted()

    def gap(scale):
        g = gear(dataclasses.replace(a, wall_scale=scale), q, mu=0.40, travel=target,
                 duration=duration)
        return g.run().max_cg_displacement - target

    lo, hi = gap(bounds[0]), gap(bounds[1])
    if lo * hi > 0:
        raise ValueError(f"calibration: no wall_scale in {bounds} [-] gives a c.g. displacement "
                         f"of {target:.4f} m (ends give {lo + target:.4f} and {hi + target:.4f} m)")
    return dataclasses.replace(a, wall_scale=brentq(gap, *bounds, xtol=2e-3))


def static_curve(a: Assumptions, which: str, loads) -> np.ndarray:
    """Classic design method: skid deflection [m] of one tube half under vertical skid loads [N].

    The tube half between its fuselage support (forward: the clamp; rear: the
    centre pin) and the skid is a cantilever of the same hinges; a vertical
    load ``P`` at the skid gives ``M_i = P x_i`` at a hinge ``x_i`` inboard of
    the skid (horizontal arm), each rotating by the loading branch of the
    bilinear law; the skid deflection is ``Σ θ_i x_i`` (small rotations, no
    friction: the classic approach, paper 001 sec. 1).
    """
    fwd, rear = a.tubes()
    tube = fwd if which == "forward" else rear
    nodes = tube_nodes(a)
    support_x = a.clamp_half_width if which == "forward" else 0.0
    seg = float(np.hypot(*(nodes[1] - nodes[0])))
    hinge = tube.hinge(seg)
    right = nodes[nodes[:, 0] >= support_x - 1e-9]
    arms = a.half_track - right[:-1, 0]           # hinges from the support to the skid
    k, my, h = hinge.stiffness, hinge.yield_moment, hinge.hardening
    k_t = k * h / (k + h)
    out = []
    for p in np.atleast_1d(loads):
        m = p * arms
        theta = np.where(m <= my, m / k, my / k + (m - my) / k_t)
        out.append(float(np.sum(theta * arms)))
    return np.array(out)
