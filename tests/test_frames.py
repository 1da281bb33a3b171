"""Rotations (6), (9): orthonormality, and R2^-1 against numerical differentiation (errata E1, E2)."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from flightsim.frames import R1, R2, R3, R2_inv, euler_to_quaternion, skew, wrap_pi

angle = st.floats(-math.pi, math.pi)
pitch = st.floats(-1.4, 1.4)


@given(angle, pitch, angle)
def test_R1_is_a_rotation(phi, theta, psi):
    R = R1(phi, theta, psi)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    assert abs(np.linalg.det(R) - 1.0) < 1e-12


@given(st.floats(-1.5, 1.5), st.floats(-1.5, 1.5))
def test_R3_is_a_rotation(alpha, beta):
    R = R3(alpha, beta)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    assert abs(np.linalg.det(R) - 1.0) < 1e-12
    # R3 maps the body air velocity to the wind x axis: V [1, 0, 0] (definition of alpha, beta)
    V = 30.0
    u, v, w = V * math.cos(alpha) * math.cos(beta), V * math.sin(beta), V * math.sin(alpha) * math.cos(beta)
    np.testing.assert_allclose(R @ np.array([u, v, w]), [V, 0, 0], atol=1e-9)


def test_R1_elementary_rotations():
    # yaw 90 deg: body x points east
    np.testing.assert_allclose(R1(0, 0, math.pi / 2) @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    # pitch up 90 deg: body x points up (-down)
    np.testing.assert_allclose(R1(0, math.pi / 2, 0) @ [1, 0, 0], [0, 0, -1], atol=1e-15)
    # roll right 90 deg: body y points down
    np.testing.assert_allclose(R1(math.pi / 2, 0, 0) @ [0, 1, 0], [0, 0, 1], atol=1e-15)


@given(angle, pitch)
def test_R2_inverse(phi, theta):
    np.testing.assert_allclose(R2(phi, theta) @ R2_inv(phi, theta), np.eye(3), atol=1e-9)


@settings(max_examples=50)
@given(angle, st.floats(-1.2, 1.2), angle, st.floats(-2, 2), st.floats(-2, 2), st.floats(-2, 2))
def test_R2_inv_matches_numerical_euler_derivative(phi, theta, psi, dphi, dtheta, dpsi):
    """Body rates from the rotation matrix derivative, S(omega) = R^T dR/dt, must give back the
    Euler-angle rates through R2^-1 (3)."""
    h = 1e-6
    e0 = np.array([phi, theta, psi])
    de = np.array([dphi, dtheta, dpsi])
    Rp, Rm = R1(*(e0 + h * de)), R1(*(e0 - h * de))
    Rdot = (Rp - Rm) / (2 * h)
    W = R1(*e0).T @ Rdot
    omega = np.array([W[2, 1], W[0, 2], W[1, 0]])
    np.testing.assert_allclose(R2_inv(phi, theta) @ omega, de, atol=1e-6)


def test_skew_is_cross_product():
    a, b = np.array([1.0, -2.0, 0.5]), np.array([0.3, 4.0, -1.0])
    np.testing.assert_allclose(skew(a) @ b, np.cross(a, b))


@given(angle, pitch, angle)
def test_quaternion_matches_R1(phi, theta, psi):
    w, x, y, z = euler_to_quaternion(phi, theta, psi)
    R = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )
    np.testing.assert_allclose(R, R1(phi, theta, psi), atol=1e-12)


def test_wrap_pi():
    assert wrap_pi(3 * math.pi / 2) == -math.pi / 2
    assert abs(wrap_pi(-3 * math.pi / 2) - math.pi / 2) < 1e-15
    assert wrap_pi(0.5) == 0.5
