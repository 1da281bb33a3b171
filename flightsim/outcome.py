"""How a run ends: the end reasons, the run's result, and the state check that ends a run whose state
has no meaning any more (non-finite, diverged, below the ground)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

from flightsim.plants.base import State

#: A state beyond these is "diverged" (the models are meaningless there): airspeed in m/s, body rate
#: in rad/s.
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


def check_state(s: State) -> tuple[EndReason, str] | None:
    """Why state ``s`` ends a run (non-finite, diverged past DIVERGED_SPEED_MPS or
    DIVERGED_RATE_RADPS, at or below the ground h <= 0), with a message; None when nothing is wrong."""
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
