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
from typing import Protocol

from flightsim.airframe import CHANNELS
from flightsim.plants.base import IDENTITY_EFFECTS, ChannelEffects, Command, State

#: Kinds that hold the channel at a value (rho = 0): at most one per channel at a time.
HOLDING_KINDS = frozenset({"stuck", "lock_in_place", "hard_over", "float"})
KINDS = ("loss_of_effectiveness", "bias", *sorted(HOLDING_KINDS))
PLACEMENTS = ("command", "surface")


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
        if self.kind not in KINDS:
            raise ValueError(f"unknown fault kind {self.kind!r}; expected one of {KINDS}")
        if self.at not in PLACEMENTS:
            raise ValueError(f"unknown placement {self.at!r}; expected one of {PLACEMENTS}")
        if self.kind == "float" and self.channel == "thrust":
            raise ValueError("float applies to control surfaces, not thrust")

    def is_active(self, t: float) -> bool:
        return self.start_s < t <= self.end_s

    def weight(self, t: float) -> float:
        """Ramp weight in [0, 1] at t inside the window (1 without a ramp)."""
        if self.ramp_s <= 0.0:
            return 1.0
        return min(1.0, (t - self.start_s) / self.ramp_s)


class ActuatorFaults:
    """The faults of one UAV (module docstring). ``limits`` maps each channel to its position
    limits (lo, hi) in N or rad (hard-over goes there). Holds one value per lock-in-place fault,
    taken at its onset."""

    identity = False

    def __init__(self, faults: list[ChannelFault], limits: dict[str, tuple[float, float]] | None = None) -> None:
        self.faults = list(faults)
        self.limits = dict(limits or {})
        if any(f.kind == "hard_over" for f in self.faults) and not all(ch in self.limits for ch in CHANNELS):
            raise ValueError("hard_over faults need the channel limits")
        self._idx = [CHANNELS.index(f.channel) for f in self.faults]
        self._held: dict[int, float] = {}

    def _target(self, k: int, f: ChannelFault, position: Command, state: State) -> tuple[float, float]:
        """The fault's own map (rho, bias) before any ramp."""
        kind = f.kind
        if kind == "loss_of_effectiveness":
            return f.rho, 0.0
        if kind == "bias":
            return 1.0, f.bias
        if kind == "stuck":
            return 0.0, f.value
        if kind == "lock_in_place":
            held = self._held.get(k)
            if held is None:
                held = self._held[k] = getattr(position, f.channel)
            return 0.0, held
        if kind == "hard_over":
            lo, hi = self.limits[f.channel]
            return 0.0, hi if f.sign > 0 else lo
        # float: the zero-hinge-moment angle in the free stream (module docstring)
        if f.channel == "elevator":
            return 0.0, -state.alpha
        if f.channel == "rudder":
            return 0.0, state.beta
        return 0.0, 0.0

    def effects(self, t: float, position: Command, state: State) -> FaultEffects:
        stages: dict[str, list[tuple[float, float]]] | None = None
        for k, f in enumerate(self.faults):
            if not f.is_active(t):
                self._held.pop(k, None)
                continue
            if stages is None:
                stages = {"command": list(IDENTITY_EFFECTS), "surface": list(IDENTITY_EFFECTS)}
            r, b = self._target(k, f, position, state)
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
