"""A controller template (docs/adding-a-controller.md): copy this file into your own package, rename the
classes, write your law in ``update``, and name the class under the entry-point group
``flightsim.controllers`` in your ``pyproject.toml``. It is not registered here (the module's name starts
with ``_``, so the registry does not import it, and it calls no ``register``): installing nothing changes
no result.

The law as written is a proportional-derivative attitude and speed law about the trim point, enough to
fly level and to be read in a minute:

    thrust = T_trim + m k_V (V_r - V)                                    (N)
    omega_c' = k_att (Euler_r - Euler) - k_rate omega                    (rad/s^2, per axis, Euler ~ body)
    delta = delta_trim + C(qbar)^-1 J omega_c'                           (rad)

with C the nominal control effectiveness of the paper's (10) at the dynamic pressure of the measured
speed (flightsim.aero.control_effectiveness) and J the nominal inertia. It ignores its neighbours'
messages (a distributed law reads them from ``neighbours``: sender id -> flightsim.control.Message).
"""

from __future__ import annotations

from collections.abc import Mapping

from pydantic import Field

from flightsim.aero import control_effectiveness
from flightsim.control import Controller, ControllerContext, Gains, Message
from flightsim.frames import wrap_pi
from flightsim.plants.base import Command, State
from flightsim.reference import Reference


class TemplateGains(Gains):
    """The law's gains, checked when a scenario is loaded (a misspelt or negative gain is an error naming
    the file and the field): ``k_V`` (1/s), ``k_att`` (1/s^2, per axis), ``k_rate`` (1/s, per axis)."""

    k_V: float = Field(0.8, ge=0)
    k_att: list[float] = Field(default_factory=lambda: [16.0, 16.0, 4.0], min_length=3, max_length=3)
    k_rate: list[float] = Field(default_factory=lambda: [8.0, 8.0, 4.0], min_length=3, max_length=3)


class TemplateController(Controller):
    """One UAV's law (module docstring). ``self.ctx`` (flightsim.control.ControllerContext) holds what it
    may know: its id, dt, the nominal airframe, the bounds, its neighbours' weights, its trim point."""

    GainsModel = TemplateGains

    def __init__(self, ctx: ControllerContext, gains: TemplateGains) -> None:
        super().__init__(ctx, gains)
        self._e_V = 0.0

    def update(self, t: float, state: State, reference: Reference, neighbours: Mapping[int, Message]) -> Command:
        g, af, trim = self.gains, self.ctx.airframe, self.ctx.trim
        self._e_V = reference.V - state.V
        thrust = trim.thrust + af.mass_kg * g.k_V * self._e_V
        e = (reference.phi - state.phi, reference.theta - state.theta, wrap_pi(reference.psi - state.psi))
        w = (state.p, state.q, state.r)
        acc = [g.k_att[k] * e[k] - g.k_rate[k] * w[k] for k in range(3)]
        J = af.inertia
        tau = [sum(J[i][j] * acc[j] for j in range(3)) for i in range(3)]  # the body moment asked (N m)
        C = control_effectiveness(af, max(0.5 * self.ctx.rho_nominal * state.V**2, 1.0))
        det = C[0][0] * C[2][2] - C[0][2] * C[2][0]  # the aileron/rudder block and the elevator of (10)
        aileron = (C[2][2] * tau[0] - C[0][2] * tau[2]) / det
        rudder = (-C[2][0] * tau[0] + C[0][0] * tau[2]) / det
        elevator = trim.elevator + tau[1] / C[1][1]
        return Command(thrust, aileron, elevator, rudder)

    def telemetry(self) -> dict[str, float]:
        """Logged on ``/uav{i}/controller`` every tick: the speed error (m/s)."""
        return {"e_V": self._e_V}
