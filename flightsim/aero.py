"""Aerodynamic forces and moments of the analytic model, paper eqs. (7), (8), (10).

Coefficient build-up after Beard & McLain (2012), ch. 4, with the project's drag law (a quadratic
polar, see docs/airframe.md). Forces follow (7) with R3^T (erratum E10): lift, drag and side force
are wind-axis coefficients. Everything is SI; angles in rad; body FRD axes; moments about the CG.
"""

from __future__ import annotations

import math

from flightsim.airframe import Aero, Airframe


def stall_sigma(alpha: float, M: float, alpha0: float) -> float:
    """Blending weight of Beard & McLain (4.10): ~0 in the linear range, ~1 past stall.

    sigma = (1 + e^-M(a-a0) + e^M(a+a0)) / ((1 + e^-M(a-a0))(1 + e^M(a+a0))). With alpha in
    [-pi, pi] and M <= 150 the exponents stay below 700, so nothing overflows.
    """
    ea = math.exp(-M * (alpha - alpha0))
    eb = math.exp(M * (alpha + alpha0))
    return (1.0 + ea + eb) / ((1.0 + ea) * (1.0 + eb))


def lift_coefficient_alpha(aero: Aero, alpha: float) -> float:
    """Static C_L(alpha): linear C_L0 + C_La alpha blended into flat-plate 2 sin^2 a cos a."""
    s = stall_sigma(alpha, aero.stall_M, aero.stall_alpha0_rad)
    flat = 2.0 * math.copysign(1.0, alpha) * math.sin(alpha) ** 2 * math.cos(alpha)
    return (1.0 - s) * (aero.C_L0 + aero.C_La * alpha) + s * flat


def drag_coefficient_alpha(aero: Aero, alpha: float, aspect_ratio: float, C_Dp: float | None = None) -> float:
    """Static C_D(alpha) = C_Dp + (C_L0 + C_La alpha)^2 / (pi e AR) (quadratic polar)."""
    cdp = aero.C_Dp if C_Dp is None else C_Dp
    cl = aero.C_L0 + aero.C_La * alpha
    return cdp + cl * cl / (math.pi * aero.oswald_e * aspect_ratio)


def forces_moments(
    af: Airframe,
    u: float,
    v: float,
    w: float,
    p: float,
    q: float,
    r: float,
    da: float,
    de: float,
    dr: float,
    rho: float,
) -> tuple[float, float, float, float, float, float]:
    """Aerodynamic body force (N) and moment about the CG (N m), control terms included.

    ``u, v, w`` is the air-relative body velocity (m/s), ``p, q, r`` body rates (rad/s), ``da, de,
    dr`` surface deflections (rad), ``rho`` density (kg/m^3). Returns (fx, fy, fz, l, m, n); the
    moment is N + C(delta) delta of (4), (8), (10).
    """
    a = af.aero
    V = math.sqrt(u * u + v * v + w * w)
    if V < 1e-6:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    alpha = math.atan2(w, u)
    beta = math.asin(max(-1.0, min(1.0, v / V)))  # erratum E3: arcsin(v/V)
    qS = 0.5 * rho * V * V * af.S_m2
    cq = af.c_m / (2.0 * V)
    bq = af.b_m / (2.0 * V)
    CL = lift_coefficient_alpha(a, alpha) + a.C_Lq * cq * q + a.C_Lde * de
    CD = drag_coefficient_alpha(a, alpha, af.aspect_ratio) + a.C_Dq * cq * q + a.C_Dde * de
    CY = a.C_Y0 + a.C_Yb * beta + a.C_Yp * bq * p + a.C_Yr * bq * r + a.C_Yda * da + a.C_Ydr * dr
    ca, sa = math.cos(alpha), math.sin(alpha)
    cb, sb = math.cos(beta), math.sin(beta)
    # (7): F = qS R3^T [-C_D, C_Y, -C_L]
    fx = qS * (-ca * cb * CD - ca * sb * CY + sa * CL)
    fy = qS * (-sb * CD + cb * CY)
    fz = qS * (-sa * cb * CD - sa * sb * CY - ca * CL)
    Cl = a.C_l0 + a.C_lb * beta + a.C_lp * bq * p + a.C_lr * bq * r + a.C_lda * da + a.C_ldr * dr
    Cm = a.C_m0 + a.C_ma * alpha + a.C_mq * cq * q + a.C_mde * de
    Cn = a.C_n0 + a.C_nb * beta + a.C_np * bq * p + a.C_nr * bq * r + a.C_nda * da + a.C_ndr * dr
    return fx, fy, fz, qS * af.b_m * Cl, qS * af.c_m * Cm, qS * af.b_m * Cn


def control_effectiveness(af: Airframe, qbar: float) -> tuple[tuple[float, float, float], ...]:
    """C(delta) of (10): moment (N m) per rad of [aileron, elevator, rudder], body axes."""
    a = af.aero
    qSb = qbar * af.S_m2 * af.b_m
    qSc = qbar * af.S_m2 * af.c_m
    return (
        (qSb * a.C_lda, 0.0, qSb * a.C_ldr),
        (0.0, qSc * a.C_mde, 0.0),
        (qSb * a.C_nda, 0.0, qSb * a.C_ndr),
    )
