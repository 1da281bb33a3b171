"""Scenario files: YAML (``yaml.safe_load``) validated against a typed schema (pydantic).

Degrees and named units appear only here, at the boundary; :func:`load_scenario` returns the
validated model, and the loop converts to SI radians. Every error names the file, the field path
(``uavs[2].initial.speed_mps``) and what was expected, and all checks run before any simulation.

Layout: the schema (the pydantic models, ``Scenario`` last), then the cross-field checks (:func:`_check`
and one ``_check_<section>`` per section), then loading (:func:`parse_scenario`, :func:`load_scenario`).
Reading the YAML and formatting the errors are flightsim.yaml_input's, shared with sweep files.

Validation is bounded whatever the input: files above :data:`MAX_FILE_BYTES`, YAML nested deeper than
:data:`MAX_YAML_DEPTH` or whose aliases expand to more than :data:`MAX_ALIAS_NODES` nodes are refused
before they are built (one pass over the parser's events, line numbers from it); a bad value is quoted
by at most a short prefix (:func:`short`); the checks of time-varying bounds sample at most
:data:`CHECK_SAMPLES` instants (:func:`check_times`). :func:`load_scenario` also refuses runs beyond
:data:`MAX_TICKS` ticks or :data:`MAX_UAVS` UAVs unless asked not to (``flightsim run --no-limits``).
"""

from __future__ import annotations

import hashlib
import math
import re
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError
from pydantic_core import PydanticCustomError

from flightsim.disturbances import DISTURBANCE_KINDS
from flightsim.errors import ScenarioError
from flightsim.expressions import ExpressionError, first_failure, parse_expression, parse_expression_with_derivative
from flightsim.faults import FAULT_KINDS, fault_kind, holding_kinds
from flightsim.log.clock import NS_PER_S, epoch_ns
from flightsim.log.contract import DEFAULT_RATES_HZ, UAV_TOPICS
from flightsim.network import LINK_EFFECTS
from flightsim.plants import PLANT_KINDS
from flightsim.reference import PiecewiseReference
from flightsim.yaml_input import (  # noqa: F401 (the limits and helpers, re-exported)
    MAX_ALIAS_NODES,
    MAX_FILE_BYTES,
    MAX_YAML_DEPTH,
    QUOTE_CHARS,
    clip,
    format_validation_error,
    read_yaml,
    short,
    validate_data,
)

Finite = Annotated[float, Field(allow_inf_nan=False)]
NonNeg = Annotated[float, Field(ge=0, allow_inf_nan=False)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False)]
ExprItem = Annotated[float | str, Field(union_mode="left_to_right")]
Channel = Literal["thrust", "aileron", "elevator", "rudder"]


def _one_of(names: tuple[str, ...]) -> str:
    """``'a', 'b' or 'c'``: pydantic's wording of a Literal's choices (none: what to install)."""
    if not names:
        return "the name of an installed one (none is installed)"
    quoted = [repr(n) for n in names]
    return quoted[0] if len(quoted) == 1 else f"{', '.join(quoted[:-1])} or {quoted[-1]}"


def _registered_in(table: Any) -> BeforeValidator:
    """A name of ``table`` (a flightsim.registry.Registry: the fault kinds, the plant kinds), refused as
    a Literal of its names would be (the table grows with a user's entries, so the schema asks it at
    validation)."""

    def check(v: Any) -> str:
        if isinstance(v, str) and v in table:
            return v
        raise PydanticCustomError("literal_error", "Input should be {expected}", {"expected": _one_of(table.names())})

    return BeforeValidator(check)


#: A registered fault kind's name (flightsim.faults.FAULT_KINDS).
FaultKindName = Annotated[str, _registered_in(FAULT_KINDS)]
#: A registered plant kind's name (flightsim.plants.PLANT_KINDS).
PlantName = Annotated[str, _registered_in(PLANT_KINDS)]
#: A registered link effect's name (flightsim.network.LINK_EFFECTS).
LinkEffectName = Annotated[str, _registered_in(LINK_EFFECTS)]
#: A registered disturbance kind's name (flightsim.disturbances.DISTURBANCE_KINDS).
DisturbanceKindName = Annotated[str, _registered_in(DISTURBANCE_KINDS)]

#: Ceilings of one run (flightsim run --no-limits lifts them): ticks (duration_s / dt_s; 10^6 ticks of
#: Task 1 take about 2.5 min and a 3.4 GB log here) and UAVs (the largest team measured, N = 100).
MAX_TICKS = 1_000_000
MAX_UAVS = 100
#: The constraint checks over time sample every CHECK_STEP_S, at most CHECK_SAMPLES instants (check_times).
CHECK_STEP_S = 0.01
CHECK_SAMPLES = 20_000


#: A scenario (or sweep) ``name`` names its log files (logs/<name>-<plant>-<controller>.mcap) and folders:
#: letters, digits, ``_ - .``, not starting with ``.`` or ``-``, at most MAX_NAME_CHARS characters.
MAX_NAME_CHARS = 100
NAME_RE = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*")


def name_problem(name: str) -> str | None:
    """What is wrong with ``name`` as a file-name part (None when it is safe): no path separators,
    ``..``, NUL or other control characters, not too long for a file name with its suffixes."""
    if len(name) > MAX_NAME_CHARS:
        return f"expected a name of at most {MAX_NAME_CHARS} characters (it names the log file), got {len(name)}"
    if not NAME_RE.fullmatch(name) or ".." in name:
        return (
            "expected a name safe as a file name: letters, digits, '_', '-' and '.', starting with a letter, "
            f"digit or '_', without '..', got {short(name)}"
        )
    return None


def check_times(t0: float, t1: float) -> list[float]:
    """The instants at which a bound that varies in time is checked over [t0, t1] (s): every
    :data:`CHECK_STEP_S` from t0 when that is at most :data:`CHECK_SAMPLES` instants (every shipped
    scenario), else every 10 ms over the first CHECK_SAMPLES / 2 of them and CHECK_SAMPLES / 2
    spread evenly over the whole interval (the prefiltered reference moves most just after a step)."""
    span = max(t1 - t0, 0.0)
    n = int(span / CHECK_STEP_S) + 1
    if n <= CHECK_SAMPLES:
        return [t0 + k * CHECK_STEP_S for k in range(n)]
    half = CHECK_SAMPLES // 2
    dense = [t0 + k * CHECK_STEP_S for k in range(half)]
    return sorted(set(dense + [t0 + span * k / (half - 1) for k in range(half)]))


class Strict(BaseModel):
    """Base: unknown keys are errors, no silent type coercion (``"40"`` is not a number)."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


class Attitude(Strict):
    """Euler angles in degrees."""

    phi: Finite = 0.0
    theta: Finite = 0.0
    psi: Finite = 0.0


class Rates(Strict):
    """Body rates in deg/s."""

    p: Finite = 0.0
    q: Finite = 0.0
    r: Finite = 0.0


class Position(Strict):
    """Position in the local frame about the origin: north, east (m) and height above it (m)."""

    north: Finite
    east: Finite
    height: Finite


class Initial(Strict):
    """Initial state of one UAV. With ``trim`` the body velocity (angle of attack), elevator and
    thrust come from the trim solver for straight flight at this speed and pitch angle."""

    position_m: Position
    speed_mps: Positive
    attitude_deg: Attitude = Attitude()
    rates_degps: Rates = Rates()
    trim: bool = True


class UniformFactor(Strict):
    """A factor drawn uniformly from [lo, hi] (seeded: flightsim.uncertainty)."""

    uniform: list[Finite] = Field(min_length=2, max_length=2)


class NormalSpec(Strict):
    mean: Finite
    std: NonNeg


class NormalFactor(Strict):
    """A factor drawn from a normal distribution (seeded: flightsim.uncertainty)."""

    normal: NormalSpec


#: A multiplicative factor on a plant parameter: a number, ``{uniform: [lo, hi]}`` or
#: ``{normal: {mean: m, std: s}}``.
Factor = Annotated[Finite | UniformFactor | NormalFactor, Field(union_mode="left_to_right")]


class InertiaFactors(Strict):
    """Factors on the inertia tensor's entries of (5) (J13 = -Jxz scales with Jxz)."""

    Jx: Factor | None = None
    Jy: Factor | None = None
    Jz: Factor | None = None
    Jxz: Factor | None = None


class Uncertainty(Strict):
    """Parametric uncertainty of the plant (never of the controllers' nominal model): factors on the
    mass, the inertia, any aerodynamic coefficient of airframe.yaml's ``aero`` (by its name) and the
    thrust (the thrust command reaching the plant's actuator is multiplied by it). Drawn per UAV
    from the scenario seed (flightsim.uncertainty); the drawn values go in the run metadata."""

    mass: Factor | None = None
    #: per entry, or one factor on the whole tensor (which keeps it a rigid body's)
    inertia: Annotated[InertiaFactors | Finite | UniformFactor | NormalFactor, Field(union_mode="left_to_right")] = (
        InertiaFactors()
    )
    coefficients: dict[str, Factor] = Field(default_factory=dict)
    thrust: Factor | None = None
    #: shorthand for a sweep over one number: the mass, the inertia tensor (one factor) and every
    #: aerodynamic derivative not given above each drawn from {uniform: [1 - level, 1 + level]}
    level: Annotated[float, Field(ge=0, lt=1)] | None = None


class UAV(Strict):
    name: str | None = None
    initial: Initial
    #: this UAV's plant uncertainty; its entries replace those of the scenario's ``uncertainty``
    uncertainty: Uncertainty | None = None


class Graph(Strict):
    """Undirected communication graph: adjacency weights a_ij (N x N, symmetric, zero diagonal) and
    leader links h_i (N, at least one > 0)."""

    adjacency: list[list[NonNeg]]
    leader: list[NonNeg]


class Segment(Strict):
    """A reference segment active from ``start_s`` until the next one starts."""

    start_s: NonNeg
    speed_mps: Positive
    attitude_deg: Attitude = Attitude()


class Prefilter(Strict):
    """Critically damped 2nd-order prefilter (flightsim.reference) per channel, optionally with
    each step first turned into a ramp at a maximum rate (m/s^2 for speed, deg/s for attitude)."""

    kind: Literal["critically_damped"] = "critically_damped"
    speed_natural_frequency_radps: Positive = 1.0
    attitude_natural_frequency_radps: Positive = 2.0
    speed_max_rate_mps2: Positive | None = None
    attitude_max_rate_degps: Positive | None = None


class ReferenceStart(Strict):
    """Where the prefilter starts (default: the first segment's values)."""

    speed_mps: Positive | None = None
    attitude_deg: Attitude | None = None


class ReferenceSpec(Strict):
    segments: list[Segment] = Field(min_length=1)
    prefilter: Prefilter = Prefilter()
    initial: ReferenceStart = ReferenceStart()


#: A bound: a number, or an expression in t (s) for a time-varying bound (flightsim.expressions),
#: in the field's unit. Its exact derivative is used by controllers (the mu terms of (24)-(29)).
BoundValue = Annotated[Finite | str, Field(union_mode="left_to_right")]


class SpeedBound(Strict):
    min: BoundValue = 0.0
    max: BoundValue = 100.0


class AttitudeBound(Strict):
    """Symmetric bounds |angle| < value (deg); theta below 90, psi at most 180."""

    phi: BoundValue = 60.0
    theta: BoundValue = 60.0
    psi: BoundValue = 180.0


class RateBound(Strict):
    """Symmetric bounds |rate| < value (deg/s)."""

    p: BoundValue = 10.0
    q: BoundValue = 10.0
    r: BoundValue = 5.0


class Constraints(Strict):
    """The paper's state bounds: V_min < V < V_max, |Euler| and |omega| below their bounds.
    ``on_breach``: ``stop`` ends the run with reason constraint_breached, ``log`` only records it."""

    speed_mps: SpeedBound = SpeedBound()
    attitude_deg: AttitudeBound = AttitudeBound()
    rates_degps: RateBound = RateBound()
    on_breach: Literal["stop", "log"] = "stop"


class ControllerSpec(Strict):
    """Controller by registered name, and gains per controller name (each checked by its schema).
    ``nominal_aircraft``: the aircraft whose airframe.yaml the controllers are given as their model
    (default: the scenario's ``aircraft``, the plant's)."""

    name: str = "pid"
    nominal_aircraft: str | None = None
    gains: dict[str, dict[str, Any]] = Field(default_factory=dict)


class Fault(Strict):
    """An actuator fault per (12)/(16) on one UAV channel, active on (start_s, end_s] (end_s
    omitted: to the end of the run); the kinds and their maps in flightsim.faults (its table
    ``FAULT_KINDS``: the shipped kinds below and any a user registers).

    ``loss_of_effectiveness``: rho * input; ``bias``: input + bias; ``stuck``: value;
    ``lock_in_place``: the position at onset; ``hard_over``: the position limit on the ``sign`` side;
    ``float``: the surface trails in the flow (surfaces only). Surfaces take ``bias_deg``/``value_deg``,
    thrust ``bias_N``/``value_N``. ``ramp_s``: linear onset over that time (0 = a step). ``at``:
    ``command`` (before the actuator) or ``surface`` (on the actuator output reaching the airframe).
    """

    uav: Annotated[int, Field(ge=1)]
    channel: Channel
    kind: FaultKindName
    start_s: NonNeg = 0.0
    end_s: Positive | None = None
    rho: Annotated[float, Field(ge=0, le=1)] = 1.0
    bias_deg: Finite | None = None
    bias_N: Finite | None = None
    value_deg: Finite | None = None
    value_N: Finite | None = None
    sign: Literal[1, -1] | None = None
    ramp_s: NonNeg = 0.0
    at: Literal["command", "surface"] = "command"


class SplitSurfaceFault(Strict):
    """One split surface of an aircraft that has them (interface.yaml ``split_surfaces``: the Ultra
    Stick 25e's ``aileron_left``, ``aileron_right``, ``flap_left``, ``flap_right``) stuck at its
    position from ``start_s`` to the end of the run (JSBSim's actuator failure; JSBSim plant only).
    The allocator (flightsim/allocation.py) is told ``known_after_s`` later and then moves only the
    other surfaces; ``allocate: false`` keeps the nominal mix (to see what allocation adds)."""

    uav: Annotated[int, Field(ge=1)]
    surface: Literal["aileron_left", "aileron_right", "flap_left", "flap_right"]
    start_s: NonNeg = 0.0
    known_after_s: NonNeg = 0.3
    allocate: bool = True


class DisturbanceSpec(Strict):
    """The paper's d_v (body-axis acceleration, m/s^2) and d_w (body angular acceleration,
    rad/s^2) on one UAV during (start_s, end_s]. ``kind`` (a name of flightsim.disturbances'
    ``DISTURBANCE_KINDS``): ``expression`` (default), each component of ``dv_mps2`` and ``dw_radps2`` a
    number or an expression in t (flightsim.expressions); another kind takes its own ``params``."""

    uav: Annotated[int, Field(ge=1)]
    start_s: NonNeg = 0.0
    end_s: Positive | None = None
    dv_mps2: list[ExprItem] = Field(default_factory=lambda: [0.0, 0.0, 0.0], min_length=3, max_length=3)
    dw_radps2: list[ExprItem] = Field(default_factory=lambda: [0.0, 0.0, 0.0], min_length=3, max_length=3)
    kind: DisturbanceKindName = "expression"
    params: dict[str, Any] = Field(default_factory=dict)

    def kind_params(self) -> Any:
        """``params`` validated by the kind's ``Params`` model (checked when the scenario is loaded)."""
        return DISTURBANCE_KINDS.get(self.kind).Params.model_validate(self.params)


class Window(Strict):
    """A time window (start_s, end_s] (s); end_s omitted: to the end of the run."""

    start_s: NonNeg = 0.0
    end_s: Positive | None = None


class LinkEffectSpec(Strict):
    """An effect of a user's package on a link's messages: ``kind`` a name of flightsim.network's
    ``LINK_EFFECTS``, ``params`` its parameters (checked against its ``Params``)."""

    kind: LinkEffectName
    params: dict[str, Any] = Field(default_factory=dict)

    def kind_params(self) -> Any:
        """``params`` validated by the kind's ``Params`` model (checked when the scenario is loaded)."""
        return LINK_EFFECTS.get(self.kind).Params.model_validate(self.params)


class Link(Strict):
    """Faults of the link between two UAVs (an edge of ``graph.adjacency``): messages arrive
    ``delay_ticks`` ticks after they are sent (1 = the next tick, the ideal network), each is lost
    with probability ``loss_probability`` (seeded from the scenario seed and the link), and every
    message sent during a ``down`` window is lost. ``one_way``: only messages from ``between[0]`` to
    ``between[1]`` (default: both directions). ``effects``: a user's link effects (:class:`LinkEffectSpec`)."""

    between: list[Annotated[int, Field(ge=1)]] = Field(min_length=2, max_length=2)
    one_way: bool = False
    delay_ticks: Annotated[int, Field(ge=1)] = 1
    loss_probability: Annotated[float, Field(ge=0, le=1)] = 0.0
    down: list[Window] = Field(default_factory=list)
    effects: list[LinkEffectSpec] = Field(default_factory=list)


class NetworkSpec(Strict):
    """The communication network: links not listed are ideal (next tick, no loss)."""

    links: list[Link] = Field(default_factory=list)


class Origin(Strict):
    """Geodetic origin of the local NED frame (ground level at the origin is height 0)."""

    latitude_deg: Annotated[float, Field(ge=-89, le=89)] = 34.25
    longitude_deg: Annotated[float, Field(ge=-180, le=180)] = 108.95
    altitude_m: Annotated[float, Field(ge=-400, le=10000)] = 0.0


class Turbulence(Strict):
    """Continuous turbulence. ``dryden``: JSBSim's MIL-F-8785C / MIL-HDBK-1797 Dryden model
    (``atmosphere/turb-type`` 3), seeded from the scenario seed; ``wind_speed_at_6m_mps`` is the
    mean wind at 20 ft that sets the low-altitude intensities, ``severity`` the probability-of-exceedance
    index of the high-altitude table (1 = light ... 7 = extreme)."""

    model: Literal["none", "dryden"] = "none"
    wind_speed_at_6m_mps: NonNeg = 0.0
    severity: Annotated[int, Field(ge=0, le=7)] = 0


class Environment(Strict):
    """Steady wind (NED, m/s, the air mass velocity) and turbulence."""

    wind_ned_mps: list[Finite] = Field(default_factory=lambda: [0.0, 0.0, 0.0], min_length=3, max_length=3)
    turbulence: Turbulence = Turbulence()


class LogSpec(Strict):
    """Log options: ``decimation`` maps a topic (``/uav{i}/state`` or with ``{i}`` for every UAV)
    to a factor k (every k-th tick is written); ``start_time_utc`` is the epoch that sim time 0
    maps to in the log (fixed, so that logs are reproducible)."""

    decimation: dict[str, Annotated[int, Field(ge=1)]] = Field(default_factory=dict)
    start_time_utc: str = "2000-01-01T12:00:00Z"


class Scenario(Strict):
    name: str | None = None
    description: str = ""
    aircraft: str = "aerosonde"
    plant: PlantName = "jsbsim"
    duration_s: Positive
    dt_s: Positive = 0.002
    seed: Annotated[int, Field(ge=0)] = 0
    origin: Origin = Origin()
    environment: Environment = Environment()
    uavs: list[UAV] = Field(min_length=1)
    graph: Graph
    reference: ReferenceSpec
    constraints: Constraints = Constraints()
    controller: ControllerSpec = ControllerSpec()
    faults: list[Fault] = Field(default_factory=list)
    split_surface_faults: list[SplitSurfaceFault] = Field(default_factory=list)
    disturbances: list[DisturbanceSpec] = Field(default_factory=list)
    network: NetworkSpec = NetworkSpec()
    log: LogSpec = LogSpec()
    uncertainty: Uncertainty | None = None


class LoadedScenario:
    """A validated scenario with where it came from (path, text and its sha256)."""

    def __init__(self, model: Scenario, path: Path | None, text: str) -> None:
        self.model = model
        self.path = path
        self.text = text
        self.sha256 = hashlib.sha256(text.encode()).hexdigest()

    @property
    def name(self) -> str:
        if self.model.name:
            return self.model.name
        return self.path.stem if self.path else "scenario"


# -- error formatting ------------------------------------------------------------------------------


def _check(sc: Scenario, src: str) -> list[str]:
    """Cross-field checks pydantic cannot express, section by section. Returns error lines (empty
    when valid), each ``<src>: <field path>: <what was expected>``."""
    errs: list[str] = []

    def bad(path: str, msg: str) -> None:
        errs.append(f"{src}: {path}: {msg}")

    if sc.name is not None and (why := name_problem(sc.name)) is not None:
        bad("name", why)
    _check_aircraft_and_times(sc, bad)
    _check_graph(sc, bad, errs)
    bounds = _ConstraintBounds(sc, bad)
    _check_initial_states(sc, bounds, bad)
    _check_reference(sc, bounds, errs)
    if not errs:  # the smoothed reference must be flyable within the rate bounds
        errs.extend(_check_reference_rates(sc, src))
    _check_controller(sc, src, bad, errs)
    _check_faults(sc, bad)
    _check_split_surface_faults(sc, bad)
    _check_disturbances(sc, src, bad, errs)
    _check_environment(sc, bad)
    from flightsim.uncertainty import check_uncertainty

    check_uncertainty(sc, bad)  # plant uncertainty: names, distributions, the drawn values
    _check_network(sc, src, bad, errs)
    _check_decimation(sc, bad)
    _check_start_time(sc, bad)
    return errs


#: The log's times are ns since the Unix epoch (MCAP: unsigned 64 bits) and Foxglove's times count
#: seconds in an unsigned 32-bit field: a run's log times lie in [1970-01-01T00:00:00Z, LAST_LOG_TIME_UTC].
LAST_LOG_TIME_UTC = "2106-02-07T06:28:15Z"


def _check_start_time(sc: Scenario, bad: Any) -> None:
    """``log.start_time_utc``: an ISO-8601 time with a time zone, such that every log time of the run
    lies in [1970-01-01T00:00:00Z, :data:`LAST_LOG_TIME_UTC`]."""
    txt = sc.log.start_time_utc
    want = f"an ISO-8601 UTC time from 1970-01-01T00:00:00Z to {LAST_LOG_TIME_UTC} minus the run's duration"
    try:
        t0 = epoch_ns(txt)
    except (ValueError, OverflowError, OSError) as e:
        bad("log.start_time_utc", f"expected {want} (e.g. 2000-01-01T12:00:00Z), got {short(txt)}: {clip(str(e))}")
        return
    last = epoch_ns(LAST_LOG_TIME_UTC)
    if not 0 <= t0 <= last - math.ceil(sc.duration_s) * NS_PER_S:
        bad("log.start_time_utc", f"expected {want} ({sc.duration_s:g} s), got {short(txt)}")


def _check_aircraft_and_times(sc: Scenario, bad: Any) -> None:
    """``aircraft`` and ``controller.nominal_aircraft`` are shipped aircraft; at least one step of at
    most 50 ms."""
    from flightsim.airframe import aircraft_dir
    from flightsim.errors import AircraftError

    try:
        aircraft_dir(sc.aircraft)
    except AircraftError as e:
        bad("aircraft", str(e).split("; ", 1)[-1].replace("known:", "expected one of"))
    if sc.controller.nominal_aircraft is not None:  # the controllers' model needs an airframe.yaml
        try:
            aircraft_dir(sc.controller.nominal_aircraft)
        except AircraftError as e:
            bad("controller.nominal_aircraft", str(e).split("; ", 1)[-1].replace("known:", "expected one of"))
    if sc.duration_s < sc.dt_s:
        bad("duration_s", f"expected at least one step of dt_s = {sc.dt_s} s")
    if sc.dt_s > 0.05:
        bad("dt_s", "expected a step of at most 0.05 s (the plants and controllers assume a fast loop)")


def _check_graph(sc: Scenario, bad: Any, errs: list[str]) -> None:
    """``graph``: an n x n undirected adjacency without self-loops (checked only when nothing before
    failed) and n leader weights, one of them > 0 (Assumption 1)."""
    n = len(sc.uavs)
    A, h = sc.graph.adjacency, sc.graph.leader
    if len(A) != n:
        bad("graph.adjacency", f"expected {n} rows (one per UAV), got {len(A)}")
    else:
        for i, row in enumerate(A):
            if len(row) != n:
                bad(f"graph.adjacency[{i}]", f"expected {n} weights, got {len(row)}")
        if not errs:
            for i in range(n):
                if A[i][i] != 0:
                    bad(f"graph.adjacency[{i}][{i}]", "expected 0 (no self-loops)")
                for j in range(i + 1, n):
                    if A[i][j] != A[j][i]:
                        bad(
                            f"graph.adjacency[{i}][{j}]",
                            f"expected an undirected graph: a[{i}][{j}] = {A[i][j]} but a[{j}][{i}] = {A[j][i]}",
                        )
    if len(h) != n:
        bad("graph.leader", f"expected {n} leader weights (one per UAV), got {len(h)}")
    elif not any(x > 0 for x in h):
        bad("graph.leader", "expected at least one UAV linked to the leader (Assumption 1)")


class _ConstraintBounds:
    """``constraints`` parsed (each bound an expression of t, in the scenario's units: m/s, deg,
    deg/s) and sampled over the run (:func:`_bound_times`) for positivity and order; then the checks
    of a value against the bounds at a time. When a bound does not parse or is out of order (already
    an error), ``ok`` is False and the checks against the bounds are skipped."""

    PATHS = ("speed_mps.min", "speed_mps.max", "attitude_deg.phi", "attitude_deg.theta", "attitude_deg.psi",
             "rates_degps.p", "rates_degps.q", "rates_degps.r")  # fmt: skip

    def __init__(self, sc: Scenario, bad: Any) -> None:
        self.bad = bad
        c = sc.constraints
        fns: dict[str, Any] = {}
        for path in self.PATHS:
            group, key = path.split(".")
            src = getattr(getattr(c, group), key)
            try:
                fns[path] = parse_expression(src)
            except ExpressionError as e:
                bad(f"constraints.{path}", str(e))
                continue
            if isinstance(src, str):  # the bound and the derivative the controllers use, over the run
                f, df = parse_expression_with_derivative(src)
                for g, what in ((f, "it"), (df, "its derivative d/dt")):
                    fail = first_failure(g, check_times(0.0, sc.duration_s))
                    if fail is not None:
                        bad(f"constraints.{path}", f"{clip(repr(src))}: {what} is not finite at t = {fail[0]:g} s "
                            f"({fail[1]}); expected a bound finite over [0, {sc.duration_s:g}] s")  # fmt: skip
                        del fns[path]
                        break
        if len(fns) == len(self.PATHS) and not self._out_of_order(sc, fns):
            self.fns = fns
        else:
            self.fns = {}
        self.ok = bool(self.fns)

    def _out_of_order(self, sc: Scenario, fns: dict[str, Any]) -> bool:
        """Whether a bound is out of order or range at some sampled time (each error reported at the
        first such time)."""
        for t in _bound_times(sc.constraints, 0.0, sc.duration_s):
            lo, hi = fns["speed_mps.min"](t), fns["speed_mps.max"](t)
            msgs = []
            if not (0.0 <= lo < hi):
                msgs.append(("speed_mps", f"expected 0 <= min < max, got min {lo:.6g}, max {hi:.6g} at t = {t:.2f} s"))
            for key, top in (("attitude_deg.phi", math.inf), ("attitude_deg.theta", 90.0),
                             ("attitude_deg.psi", 180.0), ("rates_degps.p", math.inf),
                             ("rates_degps.q", math.inf), ("rates_degps.r", math.inf)):  # fmt: skip
                v = fns[key](t)
                if not (0.0 < v <= top) or (key == "attitude_deg.theta" and v >= 90.0):
                    msgs.append((key, f"expected a bound in (0, {top:g}{')' if key.endswith('theta') else ']'},"
                                      f" got {v:.6g} at t = {t:.2f} s"))  # fmt: skip
            for key, m in msgs:
                self.bad(f"constraints.{key}", m)
            if msgs:
                return True
        return False

    def at(self, key: str, t: float) -> float:
        """The bound ``key`` (a path of PATHS) at time t (s), in the scenario's units."""
        return self.fns[key](t)

    def speed_inside(self, path: str, V: float, t: float = 0.0) -> None:
        if not self.ok:
            return
        lo, hi = self.at("speed_mps.min", t), self.at("speed_mps.max", t)
        if not (lo < V < hi):
            self.bad(path, f"expected {lo:g} < speed < {hi:g} m/s (constraints.speed_mps at t = {t:g} s), got {V}")

    def attitude_inside(self, path: str, att: Attitude, t: float = 0.0) -> None:
        if not self.ok:
            return
        for k in ("phi", "theta", "psi"):
            lim = self.at(f"attitude_deg.{k}", t)
            val = getattr(att, k)
            if not abs(val) < lim:
                where = f"constraints.attitude_deg.{k} at t = {t:g} s"
                self.bad(f"{path}.{k}", f"expected |{k}| < {lim:g} deg ({where}), got {val}")


def _check_initial_states(sc: Scenario, bounds: _ConstraintBounds, bad: Any) -> None:
    """Each UAV's initial speed, attitude and rates strictly inside the bounds at t = 0; its height
    above the ground."""
    for i, u in enumerate(sc.uavs):
        p = f"uavs[{i}].initial"
        bounds.speed_inside(f"{p}.speed_mps", u.initial.speed_mps)
        bounds.attitude_inside(f"{p}.attitude_deg", u.initial.attitude_deg)
        for k in ("p", "q", "r"):
            if not bounds.ok:
                break
            lim, val = bounds.at(f"rates_degps.{k}", 0.0), getattr(u.initial.rates_degps, k)
            if not abs(val) < lim:
                bad(f"{p}.rates_degps.{k}", f"expected |{k}| < {lim:g} deg/s (constraints.rates_degps.{k}), got {val}")
        if u.initial.position_m.height <= 0:
            bad(f"{p}.position_m.height", "expected a height above the ground (> 0 m)")


def _check_reference(sc: Scenario, bounds: _ConstraintBounds, errs: list[str]) -> None:
    """``reference``: segments from 0 s in increasing order, each step value inside the bounds over
    its whole segment (the first failing time reported), the initial value inside the bounds at 0."""
    bad = bounds.bad
    segs = sc.reference.segments
    if segs[0].start_s != 0:
        bad("reference.segments[0].start_s", f"expected the first segment to start at 0 s, got {segs[0].start_s}")
    for k in range(1, len(segs)):
        if not segs[k].start_s > segs[k - 1].start_s:
            bad(f"reference.segments[{k}].start_s", "expected start times in increasing order")
    for k, s in enumerate(segs):
        t_end = segs[k + 1].start_s if k + 1 < len(segs) else sc.duration_s
        n_before = len(errs)
        for t in _bound_times(sc.constraints, s.start_s, t_end):
            bounds.speed_inside(f"reference.segments[{k}].speed_mps", s.speed_mps, t)
            bounds.attitude_inside(f"reference.segments[{k}].attitude_deg", s.attitude_deg, t)
            if len(errs) > n_before:
                break
    ri = sc.reference.initial
    if ri.speed_mps is not None:
        bounds.speed_inside("reference.initial.speed_mps", ri.speed_mps)
    if ri.attitude_deg is not None:
        bounds.attitude_inside("reference.initial.attitude_deg", ri.attitude_deg)


def _check_controller(sc: Scenario, src: str, bad: Any, errs: list[str]) -> None:
    """``controller``: a registered name; gains only for registered controllers, each valid for its
    controller's GainsModel."""
    from flightsim import controllers

    names = controllers.available()
    if sc.controller.name not in names:
        bad("controller.name", f"expected one of {names}, got {short(sc.controller.name)}")
    for cname, gains in sc.controller.gains.items():
        if cname not in names:
            bad(f"controller.gains.{cname}", f"expected a controller name, one of {names}")
            continue
        try:
            controllers.get(cname).GainsModel.model_validate(gains)
        except ValidationError as e:
            gm = controllers.get(cname).GainsModel
            errs.extend(format_validation_error(e, src, gm, ("controller", "gains", cname)).splitlines())


def turbulent_plants() -> str:
    """The plant kinds that fly a turbulence model, as a message names them (``jsbsim``)."""
    return " or ".join(n for n, k in PLANT_KINDS.items() if k.turbulence)


def _check_disturbances(sc: Scenario, src: str, bad: Any, errs: list[str]) -> None:
    """``disturbances``: a UAV id in 1..n, end after start; its kind's ``params`` valid for the kind's
    ``Params``, the ``expression`` fields only with that kind, and the kind's own checks (an expression
    kind: each component a restricted expression, finite over its window)."""
    n = len(sc.uavs)
    zero = [0.0, 0.0, 0.0]
    for k, d in enumerate(sc.disturbances):
        p = f"disturbances[{k}]"
        if d.uav > n:
            bad(f"{p}.uav", f"expected a UAV id in 1..{n}, got {d.uav}")
        if d.end_s is not None and not d.end_s > d.start_s:
            bad(f"{p}.end_s", f"expected end_s > start_s = {d.start_s}")
        kind = DISTURBANCE_KINDS.get(d.kind)
        if kind is not DISTURBANCE_KINDS.get("expression"):
            for fld in ("dv_mps2", "dw_radps2"):
                if getattr(d, fld) != zero:
                    bad(f"{p}.{fld}", f"only used with kind expression (kind is {d.kind}); its parameters go in params")
        try:
            params = kind.Params.model_validate(d.params)
        except ValidationError as e:
            errs.extend(format_validation_error(e, src, kind.Params, ("disturbances", k, "params")).splitlines())
            continue
        t1 = sc.duration_s if d.end_s is None else min(d.end_s, sc.duration_s)
        for fld, why in kind.problems(d, params, check_times, t1):
            bad(f"{p}.{fld}", why)


def _check_environment(sc: Scenario, bad: Any) -> None:
    """``environment.turbulence``: dryden needs a severity of 1..7 and the JSBSim plant."""
    tb = sc.environment.turbulence
    if tb.model == "dryden" and tb.severity == 0:
        bad("environment.turbulence.severity", "expected 1..7 with model dryden (JSBSim switches the model off at 0)")
    if tb.model == "dryden" and not PLANT_KINDS.get(sc.plant).turbulence:
        bad("environment.turbulence.model", f"dryden needs plant {turbulent_plants()} (the {sc.plant} plant has no "
            "turbulence model)")  # fmt: skip


def _bound_times(c: Constraints, t0: float, t1: float) -> list[float]:
    """Where the bounds are checked over [t0, t1]: t0 alone when every bound is a number, else
    :func:`check_times`."""
    vals = (c.speed_mps.min, c.speed_mps.max, c.attitude_deg.phi, c.attitude_deg.theta, c.attitude_deg.psi,
            c.rates_degps.p, c.rates_degps.q, c.rates_degps.r)  # fmt: skip
    return [t0] if all(isinstance(v, float) for v in vals) else check_times(t0, t1)


def _check_decimation(sc: Scenario, bad: Any) -> None:
    """Each ``log.decimation`` key is a topic the loop writes: ``/uav{i}/<name>`` (every UAV) or
    ``/uav<k>/<name>`` for a UAV of the scenario, or a Foxglove topic; each factor at most the run's
    ticks (a larger one leaves the topic its t = 0 record alone: a report of one sample)."""
    n = len(sc.uavs)
    ticks = max(1, int(round(sc.duration_s / sc.dt_s))) if math.isfinite(sc.duration_s / sc.dt_s) else 1  # as the loop
    names = sorted({*UAV_TOPICS, *(x for x in DEFAULT_RATES_HZ if x != "scene")})
    known = [f"/uav{{i}}/{x}" for x in names] + ["/scene"]
    for topic in sc.log.decimation:
        parts = topic.split("/")
        ok = False
        if topic in known:
            ok = True
        elif len(parts) == 3 and parts[0] == "" and parts[1].startswith("uav") and parts[2] in names:
            k = parts[1][3:]
            ok = k.isdigit() and 1 <= int(k) <= n and str(int(k)) == k
        if not ok:
            bad(f"log.decimation.{clip(topic)}", f"unknown topic; expected one of: {', '.join(known)} "
                f"(/uav{{i}}/... for every UAV, or /uav<k>/... with k in 1..{n})")  # fmt: skip
        elif sc.log.decimation[topic] > ticks:  # beyond: the topic holds its t = 0 record alone
            k = sc.log.decimation[topic]
            bad(f"log.decimation.{clip(topic)}", f"expected a factor in 1..{ticks} (the run's ticks, duration_s / "
                f"dt_s, so that the topic holds more than its t = 0 record), got {k:.6g}")  # fmt: skip


def _overlap(a0: float, a1: float | None, b0: float, b1: float | None) -> bool:
    """Whether the windows (a0, a1] and (b0, b1] share an instant (None: to the end)."""
    return max(a0, b0) < min(math.inf if a1 is None else a1, math.inf if b1 is None else b1)


def _check_faults(sc: Scenario, bad: Any) -> None:
    """Per fault: UAV id, window, ramp, the fields its kind uses (its ``params`` and ``required`` in the
    fault-kind table); across faults: two that hold one channel at a value at the same time contradict
    each other."""
    n = len(sc.uavs)
    owners = {
        name: [k for k, kind in FAULT_KINDS.items() if name in kind.params] for name in ("rho", "bias", "value", "sign")
    }
    holding = holding_kinds()
    for k, f in enumerate(sc.faults):
        p = f"faults[{k}]"
        kind = fault_kind(f.kind)
        if f.uav > n:
            bad(f"{p}.uav", f"expected a UAV id in 1..{n}, got {f.uav}")
        if f.end_s is not None and not f.end_s > f.start_s:
            bad(f"{p}.end_s", f"expected end_s > start_s = {f.start_s}")
        if f.end_s is not None and f.ramp_s > f.end_s - f.start_s:
            bad(f"{p}.ramp_s", f"expected a ramp no longer than the window ({f.end_s - f.start_s:g} s), got {f.ramp_s}")
        surface = f.channel != "thrust"
        unit = "deg" if surface else "N"
        for fld in ("bias_N", "value_N") if surface else ("bias_deg", "value_deg"):
            if getattr(f, fld) is not None:
                want = f"{fld.split('_')[0]}_{unit}"
                bad(f"{p}.{fld}", f"not used on channel {f.channel}; use {want}")
        fields = {"rho": "rho", "bias": f"bias_{unit}", "value": f"value_{unit}", "sign": "sign"}
        for name, hint in kind.required.items():
            if getattr(f, fields[name]) is None:
                bad(f"{p}.{fields[name]}", f"required for kind {f.kind}{hint}")
        for name, fld in fields.items():
            unset = f.rho == 1.0 if name == "rho" else getattr(f, fld) is None
            if name not in kind.params and not unset:
                who = owners[name]
                owner = f"kind {who[0]}" if len(who) == 1 else f"kinds {', '.join(who)}" if who else "no kind"
                bad(f"{p}.{fld}", f"only used with {owner} (kind is {f.kind})")
        if kind.surfaces_only and not surface:
            bad(f"{p}.kind", f"{f.kind} applies to a control surface (aileron, elevator, rudder), not thrust")
    for k, f in enumerate(sc.faults):
        if f.kind not in holding:
            continue
        for j in range(k):
            g = sc.faults[j]
            if (g.kind in holding and (g.uav, g.channel) == (f.uav, f.channel)
                    and _overlap(f.start_s, f.end_s, g.start_s, g.end_s)):  # fmt: skip
                bad(
                    f"faults[{k}]",
                    f"contradicts faults[{j}]: {f.kind} and {g.kind} both hold uav {f.uav} {f.channel} at a value "
                    f"at the same time (windows overlap); expected at most one of {', '.join(holding)} "
                    "per channel at a time",
                )
                break


def _check_split_surface_faults(sc: Scenario, bad: Any) -> None:
    """Per split-surface fault: a UAV that exists, on the JSBSim plant, once per surface and UAV."""
    seen: dict[tuple[int, str], int] = {}
    for k, f in enumerate(sc.split_surface_faults):
        p = f"split_surface_faults[{k}]"
        if f.uav > len(sc.uavs):
            bad(f"{p}.uav", f"expected a UAV id in 1..{len(sc.uavs)}, got {f.uav}")
        if f.start_s >= sc.duration_s:
            bad(f"{p}.start_s", f"expected a time before the end of the run ({sc.duration_s:g} s), got {f.start_s:g}")
        if (f.uav, f.surface) in seen:
            bad(p, f"uav {f.uav} {f.surface} is already stuck by split_surface_faults[{seen[(f.uav, f.surface)]}]")
        seen[(f.uav, f.surface)] = k


def _check_network(sc: Scenario, src: str, bad: Any, errs: list[str]) -> None:
    """Links join UAVs that exist and are graph neighbours; each directed link is set once; each effect's
    ``params`` valid for its kind."""
    n = len(sc.uavs)
    A = sc.graph.adjacency
    seen: dict[tuple[int, int], int] = {}
    for k, lk in enumerate(sc.network.links):
        p = f"network.links[{k}]"
        i, j = lk.between
        ok = True
        for m, u in enumerate((i, j)):
            if u > n:
                bad(f"{p}.between[{m}]", f"expected a UAV id in 1..{n}, got {u}")
                ok = False
        if ok and i == j:
            bad(f"{p}.between", f"expected two different UAVs, got [{i}, {j}]")
            ok = False
        if ok and len(A) == n and all(len(r) == n for r in A) and not A[i - 1][j - 1] > 0:
            bad(f"{p}.between", f"expected an edge of graph.adjacency; a[{i - 1}][{j - 1}] = {A[i - 1][j - 1]}")
            ok = False
        for w, win in enumerate(lk.down):
            if win.end_s is not None and not win.end_s > win.start_s:
                bad(f"{p}.down[{w}].end_s", f"expected end_s > start_s = {win.start_s}")
        for m, eff in enumerate(lk.effects):
            kind = LINK_EFFECTS.get(eff.kind)
            try:
                kind.Params.model_validate(eff.params)
            except ValidationError as e:
                at = ("network", "links", k, "effects", m, "params")
                errs.extend(format_validation_error(e, src, kind.Params, at).splitlines())
        if not ok:
            continue
        for d in [(i, j)] if lk.one_way else [(i, j), (j, i)]:
            if d in seen:
                bad(
                    f"{p}.between", f"the link from uav {d[0]} to uav {d[1]} is already set by network.links[{seen[d]}]"
                )
                break
            seen[d] = k


def build_reference(sc: Scenario) -> PiecewiseReference:
    """The scenario's reference: its segments' step values in SI (m/s, rad), from ``reference.initial``
    (default: the first segment's), smoothed by the prefilter of ``reference.prefilter``."""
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


def _check_reference_rates(sc: Scenario, src: str) -> list[str]:
    """The body rates the prefiltered reference itself needs, omega_r = R2(phi_r, theta_r) Euler_r'
    (paper (3)), must stay inside the rate bounds, or no controller can track it without breaching
    them. Sampled every 10 ms over the run."""
    ref = build_reference(sc)
    c = sc.constraints.rates_degps
    lim_f = {a: parse_expression(getattr(c, a)) for a in ("p", "q", "r")}
    worst = {"p": (0.0, 0.0), "q": (0.0, 0.0), "r": (0.0, 0.0)}  # worst ratio |rate| / bound, at t
    times = check_times(0.0, sc.duration_s)
    if len(times) == CHECK_SAMPLES:  # a long run: also every 10 ms after each reference step
        for s in sc.reference.segments[1:]:
            times += check_times(s.start_s, min(s.start_s + 30.0, sc.duration_s))
        times = sorted(set(times))
    for t in times:
        r = ref(t)
        sf, cf = math.sin(r.phi), math.cos(r.phi)
        st, ct = math.sin(r.theta), math.cos(r.theta)
        rates = {
            "p": r.phi_dot - st * r.psi_dot,
            "q": cf * r.theta_dot + sf * ct * r.psi_dot,
            "r": -sf * r.theta_dot + cf * ct * r.psi_dot,
        }
        for a, v in rates.items():
            ratio = abs(math.degrees(v)) / lim_f[a](t)
            if ratio > worst[a][0]:
                worst[a] = (ratio, t)
    out = []
    for a, (ratio, t) in worst.items():
        if ratio >= 1.0:
            lim = lim_f[a](t)
            out.append(
                f"{src}: reference.prefilter: the smoothed reference needs |{a}| = {ratio * lim:.2f} deg/s at "
                f"t = {t:.2f} s, expected below constraints.rates_degps.{a} = {lim:g} deg/s (slow the prefilter "
                "or the steps)"
            )
    return out


def parse_scenario(data: Any, source: str = "<scenario>") -> Scenario:
    """Validate already-parsed YAML ``data``; raises :class:`ScenarioError` with every problem."""
    return validate_data(data, source, Scenario, _check, ScenarioError, "scenario")


def check_limits(sc: Scenario, source: str) -> list[str]:
    """The run's size against :data:`MAX_TICKS` and :data:`MAX_UAVS`: error lines (empty when inside)."""
    errs = []
    ticks = sc.duration_s / sc.dt_s
    if ticks > MAX_TICKS:
        errs.append(
            f"{source}: duration_s: {sc.duration_s:g} s at dt_s = {sc.dt_s:g} s is {ticks:.3g} ticks, expected at most "
            f"{MAX_TICKS} (each tick steps every UAV; 10^6 ticks of 3 UAVs take minutes and GB of log); "
            "flightsim run --no-limits flies it anyway"
        )
    if len(sc.uavs) > MAX_UAVS:
        errs.append(
            f"{source}: uavs: {len(sc.uavs)} UAVs, expected at most {MAX_UAVS}; flightsim run --no-limits flies them"
        )
    return errs


def load_scenario(path: str | Path, limits: bool = True) -> LoadedScenario:
    """Read and validate a scenario file (YAML, safe loader); ``limits``: also refuse a run beyond
    :data:`MAX_TICKS` or :data:`MAX_UAVS` (:func:`check_limits`)."""
    p = Path(path)
    text, data = read_yaml(p, ScenarioError)
    sc = parse_scenario(data, str(p))
    errs = check_limits(sc, str(p)) if limits else []
    if errs:
        raise ScenarioError("\n".join(errs))
    return LoadedScenario(sc, p, text)
