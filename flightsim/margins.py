"""The constraint margins of a state: each constrained quantity's distance to its bound (SI: m/s, rad,
rad/s; > 0 inside) and the smallest normalised one (1 at the centre, <= 0 breached), as the
``/uav{i}/margins`` record (docs/scenarios.md) and as the loop's per-UAV-step check."""

from __future__ import annotations

import math
from collections.abc import Callable

from flightsim.control import Bounds
from flightsim.outcome import DIVERGED_RATE_RADPS, DIVERGED_SPEED_MPS
from flightsim.plants.base import State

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
    :func:`flightsim.outcome.check_state` finds nothing wrong with ``s``, and None when it does (or when V or h, which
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
