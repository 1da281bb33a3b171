"""Baseline: finite-time adaptive fault-tolerant control (``finite-time-ftc``).

In the spirit of the paper's comparison [13]: Z. Yu, Y. Zhang, Z. Liu, Y. Qu, C. Y. Su, and B. Jiang,
"Decentralized finite-time adaptive fault-tolerant synchronization tracking control for multiple
UAVs with prescribed performance," J. Franklin Inst., vol. 357, no. 16, pp. 11830-11862, 2020
(backstepping with fractional-power error terms for finite-time convergence of the synchronisation
errors, adaptive compensation of the faults and disturbances).

Structure: :class:`flightsim.controllers._backstepping.CascadeController` (the paper's errors (25), the command
filter and the nominal inversion shared with ``nonlinear``) with finite-time stabilising terms,
one exponent 0 < a < 1 for all loops, and sigma-modified estimates of the lumped uncertainty (the
faults' effect B((rho - 1) delta + bias), disturbances and model error, one per loop axis):

    speed:     a_V = V_r' - k_V e_V - c_V sig(e_V)^a - d^_V,     d^_V' = gamma_dV (e_V - sigma_d d^_V)
    attitude:  Euler_c' = Euler_r' + (lambda2 sum_j a_ij phi~_j' - k_att e - c_att sig(e)^a) / lambda_i
    rates:     a_w = w_d' - k_rate e_w - c_rate sig(e_w)^a - mu lambda_i R2^-T v - d^_w,
               d^_w' = gamma_dw (e_w - sigma_d d^_w)

(v = e - xi the command-filter-compensated error of the skeleton). With V = 1/2 (v'v + e_w'e_w),
exact estimates and ideal actuators, V' <= -alpha V - beta V^g with alpha = 2 min k,
beta = 2^g min c and g = (1 + a)/2, so V reaches 0 within
    T <= ln(1 + alpha V0^(1-g) / beta) / (alpha (1 - g))                     (:func:`settling_bound`)
(for a scalar x' = -k x - c sig(x)^a this is exact: ln(1 + k |x0|^(1-a) / c) / (k (1 - a))). The
bound grows with the initial error V0 without limit: finite-time, not fixed-time (there is no
sig^b term with b > 1, which is what makes the paper's bound independent of V0). With the estimates
and their leakage the errors reach a neighbourhood of zero in finite time (practical finite-time
stability).

Simplified against [13]: no prescribed-performance transformation (the only constraint handling is
the rate-command shaping shared with the other laws), lumped-uncertainty estimates instead of the
reference's adaptive laws, a linear first-order command filter (no finite-time differentiator),
Euler angles and the paper's distributed error (25).
"""

from __future__ import annotations

import math
from typing import ClassVar

from pydantic import Field

from flightsim.controllers import register
from flightsim.controllers._backstepping import (
    LUMPED_TELEMETRY,
    CascadeController,
    CascadeGains,
    Vec3,
    leaky_step,
    three,
)
from flightsim.controllers._scaling import sig


class FiniteTimeGains(CascadeGains):
    """Gains of ``finite-time-ftc``: those of CascadeGains plus the fractional-power terms and the
    lumped-uncertainty estimates."""

    a: float = Field(0.7, gt=0, lt=1)  # exponent of the sig^a terms
    c_V: float = Field(0.3, gt=0)  # speed: (m/s)^(1-a) / s
    c_att: list[float] = three([0.5, 0.5, 0.4])  # attitude: rad^(1-a) / s
    c_rate: list[float] = three([1.0, 1.0, 0.8])  # rates: (rad/s)^(1-a) / s
    gamma_dV: float = Field(0.2, ge=0)  # lumped speed-rate uncertainty (1/s^2)
    gamma_dw: list[float] = three([20.0, 20.0, 20.0])  # lumped angular-acceleration uncertainty (1/s^2)
    sigma_d: float = Field(0.01, ge=0)  # leakage of d^ towards 0 (1/s)


def settling_bound(alpha: float, beta: float, g: float, V0: float) -> float:
    """Finite-time bound (s) for V' <= -alpha V - beta V^g, 0 < g < 1, from V(0) = V0 >= 0."""
    return math.log(1.0 + alpha * V0 ** (1.0 - g) / beta) / (alpha * (1.0 - g))


def attitude_settling_bound(gains: FiniteTimeGains, V0: float) -> float:
    """:func:`settling_bound` of the attitude cascade, V = 1/2 (e'e + e_w'e_w) (rad^2, rad^2/s^2)."""
    g = 0.5 * (1.0 + gains.a)
    alpha = 2.0 * min(*gains.k_att, *gains.k_rate)
    beta = 2.0**g * min(*gains.c_att, *gains.c_rate)
    return settling_bound(alpha, beta, g, V0)


@register("finite-time-ftc")
class FiniteTimeFTC(CascadeController):
    """Finite-time adaptive FTC (see module docstring)."""

    GainsModel = FiniteTimeGains
    TELEMETRY: ClassVar[dict[str, str]] = {
        **CascadeController.TELEMETRY,
        **LUMPED_TELEMETRY,
        **{f"sig_e_{a}": f"c_att sig(e)^a, {a} axis (rad/s)" for a in ("phi", "theta", "psi")},
        **{f"sig_e_w_{a}": f"c_rate sig(e_w)^a, {a} (rad/s^2)" for a in ("p", "q", "r")},
    }  # fmt: skip

    def fb_speed(self, e: float) -> float:
        g = self.gains
        return g.k_V * e + g.c_V * sig(e, g.a)

    def fb_att(self, e: Vec3) -> Vec3:
        g = self.gains
        return [g.k_att[k] * e[k] + g.c_att[k] * sig(e[k], g.a) for k in range(3)]

    def fb_rate(self, z: Vec3) -> Vec3:
        g = self.gains
        return [g.k_rate[k] * z[k] + g.c_rate[k] * sig(z[k], g.a) for k in range(3)]

    def adapt(self, e_V: float, zeta: float, T0: float, T: float, e_w: Vec3, B, delta0: Vec3, delta: Vec3) -> None:
        g, dt, tel = self.gains, self.ctx.dt, self._tel
        for k, nm in enumerate(("phi", "theta", "psi")):
            tel[f"sig_e_{nm}"] = g.c_att[k] * sig(tel[f"e_{nm}"], g.a)
        for k, nm in enumerate(("p", "q", "r")):
            tel[f"sig_e_w_{nm}"] = g.c_rate[k] * sig(e_w[k], g.a)
        tel["d_v"] = self.d_V
        for k, a in enumerate(("p", "q", "r")):
            tel[f"d_w_{a}"] = self.d_w[k]
        lo, hi = self.T_lim
        if lo <= T <= hi:  # anti-windup: frozen while the thrust command is outside its range
            self.d_V = leaky_step(self.d_V, e_V, g.gamma_dV, g.sigma_d, dt)
        if all(abs(delta[k]) < self.d_lim[k] for k in range(3)):
            self.d_w = [leaky_step(self.d_w[k], e_w[k], g.gamma_dw[k], g.sigma_d, dt) for k in range(3)]
