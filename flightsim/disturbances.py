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
    """A sum of terms, each (start_s, end_s, dv functions, dw functions), active on (start, end]."""

    def __init__(
        self,
        terms: list[tuple[float, float, tuple[Callable[[float], float], ...], tuple[Callable[[float], float], ...]]],
    ) -> None:
        self.terms = terms

    def sample(self, t: float) -> Disturbance:
        dv = [0.0, 0.0, 0.0]
        dw = [0.0, 0.0, 0.0]
        any_on = False
        for t0, t1, fv, fw in self.terms:
            if t0 < t <= t1:
                any_on = True
                for k in range(3):
                    dv[k] += fv[k](t)
                    dw[k] += fw[k](t)
        if not any_on:
            return ZERO_DISTURBANCE
        return Disturbance((dv[0], dv[1], dv[2]), (dw[0], dw[1], dw[2]))
