"""The hinge check: a quasi-static cantilever of elasto-plastic hinges in pymunk.

A horizontal chain of the skid gear's hinges (:class:`~lgmodels.components.
tube_chain.HingeSet`), built in at one end and loaded at the tip, against a
static hinge-by-hinge reference (paper 001's classic design method, small
rotations): the check that the pymunk chain reproduces the bilinear law.
"""

from __future__ import annotations

import math

import numpy as np

from lgmodels.components.tube import HingeLaw
from lgmodels.components.tube_chain import HingeSet
from lgmodels.sim import _pymunk as pm

__all__ = ["cantilever", "cantilever_reference"]


def cantilever(hinge: HingeLaw, length: float, segments: int, mass_per_length: float, loads,
               hold: float = 0.3, dt: float = 2e-5, damping_ratio: float = 0.7,
               inertia_scale: float = 25.0, global_damping: float = 1e-4) -> dict:
    """Quasi-static tip load steps on a cantilever chain (pymunk): the check of the hinges.

    A horizontal chain of ``segments`` rigid segments, built in at x = 0 by a
    hinge to the static body, carries each tip force of ``loads`` [N] in turn
    (ramped from the previous one, then held) for ``hold`` [s] with heavy hinge
    and global (``space.damping``, the share of velocity kept per second)
    damping, without gravity.

    Parameters
    ----------
    hinge : HingeLaw; length : float [m]; segments : int [-]; mass_per_length : float [kg/m]
    loads : sequence of float [N]; hold : float [s]; dt : float [s]; damping_ratio : float [-]
    inertia_scale : float [-]; global_damping : float [-]

    Returns
    -------
    dict  ``tip`` [m] tip deflection at the end of each hold, ``plastic`` [rad] the
          hinges' plastic rotations at the end
    """
    space = pm.new_space(0.0, iterations=30, damping=global_damping)
    seg_len = length / segments
    m = mass_per_length * seg_len
    bodies = [pm.add_body(space, m, inertia_scale * m * seg_len**2 / 12.0,
                          ((i + 0.5) * seg_len, 0.0)) for i in range(segments)]
    chain = [space.static_body] + bodies
    for i in range(segments):
        pm.pin_joint(space, chain[i], chain[i + 1], (i * seg_len, 0.0))
    batch = pm.BodyBatch(space)
    # row -1: the static body (an extra zero row of the state and a discarded torque)
    rows = [-1] + [batch.row(b) for b in bodies]
    i_red = bodies[0].moment + m * (seg_len / 2) ** 2
    c_h = 2 * damping_ratio * math.sqrt(hinge.stiffness * i_red)
    hinges = HingeSet.from_rows([(rows[i], rows[i + 1], 0.0, hinge, c_h)
                                 for i in range(segments)]).bind(batch.size + 1)
    tip_body = bodies[-1]
    torque = np.zeros(batch.size + 1)
    tips, previous = [], 0.0
    steps = int(round(hold / dt))
    for load in loads:
        for k in range(steps):
            # ramp over the first half of the hold: a sudden load would overshoot into
            # extra (irreversible) plastic rotation
            f = previous + (load - previous) * min(2.0 * k / steps, 1.0)
            state = np.vstack([batch.read(), np.zeros(6)])
            hinges.torques(state, torque, dt)
            batch.forces[:] = 0.0
            batch.forces[:, 2] = torque[:-1]
            batch.write()
            tip_body.apply_force_at_local_point((0.0, -f), (seg_len / 2, 0.0))
            space.step(dt)
        previous = load
        tips.append(-tip_body.local_to_world((seg_len / 2, 0.0)).y)
    return {"tip": np.array(tips), "plastic": hinges.theta_p.copy()}


def cantilever_reference(hinge: HingeLaw, length: float, segments: int, loads) -> dict:
    """Static tip deflection of the same chain, hinge by hinge (small rotations).

    Hinge ``i`` at ``x_i = i L/n`` carries ``M_i = P (L - x_i)``; its rotation is
    the elasto-plastic law's loading branch, or the elastic unloading from the
    largest moment seen (isotropic hardening, monotonic history per hinge).

    Parameters
    ----------
    hinge : HingeLaw; length : float [m]; segments : int [-]; loads : sequence of float [N]

    Returns
    -------
    dict  ``tip`` [m] per load, ``plastic`` [rad] per hinge at the end
    """
    seg_len = length / segments
    x = np.arange(segments) * seg_len
    arm = length - x
    k, my, h = hinge.stiffness, hinge.yield_moment, hinge.hardening
    k_t = k * h / (k + h)
    m_max = np.zeros(segments)
    tips, plastic = [], np.zeros(segments)
    for load in loads:
        m = load * arm
        m_max = np.maximum(m_max, m)
        plastic = np.maximum(m_max - my, 0.0) * (1.0 / k_t - 1.0 / k)
        theta = m / k + plastic
        tips.append(float(np.sum(theta * arm)))
    return {"tip": np.array(tips), "plastic": plastic}
