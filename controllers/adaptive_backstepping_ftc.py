"""Baseline: adaptive backstepping fault-tolerant control, asymptotic (``adaptive-backstepping-ftc``).

In the spirit of the paper's comparison [26]: Z. Yu et al., "Decentralized fractional-order
backstepping fault-tolerant control of multi-UAVs against actuator faults and wind effects,"
Aerosp. Sci. Technol., vol. 104, 2020, Art. no. 105939 (backstepping on the attitude and speed
loops with adaptive compensation of actuator faults and of the lumped effect of wind and model
errors; asymptotic convergence from a quadratic Lyapunov function).

The effectiveness laws are normalised gradient laws (Ioannou and Sun, Robust Adaptive Control,
1996, ch. 4): without the 1 + |phi|^2 the adaptive loop's stiffness gamma |B delta0|^2 grows with
the fourth power of the airspeed (B ~ qbar and the trim deflection grows with speed) and, measured,
the elevator estimate went unstable at 58 m/s in Task 1 with gamma_theta = 5.

Structure: :class:`flightsim.controllers._backstepping.CascadeController` (the same errors, command filter and
nominal inversion as ``nonlinear``, linear error feedback) plus certainty-equivalence estimates of
the actuator fault model of (12), (16), applied = rho command + bias, and of a lumped uncertainty:

    speed:  V' = f_V + zeta_V rho_T T + d_V,       T = theta^_T T0,
            theta^_T' = -gamma_T [e_V phi_T / (1 + phi_T^2) + sigma_theta (theta^_T - 1)],  phi_T = zeta_V T0
            d^_V'     =  gamma_dV (e_V - sigma_d d^_V)          (a_V = V_r' - k_V e_V - d^_V)
    rates:  w' = ... + B rho_delta delta + d_w,    delta_k = theta^_k delta0_k  (k = a, e, r),
            theta^_k' = -gamma_theta [e_w'phi_k / (1 + |phi_k|^2) + sigma_theta (theta^_k - 1)],
                        phi_k = B_k delta0_k  (column k of B times delta0_k)
            d^_w'     =  gamma_dw (e_w - sigma_d d^_w)          (a_w = ... - d^_w)

theta^ estimates 1/rho (1 = healthy; a loss of effectiveness rho < 1 needs theta^ > 1); d^ absorbs
the bias, the disturbances and the model error. The laws follow from V = 1/2 (e_V^2 + e'e + e_w'e_w)
+ sum rho_k theta~_k^2 / (2 gamma_theta) + |d~|^2 / (2 gamma_d): they cancel the estimation-error
cross terms, so without the leakage (sigma = 0) V' = -k_V e_V^2 - e'k_att e - e_w'k_rate e_w and the
errors converge asymptotically; the sigma-modification trades that for bounded estimates (uniform
ultimate boundedness). theta^ is projected onto [theta_min, theta_max]; every estimate of a channel
is frozen while that channel's command is outside its actuator range (anti-windup).

Simplified against [26]: integer-order (no fractional-order derivatives in the virtual controls),
first-order command filter instead of the analytic derivative of the virtual control, the paper's
distributed error (25), no constraint handling beyond the shared rate-command shaping.
"""

from __future__ import annotations

from typing import ClassVar

from pydantic import Field, model_validator

from flightsim.control import ControllerContext
from flightsim.controllers import register
from flightsim.controllers._backstepping import (
    LUMPED_TELEMETRY,
    CascadeController,
    CascadeGains,
    Vec3,
    leaky_step,
    three,
)

SURFACES = ("aileron", "elevator", "rudder")


class AdaptiveBacksteppingGains(CascadeGains):
    """Gains of ``adaptive-backstepping-ftc``: those of CascadeGains plus the adaptation gains."""

    gamma_T: float = Field(0.5, ge=0)  # thrust effectiveness, normalised law (m/s^2 per m/s, i.e. 1/s)
    gamma_theta: list[float] = three([10.0, 10.0, 10.0])  # surface effectiveness, normalised (rad/s^2 per rad/s)
    sigma_theta: float = Field(0.01, ge=0)  # leakage of theta^ towards 1 (units of the normalised gradient)
    theta_min: float = Field(0.5, gt=0)
    theta_max: float = Field(4.0, gt=0)
    gamma_dV: float = Field(0.2, ge=0)  # lumped speed-rate uncertainty (1/s^2)
    gamma_dw: list[float] = three([20.0, 20.0, 20.0])  # lumped angular-acceleration uncertainty (1/s^2)
    sigma_d: float = Field(0.01, ge=0)  # leakage of d^ towards 0 (1/s)

    @model_validator(mode="after")
    def _check(self) -> AdaptiveBacksteppingGains:
        if any(x < 0 for x in (*self.gamma_theta, *self.gamma_dw)):
            raise ValueError("gamma_theta, gamma_dw: expected values >= 0")
        if not self.theta_min <= 1.0 <= self.theta_max:
            raise ValueError("theta_min, theta_max: expected theta_min <= 1 <= theta_max (1 = healthy)")
        return self


@register("adaptive-backstepping-ftc")
class AdaptiveBacksteppingFTC(CascadeController):
    """Adaptive backstepping FTC with asymptotic convergence (see module docstring)."""

    GainsModel = AdaptiveBacksteppingGains
    TELEMETRY: ClassVar[dict[str, str]] = {
        **CascadeController.TELEMETRY,
        "theta_thrust": "estimate of 1/rho of the thrust channel (1 = healthy)",
        **{f"theta_{c}": f"estimate of 1/rho of the {c} channel (1 = healthy)" for c in SURFACES},
        **LUMPED_TELEMETRY,
    }  # fmt: skip

    def __init__(self, ctx: ControllerContext, gains: AdaptiveBacksteppingGains) -> None:
        super().__init__(ctx, gains)

    def reset_estimates(self) -> None:
        super().reset_estimates()
        self.theta_T = 1.0
        self.theta = [1.0, 1.0, 1.0]

    def thrust(self, T0: float) -> float:
        return self.theta_T * T0

    def surfaces(self, delta0: Vec3) -> Vec3:
        return [self.theta[k] * delta0[k] for k in range(3)]

    def adapt(self, e_V: float, zeta: float, T0: float, T: float, e_w: Vec3, B, delta0: Vec3, delta: Vec3) -> None:
        g, dt, tel = self.gains, self.ctx.dt, self._tel
        tel.update(theta_thrust=self.theta_T, d_v=self.d_V)  # the values used at this tick
        for k, c in enumerate(SURFACES):
            tel[f"theta_{c}"] = self.theta[k]
        for k, a in enumerate(("p", "q", "r")):
            tel[f"d_w_{a}"] = self.d_w[k]
        lo, hi = self.T_lim
        if lo <= T <= hi:
            phi_T = zeta * T0  # regressor of theta_T (m/s^2)
            th = self.theta_T + dt * g.gamma_T * (
                -e_V * phi_T / (1.0 + phi_T * phi_T) - g.sigma_theta * (self.theta_T - 1.0)
            )
            self.theta_T = min(max(th, g.theta_min), g.theta_max)
            self.d_V = leaky_step(self.d_V, e_V, g.gamma_dV, g.sigma_d, dt)
        sat = [abs(delta[k]) >= self.d_lim[k] for k in range(3)]
        for k in range(3):
            if sat[k]:
                continue
            phi_k = [B[l][k] * delta0[k] for l in range(3)]  # regressor of theta_k: column k of B times delta0_k
            n2 = sum(x * x for x in phi_k)
            grad = sum(e_w[l] * phi_k[l] for l in range(3)) / (1.0 + n2)
            th = self.theta[k] + dt * g.gamma_theta[k] * (-grad - g.sigma_theta * (self.theta[k] - 1.0))
            self.theta[k] = min(max(th, g.theta_min), g.theta_max)
        if not any(sat):
            self.d_w = [leaky_step(self.d_w[k], e_w[k], g.gamma_dw[k], g.sigma_d, dt) for k in range(3)]
