"""External disturbances d_v and d_w of (2) and (4) as time-windowed expressions of t."""

from __future__ import annotations

from collections.abc import Callable
from typing import Protocol

from flightsim.plants.base import ZERO_DISTURBANCE, Disturbance


class DisturbanceModel(Protocol):
    def sample(self, t: float) -> Disturbance:
        """d_v (m/s^2, body) and d_w (rad/s^2, body) at time t (s)."""
        ...


class NoDisturbance:
    """Do-nothing default."""

    def sample(self, t: float) -> Disturbance:
        return ZERO_DISTURBANCE


class WindowedDisturbance:
    """A sum of terms, each (start_s, end_s, f) with ``f(t) = (dv_x, dv_y, dv_z, dw_x, dw_y, dw_z)``
    (one compiled function per term, flightsim.expressions.parse_expressions), active on (start, end].
    Each component is 0.0 plus the active terms' values, added in term order."""

    def __init__(self, terms: list[tuple[float, float, Callable[[float], tuple[float, ...]]]]) -> None:
        self.terms = terms
        self._single = terms[0] if len(terms) == 1 else None

    def sample(self, t: float) -> Disturbance:
        single = self._single
        if single is not None:  # the common case, written out
            t0, t1, f = single
            if not t0 < t <= t1:
                return ZERO_DISTURBANCE
            a0, a1, a2, a3, a4, a5 = f(t)
            return Disturbance((0.0 + a0, 0.0 + a1, 0.0 + a2), (0.0 + a3, 0.0 + a4, 0.0 + a5))
        acc = None
        for t0, t1, f in self.terms:
            if t0 < t <= t1:
                acc = [0.0 + x for x in f(t)] if acc is None else [a + x for a, x in zip(acc, f(t))]
        if acc is None:
            return ZERO_DISTURBANCE
        return Disturbance((acc[0], acc[1], acc[2]), (acc[3], acc[4], acc[5]))
