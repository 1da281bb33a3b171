"""Discrete actuator model of the analytic plant: command limit, first-order lag, rate limit,
position limit.

The command is first limited to the actuator's range, as a servo's input is (JSBSim: a
``<pure_gain>`` with ``<clipto>`` before the ``<actuator>``). Then it follows the order and
discretisation of JSBSim's ``<actuator>`` component (FGActuator: lag with the Tustin transform, then
rate limit, then clip), so the two plants see the same actuator. Without the command limit the lag
and rate-limiter states wind up beyond the clip: a command far beyond the limit would hold the
output at the limit for seconds after it reversed.
"""

from __future__ import annotations

from flightsim.airframe import CHANNELS, Actuator, Airframe


class ActuatorChannel:
    """One actuator. ``update(x)`` takes the command at time t and returns the output for [t, t+dt)."""

    __slots__ = ("ca", "cb", "rate_dt", "lo", "hi", "prev_in", "prev_lag", "prev_rl", "out", "saturated")

    def __init__(self, spec: Actuator, dt: float) -> None:
        k = dt * spec.bandwidth_radps
        self.ca = k / (2.0 + k)
        self.cb = (2.0 - k) / (2.0 + k)
        self.rate_dt = spec.rate_limit * dt
        self.lo, self.hi = spec.lo, spec.hi
        self.reset(0.0)

    def reset(self, value: float) -> None:
        """Start at rest at ``value`` (clipped into the limits)."""
        v = min(max(value, self.lo), self.hi)
        self.prev_in = v
        self.prev_lag = v
        self.prev_rl = v
        self.out = v
        self.saturated = False

    def update(self, command: float) -> float:
        limited = command > self.hi or command < self.lo
        command = min(max(command, self.lo), self.hi)  # command limit (no wind-up)
        lag = self.ca * (command + self.prev_in) + self.cb * self.prev_lag
        self.prev_in = command
        self.prev_lag = lag
        # rate limit against the previous rate-limiter output (before the clip, as JSBSim does)
        y = lag
        d = y - self.prev_rl
        if d > self.rate_dt:
            y = self.prev_rl + self.rate_dt
        elif d < -self.rate_dt:
            y = self.prev_rl - self.rate_dt
        self.prev_rl = y
        sat = False
        if y > self.hi:
            y, sat = self.hi, True
        elif y < self.lo:
            y, sat = self.lo, True
        self.out = y
        self.saturated = sat or limited  # commanded beyond the range, or the output at a limit
        return y


def make_channels(af: Airframe, dt: float) -> dict[str, ActuatorChannel]:
    """One :class:`ActuatorChannel` per channel (thrust, aileron, elevator, rudder)."""
    return {ch: ActuatorChannel(af.actuators[ch], dt) for ch in CHANNELS}
