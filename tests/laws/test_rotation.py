"""Quaternion kinematics and Euler's equations against hand values.

Quaternions ``(w, x, y, z)``, Hamilton's convention (Kuipers, *Quaternions and
Rotation Sequences*, ch. 5): ``i j = k``, ``j k = i``, ``k i = j``. Tolerances
``atol=1e-15``: exact values up to rounding of sin/cos.
"""

import math

import numpy as np
import pytest

from lgmodels.laws.rotation import (cross, euler_rigid_body, quat_derivative,
                                    quat_from_axis_angle, quat_multiply, quat_to_matrix)

I, J, K = (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0), (0.0, 0.0, 0.0, 1.0)


def test_hamilton_product_of_the_basis():
    np.testing.assert_array_equal(quat_multiply(I, J), K)
    np.testing.assert_array_equal(quat_multiply(J, K), I)
    np.testing.assert_array_equal(quat_multiply(K, I), J)
    np.testing.assert_array_equal(quat_multiply(J, I), np.negative(K))
    np.testing.assert_array_equal(quat_multiply(I, I), (-1.0, 0.0, 0.0, 0.0))


def test_hamilton_product_general_hand_value():
    # (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = -60 + 12i + 30j + 24k (expanded by hand)
    np.testing.assert_array_equal(quat_multiply((1, 2, 3, 4), (5, 6, 7, 8)), (-60, 12, 30, 24))


def test_rotation_matrix_of_quarter_turns():
    # 90 deg about z takes x to y; 90 deg about x takes y to z; about y takes z to x
    for axis, src, dst in (((0, 0, 1), 0, 1), ((1, 0, 0), 1, 2), ((0, 1, 0), 2, 0)):
        r = quat_to_matrix(quat_from_axis_angle(axis, math.pi / 2))
        np.testing.assert_allclose(r[:, src], np.eye(3)[dst], atol=1e-15)


def test_rotation_matrix_general_angle_is_rodrigues():
    # Rodrigues: R = I + sin(a) [u]x + (1 - cos(a)) [u]x^2, axis normalised by the law
    axis, a = np.array([1.0, 2.0, 2.0]), 0.7
    u = axis / 3.0
    ux = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    rod = np.eye(3) + math.sin(a) * ux + (1 - math.cos(a)) * ux @ ux
    q = quat_from_axis_angle(axis, a)
    np.testing.assert_allclose(q, [math.cos(a / 2), *(math.sin(a / 2) * u)], atol=1e-15)
    np.testing.assert_allclose(quat_to_matrix(q), rod, atol=1e-15)


def test_quaternion_rate_of_a_spin_about_z():
    # q(t) = (cos(ωt/2), 0, 0, sin(ωt/2)) spinning at ω about body z: q' = (ω/2)(-sin, 0, 0, cos)
    w, t = 3.0, 0.4
    q = np.array([math.cos(w * t / 2), 0.0, 0.0, math.sin(w * t / 2)])
    np.testing.assert_allclose(quat_derivative(q, (0.0, 0.0, w)),
                               [-w / 2 * q[3], 0.0, 0.0, w / 2 * q[0]], atol=1e-15)


def test_cross_product_hand_value():
    np.testing.assert_array_equal(cross((1.0, 2.0, 3.0), (4.0, 5.0, 6.0)), (-3.0, 6.0, -3.0))


def test_euler_equations_hand_value():
    # J = diag(1, 2, 3), ω = (1, 1, 1): J ω = (1, 2, 3), ω x Jω = (1, -2, 1);
    # with M = (1, 0, 0): ω' = J^-1 (M - ω x Jω) = (0, 1, -1/3)
    inertia = np.diag([1.0, 2.0, 3.0])
    dw = euler_rigid_body(np.ones(3), inertia, np.linalg.inv(inertia), np.array([1.0, 0, 0]))
    assert dw == pytest.approx([0.0, 1.0, -1 / 3], abs=1e-15)


def test_quaternion_rate_at_identity_is_half_the_body_rate():
    # q' = ½ q ⊗ (0, ω): at q = 1 it is (0, ω/2), each body axis in its own slot
    np.testing.assert_array_equal(quat_derivative((1.0, 0.0, 0.0, 0.0), (2.0, -4.0, 6.0)),
                                  (0.0, 1.0, -2.0, 3.0))
