"""The JSBSim plant: one ``jsbsim.FGFDMExec`` per UAV, stepped at dt, read and written through
JSBSim properties (cached property nodes in the step; no string look-ups in the hot path).

The aircraft is ``aircraft/<name>/<name>.xml`` of the installed ``aircraft`` package, generated from
the airframe file by :mod:`flightsim.jsbsim_model`. Every JSBSim property the plant uses is listed in
:data:`PROPERTIES` and checked to exist right after loading: JSBSim silently creates a misspelled
property, so a wrong name would otherwise read 0 forever.

Frames and units. JSBSim integrates a rotating WGS84 Earth with J2 gravity; the plant maps its state
to the analytic plant's :class:`~flightsim.plants.base.State` (SI, rad):

- position: JSBSim's ECEF position converted exactly (WGS84 with JSBSim's own semi-axes) to the
  local tangent-plane NED frame at the scenario origin (geodetic latitude, longitude, altitude);
  ``h`` is the geodetic height above the origin's altitude (JSBSim's terrain elevation is set to
  the origin's altitude, so ``h`` is ``position/h-agl-ft``). Over a distance d the tangent-plane
  ``-down`` and ``h`` differ by the Earth's curvature, about d^2 / (2 R): 8 mm at 320 m, 7.8 m at 10 km.
- ``u, v, w``: air-relative body velocity ``velocities/{u,v,w}-aero-fps`` (wind and turbulence
  removed), ``V`` = ``velocities/vt-fps``, ``alpha``/``beta`` = ``aero/alpha-rad``/``aero/beta-rad``
  (atan2(w, u) and asin(v / V), the analytic plant's definitions).
- ``phi, theta, psi``: JSBSim's Euler angles of the body relative to the local NED frame at the
  aircraft (``attitude/*-rad``); psi wrapped to [-pi, pi). The local frame turns against the
  origin's frame by d / R (0.09 deg per 10 km).
- ``p, q, r``: ``velocities/{p,q,r}-rad_sec``, the body rates relative to the Earth-fixed (ECEF)
  frame in body axes: the analytic model's body rates relative to its non-rotating flat Earth.
  (``velocities/p-aero-rad_sec`` also removes turbulence rotation; ``pi-rad_sec`` adds the Earth's
  rotation, 7.3e-5 rad/s.)

Timing. ``step(applied, d)`` writes the commands and the disturbance, then calls ``run()`` once.
JSBSim's ``run()`` first integrates with the derivatives of the previous frame, then runs the
actuators and the forces: the state after step k was integrated with the actuator outputs (and
disturbance) of step k - 1. Against the analytic plant this is a one-frame (dt) delay of every input.
``actuator`` reports the actuator outputs computed from the last command. The state's ``t`` is
k dt (step count times dt), not JSBSim's accumulated float time.

Integrators: :data:`INTEGRATORS` (see docs/jsbsim.md for the measured choice).
"""

from __future__ import annotations

import contextlib
import logging
import math
import tempfile
from collections.abc import Callable
from pathlib import Path

import jsbsim

from flightsim.airframe import CHANNELS, Airframe, aircraft_folder, aircraft_root, load_airframe
from flightsim.errors import AircraftError, strict_keywords
from flightsim.frames import R1
from flightsim.geometry import (  # noqa: F401 (the plant's geodesy, re-exported)
    WGS84_A_M,
    WGS84_B_M,
    LocalFrame,
    ecef_to_geodetic,
    ecef_to_ned_matrix,
    geodetic_to_ecef,
)
from flightsim.jsbsim_model import (
    ACT,
    CMD,
    DIST_FORCE,
    DIST_MOMENT,
    FAULT_BIAS,
    FAULT_RHO,
    FT_M,
    LBF_N,
    LBFFT_NM,
    PROPULSION_OUT,
    SURF,
    channel_properties,
    generate_xml,
)
from flightsim.plants.base import IDENTITY_EFFECTS, ChannelEffects, Command, Disturbance, InitialCondition, Plant, State
from flightsim.plants.thrust import PROPULSION_FIELDS, ThrustMap  # noqa: F401 (re-exported)

log = logging.getLogger(__name__)

#: JSBSim integrator codes (FGPropagate::eIntegrateType).
RECT_EULER, TRAPEZOIDAL, AB2, AB3, AB4 = 1, 2, 3, 4, 5
#: Integrators selected after loading (JSBSim's defaults: rect. Euler, AB2, rect. Euler, AB3).
INTEGRATORS: dict[str, int] = {
    "simulation/integrator/rate/rotational": AB3,
    "simulation/integrator/rate/translational": AB3,
    "simulation/integrator/position/rotational": AB3,
    "simulation/integrator/position/translational": AB3,
}

#: MIL-F-8785C / MIL-HDBK-1797 Dryden turbulence (FGWinds::tType: 0 none, 1 standard, 2 Culp,
#: 3 Milspec, 4 Tustin).
TURB_NONE, TURB_MILSPEC = 0, 3

#: Every JSBSim property the plant reads or writes, with its role and unit. Checked after loading.
PROPERTIES: dict[str, str] = {
    # initial condition (written by reset)
    "ic/terrain-elevation-ft": "reset: ground (= origin altitude) above the WGS84 ellipsoid (ft)",
    "ic/long-gc-rad": "reset: longitude (rad)",
    "ic/lat-geod-rad": "reset: geodetic latitude (rad)",
    "ic/h-agl-ft": "reset: geodetic height above the terrain, i.e. above the origin altitude (ft)",
    "ic/phi-rad": "reset: roll angle (rad)",
    "ic/theta-rad": "reset: pitch angle (rad)",
    "ic/psi-true-rad": "reset: yaw angle (rad)",
    "ic/p-rad_sec": "reset: body roll rate relative to the Earth (rad/s)",
    "ic/q-rad_sec": "reset: body pitch rate relative to the Earth (rad/s)",
    "ic/r-rad_sec": "reset: body yaw rate relative to the Earth (rad/s)",
    "ic/vw-mag-fps": "reset: horizontal steady wind speed (ft/s)",
    "ic/vw-dir-deg": "reset: direction the horizontal wind blows towards (deg from north)",
    "ic/u-fps": "reset: Earth-relative body velocity x (ft/s)",
    "ic/v-fps": "reset: Earth-relative body velocity y (ft/s)",
    "ic/w-fps": "reset: Earth-relative body velocity z (ft/s)",
    # environment (written by reset)
    "atmosphere/gust-down-fps": "reset: vertical steady wind (ft/s, down); the IC cannot carry it",
    "atmosphere/turb-type": "reset: turbulence model (0 none, 3 MIL-spec Dryden)",
    "atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps": "reset: wind at 20 ft for the Dryden intensities",
    "atmosphere/turbulence/milspec/severity": "reset: probability-of-exceedance index (1..7; 0 turns it off)",
    "simulation/randomseed": "reset: seed of JSBSim's random generator (turbulence)",
    **{k: "reset: integrator code" for k in INTEGRATORS},
    f"external_reactions/{DIST_FORCE}/magnitude": "reset: 1 (the components carry the force)",
    f"external_reactions/{DIST_MOMENT}/magnitude-lbsft": "reset: 1 (the components carry the moment)",
    # commands and disturbances (written every step)
    **{CMD[ch]: f"step: {ch} command ({'N' if ch == 'thrust' else 'rad'})" for ch in CHANNELS},
    f"external_reactions/{DIST_FORCE}/x": "step: disturbance force m d_v, body x (lbf)",
    f"external_reactions/{DIST_FORCE}/y": "step: disturbance force m d_v, body y (lbf)",
    f"external_reactions/{DIST_FORCE}/z": "step: disturbance force m d_v, body z (lbf)",
    f"external_reactions/{DIST_MOMENT}/l": "step: disturbance moment J d_w, body x (lbf ft)",
    f"external_reactions/{DIST_MOMENT}/m": "step: disturbance moment J d_w, body y (lbf ft)",
    f"external_reactions/{DIST_MOMENT}/n": "step: disturbance moment J d_w, body z (lbf ft)",
    # state (read every step)
    "position/ecef-x-ft": "state: ECEF position x (ft)",
    "position/ecef-y-ft": "state: ECEF position y (ft)",
    "position/ecef-z-ft": "state: ECEF position z (ft)",
    "position/h-agl-ft": "state: geodetic height above the terrain (= origin altitude) (ft)",
    "velocities/u-aero-fps": "state: air-relative body velocity x (ft/s)",
    "velocities/v-aero-fps": "state: air-relative body velocity y (ft/s)",
    "velocities/w-aero-fps": "state: air-relative body velocity z (ft/s)",
    "velocities/vt-fps": "state: airspeed (ft/s)",
    "aero/alpha-rad": "state: angle of attack (rad)",
    "aero/beta-rad": "state: sideslip (rad)",
    "attitude/phi-rad": "state: roll angle to the local NED frame (rad)",
    "attitude/theta-rad": "state: pitch angle (rad)",
    "attitude/psi-rad": "state: yaw angle (rad, [0, 2 pi))",
    "velocities/p-rad_sec": "state: body roll rate relative to the Earth (rad/s)",
    "velocities/q-rad_sec": "state: body pitch rate relative to the Earth (rad/s)",
    "velocities/r-rad_sec": "state: body yaw rate relative to the Earth (rad/s)",
    **{ACT[ch]: f"actuator output: {ch} ({'N' if ch == 'thrust' else 'rad'})" for ch in CHANNELS},
    **{FAULT_RHO[ch]: f"step: surface-fault rho of {ch} (1 when healthy)" for ch in CHANNELS},
    **{FAULT_BIAS[ch]: f"step: surface-fault bias of {ch} ({'N' if ch == 'thrust' else 'rad'})" for ch in CHANNELS},
    **{
        SURF[ch]: f"reaching the airframe: {ch} after the surface fault ({'N' if ch == 'thrust' else 'rad'})"
        for ch in CHANNELS
    },
    # checked once after reset
    "atmosphere/wind-north-fps": "check: steady wind north (ft/s) after run_ic",
    "atmosphere/wind-east-fps": "check: steady wind east (ft/s) after run_ic",
    "atmosphere/wind-down-fps": "check: steady wind down (ft/s) after run_ic (0: carried by the gust)",
}

#: 1 slug/ft^3 in kg/m^3 (JSBSim's density unit).
SLUGFT3_KGM3 = 515.3788183931961
#: The propulsion hook's extra properties (propeller aircraft): JSBSim's outputs and the density.
PROPULSION_PROPERTIES: dict[str, str] = {
    PROPULSION_OUT["thrust"]: "propulsion: propeller thrust (lbf)",
    PROPULSION_OUT["rpm"]: "propulsion: propeller speed (rpm)",
    PROPULSION_OUT["torque"]: "propulsion: motor torque reacting on the airframe, -sense * P / Omega (lbf ft)",
    PROPULSION_OUT["power"]: "propulsion: power absorbed by the propeller (lbf ft/s)",
    PROPULSION_OUT["current"]: "propulsion: motor current (A)",
    PROPULSION_OUT["advance_ratio"]: "propulsion: advance ratio J = u / (n D)",
    "atmosphere/rho-slugs_ft3": "propulsion: air density for the thrust map (slug/ft^3)",
}
#: Grid of the thrust map built from the published motor and propeller (m/s; throttle).
MAP_SPEEDS_MPS = tuple(2.0 * i for i in range(41))  # 0 .. 80 m/s
MAP_THROTTLES = tuple(0.02 * i for i in range(51))  # 0 .. 1
#: Spin-up of the propeller at reset (s): at the start throttle the rotor runs this long, then the
#: initial condition is applied again (JSBSim's run_ic keeps the rotor speed).
SPIN_UP_S = (0.4, 0.1)


def properties_for(airframe: Airframe) -> dict[str, str]:
    """:data:`PROPERTIES` of ``airframe``'s model: with the throttle chain in place of the thrust
    channel and :data:`PROPULSION_PROPERTIES` for a propeller aircraft."""
    if airframe.propulsion is None:
        return PROPERTIES
    names = channel_properties(airframe)
    swap = {
        CMD["thrust"]: names["cmd"]["thrust"],
        ACT["thrust"]: names["act"]["thrust"],
        FAULT_RHO["thrust"]: names["rho"]["thrust"],
        FAULT_BIAS["thrust"]: names["bias"]["thrust"],
        SURF["thrust"]: names["out"]["thrust"],
    }
    out = {swap.get(k, k): (v.replace("(N)", "(throttle 0..1)") if k in swap else v) for k, v in PROPERTIES.items()}
    return {**out, **PROPULSION_PROPERTIES}


_STATE_PROPS = (
    "position/ecef-x-ft",
    "position/ecef-y-ft",
    "position/ecef-z-ft",
    "position/h-agl-ft",
    "velocities/u-aero-fps",
    "velocities/v-aero-fps",
    "velocities/w-aero-fps",
    "velocities/vt-fps",
    "aero/alpha-rad",
    "aero/beta-rad",
    "attitude/phi-rad",
    "attitude/theta-rad",
    "attitude/psi-rad",
    "velocities/p-rad_sec",
    "velocities/q-rad_sec",
    "velocities/r-rad_sec",
)


# -- JSBSim console output -------------------------------------------------------------------------
class _CaptureLogger(jsbsim.FGLogger):
    """Collects JSBSim's log records (level, text) instead of printing them."""

    def __init__(self) -> None:
        super().__init__()
        self.records: list[tuple[int, str]] = []
        self._level = 0
        self._parts: list[str] = []

    def set_level(self, level: jsbsim.LogLevel) -> None:
        self._level = int(level)
        self._parts = []

    def file_location(self, filename: str, line: int) -> None:
        self._parts.append(f"{filename}:{line}: ")

    def message(self, message: str) -> None:
        self._parts.append(message)

    def format(self, format: jsbsim.LogFormat) -> None:
        pass

    def flush(self) -> None:
        text = "".join(self._parts).strip()
        if text:
            self.records.append((self._level, text))
        self._parts = []

    def text(self, min_level: int = int(jsbsim.LogLevel.WARN)) -> str:
        return " | ".join(t for lvl, t in self.records if lvl >= min_level)


class _captured:
    """Context manager: route JSBSim's log to a :class:`_CaptureLogger` (thread-local in JSBSim)."""

    def __enter__(self) -> _CaptureLogger:
        self._prev = jsbsim.get_logger()
        self.cap = _CaptureLogger()
        jsbsim.set_logger(self.cap)
        return self.cap

    def __exit__(self, *exc: object) -> None:
        jsbsim.set_logger(self._prev)
        for lvl, text in self.cap.records:
            if lvl >= int(jsbsim.LogLevel.WARN):
                log.warning("JSBSim: %s", text)


def run_ic_trimmed(fdm: jsbsim.FGFDMExec, where: object = "") -> None:
    """JSBSim's initial-condition evaluation in trim mode (every actuator passes its command; all
    models run once, nothing is integrated); JSBSim's log captured, a failure raised naming ``where``."""
    with _captured() as cap:
        fdm.set_trim_status(True)
        ok = fdm.run_ic()
        fdm.set_trim_status(False)
    if not ok:
        head = f"{where}: " if where else ""
        raise RuntimeError(f"{head}JSBSim run_ic failed: {cap.text() or 'no message'}")


def _quiet() -> None:
    """No banner or start-up chatter from JSBSim (a process-wide static)."""
    jsbsim.FGJSBBase().debug_lvl = 0


def generated_model(airframe: Airframe) -> str | None:
    """The JSBSim model text to fly for ``airframe`` when it is not its shipped file's (the scenario's
    plant uncertainty applied to a shipped airframe file): generated by flightsim.jsbsim_model; None
    for a shipped airframe (or an aircraft without an airframe file), which flies the shipped XML."""
    if aircraft_folder(airframe.name, aircraft_root()) is None or airframe == load_airframe(airframe.name):
        return None
    return generate_xml(airframe)


# -- the plant -------------------------------------------------------------------------------------
class JSBSimPlant(Plant):
    """JSBSim plant of one UAV (see the module docstring).

    ``origin_*`` is the geodetic origin of the local NED frame (deg, deg, m above the ellipsoid,
    which JSBSim's standard atmosphere treats as sea level); ``wind_ned_mps`` a steady wind (the air
    mass velocity, NED, m/s); ``turbulence`` a :class:`flightsim.scenario.Turbulence` (or None);
    ``seed`` seeds JSBSim's random generator (reduced modulo 2^31). Any other keyword is an error
    naming the accepted ones.
    """

    steps_in_phases = True  # advance runs the frame, state reads it back (Plant.steps_in_phases)

    @strict_keywords
    def __init__(
        self,
        airframe: Airframe,
        dt: float,
        origin_altitude_m: float = 0.0,
        origin_latitude_deg: float = 0.0,
        origin_longitude_deg: float = 0.0,
        wind_ned_mps: tuple[float, float, float] = (0.0, 0.0, 0.0),
        turbulence: object | None = None,
        seed: int = 0,
        thrust_factor: float = 1.0,
    ) -> None:
        if not dt > 0:
            raise ValueError(f"dt must be > 0, got {dt}")
        self.airframe = airframe
        self.dt = float(dt)
        lat0, lon0 = math.radians(origin_latitude_deg), math.radians(origin_longitude_deg)
        self.frame = LocalFrame(lat0, lon0, float(origin_altitude_m))
        self.wind = tuple(float(w) for w in wind_ned_mps)
        if len(self.wind) != 3 or not all(math.isfinite(w) for w in self.wind):
            raise ValueError(f"wind_ned_mps: expected 3 finite numbers, got {wind_ned_mps!r}")
        self.seed = int(seed) % (2**31)
        model = getattr(turbulence, "model", "none") if turbulence is not None else "none"
        if model == "none":
            self._turb = (TURB_NONE, 0.0, 0)
        elif model == "dryden":
            sev = int(getattr(turbulence, "severity", 0))
            if sev < 1:
                raise ValueError(
                    "environment.turbulence: dryden needs severity >= 1; JSBSim's MIL-spec model is off "
                    "when its probability-of-exceedance index is 0"
                )
            self._turb = (TURB_MILSPEC, float(getattr(turbulence, "wind_speed_at_6m_mps", 0.0)) / FT_M, sev)
        else:
            raise ValueError(f"environment.turbulence.model: unknown model {model!r} (none or dryden)")
        self.thrust_factor = float(thrust_factor)  # plant uncertainty: thrust per newton commanded
        #: the generated model of a perturbed airframe (written to a temporary folder for each load)
        self.generated_xml = generated_model(airframe)
        folder = aircraft_folder(airframe.name, aircraft_root()) or aircraft_root() / airframe.name
        self.model_file = folder / f"{airframe.name}.xml"  # (a user's aircraft: in its folder, flightsim.airframe)
        m = airframe.mass_kg
        self._force_scale = m / LBF_N  # (m/s^2) -> lbf
        self._J = airframe.inertia
        self._limit_pairs = tuple((airframe.actuators[ch].lo, airframe.actuators[ch].hi) for ch in CHANNELS)
        self._names = channel_properties(airframe)
        self._properties = properties_for(airframe)
        prop = airframe.propulsion
        #: The thrust interface of a propeller aircraft: the published motor and propeller's
        #: steady-state map inverts the thrust command (N) into the throttle (flightsim.plants.thrust).
        self.thrust_map: ThrustMap | None = None
        if prop is not None:
            self.thrust_map = ThrustMap.from_motor(prop.motor, MAP_SPEEDS_MPS, MAP_THROTTLES)
            self._limit_pairs = ((prop.throttle.lo, prop.throttle.hi), *self._limit_pairs[1:])
        self._throttle_cmd = 0.0
        self._throttle_limit = 0
        self._set_fault_thrust_dirty = False
        self._applied: Command | None = None
        self._fdm: jsbsim.FGFDMExec | None = None
        self._fresh = False
        self._dv: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self._dw: tuple[float, float, float] = (0.0, 0.0, 0.0)
        self._started = False  # reset() done (the state is readable)
        self._state: State | None = None
        self._load()  # fail now (missing file, bad XML, unknown property), not at the first reset
        self._k = 0
        self._act_cache: Command | None = None

    # -- loading -------------------------------------------------------------------------------
    def _load(self) -> None:
        """A fresh FGFDMExec with the aircraft loaded, properties checked and nodes cached."""
        self.close()
        _quiet()
        path = self.model_file
        if self.generated_xml is None and not path.is_file():
            raise AircraftError(f"{path}: JSBSim aircraft file not found (python -m flightsim.jsbsim_model makes it)")
        with contextlib.ExitStack() as stack, _captured() as cap:
            root = str(aircraft_root().parent)
            if self.generated_xml is not None:  # JSBSim reads the file only while loading
                tmp = stack.enter_context(tempfile.TemporaryDirectory(prefix="flightsim-jsbsim-"))
                d = Path(tmp) / "aircraft" / self.airframe.name
                d.mkdir(parents=True)
                (d / path.name).write_text(self.generated_xml)
                root, path = tmp, Path(f"{path} (perturbed: plant uncertainty)")
            fdm = jsbsim.FGFDMExec(root, None)
            if self.generated_xml is None and path.parent.parent != aircraft_root():  # a user's aircraft folder
                fdm.set_aircraft_path(str(path.parent.parent))
            fdm.disable_output()
            fdm.set_dt(self.dt)  # before load_model: the actuators read dt when they are built
            try:
                ok = fdm.load_model(self.airframe.name)
            except jsbsim.BaseError as e:
                raise AircraftError(f"{path}: JSBSim could not load the aircraft: {str(e).strip()}") from None
            fdm.disable_output()
        if not ok:
            raise AircraftError(f"{path}: JSBSim could not load the aircraft: {cap.text() or 'no message'}")
        pm = fdm.get_property_manager()
        missing = [name for name in self._properties if not pm.hasNode(name)]
        if missing:
            raise AircraftError(
                f"{path}: JSBSim properties used by the plant do not exist after loading "
                f"(misspelled, or missing from the model): {', '.join(missing)}"
            )
        self._fdm = fdm
        self._pm = pm
        node = {name: pm.get_node(name) for name in self._properties}
        self._node = node
        nm = self._names
        self._set_cmd = tuple(node[nm["cmd"][ch]].set_double_value for ch in CHANNELS)
        self._get_act = tuple(node[nm["act"][ch]].get_double_value for ch in CHANNELS)
        self._get_surf = tuple(node[nm["out"][ch]].get_double_value for ch in CHANNELS)
        self._set_fault = tuple(
            (node[nm["rho"][ch]].set_double_value, node[nm["bias"][ch]].set_double_value) for ch in CHANNELS
        )
        if self.thrust_map is not None:
            self._get_prop = tuple(
                node[PROPULSION_OUT[k]].get_double_value for k in ("thrust", "rpm", "torque", "current")
            )
            self._get_rho = node["atmosphere/rho-slugs_ft3"].get_double_value
        self._surface: ChannelEffects = IDENTITY_EFFECTS
        self._set_f = tuple(node[f"external_reactions/{DIST_FORCE}/{c}"].set_double_value for c in "xyz")
        self._set_m = tuple(node[f"external_reactions/{DIST_MOMENT}/{c}"].set_double_value for c in "lmn")
        self._get_state: tuple[Callable[[], float], ...] = tuple(node[n].get_double_value for n in _STATE_PROPS)
        self._run = fdm.run
        self._fresh = True

    def read_property(self, name: str) -> float:
        """Read any existing JSBSim property (diagnostics, tests); unknown names raise KeyError
        instead of being silently created."""
        if self._fdm is None or not self._pm.hasNode(name):
            raise KeyError(f"no JSBSim property {name!r}")
        return self._pm.get_node(name).get_double_value()

    @property
    def fdm(self) -> jsbsim.FGFDMExec:
        """The underlying FGFDMExec (for diagnostics)."""
        assert self._fdm is not None, "plant is closed"
        return self._fdm

    # -- interface -----------------------------------------------------------------------------
    def reset(self, ic: InitialCondition) -> State:
        """Start at ``ic`` (NED position about the origin, air-relative body velocity, Euler angles,
        body rates), trimmed: the actuators start exactly at the IC's actuator values."""
        self._started = False
        if not self._fresh:
            self._load()  # a clean JSBSim (actuators, turbulence filters, random stream, IC object)
        self._fresh = False
        node = self._node
        set_ = lambda name, value: node[name].set_double_value(float(value))  # noqa: E731
        self._write_ic(ic)
        set_(f"external_reactions/{DIST_FORCE}/magnitude", 1.0)
        set_(f"external_reactions/{DIST_MOMENT}/magnitude-lbsft", 1.0)
        for s in (*self._set_f, *self._set_m):
            s(0.0)
        self._dv = (0.0, 0.0, 0.0)
        self._dw = (0.0, 0.0, 0.0)
        self._write_surface(IDENTITY_EFFECTS)
        self._set_fault_thrust_dirty = False
        self._throttle_limit = 0
        # actuators start at the IC's values: trim status makes every actuator pass its input
        act = ic.actuator
        for s, val in zip(self._set_cmd, (act.thrust, act.aileron, act.elevator, act.rudder)):
            s(float(val))
        fdm = self.fdm

        def run_ic() -> None:
            run_ic_trimmed(fdm)

        if self.thrust_map is not None:
            # the throttle of the IC's thrust (the map, at the IC's airspeed and JSBSim's density);
            # the rotor spun up to it by JSBSim itself, then the IC applied again (the rotor keeps
            # its speed): the run starts with the propeller turning at its steady speed
            self._set_cmd[0](0.0)
            run_ic()
            V0 = math.sqrt(ic.u * ic.u + ic.v * ic.v + ic.w * ic.w)
            self._throttle_cmd = self.thrust_map.throttle(act.thrust, V0, self._get_rho() * SLUGFT3_KGM3).throttle
            self._set_cmd[0](self._throttle_cmd)
            set_("atmosphere/turb-type", TURB_NONE)  # no turbulence (nor its random draws) while spinning up
            for t_spin in SPIN_UP_S:
                run_ic()
                for _ in range(int(round(t_spin / self.dt))):
                    fdm.run()
            set_("atmosphere/turb-type", self._turb[0])
        run_ic()
        self._check_start(ic)
        return self._started_at_ic()

    def _started_at_ic(self) -> State:
        """Mark the plant reset (tick 0, no cached actuator, command or state) and return its state."""
        self._k = 0
        self._act_cache = None
        self._applied = None
        self._state = None
        self._started = True
        return self.state

    def _write_ic(self, ic: InitialCondition) -> None:
        """Write the environment (integrators, turbulence, seed, vertical wind) and the initial
        condition (position, attitude, rates, horizontal wind, velocity) into JSBSim's ``ic/*`` and
        ``atmosphere/*`` properties, before ``run_ic``."""
        node = self._node
        set_ = lambda name, value: node[name].set_double_value(float(value))  # noqa: E731
        fr = self.frame
        # the environment first: the turbulence and seed before run_ic (which already draws from it)
        for name, code in INTEGRATORS.items():
            set_(name, code)
        kind, w20, sev = self._turb
        set_("atmosphere/turb-type", kind)
        set_("atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps", w20)
        set_("atmosphere/turbulence/milspec/severity", sev)
        set_("simulation/randomseed", self.seed)
        wn, we, wd = self.wind
        set_("atmosphere/gust-down-fps", wd / FT_M)
        # position: NED about the origin -> geodetic (height above the origin altitude = terrain)
        lat, lon, hgt = fr.to_geodetic(ic.north, ic.east, ic.down)
        set_("ic/terrain-elevation-ft", fr.alt / FT_M)
        set_("ic/long-gc-rad", lon)
        set_("ic/lat-geod-rad", lat)
        set_("ic/h-agl-ft", (hgt - fr.alt) / FT_M)
        set_("ic/phi-rad", ic.phi)
        set_("ic/theta-rad", ic.theta)
        set_("ic/psi-true-rad", ic.psi)
        set_("ic/p-rad_sec", ic.p)
        set_("ic/q-rad_sec", ic.q)
        set_("ic/r-rad_sec", ic.r)
        # horizontal wind through the IC (run_ic copies the IC's wind into the atmosphere); the IC
        # keeps it while the Earth-relative body velocity u_air + R1^T wind is set next
        wh = math.hypot(wn, we)
        set_("ic/vw-mag-fps", wh / FT_M)
        if wh > 0.0:
            set_("ic/vw-dir-deg", math.degrees(math.atan2(we, wn)))
        Rt = R1(ic.phi, ic.theta, ic.psi).T  # NED -> body
        wb = Rt @ (wn, we, wd)
        set_("ic/u-fps", (ic.u + wb[0]) / FT_M)
        set_("ic/v-fps", (ic.v + wb[1]) / FT_M)
        set_("ic/w-fps", (ic.w + wb[2]) / FT_M)

    def _check_start(self, ic: InitialCondition) -> None:
        """The started state must be the IC (guards against JSBSim IC semantics changing)."""
        self._check_ic_state(ic)
        a = ic.actuator
        thrust0 = a.thrust if self.thrust_map is None else self._throttle_cmd
        for ch, g, (lo, hi), val in zip(
            CHANNELS, self._get_act, self._limit_pairs, (thrust0, a.aileron, a.elevator, a.rudder)
        ):
            if g() != min(max(val, lo), hi):
                raise RuntimeError(f"JSBSim start: {ch} actuator at {g()!r}, expected {val!r}")

    def _check_ic_state(self, ic: InitialCondition) -> None:
        """After run_ic: the air-relative velocity is the IC's and the wind the scenario's."""
        get = self.read_property
        wn, we, wd = self.wind
        want = {
            "velocities/u-aero-fps": ic.u / FT_M,
            "velocities/v-aero-fps": ic.v / FT_M,
            "velocities/w-aero-fps": ic.w / FT_M,
            "atmosphere/wind-north-fps": wn / FT_M,
            "atmosphere/wind-east-fps": we / FT_M,
            "atmosphere/wind-down-fps": 0.0,
        }
        for name, value in want.items():
            if abs(get(name) - value) > 1e-6 * max(1.0, abs(value)):
                raise RuntimeError(f"JSBSim start: {name} = {get(name)!r}, expected {value!r}")

    def _write_surface(self, surface: ChannelEffects) -> None:
        for (set_rho, set_bias), (r, b) in zip(self._set_fault, surface):
            set_rho(float(r))
            set_bias(float(b))
        self._surface = surface

    def step(self, applied: Command, disturbance: Disturbance, surface: ChannelEffects = IDENTITY_EFFECTS) -> State:
        """Write the applied command (N, rad), the surface faults (rho, bias per channel, into the
        model's fault properties) and the disturbance (d_v m/s^2, d_w rad/s^2, body), run one
        JSBSim frame, return the state at t + dt: :meth:`advance`, then :attr:`state`."""
        self.advance(applied, disturbance, surface)
        return self.state

    def advance(self, applied: Command, disturbance: Disturbance, surface: ChannelEffects = IDENTITY_EFFECTS) -> None:
        """:meth:`step` without reading the state back: the inputs written, one JSBSim frame run;
        :attr:`state` reads the new state when first asked. The loop advances every UAV's plant,
        then reads the states (flightsim.sim): JSBSim's frames run back to back, with its code and
        data still in the caches (docs/performance.md, sixth pass)."""
        if self._run is None:
            raise RuntimeError("JSBSimPlant.step: the plant is closed")
        if surface is not self._surface and surface != self._surface:
            self._write_surface(surface if self.thrust_map is None else ((1.0, 0.0), *surface[1:]))
            self._surface = surface
        s0, s1, s2, s3 = self._set_cmd
        self._applied = applied
        if self.thrust_map is None:
            s0(applied.thrust * self.thrust_factor)
        else:
            self._throttle_hook(applied.thrust * self.thrust_factor, surface)
        s1(applied.aileron)
        s2(applied.elevator)
        s3(applied.rudder)
        dv, dw = disturbance.dv, disturbance.dw
        if dv is not self._dv:  # written when it changes; the same tuple next step is seen by identity
            if dv != self._dv:
                k = self._force_scale
                sf = self._set_f
                sf[0](k * dv[0])
                sf[1](k * dv[1])
                sf[2](k * dv[2])
            self._dv = dv
        if dw is not self._dw:
            if dw != self._dw:
                J = self._J
                sm = self._set_m
                for i in range(3):
                    sm[i]((J[i][0] * dw[0] + J[i][1] * dw[1] + J[i][2] * dw[2]) / LBFFT_NM)
            self._dw = dw
        if not self._run():
            raise RuntimeError("JSBSim run() reported failure")
        self._k += 1
        self._act_cache = None
        self._state = None  # read by `state` when asked

    def _throttle_hook(self, thrust_cmd_n: float, surface: ChannelEffects) -> None:
        """Propeller aircraft: the thrust command (N) through the thrust map to the throttle, at the
        last state's airspeed and JSBSim's density; a thrust fault at the surface (rho, bias in N)
        acts on the thrust the map gives for the throttle actuator's output, turned back into a
        throttle held by the surface-fault function (rho 0, bias = that throttle)."""
        m = self.thrust_map
        s = self._state
        V = s.V if s is not None else self._node["velocities/vt-fps"].get_double_value() * FT_M
        rho = self._get_rho() * SLUGFT3_KGM3
        r = m.throttle(thrust_cmd_n, V, rho)
        self._throttle_cmd, self._throttle_limit = r.throttle, r.limit
        self._set_cmd[0](r.throttle)
        rho_f, bias_f = surface[0]
        if (rho_f, bias_f) != (1.0, 0.0):
            T_f = rho_f * m.thrust(self._get_act[0](), V, rho) + bias_f
            set_rho, set_bias = self._set_fault[0]
            set_rho(0.0)
            set_bias(m.throttle(T_f, V, rho).throttle)
        elif self._set_fault_thrust_dirty:
            set_rho, set_bias = self._set_fault[0]
            set_rho(1.0)
            set_bias(0.0)
        self._set_fault_thrust_dirty = (rho_f, bias_f) != (1.0, 0.0)

    @property
    def propulsion_row(self) -> tuple[float, ...]:
        """Propeller aircraft: (throttle command, throttle reaching the motor, propeller speed rad/s,
        motor shaft torque N m (its reaction on the airframe is -sense times it, about body x), motor
        current A), the fields :data:`PROPULSION_FIELDS`."""
        thrust, rpm, torque, current = (g() for g in self._get_prop)
        sense = self.airframe.propulsion.sense
        return (
            self._throttle_cmd,
            self._get_surf[0](),
            rpm * (2.0 * math.pi / 60.0),
            -sense * torque * LBFFT_NM,
            current,
        )

    @property
    def state(self) -> State:
        """The state at the last reset or step, read from JSBSim at the first ask after each."""
        s = self._state
        if s is not None:
            return s
        assert self._started, "reset() first"
        # the read, written here (it runs once per UAV-step, and a call costs more than the
        # arithmetic), with LocalFrame.to_ned and wrap_pi written out: the same operations in the
        # same order
        # the getters of _STATE_PROPS, named by what they read (ECEF ft, height ft, ft/s, rad, rad/s)
        ecef_x, ecef_y, ecef_z, h_agl, u_fps, v_fps, w_fps, vt_fps, alpha, beta, phi, theta, psi, p, q, r = (
            self._get_state
        )
        fr = self.frame
        (o0, o1, o2), (r0, r1, r2) = fr.origin, fr.R
        dx, dy, dz = ecef_x() * FT_M - o0, ecef_y() * FT_M - o1, ecef_z() * FT_M - o2
        s = self._state = State(
            self._k * self.dt,
            r0[0] * dx + r0[1] * dy + r0[2] * dz,
            r1[0] * dx + r1[1] * dy + r1[2] * dz,
            r2[0] * dx + r2[1] * dy + r2[2] * dz,
            h_agl() * FT_M,
            u_fps() * FT_M,
            v_fps() * FT_M,
            w_fps() * FT_M,
            vt_fps() * FT_M,
            alpha(),
            beta(),
            phi(),
            theta(),
            (psi() + math.pi) % (2.0 * math.pi) - math.pi,  # wrap_pi
            p(),
            q(),
            r(),
        )
        return s

    @property
    def actuator(self) -> Command:
        """What reached the airframe over the last step: the actuator outputs computed from the last
        applied command, after the surface faults (thrust N, deflections rad)."""
        if self._act_cache is None:
            thrust, aileron, elevator, rudder = self._get_surf  # after the surface faults, CHANNELS order
            # a propeller aircraft's thrust: what JSBSim's propeller produced (N)
            T = thrust() if self.thrust_map is None else self._get_prop[0]() * LBF_N
            self._act_cache = Command(T, aileron(), elevator(), rudder())
        return self._act_cache

    @property
    def saturated(self) -> dict[str, bool]:
        """Per channel: the applied command lies outside the actuator's range (the command limiter
        clips it) or the actuator output (before surface faults) sits at its limit; the definition of
        flightsim.actuators."""
        # written out per channel (the actuator record asks at 50 Hz per UAV): (output, command) each
        (l0, h0), (l1, h1), (l2, h2), (l3, h3) = self._limit_pairs
        out_thrust, out_aileron, out_elevator, out_rudder = self._get_act  # the actuators' outputs, CHANNELS order
        a0, a1, a2, a3 = out_thrust(), out_aileron(), out_elevator(), out_rudder()
        c = self._applied
        if c is None:  # before the first step: the outputs only
            c0, c1, c2, c3 = a0, a1, a2, a3
        else:
            c0, c1, c2, c3 = c.thrust, c.aileron, c.elevator, c.rudder
        k0, k1, k2, k3 = CHANNELS
        if self.thrust_map is not None:  # the throttle at a limit, or the inversion beyond them
            c0 = self._throttle_cmd
            if self._throttle_limit:
                c0 = h0 + 1.0
        return {
            k0: a0 >= h0 or a0 <= l0 or c0 > h0 or c0 < l0,
            k1: a1 >= h1 or a1 <= l1 or c1 > h1 or c1 < l1,
            k2: a2 >= h2 or a2 <= l2 or c2 > h2 or c2 < l2,
            k3: a3 >= h3 or a3 <= l3 or c3 > h3 or c3 < l3,
        }

    def close(self) -> None:
        """Release the FGFDMExec and every cached property node (idempotent); the last state stays
        readable."""
        if self._started and self._state is None and self._fdm is not None:
            _ = self.state  # read while the property nodes are there
        self._started = self._state is not None
        self._run: Callable[[], bool] | None = None
        self._node: dict[str, jsbsim.FGPropertyNode] = {}
        self._set_cmd = self._get_act = self._get_surf = self._set_f = self._set_m = self._get_state = ()
        self._set_fault = ()
        self._fdm = None
        self._fresh = False
