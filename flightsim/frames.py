"""Rotations and frame conversions of the dynamics and the laws (paper eqs. (6), (9), errata E1, E2,
E10), with numpy. (:mod:`flightsim.geometry` is the Earth: WGS84, ECEF and the local NED frame at the
scenario origin, in plain floats.)

Conventions: NED inertial frame, body FRD, Z-Y-X (yaw psi, pitch theta, roll phi) Euler angles.
All angles in rad.
"""

from __future__ import annotations

import math

import numpy as np

from flightsim.geometry import euler_to_quaternion  # noqa: F401 (re-exported; no numpy in it)


def R1(phi: float, theta: float, psi: float) -> np.ndarray:
    """Body-to-NED rotation of (6) (erratum E2: the standard Z-Y-X matrix)."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    cp, sp = math.cos(psi), math.sin(psi)
    return np.array(
        [
            [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
            [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
            [-st, sf * ct, cf * ct],
        ]
    )


def R2(phi: float, theta: float) -> np.ndarray:
    """Euler-rate to body-rate matrix of (6), omega = R2 @ dEuler/dt (erratum E1: phi, not psi)."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, st = math.cos(theta), math.sin(theta)
    return np.array([[1.0, 0.0, -st], [0.0, cf, sf * ct], [0.0, -sf, cf * ct]])


def R2_inv(phi: float, theta: float) -> np.ndarray:
    """Body-rate to Euler-rate matrix of (3): dEuler/dt = R2_inv @ omega (singular at |theta| = 90 deg)."""
    cf, sf = math.cos(phi), math.sin(phi)
    ct, tt = math.cos(theta), math.tan(theta)
    return np.array([[1.0, sf * tt, cf * tt], [0.0, cf, -sf], [0.0, sf / ct, cf / ct]])


def R3(alpha: float, beta: float) -> np.ndarray:
    """Body-to-wind rotation of (9); (7) uses its inverse R3^T (erratum E10)."""
    ca, sa = math.cos(alpha), math.sin(alpha)
    cb, sb = math.cos(beta), math.sin(beta)
    return np.array([[ca * cb, sb, sa * cb], [-ca * sb, cb, -sa * sb], [-sa, 0.0, ca]])


def skew(a: np.ndarray) -> np.ndarray:
    """S(a) with S(a) @ b = a x b."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def wrap_pi(angle: float) -> float:
    """Wrap an angle (rad) to [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def ned_to_enu(north: float, east: float, down: float) -> tuple[float, float, float]:
    """A NED vector in ENU coordinates (x east, y north, z up)."""
    return east, north, -down
