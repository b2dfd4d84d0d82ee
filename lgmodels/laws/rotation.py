"""Rigid-body rotation: unit quaternions ``q = (w, x, y, z)`` from body to ground axes."""

from __future__ import annotations

import numpy as np

__all__ = ["quat_multiply", "quat_to_matrix", "quat_from_axis_angle", "quat_derivative", "cross",
           "euler_rigid_body"]


def quat_multiply(a, b):
    """Hamilton product ``a ⊗ b``.

    Parameters
    ----------
    a, b : array [-] quaternions ``(w, x, y, z)``
    """
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([aw * bw - ax * bx - ay * by - az * bz,
                     aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw])


def quat_to_matrix(q):
    """Rotation matrix (body to ground) of a unit quaternion.

    Parameters
    ----------
    q : array [-] unit quaternion ``(w, x, y, z)``
    """
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def quat_from_axis_angle(axis, angle):
    """Quaternion of a rotation by ``angle`` [rad] about ``axis`` (normalised here).

    Parameters
    ----------
    axis : array [-] 3-vector, any length; angle : float [rad]
    """
    axis = np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    return np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis])


def quat_derivative(q, omega_body):
    """Kinematics ``q̇ = ½ q ⊗ (0, ω)`` with ``ω`` [rad/s] in body axes.

    Parameters
    ----------
    q : array [-] unit quaternion ``(w, x, y, z)``; omega_body : array [rad/s] ``ω``

    Returns
    -------
    array [1/s] ``q̇``
    """
    return 0.5 * quat_multiply(q, (0.0, omega_body[0], omega_body[1], omega_body[2]))


def cross(a, b):
    """Cross product of two 3-vectors (``np.cross`` is slow on single vectors).

    Parameters
    ----------
    a, b : array [``a``] 3-vectors, each in its own unit (the product is in their product)
    """
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def euler_rigid_body(omega, inertia, inertia_inv, moment):
    """Euler's equations in body axes, ``ω̇ = J⁻¹ (M - ω × J ω)`` [rad/s^2].

    Paper 002, eq. (3), the Newton-Euler form every rigid-body model here uses.

    Parameters
    ----------
    omega : array [rad/s] ``ω`` in body axes; inertia : array [kg m^2] ``J`` (3x3);
    inertia_inv : array [1/(kg m^2)] ``J⁻¹``; moment : array [N m] ``M`` in body axes
    """
    return inertia_inv @ (moment - cross(omega, inertia @ omega))
