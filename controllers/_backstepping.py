"""Pieces shared by the cascaded laws: the distributed attitude error (25), the virtual body-rate
control and its shaping, the nominal model and its inversion, and a command filter; plus
:class:`CascadeController`, the command-filtered backstepping skeleton of the baselines.

Notation (per UAV i, SI units, body FRD axes, radians):

- speed loop: V' = f_V + zeta_V T + d_V with f_V = v'(R1'g + F0/m)/V and zeta_V = u/(m V), the
  paper's (2) projected on the velocity (the same split as in (30));
- attitude: phi~ = Euler - Euler_r, e = lambda1 phi~_i + lambda2 sum_j a_ij (phi~_i - phi~_j)   (25)
  so e' = lambda_i R2^-1 w - lambda_i Euler_r' - lambda2 sum_j a_ij phi~_j', lambda_i = lambda1 +
  lambda2 sum_j a_ij (the same rate identity as the paper's (54));
- rates: w' = -J0^-1 (w x J0 w) + J0^-1 N0 + B delta + d_w, B = J0^-1 C0(qbar)      (4), (10), E4
  with N0 the nominal aerodynamic moment at zero deflection and C0 the control effectiveness (10).

The baselines differ only in their stabilising terms and in what they estimate; everything here is
common to them. ``fixed-time-ftc`` uses :func:`network_error`, :func:`euler_matrices`,
:func:`shape_rate_command`, :func:`gyro_accel`, :func:`speed_drift` and :func:`nominal_B` too.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Annotated, ClassVar

from pydantic import Field

from flightsim.aero import control_effectiveness, forces_moments
from flightsim.airframe import Airframe
from flightsim.atmosphere import G0
from flightsim.control import Controller, ControllerContext, Gains, Message, attitude_error
from flightsim.controllers._scaling import inv3, matmul, matTvec, matvec
from flightsim.plants.base import Command, State
from flightsim.reference import Reference

Vec3 = list[float]
PosFloat = Annotated[float, Field(gt=0)]


def three(default: Sequence[float]):
    """A pydantic field of three positive numbers (one per axis) with a default."""
    return Field(default_factory=lambda: list(default), min_length=3, max_length=3)


# -- shared helpers (also used by fixed-time-ftc) --------------------------------------------------


def network_error(
    err: Sequence[float],
    rate: Sequence[float],
    weights: Mapping[int, float],
    inbox: Mapping[int, Message],
    l1: float,
    l2: float,
) -> tuple[Vec3, Vec3]:
    """The distributed attitude error of (25) and the neighbours' error rates (rad, rad/s).

    e = l1 phi~_i + l2 sum_j a_ij (phi~_i - phi~_j) and sum_j a_ij phi~_j', over the graph neighbours
    j (``weights`` = a_ij) from their last messages. A neighbour not heard yet (tick 0) counts with
    the UAV's own error, so it adds no coupling.
    """
    e = [l1 * err[k] for k in range(3)]
    nb_rate = [0.0, 0.0, 0.0]
    for j, a in weights.items():
        m = inbox.get(j)
        ej, rj = (m.err, m.err_rate) if m is not None else (err, rate)
        for k in range(3):
            e[k] += l2 * a * (err[k] - ej[k])
            nb_rate[k] += a * rj[k]
    return e, nb_rate


def lambda_i(l1: float, l2: float, weights: Mapping[int, float]) -> float:
    """lambda_i = lambda1 + lambda2 sum_j a_ij, the factor of phi~_i' in e' (25)."""
    return l1 + l2 * sum(weights.values())


def euler_matrices(phi: float, theta: float) -> tuple[tuple[tuple[float, ...], ...], tuple[tuple[float, ...], ...]]:
    """(R2, R2^-1) of (3), (6) (erratum E1): w = R2 Euler', Euler' = R2^-1 w."""
    sf, cf, st, ct = math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta)
    tt = st / ct
    R2 = ((1.0, 0.0, -st), (0.0, cf, sf * ct), (0.0, -sf, cf * ct))
    R2inv = ((1.0, sf * tt, cf * tt), (0.0, cf, -sf), (0.0, sf / ct, cf / ct))
    return R2, R2inv


def shape_rate_command(w_c: Vec3, w_max: Sequence[float], fraction: float | Sequence[float] | None) -> Vec3:
    """The body-rate command passed through s F tanh(w_c / (s F)) per axis, F the rate bound (rad/s)
    and s = ``fraction`` (one for every axis, or one per axis), so it never asks for a rate outside
    the constraint (None: unshaped)."""
    if fraction is None:
        return w_c
    fr = (fraction,) * 3 if isinstance(fraction, (int, float)) else fraction
    out = list(w_c)
    for k in range(3):
        lim = fr[k] * w_max[k]
        out[k] = lim * math.tanh(w_c[k] / lim)
    return out


def gyro_accel(J0, J0inv, om: Sequence[float]) -> Vec3:
    """-J0^-1 (w x J0 w) (rad/s^2), the gyroscopic term of (4) (erratum E4)."""
    Jw = matvec(J0, om)
    return matvec(J0inv, [-(om[1] * Jw[2] - om[2] * Jw[1]), -(om[2] * Jw[0] - om[0] * Jw[2]),
                          -(om[0] * Jw[1] - om[1] * Jw[0])])  # fmt: skip


def speed_drift(s: State, Fx: float, Fy: float, Fz: float, m: float) -> float:
    """f_V = v'(R1'g + F0/m)/V (m/s^2): the speed rate without thrust, (2) projected on v, with the
    aerodynamic body force F0 (N) and mass m (kg)."""
    sf, cf, st, ct = math.sin(s.phi), math.cos(s.phi), math.sin(s.theta), math.cos(s.theta)
    gb = (-G0 * st, G0 * sf * ct, G0 * cf * ct)  # R1' g in body axes
    return (s.u * (gb[0] + Fx / m) + s.v * (gb[1] + Fy / m) + s.w * (gb[2] + Fz / m)) / s.V


def nominal_B(af: Airframe, J0inv, qbar: float) -> list[list[float]]:
    """B = J0^-1 C0(qbar) (rad/s^2 per rad), the nominal control effectiveness (10)."""
    return matmul(J0inv, control_effectiveness(af, qbar))


#: a rate-command fraction of a bound, in (0, 1]
_Fraction = Annotated[float, Field(gt=0, le=1)]


class CommandFilter:
    """First-order command filter x' = (u - x)/tau per axis (dynamic surface control): gives the
    filtered virtual control and its derivative, so no analytic derivative of the virtual control is
    needed. Discretised exactly for u held over dt."""

    def __init__(self, tau: float, dt: float) -> None:
        self.tau = tau
        self.a = 1.0 - math.exp(-dt / tau)
        self.x: Vec3 | None = None

    def derivative(self, u: Sequence[float]) -> Vec3:
        if self.x is None:
            self.x = list(u)
        return [(u[k] - self.x[k]) / self.tau for k in range(3)]

    def step(self, u: Sequence[float]) -> None:
        assert self.x is not None
        self.x = [self.x[k] + self.a * (u[k] - self.x[k]) for k in range(3)]


#: telemetry of the lumped-uncertainty estimates (shared by the adaptive baselines)
LUMPED_TELEMETRY = {
    "d_v": "lumped speed-rate uncertainty estimate d^_V (m/s^2)",
    **{f"d_w_{a}": f"lumped angular-acceleration uncertainty estimate d^_w, {a} (rad/s^2)" for a in ("p", "q", "r")},
}


def leaky_step(x: float, z: float, gamma: float, sigma: float, dt: float) -> float:
    """One explicit-Euler step of the sigma-modified gradient law x' = gamma (z - sigma x)."""
    return x + dt * gamma * (z - sigma * x)


# -- the skeleton ----------------------------------------------------------------------------------


class CascadeGains(Gains):
    """Gains common to the backstepping baselines (per axis lists are [roll, pitch, yaw])."""

    lambda1: float = Field(1.0, gt=0)  # (25)
    lambda2: float = Field(0.5, ge=0)  # (25)
    k_V: float = Field(1.0, gt=0)  # speed error feedback (1/s)
    k_att: list[PosFloat] = three([2.0, 2.0, 1.5])  # attitude error feedback on e of (25) (1/s)
    k_rate: list[PosFloat] = three([12.0, 12.0, 8.0])  # body-rate error feedback (1/s)
    filter_tau_s: float = Field(0.04, gt=0)  # command filter on the virtual body-rate control (s)
    # mu: weight of the rate error in V = 1/2 v'v + e_w'e_w / (2 mu) (1/s^2); the backstepping coupling
    # term of the rate loop is mu lambda_i R2^-T v. Any mu > 0 makes V decrease; a large mu lets an
    # initial attitude error push the rates past the shaped command (see docs/controller.md)
    coupling: float = Field(0.1, gt=0)
    # shaping of the virtual rate command to this fraction of the rate bound, per body axis (None:
    # unshaped); the element of fixed-time-ftc's rate_command_fraction with rate_command_shaping
    # "axis". fixed-time-ftc ships 0.7 with the Euler-rate limit ("euler"); these baselines keep 0.8
    # per axis, under which they were measured (docs/comparison.md)
    rate_command_fraction: (
        Annotated[float, Field(gt=0, le=1)]
        | tuple[
            Annotated[float, Field(gt=0, le=1)],
            Annotated[float, Field(gt=0, le=1)],
            Annotated[float, Field(gt=0, le=1)],
        ]
        | None
    ) = 0.8  # one fraction for every axis, or (p, q, r)


class CascadeController(Controller):
    """Command-filtered backstepping on the paper's errors (see module docstring), per UAV:

    speed:     a_V = V_r' - fb_V(e_V) - d^_V,  T0 = (a_V - f_V) / zeta_V,  T = thrust(T0)
    attitude:  Euler_c' = Euler_r' + (lambda2 sum_j a_ij phi~_j' - fb_att(e)) / lambda_i,
               w_c = shape(R2 Euler_c'),  w_d, w_d' = command filter of w_c
    compensation (command-filtered backstepping, Farrell, Polycarpou, Sharma and Dong, IEEE TAC
    54(6), 2009): w_c0 = R2 Euler_c' unshaped, v = e - xi,
               xi' = -fb_att(e) + fb_att(v) + lambda_i R2^-1 (w_d - w_c0)
    rates:     e_w = w - w_d,  a_w = w_d' - fb_rate(e_w) - mu lambda_i R2^-T v - d^_w
               delta_0 = B^-1 (a_w + J0^-1 (w x J0 w) - J0^-1 N0),  delta = surfaces(delta_0)

    On the nominal model with exact estimates and ideal actuators this gives exactly
    v' = -fb_att(v) + lambda_i R2^-1 e_w, e_w' = -fb_rate(e_w) - mu lambda_i R2^-T v, e_V' = -fb_speed(e_V),
    so V = 1/2 (v'v + e_w'e_w / mu + e_V^2) has V' = -v'fb_att(v) - e_w'fb_rate(e_w) / mu - e_V fb_speed(e_V);
    e = v + xi, and xi -> 0 while the shaping is inactive and w_c0 varies slowly compared with the
    filter. The coupling term mu lambda_i R2^-T v is what can push the rates past the shaped command
    (by about mu lambda_i |v| / k_rate): with mu = 1 a 10 deg heading error took |r| beyond 5 deg/s at
    0.1 s (robustness case 0), hence the compensation and the default mu = 0.1.
    Subclasses choose the stabilising terms (``fb_*``) and the estimates (``thrust``, ``surfaces``,
    ``adapt``, ``d_V``, ``d_w``).
    """

    GainsModel: ClassVar[type[Gains]] = CascadeGains
    #: fields logged on /uav{i}/controller -> meaning (units); subclasses extend it
    TELEMETRY: ClassVar[dict[str, str]] = {
        "e_v": "speed error V - V_r (m/s)",
        "a_v": "commanded speed rate a_V (m/s^2)",
        "T0": "thrust from the nominal inversion before any effectiveness estimate (N)",
        **{f"e_{a}": f"distributed attitude error e of (25), {a} axis (rad)" for a in ("phi", "theta", "psi")},
        **{f"net_{a}": f"lambda2 sum_j a_ij (phi~_i - phi~_j), {a} axis (rad)" for a in ("phi", "theta", "psi")},
        **{f"net_rate_{a}": f"sum_j a_ij phi~_j' from the messages, {a} axis (rad/s)" for a in ("phi", "theta", "psi")},
        **{f"w_c_{a}": f"virtual body-rate control after shaping, {a} (rad/s)" for a in ("p", "q", "r")},
        **{f"w_d_{a}": f"command-filtered virtual control, {a} (rad/s)" for a in ("p", "q", "r")},
        **{f"e_w_{a}": f"body-rate error w - w_d, {a} (rad/s)" for a in ("p", "q", "r")},
        **{f"a_w_{a}": f"commanded angular acceleration a_w, {a} (rad/s^2)" for a in ("p", "q", "r")},
        **{f"delta0_{c}": f"{c} from the nominal inversion before any effectiveness estimate (rad)"
           for c in ("aileron", "elevator", "rudder")},
        **{f"xi_cf_{a}": f"command-filter compensation xi of e (v = e - xi), {a} axis (rad)"
           for a in ("phi", "theta", "psi")},
        "lambda_i": "lambda1 + lambda2 sum_j a_ij of (25)",
    }  # fmt: skip

    def __init__(self, ctx: ControllerContext, gains: CascadeGains) -> None:
        super().__init__(ctx, gains)
        af = ctx.airframe
        self.af = af
        self.m = af.mass_kg
        self.J0 = [list(r) for r in af.inertia]
        self.J0inv = inv3(self.J0)
        self.nbr = dict(ctx.neighbours)
        self.lam = lambda_i(gains.lambda1, gains.lambda2, self.nbr)
        self.T_lim = (af.actuators["thrust"].lo, af.actuators["thrust"].hi)
        self.d_lim = [af.actuators[c].hi for c in ("aileron", "elevator", "rudder")]
        self._tel: dict[str, float] = {}
        self.reset_estimates()

    # -- hooks -------------------------------------------------------------------------------------
    def reset_estimates(self) -> None:
        """Initial filter and estimates (the fault-free, disturbance-free values)."""
        self.filter = CommandFilter(self.gains.filter_tau_s, self.ctx.dt)
        self.last_delta = [0.0, self.ctx.trim.elevator, 0.0]
        self.d_V = 0.0
        self.d_w = [0.0, 0.0, 0.0]
        self.xi = [0.0, 0.0, 0.0]  # command-filter compensation of the attitude error (rad)

    def fb_speed(self, e: float) -> float:
        return self.gains.k_V * e

    def fb_att(self, e: Vec3) -> Vec3:
        return [self.gains.k_att[k] * e[k] for k in range(3)]

    def fb_rate(self, z: Vec3) -> Vec3:
        return [self.gains.k_rate[k] * z[k] for k in range(3)]

    def thrust(self, T0: float) -> float:
        return T0

    def surfaces(self, delta0: Vec3) -> Vec3:
        return delta0

    def adapt(self, e_V: float, zeta: float, T0: float, T: float, e_w: Vec3, B, delta0: Vec3, delta: Vec3) -> None:
        """Integrate the estimates over one control period (nothing to do without estimates)."""

    def reset(self, state: State, reference: Reference) -> None:
        self.reset_estimates()

    # -- the law -----------------------------------------------------------------------------------
    def update(self, t: float, state: State, reference: Reference, neighbours: Mapping[int, Message]) -> Command:
        g = self.gains
        s, ref = state, reference
        b, _ = self.ctx.bounds_at(t)
        rho = self.ctx.rho_nominal
        om = [s.p, s.q, s.r]
        tel = self._tel
        # speed loop
        Fx, Fy, Fz, _, _, _ = forces_moments(self.af, s.u, s.v, s.w, s.p, s.q, s.r, *self.last_delta, rho)
        f_V = speed_drift(s, Fx, Fy, Fz, self.m)
        zeta = s.u / (self.m * s.V)
        e_V = s.V - ref.V
        a_V = ref.V_dot - self.fb_speed(e_V) - self.d_V
        T0 = (a_V - f_V) / zeta
        T = self.thrust(T0)
        # attitude loop: distributed error (25) and the virtual body-rate control
        err, rate = attitude_error(s, ref)
        e, nb_rate = network_error(err, rate, self.nbr, neighbours, g.lambda1, g.lambda2)
        lam = self.lam
        rd = (ref.phi_dot, ref.theta_dot, ref.psi_dot)
        fa = self.fb_att(e)
        euler_c = [rd[k] + (g.lambda2 * nb_rate[k] - fa[k]) / lam for k in range(3)]
        R2, R2inv = euler_matrices(s.phi, s.theta)
        w_c0 = matvec(R2, euler_c)  # the virtual control of the design
        w_c = shape_rate_command(w_c0, (b.p_max, b.q_max, b.r_max), g.rate_command_fraction)
        w_d_dot = self.filter.derivative(w_c)
        w_d = self.filter.x
        assert w_d is not None
        # compensated error v = e - xi (command-filtered backstepping): xi carries the part of e due
        # to w_d differing from w_c0 (filter lag, shaping), so the coupling term below uses v only
        v = [e[k] - self.xi[k] for k in range(3)]
        # rate loop: nominal inversion of (4)
        e_w = [om[k] - w_d[k] for k in range(3)]
        fr = self.fb_rate(e_w)
        cross = matTvec(R2inv, v)  # R2^-T v
        mu = g.coupling
        a_w = [w_d_dot[k] - fr[k] - mu * lam * cross[k] - self.d_w[k] for k in range(3)]
        gyro = gyro_accel(self.J0, self.J0inv, om)
        N0 = forces_moments(self.af, s.u, s.v, s.w, s.p, s.q, s.r, 0.0, 0.0, 0.0, rho)[3:]
        aero = matvec(self.J0inv, list(N0))
        B = nominal_B(self.af, self.J0inv, 0.5 * rho * s.V * s.V)
        delta0 = matvec(inv3(B), [a_w[k] - gyro[k] - aero[k] for k in range(3)])
        delta = self.surfaces(delta0)
        tel.update(e_v=e_V, a_v=a_V, T0=T0, lambda_i=lam)
        for k, nm in enumerate(("phi", "theta", "psi")):
            tel[f"e_{nm}"] = e[k]
            tel[f"net_{nm}"] = e[k] - g.lambda1 * err[k]
            tel[f"net_rate_{nm}"] = nb_rate[k]
        for k, nm in enumerate(("p", "q", "r")):
            tel[f"w_c_{nm}"] = w_c[k]
            tel[f"w_d_{nm}"] = w_d[k]
            tel[f"e_w_{nm}"] = e_w[k]
            tel[f"a_w_{nm}"] = a_w[k]
        for k, nm in enumerate(("aileron", "elevator", "rudder")):
            tel[f"delta0_{nm}"] = delta0[k]
        for k, nm in enumerate(("phi", "theta", "psi")):
            tel[f"xi_cf_{nm}"] = self.xi[k]
        self.adapt(e_V, zeta, T0, T, e_w, B, delta0, delta)
        # xi' = -fb_att(e) + fb_att(v) + lambda_i R2^-1 (w_d - w_c0), so that v' = -fb_att(v) + lambda_i R2^-1 e_w
        fv = self.fb_att(v)
        gap = matvec(R2inv, [w_d[k] - w_c0[k] for k in range(3)])
        dt = self.ctx.dt
        self.xi = [self.xi[k] + dt * (-fa[k] + fv[k] + lam * gap[k]) for k in range(3)]
        self.filter.step(w_c)
        self.last_delta = list(delta)
        return Command(T, delta[0], delta[1], delta[2])

    def telemetry(self) -> dict[str, float]:
        return self._tel
