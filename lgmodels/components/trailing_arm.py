"""Lever kinematics of a trailing-arm main gear (paper 002, Fig. 4).

Coordinates: x aft, y up, origin at the lever pivot; the lever angle ``φ`` is
measured from the +x axis (negative: the axle below the pivot).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lgmodels.validation import require_in_range, require_positive

__all__ = ["TrailingArmGeometry", "strut_kinematics_scalar"]


def strut_kinematics_scalar(phi, r, ax, ay):
    """Pin-to-pin strut length [m] and its derivative with the lever angle [m/rad], on floats.

    :meth:`TrailingArmGeometry.strut_length` and :meth:`~TrailingArmGeometry.dl_dphi`
    as plain float code (numpy on a scalar costs more than the arithmetic) that the
    scipy reference's right-hand side and the compiled pymunk loop share.

    Parameters
    ----------
    phi : float [rad] lever angle; r : float [m] pivot to the strut's lower pin
    ax, ay : float [m] the strut's upper pin, from the pivot
    """
    c, s = math.cos(phi), math.sin(phi)
    bx, by = r * c, r * s
    length = math.hypot(ax - bx, ay - by)
    return length, -((ax - bx) * (-r * s) + (ay - by) * (r * c)) / length


@dataclass(frozen=True)
class TrailingArmGeometry:
    """Lever kinematics of a trailing-arm gear.

    Parameters
    ----------
    lever_length : float [m]      pivot to axle
    lever_angle : float [rad]     lever angle at touchdown (from +x, negative downwards)
    strut_lever_point : float [m] distance from the pivot to the strut's lower pin, on the lever
    strut_top : (float, float) [m] strut's upper pin on the gear body, from the pivot
    wheel_radius : float [m]
    """

    lever_length: float
    lever_angle: float
    strut_lever_point: float
    strut_top: tuple[float, float]
    wheel_radius: float

    def __post_init__(self):
        require_positive("lever_length", self.lever_length, "m")
        require_in_range("lever_angle", self.lever_angle, "rad", -math.pi / 2, math.pi / 2,
                         low_open=True, high_open=True)
        require_in_range("strut_lever_point", self.strut_lever_point, "m", 0.0,
                         self.lever_length, low_open=True)
        require_positive("wheel_radius", self.wheel_radius, "m")
        if self.strut_length(self.lever_angle) < 1e-3:
            raise ValueError("strut_top and the strut's lever pin coincide: the strut has no "
                             f"length (strut_top = {self.strut_top!r} [m])")
        if abs(self.dl_dphi(self.lever_angle)) < 1e-4:
            raise ValueError("the strut line passes through the lever pivot: the strut cannot "
                             "resist lever rotation (motion ratio zero)")
        if self.wheel_radius >= self.lever_length + abs(self.strut_top[1]):
            raise ValueError(f"wheel_radius = {self.wheel_radius!r} [m] does not fit the linkage")

    def strut_pin(self, phi):
        """Strut lower pin relative to the pivot, ``(x, y)`` [m].

        Parameters
        ----------
        phi : float or array [rad]  lever angle (from +x, negative downwards)
        """
        return self.strut_lever_point * np.cos(phi), self.strut_lever_point * np.sin(phi)

    def axle(self, phi):
        """Axle relative to the pivot, ``(x, y)`` [m].

        Parameters
        ----------
        phi : float or array [rad]  lever angle (from +x, negative downwards)
        """
        return self.lever_length * np.cos(phi), self.lever_length * np.sin(phi)

    def strut_length(self, phi):
        """Pin-to-pin strut length [m].

        Parameters
        ----------
        phi : float or array [rad]  lever angle (from +x, negative downwards)
        """
        bx, by = self.strut_pin(phi)
        return np.hypot(self.strut_top[0] - bx, self.strut_top[1] - by)

    def dl_dphi(self, phi):
        """Derivative of the strut length with the lever angle [m/rad].

        Parameters
        ----------
        phi : float or array [rad]  lever angle (from +x, negative downwards)
        """
        bx, by = self.strut_pin(phi)
        ax, ay = self.strut_top
        dbx, dby = -self.strut_lever_point * np.sin(phi), self.strut_lever_point * np.cos(phi)
        return -((ax - bx) * dbx + (ay - by) * dby) / self.strut_length(phi)

    def scalar_strut_kinematics(self):
        """A float-only ``phi [rad] -> (strut_length [m], dl_dphi [m/rad])`` for an ODE's
        right-hand side: :func:`strut_kinematics_scalar` (tested equal to
        :meth:`strut_length` and :meth:`dl_dphi`), the geometry bound once."""
        r = float(self.strut_lever_point)
        ax, ay = (float(v) for v in self.strut_top)
        return lambda phi: strut_kinematics_scalar(phi, r, ax, ay)

    def motion_ratio(self, phi=None):
        """Strut stroke per unit of vertical axle travel relative to the body, ``ds/dy`` [-].

        Parameters
        ----------
        phi : float or array [rad], optional  lever angle (default: ``lever_angle``, touchdown)
        """
        phi = self.lever_angle if phi is None else phi
        # the axle rises (dy = L cos φ dφ) as the strut shortens (ds = -dℓ)
        return -self.dl_dphi(phi) / (self.lever_length * np.cos(phi))
