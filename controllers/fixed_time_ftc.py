"""Distributed adaptive fixed-time fault-tolerant control (``fixed-time-ftc``): the paper's law and ours.

Zhang et al., IEEE Systems Journal 16(3), 2022, Section III, per UAV i. Two laws (gain ``law``):
``printed`` is every printed term below and nothing else (where the print is wrong or ambiguous the
reading is listed in docs/paper-errata.md); ``extended`` adds the project's additions (``ADDITIONS``:
trim and sideslip feedforward, input weighting W, the rate-command cap, the moment estimate D^, the
trim start), which are not the paper's and which its proof does not cover as coded
(docs/controller.md). The shipped paper-task scenarios fly ``extended``; the ``*_printed_law``
scenarios fly ``printed``. Results are credited to the law that produced them.

Speed loop (output thrust T_x0):
    V~ = V - V_r, -F_v1 < V~ < F_v2 with F_v1 = V_r - V_min, F_v2 = V_max - V_r       (E13)
    xi_v, eta_v, mu_v                                                                  (23), (24)
    alpha_v = c1/eta sig(xi)^(2p-1) + c2/eta sig(xi)^(2q-1) + Phi^ v'Xi/(2 h1^2 V^2)
              + v'(R1'g + F0/m)/V + xi eta v'v/(2 h2^2 V^2) - V_r' + mu/eta
    T_x0 = -(alpha beta^/zeta) tanh(xi eta alpha beta^/eps) - g^ tanh(xi eta g^ zeta/eps)   (30)
    Phi^' = gamma1 xi eta v'Xi/(2 h1^2 V^2) - gamma1 sigma1 Phi^                        (31), E17
    g^'   = gamma2 |xi eta| zeta - gamma2 sigma2 g^                                    (32)
    beta^' = gamma3 xi eta alpha - gamma3 sigma3 beta^                                 (33)
    zeta_v = u/(m V), Xi_v = xi eta [v_l s_l's_l]_l, s_l the RBF basis (19), (20).

Attitude loop (output delta_0 = [aileron, elevator, rudder]):
    e_phi = lambda1 phi~_i + lambda2 sum_j a_ij (phi~_i - phi~_j)                      (25)
    xi_phi, eta_phi, mu_phi per axis, bounds from the state bounds (E13)               (26), (27)
    xi_w, eta_w, mu_w of the body rates, K1 = diag((F1 + w)(F2 - w)) (E9)               (28), (29)
    (all bounds may vary in time: F and F' come from the scenario's constraints, ctx.bounds_at)
    xi_wc virtual control                                                              (54)
    xi_wd' = -kappa (y |y|^(r1-1) + y |y|^(r2-1)), y = xi_wd - xi_wc (E8)                (55)
    e_w = xi_w - xi_wd; zeta_w; delta_0 = -(J0^-1 C0)' eta_w^-1 e beta^2 |zeta|^2 /
              sqrt(beta^2 |e|^2 |zeta|^2 + eps)                                        (34), E11
    Phi_w^' = gamma1 e' eta Xi_w/(2 h1^2) - sigma1 gamma1 Phi_w^                        (35)
    beta_w^' = gamma2 e' zeta - sigma2 gamma2 beta_w^                                  (36)
    delta_0 enters the RBF input through a first-order low-pass filter (Remark 2).

Adaptive laws and filters are integrated with explicit Euler at the control period, except the
fixed-time filter (55), whose magnitude is integrated with RK4 sub-steps so it cannot overshoot
its non-Lipschitz origin. If a state reaches a bound, the scaling is undefined: the controller
raises ConstraintViolation and the run stops with that reason (nothing is clipped).

The law is written once, as the scalar loops of controllers/_ftc_law.py (``_ftc_step``, one call per
tick, the first tick's choice of the filter state included), and built two ways (gain
``implementation``): run by the interpreter (``python``, numpy only, on memoryviews of the arrays) or
compiled by numba from the same code (``numba``, controllers/_ftc_kernel.py); the two give the same
numbers bit for bit (tests/test_one_source.py). This module holds the gains, packs the law's arrays once, fills a tick's
inputs, raises the law's errors and turns its telemetry and term split into Python values. The
persistent state lives in one float64 array, ``X``, read and written through the attributes below.
"""

from __future__ import annotations

import functools
import importlib.util
import math
import struct
import types
from collections.abc import Mapping
from operator import attrgetter
from typing import Annotated, Literal

import numpy as np
from pydantic import Field, model_validator

from flightsim.aero import control_effectiveness
from flightsim.atmosphere import G0
from flightsim.control import BOUND_FIELDS, Controller, ControllerContext, Gains, Message, message
from flightsim.controllers import _ftc_law, register
from flightsim.controllers import _ftc_layout as L
from flightsim.controllers._backstepping import lambda_i, nominal_B
from flightsim.controllers._scaling import inv3, norm, powvec, scale
from flightsim.plants.base import Command, State
from flightsim.reference import Reference

Three = list[float]


PosFloat = Annotated[float, Field(gt=0)]


def _three(default: list[float]):
    return Field(default_factory=lambda: list(default), min_length=3, max_length=3)


class GainWindow(Gains):
    """Gains that replace the base values on (start_s, end_s] (the paper switches K4, K5)."""

    start_s: float = Field(ge=0)
    end_s: float = Field(gt=0)
    K2: Three | None = None
    K3: Three | None = None
    K4: Three | None = None
    K5: Three | None = None


class FixedTimeGains(Gains):
    """Design parameters of (23)-(36). Units follow the scaled variables (see docs/controller.md)."""

    # exponents (p > 1, 0 < q < 1), shared by the Lyapunov terms and the filter (E8)
    p_v: float = Field(1.4, gt=1)
    q_v: float = Field(0.8, gt=0, lt=1)
    p_phi: float = Field(1.2, gt=1)
    q_phi: float = Field(0.8, gt=0, lt=1)
    # speed loop (30)-(33)
    c_v1: float = Field(300.0, gt=0)
    c_v2: float = Field(0.05, gt=0)
    eps_v: float = Field(2e-6, gt=0)
    h_v1: float = Field(1.0, gt=0)
    h_v2: float = Field(1.0, gt=0)
    gamma_v: list[PosFloat] = _three([1.0, 1.0, 1.0])
    sigma_v: list[PosFloat] = _three([1e-3, 1e-3, 1e-3])
    Phi_v0: float = 0.0
    g_v0: float = Field(0.0, ge=0)
    beta_v0: float = Field(1.0, gt=0)
    # Speed-loop integral action (an extension of (30), docs/controller.md): an estimate D^_v (m/s^2) of
    # the along-path acceleration the nominal model does not cancel, cancelled by the thrust -D^_v / zeta_v
    # added to T_x0 of (30) (outside its tanh, as the moment estimate is outside (34)), with the
    # law D^_v' = Gamma_v xi_v eta_v (the weighting that cancels the xi_v eta_v (D_v - D^_v) term of the
    # Lyapunov function), Gamma_v = speed_integral_gain (F_v1 F_v2)^2 at the trim speed and the bounds at
    # t = 0 (so that D^_v' = speed_integral_gain V~ for small V~), projected onto |D^_v| <= the max.
    # 0 (the default) is the printed law.
    speed_integral_gain: float = Field(0.0, ge=0)
    # Speed feedforward (an extension of (30), docs/controller.md): the known along-path acceleration
    # v'(R1'g + F0/m)/V and the reference's V_r' leave alpha_v and are cancelled by the thrust
    # (V_r' - known) / zeta_v outside (30)'s tanh, so that the trim thrust and the thrust a speed ramp needs
    # do not have to come from a speed error. False: the printed (30).
    speed_feedforward: bool = False
    # Speed proportional term (an extension of (30), issue 26, docs/controller.md): the thrust
    # -k_P (V - V_r) / zeta_v added outside (30)'s tanh, so that zeta_v T carries -k_P V~: in the proof's
    # step for (30) it adds -k_P xi_v eta_v V~ <= 0 (xi_v has the sign of V~, eta_v > 0) to L', a damping
    # that the relay-like tanh of (30) (quadratic in V~ near 0) does not give. 0 (the default): the printed (30).
    speed_proportional_gain: float = Field(0.0, ge=0)
    speed_integral_max_mps2: float = Field(2.0, gt=0)
    # attitude loop (25)-(29), (54), (55), (34)-(36)
    lambda1: float = Field(1.0, gt=0)
    lambda2: float = Field(0.5, ge=0)
    K2: Three = _three([1.5, 1.5, 1.5])
    K3: Three = _three([0.3, 0.3, 0.3])
    K4: Three = _three([50.0, 50.0, 50.0])
    K5: Three = _three([50.0, 50.0, 50.0])
    kappa_filter: float = Field(40.0, gt=0)
    eps_w: float = Field(0.01, gt=0)
    h_w1: float = Field(1.0, gt=0)
    h_w2: float = Field(1.0, gt=0)
    gamma_w: list[PosFloat] = Field(default_factory=lambda: [1.0, 1e-9], min_length=2, max_length=2)
    sigma_w: list[PosFloat] = Field(default_factory=lambda: [1e-3, 1e-3], min_length=2, max_length=2)
    Phi_w0: float = 0.0
    beta_w0: float | None = Field(None, gt=0)  # None: 1 / lambda_min(B0 B0') at the trim point
    delta_filter_tau_s: float = Field(0.02, gt=0)  # Remark 2 low-pass filter on delta_0
    # Input weighting W in delta_0 = -W (J0^-1 C0)' ... of (34) (an extension, docs/paper-errata.md):
    # "none" is the printed law (W = I); "equalise" sets W = diag(1 / (B B')_ll) at the trim point so
    # that every axis gets the same loop gain instead of one proportional to its squared effectiveness.
    # "equalise_scheduled" recomputes W at the current dynamic pressure, so the loop gain B W B' stays
    # the one designed at the trim point whatever the speed (B grows with V^2).
    input_weighting: Literal["none", "equalise", "equalise_scheduled"] = "none"
    # What the controller treats as the known moment N0 of (18), (34): "aero" is the nominal model's
    # aerodynamic moment without control; "none" treats all of it as the uncertainty Delta_w that the
    # RBF network and the robust terms handle (the paper leaves the split to the designer);
    # "cancel_trim" (an extension, docs/controller.md) cancels the trim moment, the aerodynamic
    # moment at the current angle of attack and airspeed with zero sideslip, rates and deflections,
    # by a feedforward deflection -C0^-1 N0 added to (34)'s delta_0: the trim no longer has to come
    # from e_w, while the stabilising sideslip stiffness and rate damping stay with the airframe.
    nominal_moment: Literal["aero", "none", "cancel_trim"] = "aero"
    # With cancel_trim, the share of the aerodynamic moment due to sideslip (weathercock and dihedral
    # stiffness) cancelled too, d_ff = -C0^-1 [N0_trim + k (N0(u, v, w) - N0_trim)] (an extension,
    # docs/controller.md): 0 leaves it all to the airframe, 1 cancels it all.
    sideslip_cancel_fraction: float = Field(0.0, ge=0, le=1)
    # Rate-command shaping (an extension, docs/controller.md): the body rate that (54) asks for,
    # w_c = K1 xi_wc, is passed through s_k F_k tanh(w_c,k / (s_k F_k)) with F_k the rate bound, so the
    # virtual control never asks for a rate outside the constraint. ``rate_command_cap`` says where
    # s_k comes from: "fraction" is s_k = rate_command_fraction on every axis (None: unshaped, the
    # printed (54)); "derived" is s_k = rate_command_cap_safety times the box of rates on which the
    # symmetric part of (34)'s eta_w B W B' eta_w^-1 is positive definite (derived_rate_fractions,
    # from the nominal airframe, W and the rate bounds; rate_command_fraction must then be unset).
    rate_command_cap: Literal["fraction", "derived"] = "fraction"
    rate_command_fraction: float | None = Field(None, gt=0, le=1)
    rate_command_cap_safety: float = Field(0.9, gt=0, le=1)
    # The derived cap's ceiling (an addition, issue 26, docs/controller.md): s_k = min(safety x box_k,
    # rate_command_cap_max). Near a rate bound eta_w grows as (1 + s^2) / (1 - s^2)^2 / F^2, and the
    # loop's gains with it (the moment estimate's integral gain with its square); the ceiling keeps the
    # commanded rates where they stay within a decade of their values at w = 0. None: no ceiling.
    rate_command_cap_max: float | None = Field(None, gt=0, le=1)
    # How the shaping caps the command: "axis" shapes each axis on its own (the saturation turns
    # the command: a large heading demand leaks -sin(theta) psi_c' into p); "vector" scales the
    # whole w_c by tanh(n)/n, n = max_k |w_c,k| / (s F_k), which keeps its direction (docs/controller.md).
    # "euler" limits the Euler-rate demand -inner / lam of (54) per axis to +-c F_k (phi', theta',
    # psi' against c times the p, q, r bounds, c = euler_rate_cap) before R2 maps it to body rates,
    # then shapes each body axis as "axis" does: a huge heading demand is cut before R2 can leak it
    # into p and q, and below c F_k the axes stay uncoupled and unattenuated.
    rate_command_shaping: Literal["axis", "vector", "euler"] = "axis"
    euler_rate_cap: float = Field(2.0, gt=0)
    # Adaptive estimate of a constant share of the moment uncertainty Delta_w (an extension,
    # docs/controller.md): per axis D^ (rad/s^2), D^' = gamma_D (w - K1 xi_wd) - gamma_D sigma_D D^,
    # with projection onto |D^_k| <= D_max; cancelled by the deflection -(J0^-1 C0)^-1 D^ added to
    # delta_0 of (34). 0 (the default) is the printed law.
    moment_estimate_gain: float = Field(0.0, ge=0)
    moment_estimate_leakage: float = Field(0.0, ge=0)
    moment_estimate_max_radps2: float = Field(10.0, gt=0)
    # The weighting of the moment estimate's law: "rate_error" is the law above, gamma_D K1 e_w (the rate
    # error in rad/s); "lyapunov" is D^' = Gamma_k eta_w,k e_w,k - Gamma_k sigma_D D^_k, the weighting
    # that cancels the e_w' eta_w (D - D^) term in the Lyapunov function (docs/controller.md), with
    # Gamma_k = gamma_D F_k(0)^4 (F_k the rate bound at t = 0, held constant) so that both laws agree
    # at w = 0, where K1 / eta_w = F^4.
    # "lyapunov_capped" (issue 26) is "lyapunov" with its integral gain on the rate error, gamma_D (eta_w,k
    # F_k(0)^2)^2, capped at moment_estimate_gain_ratio_max times gamma_D: D^'_k = Gamma_k eta_w,k e_w,k
    # min(1, c / (eta_w,k F_k(0)^2)^2) (the proof's weighting with a state-dependent gain, docs/controller.md).
    moment_estimate_weighting: Literal["rate_error", "lyapunov", "lyapunov_capped"] = "rate_error"
    moment_estimate_gain_ratio_max: float = Field(10.0, gt=0)
    # Initial filter state of (55): "filter_at_virtual_control" (y = 0) or "trim" (bumpless: (34)
    # starts at the trim deflections of the UAV's initial condition; _ftc_law._initial_filter_state).
    start: Literal["filter_at_virtual_control", "trim"] = "filter_at_virtual_control"
    # RBF networks (19), (20): centres over Theta = [u v w, phi theta psi, p q r, da de dr]
    rbf_centres_v: list[list[float]] = Field(default_factory=list)
    rbf_width_v: float = Field(10.0, gt=0)
    rbf_centres_w: list[list[float]] = Field(default_factory=list)
    rbf_width_w: float = Field(10.0, gt=0)
    # Lemma 1's 0 < phi < 1 in T_max
    tmax_phi: float = Field(0.5, gt=0, lt=1)
    schedule: list[GainWindow] = Field(default_factory=list)
    # Which build runs the law of controllers/_ftc_law.py (the same numbers either way,
    # docs/performance.md): "python" (the interpreter), "numba" (compiled, controllers/_ftc_kernel.py;
    # an error if numba is not installed) or "auto" (numba when it can be imported, else python)
    implementation: Literal["auto", "python", "numba"] = "auto"
    # Which law flies (docs/controller.md, "The two laws"): "printed" is the paper's (30), (34),
    # (54), (55) with its own choices only, every addition below off (an error if one is set);
    # "extended" is the printed law plus the additions set above (at least one). None (the
    # default) names the law from the gains: printed when no addition is set, else extended.
    law: Literal["printed", "extended"] | None = None

    def additions(self) -> tuple[str, ...]:
        """The project's additions to the printed law that these gains turn on, by name (ADDITIONS)."""
        return tuple(name for name, (_, on) in ADDITIONS.items() if on(self))

    def law_in_force(self) -> str:
        """``printed`` or ``extended``: the ``law`` given, or the one the additions imply."""
        return self.law or ("extended" if self.additions() else "printed")

    def law_info(self) -> tuple[str, tuple[str, ...]]:
        """(law, additions) for the run's metadata (flightsim.sim)."""
        return self.law_in_force(), self.additions()

    @model_validator(mode="after")
    def _check(self) -> FixedTimeGains:
        on = self.additions()
        if self.law == "printed" and on:
            fields = ", ".join(f"{ADDITIONS[a][0]} ({a})" for a in on)
            raise ValueError(f"law printed: expected every addition off, got {fields}; remove them or set law extended")
        if self.rate_command_cap == "derived" and self.rate_command_fraction is not None:
            raise ValueError(
                f"rate_command_fraction: expected it unset with rate_command_cap derived (the derived cap "
                f"replaces the fixed fraction), got {self.rate_command_fraction}"
            )
        if self.rate_command_cap_max is not None and self.rate_command_cap != "derived":
            raise ValueError(
                f"rate_command_cap_max: expected it with rate_command_cap: derived (it is the derived cap's ceiling), "
                f"got {self.rate_command_cap_max} with rate_command_cap: {self.rate_command_cap}"
            )
        if self.law == "extended" and not on:
            raise ValueError(f"law extended: expected at least one addition ({', '.join(ADDITIONS)}), got none")
        for name in ("rbf_centres_v", "rbf_centres_w"):
            for k, c in enumerate(getattr(self, name)):
                if len(c) != 12:
                    raise ValueError(f"{name}[{k}]: expected 12 coordinates (u v w phi theta psi p q r da de dr)")
        for k, w in enumerate(self.schedule):
            if not w.end_s > w.start_s:
                raise ValueError(f"schedule[{k}]: expected end_s > start_s")
        return self


#: The project's additions to the printed law: name -> (the gain that turns it on, whether it is on).
#: Everything else in FixedTimeGains is the paper's (its equations, its gain schedule, and the
#: choices it leaves open: the split N0 of (18) as ``aero`` or ``none``, centres, filter time constant).
ADDITIONS = {
    "trim_feedforward": ("nominal_moment: cancel_trim", lambda g: g.nominal_moment == "cancel_trim"),
    "sideslip_feedforward": ("sideslip_cancel_fraction > 0", lambda g: g.sideslip_cancel_fraction > 0.0),
    "input_weighting": ("input_weighting != none", lambda g: g.input_weighting != "none"),
    "rate_command_cap": (
        "rate_command_fraction or rate_command_cap: derived",
        lambda g: g.rate_command_fraction is not None or g.rate_command_cap == "derived",
    ),
    "rate_command_ceiling": ("rate_command_cap_max", lambda g: g.rate_command_cap_max is not None),
    "moment_estimate": ("moment_estimate_gain > 0", lambda g: g.moment_estimate_gain > 0.0),
    "speed_integral": ("speed_integral_gain > 0", lambda g: g.speed_integral_gain > 0.0),
    "speed_feedforward": ("speed_feedforward: true", lambda g: g.speed_feedforward),
    "speed_proportional": ("speed_proportional_gain > 0", lambda g: g.speed_proportional_gain > 0.0),
    "trim_start": ("start: trim", lambda g: g.start == "trim"),
}


#: the largest |w_k| / F_k the positivity box is searched to (the scaling of (28) is undefined at 1)
POSITIVITY_X_MAX = 0.99
#: points per axis of the grid over [0, edge] on which the box is checked (its corners among them)
POSITIVITY_GRID = 11


def sym_lambda_min(A: np.ndarray, F: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Smallest eigenvalue of the symmetric part of eta_w A eta_w^-1 at the body rates w = x F.

    A = B W B' (3x3 symmetric, any positive scale), F the rate bounds (rad/s, any common positive
    scale), x of shape (N, 3) the rates as fractions of their bounds. eta_w,k = (F_k^2 + w_k^2) /
    (F_k^2 - w_k^2)^2 of (28), so (eta A eta^-1)_ij = A_ij eta_i / eta_j and its symmetric part is
    A_ij cosh(l_i - l_j), l = log eta: it depends on the differences of log eta only."""
    w = x * F
    eta = (F * F + w * w) / (F * F - w * w) ** 2
    lg = np.log(eta)
    return np.linalg.eigvalsh(A[None, :, :] * np.cosh(lg[:, :, None] - lg[:, None, :]))[:, 0]


def sym_positive_definite(A: np.ndarray, F: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Whether sym(eta_w A eta_w^-1) (sym_lambda_min) is positive definite at each of the N rates x
    (N, 3), by Sylvester's criterion: its three leading principal minors positive."""
    w = x * F
    eta = (F * F + w * w) / (F * F - w * w) ** 2
    lg = np.log(eta)
    c01, c02, c12 = np.cosh(lg[:, 0] - lg[:, 1]), np.cosh(lg[:, 0] - lg[:, 2]), np.cosh(lg[:, 1] - lg[:, 2])
    s01, s02, s12 = A[0, 1] * c01, A[0, 2] * c02, A[1, 2] * c12
    a0, a1, a2 = A[0, 0], A[1, 1], A[2, 2]
    m2 = a0 * a1 - s01 * s01
    m3 = a0 * (a1 * a2 - s12 * s12) - s01 * (s01 * a2 - s12 * s02) + s02 * (s01 * s12 - a1 * s02)
    return (a0 > 0.0) & (m2 > 0.0) & (m3 > 0.0)


def positivity_box(A, F, what: str = "fixed-time-ftc") -> dict[str, list[float]]:
    """Where the feedback term of (34)'s e_w subsystem stays positive: the rates w on which the
    symmetric part of M = eta_w B W B' eta_w^-1 is positive definite, A = B W B'.

    ``alone``: per axis, the largest |w_k| / F_k with the other rates 0 and sym(M) positive definite
    on [0, that] (a scan of 1e-3 steps, then bisection to 1e-7; POSITIVITY_X_MAX when it holds up to
    there). ``box``: s times ``alone`` with the largest s in (0, 1] for which sym(M) is positive
    definite at every point of a POSITIVITY_GRID^3 grid over the box [0, box_k] (its corners among
    them; eta_w,k depends on w_k^2, so the signs do not matter), by bisection to 1e-7; ``scale`` = s.
    Both depend on the shape of A and the ratios of the bounds only (A and F are normalised by
    their largest eigenvalue and element). Raises ValueError when sym(M) is not positive definite
    at w = 0, where no cap can help."""
    A = np.asarray(A, dtype=float)
    A = A / np.linalg.eigvalsh(A)[-1]
    F = np.asarray(F, dtype=float)
    F = F / F.max()
    if not sym_positive_definite(A, F, np.zeros((1, 3)))[0]:
        lam0 = float(sym_lambda_min(A, F, np.zeros((1, 3)))[0])
        raise ValueError(
            f"{what}: rate_command_cap derived: the symmetric part of eta_w B W B' eta_w^-1 of (34) is not "
            f"positive definite even at zero body rates (smallest eigenvalue {lam0:.3g}) with rate bounds in "
            f"the ratio {F[0]:.3g} : {F[1]:.3g} : {F[2]:.3g}; no rate cap restores the condition: expected a "
            f"fixed rate_command_fraction, or another input_weighting"
        )

    def along(k: int, xs: np.ndarray) -> np.ndarray:
        pts = np.zeros((len(xs), 3))
        pts[:, k] = xs
        return sym_positive_definite(A, F, pts)

    alone = []
    xs = np.linspace(0.0, POSITIVITY_X_MAX, int(round(POSITIVITY_X_MAX * 1000)) + 1)
    for k in range(3):
        bad = np.nonzero(~along(k, xs))[0]
        if len(bad) == 0:
            alone.append(POSITIVITY_X_MAX)
            continue
        lo, hi = float(xs[bad[0] - 1]), float(xs[bad[0]])
        while hi - lo > 1e-7:  # the first sign change, to 1e-7: 33 points of the bracket at a time
            sub = np.linspace(lo, hi, 33)
            j = int(np.nonzero(~along(k, sub))[0][0])
            lo, hi = float(sub[j - 1]), float(sub[j])
        alone.append(lo)
    a = np.array(alone)
    u = np.linspace(0.0, 1.0, POSITIVITY_GRID)
    unit = np.stack(np.meshgrid(u, u, u, indexing="ij"), axis=-1).reshape(-1, 3)

    def box_ok(s_: float) -> bool:
        return bool(np.all(sym_positive_definite(A, F, unit * (s_ * a))))

    if box_ok(1.0):
        s = 1.0
    else:
        lo, hi = 0.0, 1.0
        while hi - lo > 1e-7:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if box_ok(mid) else (lo, mid)
        s = lo
    return {"alone": [float(x) for x in a], "box": [float(x) for x in s * a], "scale": [s]}


def cap_matrix(af, weighting: str) -> np.ndarray:
    """A = B W B' of the derived cap for the airframe ``af`` and the input weighting of (34):
    B = J0^-1 C0 at unit dynamic pressure (C0 is linear in it, so B's shape is that of any qbar),
    W = I (``none``) or diag(1 / |column_k of B|^2) (``equalise``, ``equalise_scheduled``: the same
    shape at any qbar)."""
    B = np.linalg.inv(np.array(af.inertia, dtype=float)) @ np.array(control_effectiveness(af, 1.0))
    W = np.eye(3) if weighting == "none" else np.diag(1.0 / (B**2).sum(0))
    return B @ W @ B.T


def derived_rate_fractions(A, F, safety: float, what: str = "fixed-time-ftc") -> list[float]:
    """``rate_command_cap: derived``: s_k = safety x positivity_box(A, F)["box"][k], the fractions of
    the rate bounds F (rad/s) the virtual rate command of (54) is capped at; A = B W B'."""
    return [safety * x for x in positivity_box(A, F, what)["box"]]


def capped_fractions(fractions: list[float], ceiling: float | None) -> list[float]:
    """The derived fractions s_k limited to ``rate_command_cap_max`` (None: unchanged)."""
    return list(fractions) if ceiling is None else [min(x, ceiling) for x in fractions]


def rate_fractions_for(gains: FixedTimeGains, af, F, what: str = "fixed-time-ftc") -> list[float] | None:
    """The rate-command cap's fractions (s_p, s_q, s_r) of the rate bounds F (rad/s) that ``gains``
    give for the nominal airframe ``af``: derived (derived_rate_fractions of cap_matrix), the fixed
    ``rate_command_fraction`` on every axis, or None (unshaped, the printed (54))."""
    if gains.rate_command_cap == "derived":
        fr = derived_rate_fractions(cap_matrix(af, gains.input_weighting), F, gains.rate_command_cap_safety, what)
        return capped_fractions(fr, gains.rate_command_cap_max)
    if gains.rate_command_fraction is not None:
        return [gains.rate_command_fraction] * 3
    return None


def default_centres(V_trim: float) -> list[list[float]]:
    """Seven RBF centres along the speed axis about the trim speed, everything else zero."""
    return [[V_trim + dv, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0] for dv in (-30, -20, -10, 0, 10, 20, 30)]


def filter_step(y: list[float], kappa: float, r1: float, r2: float, dt: float, substeps: int = 4) -> list[float]:
    """Advance y of the fixed-time filter (55) over dt with xi_wc held: y' = -kappa (y|y|^(r1-1) + y|y|^(r2-1)).

    The law's own step (controllers/_ftc_law.py, ``_filter_step``) on a list: the direction of y is
    invariant, so only |y| is integrated (RK4 sub-steps, stopped at 0, which is reached in finite
    time: r1 < 1)."""
    out = np.empty(3)
    _ftc_law._filter_step(np.array(y, dtype=np.float64), kappa, r1, r2, dt, substeps, out)
    return out.tolist()


def settling_bound(gains: FixedTimeGains) -> dict[str, float]:
    """T_max of Lemma 1 from the gains (s).

    Speed loop (52): chi1 = min{c_v1 2^p, sigma_v}, chi2 = min{c_v2 2^q, sigma_v}. Attitude loop (65),
    by the same steps: chi1 = min{2^p min K2, 2^p min K4, 2^p kappa, sigma_w}, chi2 likewise with
    K3, K5, q. T_max = 1/(chi1 phi (p-1)) + 1/(chi2 phi (1-q)). ``*_error`` are the same bounds for
    the tracking errors alone (adaptive estimation errors zero), without the leakage gains in the min.
    """
    g = gains
    ph = g.tmax_phi
    a1e, a2e = g.c_v1 * 2**g.p_v, g.c_v2 * 2**g.q_v
    a1, a2 = min(a1e, *g.sigma_v), min(a2e, *g.sigma_v)
    b1e = 2**g.p_phi * min(min(g.K2), min(g.K4), g.kappa_filter)
    b2e = 2**g.q_phi * min(min(g.K3), min(g.K5), g.kappa_filter)
    b1, b2 = min(b1e, *g.sigma_w), min(b2e, *g.sigma_w)

    def T(c1: float, c2: float, p: float, q: float) -> float:
        return 1.0 / (c1 * ph * (p - 1.0)) + 1.0 / (c2 * ph * (1.0 - q))

    return {
        "T_max_v": T(a1, a2, g.p_v, g.q_v),
        "T_max_w": T(b1, b2, g.p_phi, g.q_phi),
        "T_max_v_error": T(a1e, a2e, g.p_v, g.q_v),
        "T_max_w_error": T(b1e, b2e, g.p_phi, g.q_phi),
    }


# -- the persistent state: one float64 array X, shared with the compiled kernel ------------------
# its fields: controllers/_ftc_layout.py (L.X)


class _Scalar:
    """An attribute stored in the controller's state array ``X`` at index i (a Python float)."""

    def __init__(self, i: int) -> None:
        self.i = i

    def __get__(self, obj, cls=None):
        return self if obj is None else obj.X[self.i].item()

    def __set__(self, obj, value: float) -> None:
        obj.X[self.i] = value


class _Vec3(_Scalar):
    """A 3-vector attribute stored in ``X[i:i+3]`` (a list of Python floats)."""

    def __get__(self, obj, cls=None):
        return self if obj is None else obj.X[self.i : self.i + 3].tolist()

    def __set__(self, obj, value) -> None:
        obj.X[self.i : self.i + 3] = value


class _Flag(_Scalar):
    """A bool attribute stored in ``X[i]`` as 1.0 or 0.0."""

    def __get__(self, obj, cls=None):
        return self if obj is None else bool(obj.X[self.i] != 0.0)

    def __set__(self, obj, value: bool) -> None:
        obj.X[self.i] = 1.0 if value else 0.0


class _FilterState(_Vec3):
    """xi_wd of (55): None until the first tick has set it (``started``)."""

    def __get__(self, obj, cls=None):
        return self if obj is None else (obj.X[self.i : self.i + 3].tolist() if obj.started else None)

    def __set__(self, obj, value) -> None:
        obj.started = value is not None
        if value is not None:
            obj.X[self.i : self.i + 3] = value


_NO_MESSAGE = (0.0,) * L.NB_ROW  # a neighbour's NB row when no message came
#: the spans of IN the Python side fills: the bounds and their rates, the gains K2..K5 in effect
_IN_BOUNDS, _IN_GAINS = L.IN.slice("bounds", "bounds_dot"), L.IN.slice("K2", "K5")


def _numba_importable() -> bool:
    return importlib.util.find_spec("numba") is not None


def _load_kernel():
    """controllers._ftc_kernel, the numba build of the law (imports numba), or ImportError."""
    from flightsim.controllers import _ftc_kernel

    return _ftc_kernel


def _sm_interpreted(S: memoryview, o: int) -> memoryview:
    """``_ftc_law._sm`` on a memoryview: S[o:o+9] viewed as 3x3."""
    return S[o : o + 9].cast("B").cast("d", (3, 3))


def _rows_interpreted(A: memoryview, o: int, n: int, width: int):
    """``_ftc_law._rows`` on a memoryview (an empty array for n = 0, which memoryview cannot shape)."""
    return A[o : o + n * width].cast("B").cast("d", (n, width)) if n else np.empty((0, width))


#: the interpreted build: the law's functions (the same code objects) with globals in which the two
#: functions that shape a view (``_sm``, ``_rows``) take memoryviews of the law's arrays. A memoryview
#: of a float64 array reads and writes Python floats (the same IEEE doubles), which the interpreter
#: handles about twice as fast as numpy's float64 scalars; its slices are views, as numpy's are.
_INTERPRETED: dict = dict(vars(_ftc_law), _sm=_sm_interpreted, _rows=_rows_interpreted)
for _name in _ftc_law.KERNEL_FUNCTIONS:
    if _name not in ("_sm", "_rows"):
        _f = getattr(_ftc_law, _name)
        _INTERPRETED[_name] = types.FunctionType(_f.__code__, _INTERPRETED, _name, _f.__defaults__, _f.__closure__)
del _name, _f


def _interpreted_step(W, C, *args: float) -> tuple[int, float, float, float, float]:
    """The law's ``_ftc_step`` run by the interpreter (implementation python) on memoryviews of the
    work and constant arrays, so in Python floats: a division by zero raises ZeroDivisionError, as in
    numba's compiled code (its error model ``python``)."""
    code, T0, da, de, dr = _interpreted_ftc_step(memoryview(W), memoryview(C), *args)
    return int(code), float(T0), float(da), float(de), float(dr)


_interpreted_ftc_step = _INTERPRETED["_ftc_step"]


@functools.cache
def _kernel_entry(K):
    """The compiled ``K._ftc_step`` for its one signature (W and C float64 C-contiguous arrays, 18
    floats), as numba's ``Dispatcher.compile`` hands it out (loaded from numba's cache like a first
    call would), once per process: calling it skips the dispatcher's matching of 20 argument types,
    ~0.4 us per call, and runs the same machine code. The dispatcher itself if numba gives no callable."""
    import numba

    f64 = numba.types.float64
    try:
        entry = K._ftc_step.compile((f64[::1], f64[::1]) + (f64,) * 18)
    except Exception:  # another numba: the dispatcher does the same work
        entry = None
    return entry if callable(entry) else K._ftc_step


@register("fixed-time-ftc")
class FixedTimeFTC(Controller):
    """Distributed adaptive fixed-time FTC of Zhang et al. (2022) (see module docstring)."""

    GainsModel = FixedTimeGains

    Phi_v, g_v, beta_v = _Scalar(L.X_PHI_V), _Scalar(L.X_G_V), _Scalar(L.X_BETA_V)
    Phi_w, beta_w = _Scalar(L.X_PHI_W), _Scalar(L.X_BETA_W)
    started = _Flag(L.X_STARTED)
    xi_wd = _FilterState(L.X_XI_WD)
    delta_f, last_delta, W, D_hat = _Vec3(L.X_DELTA_F), _Vec3(L.X_LAST_DELTA), _Vec3(L.X_W), _Vec3(L.X_D)
    D_hat_v = _Scalar(L.X_DV)

    def __init__(self, ctx: ControllerContext, gains: FixedTimeGains) -> None:
        super().__init__(ctx, gains)
        self.X = np.zeros(L.X_SIZE)  # the persistent state (see _Scalar)
        af = ctx.airframe
        self.af = af
        self.m = af.mass_kg
        self.J0 = [list(r) for r in af.inertia]
        self.J0inv = inv3(self.J0)
        self.nbr = dict(ctx.neighbours)
        self.lam = lambda_i(gains.lambda1, gains.lambda2, self.nbr)
        self.cv = gains.rbf_centres_v or default_centres(ctx.trim.V)
        self.cw = gains.rbf_centres_w or default_centres(ctx.trim.V)
        self.tmax = settling_bound(gains)
        b0 = ctx.bounds_at(0.0)[0]  # Gamma_k of the "lyapunov" moment estimate: gamma_D F_k(0)^4
        # the rate-command cap's fractions s_k of the rate bounds (None: unshaped), and for the derived
        # cap A = B W B' of the nominal airframe (cap_matrix)
        self._cap_A = self._cap_key = None
        self._C = None
        F0 = (b0.p_max, b0.q_max, b0.r_max)
        self.rate_fractions = rate_fractions_for(gains, af, F0, f"UAV {ctx.index}")
        if gains.rate_command_cap == "derived":  # re-derived when the bounds' ratios move (_fractions_at)
            self._cap_A = cap_matrix(af, gains.input_weighting)
            self._cap_key = (F0[0] / F0[2], F0[1] / F0[2])
        self._GD = [gains.moment_estimate_gain * F**4 for F in (b0.p_max, b0.q_max, b0.r_max)]
        self._F0sq = [F * F for F in (b0.p_max, b0.q_max, b0.r_max)]  # F_k(0)^2 of "lyapunov_capped"
        # Gamma_v of the speed integral: speed_integral_gain (F_v1 F_v2)^2 at the trim speed, bounds at t = 0
        self._GV = gains.speed_integral_gain * ((ctx.trim.V - b0.V_min) * (b0.V_max - ctx.trim.V)) ** 2
        act_t = af.actuators["thrust"]
        self._T_range = (float(act_t.lo), float(act_t.hi))  # N, where the speed integral is held (anti-windup)
        #: a list to append the per-term split of each command to (:meth:`_terms`), or None
        self.term_log: list[dict[str, list[float]]] | None = None
        self._tel: dict[str, float] = {}
        self._tel_pending = False
        self.reset_estimates()
        self.implementation = self._resolve_implementation(gains.implementation)
        self._msg_of: tuple[object, object] | None = None  # (state, reference) the kernel's MSG is of
        self._index = ctx.index
        self._pack()

    def _derive_fractions(self, F) -> list[float]:
        """derived_rate_fractions for the rate bounds F (rad/s); remembers their ratios (_cap_key)."""
        self._cap_key = (F[0] / F[2], F[1] / F[2])
        fr = derived_rate_fractions(self._cap_A, F, self.gains.rate_command_cap_safety, f"UAV {self.ctx.index}")
        return capped_fractions(fr, self.gains.rate_command_cap_max)

    def _fractions_at(self, F) -> list[float] | None:
        """The cap's fractions for the rate bounds F (rad/s) at this tick. The derived fractions depend
        on the ratios of the bounds only (positivity_box): recomputed when a ratio has moved by more
        than 1e-9 relative since the last derivation (time-varying bounds), and copied into the
        kernel's constants then."""
        if self._cap_A is None:
            return self.rate_fractions
        k0, k1 = self._cap_key
        r0, r1 = F[0] / F[2], F[1] / F[2]
        if abs(r0 - k0) <= 1e-9 * k0 and abs(r1 - k1) <= 1e-9 * k1:
            return self.rate_fractions
        fr = self.rate_fractions = self._derive_fractions(F)
        if self._C is not None:
            self._C[L.C_P + L.P_RATE_FRACTION : L.C_P + L.P_RATE_FRACTION + 3] = fr
        return fr

    def reset_estimates(self) -> None:
        g = self.gains
        self.Phi_v, self.g_v, self.beta_v = g.Phi_v0, g.g_v0, g.beta_v0
        self.Phi_w = g.Phi_w0
        qbar = 0.5 * self.ctx.rho_nominal * self.ctx.trim.V**2
        B = nominal_B(self.af, self.J0inv, qbar)
        if g.input_weighting in ("equalise", "equalise_scheduled"):
            self.W = [1.0 / sum(B[l][k] ** 2 for l in range(3)) for k in range(3)]  # per input (column)
        else:
            self.W = [1.0, 1.0, 1.0]
        BWBt = [[sum(B[i][k] * self.W[k] * B[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
        self.beta_w = self._beta_w0 = g.beta_w0 if g.beta_w0 is not None else 1.0 / _lambda_min_sym(BWBt)
        self.xi_wd: list[float] | None = None
        self.delta_f = [0.0, self.ctx.trim.elevator, 0.0]
        self.last_delta = [0.0, self.ctx.trim.elevator, 0.0]
        self.D_hat = [0.0, 0.0, 0.0]
        self.D_hat_v = 0.0

    def reset(self, state: State, reference: Reference) -> None:
        self.reset_estimates()

    # -- gain schedule -----------------------------------------------------------------------
    def _gain(self, name: str, t: float) -> list[float]:
        for w in self.gains.schedule:
            if w.start_s < t <= w.end_s and getattr(w, name) is not None:
                return getattr(w, name)
        return getattr(self.gains, name)

    # -- implementation ----------------------------------------------------------------------
    @staticmethod
    def _resolve_implementation(choice: str) -> str:
        if choice == "python" or (choice == "auto" and not _numba_importable()):
            return "python"
        try:
            _load_kernel()
        except ImportError as e:
            if choice == "auto":
                return "python"
            raise ImportError(
                f"fixed-time-ftc: implementation 'numba' needs the numba package (pip install 'numba>=0.59'): {e}"
            ) from e
        return "numba"

    def _pack(self) -> None:
        """The law's constant inputs, packed once from the gains, the airframe and the graph, and the
        build that runs it (the compiled kernel's entry point, or the interpreted law)."""
        g, ctx = self.gains, self.ctx
        self._kernel = _kernel_entry(_load_kernel()) if self.implementation == "numba" else _interpreted_step
        self._err_names, self._err_singular = _ftc_law.ERR_NAMES, _ftc_law.ERR_SINGULAR
        consts = {
            "m": self.m, "rho": ctx.rho_nominal, "dt": ctx.dt, "lam": self.lam, "l1": g.lambda1,
            "l2": g.lambda2, "G0": G0, "c_v1": g.c_v1, "c_v2": g.c_v2, "sig_p_v": 2 * g.p_v - 1,
            "sig_q_v": 2 * g.q_v - 1, "eps_v": g.eps_v, "c2h_v1": 2 * g.h_v1**2, "c2h_v2": 2 * g.h_v2**2,
            "gv1": g.gamma_v[0], "gv2": g.gamma_v[1], "gv3": g.gamma_v[2], "sv1": g.sigma_v[0],
            "sv2": g.sigma_v[1], "sv3": g.sigma_v[2], "width_v": g.rbf_width_v, "width_w": g.rbf_width_w,
            "p_phi2": 2 * g.p_phi - 2, "q_phi2": 2 * g.q_phi - 2, "r1": 2 * g.q_phi - 1, "r2": 2 * g.p_phi - 1,
            "r1m1": (2 * g.q_phi - 1) - 1, "r2m1": (2 * g.p_phi - 1) - 1, "kappa": g.kappa_filter,
            "eps_w": g.eps_w, "c2h_w1": 2 * g.h_w1**2, "c2h_w2": 2 * g.h_w2**2, "gw1": g.gamma_w[0],
            "gw2": g.gamma_w[1], "sw1": g.sigma_w[0], "sw2": g.sigma_w[1],
            "a_lp": ctx.dt / (g.delta_filter_tau_s + ctx.dt), "substeps": 4.0,
            "nominal_moment": {"aero": L.NM_AERO, "none": L.NM_NONE, "cancel_trim": L.NM_CANCEL_TRIM}[
                g.nominal_moment],
            "weighting": {"none": L.WT_NONE, "equalise": L.WT_EQUALISE, "equalise_scheduled": L.WT_SCHEDULED}[
                g.input_weighting],
            "rate_fraction": [-1.0] * 3 if self.rate_fractions is None else list(self.rate_fractions),
            "sideslip_k": g.sideslip_cancel_fraction, "shaping": {"axis": L.SH_AXIS, "vector": L.SH_VECTOR,
            "euler": L.SH_EULER}[g.rate_command_shaping], "euler_cap": g.euler_rate_cap,
            "gD": g.moment_estimate_gain,
            "sD": g.moment_estimate_leakage, "Dmax": g.moment_estimate_max_radps2,
            "D_lyapunov": {"rate_error": 0.0, "lyapunov": 1.0, "lyapunov_capped": 2.0}[g.moment_estimate_weighting],
            "D_ratio_max": g.moment_estimate_gain_ratio_max, "F0sq": self._F0sq,
            "Gamma_D": self._GD, "Gamma_v": self._GV, "Dv_max": g.speed_integral_max_mps2,
            "speed_ff": 1.0 if g.speed_feedforward else 0.0, "T_lo": self._T_range[0], "T_hi": self._T_range[1],
            "start": {"filter_at_virtual_control": L.START_VIRTUAL, "trim": L.START_TRIM}[g.start],
            "trim_elevator": ctx.trim.elevator, "kp_v": g.speed_proportional_gain,
        }  # fmt: skip
        if consts.keys() != L.P.fields.keys():
            raise AssertionError(f"fixed-time-ftc: the packed constants {sorted(consts)} are not L.P's fields")
        P = np.empty(L.N_P, dtype=np.float64)
        for name, value in consts.items():
            P[L.P.slice(name)] = value
        J0, J0inv = np.array(self.J0, dtype=np.float64), np.array(self.J0inv, dtype=np.float64)
        CV, CW = np.array(self.cv, dtype=np.float64), np.array(self.cw, dtype=np.float64)
        # the neighbours in the order network_error sums them (the weights' order)
        self._nb_ids = list(self.nbr)
        n = len(self._nb_ids)
        NB_W = np.array([float(self.nbr[j]) for j in self._nb_ids], dtype=np.float64)
        self._C = L.pack_constants(P, L.pack_airframe(self.af), J0, J0inv, CV, CW, NB_W)
        # the work array: X (the persistent state: self.X becomes a view of it), the inputs, the
        # telemetry, the broadcast's err/err_rate, the kernel's scratch, the neighbours' rows
        W = self._W = np.zeros(L.work_size(n))
        W[L.W.slice("X")] = self.X
        self.X = W[L.W.slice("X")]
        # the rows are written with one struct.pack_into (float64, native order: W's own layout),
        # about half the cost of assigning a list to the numpy slice
        self._NB_pack = struct.Struct(f"={7 * n}d").pack_into
        self._NB_offset = L.W_NB * W.itemsize
        self._IN = W[L.W.slice("IN")]
        self._MSG = W[L.W.slice("MSG")]
        self._varying_bounds = ctx.schedule is not None
        if not self._varying_bounds:
            self._IN[_IN_BOUNDS] = self._bounds_values(0.0)
        self._scheduled = bool(g.schedule)
        if not self._scheduled:
            self._IN[_IN_GAINS] = self._gains_values(0.0)
        self._OUT = W[L.W.slice("OUT")]
        constants = {"lambda_i": self.lam, **self.tmax}  # the telemetry that stays the same
        self._OUT[L.OUT.slice(L.CONSTANT_KEYS[0], L.CONSTANT_KEYS[-1])] = [constants[k] for k in L.CONSTANT_KEYS]
        self._INFO = W[L.W.slice("INFO")]
        self._tel_keys = L.TEL_KEYS
        self._tel_row_fields = ("t", *L.TEL_KEYS)

    _bounds_of = staticmethod(attrgetter(*BOUND_FIELDS))

    def _bounds_values(self, t: float) -> tuple[float, ...]:
        b, bd = self.ctx.bounds_at(t)
        return self._bounds_of(b) + self._bounds_of(bd)

    def _gains_values(self, t: float) -> list[float]:
        return [*self._gain("K2", t), *self._gain("K3", t), *self._gain("K4", t), *self._gain("K5", t)]

    # -- the control law ---------------------------------------------------------------------
    def update(self, t: float, state: State, reference: Reference, neighbours: Mapping[int, Message]) -> Command:
        """The law at time t (s), one call of the law's ``_ftc_step`` (controllers/_ftc_law.py) in the
        build the implementation names: this UAV's state, the reference, its bounds and its
        neighbours' messages in, the command and the telemetry out; X updated in place. (The call is
        inline here rather than in a method of its own, which saves a Python call per UAV-step.)"""
        self._msg_of = None
        if self._varying_bounds:
            bv = self._bounds_values(t)
            self._IN[_IN_BOUNDS] = bv
            self._fractions_at(bv[L.B_RATE : L.B_RATE + 3])  # the derived cap's fractions follow the bounds' ratios
        if self._scheduled:
            self._IN[_IN_GAINS] = self._gains_values(t)
        if self._nb_ids:  # rows [err, err_rate, received] per neighbour, written in one go
            flat: list[float] = []
            for j in self._nb_ids:
                m = neighbours.get(j)
                if m is None:
                    flat += _NO_MESSAGE
                else:
                    flat += m.err
                    flat += m.err_rate
                    flat.append(1.0)
            self._NB_pack(self._W, self._NB_offset, *flat)
        s, ref = state, reference
        code, T0, da, de, dr = self._kernel(
            self._W, self._C, s.u, s.v, s.w, s.V, s.phi, s.theta, s.psi, s.p, s.q, s.r,
            ref.V, ref.V_dot, ref.phi, ref.theta, ref.psi, ref.phi_dot, ref.theta_dot, ref.psi_dot,
        )  # fmt: skip
        if code:
            if code == self._err_singular:
                raise ZeroDivisionError("singular 3x3 matrix")
            x, F1, F2 = self._INFO.tolist()
            scale(x, F1, F2, what=self._err_names[code])  # raises the Python law's ConstraintViolation
            raise AssertionError(f"kernel reported a bound on {self._err_names[code]} that scale() accepts")
        self._tel_pending = True  # telemetry() builds the dict from OUT when asked
        self._msg_of = (s, ref)
        if self.term_log is not None:  # what does the work (flightsim.studies.claims): off in normal runs
            self.term_log.append(self._terms())
        return Command(T0, da, de, dr)

    def broadcast(self, t: float, state: State, reference: Reference) -> Message:
        """The message at time t (s): attitude error (rad) and its rate (rad/s). After a kernel update
        from this same state and reference, the kernel's own err and err_rate (the same operations as
        flightsim.control.attitude_error, so the same floats); otherwise computed here."""
        mo = self._msg_of
        if mo is not None and mo[0] is state and mo[1] is reference:
            e0, e1, e2, r0, r1, r2 = self._MSG.tolist()
            return message(self._index, t, (e0, e1, e2), (r0, r1, r2))
        return super().broadcast(t, state, reference)

    def _terms(self) -> dict[str, list[float]]:
        """The last command split by the term of (30) and (34) that produced it (``term_log``), from
        the terms the law left in its scratch and telemetry.

        (34): delta_0 = -W B' eta^-1 e g(|zeta|^2) + d_ff, and |zeta|^2 = sum_j zeta . zeta_j over the terms
        zeta_j of zeta_w, so the feedback deflection splits exactly into delta_fb (zeta . zeta_j) / |zeta|^2;
        d_ff splits into the trim/sideslip feedforward and the moment estimate's -B^-1 D^. (30): T_x0's
        first term is linear in its factor alpha_v up to the tanh, split by alpha_j / alpha; the second is
        the bias estimate g^_v's. ``beta_*_effect`` (not part of the sums) is the command less the command
        with the efficiency estimate at its initial value. Deflections in rad, thrust in N."""
        g, W = self.gains, self._W

        def vec(field: int, n: int = 3) -> list[float]:
            return W[L.W_SCRATCH + field : L.W_SCRATCH + field + n].tolist()

        def tel(key: str) -> float:
            return float(W[L.W_OUT + L.OUT.offset(key)])

        IN = self._IN
        K4, K5 = IN[L.IN.slice("K4")].tolist(), IN[L.IN.slice("K5")].tolist()
        K1, cross, gyro, aero = vec(L.S_K1), vec(L.S_CROSS), vec(L.S_GYRO), vec(L.S_AERO)
        mu_w, eta_w, Xi_w, e_w = vec(L.S_MU_W), vec(L.S_ETA_W), vec(L.S_XI_W_RBF), vec(L.S_E_W)
        xi_wd_dot, zeta_w, delta0, d_ff = vec(L.S_XI_WD_DOT), vec(L.S_ZETA_W), vec(L.S_DELTA0), vec(L.S_D_FF)
        d_D = [0.0] * 3 if g.moment_estimate_gain <= 0.0 else [-x for x in vec(L.S_DD)]
        Phi_w, beta_w = tel("Phi_w"), tel("beta_w")
        T0, alpha, g_v, xe = tel("T0"), tel("alpha_v"), tel("g_v"), tel("xi_v") * tel("eta_v")
        zeta, T_ff, T_int, T_p = vec(L.S_SPEED, 4)
        T_ff, T_int, T_p = -T_ff, -T_int, -T_p  # the law subtracts them from T_x0: their shares of the command
        parts_v = dict(zip(("fixed_time", "rbf", "nominal", "young", "reference", "mu"), vec(L.S_ALPHA_PARTS, 6)))
        r1, r2 = 2 * g.p_phi - 2, 2 * g.q_phi - 2
        n_e = norm(e_w)
        t4, t5 = powvec(e_w, n_e, r1), powvec(e_w, n_e, r2)
        zj = {
            "fixed_time": [K4[k] * t4[k] + K5[k] * t5[k] for k in range(3)],
            "coupling": [self.lam * K1[k] * cross[k] for k in range(3)],
            "nominal": [eta_w[k] * (gyro[k] + aero[k]) for k in range(3)],
            "mu": list(mu_w),
            "rbf": [Phi_w * eta_w[k] * Xi_w[k] / (2 * g.h_w1**2) for k in range(3)],
            "young": [eta_w[k] * eta_w[k] * e_w[k] / (2 * g.h_w2**2) for k in range(3)],
            "filter": [-x for x in xi_wd_dot],
        }
        zz = sum(x * x for x in zeta_w)
        fb = [delta0[k] - d_ff[k] for k in range(3)]
        out: dict[str, list[float]] = {}
        for name, z in zj.items():
            share = sum(zeta_w[k] * z[k] for k in range(3)) / zz if zz > 0.0 else 0.0
            out[f"w.{name}"] = [fb[k] * share for k in range(3)]
        out["w.feedforward"] = [d_ff[k] - d_D[k] for k in range(3)]
        out["w.moment_estimate"] = list(d_D)
        b0 = self._beta_w0
        scale_b = 1.0 - (b0 * b0 / math.sqrt(b0 * b0 * n_e * n_e * zz + g.eps_w)) / (
            beta_w**2 / math.sqrt(beta_w**2 * n_e * n_e * zz + g.eps_w)
        )
        out["w.beta_effect"] = [fb[k] * scale_b for k in range(3)]
        first = T0 - T_ff - T_int - T_p + g_v * math.tanh(xe * g_v * zeta / g.eps_v)
        for name, a in parts_v.items():
            out[f"v.{name}"] = [first * a / alpha if alpha != 0.0 else 0.0]
        out["v.bias_estimate"] = [T0 - T_ff - T_int - T_p - first]
        out["v.feedforward"] = [T_ff]
        out["v.speed_integral"] = [T_int]
        out["v.speed_proportional"] = [T_p]
        bv0 = g.beta_v0
        out["v.beta_effect"] = [first - (-(alpha * bv0 / zeta) * math.tanh(xe * alpha * bv0 / g.eps_v))]
        return out

    def telemetry_row(self, t: float) -> tuple[tuple[str, ...], list[float]] | None:
        """``{"t": t, **telemetry()}`` as (fields, values) after an update (flightsim.control: the
        law's OUT, in TEL_KEYS order); None before the first update."""
        if not self._tel_pending:
            return None
        vals = self._OUT.tolist()
        vals.insert(0, t)
        return self._tel_row_fields, vals

    def telemetry(self) -> dict[str, float]:
        if self._tel_pending:  # the law's OUT, in TEL_KEYS order
            self._tel.update(zip(self._tel_keys, self._OUT.tolist()))
            self._tel_pending = False
        return self._tel


def _lambda_min_sym(M) -> float:
    """Smallest eigenvalue of a symmetric 3x3 matrix (numpy.linalg.eigvalsh, LAPACK's symmetric solver)."""
    return float(np.linalg.eigvalsh(np.array(M, dtype=float))[0])
