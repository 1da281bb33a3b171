"""Geometry in plain floats (no numpy, no JSBSim: the MCAP writer process imports it to derive the
Foxglove tf and fix): the WGS84 ellipsoid as JSBSim uses it, geodetic <-> ECEF, the local
tangent-plane NED frame at a geodetic origin, and Euler angles to a quaternion. (The body-frame
rotations of the dynamics and the laws are :mod:`flightsim.frames`.)

The JSBSim plant (flightsim.plants.jsbsim_plant) maps JSBSim's ECEF position to the scenario's NED
frame with :class:`LocalFrame`; the Foxglove fix maps NED back to geodetic with the same frame.
"""

from __future__ import annotations

import math

FT_M = 0.3048  #: 1 ft in m (exact; flightsim.jsbsim_model.FT_M)

# -- WGS84 as JSBSim uses it (FGInertial: semi-axes in ft) -----------------------------------------
WGS84_A_M = 20925646.32546 * FT_M  #: semi-major axis (m), JSBSim's value
WGS84_B_M = 20855486.5951 * FT_M  #: semi-minor axis (m), JSBSim's value
_E2 = 1.0 - (WGS84_B_M / WGS84_A_M) ** 2  # first eccentricity squared


def geodetic_to_ecef(lat: float, lon: float, h: float) -> tuple[float, float, float]:
    """Geodetic latitude, longitude (rad) and height above the ellipsoid (m) to ECEF (m)."""
    sl, cl = math.sin(lat), math.cos(lat)
    N = WGS84_A_M / math.sqrt(1.0 - _E2 * sl * sl)
    return ((N + h) * cl * math.cos(lon), (N + h) * cl * math.sin(lon), (N * (1.0 - _E2) + h) * sl)


def ecef_to_geodetic(x: float, y: float, z: float) -> tuple[float, float, float]:
    """ECEF (m) to geodetic latitude, longitude (rad) and height (m); iterated to 1e-14 rad."""
    lon = math.atan2(y, x)
    p = math.hypot(x, y)
    lat = math.atan2(z, p * (1.0 - _E2))
    h = 0.0
    for _ in range(10):
        sl = math.sin(lat)
        N = WGS84_A_M / math.sqrt(1.0 - _E2 * sl * sl)
        h = p / math.cos(lat) - N if abs(lat) < 1.0 else z / sl - N * (1.0 - _E2)
        new = math.atan2(z, p * (1.0 - _E2 * N / (N + h)))
        if abs(new - lat) < 1e-14:
            lat = new
            break
        lat = new
    return lat, lon, h


def ecef_to_ned_matrix(lat: float, lon: float) -> tuple[tuple[float, float, float], ...]:
    """Rotation from ECEF to the NED frame at geodetic latitude/longitude (rad)."""
    sl, cl = math.sin(lat), math.cos(lat)
    so, co = math.sin(lon), math.cos(lon)
    return ((-sl * co, -sl * so, cl), (-so, co, 0.0), (-cl * co, -cl * so, -sl))


class LocalFrame:
    """The local tangent-plane NED frame at a geodetic origin (lat, lon in rad, altitude in m)."""

    def __init__(self, lat: float, lon: float, alt: float) -> None:
        self.lat, self.lon, self.alt = lat, lon, alt
        self.origin = geodetic_to_ecef(lat, lon, alt)
        self.R = ecef_to_ned_matrix(lat, lon)

    def to_ned(self, x: float, y: float, z: float) -> tuple[float, float, float]:
        """ECEF (m) to NED about the origin (m)."""
        dx, dy, dz = x - self.origin[0], y - self.origin[1], z - self.origin[2]
        r0, r1, r2 = self.R
        return (
            r0[0] * dx + r0[1] * dy + r0[2] * dz,
            r1[0] * dx + r1[1] * dy + r1[2] * dz,
            r2[0] * dx + r2[1] * dy + r2[2] * dz,
        )

    def to_ecef(self, n: float, e: float, d: float) -> tuple[float, float, float]:
        """NED about the origin (m) to ECEF (m)."""
        r0, r1, r2 = self.R
        o = self.origin
        return (
            o[0] + r0[0] * n + r1[0] * e + r2[0] * d,
            o[1] + r0[1] * n + r1[1] * e + r2[1] * d,
            o[2] + r0[2] * n + r1[2] * e + r2[2] * d,
        )

    def to_geodetic(self, n: float, e: float, d: float) -> tuple[float, float, float]:
        """NED about the origin (m) to geodetic latitude, longitude (rad) and height (m)."""
        return ecef_to_geodetic(*self.to_ecef(n, e, d))


def euler_to_quaternion(phi: float, theta: float, psi: float) -> tuple[float, float, float, float]:
    """Z-Y-X Euler angles (rad) to the body-to-NED unit quaternion (w, x, y, z)."""
    cf, sf = math.cos(phi / 2), math.sin(phi / 2)
    ct, st = math.cos(theta / 2), math.sin(theta / 2)
    cp, sp = math.cos(psi / 2), math.sin(psi / 2)
    return (
        cf * ct * cp + sf * st * sp,
        sf * ct * cp - cf * st * sp,
        cf * st * cp + sf * ct * sp,
        cf * ct * sp - sf * st * cp,
    )
