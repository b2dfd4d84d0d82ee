"""A gear leg of a planar landing: strut, tyre and wheel on an inclined axis.

The leg is fixed in the airframe at an attachment point and an inclination;
its strut is a linear spring-damper along the axis whose axle node is
massless (paper 003's nose wheel is 0.84 kg on a 300 kg airframe), so the
stroke obeys the first-order balance ``F_ax = F_spring(s) + F_stop(s) + c ṡ``
along the strut, ``F_ax`` being the ground force resolved on the axis. The
end stops are the strut's elastic penalty (a smooth stop, not a rate clamp:
a clamp makes a stiff solver chatter). Every method takes floats or arrays,
so the integrator's right-hand side and the result's time series use the
same code.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from lgmodels.components.strut import LinearStrut
from lgmodels.components.tyre import Tyre
from lgmodels.components.wheel import Wheel
from lgmodels.laws import _xp as xp
from lgmodels.validation import require_in_range, require_positive

__all__ = ["GearLeg", "LegForces"]


class LegForces(NamedTuple):
    """Forces and speeds of one leg [SI] (floats or arrays)."""

    tyre_force: object      #: vertical ground force [N]
    drag: object            #: horizontal friction force on the tyre, rearward [N]
    axial_force: object     #: ground force resolved on the strut axis [N]
    stroke_rate: object     #: [m/s]
    conservative: object    #: strut spring plus end-stop elastic force [N]
    slip_speed: object      #: slip speed of the contact patch [m/s]
    axle_x: object          #: axle position from the c.g., ground axes [m]
    axle_z: object          #: [m]
    axis_x: object          #: strut unit vector (attachment to axle), ground axes [-]
    axis_z: object          #: [-]


@dataclass(frozen=True)
class GearLeg:
    """One gear leg (or several identical legs lumped, with ``strut``/``tyre`` summed).

    Parameters
    ----------
    strut : LinearStrut   spring ``F_0 + k s`` and damper ``c`` along the axis (``c > 0``)
    tyre : Tyre           vertical tyre force
    wheel : Wheel         rolling radius, inertia and friction of the leg's wheels
    attach : (float, float) [m]  attachment point in body axes from the c.g. (x forward, z up)
    length : float [m]    attachment to axle at zero stroke
    angle : float [rad]   inclination from the body vertical, positive with the axle forward
    """

    strut: LinearStrut
    tyre: Tyre
    wheel: Wheel
    attach: tuple[float, float]
    length: float
    angle: float = 0.0

    def __post_init__(self):
        require_positive("length", self.length, "m")
        require_positive("strut damping", self.strut.damping, "N s/m")
        require_in_range("angle", self.angle, "rad", -math.pi / 3, math.pi / 3)
        if self.strut.stroke_max >= self.length:
            raise ValueError(f"stroke_max = {self.strut.stroke_max!r} [m] must be shorter than "
                             f"length = {self.length!r} [m]")

    def axle(self, theta, stroke):
        """Axle position from the c.g. in ground axes [m] and the strut unit vector [-].

        Parameters
        ----------
        theta : float or array [rad]  airframe pitch
        stroke : float or array [m]   strut stroke
        """
        c, s = xp.cos(theta), xp.sin(theta)
        ax, az = self.attach
        dbx, dbz = math.sin(self.angle), -math.cos(self.angle)
        px, pz = ax * c - az * s, ax * s + az * c
        dx, dz = dbx * c - dbz * s, dbx * s + dbz * c
        ell = self.length - stroke
        return px + ell * dx, pz + ell * dz, dx, dz

    def forces(self, z, theta, vx, q, stroke, omega) -> LegForces:
        """Ground forces, strut balance and slip of the leg in one airframe state.

        Parameters
        ----------
        z : [m] c.g. height; theta : [rad] pitch; vx : [m/s] forward speed;
        q : [rad/s] pitch rate; stroke : [m]; omega : [rad/s] wheel speed
        (floats or equal-shaped arrays)
        """
        rx, rz, dx, dz = self.axle(theta, stroke)
        radius = self.wheel.radius
        f_t = self.tyre.force(radius - (z + rz))
        # slip from the axle's rigid-body speed (the stroke-rate part, ~1 %, is left out here)
        v_axle = vx - q * rz
        drag = self.wheel.friction(self.wheel.slip(v_axle, omega)) * f_t
        f_ax = drag * dx - f_t * dz
        conservative = self.strut.conservative_force(stroke)
        rate = (f_ax - conservative) / self.strut.damping
        v_contact = v_axle - rate * dx - omega * radius
        return LegForces(f_t, drag, f_ax, rate, conservative, v_contact, rx, rz, dx, dz)

    def scalar_forces(self):
        """:meth:`forces` on floats, its constants bound once, for an integrator.

        Same laws in the same order (tested equal to :meth:`forces` on random
        states); returns ``f(z, theta, vx, q, stroke, omega) -> LegForces`` of floats.
        """
        tyre = self.tyre.scalar_force()
        wheel, strut = self.wheel, self.strut
        radius, mu_peak, shape, stiffness = wheel.radius, wheel.mu_peak, wheel.shape, \
            wheel.stiffness
        ax, az = self.attach
        dbx, dbz = math.sin(self.angle), -math.cos(self.angle)
        length, f0, k, c = self.length, strut.preload, strut.stiffness, strut.damping
        smax, k_stop = strut.stroke_max, strut.stop_stiffness
        cos, sin, atan = math.cos, math.sin, math.atan

        def forces(z, theta, vx, q, stroke, omega):
            ct, st = cos(theta), sin(theta)
            dx, dz = dbx * ct - dbz * st, dbx * st + dbz * ct
            ell = length - stroke
            rx, rz = ax * ct - az * st + ell * dx, ax * st + az * ct + ell * dz
            f_t = tyre(radius - (z + rz))
            v_axle = vx - q * rz
            speed = abs(v_axle)
            slip = (v_axle - omega * radius) / (speed if speed > 1e-3 else 1e-3)
            drag = mu_peak * sin(shape * atan(stiffness * slip)) * f_t
            f_ax = drag * dx - f_t * dz
            bump = stroke - smax if stroke > smax else 0.0
            top = -stroke if stroke < 0.0 else 0.0
            conservative = f0 + k * stroke + k_stop * (bump - top)
            rate = (f_ax - conservative) / c
            return LegForces(f_t, drag, f_ax, rate, conservative,
                             v_axle - rate * dx - omega * radius, rx, rz, dx, dz)

        return forces
