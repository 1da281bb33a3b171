"""Airframe parameters: one file per aircraft, read by the analytic plant, the JSBSim model
generator and the controllers' nominal model.

The file is ``aircraft/<name>/airframe.yaml`` inside the installed ``aircraft`` package, or
``<folder>/<name>/airframe.yaml`` in a folder of the aircraft table :data:`AIRCRAFT_FOLDERS` (a user's
package of aircraft, docs/adding-an-aircraft.md). All values are SI; angles in rad unless the key says
``_deg``/``_degps``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING

import yaml

from flightsim.errors import AircraftError
from flightsim.registry import Registry

if TYPE_CHECKING:
    from flightsim.plants.thrust import PropellerMotor

SURFACES = ("aileron", "elevator", "rudder")
CHANNELS = ("thrust", *SURFACES)


@dataclass(frozen=True, slots=True)
class Aero:
    """Non-dimensional aerodynamic derivatives (Beard & McLain build-up, per rad)."""

    C_L0: float
    C_La: float
    C_Lq: float
    C_Lde: float
    C_Dp: float
    C_Dq: float
    C_Dde: float
    C_m0: float
    C_ma: float
    C_mq: float
    C_mde: float
    oswald_e: float
    stall_M: float
    stall_alpha0_rad: float
    C_Y0: float
    C_Yb: float
    C_Yp: float
    C_Yr: float
    C_Yda: float
    C_Ydr: float
    C_l0: float
    C_lb: float
    C_lp: float
    C_lr: float
    C_lda: float
    C_ldr: float
    C_n0: float
    C_nb: float
    C_np: float
    C_nr: float
    C_nda: float
    C_ndr: float


@dataclass(frozen=True, slots=True)
class Actuator:
    """A first-order actuator: bandwidth (rad/s), rate limit and position limits.

    For surfaces, ``rate_limit`` is rad/s and ``lo``/``hi`` are rad; for thrust N/s and N.
    """

    bandwidth_radps: float
    rate_limit: float
    lo: float
    hi: float


@dataclass(frozen=True, slots=True)
class Propulsion:
    """A DC motor and fixed-pitch propeller, computed inside JSBSim (``<brushless_dc_motor>`` and
    ``<propeller>``; flightsim.jsbsim_model). ``motor``: the published steady-state model
    (flightsim.plants.thrust.PropellerMotor); ``rotor_ixx_kgm2``: the rotating parts' inertia about
    the shaft; ``sense``: 1 or -1 (JSBSim's propeller sense); ``throttle``: the throttle channel's
    actuator (bandwidth rad/s, rate limit 1/s, limits 0..1). The thrust channel of ``actuators`` then
    describes the controllers' view (N)."""

    motor: PropellerMotor
    rotor_ixx_kgm2: float
    sense: float
    throttle: Actuator


@dataclass(frozen=True, slots=True)
class Airframe:
    """Rigid-body, geometry, aerodynamic and actuator data of one aircraft (SI)."""

    name: str
    mass_kg: float
    Jx: float
    Jy: float
    Jz: float
    Jxz: float
    S_m2: float
    b_m: float
    c_m: float
    aero: Aero
    actuators: dict[str, Actuator]
    path: Path
    #: A motor and propeller (JSBSim propulsion) instead of the ideal thrust force, or None.
    propulsion: Propulsion | None = None

    @property
    def aspect_ratio(self) -> float:
        """AR = b^2 / S."""
        return self.b_m**2 / self.S_m2

    @property
    def inertia(self) -> tuple[tuple[float, ...], ...]:
        """Inertia tensor (5) of the paper, body FRD, kg m^2: J13 = J31 = -Jxz."""
        return ((self.Jx, 0.0, -self.Jxz), (0.0, self.Jy, 0.0), (-self.Jxz, 0.0, self.Jz))


def aircraft_root() -> Path:
    """Folder holding the shipped aircraft: the data package ``flightsim.aircraft`` (the repository's
    ``aircraft/``), found through importlib.resources (:func:`flightsim.resources.shipped_dir`), never
    through the working directory."""
    from flightsim.resources import shipped_dir

    return shipped_dir("aircraft")


def _folder_of_module(module: object) -> Path:
    from importlib.resources import files

    return Path(str(files(module.__name__)))  # type: ignore[attr-defined]


def _folder_problem(obj: object) -> str | None:
    return None if isinstance(obj, Path) and obj.is_dir() else f"expected a folder of aircraft folders, got {obj!r}"


#: The users' aircraft: name of a collection -> a folder holding aircraft folders (``<name>/airframe.yaml``,
#: and the JSBSim model ``<name>/<name>.xml``). A user's package names its folder under the entry-point
#: group ``flightsim.aircraft`` (``mypkg = "mypkg.aircraft"``, a package whose folder holds them). The
#: shipped aircraft (:func:`aircraft_root`) come first: a user's aircraft cannot shadow one.
AIRCRAFT_FOLDERS: Registry[Path] = Registry("aircraft folder", "flightsim.aircraft", _folder_problem, _folder_of_module)


def aircraft_folder(name: str, root: Path | None = None) -> Path | None:
    """Folder of aircraft ``name`` that holds its ``airframe.yaml``: in the shipped ``root`` (default
    :func:`aircraft_root`), else in the first folder of :data:`AIRCRAFT_FOLDERS` that has it; None when
    none does."""
    for base in (root or aircraft_root(), *(f for _, f in AIRCRAFT_FOLDERS.items())):
        if (base / name / "airframe.yaml").is_file():
            return base / name
    return None


def known_aircraft() -> list[str]:
    """The names of every aircraft with an ``airframe.yaml`` (shipped and the users'), sorted."""
    bases = (aircraft_root(), *(f for _, f in AIRCRAFT_FOLDERS.items()))
    return sorted({p.name for base in bases for p in base.iterdir() if (p / "airframe.yaml").is_file()})


def aircraft_dir(name: str) -> Path:
    """Folder of aircraft ``name`` (:func:`aircraft_folder`); raises :class:`AircraftError` listing the
    known ones."""
    d = aircraft_folder(name)
    if d is None:
        d = aircraft_root() / name
        raise AircraftError(f"unknown aircraft {name!r} (no {d / 'airframe.yaml'}); known: {known_aircraft()}")
    return d


def _need(data: dict, key: str, where: str, path: Path) -> object:
    if not isinstance(data, dict) or key not in data:
        raise AircraftError(f"{path}: {where}{key}: missing")
    return data[key]


def _num(data: dict, key: str, where: str, path: Path) -> float:
    v = _need(data, key, where, path)
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
        raise AircraftError(f"{path}: {where}{key}: expected a finite number, got {v!r}")
    return float(v)


def parse_airframe(data: dict, path: Path) -> Airframe:
    """Build an :class:`Airframe` from the parsed YAML ``data`` (``path`` only for messages)."""
    aero_raw = _need(data, "aero", "", path)
    aero_keys = {f.name for f in fields(Aero)}
    extra = set(aero_raw) - aero_keys
    if extra:
        raise AircraftError(f"{path}: aero: unknown keys {sorted(extra)}")
    aero = Aero(**{k: _num(aero_raw, k, "aero.", path) for k in sorted(aero_keys)})
    inertia = _need(data, "inertia_kgm2", "", path)
    geo = _need(data, "geometry", "", path)
    acts_raw = _need(data, "actuators", "", path)
    acts: dict[str, Actuator] = {}
    for ch in CHANNELS:
        a = _need(acts_raw, ch, "actuators.", path)
        w = f"actuators.{ch}."
        if ch == "thrust":
            lo, hi = _num(a, "min", w, path), _num(a, "max", w, path)
            rate = _num(a, "rate_limit", w, path)
        else:
            lim = math.radians(_num(a, "limit_deg", w, path))
            lo, hi = -lim, lim
            rate = math.radians(_num(a, "rate_limit_degps", w, path))
        bw = _num(a, "bandwidth_radps", w, path)
        if not (bw > 0 and rate > 0 and hi > lo):
            raise AircraftError(f"{path}: {w}: expected bandwidth > 0, rate limit > 0, max > min")
        acts[ch] = Actuator(bw, rate, lo, hi)
    prop = _propulsion(data["propulsion"], path) if data.get("propulsion") is not None else None
    af = Airframe(
        name=str(_need(data, "name", "", path)),
        mass_kg=_num(data, "mass_kg", "", path),
        Jx=_num(inertia, "Jx", "inertia_kgm2.", path),
        Jy=_num(inertia, "Jy", "inertia_kgm2.", path),
        Jz=_num(inertia, "Jz", "inertia_kgm2.", path),
        Jxz=_num(inertia, "Jxz", "inertia_kgm2.", path),
        S_m2=_num(geo, "S_m2", "geometry.", path),
        b_m=_num(geo, "b_m", "geometry.", path),
        c_m=_num(geo, "c_m", "geometry.", path),
        aero=aero,
        actuators=acts,
        path=path,
        propulsion=prop,
    )
    if af.mass_kg <= 0 or af.Jx * af.Jz - af.Jxz**2 <= 0 or min(af.Jy, af.S_m2, af.b_m, af.c_m) <= 0:
        raise AircraftError(f"{path}: mass, inertia (Jx Jz > Jxz^2) and geometry must be positive")
    return af


def _propulsion(raw: dict, path: Path) -> Propulsion:
    """The ``propulsion:`` section: motor, propeller, rotor and throttle actuator (SI)."""
    from flightsim.plants.thrust import PropellerMotor  # (flightsim.plants imports this module)

    w = "propulsion."
    known = {"diameter_m", "kv_rpm_per_v", "resistance_ohm", "no_load_current_a", "battery_v", "c_t", "c_q",
             "rotor_ixx_kgm2", "sense", "throttle"}  # fmt: skip
    if not isinstance(raw, dict):
        raise AircraftError(f"{path}: propulsion: expected a mapping")
    extra = set(raw) - known
    if extra:
        raise AircraftError(f"{path}: propulsion: unknown keys {sorted(extra)}")
    coef = {}
    for key in ("c_t", "c_q"):
        v = _need(raw, key, w, path)
        if not (isinstance(v, list) and len(v) == 3 and all(isinstance(x, int | float) for x in v)):
            raise AircraftError(f"{path}: {w}{key}: expected [c0, c1, c2] (polynomial in the advance ratio J)")
        coef[key] = tuple(float(x) for x in v)
    motor = PropellerMotor(
        diameter_m=_num(raw, "diameter_m", w, path),
        kv_rpm_per_v=_num(raw, "kv_rpm_per_v", w, path),
        resistance_ohm=_num(raw, "resistance_ohm", w, path),
        no_load_current_a=_num(raw, "no_load_current_a", w, path),
        battery_v=_num(raw, "battery_v", w, path),
        c_t=coef["c_t"],
        c_q=coef["c_q"],
    )
    if min(motor.diameter_m, motor.kv_rpm_per_v, motor.resistance_ohm, motor.battery_v) <= 0:
        raise AircraftError(f"{path}: {w}: diameter, kv, resistance and battery voltage must be > 0")
    thr = _need(raw, "throttle", w, path)
    tw = f"{w}throttle."
    act = Actuator(_num(thr, "bandwidth_radps", tw, path), _num(thr, "rate_limit_per_s", tw, path), 0.0, 1.0)
    if not (act.bandwidth_radps > 0 and act.rate_limit > 0):
        raise AircraftError(f"{path}: {tw}: expected bandwidth > 0 and rate limit > 0")
    sense = _num(raw, "sense", w, path)
    if sense not in (1.0, -1.0):
        raise AircraftError(f"{path}: {w}sense: expected 1 or -1, got {sense}")
    ixx = _num(raw, "rotor_ixx_kgm2", w, path)
    if not ixx > 0:
        raise AircraftError(f"{path}: {w}rotor_ixx_kgm2: expected > 0")
    return Propulsion(motor, ixx, sense, act)


@cache
def load_airframe(name: str) -> Airframe:
    """Load ``aircraft/<name>/airframe.yaml`` from the installed package."""
    path = aircraft_dir(name) / "airframe.yaml"
    with path.open() as f:
        data = yaml.safe_load(f)
    return parse_airframe(data, path)
