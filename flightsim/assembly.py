"""The assembly of a run: from a validated scenario to the objects the loop steps (per UAV a plant, a
controller, its faults and disturbance; the network, the reference, the bounds, the scheduled events,
the log's decimation and epoch). Degrees in the scenario become radians here; everything built is SI,
NED / body FRD."""

from __future__ import annotations

import dataclasses
import json
import math
import platform
from collections.abc import Callable, Collection
from typing import Any

from flightsim import controllers
from flightsim._version import __version__
from flightsim.airframe import Airframe, aircraft_folder, aircraft_root, load_airframe
from flightsim.atmosphere import isa_density
from flightsim.control import BoundsSchedule, Controller, ControllerContext
from flightsim.disturbances import DISTURBANCE_KINDS, DisturbanceModel, NoDisturbance, WindowedDisturbance
from flightsim.errors import ScenarioError
from flightsim.events import entry_lines, scheduled_events
from flightsim.expressions import parse_expression_with_derivative
from flightsim.faults import ActuatorFaults, ChannelFault, FaultModel, NoFault
from flightsim.log.clock import epoch_ns
from flightsim.log.contract import UAV_TOPICS, uav_topic
from flightsim.network import LINK_EFFECTS, LinkNetwork, LinkSpec, Network
from flightsim.plants import PlantKind, make_plant, plant_kind
from flightsim.plants.base import Command, InitialCondition, Plant
from flightsim.reference import ReferenceSignal
from flightsim.scenario import LoadedScenario, Scenario, build_reference
from flightsim.trim import TrimError, TrimPoint, trim
from flightsim.uncertainty import apply as apply_uncertainty
from flightsim.uncertainty import draw as draw_uncertainty
from flightsim.uncertainty import thrust_factor

__all__ = [
    "Assembly",
    "bounds_of",
    "build_disturbance",
    "build_faults",
    "build_network",
    "build_reference",
    "decimation_of",
    "initial_condition",
]


def bounds_of(sc: Scenario) -> BoundsSchedule:
    """The scenario's state bounds over time in SI (rad, rad/s), with exact time derivatives."""
    c = sc.constraints
    deg = math.pi / 180.0
    raw = {
        "V_min": (c.speed_mps.min, 1.0),
        "V_max": (c.speed_mps.max, 1.0),
        "phi_max": (c.attitude_deg.phi, deg),
        "theta_max": (c.attitude_deg.theta, deg),
        "psi_max": (c.attitude_deg.psi, deg),
        "p_max": (c.rates_degps.p, deg),
        "q_max": (c.rates_degps.q, deg),
        "r_max": (c.rates_degps.r, deg),
    }
    pairs = {}
    for key, (val, k) in raw.items():
        f, df = parse_expression_with_derivative(val)
        pairs[key] = ((lambda t, f=f, k=k: k * f(t)), (lambda t, df=df, k=k: k * df(t)))
    return BoundsSchedule(pairs, constant=all(not isinstance(v, str) for v, _ in raw.values()))


def initial_condition(sc: Scenario, i: int, af: Airframe) -> tuple[InitialCondition, TrimPoint]:
    """Initial condition of UAV i (0-based) from the scenario, trimmed when asked."""
    ini = sc.uavs[i].initial
    r = math.radians
    phi, theta, psi = r(ini.attitude_deg.phi), r(ini.attitude_deg.theta), r(ini.attitude_deg.psi)
    rho = isa_density(sc.origin.altitude_m + ini.position_m.height)
    try:  # a pitch no thrust inside the limits can hold starts at the thrust limit (docs/scenarios.md)
        tp = trim(af, ini.speed_mps, rho, theta=theta, clamp_thrust=True)
    except TrimError as e:
        who = f"uavs[{i}]" + (f" ({sc.uavs[i].name})" if sc.uavs[i].name else "")
        cause = str(e).split(": ", 1)[-1]
        raise TrimError(
            f"{who}: cannot start at speed {ini.speed_mps:g} m/s, pitch {ini.attitude_deg.theta:g} deg on airframe "
            f"{af.name}: {cause}"
        ) from None
    if ini.trim:
        act = Command(tp.thrust, 0.0, tp.elevator, 0.0)
        u, w = tp.u, tp.w
    else:
        act = Command(0.0, 0.0, 0.0, 0.0)
        u, w = ini.speed_mps, 0.0
    ic = InitialCondition(
        north=ini.position_m.north,
        east=ini.position_m.east,
        down=-ini.position_m.height,
        u=u,
        v=0.0,
        w=w,
        phi=phi,
        theta=theta,
        psi=psi,
        p=r(ini.rates_degps.p),
        q=r(ini.rates_degps.q),
        r=r(ini.rates_degps.r),
        actuator=act,
    )
    return ic, tp


def build_faults(sc: Scenario, uav: int, af: Airframe) -> FaultModel:
    """The faults of UAV ``uav`` (1-based) in SI (N, rad), in scenario order."""
    fs = []
    for f in sc.faults:
        if f.uav != uav:
            continue
        surf = f.channel != "thrust"
        conv = math.radians if surf else float
        bias = f.bias_deg if surf else f.bias_N
        value = f.value_deg if surf else f.value_N
        fs.append(
            ChannelFault(
                channel=f.channel,
                kind=f.kind,
                start_s=f.start_s,
                end_s=math.inf if f.end_s is None else f.end_s,
                rho=f.rho,
                bias=conv(bias) if bias is not None else 0.0,
                value=conv(value) if value is not None else 0.0,
                sign=1 if f.sign is None else f.sign,
                ramp_s=f.ramp_s,
                at=f.at,
            )
        )
    if not fs:
        return NoFault()
    return ActuatorFaults(fs, {ch: (a.lo, a.hi) for ch, a in af.actuators.items()})


def build_network(
    sc: Scenario, neighbours: dict[int, list[int]], receivers: Collection[int] | None = None
) -> LinkNetwork:
    """The scenario's network: ideal links except those ``network.links`` sets. ``receivers``: only
    the links into these UAVs (ids from 1; a worker's share of a run over several processes,
    flightsim.multicore): each link has its own queue and loss stream, so those links carry the same
    messages as in the whole network."""
    links: dict[tuple[int, int], LinkSpec] = {}
    for lk in sc.network.links:
        i, j = lk.between
        spec = LinkSpec(
            lk.delay_ticks,
            lk.loss_probability,
            tuple((w.start_s, math.inf if w.end_s is None else w.end_s) for w in lk.down),
            tuple((LINK_EFFECTS.get(e.kind), e.kind_params()) for e in lk.effects),
        )
        for d in [(i, j)] if lk.one_way else [(i, j), (j, i)]:
            links[d] = spec
    if receivers is not None:
        neighbours = {i: js for i, js in neighbours.items() if i in receivers}
        links = {d: spec for d, spec in links.items() if d[1] in receivers}
    return LinkNetwork(neighbours, links, seed=sc.seed, dt=sc.dt_s)


def build_disturbance(sc: Scenario, uav: int) -> DisturbanceModel:
    """The disturbances of UAV ``uav`` (1-based): per window ``(start_s, end_s]`` its kind's term
    (flightsim.disturbances.DISTURBANCE_KINDS: dv in m/s^2, dw in rad/s^2, body frame), summed where
    windows overlap."""
    terms = []
    for d in sc.disturbances:
        if d.uav != uav:
            continue
        f = DISTURBANCE_KINDS.get(d.kind).term(d, d.kind_params())
        terms.append((d.start_s, math.inf if d.end_s is None else d.end_s, f))
    return WindowedDisturbance(terms) if terms else NoDisturbance()


#: ``instrument(role, uav, obj) -> obj`` (:class:`Assembly`).
Instrument = Callable[[str, int, Any], Any]


def _as_built(role: str, uav: int, obj: Any) -> Any:
    return obj


def decimation_of(sc: Scenario, ids: list[int]) -> dict[str, int]:
    """Per UAV topic (``/uav{i}/<name>``) the scenario's ``log.decimation``: a record every that many
    ticks (the topic's own entry, else its ``/uav{i}/<name>`` pattern's, else 1)."""
    dec = sc.log.decimation
    out: dict[str, int] = {}
    for i in ids:
        for name in UAV_TOPICS:
            topic = uav_topic(i, name)
            out[topic] = dec.get(topic, dec.get(f"/uav{{i}}/{name}", 1))
    return out


def _refuse_uncertainty_on_interfaced(loaded: LoadedScenario, uav: int, aircraft: str, af: Airframe) -> None:
    """Raise ScenarioError when UAV ``uav``'s plant uncertainty cannot reach its JSBSim model: an
    aircraft flown through its ``interface.yaml`` is JSBSim's own XML, which flightsim does not
    generate, so its mass, inertia, coefficients and thrust cannot be scaled."""
    from flightsim.aircraft_interface import INTERFACE_FILE, interface_of

    if interface_of(af.path) is None:
        return
    own = loaded.model.uavs[uav - 1].uncertainty
    field = f"uavs[{uav - 1}].uncertainty" if own else "uncertainty"
    raise ScenarioError(
        f"{loaded.path or '<scenario>'}: {field}: aircraft {aircraft!r} is flown by its own JSBSim model through "
        f"{af.path.parent / INTERFACE_FILE}, which flightsim does not generate, so plant uncertainty cannot be "
        "applied to it on the JSBSim plant; expected no uncertainty for this aircraft on --plant jsbsim "
        "(the analytic plant applies it to the identified airframe.yaml)"
    )


def _split_failures(sc: Scenario, uav: int, plant: str, kind: PlantKind, af: Airframe) -> dict:
    """``{"split_failures": ...}`` for the plant of ``uav`` when the scenario sticks one of its split
    surfaces (scenario ``split_surface_faults``), else {} (every other plant is built as before).
    Refused, naming the field, on the analytic plant and on an aircraft without split surfaces."""
    ks = [k for k, f in enumerate(sc.split_surface_faults) if f.uav == uav]
    if not ks:
        return {}
    where = f"split_surface_faults[{ks[0]}]"
    if not kind.split_surfaces:
        raise ScenarioError(
            f"{where}: uav {uav}: a stuck split surface needs the JSBSim plant of an aircraft with split surfaces "
            f"(the {plant} plant flies the nominal's single aileron)"
        )
    from flightsim.aircraft_interface import interface_of
    from flightsim.plants.jsbsim_external import SplitFailure

    iface = interface_of(af.path)
    names = tuple(iface.split) if iface is not None else ()
    for k in ks:
        f = sc.split_surface_faults[k]
        if f.surface not in names:
            raise ScenarioError(
                f"split_surface_faults[{k}].surface: aircraft {af.name!r} has no split surface {f.surface!r} "
                f"(it has: {', '.join(names) or 'none'}; split surfaces are named in interface.yaml split_surfaces)"
            )
    fs = [sc.split_surface_faults[k] for k in ks]
    return {"split_failures": tuple(SplitFailure(f.surface, f.start_s, f.known_after_s, f.allocate) for f in fs)}


class Assembly:
    """The objects of one run of a scenario, built and reset-ready: per UAV (``ids``, from 1) a plant,
    a controller, a fault model, a disturbance model and an initial condition; the network, the
    reference, the bounds schedule, the scheduled ``/events`` entries, the per-topic decimation and
    the log epoch. ``plant``, ``controller`` and ``aircraft`` override the scenario's choices (CLI
    ``--plant``/``--controller``/``--aircraft``); ``network`` replaces the scenario's network and
    ``reference`` its reference.
    ``instrument(role, uav, obj) -> obj``, when given, is handed each object as it is built (role
    ``"plant"``, ``"controller"`` or ``"faults"`` with the UAV's id; ``"network"`` with uav 0) and
    what it returns is used instead: the way benchmarks time and tests wrap or replace the parts of a
    run. ``uavs``: build the plant, controller, faults and disturbance of these UAVs only (ids from 1;
    ``plants`` and the other lists then hold theirs, in id order; a share of a run over several
    processes, flightsim.multicore); everything else (initial conditions, metadata) is of every UAV.
    The plants are closed if building any part fails."""

    def __init__(
        self,
        loaded: LoadedScenario,
        plant: str | None = None,
        controller: str | None = None,
        network: Network | None = None,
        aircraft: str | None = None,
        instrument: Instrument | None = None,
        reference: ReferenceSignal | None = None,
        uavs: Collection[int] | None = None,
    ) -> None:
        wrap: Instrument = instrument or _as_built
        sc = loaded.model
        self.loaded = loaded
        self.sc = sc
        self.plant_kind = plant or sc.plant
        kind = plant_kind(self.plant_kind)  # what the plant can fly (flightsim.plants.PLANT_KINDS)
        self.controller_name = controller or sc.controller.name
        self.n = len(sc.uavs)
        self.dt = sc.dt_s
        self.ticks = int(round(sc.duration_s / sc.dt_s))
        # the controllers' nominal model and the plant's aircraft (``aircraft`` overrides the
        # scenario's); an analytic plant needs an airframe.yaml and flies the nominal without one
        self.nominal_aircraft = sc.controller.nominal_aircraft or sc.aircraft
        self.airframe = load_airframe(self.nominal_aircraft)
        self.plant_aircraft = aircraft or sc.aircraft
        self.plant_note = ""
        #: The failed physical checks of an aircraft flown with --allow-unphysical (flightsim.physical_checks);
        #: recorded in the run metadata only when set, so other logs do not change.
        self.unphysical = ""
        if kind.needs_airframe_yaml and aircraft_folder(self.plant_aircraft, aircraft_root()) is None:
            self.plant_note = (
                f"the {self.plant_kind} plant needs an airframe.yaml; {self.plant_aircraft!r} has none, "
                f"so it flies the nominal aircraft {self.nominal_aircraft!r}"
            )
            self.plant_aircraft = self.nominal_aircraft
        self.plant_airframe = load_airframe(self.plant_aircraft)
        self.schedule = bounds_of(sc)
        self.bounds = self.schedule.at(0.0)[0]
        self.reference: ReferenceSignal = reference or build_reference(sc)
        A = sc.graph.adjacency
        self.ids = list(range(1, self.n + 1))
        nbrs = {i: [j for j in self.ids if A[i - 1][j - 1] > 0] for i in self.ids}
        self.neighbours = nbrs
        self.network: Network = wrap("network", 0, network or build_network(sc, nbrs))
        cls = controllers.get(self.controller_name)
        gains = cls.GainsModel.model_validate(sc.controller.gains.get(self.controller_name, {}))
        self.law_info = gains.law_info()  # (law, additions) or None: recorded in the run metadata
        self.plants: list[Plant] = []
        self.controllers: list[Controller] = []
        self.faults: list[FaultModel] = []
        self.disturbances: list[DisturbanceModel] = []
        self.ics: list[InitialCondition] = []
        self.uncertainty: dict[int, dict[str, float]] = {}  # per UAV the drawn plant factors
        self.start_notes: list[str] = []  # UAVs whose start is held at a thrust limit (not an equilibrium)
        try:
            for i in self.ids:
                # the plant (with this UAV's drawn uncertainty) starts trimmed on its own airframe;
                # the controllers get the nominal's trim point (speed, angle of attack) with the
                # deflections and thrust the trimmed plant's actuators hold at t = 0 (what an autopilot reads
                # from its servos when it engages): a bumpless start is bumpless on any plant
                factors = draw_uncertainty(sc, i)
                if factors and kind.interfaced_models:
                    _refuse_uncertainty_on_interfaced(loaded, i, self.plant_aircraft, self.plant_airframe)
                self.uncertainty[i] = factors
                plant_af = apply_uncertainty(self.plant_airframe, factors)
                ic, ic_tp = initial_condition(sc, i - 1, plant_af)
                _, tp = initial_condition(sc, i - 1, self.airframe)
                if sc.uavs[i - 1].initial.trim:
                    tp = dataclasses.replace(tp, elevator=ic.actuator.elevator, thrust=ic.actuator.thrust)
                if ic_tp.axial_accel_mps2 and sc.uavs[i - 1].initial.trim:
                    self.start_notes.append(
                        f"uav{i} starts out of equilibrium at its thrust limit {ic_tp.thrust:g} N: pitch "
                        f"{sc.uavs[i - 1].initial.attitude_deg.theta:g} deg at {ic_tp.V:g} m/s needs "
                        f"{ic_tp.thrust - ic_tp.axial_accel_mps2 * plant_af.mass_kg:.3g} N in equilibrium "
                        f"(axial acceleration {ic_tp.axial_accel_mps2:+.3g} m/s^2 at t = 0)"
                    )
                self.ics.append(ic)
                if uavs is not None and i not in uavs:
                    continue
                split = _split_failures(sc, i, self.plant_kind, kind, plant_af)
                plant = make_plant(
                    self.plant_kind,
                    **split,
                    airframe=plant_af,
                    thrust_factor=thrust_factor(factors),
                    dt=self.dt,
                    origin_altitude_m=sc.origin.altitude_m,
                    origin_latitude_deg=sc.origin.latitude_deg,
                    origin_longitude_deg=sc.origin.longitude_deg,
                    wind_ned_mps=tuple(sc.environment.wind_ned_mps),
                    turbulence=sc.environment.turbulence,
                    seed=sc.seed * 1000 + i,
                )
                self.plants.append(wrap("plant", i, plant))
                ctx = ControllerContext(
                    index=i,
                    dt=self.dt,
                    airframe=self.airframe,
                    bounds=self.bounds,
                    schedule=None if self.schedule.constant else self.schedule,
                    neighbours={j: A[i - 1][j - 1] for j in nbrs[i]},
                    leader_weight=sc.graph.leader[i - 1],
                    trim=tp,
                    rho_nominal=isa_density(sc.origin.altitude_m + sc.uavs[i - 1].initial.position_m.height),
                )
                self.controllers.append(wrap("controller", i, cls(ctx, gains)))
                self.faults.append(wrap("faults", i, build_faults(sc, i, self.airframe)))
                self.disturbances.append(build_disturbance(sc, i))
        except BaseException:
            for p in self.plants:
                p.close()
            raise
        self.decimation = decimation_of(sc, self.ids)  # topic -> every how many ticks it is written
        self.t0_ns = epoch_ns(sc.log.start_time_utc)
        self.scenario_file = str(loaded.path) if loaded.path else ""
        self.events = scheduled_events(sc, self.dt, entry_lines(loaded.text))

    def run_metadata(self) -> dict[str, str]:
        """The log's ``run`` metadata record (flightsim.log.contract): where the run came from."""
        import numpy

        try:
            import jsbsim

            jv = jsbsim.__version__
        except ImportError:  # pragma: no cover
            jv = "not installed"
        lp = self.loaded
        law = {}
        if self.law_info is not None:  # which law flew: "printed" or "extended", and its additions
            law = {"law": self.law_info[0], "additions": ",".join(self.law_info[1])}
        return {
            "scenario_path": str(lp.path) if lp.path else "",
            "scenario_sha256": lp.sha256,
            "scenario_name": lp.name,
            "plant": self.plant_kind,
            "controller": self.controller_name,
            **law,
            "seed": str(self.sc.seed),
            "dt_s": repr(self.dt),
            "duration_s": repr(self.sc.duration_s),
            "uavs": str(self.n),
            "aircraft": self.plant_aircraft,
            "nominal_aircraft": self.nominal_aircraft,
            "plant_note": self.plant_note,
            **({"allow_unphysical": self.unphysical} if self.unphysical else {}),
            "uncertainty": json.dumps({f"uav{i}": f for i, f in self.uncertainty.items() if f}, sort_keys=True),
            # only when a UAV starts at its thrust limit (docs/scenarios.md), so other logs keep their bytes
            **({"start_note": "; ".join(self.start_notes)} if self.start_notes else {}),
            "flightsim_version": __version__,
            "jsbsim_version": jv,
            "numpy_version": numpy.__version__,
            "python_version": platform.python_version(),
        }
