"""The paper's controller, term by term: scalings (23)-(29), the filter (55), adaptive laws
(31)-(36), and the distributed structure (25)."""

import dataclasses
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flightsim import controllers
from flightsim.airframe import load_airframe
from flightsim.atmosphere import isa_density
from flightsim.control import Bounds, ControllerContext, Message
from flightsim.controllers._scaling import scale, sig
from flightsim.controllers.fixed_time_ftc import FixedTimeFTC, FixedTimeGains, filter_step, settling_bound
from flightsim.errors import ConstraintViolation
from flightsim.plants.base import State
from flightsim.reference import PiecewiseReference
from flightsim.trim import trim

bound = st.floats(0.01, 100.0)


@given(bound, bound, st.floats(0.0, 1.0, exclude_max=True))
def test_scaling_finite_inside_and_grows_at_the_bounds(F1, F2, frac):
    x = -F1 + frac * (F1 + F2)  # anywhere in [-F1, F2)
    if x <= -F1:
        with pytest.raises(ConstraintViolation):
            scale(x, F1, F2)
        return
    xi, eta, mu = scale(x, F1, F2)
    assert math.isfinite(xi) and eta > 0 and mu == 0.0
    assert (xi > 0) == (x > 0)


@given(bound, bound)
def test_scaling_unbounded_at_the_bounds_and_undefined_beyond(F1, F2):
    big = [abs(scale(F2 * (1 - 10.0**-k), F1, F2)[0]) for k in (2, 4, 6)]
    assert big[0] < big[1] < big[2] and big[2] > 1e5 / (F1 + F2)
    for x in (F2, F2 * 1.01 + 1e-9, -F1, -F1 * 1.01 - 1e-9):
        with pytest.raises(ConstraintViolation):
            scale(x, F1, F2)


def test_eta_and_mu_match_finite_differences_along_a_trajectory():
    """xi' = eta x' + mu (24), (27), (29) with time-varying bounds (erratum E16: mu's sign)."""

    def x(t):
        return 0.8 * math.sin(1.3 * t)

    def F1(t):
        return 2.0 + 0.5 * math.cos(0.7 * t)

    def F2(t):
        return 1.5 + 0.3 * math.sin(0.9 * t)

    def d(f, t, h=1e-6):
        return (f(t + h) - f(t - h)) / (2 * h)

    for t in [0.1 * k for k in range(60)]:
        xi, eta, mu = scale(x(t), F1(t), F2(t), d(F1, t), d(F2, t))
        xi_dot = d(lambda s: scale(x(s), F1(s), F2(s))[0], t)
        assert xi_dot == pytest.approx(eta * d(x, t) + mu, rel=1e-6, abs=1e-9)
        # eta alone is the partial derivative in x (E5: numerator F1 F2 + x^2)
        f1, f2 = F1(t), F2(t)
        assert eta == pytest.approx(d(lambda s, f1=f1, f2=f2: scale(s, f1, f2)[0], x(t)), rel=1e-6)


def test_sig():
    assert sig(-4.0, 0.5) == -2.0 and sig(4.0, 0.5) == 2.0 and sig(0.0, 0.6) == 0.0


@settings(max_examples=40)
@given(st.lists(st.floats(-50, 50), min_size=3, max_size=3), st.floats(0.5, 50.0))
def test_fixed_time_filter_converges_from_any_start(y0, kappa):
    """y' = -kappa (y|y|^(r1-1) + y|y|^(r2-1)) reaches 0 within the fixed-time bound
    1/(kappa (1 - r1)) + 1/(kappa (r2 - 1)), whatever y0, and never overshoots."""
    r1, r2, dt = 0.6, 1.4, 0.002
    y = list(y0)
    bound_s = 1 / (kappa * (1 - r1)) + 1 / (kappa * (r2 - 1))
    n0 = math.sqrt(sum(v * v for v in y))
    t = 0.0
    while t < bound_s + dt:
        y_new = filter_step(y, kappa, r1, r2, dt)
        for a, b in zip(y, y_new):
            assert a * b >= 0  # same direction, no sign change
        y = y_new
        t += dt
    assert math.sqrt(sum(v * v for v in y)) <= 1e-12 * max(1.0, n0)


# --- a controller instance -------------------------------------------------------------------


def ctx(index=1, neighbours=None, **extra):
    af = load_airframe("aerosonde")
    rho = isa_density(150.0)
    tp = trim(af, 40.0, rho)
    r = math.radians
    b = Bounds(0.0, 100.0, r(60), r(60), r(180), r(10), r(10), r(5))
    return ControllerContext(index, 0.002, af, b, neighbours or {}, 1.0, tp, rho, extra)


def state(tp, **kw):
    s = dict(t=0.0, north=0, east=0, down=-150, h=150, u=tp.u, v=0.0, w=tp.w, V=tp.V, alpha=tp.alpha, beta=0.0,
             phi=0.0, theta=tp.theta, psi=0.0, p=0.0, q=0.0, r=0.0)  # fmt: skip
    s.update(kw)
    return State(**s)


REF = PiecewiseReference([0.0], [(40.0, 0.0, 0.0, 0.0)], (40.0, 0.0, 0.0, 0.0), (1.0, 1.3, 1.3, 1.3))


def test_registered_and_gains_validated():
    assert controllers.get("fixed-time-ftc") is FixedTimeFTC
    with pytest.raises(ValueError):
        FixedTimeGains.model_validate({"p_v": 0.9})  # p > 1
    with pytest.raises(ValueError):
        FixedTimeGains.model_validate({"K4": [1, 2]})


def test_distributed_error_uses_only_neighbours_messages():
    c = ctx(index=2, neighbours={1: 1.0})
    s = state(c.trim, phi=0.02)
    ref = REF(0.0)
    msg1 = Message(1, 0.0, (0.05, 0.0, 0.0), (0.0, 0.0, 0.0))
    msg3 = Message(3, 0.0, (-0.3, 0.2, 0.1), (0.0, 0.0, 0.0))  # UAV 3 is not a neighbour
    g = FixedTimeGains()
    a = FixedTimeFTC(c, g)
    a.update(0.0, s, ref, {1: msg1})
    b = FixedTimeFTC(c, g)
    b.update(0.0, s, ref, {1: msg1, 3: msg3})
    assert a.telemetry()["e_phi"] == b.telemetry()["e_phi"]
    # (25): e = lambda1 phi~ + lambda2 a_21 (phi~_2 - phi~_1)
    assert a.telemetry()["e_phi"] == pytest.approx(g.lambda1 * 0.02 + g.lambda2 * (0.02 - 0.05))
    assert a.telemetry()["lambda_i"] == g.lambda1 + g.lambda2 * 1.0


def test_a_uav_without_links_gets_no_coupling_term():
    c = ctx(index=1, neighbours={})
    s = state(c.trim, phi=0.02, theta=c.trim.theta + 0.01)
    f = FixedTimeFTC(c, FixedTimeGains())
    f.update(0.0, s, REF(0.0), {2: Message(2, 0.0, (0.3, 0.3, 0.3), (0.1, 0.1, 0.1))})
    tel = f.telemetry()
    assert tel["e_phi"] == pytest.approx(FixedTimeGains().lambda1 * 0.02)
    assert tel["lambda_i"] == FixedTimeGains().lambda1


def test_controller_stops_at_a_constraint_boundary():
    c = ctx()
    f = FixedTimeFTC(c, FixedTimeGains())
    with pytest.raises(ConstraintViolation, match="q"):
        f.update(0.0, state(c.trim, q=math.radians(10.0)), REF(0.0), {})
    with pytest.raises(ConstraintViolation, match="V - V_r"):
        f.update(0.0, state(c.trim, V=100.0, u=100.0), REF(0.0), {})


def _rates(f, s, ref):
    """Adaptive-law rates, from two consecutive estimates."""
    names = ("Phi_v", "g_v", "beta_v", "Phi_w", "beta_w")
    before = [getattr(f, n) for n in names]
    f.update(0.0, s, ref, {})
    return {n: (getattr(f, n) - b) / f.ctx.dt for n, b in zip(names, before)}


def test_adaptive_laws_signs_and_leakage():
    c = ctx()
    g = FixedTimeGains(gamma_v=[2.0, 3.0, 4.0], sigma_v=[0.1, 0.2, 0.3], gamma_w=[2.0, 5.0], sigma_w=[0.1, 0.2])
    ref = REF(0.0)
    # (32): g^' = gamma2 |xi eta| zeta - gamma2 sigma2 g^ : grows with any speed error, from 0
    f = FixedTimeFTC(c, g)
    r = _rates(f, state(c.trim, V=38.0, u=38.0 * math.cos(c.trim.alpha)), ref)
    tel = f.telemetry()
    assert r["g_v"] > 0 and r["Phi_v"] >= 0
    zeta = 38.0 * math.cos(c.trim.alpha) / (c.airframe.mass_kg * 38.0)
    assert r["g_v"] == pytest.approx(3.0 * abs(tel["xi_v"] * tel["eta_v"]) * zeta, rel=1e-9)
    # (33): beta^' = gamma3 (xi eta alpha - sigma3 beta^)
    assert r["beta_v"] == pytest.approx(4.0 * (tel["xi_v"] * tel["eta_v"] * tel["alpha_v"] - 0.3 * 1.0), rel=1e-9)
    # pure leakage at zero error: each estimate decays at gamma sigma
    g2 = FixedTimeGains(gamma_v=[2.0, 3.0, 4.0], sigma_v=[0.1, 0.2, 0.3], Phi_v0=5.0, g_v0=2.0, beta_v0=1.5,
                        gamma_w=[2.0, 5.0], sigma_w=[0.1, 0.2], Phi_w0=3.0, beta_w0=1.2, rbf_width_v=1e-3,
                        rbf_width_w=1e-3)  # fmt: skip
    f = FixedTimeFTC(c, g2)
    s0 = state(c.trim)
    f.update(0.0, s0, ref, {})  # first tick sets the filter state
    r = _rates(f, s0, ref)
    assert r["g_v"] == pytest.approx(-3.0 * 0.2 * f.g_v / (1 - 3.0 * 0.2 * 0.002), rel=1e-3)
    assert r["Phi_v"] == pytest.approx(-2.0 * 0.1 * 5.0, rel=1e-2)
    assert r["Phi_w"] == pytest.approx(-2.0 * 0.1 * 3.0, rel=1e-2)


def test_settling_bound_of_lemma_1():
    g = FixedTimeGains(c_v1=2.0, c_v2=3.0, sigma_v=[10.0, 10.0, 10.0], p_v=1.5, q_v=0.5, tmax_phi=0.5)
    T = settling_bound(g)["T_max_v"]
    chi1, chi2 = 2.0 * 2**1.5, 3.0 * 2**0.5
    assert T == pytest.approx(1 / (chi1 * 0.5 * 0.5) + 1 / (chi2 * 0.5 * 0.5))


def test_controller_sees_only_its_own_state():
    """The update signature carries one state; the context holds no plant or other UAV."""
    import inspect

    params = list(inspect.signature(FixedTimeFTC.update).parameters)
    assert params == ["self", "t", "state", "reference", "neighbours"]
    c = ctx(index=2, neighbours={1: 1.0, 3: 1.0})
    for f in dataclasses.fields(c):
        assert f.name not in ("plants", "states", "simulation")


@pytest.mark.parametrize("V", [30.0, 40.0, 60.0])
def test_cancel_trim_feedforward_is_the_trim_elevator(V):
    """nominal_moment: cancel_trim cancels the moment at the current alpha: in a trimmed state its
    feedforward equals the elevator the trim solver (scipy root on the full force and moment balance,
    an independent computation) finds, and it has no lateral part."""
    af = load_airframe("aerosonde")
    rho = isa_density(150.0)
    tp = trim(af, V, rho, gamma=0.0)
    c = FixedTimeFTC(ctx(), FixedTimeGains(nominal_moment="cancel_trim"))
    c.reset(state(tp), REF(0.0))
    c.update(0.0, state(tp), REF(0.0), {})
    tel = c.telemetry()
    assert tel["delta_ff_elevator"] == pytest.approx(tp.elevator, rel=1e-6, abs=1e-9)
    assert tel["delta_ff_aileron"] == pytest.approx(0.0, abs=1e-12)
    assert tel["delta_ff_rudder"] == pytest.approx(0.0, abs=1e-12)
    # with sideslip and body rates the feedforward is unchanged: they stay with the airframe
    c.update(0.002, state(tp, beta=0.05, v=0.05 * V, p=0.1, q=0.05, r=0.05), REF(0.002), {})
    assert c.telemetry()["delta_ff_elevator"] == pytest.approx(tel["delta_ff_elevator"], rel=1e-3)
    assert c.telemetry()["delta_ff_rudder"] == pytest.approx(0.0, abs=1e-12)


def test_sideslip_cancel_fraction_blends_the_sideslip_moment_linearly():
    """With sideslip, d_ff(k) = d_ff(0) + k (d_ff(1) - d_ff(0)): k = 0 cancels the trim moment only
    (no lateral part), k = 1 the whole static moment, sideslip (weathercock and dihedral) included."""
    af = load_airframe("aerosonde")
    tp = trim(af, 40.0, isa_density(150.0), gamma=0.0)
    beta = math.radians(3.0)
    s = state(tp, beta=beta, v=tp.V * math.sin(beta), u=tp.u * math.cos(beta), w=tp.w * math.cos(beta))
    ff = {}
    for k in (0.0, 0.5, 1.0):
        c = FixedTimeFTC(ctx(), FixedTimeGains(nominal_moment="cancel_trim", sideslip_cancel_fraction=k))
        c.reset(s, REF(0.0))
        c.update(0.0, s, REF(0.0), {})
        c.update(0.002, s, REF(0.002), {})
        tel = c.telemetry()
        ff[k] = [tel[f"delta_ff_{n}"] for n in ("aileron", "elevator", "rudder")]
    assert ff[0.0][0] == 0.0 and ff[0.0][2] == 0.0
    assert abs(ff[1.0][0]) > 1e-4 and abs(ff[1.0][2]) > 1e-4
    for j in range(3):
        assert ff[0.5][j] == pytest.approx(0.5 * (ff[0.0][j] + ff[1.0][j]), rel=1e-9, abs=1e-15)


# --- extensions: the moment estimate and the direction-keeping rate shaping ----------------------


def test_moment_estimate_integrates_the_rate_error_with_leakage_and_projection():
    """D^' = gamma_D (w - K1 xi_wd) - gamma_D sigma_D D^ (explicit Euler at dt), projected onto
    |D^_k| <= D_max: it grows towards a rate above the filtered command and stops at the bound."""
    c = ctx()
    g = FixedTimeGains(moment_estimate_gain=10.0, moment_estimate_leakage=0.5, moment_estimate_max_radps2=0.3)
    f = FixedTimeFTC(c, g)
    s = state(c.trim, p=0.05, q=-0.02, r=0.01)
    f.update(0.0, s, REF(0.0), {})  # sets the filter state
    D_prev = [0.2, -0.1, 0.0]
    f.D_hat = D_prev
    xi_wd = f.xi_wd
    f.update(0.002, s, REF(0.002), {})
    tel = f.telemetry()
    assert [tel["D_hat_p"], tel["D_hat_q"], tel["D_hat_r"]] == D_prev  # logged: the estimate in use
    F = (c.bounds.p_max, c.bounds.q_max, c.bounds.r_max)
    for k, w in enumerate((s.p, s.q, s.r)):
        rate = 10.0 * (w - (F[k] + w) * (F[k] - w) * xi_wd[k]) - 10.0 * 0.5 * D_prev[k]
        want = min(max(D_prev[k] + 0.002 * rate, -0.3), 0.3)
        assert f.D_hat[k] == pytest.approx(want, rel=1e-12, abs=1e-15)
    # without leakage, a roll rate held above its command: the estimate of an unmodelled roll
    # acceleration grows monotonically, up to D_max exactly
    f = FixedTimeFTC(c, g.model_copy(update={"moment_estimate_leakage": 0.0}))
    s = state(c.trim, p=0.15)
    seen = [0.0]
    for k in range(3000):
        f.update(0.002 * k, s, REF(0.002 * k), {})
        assert f.D_hat[0] >= seen[-1]
        seen.append(f.D_hat[0])
    assert seen[1] > 0.0 and f.D_hat[0] == 0.3


def test_moment_estimate_is_cancelled_through_the_control_effectiveness():
    """The estimate adds the deflection d_D with (J0^-1 C0) d_D = -D^ to delta_0 (checked with numpy
    against flightsim.aero's C0, independent of the controller's 3x3 helpers)."""
    import numpy as np

    from flightsim.aero import control_effectiveness

    c = ctx()
    s = state(c.trim, p=0.01)
    ff = {}
    for D in ([0.0, 0.0, 0.0], [0.4, -0.3, 0.2]):
        f = FixedTimeFTC(c, FixedTimeGains(nominal_moment="cancel_trim", moment_estimate_gain=1.0))
        f.update(0.0, s, REF(0.0), {})
        f.D_hat = D
        f.update(0.002, s, REF(0.002), {})
        tel = f.telemetry()
        ff[tuple(D)] = np.array([tel[f"delta_ff_{n}"] for n in ("aileron", "elevator", "rudder")])
    d_D = ff[(0.4, -0.3, 0.2)] - ff[(0.0, 0.0, 0.0)]
    C0 = np.array(control_effectiveness(c.airframe, 0.5 * c.rho_nominal * s.V**2))
    B = np.linalg.inv(np.array(c.airframe.inertia)) @ C0
    assert B @ d_D == pytest.approx([-0.4, 0.3, -0.2], rel=1e-9)


def test_vector_rate_shaping_keeps_the_direction_of_the_virtual_control():
    """rate_command_shaping vector scales the whole body-rate command of (54) by tanh(n)/n, so a
    large heading demand at a pitch angle does not leak into a roll command (axis shaping turns it)."""
    c = ctx()
    s = state(c.trim, theta=math.radians(8.0), phi=math.radians(3.0))
    ref = PiecewiseReference([0.0], [(40.0, 0.0, math.radians(8.0), 2.5)], (40.0, 0.0, math.radians(8.0), 2.5),
                             (1.0, 1.3, 1.3, 1.3))(0.0)  # fmt: skip
    F = (c.bounds.p_max, c.bounds.q_max, c.bounds.r_max)
    wc = {}
    for name, extra in (("none", {"rate_command_fraction": None}),
                        ("vector", {"rate_command_fraction": 0.7, "rate_command_shaping": "vector"}),
                        ("axis", {"rate_command_fraction": 0.7, "rate_command_shaping": "axis"})):  # fmt: skip
        f = FixedTimeFTC(c, FixedTimeGains(**extra))
        f.update(0.0, s, ref, {})
        tel = f.telemetry()
        wc[name] = [tel[f"xi_wc_{a}"] * F[k] * F[k] for k, a in enumerate("pqr")]  # K1 = F^2 at w = 0
    n = max(abs(wc["none"][k]) / (0.7 * F[k]) for k in range(3))
    assert n > 3  # a large demand: the shaping is active
    for k in range(3):
        assert wc["vector"][k] == pytest.approx(wc["none"][k] * math.tanh(n) / n, rel=1e-9)
        assert abs(wc["vector"][k]) <= 0.7 * F[k]
    # axis shaping caps each axis alone: the roll share of the command is much larger than the
    # unshaped direction has it
    ratio = lambda w: abs(w[0]) / abs(w[2])  # noqa: E731
    assert ratio(wc["axis"]) > 2 * ratio(wc["none"])
    assert ratio(wc["vector"]) == pytest.approx(ratio(wc["none"]), rel=1e-9)


def test_euler_rate_limit_stops_the_heading_demand_leaking_into_roll():
    """rate_command_shaping euler limits the Euler-rate demand of (54) to +-c F_k before R2: below
    the limit it is the per-axis shaping exactly; a huge heading demand at a pitch angle leaks at
    most sin(theta) c F_r into p (per-axis shaping lets -sin(theta) psi_c' through whole)."""
    c = ctx()
    F = (c.bounds.p_max, c.bounds.q_max, c.bounds.r_max)

    def wc(s, ref, shaping):
        f = FixedTimeFTC(c, FixedTimeGains(rate_command_fraction=0.7, rate_command_shaping=shaping))
        f.update(0.0, s, ref, {})
        tel = f.telemetry()
        K1 = [(F[k] + w) * (F[k] - w) for k, w in enumerate((s.p, s.q, s.r))]
        return [tel[f"xi_wc_{a}"] * K1[k] for k, a in enumerate("pqr")]

    # a small error: the Euler-rate demand is under 2 F_k, so nothing changes
    small = state(c.trim, phi=math.radians(0.3), theta=c.trim.theta + math.radians(0.2))
    assert wc(small, REF(0.0), "euler") == wc(small, REF(0.0), "axis")
    # a 143 deg heading error at 8 deg of pitch
    theta = math.radians(8.0)
    s = state(c.trim, theta=theta)
    ref = PiecewiseReference([0.0], [(40.0, 0.0, theta, 2.5)], (40.0, 0.0, theta, 2.5), (1.0, 1.3, 1.3, 1.3))(0.0)
    axis, euler = wc(s, ref, "axis"), wc(s, ref, "euler")
    lim_p = 0.7 * F[0]
    assert abs(axis[0]) > 0.9 * lim_p  # the leak saturates p
    bound = lim_p * math.tanh(math.sin(theta) * 2.0 * F[2] / lim_p)  # phi' demand is 0 here
    assert abs(euler[0]) <= bound * (1 + 1e-12)
    assert abs(euler[2]) > 0.9 * 0.7 * F[2]  # the heading demand still gets its rate


# --- the derived rate-command cap (rate_command_cap: derived) ---------------------------------------


def _brute_lambda_min(af, weighting: str, F, w) -> float:
    """The smallest eigenvalue of sym(eta_w B W B' eta_w^-1) at the body rates w (rad/s), straight
    from the definitions: B = J0^-1 C0 at 40 m/s, W of (34)'s input weighting, eta_w of (28)."""
    import numpy as np

    from flightsim.aero import control_effectiveness

    B = np.linalg.inv(np.array(af.inertia)) @ np.array(control_effectiveness(af, 0.5 * 1.225 * 40.0**2))
    W = np.eye(3) if weighting == "none" else np.diag([1.0 / sum(B[i, k] ** 2 for i in range(3)) for k in range(3)])
    eta = np.array([(F[k] ** 2 + w[k] ** 2) / (F[k] ** 2 - w[k] ** 2) ** 2 for k in range(3)])
    M = np.diag(eta) @ B @ W @ B.T @ np.diag(1.0 / eta)
    return float(np.linalg.eigvalsh(0.5 * (M + M.T))[0])


def _perturbed_aerosonde():
    af = load_airframe("aerosonde")  # inertia off by +30 % in roll, -20 % in yaw, Jxz x 1.5
    return dataclasses.replace(af, Jx=1.3 * af.Jx, Jz=0.8 * af.Jz, Jxz=1.5 * af.Jxz)


@pytest.mark.parametrize("aircraft", ["aerosonde", "a4", "perturbed"])
@pytest.mark.parametrize("weighting", ["equalise_scheduled", "none"])
def test_derived_cap_is_where_the_quadratic_form_of_34_is_positive(aircraft, weighting):
    """The controller's derived cap against a brute-force eigenvalue computation: at 3000 random
    rates inside its box (fractions / safety of the bounds) sym(eta_w B W B' eta_w^-1) has a positive
    smallest eigenvalue; 0.2 % beyond the box along each axis that binds (the others at 0) it has
    not. The per-axis limits also agree with the claims study's own bisection (positivity_caps)."""
    import numpy as np

    from flightsim.studies.claims import positivity_caps

    af = _perturbed_aerosonde() if aircraft == "perturbed" else load_airframe(aircraft)
    base = ctx()
    c = dataclasses.replace(base, airframe=af, trim=trim(af, 40.0 if aircraft != "a4" else 120.0, base.rho_nominal))
    safety = 0.9
    f = FixedTimeFTC(c, FixedTimeGains(rate_command_cap="derived", input_weighting=weighting,
                                       rate_command_cap_safety=safety))  # fmt: skip
    F = (c.bounds.p_max, c.bounds.q_max, c.bounds.r_max)
    box = [s / safety for s in f.rate_fractions]
    rng = np.random.default_rng(7)
    for x in rng.uniform(-1.0, 1.0, size=(3000, 3)):
        w = [x[k] * box[k] * F[k] for k in range(3)]
        assert _brute_lambda_min(af, weighting, F, w) > 0.0, (x, box)
    corner = [box[k] * F[k] for k in range(3)]
    assert _brute_lambda_min(af, weighting, F, corner) > 0.0
    alone = positivity_caps(af, weighting, F)
    binding = [k for k, a in enumerate("pqr") if alone[a] is not None]
    assert binding, "no axis binds: the test would not test the limit"
    for k in binding:
        assert box[k] == pytest.approx(alone["pqr"[k]], abs=2e-4)
        w = [0.0, 0.0, 0.0]
        w[k] = 1.002 * box[k] * F[k]
        assert _brute_lambda_min(af, weighting, F, w) < 0.0, k


def test_derived_box_where_the_axes_bind_together():
    """A coupled A = B W B' (all off-diagonals large) and unequal bounds: the box of the axes alone holds
    indefinite points, so the derived box is that box scaled down (scale < 1); brute force: positive
    at random points inside it, and indefinite somewhere in the 2 % larger box."""
    import itertools

    import numpy as np

    from flightsim.controllers.fixed_time_ftc import positivity_box

    A = np.array([[0.636, -0.634, -0.477], [-0.634, 4.159, 2.047], [-0.477, 2.047, 1.9]])
    F = np.array([1.0, 1.423, 1.883])

    def lam(x):
        w = np.asarray(x) * F
        eta = (F**2 + w**2) / (F**2 - w**2) ** 2
        M = np.diag(eta) @ A @ np.diag(1.0 / eta)
        return float(np.linalg.eigvalsh(0.5 * (M + M.T))[0])

    got = positivity_box(A, F)
    assert got["scale"][0] < 0.9
    box = np.array(got["box"])
    grid = [np.array(p) for p in itertools.product(*[np.linspace(0.0, 1.0, 21)] * 3)]
    assert min(lam(np.array(got["alone"]) * p) for p in grid) < 0.0  # the axes-alone box is not enough
    rng = np.random.default_rng(1)
    assert all(lam(x * box) > 0.0 for x in rng.uniform(-1.0, 1.0, size=(3000, 3)))
    assert min(lam(1.02 * box * p) for p in grid) < 0.0


def test_derived_cap_depends_on_the_shape_of_B_and_the_ratios_of_the_bounds_only():
    """eta_w,k = F_k^-2 g(w_k / F_k), and sym(eta A eta^-1)_ij = A_ij cosh(log eta_i - log eta_j): a
    common factor on the three bounds, or on B (dynamic pressure), cancels; a change of their ratio
    does not. So a cap derived once holds for bounds that scale together, and is re-derived when
    their ratios move (time-varying bounds)."""
    import numpy as np

    from flightsim.controllers.fixed_time_ftc import derived_rate_fractions

    c = ctx()
    f = FixedTimeFTC(c, FixedTimeGains(rate_command_cap="derived", input_weighting="none"))
    A = f._cap_A
    F = np.array([c.bounds.p_max, c.bounds.q_max, c.bounds.r_max])
    ref = derived_rate_fractions(A, F, 0.9)
    assert ref == f.rate_fractions
    for k in (0.3, 2.7, 40.0):
        assert derived_rate_fractions(A, k * F, 0.9) == pytest.approx(ref, abs=1e-9)
        assert derived_rate_fractions(k * k * A, F, 0.9) == pytest.approx(ref, abs=1e-9)
    other = derived_rate_fractions(A, F * np.array([1.0, 1.0, 1.6]), 0.9)  # r's bound 8 deg/s: a new ratio
    assert abs(other[2] - ref[2]) > 0.01
    # the controller follows: the same fractions at a common scale, re-derived at a new ratio
    assert f._fractions_at(tuple(2.0 * F)) is f.rate_fractions and f.rate_fractions == ref
    assert f._fractions_at(tuple(F * np.array([1.0, 1.0, 1.6]))) == pytest.approx(other, abs=1e-12)


def test_derived_cap_caps_the_virtual_rate_command():
    """A large heading error: (54) asks for far more than the bound; with the derived cap each body
    rate command K1 xi_wc stays within s_k F_k, the s_k from the derivation (not a constant)."""
    c = ctx()
    F = (c.bounds.p_max, c.bounds.q_max, c.bounds.r_max)
    s = state(c.trim, theta=math.radians(3.0))
    ref = PiecewiseReference([0.0], [(40.0, 0.3, 0.2, 1.5)], (40.0, 0.3, 0.2, 1.5), (1.0, 1.3, 1.3, 1.3))(0.0)
    f = FixedTimeFTC(c, FixedTimeGains(rate_command_cap="derived", input_weighting="equalise_scheduled"))
    f.update(0.0, s, ref, {})
    tel = f.telemetry()
    wc = [tel[f"xi_wc_{a}"] * F[k] * F[k] for k, a in enumerate("pqr")]  # K1 = F^2 at w = 0
    fr = f.rate_fractions
    assert fr[2] < fr[0] < fr[1] < 0.9 and fr[2] < 0.7  # r binds first (docs/controller.md)
    for k in range(3):  # s F tanh(.) <= s F (equal once the tanh rounds to 1; K1 xi_wc / K1 rounds too)
        assert abs(wc[k]) <= fr[k] * F[k] * (1.0 + 1e-12)
    assert abs(wc[2]) > 0.99 * fr[2] * F[2]  # saturated: the cap, not the demand, sets it


def test_derived_cap_refuses_what_it_cannot_derive():
    """With a fixed fraction as well: one message naming the field. An airframe whose form is not
    positive even at rest (c172p with the equalising W and bounds 10, 10, 5 deg/s): a ValueError
    at construction naming rate_command_cap, since no cap restores positivity."""
    with pytest.raises(ValueError, match="rate_command_fraction: expected it unset with rate_command_cap derived"):
        FixedTimeGains(rate_command_cap="derived", rate_command_fraction=0.7)
    af = load_airframe("c172p")
    base = ctx()
    c = dataclasses.replace(base, airframe=af, trim=trim(af, 50.0, base.rho_nominal))
    with pytest.raises(ValueError, match="rate_command_cap derived: .* not positive definite even at zero"):
        FixedTimeFTC(c, FixedTimeGains(rate_command_cap="derived", input_weighting="equalise_scheduled"))
    FixedTimeFTC(c, FixedTimeGains(rate_command_cap="derived", input_weighting="none"))  # W = I: it is
