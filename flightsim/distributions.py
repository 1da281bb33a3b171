"""Scenario distributions: families of scenarios nobody picked, drawn by seed (docs/benchmark.md).

A distribution file (YAML, ``yaml.safe_load``) holds one aircraft (the plant), optionally the
controllers' nominal aircraft (``nominal_aircraft``, written into every draw's
``controller.nominal_aircraft``: a plant that is not the controllers' model, as aerosonde-hifi), its
fixed constraint bounds and a mapping of named families; each family gives the ranges from which
ordinary scenarios are drawn (team size, topology and leaders, initial offsets and body rates, 2-3
reference steps in speed, heading and pitch, actuator faults by kind, steady wind and Dryden
turbulence, plant uncertainty, link delay and loss). It is validated like a scenario (pydantic with
``extra="forbid"`` and strict types, then cross-field checks; every error ``file: field.path: what
was expected``): a range with min > max, an empty list of choices, a probability outside [0, 1],
fault-kind probabilities that do not sum to 1, an initial range that reaches past a bound and an
unknown key are refused. Families may share sections through YAML anchors and merge keys (``<<:
*benign``), which the safe loader expands.

:func:`draw_scenario` turns (file, family, seed) into an ordinary scenario (a dict; ``Draw.yaml()``
writes it as a scenario file that reproduces the run bit for bit: every random element of the run
is a number or the scenario seed in it). The draw uses numpy Generators seeded only by the family
name and the seed (:func:`seed_sequence`), one child stream per section, so a draw does not depend on
which other draws were made, in which order, or on how often another section was redrawn.

A drawn uncertain plant is checked by a function of (airframe, speeds, altitude) returning why it is
not flyable, or None (:data:`PlantCheck`; the default :func:`trim_check` asks for a level trim inside
the actuator limits at the UAV's initial speed and at every reference speed, and on a propeller
aircraft a trim thrust the propeller gives at full throttle); the factors scale the plant's airframe
(``aircraft``), never the nominal's; a plant that fails
(or whose mass or inertia is not physical) is redrawn from the same stream, and ``Draw.redraws``
counts the redraws.

Layering: this module uses the scenario schema, the airframe, the trim and the uncertainty modules;
flightsim.studies.benchmark uses it (never the other way round).
"""

from __future__ import annotations

import copy
import hashlib
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field

from flightsim.airframe import Airframe, aircraft_dir, load_airframe
from flightsim.atmosphere import isa_density
from flightsim.errors import AircraftError, FlightsimError, ScenarioError
from flightsim.scenario import MAX_UAVS, Constraints, Prefilter, parse_scenario
from flightsim.uncertainty import DERIVATIVES, apply
from flightsim.yaml_input import read_yaml, validate_data

Finite = Annotated[float, Field(allow_inf_nan=False)]
Probability = Annotated[float, Field(ge=0, le=1, allow_inf_nan=False)]

#: Fault kinds a family can draw: the scenario's kinds, and ``thrust_loss`` (loss of effectiveness
#: on the thrust channel).
FAULT_KINDS = ("loss_of_effectiveness", "bias", "thrust_loss", "stuck", "lock_in_place", "float", "hard_over")
Surface = Literal["aileron", "elevator", "rudder"]
Topology = Literal["chain", "ring", "star", "random"]

#: Child streams of a draw's seed sequence, one per section (spawn_key[0]).
_STREAMS = {"seed": 0, "team": 1, "initial": 2, "reference": 3, "faults": 4, "environment": 5, "network": 6,
            "uncertainty": 7}  # fmt: skip
#: Most redraws of one UAV's uncertain plant before the draw is refused.
MAX_REDRAWS = 50


class DistributionError(FlightsimError, ValueError):
    """A distribution file is invalid, or a draw from it cannot be made; the message names the file
    and the field path (or the family and the seed)."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


class Range(_Strict):
    """A number drawn uniformly from [min, max] (min = max: fixed), in the field's unit."""

    min: Finite
    max: Finite


class IntRange(_Strict):
    """An integer drawn uniformly from min..max (both included)."""

    min: int
    max: int


def _zero() -> Range:
    return Range(min=0.0, max=0.0)


class AttitudeRanges(_Strict):
    """Euler angles (deg): initial offsets from the reference's start."""

    phi: Range = Field(default_factory=_zero)
    theta: Range = Field(default_factory=_zero)
    psi: Range = Field(default_factory=_zero)


class RateRanges(_Strict):
    """Body rates (deg/s)."""

    p: Range = Field(default_factory=_zero)
    q: Range = Field(default_factory=_zero)
    r: Range = Field(default_factory=_zero)


class TeamDist(_Strict):
    """``uavs`` UAVs ``spacing_m`` apart to the east (north jitter up to ``north_jitter_m``) at
    ``height_m``; the graph one of ``topology`` (unit weights; ``random``: a random spanning tree plus
    random extra edges, weights in [0.5, 1.5]) with ``leaders`` UAVs hearing the leader."""

    uavs: IntRange
    topology: list[Topology]
    leaders: IntRange = IntRange(min=1, max=1)
    spacing_m: Range = Range(min=30.0, max=30.0)
    north_jitter_m: Annotated[float, Field(ge=0, allow_inf_nan=False)] = 0.0
    height_m: Range = Range(min=300.0, max=300.0)


class InitialDist(_Strict):
    """Each UAV's start: speed (m/s), attitude offsets (deg) and body rates (deg/s), drawn per UAV;
    trimmed (``initial.trim: true``)."""

    speed_mps: Range
    attitude_deg: AttitudeRanges = AttitudeRanges()
    rates_degps: RateRanges = RateRanges()


class ReferenceDist(_Strict):
    """The reference: a first segment from 0 s (level, heading 0, speed drawn from ``speed_mps``),
    then ``steps`` steps, the first at ``first_step_s`` and each next one ``step_gap_s`` later; at
    each step a new speed (``speed_mps``), the heading changed by ``heading_step_deg``, the pitch
    reference set to ``climb_deg`` (the controllers track attitude: a climb step is a pitch step) and
    the bank to ``bank_deg``. The ``prefilter`` is the scenario's, fixed."""

    steps: IntRange
    first_step_s: Range
    step_gap_s: Range
    speed_mps: Range
    heading_step_deg: Range = Field(default_factory=_zero)
    climb_deg: Range = Field(default_factory=_zero)
    bank_deg: Range = Field(default_factory=_zero)
    prefilter: Prefilter = Prefilter()


class FaultDist(_Strict):
    """``count`` actuator faults, each on a UAV drawn uniformly, of a kind drawn by the probabilities
    ``kinds`` (summing to 1), on a surface of ``channels`` (``thrust_loss``: the thrust), from
    ``onset_s`` to the end of the run (or for ``duration_s``); ``rho`` for loss of effectiveness and
    thrust loss, ``bias_deg`` (magnitude; the sign drawn) for bias, ``stuck_deg`` (signed) for stuck."""

    count: IntRange
    kinds: dict[Literal[FAULT_KINDS], Probability]  # type: ignore[valid-type]
    channels: list[Surface] = ["aileron", "elevator", "rudder"]
    onset_s: Range
    duration_s: Range | None = None
    rho: Range = Range(min=0.5, max=0.9)
    bias_deg: Range = Range(min=1.0, max=3.0)
    stuck_deg: Range = Range(min=-5.0, max=5.0)
    at: Literal["command", "surface"] = "command"


class WindDist(_Strict):
    """Steady horizontal wind: speed (m/s) drawn from ``speed_mps``, direction uniform."""

    speed_mps: Range


class TurbulenceDist(_Strict):
    """Dryden turbulence (JSBSim) with probability ``probability``: the mean wind at 20 ft
    (``w20_mps``, MIL-F-8785C's low-altitude intensities) drawn, ``severity`` fixed (1 = light)."""

    probability: Probability = 1.0
    w20_mps: Range
    severity: Annotated[int, Field(ge=1, le=7)] = 1


class EnvironmentDist(_Strict):
    wind: WindDist | None = None
    turbulence: TurbulenceDist | None = None


class UncertaintyDist(_Strict):
    """Plant uncertainty (never the controllers' model), with probability ``probability`` per draw:
    a level L drawn from ``level``, then per UAV a factor uniform in [1 - L, 1 + L] on the mass,
    each inertia entry and every aerodynamic derivative (flightsim.uncertainty.DERIVATIVES),
    written into the scenario as numbers."""

    probability: Probability = 1.0
    level: Range


class NetworkDist(_Strict):
    """Each graph edge, with probability ``link_probability``, gets a delay of ``delay_ticks`` ticks
    and a loss probability drawn from ``loss_probability`` (both directions)."""

    link_probability: Probability = 1.0
    delay_ticks: IntRange = IntRange(min=1, max=1)
    loss_probability: Range = Field(default_factory=_zero)


class Family(_Strict):
    """One family: the run's length and step, and the ranges of every drawn section."""

    description: str = ""
    duration_s: Annotated[float, Field(gt=0, allow_inf_nan=False)]
    dt_s: Annotated[float, Field(gt=0, le=0.05, allow_inf_nan=False)] = 0.002
    team: TeamDist
    initial: InitialDist
    reference: ReferenceDist
    faults: FaultDist | None = None
    environment: EnvironmentDist = EnvironmentDist()
    uncertainty: UncertaintyDist | None = None
    network: NetworkDist | None = None


class DistributionFile(_Strict):
    """A distribution file: the aircraft (the plant every draw flies), the controllers' nominal
    aircraft (``nominal_aircraft``: the airframe the controllers are given as their model, written
    into every draw's ``controller.nominal_aircraft``; none: the plant's own), its constraint bounds
    (fixed, not drawn: the aircraft's own, as data), and the families."""

    name: str
    description: str = ""
    aircraft: str
    nominal_aircraft: str | None = None
    constraints: Constraints
    families: dict[str, Family] = Field(min_length=1)


# -- checks ----------------------------------------------------------------------------------------


def _ranges(obj: Any, path: str):
    """Every Range / IntRange inside ``obj`` (a model), with its field path."""
    if isinstance(obj, Range | IntRange):
        yield path, obj
        return
    if isinstance(obj, BaseModel):
        for name in type(obj).model_fields:
            yield from _ranges(getattr(obj, name), f"{path}.{name}")


def _check(df: DistributionFile, src: str) -> list[str]:
    errs: list[str] = []

    def bad(path: str, msg: str) -> None:
        errs.append(f"{src}: {path}: {msg}")

    for key, name in (("aircraft", df.aircraft), ("nominal_aircraft", df.nominal_aircraft)):
        if name is None:
            continue
        try:
            aircraft_dir(name)
        except AircraftError as e:
            bad(key, str(e).split("; ", 1)[-1].replace("known:", "expected one of"))
    c = df.constraints
    for key in ("speed_mps.min", "speed_mps.max", "attitude_deg.phi", "attitude_deg.theta", "attitude_deg.psi",
                "rates_degps.p", "rates_degps.q", "rates_degps.r"):  # fmt: skip
        g, k = key.split(".")
        if isinstance(getattr(getattr(c, g), k), str):
            bad(f"constraints.{key}", "expected a number (a family's bounds are fixed, not expressions of t)")
    if errs:
        return errs
    for name, fam in df.families.items():
        p = f"families.{name}"
        if not name.replace("-", "").replace("_", "").isalnum():
            bad(p, "expected a family name of letters, digits, '-' and '_'")
        for path, r in _ranges(fam, p):
            if r.min > r.max:
                bad(path, f"expected min <= max, got min {r.min}, max {r.max}")
        if errs:
            continue
        _check_family(fam, c, p, bad)
    return errs


def _check_family(fam: Family, c: Constraints, p: str, bad: Any) -> None:
    t = fam.team
    if t.uavs.min < 1 or t.uavs.max > MAX_UAVS:
        bad(f"{p}.team.uavs", f"expected 1 <= min <= max <= {MAX_UAVS}, got {t.uavs.min}..{t.uavs.max}")
    if not t.topology:
        bad(f"{p}.team.topology", "expected at least one of chain, ring, star, random")
    if t.leaders.min < 1:
        bad(f"{p}.team.leaders.min", f"expected at least 1 (Assumption 1), got {t.leaders.min}")
    if t.spacing_m.min <= 0:
        bad(f"{p}.team.spacing_m.min", f"expected > 0 m, got {t.spacing_m.min}")
    if t.height_m.min <= 0:
        bad(f"{p}.team.height_m.min", f"expected a height above the ground (> 0 m), got {t.height_m.min}")
    ini = fam.initial
    vlo, vhi = float(c.speed_mps.min), float(c.speed_mps.max)
    for path, r in ((f"{p}.initial.speed_mps", ini.speed_mps), (f"{p}.reference.speed_mps", fam.reference.speed_mps)):
        if not (vlo < r.min and r.max < vhi):
            bad(path, f"expected a range inside ({vlo:g}, {vhi:g}) m/s (constraints.speed_mps), got "
                      f"{r.min:g}..{r.max:g}")  # fmt: skip
    for group, unit in (("attitude_deg", "deg"), ("rates_degps", "deg/s")):
        for k, r in getattr(ini, group):
            lim = float(getattr(getattr(c, group), k))
            if not max(abs(r.min), abs(r.max)) < lim:
                bad(f"{p}.initial.{group}.{k}", f"expected |{k}| < {lim:g} {unit} (constraints.{group}.{k}) over the "
                                                f"range, got {r.min:g}..{r.max:g}")  # fmt: skip
    ref = fam.reference
    if ref.steps.min < 0:
        bad(f"{p}.reference.steps.min", f"expected >= 0, got {ref.steps.min}")
    if ref.first_step_s.min <= 0 or ref.step_gap_s.min <= 0:
        bad(f"{p}.reference", "expected first_step_s.min > 0 and step_gap_s.min > 0")
    last = ref.first_step_s.max + max(ref.steps.max - 1, 0) * ref.step_gap_s.max
    if ref.steps.max > 0 and not last < fam.duration_s:
        bad(
            f"{p}.reference",
            f"the last step can come at {last:g} s, expected before duration_s = "
            f"{fam.duration_s:g} s (first_step_s.max + (steps.max - 1) * step_gap_s.max)",
        )
    rate = ref.prefilter.attitude_max_rate_degps
    biggest = max(abs(x) for r in (ref.heading_step_deg, ref.climb_deg, ref.bank_deg) for x in (r.min, r.max))
    biggest = max(biggest, 2 * max(abs(ref.climb_deg.min), abs(ref.climb_deg.max)))  # -5 -> +5 is a 10 deg step
    if ref.steps.max > 1 and biggest > 0 and (rate is None or biggest / rate > ref.step_gap_s.min - 1.0):
        bad(f"{p}.reference.prefilter.attitude_max_rate_degps", "expected a ramp rate at which the largest attitude "
            f"step ({biggest:g} deg) is done 1 s before the next step (step_gap_s.min = {ref.step_gap_s.min:g} s; "
            f"overlapping ramps add their rates), got {rate}")  # fmt: skip
    for k, lim in (("climb_deg", c.attitude_deg.theta), ("bank_deg", c.attitude_deg.phi)):
        r = getattr(ref, k)
        if not max(abs(r.min), abs(r.max)) < float(lim):
            bad(f"{p}.reference.{k}", f"expected a range inside the bound +-{float(lim):g} deg, got "
                                      f"{r.min:g}..{r.max:g}")  # fmt: skip
    hs = ref.heading_step_deg
    if ref.steps.max * max(abs(hs.min), abs(hs.max)) >= float(c.attitude_deg.psi):
        bad(f"{p}.reference.heading_step_deg", f"steps.max heading steps can reach the psi bound "
                                               f"{float(c.attitude_deg.psi):g} deg")  # fmt: skip
    f = fam.faults
    if f is not None:
        if f.count.min < 0:
            bad(f"{p}.faults.count.min", f"expected >= 0, got {f.count.min}")
        if not f.kinds:
            bad(f"{p}.faults.kinds", f"expected at least one kind: {', '.join(FAULT_KINDS)}")
        elif abs(sum(f.kinds.values()) - 1.0) > 1e-9:
            bad(f"{p}.faults.kinds", f"expected probabilities summing to 1, got {sum(f.kinds.values()):g}")
        if not f.channels and any(k != "thrust_loss" for k in f.kinds):
            bad(f"{p}.faults.channels", "expected at least one surface (aileron, elevator, rudder)")
        if not (0 <= f.rho.min and f.rho.max <= 1):
            bad(f"{p}.faults.rho", f"expected a range inside [0, 1], got {f.rho.min:g}..{f.rho.max:g}")
        if f.onset_s.min < 0 or not f.onset_s.max < fam.duration_s:
            bad(f"{p}.faults.onset_s", f"expected a range inside [0, duration_s = {fam.duration_s:g}) s")
        if f.duration_s is not None and f.duration_s.min <= 0:
            bad(f"{p}.faults.duration_s.min", f"expected > 0 s, got {f.duration_s.min}")
        if f.bias_deg.min < 0:
            bad(f"{p}.faults.bias_deg.min", "expected a magnitude >= 0 (the sign is drawn)")
    env = fam.environment
    if env.wind is not None and env.wind.speed_mps.min < 0:
        bad(f"{p}.environment.wind.speed_mps.min", "expected >= 0 m/s")
    if env.turbulence is not None and env.turbulence.w20_mps.min < 0:
        bad(f"{p}.environment.turbulence.w20_mps.min", "expected >= 0 m/s")
    u = fam.uncertainty
    if u is not None and not (0 <= u.level.min and u.level.max < 1):
        bad(f"{p}.uncertainty.level", f"expected a range inside [0, 1), got {u.level.min:g}..{u.level.max:g}")
    n = fam.network
    if n is not None:
        if n.delay_ticks.min < 1:
            bad(f"{p}.network.delay_ticks.min", "expected >= 1 (1 = the next tick, the ideal network)")
        if not (0 <= n.loss_probability.min and n.loss_probability.max <= 1):
            bad(f"{p}.network.loss_probability", "expected a range inside [0, 1]")


def parse_distribution(data: Any, source: str = "<distribution>") -> DistributionFile:
    """Validate parsed distribution YAML; raises :class:`DistributionError` with every problem."""
    return validate_data(data, source, DistributionFile, _check, DistributionError, "distribution")


@dataclass
class LoadedDistribution:
    """A validated distribution file, its path and text."""

    model: DistributionFile
    path: Path | None
    text: str

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()

    @property
    def source(self) -> str:
        return str(self.path) if self.path is not None else f"<{self.model.name}>"


def load_distribution(path: str | Path) -> LoadedDistribution:
    """Read and validate a distribution file."""
    p = Path(path)
    text, data = read_yaml(p, DistributionError)
    return LoadedDistribution(parse_distribution(data, str(p)), p, text)


# -- drawing ---------------------------------------------------------------------------------------

#: Why an uncertain plant is not flyable (a sentence), or None: f(airframe, speeds in m/s, altitude in m).
PlantCheck = Callable[[Airframe, Sequence[float], float], "str | None"]


def trim_check(af: Airframe, speeds_mps: Sequence[float], altitude_m: float) -> str | None:
    """The minimal physical check: a level trim (flightsim.trim) inside the actuator limits at every
    speed (the UAV's initial speed and the reference's speeds); on an airframe with a motor and
    propeller (``af.propulsion``) also a trim thrust no more than the propeller's steady full-throttle
    thrust at that speed and density (the thrust channel's limits are the controllers' view, not what
    the propeller gives: docs/airframe.md, "aerosonde-hifi")."""
    from flightsim.trim import TrimError, trim  # (deferred: scipy, off the drawing and the CLI's parser)

    rho = isa_density(altitude_m)
    for V in speeds_mps:
        try:
            tp = trim(af, V, rho)
        except TrimError as e:
            return str(e)
        if af.propulsion is not None:
            full = af.propulsion.motor.thrust_torque(1.0, V, rho)[0]
            if tp.thrust > full:
                return (f"{af.name}: level trim at V = {V} m/s needs {tp.thrust:.1f} N, more than the propeller's "
                        f"{full:.1f} N at full throttle (rho {rho:.4f} kg/m^3)")  # fmt: skip
    return None


def seed_sequence(family: str, seed: int, *stream: int) -> np.random.SeedSequence:
    """The seed sequence of draw ``seed`` of ``family`` (and of one of its streams): entropy
    (seed, the first 64 bits of sha256(family)), spawn key ``stream``. Nothing else enters."""
    word = int.from_bytes(hashlib.sha256(family.encode()).digest()[:8], "little")
    return np.random.SeedSequence([int(seed), word], spawn_key=tuple(stream))


def _rng(family: str, seed: int, section: str, *more: int) -> np.random.Generator:
    return np.random.default_rng(seed_sequence(family, seed, _STREAMS[section], *more))


def _u(rng: np.random.Generator, r: Range, nd: int = 3) -> float:
    return round(float(rng.uniform(r.min, r.max)) if r.max > r.min else float(r.min), nd)


def _i(rng: np.random.Generator, r: IntRange) -> int:
    return int(rng.integers(r.min, r.max + 1))


@dataclass
class Draw:
    """One drawn scenario: its data (an ordinary scenario mapping), the family, seed and the number
    of uncertain plants redrawn."""

    family: str
    seed: int
    data: dict[str, Any]
    redraws: int = 0

    def yaml(self) -> str:
        """The scenario file's text (floats as Python's shortest repr: the values round-trip exactly)."""
        head = f"# drawn from distribution family {self.family}, seed {self.seed} ({self.redraws} plant redraws)\n"
        return head + yaml.safe_dump(self.data, sort_keys=False)

    def write(self, path: str | Path) -> Path:
        p = Path(path)
        p.write_text(self.yaml())
        return p


def _graph(rng: np.random.Generator, kind: str, n: int, leaders: int) -> tuple[list[list[float]], list[float]]:
    A = [[0.0] * n for _ in range(n)]

    def edge(i: int, j: int, w: float = 1.0) -> None:
        A[i][j] = A[j][i] = w

    if kind == "chain" or (kind == "ring" and n < 3):
        for i in range(n - 1):
            edge(i, i + 1)
    elif kind == "ring":
        for i in range(n):
            edge(i, (i + 1) % n)
    elif kind == "star":
        for i in range(1, n):
            edge(0, i)
    else:  # random connected: a random spanning tree, then each other pair with probability 1/n
        order = [int(x) for x in rng.permutation(n)]
        for k in range(1, n):
            edge(order[k], order[int(rng.integers(k))], round(float(rng.uniform(0.5, 1.5)), 2))
        for i in range(n):
            for j in range(i + 1, n):
                w = round(float(rng.uniform(0.5, 1.5)), 2)
                if A[i][j] == 0.0 and rng.random() < 1.0 / n:
                    edge(i, j, w)
    h = [0.0] * n
    for i in rng.choice(n, size=min(leaders, n), replace=False):
        h[int(i)] = 1.0
    return A, h


def _faults(rng: np.random.Generator, f: FaultDist, n: int) -> list[dict[str, Any]]:
    out: list[dict[str, Any]] = []
    kinds = list(f.kinds)
    probs = np.array([f.kinds[k] for k in kinds])
    held: set[tuple[int, str]] = set()  # (uav, channel) already held at a value: one holding fault each
    for _ in range(_i(rng, f.count)):
        kind = kinds[int(rng.choice(len(kinds), p=probs / probs.sum()))]
        uav = int(rng.integers(1, n + 1))
        channel = "thrust" if kind == "thrust_loss" else f.channels[int(rng.integers(len(f.channels)))]
        start = _u(rng, f.onset_s, 2)
        fault: dict[str, Any] = {"uav": uav, "channel": channel, "kind": kind, "start_s": start}
        if f.duration_s is not None:
            fault["end_s"] = round(start + _u(rng, f.duration_s, 2), 2)
        if kind in ("loss_of_effectiveness", "thrust_loss"):
            fault["kind"] = "loss_of_effectiveness"
            fault["rho"] = _u(rng, f.rho)
        elif kind == "bias":
            fault["bias_deg"] = _u(rng, f.bias_deg) * (1.0 if rng.random() < 0.5 else -1.0)
        elif kind == "stuck":
            fault["value_deg"] = _u(rng, f.stuck_deg)
        elif kind == "hard_over":
            fault["sign"] = 1 if rng.random() < 0.5 else -1
        if kind in ("stuck", "lock_in_place", "float", "hard_over"):
            if (uav, channel) in held:  # a second holding fault on one channel contradicts the first
                continue
            held.add((uav, channel))
        if f.at != "command":
            fault["at"] = f.at
        out.append(fault)
    return out


def _uncertain_plant(
    rng: np.random.Generator, level: float, af: Airframe, speeds: Sequence[float], altitude_m: float,
    check: PlantCheck, where: str,
) -> tuple[dict[str, Any], int]:  # fmt: skip
    """One UAV's factors (the scenario's ``uavs[k].uncertainty`` block) and how many were redrawn."""
    why = ""
    for redraws in range(MAX_REDRAWS + 1):

        def f() -> float:
            return round(float(rng.uniform(1.0 - level, 1.0 + level)), 4)

        block = {"mass": f(), "inertia": {k: f() for k in ("Jx", "Jy", "Jz", "Jxz")},
                 "coefficients": {k: f() for k in DERIVATIVES}}  # fmt: skip
        factors = {"mass": block["mass"], **{f"inertia.{k}": v for k, v in block["inertia"].items()},
                   **{f"coefficients.{k}": v for k, v in block["coefficients"].items()}}  # fmt: skip
        try:
            plant = apply(af, factors)
        except ValueError as e:
            why = str(e)
            continue
        why = check(plant, speeds, altitude_m) or ""
        if not why:
            return block, redraws
    raise DistributionError(f"{where}: no physical plant in {MAX_REDRAWS + 1} draws at level {level:g}; last: {why}")


def draw_scenario(
    ld: LoadedDistribution,
    family: str,
    seed: int,
    *,
    controller: dict[str, Any] | None = None,
    plant: str | None = None,
    check: PlantCheck = trim_check,
) -> Draw:
    """Draw ``seed`` of ``family``: an ordinary scenario, validated (a draw that fails the scenario
    checks is a :class:`DistributionError` naming the file, family and seed). ``controller``: the
    scenario's ``controller`` block (default: none, the scenario default); ``plant``: its ``plant``."""
    df = ld.model
    if family not in df.families:
        known = ", ".join(df.families)
        raise DistributionError(f"{ld.source}: families: no family {family!r}; expected one of {known}")
    fam = df.families[family]
    where = f"{ld.source}: family {family}, seed {seed}"

    rng = _rng(family, seed, "team")
    t = fam.team
    n = _i(rng, t.uavs)
    kind = t.topology[int(rng.integers(len(t.topology)))]
    spacing = _u(rng, t.spacing_m, 1)
    height = _u(rng, t.height_m, 1)
    north = [_u(rng, Range(min=-t.north_jitter_m, max=t.north_jitter_m), 1) for _ in range(n)]
    A, h = _graph(rng, kind, n, _i(rng, t.leaders))

    rng = _rng(family, seed, "reference")
    ref = fam.reference
    V0 = _u(rng, ref.speed_mps, 2)
    segs = [{"start_s": 0.0, "speed_mps": V0, "attitude_deg": {"phi": 0.0, "theta": 0.0, "psi": 0.0}}]
    t_step, psi = _u(rng, ref.first_step_s, 2), 0.0
    for _ in range(_i(rng, ref.steps)):
        psi = round(psi + _u(rng, ref.heading_step_deg, 2), 2)
        att = {"phi": _u(rng, ref.bank_deg, 2), "theta": _u(rng, ref.climb_deg, 2), "psi": psi}
        segs.append({"start_s": t_step, "speed_mps": _u(rng, ref.speed_mps, 2), "attitude_deg": att})
        t_step = round(t_step + _u(rng, ref.step_gap_s, 2), 2)

    rng = _rng(family, seed, "initial")
    ini = fam.initial
    uavs = []
    for k in range(n):
        a, w = ini.attitude_deg, ini.rates_degps
        uavs.append({"name": f"uav{k + 1}", "initial": {
            "position_m": {"north": north[k], "east": round(spacing * k, 1), "height": height},
            "speed_mps": _u(rng, ini.speed_mps, 2),
            "attitude_deg": {"phi": _u(rng, a.phi, 2), "theta": _u(rng, a.theta, 2), "psi": _u(rng, a.psi, 2)},
            "rates_degps": {"p": _u(rng, w.p, 2), "q": _u(rng, w.q, 2), "r": _u(rng, w.r, 2)},
        }})  # fmt: skip

    data: dict[str, Any] = {
        "name": f"{df.name}-{family}-{seed}",
        "description": f"drawn from {df.name}, family {family}, seed {seed}",
        "aircraft": df.aircraft,
        "duration_s": fam.duration_s,
        "dt_s": fam.dt_s,
        "seed": int(_rng(family, seed, "seed").integers(0, 2**31)),
        "uavs": uavs,
        "graph": {"adjacency": A, "leader": h},
        "reference": {"prefilter": fam.reference.prefilter.model_dump(exclude_none=True), "segments": segs},
        "constraints": df.constraints.model_dump(),
    }
    if plant is not None:
        data["plant"] = plant
    if df.nominal_aircraft is not None:  # the controllers' model (the plant stays df.aircraft)
        data["controller"] = {"nominal_aircraft": df.nominal_aircraft}

    env = fam.environment
    rng = _rng(family, seed, "environment")
    environment: dict[str, Any] = {}
    if env.wind is not None:
        ws, heading = _u(rng, env.wind.speed_mps, 2), float(rng.uniform(0.0, 2.0 * math.pi))
        environment["wind_ned_mps"] = [round(ws * math.cos(heading), 3), round(ws * math.sin(heading), 3), 0.0]
    if env.turbulence is not None and rng.random() < env.turbulence.probability:
        tb = env.turbulence
        environment["turbulence"] = {"model": "dryden", "wind_speed_at_6m_mps": _u(rng, tb.w20_mps, 2),
                                     "severity": tb.severity}  # fmt: skip
    if environment:
        data["environment"] = environment

    if fam.faults is not None:
        faults = _faults(_rng(family, seed, "faults"), fam.faults, n)
        if faults:
            data["faults"] = faults

    if fam.network is not None:
        rng = _rng(family, seed, "network")
        links = []
        for i in range(n):
            for j in range(i + 1, n):
                if A[i][j] > 0 and rng.random() < fam.network.link_probability:
                    links.append({"between": [i + 1, j + 1], "delay_ticks": _i(rng, fam.network.delay_ticks),
                                  "loss_probability": _u(rng, fam.network.loss_probability, 4)})  # fmt: skip
        if links:
            data["network"] = {"links": links}

    redraws = 0
    u = fam.uncertainty
    if u is not None:
        rng = _rng(family, seed, "uncertainty")
        if rng.random() < u.probability:
            level = _u(rng, u.level, 3)
            af = load_airframe(df.aircraft)
            speeds = [s["speed_mps"] for s in segs]
            for k, uav in enumerate(uavs):
                ini_k = uav["initial"]
                block, r = _uncertain_plant(
                    _rng(family, seed, "uncertainty", k + 1), level, af, [ini_k["speed_mps"], *speeds],
                    height, check, f"{where}: uavs[{k}]",
                )  # fmt: skip
                uav["uncertainty"] = block
                redraws += r
    if controller is not None:
        data = with_controller(data, controller, where)
    try:
        parse_scenario(data, f"{where} (drawn scenario)")
    except ScenarioError as e:
        raise DistributionError(str(e)) from None
    return Draw(family, seed, data, redraws)


def with_controller(data: dict[str, Any], controller: dict[str, Any], where: str = "drawn scenario") -> dict[str, Any]:
    """A drawn scenario's data with its ``controller`` block set (after ``plant``, else after
    ``constraints``: where :func:`draw_scenario` puts it, so the text is the same either way). The
    draw's ``controller.nominal_aircraft`` (the distribution file's) is kept, after ``name``; a block
    naming another nominal aircraft is a :class:`DistributionError` (``where`` names the draw)."""
    nominal = (data.get("controller") or {}).get("nominal_aircraft")
    block = copy.deepcopy(controller)
    if nominal is not None:
        own = block.get("nominal_aircraft", nominal)
        if own != nominal:
            raise DistributionError(f"{where}: controller.nominal_aircraft: the distribution file's controllers fly "
                                    f"the nominal {nominal!r}, got {own!r}")  # fmt: skip
        head = {"name": block.pop("name")} if "name" in block else {}
        block.pop("nominal_aircraft", None)
        block = {**head, "nominal_aircraft": nominal, **block}
    after = "plant" if "plant" in data else "constraints"
    out: dict[str, Any] = {}
    for k, v in data.items():
        if k != "controller":
            out[k] = v
        if k == after:
            out["controller"] = block
    return out
