"""Baseline: cascaded PID on speed and on the Euler angles through the body rates (``pid``).

Speed loop: thrust = T_trim + m (V_r' + k_V e_V + k_iV int e_V), e_V = V_r - V, with the
integrator frozen while the thrust command is outside the actuator's limits (anti-windup).

Attitude loop (per axis phi, theta, psi): Euler-rate command
    Euler_c' = Euler_r' + k_att (Euler_r - Euler),
mapped to a body-rate command omega_c = R2 Euler_c' (paper (3)); rate loop
    omega_c' = k_rate (omega_c - omega) + k_irate int (omega_c - omega),
and surfaces delta = delta_trim + C(qbar)^-1 J omega_c', with C the nominal control effectiveness
matrix (10) at the measured dynamic pressure (gain scheduling on qbar). It has no fault handling and
no coupling with neighbours: the messages are ignored.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from pydantic import Field

from flightsim.aero import control_effectiveness
from flightsim.control import Controller, ControllerContext, Gains, Message
from flightsim.controllers import register
from flightsim.frames import wrap_pi
from flightsim.plants.base import Command, State
from flightsim.reference import Reference


class PIDGains(Gains):
    """Gains of ``pid`` (all >= 0): speed loop in 1/s and 1/s^2, attitude in 1/s, rates in 1/s, 1/s^2."""

    k_V: float = Field(0.8, ge=0)
    k_iV: float = Field(0.15, ge=0)
    k_att: list[float] = Field(default_factory=lambda: [2.5, 2.5, 2.0], min_length=3, max_length=3)
    k_rate: list[float] = Field(default_factory=lambda: [12.0, 12.0, 8.0], min_length=3, max_length=3)
    k_irate: list[float] = Field(default_factory=lambda: [10.0, 20.0, 5.0], min_length=3, max_length=3)


@register("pid")
class PIDController(Controller):
    """Cascaded PID baseline (see module docstring)."""

    GainsModel = PIDGains

    def __init__(self, ctx: ControllerContext, gains: PIDGains) -> None:
        super().__init__(ctx, gains)
        af = ctx.airframe
        self._m = af.mass_kg
        self._J = af.inertia
        self._T_lim = (af.actuators["thrust"].lo, af.actuators["thrust"].hi)
        self._iV = 0.0
        self._iw = [0.0, 0.0, 0.0]
        self._last: dict[str, float] = {}

    def reset(self, state: State, reference: Reference) -> None:
        self._iV = 0.0
        self._iw = [0.0, 0.0, 0.0]

    def update(self, t: float, state: State, reference: Reference, neighbours: Mapping[int, Message]) -> Command:
        g = self.gains
        dt = self.ctx.dt
        trim = self.ctx.trim
        # speed loop
        eV = reference.V - state.V
        T = trim.thrust + self._m * (reference.V_dot + g.k_V * eV + g.k_iV * self._iV)
        lo, hi = self._T_lim
        if lo < T < hi or (T >= hi and eV < 0) or (T <= lo and eV > 0):
            self._iV += eV * dt
        # attitude loop: Euler-rate command, then body-rate command omega_c = R2 Euler_c'
        e = (reference.phi - state.phi, reference.theta - state.theta, wrap_pi(reference.psi - state.psi))
        rd = (reference.phi_dot, reference.theta_dot, reference.psi_dot)
        ed = [rd[k] + g.k_att[k] * e[k] for k in range(3)]
        sf, cf = math.sin(state.phi), math.cos(state.phi)
        st, ct = math.sin(state.theta), math.cos(state.theta)
        wc = (ed[0] - st * ed[2], cf * ed[1] + sf * ct * ed[2], -sf * ed[1] + cf * ct * ed[2])
        w = (state.p, state.q, state.r)
        acc = []
        for k in range(3):
            ew = wc[k] - w[k]
            self._iw[k] += ew * dt
            acc.append(g.k_rate[k] * ew + g.k_irate[k] * self._iw[k])
        J = self._J
        tau = [sum(J[i][j] * acc[j] for j in range(3)) for i in range(3)]
        qbar = 0.5 * self.ctx.rho_nominal * state.V * state.V
        C = control_effectiveness(self.ctx.airframe, max(qbar, 1.0))
        # invert the aileron/rudder 2x2 block and the elevator scalar of (10)
        a11, a13, a31, a33 = C[0][0], C[0][2], C[2][0], C[2][2]
        det = a11 * a33 - a13 * a31
        da = (a33 * tau[0] - a13 * tau[2]) / det
        dr = (-a31 * tau[0] + a11 * tau[2]) / det
        de = trim.elevator + tau[1] / C[1][1]
        self._last = {"e_V": eV, "i_V": self._iV, "wc_p": wc[0], "wc_q": wc[1], "wc_r": wc[2]}
        return Command(T, da, de, dr)

    def telemetry(self) -> dict[str, float]:
        return self._last
