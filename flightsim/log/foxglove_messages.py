"""The Foxglove messages derived from a state (``foxglove.FrameTransform``, ``foxglove.LocationFix``)
in plain floats: math, orjson and flightsim.geometry only, so the MCAP writer process can import it
cheaply and derive them from the state rows (:func:`tf_encoder`, :func:`fix_encoder`;
flightsim.log.mcap_sink.McapSink.derived_writer). flightsim.log.foxglove (the sink, the scene, the
layout) uses and re-exports everything here; its docstring has the frames.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence

import orjson

from flightsim.geometry import LocalFrame, euler_to_quaternion
from flightsim.log.clock import NS_PER_S, stamp  # noqa: F401 (stamp: importable from here)

_S = math.sqrt(0.5)
#: The pose fields of a state record and their places in STATE_FIELDS.
_POSE = ("north", "east", "down", "phi", "theta", "psi")
#: q(ENU <- NED) as (w, x, y, z): 180 deg about (1, 1, 0)/sqrt(2) (swaps x/y, flips z).
Q_ENU_NED = (0.0, _S, _S, 0.0)
#: q(FRD <- FLU) as (w, x, y, z): 180 deg about x.
Q_FRD_FLU = (0.0, 1.0, 0.0, 0.0)

#: Colours of UAV 1, 2, ... (RGB 0..1), cycled; the same as the figures' (matplotlib tab10).
COLOURS = [
    (0.122, 0.467, 0.706),
    (1.0, 0.498, 0.055),
    (0.173, 0.627, 0.173),
    (0.839, 0.153, 0.157),
    (0.580, 0.404, 0.741),
    (0.549, 0.337, 0.294),
]


def qmul(a: Sequence[float], b: Sequence[float]) -> tuple[float, float, float, float]:
    """Hamilton product of quaternions (w, x, y, z)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    )


def enu_flu_quaternion(phi: float, theta: float, psi: float) -> dict[str, float]:
    """Orientation of body FLU in world ENU from the Z-Y-X Euler angles (rad) of body FRD in NED,
    as a Foxglove quaternion ``{"x", "y", "z", "w"}``: q(ENU <- NED) q(NED <- FRD) q(FRD <- FLU)."""
    qw, qx, qy, qz = euler_to_quaternion(phi, theta, psi)
    # qmul(qmul(Q_ENU_NED, q), Q_FRD_FLU) with the zero products left out (the same floats, up to the
    # sign of a zero; tests/test_foxglove.py): the constant quaternions only permute and scale by sqrt(1/2)
    a, b, c, d = _S * qw, _S * qz, _S * qx, _S * qy
    w, x, y, z = -(a + b), -c - d, d - c, -(a - b)
    if w < 0.0:  # q and -q are the same rotation: report the one with w >= 0
        w, x, y, z = -w, -x, -y, -z
    return {"x": x, "y": y, "z": z, "w": w}


def frame_transform(i: int, state: Mapping[str, float], ns: int) -> dict:
    """``foxglove.FrameTransform`` world -> ``uav{i}/base_link`` of a state record (NED, rad)."""
    return pose_transform(
        i, state["north"], state["east"], state["down"], state["phi"], state["theta"], state["psi"], ns
    )


def pose_transform(
    i: int, north: float, east: float, down: float, phi: float, theta: float, psi: float, ns: int
) -> dict:
    """``foxglove.FrameTransform`` world -> ``uav{i}/base_link`` of a pose (NED m, Euler rad)."""
    return {
        "timestamp": {"sec": ns // NS_PER_S, "nsec": ns % NS_PER_S},  # stamp(ns), inline
        "parent_frame_id": "world",
        "child_frame_id": f"uav{i}/base_link",
        "translation": {"x": east, "y": north, "z": -down},
        "rotation": enu_flu_quaternion(phi, theta, psi),
    }


class GeodeticOrigin:
    """The scenario origin: NED about it (m) to WGS84 latitude, longitude (deg), height (m)."""

    def __init__(self, latitude_deg: float, longitude_deg: float, altitude_m: float) -> None:
        self._frame = LocalFrame(math.radians(latitude_deg), math.radians(longitude_deg), altitude_m)
        self.degrees_m = (float(latitude_deg), float(longitude_deg), float(altitude_m))  # as given

    def geodetic(self, north: float, east: float, down: float) -> tuple[float, float, float]:
        lat, lon, h = self._frame.to_geodetic(north, east, down)
        return math.degrees(lat), math.degrees(lon), h


def location_fix(i: int, state: Mapping[str, float], origin: GeodeticOrigin, ns: int) -> dict:
    """``foxglove.LocationFix`` of a state record (covariance unknown: zeros, type 0)."""
    lat, lon, alt = origin.geodetic(state["north"], state["east"], state["down"])
    r, g, b = COLOURS[(i - 1) % len(COLOURS)]
    return {
        "timestamp": stamp(ns),
        "frame_id": f"uav{i}/base_link",
        "latitude": lat,
        "longitude": lon,
        "altitude": alt,
        "position_covariance": [0.0] * 9,
        "position_covariance_type": 0,
        "heading": state["psi"] % (2.0 * math.pi),
        "color": {"r": r, "g": g, "b": b, "a": 1.0},
    }


def tf_encoder(i: int) -> Callable[[tuple[str, ...], Sequence[float], int], bytes]:
    """The MCAP writer's encoder of UAV i's tf from its state row (McapSink.derived_writer): the
    JSON of :func:`pose_transform` of the row's pose at the log time, as McapSink.write encodes it."""
    index: dict[tuple[str, ...], tuple[int, ...]] = {}

    def encode(fields: tuple[str, ...], vals: Sequence[float], ns: int) -> bytes:
        at = index.get(fields)
        if at is None:
            at = index[fields] = tuple(fields.index(f) for f in _POSE)
        return orjson.dumps(pose_transform(i, *(vals[j] for j in at), ns))

    return encode


def fix_encoder(
    i: int, latitude_deg: float, longitude_deg: float, altitude_m: float
) -> Callable[[tuple[str, ...], Sequence[float], int], bytes]:
    """The MCAP writer's encoder of UAV i's fix from its state row (McapSink.derived_writer): the JSON
    of :func:`location_fix` of the row about the origin at the log time."""
    origin = GeodeticOrigin(latitude_deg, longitude_deg, altitude_m)

    def encode(fields: tuple[str, ...], vals: Sequence[float], ns: int) -> bytes:
        rec = dict(zip(fields, vals))
        return orjson.dumps(location_fix(i, rec, origin, ns))

    return encode
