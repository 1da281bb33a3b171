"""Actuator faults per (12) and (16): on each channel, output = rho * input + bias.

Every fault kind is an affine map of the channel's signal, the form of the paper's (12)
T_x = rho_T T_x0 + T_xf and (16) delta_m = rho_m delta_m0 + delta_mf:

=====================  ==============================  ==========================================
kind                   (rho, bias)                     meaning
=====================  ==============================  ==========================================
loss_of_effectiveness  (rho, 0)                        case 2: partial loss, 0 <= rho <= 1
bias                   (1, b)                          case 3: an offset
stuck                  (0, value)                      case 4: held at a given value
lock_in_place          (0, position at onset)          case 4 with the value the channel had when
                                                       the fault began (the last ``/uav{i}/actuator``)
hard_over              (0, limit)                      case 4 at the channel's position limit
                                                       (``sign`` +1: upper, -1: lower)
float                  (0, floating angle)             case 4 at the angle a free surface takes
                                                       in the flow (below); surfaces only
=====================  ==============================  ==========================================

Each kind is a :class:`FaultKind` subclass registered in :data:`FAULT_KINDS`, the one table every other
module asks (the scenario's schema and checks, the ``/events`` text, a sweep row's severity); a new
kind is one class (docs/adding-a-fault-kind.md).

Float. A surface disconnected from its actuator turns to zero hinge moment. The airframe data have
no hinge-moment coefficients, so the model is the zero-hinge-moment limit of a surface with no
aerodynamic balance: it aligns with the local flow, i.e. it trails at zero local angle of attack.
Ignoring downwash, sidewash and the tail-arm rate terms, the local flow at the tail is the
free-stream one: elevator = -alpha (trailing edge up under a positive alpha), rudder = +beta
(positive beta blows the trailing edge left, the positive rudder sign of
:class:`~flightsim.plants.base.Command`). Both ailerons float up by the same angle, which the
differential aileron of the model does not see: aileron = 0. The angle is taken from the state at
the start of the tick and held over it.

Windows are (start_s, end_s] as in the paper. An optional ramp blends a fault in linearly over
``ramp_s`` from its onset: with w = min(1, (t - start_s) / ramp_s) the map is
(1 + w (rho - 1), w bias), so rho and bias ramp from the healthy (1, 0) to their values (for the
kinds that hold a value, the output moves linearly from the input to the held value).

Placement. ``at: command`` (default) acts on the command before the actuator, so the actuator's
lag and rate limit still shape the result (``/uav{i}/applied``); ``at: surface`` acts on the
actuator output that reaches the airframe (``/uav{i}/actuator``), where the result is clipped to
the channel's position limits (a surface cannot pass its stops).

Order. Faults on one channel and placement compose in list order, each acting on the output of
the previous one: (rho2, b2) after (rho1, b1) is (rho2 rho1, rho2 b1 + b2). A kind that holds a
value (rho = 0) therefore overrides whatever came before it in the list. Command faults act before
the actuator, surface faults after it. Two value-holding faults on one channel at one time are
rejected at validation (flightsim.scenario).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar, Protocol

from flightsim.airframe import CHANNELS
from flightsim.plants.base import IDENTITY_EFFECTS, ChannelEffects, Command, State
from flightsim.registry import Registry

PLACEMENTS = ("command", "surface")
#: The scenario parameters a fault kind may read (:attr:`FaultKind.params`): ``rho`` (0..1), ``bias``
#: and ``value`` (``bias_deg``/``value_deg`` on a surface, ``bias_N``/``value_N`` on thrust), ``sign``
#: (+1, -1). Each is a field of the scenario's ``faults[k]`` (flightsim.scenario.Fault).
PARAMS = ("rho", "bias", "value", "sign")


@dataclass(frozen=True, slots=True)
class FaultEffects:
    """The faults of one UAV at one instant: per channel (thrust, aileron, elevator, rudder) the
    map (rho, bias) at the command (before the actuator) and at the surface (after it).
    Bias in N for thrust, rad for surfaces."""

    command: ChannelEffects = IDENTITY_EFFECTS
    surface: ChannelEffects = IDENTITY_EFFECTS

    def apply_command(self, command: Command) -> Command:
        """The command as it enters the actuators (the same object when no command fault acts)."""
        e = self.command
        if e is IDENTITY_EFFECTS:
            return command
        (r0, b0), (r1, b1), (r2, b2), (r3, b3) = e
        return Command(
            r0 * command.thrust + b0, r1 * command.aileron + b1, r2 * command.elevator + b2, r3 * command.rudder + b3
        )

    def record(self) -> dict[str, float]:
        """The ``/uav{i}/fault`` fields (without t): per channel and placement rho, bias and the
        stuck value (= bias when rho = 0; the key is left out otherwise, flightsim.log.contract)."""
        out: dict[str, float] = {}
        for prefix, eff in (("", self.command), ("surface_", self.surface)):
            for ch, (r, b) in zip(CHANNELS, eff):
                out[f"{ch}_{prefix}rho"] = r
                out[f"{ch}_{prefix}bias"] = b
                if r == 0.0:
                    out[f"{ch}_{prefix}stuck"] = b
        return out


NO_FAULT_EFFECTS = FaultEffects()


class FaultModel(Protocol):
    """Faults of one UAV. ``effects(t, position, state)`` gives the maps in force at time t (s);
    ``position`` is the channel positions that reached the airframe over the last tick (the last
    ``/uav{i}/actuator``; lock-in-place holds it), ``state`` the UAV's state at t (float reads its
    flow angles). ``identity``: True for a model whose maps are the identity at every t, whatever
    the position and state (the loop then applies no map and reads no actuator position)."""

    identity: bool = False

    def effects(self, t: float, position: Command, state: State) -> FaultEffects: ...


class NoFault:
    """Do-nothing default: every map is the identity."""

    identity = True

    def effects(self, t: float, position: Command, state: State) -> FaultEffects:
        return NO_FAULT_EFFECTS


class FaultKind:
    """One fault kind: its scenario parameters, its map (rho, bias) of the channel (:meth:`target`), its
    ``/events`` text (:meth:`describe`) and its severity in a sweep's rows (:meth:`severity`).

    A kind is registered in :data:`FAULT_KINDS` (``@register_fault_kind("name")``, or a user's package
    under the entry-point group ``flightsim.fault_kinds``); the scenario's ``faults[k].kind`` accepts the
    registered names, the scenario's checks read ``params``/``required``/``holds``/``surfaces_only``, the
    loop calls :meth:`target` through :class:`ActuatorFaults`, and ``/uav{i}/fault`` records the
    composed map (docs/adding-a-fault-kind.md). An instance is made per fault of a run, so a kind that
    remembers something (lock-in-place's position at onset) keeps it on ``self``.

    Class attributes: ``doc`` (one line: the map and its meaning); ``params`` (of :data:`PARAMS`, the
    scenario fields it reads; any other set is refused); ``required`` (of ``params``, those that must
    be set -> the hint after "required for kind ..."); ``holds`` (its rho is 0: at most one holding
    kind per channel at a time); ``surfaces_only`` (refused on thrust); ``needs_limits`` (it reads the
    channel's position limits, ``self.limits``); ``stateful`` (:meth:`leave` is called on every tick the
    fault is not in force)."""

    name: ClassVar[str] = ""
    doc: ClassVar[str] = ""
    params: ClassVar[tuple[str, ...]] = ()
    required: ClassVar[dict[str, str]] = {}
    holds: ClassVar[bool] = False
    surfaces_only: ClassVar[bool] = False
    needs_limits: ClassVar[bool] = False
    stateful: ClassVar[bool] = False

    def __init__(self, fault: ChannelFault, limits: dict[str, tuple[float, float]]) -> None:
        self.fault = fault
        self.limits = limits

    def target(self, position: Command, state: State) -> tuple[float, float]:
        """The fault's own map (rho, bias) at this tick, before any ramp (bias in N or rad)."""
        raise NotImplementedError

    def leave(self) -> None:
        """Called on a tick the fault is not in force (only when ``stateful``): forget what the last
        window held."""

    @classmethod
    def describe(cls, spec: Any, unit: str) -> str:
        """The ``/events`` text of a scenario fault ``spec`` (flightsim.scenario.Fault, degrees or N as
        ``unit``, ``"deg"`` or ``"N"``), before its placement and ramp. Default: the kind's name."""
        return cls.name

    @classmethod
    def severity(cls, spec: Any) -> float:
        """A sweep row's ``fault.severity`` of a scenario fault: 1 - rho of its map (default: 1 for a
        holding kind, 0 for one that does not scale the channel)."""
        return 1.0 if cls.holds else 0.0


def _kind_problem(obj: object) -> str | None:
    if not (isinstance(obj, type) and issubclass(obj, FaultKind)):
        return f"{getattr(obj, '__qualname__', obj)!r} is not a flightsim.faults.FaultKind subclass"
    bad = set(obj.params) - set(PARAMS) or set(obj.required) - set(obj.params)
    if bad:
        return f"params and required: expected names of {PARAMS} (required among params), got {sorted(bad)}"
    return None


#: The fault kinds: name -> :class:`FaultKind` subclass, in registration order (the shipped ones below).
FAULT_KINDS: Registry[type[FaultKind]] = Registry("fault kind", "flightsim.fault_kinds", _kind_problem)


def register_fault_kind(name: str):
    """Class decorator: register a :class:`FaultKind` subclass as ``name`` (sets its ``name``)."""

    def deco(cls: type[FaultKind]) -> type[FaultKind]:
        cls.name = name
        return FAULT_KINDS.register(name, cls)

    return deco


def fault_kind(name: str) -> type[FaultKind]:
    """The kind registered as ``name`` (KeyError names the known ones)."""
    return FAULT_KINDS.get(name)


def holding_kinds() -> tuple[str, ...]:
    """The kinds that hold a channel at a value (rho = 0), in registration order."""
    return tuple(n for n, k in FAULT_KINDS.items() if k.holds)


@register_fault_kind("loss_of_effectiveness")
class LossOfEffectiveness(FaultKind):
    doc = "(rho, 0): case 2, partial loss, 0 <= rho <= 1"
    params = ("rho",)

    def target(self, position: Command, state: State) -> tuple[float, float]:
        return self.fault.rho, 0.0

    @classmethod
    def describe(cls, spec: Any, unit: str) -> str:
        return f"loss_of_effectiveness rho {spec.rho:g}"

    @classmethod
    def severity(cls, spec: Any) -> float:
        return 1.0 - spec.rho


@register_fault_kind("bias")
class Bias(FaultKind):
    doc = "(1, b): case 3, an offset"
    params = ("bias",)
    required = {"bias": ""}

    def target(self, position: Command, state: State) -> tuple[float, float]:
        return 1.0, self.fault.bias

    @classmethod
    def describe(cls, spec: Any, unit: str) -> str:
        return f"bias {getattr(spec, f'bias_{unit}'):g} {unit}"


@register_fault_kind("stuck")
class Stuck(FaultKind):
    doc = "(0, value): case 4, held at a given value"
    params = ("value",)
    required = {"value": ""}
    holds = True

    def target(self, position: Command, state: State) -> tuple[float, float]:
        return 0.0, self.fault.value

    @classmethod
    def describe(cls, spec: Any, unit: str) -> str:
        return f"stuck at {getattr(spec, f'value_{unit}'):g} {unit}"


@register_fault_kind("lock_in_place")
class LockInPlace(FaultKind):
    doc = "(0, position at onset): case 4 with the value the channel had when the fault began"
    holds = True
    stateful = True

    def __init__(self, fault: ChannelFault, limits: dict[str, tuple[float, float]]) -> None:
        super().__init__(fault, limits)
        self.held: float | None = None

    def target(self, position: Command, state: State) -> tuple[float, float]:
        if self.held is None:
            self.held = getattr(position, self.fault.channel)
        return 0.0, self.held

    def leave(self) -> None:
        self.held = None


@register_fault_kind("hard_over")
class HardOver(FaultKind):
    doc = "(0, limit): case 4 at the channel's position limit (sign +1: upper, -1: lower)"
    params = ("sign",)
    required = {"sign": ": 1 (to the upper limit) or -1 (to the lower limit)"}
    holds = True
    needs_limits = True

    def target(self, position: Command, state: State) -> tuple[float, float]:
        lo, hi = self.limits[self.fault.channel]
        return 0.0, hi if self.fault.sign > 0 else lo

    @classmethod
    def describe(cls, spec: Any, unit: str) -> str:
        return f"hard_over to the {'upper' if spec.sign > 0 else 'lower'} limit"


@register_fault_kind("float")
class Float(FaultKind):
    doc = "(0, floating angle): case 4 at the angle a free surface takes in the flow; surfaces only"
    holds = True
    surfaces_only = True

    def target(self, position: Command, state: State) -> tuple[float, float]:
        # the zero-hinge-moment angle in the free stream (module docstring)
        ch = self.fault.channel
        if ch == "elevator":
            return 0.0, -state.alpha
        if ch == "rudder":
            return 0.0, state.beta
        return 0.0, 0.0


@dataclass(frozen=True, slots=True)
class ChannelFault:
    """One fault on one channel (module docstring). Values in SI: N for thrust, rad for surfaces.

    ``rho`` for loss_of_effectiveness, ``bias`` for bias, ``value`` for stuck, ``sign`` (+1, -1)
    for hard_over, ``ramp_s`` (s, 0 = a step) for every kind, ``at`` ``command`` or ``surface``.
    """

    channel: str
    kind: str
    start_s: float
    end_s: float
    rho: float = 1.0
    bias: float = 0.0
    value: float = 0.0
    sign: int = 1
    ramp_s: float = 0.0
    at: str = "command"

    def __post_init__(self) -> None:
        if self.channel not in CHANNELS:
            raise ValueError(f"unknown channel {self.channel!r}; expected one of {CHANNELS}")
        if self.kind not in FAULT_KINDS:
            raise ValueError(f"unknown fault kind {self.kind!r}; expected one of {FAULT_KINDS.names()}")
        if self.at not in PLACEMENTS:
            raise ValueError(f"unknown placement {self.at!r}; expected one of {PLACEMENTS}")
        if self.channel == "thrust" and fault_kind(self.kind).surfaces_only:
            raise ValueError(f"{self.kind} applies to control surfaces, not thrust")

    def is_active(self, t: float) -> bool:
        return self.start_s < t <= self.end_s

    def weight(self, t: float) -> float:
        """Ramp weight in [0, 1] at t inside the window (1 without a ramp)."""
        if self.ramp_s <= 0.0:
            return 1.0
        return min(1.0, (t - self.start_s) / self.ramp_s)


class ActuatorFaults:
    """The faults of one UAV (module docstring). ``limits`` maps each channel to its position
    limits (lo, hi) in N or rad (hard-over goes there). Each fault's map comes from an instance of its
    kind (:data:`FAULT_KINDS`), which holds what the kind remembers (lock-in-place's position at onset)."""

    identity = False

    def __init__(self, faults: list[ChannelFault], limits: dict[str, tuple[float, float]] | None = None) -> None:
        self.faults = list(faults)
        self.limits = dict(limits or {})
        kinds = [fault_kind(f.kind) for f in self.faults]
        for f, kind in zip(self.faults, kinds):
            if kind.needs_limits and not all(ch in self.limits for ch in CHANNELS):
                raise ValueError(f"{f.kind} faults need the channel limits")
        self._idx = [CHANNELS.index(f.channel) for f in self.faults]
        self._kinds = [kind(f, self.limits) for f, kind in zip(self.faults, kinds)]
        self._stateful = [kind.stateful for kind in kinds]

    def effects(self, t: float, position: Command, state: State) -> FaultEffects:
        stages: dict[str, list[tuple[float, float]]] | None = None
        for k, f in enumerate(self.faults):
            if not f.is_active(t):
                if self._stateful[k]:
                    self._kinds[k].leave()
                continue
            if stages is None:
                stages = {"command": list(IDENTITY_EFFECTS), "surface": list(IDENTITY_EFFECTS)}
            r, b = self._kinds[k].target(position, state)
            w = f.weight(t)
            if w < 1.0:
                r, b = 1.0 + w * (r - 1.0), w * b
            eff = stages[f.at]
            c = self._idx[k]
            R, B = eff[c]
            eff[c] = (r * R, r * B + b)
        if stages is None:
            return NO_FAULT_EFFECTS
        cmd, srf = tuple(stages["command"]), tuple(stages["surface"])
        return FaultEffects(
            IDENTITY_EFFECTS if cmd == IDENTITY_EFFECTS else cmd,  # type: ignore[arg-type]
            IDENTITY_EFFECTS if srf == IDENTITY_EFFECTS else srf,  # type: ignore[arg-type]
        )

    def apply(self, t: float, command: Command, position: Command | None = None, state: State | None = None) -> Command:
        """Convenience: the command after the command-placed faults at t (``position`` defaults to
        the command itself; ``state`` is needed only by float)."""
        return self.effects(t, position or command, state).apply_command(command)  # type: ignore[arg-type]
