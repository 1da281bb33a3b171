"""The simulation loop, written once: N UAVs in lockstep at dt.

One tick k (t = k dt), for every UAV i:
    state_i -> network inbox (neighbours' last messages) -> controller_i.update -> command_i
    -> broadcast (delivered after the link's delay) -> faults_i.effects -> applied_i (command faults)
    -> plant_i.step(applied_i, d_i(t), surface faults)
(grouped across UAVs where that changes nothing: every law, then each UAV's broadcast, faults and
records, then every plant; docs/architecture.md shows the order), and the log sink receives state,
reference, command, applied, actuator, margins, controller internals, fault maps, message ages and
events. The run ends with an :class:`EndReason`, printed by the CLI and logged as metadata and as
the last ``/events`` entry.
"""

from __future__ import annotations

import dataclasses
import json
import math
import platform
import signal
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum

import controllers
from flightsim import __version__
from flightsim.airframe import Airframe, aircraft_root, load_airframe
from flightsim.atmosphere import isa_density
from flightsim.control import Bounds, BoundsSchedule, Controller, ControllerContext
from flightsim.disturbances import DisturbanceModel, NoDisturbance, WindowedDisturbance
from flightsim.errors import ConstraintViolation
from flightsim.events import ERROR, INFO, entry_lines, log_entry, scheduled_events
from flightsim.events import TOPIC as EVENTS_TOPIC
from flightsim.expressions import parse_expression_with_derivative, parse_expressions
from flightsim.faults import NO_FAULT_EFFECTS, ActuatorFaults, ChannelFault, FaultModel, NoFault
from flightsim.log.contract import uav_topic
from flightsim.log.mcap_sink import epoch_ns
from flightsim.log.sink import LogSink, row_writer
from flightsim.network import LinkNetwork, LinkSpec, Network
from flightsim.plants import make_plant
from flightsim.plants.base import (
    COMMAND_RECORD_FIELDS,
    STATE_FIELDS,
    ChannelEffects,
    Command,
    InitialCondition,
    Plant,
    State,
)
from flightsim.plants.thrust import PROPULSION_FIELDS
from flightsim.reference import REFERENCE_RECORD_FIELDS, PiecewiseReference
from flightsim.scenario import LoadedScenario, Scenario
from flightsim.trim import TrimPoint, trim
from flightsim.uncertainty import apply as apply_uncertainty
from flightsim.uncertainty import draw as draw_uncertainty
from flightsim.uncertainty import thrust_factor

#: The per-UAV topics the loop writes (``/uav{i}/<name>``, flightsim.log.contract).
UAV_TOPICS = ("state", "reference", "command", "applied", "actuator", "margins", "controller", "fault", "network")

#: The loop evaluates the reference this many ticks at a time (PiecewiseReference.block).
REFERENCE_BLOCK_TICKS = 256

#: A state beyond these is "diverged" (the models are meaningless there).
DIVERGED_SPEED_MPS = 340.0
DIVERGED_RATE_RADPS = 50.0


class EndReason(StrEnum):
    """Why a run ended."""

    FINISHED = "finished"
    NON_FINITE = "non_finite"
    DIVERGED = "diverged"
    GROUND_HIT = "ground_hit"
    CONSTRAINT_BREACHED = "constraint_breached"
    INTERRUPTED = "interrupted"
    ERROR = "error"


@dataclass
class RunResult:
    """Outcome of a run: reason, sim time reached (s), ticks done, a one-line message, and the
    smallest normalised constraint margin of each UAV (1 = centre, <= 0 = breached)."""

    reason: EndReason
    t_end: float
    ticks: int
    message: str
    min_margin: dict[int, float] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.reason is EndReason.FINISHED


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


#: The fields of the margins record (``/uav{i}/margins``): t, then the keys of :func:`margins`.
MARGIN_RECORD_FIELDS: tuple[str, ...] = ("t", "V_min", "V_max", "phi", "theta", "psi", "p", "q", "r", "min")


def margins_row(t: float, s: State, b: Bounds) -> tuple[float, ...]:
    """``t``, the distance of each constrained state to its bound (SI) and the smallest normalised
    one, in MARGIN_RECORD_FIELDS order (the log's row of the margins record)."""
    m0, m1 = s.V - b.V_min, b.V_max - s.V
    m2, m3, m4 = b.phi_max - abs(s.phi), b.theta_max - abs(s.theta), b.psi_max - abs(s.psi)
    m5, m6, m7 = b.p_max - abs(s.p), b.q_max - abs(s.q), b.r_max - abs(s.r)
    half_v = 0.5 * (b.V_max - b.V_min)
    low = min(
        (m0 / half_v, m1 / half_v, m2 / b.phi_max, m3 / b.theta_max, m4 / b.psi_max)
        + (m5 / b.p_max, m6 / b.q_max, m7 / b.r_max)
    )
    return (t, m0, m1, m2, m3, m4, m5, m6, m7, low)


def margins(s: State, b: Bounds) -> dict[str, float]:
    """Distance of each constrained state to its bound (SI) and the smallest normalised one, by name."""
    return dict(zip(MARGIN_RECORD_FIELDS[1:], margins_row(0.0, s, b)[1:], strict=True))


def min_margin_of(s: State, b: Bounds) -> float:
    """``margins(s, b)["min"]`` without the dict (the loop's slow path, for a state margin_check
    does not take)."""
    return margins_row(0.0, s, b)[-1]


def margin_check(b: Bounds) -> Callable[[State], float | None]:
    """The loop's per-UAV-step check for bounds ``b``: ``check(s)`` is ``min_margin_of(s, b)`` when
    :func:`_check_state` finds nothing wrong with ``s``, and None when it does (or when V or h, which
    its finiteness sum leaves out, is not finite): then the loop asks those two. The bounds are read
    once, and the minimum is taken by comparisons in min()'s order (an item replaces the minimum only
    when it is smaller), so the float is min_margin_of's bit for bit."""
    V_min, V_max, phi_max, theta_max = b.V_min, b.V_max, b.phi_max, b.theta_max
    psi_max, p_max, q_max, r_max = b.psi_max, b.p_max, b.q_max, b.r_max
    half_v = 0.5 * (V_max - V_min)
    isfinite = math.isfinite
    vmax_div, rmax_div = DIVERGED_SPEED_MPS, DIVERGED_RATE_RADPS

    def check(s: State) -> float | None:
        V, phi, theta, psi, p, q, r = s.V, s.phi, s.theta, s.psi, s.p, s.q, s.r
        if not (
            isfinite(s.north + s.east + s.down + s.u + s.v + s.w + phi + theta + psi + p + q + r)
            and V <= vmax_div
            and abs(p) <= rmax_div
            and abs(q) <= rmax_div
            and abs(r) <= rmax_div
            and s.h > 0.0
        ):
            return None
        m = (V - V_min) / half_v
        x = (V_max - V) / half_v
        if x < m:
            m = x
        x = (phi_max - abs(phi)) / phi_max
        if x < m:
            m = x
        x = (theta_max - abs(theta)) / theta_max
        if x < m:
            m = x
        x = (psi_max - abs(psi)) / psi_max
        if x < m:
            m = x
        x = (p_max - abs(p)) / p_max
        if x < m:
            m = x
        x = (q_max - abs(q)) / q_max
        if x < m:
            m = x
        x = (r_max - abs(r)) / r_max
        if x < m:
            m = x
        return m

    return check


def initial_condition(sc: Scenario, i: int, af: Airframe) -> tuple[InitialCondition, TrimPoint]:
    """Initial condition of UAV i (0-based) from the scenario, trimmed when asked."""
    ini = sc.uavs[i].initial
    r = math.radians
    phi, theta, psi = r(ini.attitude_deg.phi), r(ini.attitude_deg.theta), r(ini.attitude_deg.psi)
    rho = isa_density(sc.origin.altitude_m + ini.position_m.height)
    tp = trim(af, ini.speed_mps, rho, theta=theta)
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


def build_reference(sc: Scenario) -> PiecewiseReference:
    ref = sc.reference
    r = math.radians
    vals = [(s.speed_mps, r(s.attitude_deg.phi), r(s.attitude_deg.theta), r(s.attitude_deg.psi)) for s in ref.segments]
    v0 = list(vals[0])
    if ref.initial.speed_mps is not None:
        v0[0] = ref.initial.speed_mps
    if ref.initial.attitude_deg is not None:
        a = ref.initial.attitude_deg
        v0[1:] = [r(a.phi), r(a.theta), r(a.psi)]
    pf = ref.prefilter
    wn = (pf.speed_natural_frequency_radps,) + (pf.attitude_natural_frequency_radps,) * 3
    ar = None if pf.attitude_max_rate_degps is None else math.radians(pf.attitude_max_rate_degps)
    rates = (pf.speed_max_rate_mps2, ar, ar, ar)
    return PiecewiseReference([s.start_s for s in ref.segments], vals, tuple(v0), wn, rates)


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


def build_network(sc: Scenario, neighbours: dict[int, list[int]]) -> LinkNetwork:
    """The scenario's network: ideal links except those ``network.links`` sets."""
    links: dict[tuple[int, int], LinkSpec] = {}
    for lk in sc.network.links:
        i, j = lk.between
        spec = LinkSpec(
            lk.delay_ticks,
            lk.loss_probability,
            tuple((w.start_s, math.inf if w.end_s is None else w.end_s) for w in lk.down),
        )
        for d in [(i, j)] if lk.one_way else [(i, j), (j, i)]:
            links[d] = spec
    return LinkNetwork(neighbours, links, seed=sc.seed, dt=sc.dt_s)


def build_disturbance(sc: Scenario, uav: int) -> DisturbanceModel:
    terms = []
    for d in sc.disturbances:
        if d.uav != uav:
            continue
        f = parse_expressions([*d.dv_mps2, *d.dw_radps2], restricted=True)  # (dv, dw) in one call
        terms.append((d.start_s, math.inf if d.end_s is None else d.end_s, f))
    return WindowedDisturbance(terms) if terms else NoDisturbance()


class Simulation:
    """One run of a scenario: plants, controllers, network, faults, disturbances and a log sink.

    ``plant`` and ``controller`` override the scenario's choices (CLI ``--plant``/``--controller``).
    """

    def __init__(
        self,
        loaded: LoadedScenario,
        sink: LogSink,
        plant: str | None = None,
        controller: str | None = None,
        network: Network | None = None,
        aircraft: str | None = None,
    ) -> None:
        sc = loaded.model
        self.loaded = loaded
        self.sc = sc
        self.sink = sink
        self.plant_kind = plant or sc.plant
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
        if self.plant_kind == "analytic" and not (aircraft_root() / self.plant_aircraft / "airframe.yaml").is_file():
            self.plant_note = (
                f"the analytic plant needs an airframe.yaml; {self.plant_aircraft!r} has none, "
                f"so it flies the nominal aircraft {self.nominal_aircraft!r}"
            )
            self.plant_aircraft = self.nominal_aircraft
        self.plant_airframe = load_airframe(self.plant_aircraft)
        self.schedule = bounds_of(sc)
        self.bounds = self.schedule.at(0.0)[0]
        self.reference = build_reference(sc)
        A = sc.graph.adjacency
        self.ids = list(range(1, self.n + 1))
        nbrs = {i: [j for j in self.ids if A[i - 1][j - 1] > 0] for i in self.ids}
        self.neighbours = nbrs
        self.network: Network = network or build_network(sc, nbrs)
        cls = controllers.get(self.controller_name)
        gains = cls.GainsModel.model_validate(sc.controller.gains.get(self.controller_name, {}))
        self.law_info = gains.law_info()  # (law, additions) or None: recorded in the run metadata
        self.plants: list[Plant] = []
        self.controllers: list[Controller] = []
        self.faults: list[FaultModel] = []
        self.disturbances: list[DisturbanceModel] = []
        self.ics: list[InitialCondition] = []
        self.uncertainty: dict[int, dict[str, float]] = {}  # per UAV the drawn plant factors
        try:
            for i in self.ids:
                # the plant (with this UAV's drawn uncertainty) starts trimmed on its own airframe;
                # the controllers get the nominal's trim point (speed, angle of attack) with the
                # deflections and thrust the trimmed plant's actuators hold at t = 0 (what an autopilot reads
                # from its servos when it engages): a bumpless start is bumpless on any plant
                factors = draw_uncertainty(sc, i)
                self.uncertainty[i] = factors
                plant_af = apply_uncertainty(self.plant_airframe, factors)
                ic, _ = initial_condition(sc, i - 1, plant_af)
                _, tp = initial_condition(sc, i - 1, self.airframe)
                if sc.uavs[i - 1].initial.trim:
                    tp = dataclasses.replace(tp, elevator=ic.actuator.elevator, thrust=ic.actuator.thrust)
                self.ics.append(ic)
                plant = make_plant(
                    self.plant_kind,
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
                self.plants.append(plant)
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
                self.controllers.append(cls(ctx, gains))
                self.faults.append(build_faults(sc, i, self.airframe))
                self.disturbances.append(build_disturbance(sc, i))
        except BaseException:
            for p in self.plants:
                p.close()
            raise
        dec = sc.log.decimation
        self._decimation: dict[str, int] = {}
        for i in self.ids:
            for name in UAV_TOPICS:
                topic = uav_topic(i, name)
                self._decimation[topic] = dec.get(topic, dec.get(f"/uav{{i}}/{name}", 1))
        self.t0_ns = epoch_ns(sc.log.start_time_utc)
        self.scenario_file = str(loaded.path) if loaded.path else ""
        self.events = scheduled_events(sc, self.dt, entry_lines(loaded.text))

    def run_metadata(self) -> dict[str, str]:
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
            "uncertainty": json.dumps({f"uav{i}": f for i, f in self.uncertainty.items() if f}, sort_keys=True),
            "flightsim_version": __version__,
            "jsbsim_version": jv,
            "numpy_version": numpy.__version__,
            "python_version": platform.python_version(),
        }

    def run(self, progress: Callable[[int], None] | None = None) -> RunResult:
        """Run to the end (or to the first stop). The sink is closed in every case, so a run cut
        short by an error or Ctrl-C still leaves a readable log; the error is then re-raised
        (KeyboardInterrupt is turned into EndReason.INTERRUPTED)."""
        sink, dt, sched = self.sink, self.dt, self.schedule
        ids, plants, ctrls, net = self.ids, self.plants, self.controllers, self.network
        faults, dists, nbrs = self.faults, self.disturbances, self.neighbours
        events, n_ev, ev_next = self.events, len(self.events), 0
        t0_ns, src = self.t0_ns, self.scenario_file
        fault_cache: list[tuple[object, dict]] = [(None, {})] * len(ids)
        stop_on_breach = self.sc.constraints.on_breach == "stop"
        dec = self._decimation
        min_margin = dict.fromkeys(ids, math.inf)
        reason, msg, k, t = EndReason.FINISHED, "", 0, 0.0
        error: BaseException | None = None
        sink.metadata("run", self.run_metadata())
        if self.loaded.text:
            sink.attach("scenario.yaml", self.loaded.text.encode(), "application/yaml")
        topics = {i: {n: uav_topic(i, n) for n in UAV_TOPICS} for i in ids}
        # per UAV: each topic's name, decimation factor and the sink's row writer for it, looked up once
        # (the loop reads them per tick; flightsim.log.sink.row_writer)
        (st_tp, mg_tp, nw_tp, ft_tp, rf_tp, cm_tp, ap_tp, ct_tp, ac_tp) = (
            [(topics[i][n], dec[topics[i][n]], row_writer(sink, topics[i][n])) for i in ids]
            for n in (
                "state",
                "margins",
                "network",
                "fault",
                "reference",
                "command",
                "applied",
                "controller",
                "actuator",
            )  # fmt: skip
        )
        n_uav = len(ids)
        # plants whose class has advance (see "plants" in the tick; a wrapper that forwards attributes
        # to a plant is stepped with its own step)
        phased = all(callable(getattr(type(p), "advance", None)) for p in plants)
        advances = [p.advance for p in plants] if phased else []
        no_fault = [type(f) is NoFault for f in faults]  # NoFault ignores the actuator position: not read
        has_nbrs = [bool(nbrs[i]) for i in ids]
        # a controller may give its internals as a row of floats: telemetry_row(t) -> (fields, values)
        tel_rows = [getattr(c, "telemetry_row", None) for c in ctrls]
        # the actuator record's fields per UAV, from the plant's first saturated map (its channels)
        act_fields: list[tuple[str, ...] | None] = [None] * len(ids)
        prop_rows = [getattr(p, "thrust_map", None) is not None for p in plants]
        const_bounds = self.schedule.constant
        reference = self.reference
        ref_block = getattr(reference, "block", None) or (
            lambda k0, n, dt: [reference(j * dt) for j in range(k0, k0 + n)]
        )
        refs: list = []
        ref_start = ref_end = 0
        b = sched.at(0.0)[0]
        check = margin_check(b)
        # Ctrl-C (SIGINT) sets a flag that the loop checks at the start of each tick, so that no
        # KeyboardInterrupt can cut a log record in half; a second Ctrl-C interrupts at once.
        interrupted = [False]
        old_handler = None
        if threading.current_thread() is threading.main_thread() and (
            signal.getsignal(signal.SIGINT) is signal.default_int_handler
        ):  # only where Ctrl-C would raise KeyboardInterrupt (not where a caller ignores or handles it)

            def on_sigint(signum: int, frame: object) -> None:
                if interrupted[0]:
                    raise KeyboardInterrupt
                interrupted[0] = True

            old_handler = signal.signal(signal.SIGINT, on_sigint)
        try:
            # the plants' and controllers' reset inside: Ctrl-C or an error there still ends the log
            states = [p.reset(ic) for p, ic in zip(plants, self.ics)]
            ref0 = self.reference(0.0)
            for c, s in zip(ctrls, states):
                c.reset(s, ref0)
            for k in range(self.ticks + 1):
                if interrupted[0]:
                    raise KeyboardInterrupt
                t = k * dt
                if k >= ref_end:  # the next block of references (the same floats as reference(t))
                    refs = ref_block(k, min(REFERENCE_BLOCK_TICKS, self.ticks + 1 - k), dt)
                    ref_start, ref_end = k, k + len(refs)
                ref = refs[k - ref_start]
                if not const_bounds:
                    b = sched.at(t)[0]
                    check = margin_check(b)
                ref_rec = None
                while ev_next < n_ev and events[ev_next].tick <= k:  # scheduled changes in effect from t
                    e = events[ev_next]
                    sink.write(EVENTS_TOPIC, t, log_entry(t0_ns, t, e.level, e.message, e.name, src, e.line))
                    ev_next += 1
                # -- checks on the state at t -------------------------------------------------
                for idx, i in enumerate(ids):
                    s = states[idx]
                    mg_min = check(s)
                    if mg_min is None:  # something is wrong with s: the plain functions say what
                        why, mg_min = _check_state(s), min_margin_of(s, b)
                    else:
                        why = None
                    if mg_min < min_margin[i]:
                        min_margin[i] = mg_min
                    topic, every, wr = st_tp[idx]
                    if k % every == 0 or why:
                        wr(topic, t, STATE_FIELDS, s.as_row())
                    topic, every, wr = mg_tp[idx]
                    if k % every == 0:
                        wr(topic, t, MARGIN_RECORD_FIELDS, margins_row(t, s, b))
                    if why is not None:
                        reason, msg = why[0], f"uav{i}: {why[1]} at t = {t:.3f} s"
                        break
                    if mg_min <= 0.0 and stop_on_breach:
                        mg = margins(s, b)
                        worst = min((v, key) for key, v in mg.items() if key not in ("min",))
                        reason = EndReason.CONSTRAINT_BREACHED
                        msg = f"uav{i}: constraint on {worst[1]} breached at t = {t:.3f} s (margin {worst[0]:.4g})"
                        break
                if reason is not EndReason.FINISHED or k == self.ticks:
                    break
                # -- control, network, faults ------------------------------------------------------
                # First every UAV's law on its inbox (a message sent during tick k arrives at k + 1 at
                # the earliest, so reading every inbox before any UAV sends is what the network
                # gives), back to back: the compiled laws stay in the caches. Then per UAV, in order,
                # its broadcast, faults and records: the log is the one of doing it all UAV by UAV,
                # also when a law raises (the UAVs before it are done, its network record written).
                cmds: list[Command] = []
                failed: BaseException | None = None
                for idx, i in enumerate(ids):
                    try:
                        cmds.append(ctrls[idx].update(t, states[idx], ref, net.inbox(k, i)))
                    except BaseException as e:  # re-raised below, after the UAVs before it
                        failed = e
                        break
                applied: list[Command] = []
                surfaces: list[ChannelEffects] = []
                for idx, i in enumerate(ids):
                    if has_nbrs[idx]:
                        topic, every, wr = nw_tp[idx]
                        if k % every == 0:
                            sink.write(topic, t, {"t": t, **net.record(k, i)})
                    if idx == len(cmds):  # this UAV's law raised
                        if isinstance(failed, ConstraintViolation):
                            reason, msg = EndReason.CONSTRAINT_BREACHED, f"uav{i}: {failed} at t = {t:.3f} s"
                            break
                        assert failed is not None
                        raise failed
                    s = states[idx]
                    ctrl = ctrls[idx]
                    cmd = cmds[idx]
                    net.send(k, ctrl.broadcast(t, s, ref))
                    if no_fault[idx]:
                        fx = NO_FAULT_EFFECTS
                        ap = cmd
                    else:
                        fx = faults[idx].effects(t, plants[idx].actuator, s)
                        ap = fx.apply_command(cmd)
                    applied.append(ap)
                    surfaces.append(fx.surface)
                    topic, every, wr = ft_tp[idx]
                    if k % every == 0:
                        if fault_cache[idx][0] is not fx:
                            fault_cache[idx] = (fx, fx.record())
                        sink.write(topic, t, {"t": t, **fault_cache[idx][1]})
                    topic, every, wr = rf_tp[idx]
                    if k % every == 0:
                        if ref_rec is None:
                            ref_rec = ref.as_row(t)
                        wr(topic, t, REFERENCE_RECORD_FIELDS, ref_rec)
                    topic, every, wr = cm_tp[idx]
                    cmd_row = None
                    if k % every == 0:
                        cmd_row = (t, cmd.thrust, cmd.aileron, cmd.elevator, cmd.rudder)
                        wr(topic, t, COMMAND_RECORD_FIELDS, cmd_row)
                    topic, every, wr = ap_tp[idx]
                    if k % every == 0:
                        if ap is not cmd or cmd_row is None:  # (no command fault: the command's row)
                            cmd_row = (t, ap.thrust, ap.aileron, ap.elevator, ap.rudder)
                        wr(topic, t, COMMAND_RECORD_FIELDS, cmd_row)
                    topic, every, wr = ct_tp[idx]
                    if k % every == 0:
                        row = tel_rows[idx](t) if tel_rows[idx] is not None else None
                        if row is not None:  # the controller's internals as a row of floats
                            wr(topic, t, row[0], row[1])
                        else:
                            tel = ctrl.telemetry()
                            if tel:
                                sink.write(topic, t, {"t": t, **tel})
                if reason is not EndReason.FINISHED:
                    break
                # -- plants ----------------------------------------------------------------------
                # Plants with ``advance`` (flightsim.plants.base.Plant) are all advanced first, then
                # read: JSBSim's frames run back to back (the same states as stepping each in turn).
                # A plant that raises stops the advancing; the UAVs before it are then read and logged
                # as if each had been stepped in turn.
                stepped = n_uav
                if phased:
                    for idx in range(n_uav):
                        try:
                            advances[idx](applied[idx], dists[idx].sample(t), surfaces[idx])
                        except BaseException as e:  # re-raised below, after the UAVs before it
                            failed, stepped = e, idx
                            break
                for idx in range(stepped):
                    if phased:
                        states[idx] = plants[idx].state
                    else:
                        states[idx] = plants[idx].step(applied[idx], dists[idx].sample(t), surfaces[idx])
                    topic, every, wr = ac_tp[idx]
                    if k % every == 0:
                        a = plants[idx].actuator
                        sat = plants[idx].saturated
                        fields = act_fields[idx]
                        if fields is None:
                            fields = act_fields[idx] = COMMAND_RECORD_FIELDS + tuple(f"{ch}_saturated" for ch in sat)
                            if prop_rows[idx]:  # a propeller aircraft: throttle, rotor speed, torque, current
                                fields = act_fields[idx] = fields + PROPULSION_FIELDS
                        row = (t, a.thrust, a.aileron, a.elevator, a.rudder,
                               *[1.0 if on else 0.0 for on in sat.values()])  # fmt: skip
                        if prop_rows[idx]:
                            row = row + plants[idx].propulsion_row
                        wr(topic, t, fields, row)
                if stepped < n_uav:
                    assert failed is not None
                    raise failed
                if progress is not None and k % 250 == 0:
                    progress(k)
        except KeyboardInterrupt:
            reason, msg = EndReason.INTERRUPTED, f"interrupted by the user at t = {t:.3f} s"
        except BaseException as e:  # recorded in the log, then re-raised
            reason, msg, error = EndReason.ERROR, f"{type(e).__name__}: {e} at t = {t:.3f} s", e
        finally:
            try:
                if reason is EndReason.FINISHED:
                    msg = f"finished at t = {t:.3f} s"
                level = INFO if reason is EndReason.FINISHED else ERROR
                sink.write(EVENTS_TOPIC, t, log_entry(t0_ns, t, level, f"run ended: {reason.value}: {msg}", "run", src))
                sink.metadata(
                    "result",
                    {
                        "reason": reason.value,
                        "message": msg,
                        "t_end_s": repr(t),
                        "ticks": str(k),
                        **{f"uav{i}_min_margin": repr(v) for i, v in min_margin.items()},
                    },
                )
            finally:
                try:
                    sink.close()
                    for p in plants:
                        p.close()
                finally:
                    if old_handler is not None:
                        signal.signal(signal.SIGINT, old_handler)
        if error is not None:
            raise error
        return RunResult(reason, t, k, msg, min_margin)


def _check_state(s: State) -> tuple[EndReason, str] | None:
    # a finite sum means every term is finite (a NaN or an infinity makes the sum NaN or infinite);
    # only a non-finite sum (which a finite state could give by overflow) needs the term-wise look
    if not math.isfinite(s.north + s.east + s.down + s.u + s.v + s.w + s.phi + s.theta + s.psi + s.p + s.q + s.r):
        vals = (s.north, s.east, s.down, s.u, s.v, s.w, s.phi, s.theta, s.psi, s.p, s.q, s.r)
        if not all(math.isfinite(x) for x in vals):
            return EndReason.NON_FINITE, "state is not finite"
    # (the state is finite here, so "any rate beyond" is "the largest beyond", without the max call)
    if (
        s.V > DIVERGED_SPEED_MPS
        or abs(s.p) > DIVERGED_RATE_RADPS
        or abs(s.q) > DIVERGED_RATE_RADPS
        or abs(s.r) > DIVERGED_RATE_RADPS
    ):
        w = max(abs(s.p), abs(s.q), abs(s.r))
        return EndReason.DIVERGED, f"state diverged (V = {s.V:.1f} m/s, |omega| up to {w:.1f} rad/s)"
    if s.h <= 0.0:
        return EndReason.GROUND_HIT, "hit the ground"
    return None
