"""The fixed-time law's terms against the paper's equations, computed by hand at a chosen state.

Zhang et al., IEEE Systems Journal 16(3), 2022, Section III; E-numbers are the readings of
docs/paper-errata.md. A UAV with one neighbour flies two ticks of the printed law (defaults, with
the adaptive estimates started away from zero so that every term is non-zero) from a chosen state;
each quantity the law logs or leaves in its scratch is recomputed here from the equation, with
numpy and flightsim.aero (not the law's arrays or its aerodynamic twin), to 1e-12 relative; the
scaling functions' closed forms are checked against finite differences of xi besides. Both builds
of the law (implementation python and numba) are checked.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from flightsim.aero import control_effectiveness, forces_moments
from flightsim.airframe import load_airframe
from flightsim.atmosphere import G0, isa_density
from flightsim.control import Bounds, ControllerContext, Message
from flightsim.controllers import _ftc_layout as L
from flightsim.controllers.fixed_time_ftc import FixedTimeFTC, FixedTimeGains, default_centres
from flightsim.plants.base import State
from flightsim.reference import Reference
from flightsim.trim import trim

R = math.radians
AF = load_airframe("aerosonde")
RHO = isa_density(150.0)
TP = trim(AF, 40.0, RHO)
BOUNDS = Bounds(20.0, 70.0, R(50), R(40), R(180), R(60), R(45), R(30))  # V_min, V_max, angles, rates
DT = 0.002
A12 = 0.7  # the weight a_12 of the one neighbour
GAINS = dict(
    eps_v=1.5e-4, g_v0=0.2, Phi_v0=0.3, beta_v0=1.5, Phi_w0=0.4, beta_w0=2.5, eps_w=0.5,
    rbf_width_v=6.0, rbf_width_w=8.0, K2=[1.2, 1.5, 1.8], K3=[0.2, 0.3, 0.4], K4=[30.0, 40.0, 50.0],
    K5=[20.0, 25.0, 35.0], gamma_w=[2.0, 0.5], gamma_v=[1.5, 0.7, 0.9],
)  # fmt: skip
IMPLEMENTATIONS = ["python", pytest.param("numba", marks=pytest.mark.skipif(
    __import__("importlib").util.find_spec("numba") is None, reason="numba is not installed"))]  # fmt: skip


def _state(k: int) -> State:
    V = 43.0 - 0.5 * k
    al, be = TP.alpha + 0.03, 0.04 - 0.01 * k
    u, v, w = V * math.cos(al) * math.cos(be), V * math.sin(be), V * math.sin(al) * math.cos(be)
    return State(t=DT * k, north=0, east=0, down=-150, h=150, u=u, v=v, w=w, V=V, alpha=al, beta=be,
                 phi=0.12 - 0.01 * k, theta=TP.theta + 0.05, psi=0.3 + 0.02 * k,
                 p=0.15 + 0.05 * k, q=-0.1, r=0.07 - 0.02 * k)  # fmt: skip


def _ref(k: int) -> Reference:
    return Reference(V=45.0, phi=0.05, theta=TP.theta + 0.02, psi=0.25 + 0.01 * k, V_dot=0.8, phi_dot=0.03,
                     theta_dot=-0.02, psi_dot=0.05, V_ddot=0.0, phi_ddot=0.0, theta_ddot=0.0, psi_ddot=0.0,
                     V_step=45.0, phi_step=0.05, theta_step=TP.theta + 0.02, psi_step=0.25)  # fmt: skip


MSG = Message(2, 0.0, (0.02, -0.01, 0.03), (0.01, 0.02, -0.015))  # the neighbour's error and its rate


def _fly(implementation: str):
    """Two ticks; the controller, (the telemetry, a copy of the work array) after each, the gains."""
    ctx = ControllerContext(1, DT, AF, BOUNDS, {2: A12}, 0.0, TP, RHO, {})
    g = FixedTimeGains.model_validate({**GAINS, "implementation": implementation})
    assert g.law_in_force() == "printed"
    c = FixedTimeFTC(ctx, g)
    assert c.implementation == implementation
    out = []
    for k in range(2):
        c.update(DT * k, _state(k), _ref(k), {2: MSG})
        out.append((dict(c.telemetry()), c._W.copy()))
    return c, out, g


def _scratch(Wa: np.ndarray, field: int, n: int = 3) -> np.ndarray:
    return Wa[L.W_SCRATCH + field : L.W_SCRATCH + field + n]


def _xi(x, F1, F2):
    """xi of (23), (26), (28): x / ((F1 + x)(F2 - x))."""
    return x / ((F1 + x) * (F2 - x))


def _scaled(x, F1, F2, F1d, F2d):
    """(xi, eta, mu) of (23)-(24), (26)-(29) with eta's numerator as E5/E6 and mu as E16; checked
    against finite differences of xi: eta = d xi / dx, mu = d xi / dF1 F1' + d xi / dF2 F2'."""
    D = (F1 + x) * (F2 - x)
    xi, eta = x / D, (F1 * F2 + x * x) / D**2
    mu = -x * (F1d * F2 + F1 * F2d + (F2d - F1d) * x) / D**2
    h = 1e-6 * max(abs(F1), abs(F2))
    eta_fd = (_xi(x + h, F1, F2) - _xi(x - h, F1, F2)) / (2 * h)
    mu_fd = (_xi(x, F1 + h, F2) - _xi(x, F1 - h, F2)) / (2 * h) * F1d + (_xi(x, F1, F2 + h) - _xi(x, F1, F2 - h)) / (
        2 * h
    ) * F2d
    assert eta == pytest.approx(eta_fd, rel=1e-6) and mu == pytest.approx(mu_fd, rel=1e-6, abs=1e-12)
    return xi, eta, mu


def _sig(x, a):
    """sig(x)^a = |x|^a sign(x) (E7)."""
    return math.copysign(abs(x) ** a, x)


def _attitude(k: int, g: FixedTimeGains):
    """e_phi of (25), its bounds (E13) and (xi, eta, mu) per axis of (26), (27); lambda_i; the
    neighbour's term sum_j a_ij phi~_j'."""
    s, r = _state(k), _ref(k)
    err = np.array([s.phi - r.phi, s.theta - r.theta, (s.psi - r.psi + math.pi) % (2 * math.pi) - math.pi])
    sf, cf, tt, ct = math.sin(s.phi), math.cos(s.phi), math.tan(s.theta), math.cos(s.theta)
    rate = np.array([s.p + (sf * s.q + cf * s.r) * tt, cf * s.q - sf * s.r, (sf * s.q + cf * s.r) / ct])
    rate -= [r.phi_dot, r.theta_dot, r.psi_dot]
    lam = g.lambda1 + g.lambda2 * A12
    e_phi = g.lambda1 * err + g.lambda2 * A12 * (err - np.array(MSG.err))
    amax, rr = [BOUNDS.phi_max, BOUNDS.theta_max, BOUNDS.psi_max], [r.phi, r.theta, r.psi]
    rd = [r.phi_dot, r.theta_dot, r.psi_dot]
    sc = [_scaled(e_phi[j], lam * (amax[j] + rr[j]), lam * (amax[j] - rr[j]), lam * rd[j], -lam * rd[j])
          for j in range(3)]  # fmt: skip
    return err, rate, e_phi, np.array(sc).T, lam, A12 * np.array(MSG.err_rate), np.array(rd)


def _rates(k: int):
    """(xi, eta, mu) of (28), (29) per body rate with F_w1 = F_w2 = the rate bound (E13), and K1 (E9)."""
    s = _state(k)
    om, F = np.array([s.p, s.q, s.r]), np.array([BOUNDS.p_max, BOUNDS.q_max, BOUNDS.r_max])
    sc = np.array([_scaled(om[j], F[j], F[j], 0.0, 0.0) for j in range(3)]).T
    return om, sc, (F + om) * (F - om)


def _R2(phi, theta):
    """w = R2 Euler' (3), (6), E1."""
    sf, cf, st, ct = math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta)
    return np.array([[1.0, 0.0, -st], [0.0, cf, sf * ct], [0.0, -sf, cf * ct]])


def _rbf(theta, centres, width):
    """s's of the Gaussian basis (19), (20): sum_n exp(-|Theta - Y_n|^2 / kappa^2)^2."""
    d2 = ((np.array(theta)[None, :] - np.array(centres)) ** 2).sum(1)
    return float((np.exp(-d2 / width**2) ** 2).sum())


@pytest.mark.parametrize("implementation", IMPLEMENTATIONS)
def test_speed_loop_thrust_30(implementation):
    """T_x0 of (30) at the first tick: alpha_v from its seven terms, F0 the nominal aerodynamic force
    at the last command (the trim elevator), the RBF term with Phi^_v = Phi_v0, then both tanh terms."""
    c, [(tel, Wa), _], g = _fly(implementation)
    s, r, m = _state(0), _ref(0), AF.mass_kg
    Vt = s.V - r.V
    xi, eta, mu = _scaled(Vt, r.V - BOUNDS.V_min, BOUNDS.V_max - r.V, r.V_dot, -r.V_dot)
    assert (tel["xi_v"], tel["eta_v"], tel["mu_v"]) == pytest.approx((xi, eta, mu), rel=1e-12)
    Fx, Fy, Fz = forces_moments(AF, s.u, s.v, s.w, s.p, s.q, s.r, 0.0, TP.elevator, 0.0, RHO)[:3]
    gb = G0 * np.array([-math.sin(s.theta), math.sin(s.phi) * math.cos(s.theta), math.cos(s.phi) * math.cos(s.theta)])
    vel = np.array([s.u, s.v, s.w])
    known = vel @ (gb + np.array([Fx, Fy, Fz]) / m) / s.V  # v'(R1'g + F0/m)/V
    theta = [s.u, s.v, s.w, s.phi, s.theta, s.psi, s.p, s.q, s.r, 0.0, TP.elevator, 0.0]
    vXi = xi * eta * (vel @ vel) * _rbf(theta, default_centres(TP.V), g.rbf_width_v)  # v' Xi_v, Xi_v of (20)
    alpha = (g.c_v1 / eta * _sig(xi, 2 * g.p_v - 1) + g.c_v2 / eta * _sig(xi, 2 * g.q_v - 1)
             + g.Phi_v0 * vXi / (2 * g.h_v1**2 * s.V**2) + known
             + xi * eta * (vel @ vel) / (2 * g.h_v2**2 * s.V**2) - r.V_dot + mu / eta)  # fmt: skip
    assert tel["alpha_v"] == pytest.approx(alpha, rel=1e-12)
    zeta = s.u / (m * s.V)  # zeta_v = u / (m V)
    b, gv, e = g.beta_v0, g.g_v0, g.eps_v
    T = -(alpha * b / zeta) * math.tanh(xi * eta * alpha * b / e) - gv * math.tanh(xi * eta * gv * zeta / e)
    assert 0.05 < abs(math.tanh(xi * eta * alpha * b / e)) < 0.95  # neither term saturated: both matter
    assert tel["T0"] == pytest.approx(T, rel=1e-12)
    assert c.last_delta != [0.0, TP.elevator, 0.0]  # F0 of the next tick is at this command


@pytest.mark.parametrize("implementation", IMPLEMENTATIONS)
def test_speed_adaptive_laws_31_to_33(implementation):
    """Phi^_v, g^_v, beta^_v one explicit Euler step of (31) (with V^2, E17), (32), (33)."""
    _, [(t0, _), (t1, _)], g = _fly(implementation)
    s, m = _state(0), AF.mass_kg
    xe, zeta, V2 = t0["xi_v"] * t0["eta_v"], s.u / (m * s.V), s.V**2
    vel2 = s.u**2 + s.v**2 + s.w**2
    theta = [s.u, s.v, s.w, s.phi, s.theta, s.psi, s.p, s.q, s.r, 0.0, TP.elevator, 0.0]
    vXi = xe * vel2 * _rbf(theta, default_centres(TP.V), g.rbf_width_v)
    (g1, g2, g3), (s1, s2, s3) = g.gamma_v, g.sigma_v
    Phi = t0["Phi_v"] + DT * (g1 * xe * vXi / (2 * g.h_v1**2 * V2) - g1 * s1 * t0["Phi_v"])
    gg = t0["g_v"] + DT * (g2 * abs(xe) * zeta - g2 * s2 * t0["g_v"])
    beta = t0["beta_v"] + DT * (g3 * xe * t0["alpha_v"] - g3 * s3 * t0["beta_v"])
    assert (t1["Phi_v"], t1["g_v"], t1["beta_v"]) == pytest.approx((Phi, gg, beta), rel=1e-12)
    assert t1["Phi_v"] != t0["Phi_v"] and t1["beta_v"] != t0["beta_v"]


@pytest.mark.parametrize("implementation", IMPLEMENTATIONS)
def test_virtual_control_54(implementation):
    """xi_wc of (54) at the first tick: w_c = -R2 [(K2 xi |xi|^(2p-2) + K3 xi |xi|^(2q-2) + mu) / eta
    - lambda_i phi_r' - lambda2 sum_j a_ij phi~_j'] / lambda_i, xi_wc = K1^-1 w_c (E9), from e_phi of
    (25) with the neighbour's message and its bounds (E13)."""
    _, [(tel, _), _], g = _fly(implementation)
    err, rate, e_phi, (xi, eta, mu), lam, nb_rate, rd = _attitude(0, g)
    assert [tel[f"e_{a}"] for a in L.AXES] == pytest.approx(list(e_phi), rel=1e-12)
    assert [tel[f"xi_{a}"] for a in L.AXES] == pytest.approx(list(xi), rel=1e-12)
    assert [tel[f"eta_{a}"] for a in L.AXES] == pytest.approx(list(eta), rel=1e-12)
    assert [tel[f"mu_{a}"] for a in L.AXES] == pytest.approx(list(mu), rel=1e-12)
    n = np.linalg.norm(xi)
    inner = (np.array(g.K2) * xi * n ** (2 * g.p_phi - 2) + np.array(g.K3) * xi * n ** (2 * g.q_phi - 2) + mu) / eta
    inner -= lam * rd + g.lambda2 * nb_rate
    s = _state(0)
    w_c = -_R2(s.phi, s.theta) @ inner / lam
    _, _, K1 = _rates(0)
    assert [tel[f"xi_wc_{w}"] for w in L.RATES] == pytest.approx(list(w_c / K1), rel=1e-12)
    assert tel["lambda_i"] == pytest.approx(lam, rel=1e-15)


@pytest.mark.parametrize("implementation", IMPLEMENTATIONS)
def test_filter_55(implementation):
    """(55) at the second tick: xi_wd' = -kappa (y |y|^(r1-1) + y |y|^(r2-1)), y = xi_wd - xi_wc,
    r1 = 2 q_phi - 1, r2 = 2 p_phi - 1 (E8); and the filter's step to the next tick with xi_wc held:
    four RK4 sub-steps (E8), within 1e-7 of a fine RK4 integration of (55) (2000 steps over dt)."""
    c, [(t0, _), (t1, W1)], g = _fly(implementation)
    y = np.array([t1[f"xi_wd_{w}"] - t1[f"xi_wc_{w}"] for w in L.RATES])
    assert np.linalg.norm(y) > 0.0  # the first tick started the filter at xi_wc; the second has a lag
    r1, r2, kap = 2 * g.q_phi - 1, 2 * g.p_phi - 1, g.kappa_filter

    def rhs(yv):
        n = np.linalg.norm(yv)
        return -kap * (yv * n ** (r1 - 1) + yv * n ** (r2 - 1)) if n > 0 else 0.0 * yv

    assert list(_scratch(W1, L.S_XI_WD_DOT)) == pytest.approx(list(rhs(y)), rel=1e-12)

    def rk4(n: int) -> np.ndarray:
        yy, h = y.copy(), DT / n
        for _ in range(n):
            k1 = rhs(yy)
            k2 = rhs(yy + 0.5 * h * k1)
            k3 = rhs(yy + 0.5 * h * k2)
            k4 = rhs(yy + h * k3)
            yy = yy + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        return yy

    wc = np.array([t1[f"xi_wc_{w}"] for w in L.RATES])
    # the law's scheme (4 RK4 sub-steps of |y|, the direction of y being invariant) is 4 RK4 sub-steps of y
    assert c.xi_wd == pytest.approx(list(wc + rk4(4)), rel=1e-12)
    # and close to the solution of (55): a fine integration
    assert c.xi_wd == pytest.approx(list(wc + rk4(2000)), rel=1e-7)


@pytest.mark.parametrize("implementation", IMPLEMENTATIONS)
def test_attitude_law_34_E11_and_adaptive_laws_35_36(implementation):
    """(34) at the second tick: zeta_w from its terms (the coupling lambda_i K1 (R2^-1)' eta_phi
    xi_phi, J0^-1 (-w x J0 w) (E4) and J0^-1 N0 with N0 the nominal moment without control, mu_w,
    the RBF term with Xi_w = e eta s's, Young's term, -xi_wd'), the scalar gain E11
    g = beta^2 |zeta|^2 / sqrt(beta^2 |e|^2 |zeta|^2 + eps), delta_0 = -(J0^-1 C0)' eta_w^-1 e_w g
    with C0 of (10) at the measured airspeed and the nominal density; then Phi^_w and beta^_w one
    Euler step of (35), (36)."""
    c, [_, (t1, W1)], g = _fly(implementation)
    s = _state(1)
    om, (xi_w, eta_w, mu_w), K1 = _rates(1)
    assert [t1[f"xi_w_{w}"] for w in L.RATES] == pytest.approx(list(xi_w), rel=1e-12)
    assert [t1[f"mu_w_{w}"] for w in L.RATES] == pytest.approx(list(mu_w), rel=1e-12)
    _, _, _, (xi_p, eta_p, _), lam, _, _ = _attitude(1, g)
    e = xi_w - np.array([t1[f"xi_wd_{w}"] for w in L.RATES])  # e_w = xi_w - xi_wd
    assert [t1[f"e_w_{w}"] for w in L.RATES] == pytest.approx(list(e), rel=1e-12)
    J0 = np.array(AF.inertia)
    J0inv = np.linalg.inv(J0)
    R2inv = np.linalg.inv(_R2(s.phi, s.theta))
    N0 = np.array(forces_moments(AF, s.u, s.v, s.w, s.p, s.q, s.r, 0.0, 0.0, 0.0, RHO)[3:])
    delta_f = [t1[f"delta_f_{a}"] for a in L.SURF]
    theta = [s.u, s.v, s.w, s.phi, s.theta, s.psi, s.p, s.q, s.r, *delta_f]
    Xi = e * eta_w * _rbf(theta, default_centres(TP.V), g.rbf_width_w)
    ne = np.linalg.norm(e)
    y = np.array([t1[f"xi_wd_{w}"] - t1[f"xi_wc_{w}"] for w in L.RATES])
    ny = np.linalg.norm(y)
    r1, r2 = 2 * g.q_phi - 1, 2 * g.p_phi - 1
    xi_wd_dot = -g.kappa_filter * (y * ny ** (r1 - 1) + y * ny ** (r2 - 1))
    Phi, beta = t1["Phi_w"], t1["beta_w"]
    zeta = (np.array(g.K4) * e * ne ** (2 * g.p_phi - 2) + np.array(g.K5) * e * ne ** (2 * g.q_phi - 2)
            + lam * K1 * (R2inv.T @ (eta_p * xi_p)) + eta_w * (J0inv @ -np.cross(om, J0 @ om))
            + eta_w * (J0inv @ N0) + mu_w + Phi * eta_w * Xi / (2 * g.h_w1**2)
            + eta_w**2 * e / (2 * g.h_w2**2) - xi_wd_dot)  # fmt: skip
    assert [t1[f"zeta_w_{w}"] for w in L.RATES] == pytest.approx(list(zeta), rel=1e-12)
    zz = zeta @ zeta
    gain = beta**2 * zz / math.sqrt(beta**2 * ne**2 * zz + g.eps_w)  # E11
    assert _scratch(W1, L.S_GAIN, 1)[0] == pytest.approx(gain, rel=1e-12)
    B = J0inv @ np.array(control_effectiveness(AF, 0.5 * RHO * s.V**2))
    delta0 = -B.T @ (e / eta_w) * gain
    assert [t1[f"delta0_{a}"] for a in L.SURF] == pytest.approx(list(delta0), rel=1e-12)
    assert [t1[f"delta_ff_{a}"] for a in L.SURF] == [0.0, 0.0, 0.0]  # the printed law: no feedforward
    (g1, g2), (s1, s2) = g.gamma_w, g.sigma_w
    dPhi = g1 * (e @ (eta_w * Xi)) / (2 * g.h_w1**2) - s1 * g1 * Phi  # (35)
    dbeta = g2 * (e @ zeta) - s2 * g2 * beta  # (36)
    assert (c.Phi_w, c.beta_w) == pytest.approx((Phi + DT * dPhi, beta + DT * dbeta), rel=1e-12)
