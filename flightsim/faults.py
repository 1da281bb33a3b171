"""Actuator faults per (12) and (16): applied = rho * command + bias, or stuck at a value.

A fault model maps the controller's command at time t to what enters the actuators. Windows are
(start_s, end_s] as in the paper. Several faults on one channel combine in list order, each acting
on the output of the previous one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

from flightsim.plants.base import Command

_CH = ("thrust", "aileron", "elevator", "rudder")


class FaultModel(Protocol):
    def apply(self, t: float, command: Command) -> Command: ...

    def active(self, t: float) -> dict[str, dict[str, float]]:
        """Per faulted channel: its current rho, bias and stuck value (for the log)."""
        ...


class NoFault:
    """Do-nothing default: applied = command."""

    def apply(self, t: float, command: Command) -> Command:
        return command

    def active(self, t: float) -> dict[str, dict[str, float]]:
        return {}


@dataclass(frozen=True, slots=True)
class ChannelFault:
    """One fault on one channel. Values in SI (N for thrust, rad for surfaces)."""

    channel: str
    kind: str  # loss_of_effectiveness | bias | stuck
    start_s: float
    end_s: float
    rho: float = 1.0
    bias: float = 0.0
    value: float = 0.0

    def is_active(self, t: float) -> bool:
        return self.start_s < t <= self.end_s

    def __call__(self, x: float) -> float:
        if self.kind == "loss_of_effectiveness":
            return self.rho * x
        if self.kind == "bias":
            return x + self.bias
        return self.value  # stuck: rho = 0, T_f = value (case 4)


class ActuatorFaults:
    """The faults of one UAV (see module docstring)."""

    def __init__(self, faults: list[ChannelFault]) -> None:
        self.faults = list(faults)

    def apply(self, t: float, command: Command) -> Command:
        vals = [command.thrust, command.aileron, command.elevator, command.rudder]
        touched = False
        for f in self.faults:
            if f.is_active(t):
                k = _CH.index(f.channel)
                vals[k] = f(vals[k])
                touched = True
        return Command(*vals) if touched else command

    def active(self, t: float) -> dict[str, dict[str, float]]:
        out: dict[str, dict[str, float]] = {}
        for f in self.faults:
            if f.is_active(t):
                d = out.setdefault(f.channel, {"rho": 1.0, "bias": 0.0, "stuck": math.nan})
                if f.kind == "loss_of_effectiveness":
                    d["rho"] *= f.rho
                elif f.kind == "bias":
                    d["bias"] += f.bias
                else:
                    d["rho"], d["bias"], d["stuck"] = 0.0, 0.0, f.value
        return out
