"""The fixed-time law of ``fixed-time-ftc``, written once: one call of :func:`_ftc_step` per UAV per tick.

One source, two builds. The functions marked :func:`kernel` are plain Python, written as scalar loops
over float64 arrays. The interpreter runs their code objects (gain ``implementation: python``, which
needs nothing but numpy) on memoryviews of the arrays, which read and write Python floats
(controllers/fixed_time_ftc.py gives :func:`_sm` and :func:`_rows`, the two functions that shape a
view, their memoryview forms), and controllers/_ftc_kernel.py compiles the very same code objects
with numba (``implementation: numba``); run on the numpy arrays themselves, as tests do, the plain
functions give the same numbers too. The two builds give the same numbers bit for bit
(tests/test_one_source.py); controllers/fixed_time_ftc.py packs the arrays, calls one build or the
other, and turns the telemetry and the term split (``term_log``) into Python values. Every equation
cited is Zhang et al., IEEE Systems Journal 16(3), 2022; E-numbers are docs/paper-errata.md's readings.

:func:`_ftc_step` sees one UAV's share in two arrays and 18 scalars (numba's dispatcher unboxes an
array argument in about 0.25 us and a float in about 0.04 us, so the per-tick inputs come as scalars
and everything else in the two arrays). Every array's fields are defined in
controllers/_ftc_layout.py (``L``), whose offsets numba reads as compile-time constants:

- the scalars: this UAV's state (u, v, w, V m/s, phi, theta, psi rad, p, q, r rad/s) and the
  reference (V m/s, V_dot m/s^2, phi, theta, psi rad and the angles' rates rad/s), which the kernel
  copies into the state and reference fields of ``IN``;
- ``W``, the controller's work array (layout ``L.W``, :func:`work_size`), views of which the kernel
  takes: ``X``, the persistent state (adaptive estimates, filter states, input weights, whether the
  first tick has run; ``L.X``), updated in place (``FixedTimeFTC.X`` is the same view); ``IN``, the
  state, the reference, the state bounds and their rates at t and the gains K2..K5 in effect at t
  (looked up from the schedule in Python; ``L.IN``); ``OUT``, the telemetry in :data:`TEL_KEYS`
  order; ``INFO``; ``MSG``, the attitude error and its rate that the UAV broadcasts (the operations
  of :func:`flightsim.control.attitude_error`); the scratch its temporaries are carved from
  (``_sv``, ``_sm``, ``_sz`` at the fields of ``L.SCRATCH``: no allocation per call; the terms the
  term split reads are left there); and ``NB``, one row per neighbour (``L.NB``: err[3],
  err_rate[3] of its last message, 1.0 if a message was received);
- ``C``, its constants (``L.C``, :func:`pack_constants`): the counts, ``P`` (derived from the gains
  once, ``L.P``), ``AF`` (the packed airframe, :func:`pack_airframe`), ``J0``, ``J0inv``, the RBF
  centres ``CV``/``CW`` and ``NB_W``, the weights a_ij (a neighbour not heard counts with the UAV's
  own error, as in :func:`controllers._backstepping.network_error`).

It returns (code, T_x0, delta_0[3]): code 0, or the code of the scaling that left its bounds
(``ERR_NAMES``; ``INFO`` = x, F1, F2 so the caller raises the ConstraintViolation of
controllers._scaling.scale), or ``ERR_SINGULAR`` (a singular 3x3 matrix: C0 in ``cancel_trim``,
J0^-1 C0 with the moment estimate).

Why the builds agree to the last bit: no fast-math; sums start at 0.0 and add in index order;
``x ** y`` is libm ``pow`` in both (the exponents come from ``P`` at run time, so LLVM cannot rewrite
``pow(x, 2.0)`` as ``x * x``); ``%`` is CPython's float remainder in both; ``min``/``max`` are spelt
as the comparisons. Before this file was the one source, a separate Python law (lists of Python
floats) was kept bit-identical with it; the digests of tests/test_log_digest.py did not move when
it was deleted.

The aerodynamic model the law calls lives here too (:func:`forces_moments_k`,
:func:`control_effectiveness_k` of :func:`pack_airframe`'s array), a twin of flightsim/aero.py
checked against it exactly (tests/test_fast_path.py): numba's on-disk cache is invalidated by
changes to the file of the cached function only, not to the files of the functions it calls, so
everything the kernel calls lives in this one file (and the layout's offsets, which it reads from
another file, are pinned by :data:`COMPILED_FOR_LAYOUT`). Importing this module does not import numba.
"""

from __future__ import annotations

import math

from flightsim.controllers import _ftc_layout as L

#: the functions of the kernel, in definition order: controllers/_ftc_kernel.py compiles each with numba
KERNEL_FUNCTIONS: list[str] = []


def kernel(f):
    """Mark ``f`` as a function of the kernel: left as it is (the interpreter runs it, implementation
    ``python``) and compiled by numba in controllers/_ftc_kernel.py (implementation ``numba``)."""
    KERNEL_FUNCTIONS.append(f.__name__)
    return f


# -- the layout ---------------------------------------------------------------------------------
#: :data:`controllers._ftc_layout.LAYOUT_DIGEST` of the layout this file's code was compiled for.
#: numba's cache is keyed on this file and keeps the layout's offsets as they were when it compiled,
#: so a change of the layout is also an edit here (update the value), which invalidates the cache.
COMPILED_FOR_LAYOUT = "3a9bee502f8baa9e"
if L.LAYOUT_DIGEST != COMPILED_FOR_LAYOUT:
    raise RuntimeError(
        f"controllers/_ftc_law.py: COMPILED_FOR_LAYOUT is {COMPILED_FOR_LAYOUT!r}, the layout's digest is "
        f"{L.LAYOUT_DIGEST!r} (controllers/_ftc_layout.py changed): set COMPILED_FOR_LAYOUT to the new digest"
    )
pack_airframe, pack_constants, work_size, TEL_KEYS = L.pack_airframe, L.pack_constants, L.work_size, L.TEL_KEYS
#: the fields of :func:`pack_airframe`'s array (``AF`` of controllers._ftc_layout) by name
A_S, A_B, A_C, A_AR, A_TWO = (L.AF.offset(k) for k in L.AF_GEOMETRY)
(
    C_L0, C_La, C_Lq, C_Lde, C_Dp, C_Dq, C_Dde, C_m0, C_ma, C_mq, C_mde, OSWALD, STALL_M, STALL_A0,
    C_Y0, C_Yb, C_Yp, C_Yr, C_Yda, C_Ydr, C_l0, C_lb, C_lp, C_lr, C_lda, C_ldr,
    C_n0, C_nb, C_np, C_nr, C_nda, C_ndr,
) = (L.AF.offset(k) for k in (
    "C_L0", "C_La", "C_Lq", "C_Lde", "C_Dp", "C_Dq", "C_Dde", "C_m0", "C_ma", "C_mq", "C_mde", "oswald_e", "stall_M",
    "stall_alpha0_rad", "C_Y0", "C_Yb", "C_Yp", "C_Yr", "C_Yda", "C_Ydr", "C_l0", "C_lb", "C_lp", "C_lr", "C_lda",
    "C_ldr", "C_n0", "C_nb", "C_np", "C_nr", "C_nda", "C_ndr",
))  # fmt: skip


# -- the aerodynamic model: a twin of flightsim.aero -----------------------------------------------
@kernel
def forces_moments_k(A, u, v, w, p, q, r, da, de, dr, rho, out):
    """flightsim.aero.forces_moments into out[0:6] (fx, fy, fz, l, m, n)."""
    V = math.sqrt(u * u + v * v + w * w)
    if V < 1e-6:
        for k in range(6):
            out[k] = 0.0
        return
    alpha = math.atan2(w, u)
    x = v / V
    if not (x < 1.0):  # min(1.0, x)
        x = 1.0
    if not (x > -1.0):  # max(-1.0, x)
        x = -1.0
    beta = math.asin(x)
    S, b, c = A[A_S], A[A_B], A[A_C]
    qS = 0.5 * rho * V * V * S
    cq = c / (2.0 * V)
    bq = b / (2.0 * V)
    # lift_coefficient_alpha with stall_sigma
    M, a0 = A[STALL_M], A[STALL_A0]
    ea = math.exp(-M * (alpha - a0))
    eb = math.exp(M * (alpha + a0))
    sg = (1.0 + ea + eb) / ((1.0 + ea) * (1.0 + eb))
    flat = 2.0 * math.copysign(1.0, alpha) * abs(math.sin(alpha)) ** A[A_TWO] * math.cos(alpha)
    CLa = (1.0 - sg) * (A[C_L0] + A[C_La] * alpha) + sg * flat
    # drag_coefficient_alpha
    cl = A[C_L0] + A[C_La] * alpha
    CDa = A[C_Dp] + cl * cl / (math.pi * A[OSWALD] * A[A_AR])
    CL = CLa + A[C_Lq] * cq * q + A[C_Lde] * de
    CD = CDa + A[C_Dq] * cq * q + A[C_Dde] * de
    CY = A[C_Y0] + A[C_Yb] * beta + A[C_Yp] * bq * p + A[C_Yr] * bq * r + A[C_Yda] * da + A[C_Ydr] * dr
    ca, sa = math.cos(alpha), math.sin(alpha)
    cb, sb = math.cos(beta), math.sin(beta)
    out[0] = qS * (-ca * cb * CD - ca * sb * CY + sa * CL)
    out[1] = qS * (-sb * CD + cb * CY)
    out[2] = qS * (-sa * cb * CD - sa * sb * CY - ca * CL)
    Cl = A[C_l0] + A[C_lb] * beta + A[C_lp] * bq * p + A[C_lr] * bq * r + A[C_lda] * da + A[C_ldr] * dr
    Cm = A[C_m0] + A[C_ma] * alpha + A[C_mq] * cq * q + A[C_mde] * de
    Cn = A[C_n0] + A[C_nb] * beta + A[C_np] * bq * p + A[C_nr] * bq * r + A[C_nda] * da + A[C_ndr] * dr
    out[3] = qS * b * Cl
    out[4] = qS * c * Cm
    out[5] = qS * b * Cn


@kernel
def control_effectiveness_k(A, qbar, C):
    """flightsim.aero.control_effectiveness into the 3x3 array C."""
    qSb = qbar * A[A_S] * A[A_B]
    qSc = qbar * A[A_S] * A[A_C]
    C[0, 0], C[0, 1], C[0, 2] = qSb * A[C_lda], 0.0, qSb * A[C_ldr]
    C[1, 0], C[1, 1], C[1, 2] = 0.0, qSc * A[C_mde], 0.0
    C[2, 0], C[2, 1], C[2, 2] = qSb * A[C_nda], 0.0, qSb * A[C_ndr]


#: the codes _ftc_step returns: 0, 1 + the index in ERR_NAMES of the scaling that left its bounds,
#: or ERR_SINGULAR
ERR_NAMES = ("", "V - V_r", "e_phi", "e_theta", "e_psi", "p", "q", "r")
ERR_SINGULAR = 8


# -- helpers (inlined by numba) ------------------------------------------------------------------
@kernel
def _scale(x, F1, F2, F1d, F2d, res):
    """controllers._scaling.scale into res[0:3] = (xi, eta, mu); False outside the bounds."""
    a = F1 + x
    b = F2 - x
    if not (a > 0.0 and b > 0.0) or not math.isfinite(x):
        return False
    D = a * b
    D2 = D * D
    res[0] = x / D
    res[1] = (F1 * F2 + x * x) / D2
    res[2] = -x * (F1d * F2 + F1 * F2d + (F2d - F1d) * x) / D2
    return True


@kernel
def _sig(x, a):
    return math.copysign(abs(x) ** a, x) if x != 0.0 else 0.0


@kernel
def _norm3(v):
    acc = 0.0
    for k in range(3):
        acc += v[k] * v[k]
    return math.sqrt(acc)


@kernel
def _powvec(v, n, expo, out):
    """controllers._scaling.powvec: v * n**expo, 0 at n = 0 (n >= 0)."""
    if n == 0.0:
        for k in range(3):
            out[k] = 0.0
        return
    f = n**expo
    for k in range(3):
        out[k] = v[k] * f


@kernel
def _matvec(M, v, out):
    for i in range(3):
        out[i] = M[i, 0] * v[0] + M[i, 1] * v[1] + M[i, 2] * v[2]


@kernel
def _inv3(M, out):
    """controllers._scaling.inv3 of the 3x3 array M into out; False if M is singular."""
    a, b, c = M[0, 0], M[0, 1], M[0, 2]
    d, e, f = M[1, 0], M[1, 1], M[1, 2]
    g, h, i = M[2, 0], M[2, 1], M[2, 2]
    A, B_, C = e * i - f * h, -(d * i - f * g), d * h - e * g
    det = a * A + b * B_ + c * C
    if det == 0.0:
        return False
    out[0, 0], out[0, 1], out[0, 2] = A / det, -(b * i - c * h) / det, (b * f - c * e) / det
    out[1, 0], out[1, 1], out[1, 2] = B_ / det, (a * i - c * g) / det, -(a * f - c * d) / det
    out[2, 0], out[2, 1], out[2, 2] = C / det, -(a * h - b * g) / det, (a * e - b * d) / det
    return True


@kernel
def _matTvec(M, v, out):
    for i in range(3):
        out[i] = M[0, i] * v[0] + M[1, i] * v[1] + M[2, i] * v[2]


@kernel
def _wrap_pi(a):
    """flightsim.frames.wrap_pi; numba's float % is CPython's (fmod, then the sign fix-up)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


@kernel
def _rbf_sq_norm(theta, C, width):
    k2 = width * width
    tot = 0.0
    for n in range(C.shape[0]):
        d2 = 0.0
        for j in range(L.RBF_DIM):
            d = theta[j] - C[n, j]
            d2 += d * d
        s = math.exp(-d2 / k2)
        tot += s * s
    return tot


@kernel
def _filter_f(x, kappa, r1, r2):
    return -kappa * (x**r1 + x**r2) if x > 0.0 else 0.0


@kernel
def _filter_step(y, kappa, r1, r2, dt, substeps, out):
    """fixed_time_ftc.filter_step into out."""
    s = _norm3(y)
    if s == 0.0:
        for k in range(3):
            out[k] = 0.0
        return
    s0 = s
    h = dt / substeps
    for _ in range(int(substeps)):
        k1 = _filter_f(s, kappa, r1, r2)
        a = s + 0.5 * h * k1
        k2 = _filter_f(0.0 if 0.0 > a else a, kappa, r1, r2)
        a = s + 0.5 * h * k2
        k3 = _filter_f(0.0 if 0.0 > a else a, kappa, r1, r2)
        a = s + h * k3
        k4 = _filter_f(0.0 if 0.0 > a else a, kappa, r1, r2)
        s = s + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        if s <= 0.0:
            for k in range(3):
                out[k] = 0.0
            return
    f_ = s / s0
    for k in range(3):
        out[k] = y[k] * f_


# -- the law ---------------------------------------------------------------------------------------
@kernel
def _sv(S, o, n):
    """Scratch vector: the view S[o:o+n] (no allocation; every one the kernel uses is written
    before it is read)."""
    return S[o : o + n]


@kernel
def _sm(S, o):
    """A 3x3 matrix: S[o:o+9] viewed as 3x3 (C order)."""
    return S[o : o + 9].reshape((3, 3))


@kernel
def _rows(A, o, n, width):
    """A[o:o + n width] viewed as n rows of ``width`` (C order)."""
    return A[o : o + n * width].reshape((n, width))


@kernel
def _sz(S, o, n):
    """Scratch vector set to zeros (np.zeros(n) without the allocation)."""
    a = S[o : o + n]
    for k in range(n):
        a[k] = 0.0
    return a


@kernel
def _control(S, IN, P_, X, xi_wd, xi_wc, xi_w, eta_w, fixed, Bm, d_ff, ss_w, Phi_w, beta_w):
    """The attitude loop's output for the filter state ``xi_wd``, into the scratch: y = xi_wd - xi_wc and
    xi_wd' of (55), e_w = xi_w - xi_wd, Xi_w = e_w eta_w |s|^2 of (35), zeta_w and delta_0 of (34):

        zeta_w = K4 e |e|^(2p-2) + K5 e |e|^(2q-2) + fixed + Phi^_w eta_w Xi_w / (2 h1^2)
                 + eta_w^2 e / (2 h2^2) - xi_wd'
        delta_0 = -W (J0^-1 C0)' eta_w^-1 e_w g + d_ff,  g = beta^2 |zeta|^2 / sqrt(beta^2 |e|^2 |zeta|^2 + eps) (E11)

    ``fixed`` holds the terms of zeta_w that do not depend on xi_wd (lambda_i K1 (R2^-1)' eta_phi xi_phi,
    eta_w J0^-1 (gyro + N0), mu_w), ``Bm`` = J0^-1 C0, ``d_ff`` the feedforward deflections."""
    bw2 = beta_w * beta_w
    y, e_w = _sv(S, L.S_Y, 3), _sv(S, L.S_E_W, 3)
    for k in range(3):
        y[k] = xi_wd[k] - xi_wc[k]
        e_w[k] = xi_w[k] - xi_wd[k]
    ny = _norm3(y)
    ya, yb = _sv(S, L.S_YA, 3), _sv(S, L.S_YB, 3)
    _powvec(y, ny, P_[L.P_R1M1], ya)  # y |y|^(r1-1)
    _powvec(y, ny, P_[L.P_R2M1], yb)  # y |y|^(r2-1)
    n_e = _norm3(e_w)
    t4, t5 = _sv(S, L.S_T4, 3), _sv(S, L.S_T5, 3)
    _powvec(e_w, n_e, P_[L.P_P_PHI2], t4)
    _powvec(e_w, n_e, P_[L.P_Q_PHI2], t5)
    c2hw1, c2hw2, kappa = P_[L.P_C2H_W1], P_[L.P_C2H_W2], P_[L.P_KAPPA]
    Xi_w, zeta_w, xi_wd_dot = _sv(S, L.S_XI_W_RBF, 3), _sv(S, L.S_ZETA_W, 3), _sv(S, L.S_XI_WD_DOT, 3)
    e_eta = _sv(S, L.S_E_ETA, 3)
    for k in range(3):
        xi_wd_dot[k] = -kappa * (ya[k] + yb[k])  # (55)
        Xi_w[k] = e_w[k] * eta_w[k] * ss_w
        zeta_w[k] = (
            IN[L.IN_K4 + k] * t4[k]
            + IN[L.IN_K5 + k] * t5[k]
            + fixed[k]
            + Phi_w * eta_w[k] * Xi_w[k] / c2hw1
            + eta_w[k] * eta_w[k] * e_w[k] / c2hw2
            - xi_wd_dot[k]
        )
        e_eta[k] = e_w[k] / eta_w[k]
    zz = 0.0
    for k in range(3):
        zz += zeta_w[k] * zeta_w[k]
    Bt_e = _sv(S, L.S_BT_E, 3)
    _matTvec(Bm, e_eta, Bt_e)
    gain = bw2 * zz / math.sqrt(bw2 * n_e * n_e * zz + P_[L.P_EPS_W])  # (34), E11
    S[L.S_GAIN] = gain
    delta0 = _sv(S, L.S_DELTA0, 3)
    for k in range(3):
        delta0[k] = -X[L.X_W + k] * Bt_e[k] * gain + d_ff[k]


@kernel
def _trim_mismatch(s, S, IN, P_, X, xi_wc, xi_w, eta_w, fixed, Bm, d_ff, ss_w, Phi_w, beta_w):
    """(d(s) . d_trim) / |d_trim|^2 - 1 for the deflection d(s) = delta_0 - d_ff that (34) commands at the
    filter state xi_w - s u (u, d_trim in the scratch; :func:`_initial_filter_state`)."""
    u_dir, d_trim = _sv(S, L.S_U_DIR, 3), _sv(S, L.S_D_TRIM, 3)
    trial = _sv(S, L.S_XI_WD_TRIAL, 3)
    for k in range(3):
        trial[k] = xi_w[k] - s * u_dir[k]
    _control(S, IN, P_, X, trial, xi_wc, xi_w, eta_w, fixed, Bm, d_ff, ss_w, Phi_w, beta_w)
    delta0 = _sv(S, L.S_DELTA0, 3)
    num = 0.0
    for k in range(3):
        num += (delta0[k] - d_ff[k]) * d_trim[k]
    den = 0.0
    for k in range(3):
        den += d_trim[k] * d_trim[k]
    return num / den - 1.0


@kernel
def _initial_filter_state(S, X, IN, P_, xi_w, xi_wc, eta_w, fixed, Bm, d_ff, ss_w, Phi_w, beta_w, out):
    """The initial state of the filter (55), which the paper leaves open, into ``out``.

    ``start: filter_at_virtual_control`` starts at xi_wd = xi_wc (y = 0). ``start: trim`` (bumpless)
    picks xi_wd = xi_w - e* with e* such that (34) commands the trim deflections of the UAV's initial
    condition less the feedforward, d_trim: delta_0 points along -W B' eta^-1 e, so e* = s u with
    u = -(W B' eta^-1)^-1 d_trim (normalised) and the scalar s found by bisection (60 halvings of a
    bracket doubled from [0, 1] up to 1e6). The filter then hands the offset over to the attitude loop
    within about 1/kappa. Where no such s exists (M singular, no sign change), xi_wc."""
    for k in range(3):
        out[k] = xi_wc[k]
    if P_[L.P_START] == L.START_VIRTUAL:
        return
    d_trim = _sv(S, L.S_D_TRIM, 3)
    d_trim[0] = 0.0 - d_ff[0]
    d_trim[1] = P_[L.P_TRIM_ELEVATOR] - d_ff[1]
    d_trim[2] = 0.0 - d_ff[2]
    if _norm3(d_trim) < 1e-9:  # e_w = 0
        for k in range(3):
            out[k] = xi_w[k]
        return
    M = _sm(S, L.S_M)  # delta_0 - d_ff = -M e g
    for i in range(3):
        for k in range(3):
            M[i, k] = X[L.X_W + i] * Bm[k, i] / eta_w[k]
    Mi = _sm(S, L.S_MINV)
    if not _inv3(M, Mi):
        return
    u_dir = _sv(S, L.S_U_DIR, 3)
    _matvec(Mi, d_trim, u_dir)
    nu = _norm3(u_dir)
    if nu == 0.0:
        return
    for k in range(3):
        u_dir[k] = -u_dir[k] / nu
    lo, hi = 0.0, 1.0
    m = _trim_mismatch(hi, S, IN, P_, X, xi_wc, xi_w, eta_w, fixed, Bm, d_ff, ss_w, Phi_w, beta_w)
    while m < 0.0 and hi < 1e6:
        hi *= 2.0
        m = _trim_mismatch(hi, S, IN, P_, X, xi_wc, xi_w, eta_w, fixed, Bm, d_ff, ss_w, Phi_w, beta_w)
    if m < 0.0:
        return
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if _trim_mismatch(mid, S, IN, P_, X, xi_wc, xi_w, eta_w, fixed, Bm, d_ff, ss_w, Phi_w, beta_w) < 0.0:
            lo = mid
        else:
            hi = mid
    for k in range(3):
        out[k] = xi_w[k] - hi * u_dir[k]


@kernel
def _ftc_step(W, C, u, v, w, V, phi, theta, psi, p, q, r, rV, rVd, rphi, rtheta, rpsi, rphid, rthetad, rpsid):
    """One tick of fixed-time-ftc, the first one included (see the module docstring and fixed_time_ftc.py):
    the speed loop (23), (24), (30)-(33), the distributed error (25), the attitude loop (26)-(29),
    (54), the filter (55) (its initial state at the first tick, :func:`_initial_filter_state`), (34)
    (:func:`_control`), (35), (36) and Remark 2's low-pass, with the additions the constants turn on.

    ``W`` is the controller's work array (layout ``W_*``), ``C`` its constants (layout ``C_*``, built
    by :func:`pack_constants`); the state (u, v, w m/s, V m/s, phi, theta, psi rad, p, q, r rad/s) and
    the reference (V m/s, V_dot m/s^2, phi, theta, psi rad, their rates rad/s) come as scalars
    (cheaper for numba's dispatcher than an array filled in Python)."""
    X = W[L.W_X : L.W_X + L.X_SIZE]
    IN = W[L.W_IN : L.W_IN + L.IN_SIZE]
    OUT = W[L.W_OUT : L.W_OUT + L.N_TEL]
    INFO = W[L.W_INFO : L.W_INFO + L.INFO_SIZE]
    MSG = W[L.W_MSG : L.W_MSG + L.MSG_SIZE]
    S = W[L.W_SCRATCH : L.W_SCRATCH + L.SCRATCH_SIZE]
    nv, nw, nb = int(C[L.C_NV]), int(C[L.C_NW]), int(C[L.C_NB])
    NB = _rows(W, L.W_NB, nb, L.NB_ROW)
    P_ = C[L.C_P : L.C_P + L.N_P]
    AF = C[L.C_AF : L.C_AF + L.N_AF]
    J0 = _sm(C, L.C_J0)
    J0inv = _sm(C, L.C_J0INV)
    o = L.C_CENTRES
    CV = _rows(C, o, nv, L.RBF_DIM)
    o += L.RBF_DIM * nv
    CW = _rows(C, o, nw, L.RBF_DIM)
    o += L.RBF_DIM * nw
    NB_W = C[o : o + nb]
    IN[L.IN_U], IN[L.IN_V], IN[L.IN_W], IN[L.IN_AIRSPEED] = u, v, w, V
    IN[L.IN_PHI], IN[L.IN_THETA], IN[L.IN_PSI], IN[L.IN_P], IN[L.IN_Q], IN[L.IN_R] = phi, theta, psi, p, q, r
    IN[L.IN_REF_V], IN[L.IN_REF_V_DOT] = rV, rVd
    IN[L.IN_REF_ATT], IN[L.IN_REF_ATT + 1], IN[L.IN_REF_ATT + 2] = rphi, rtheta, rpsi
    IN[L.IN_REF_ATT_DOT], IN[L.IN_REF_ATT_DOT + 1], IN[L.IN_REF_ATT_DOT + 2] = rphid, rthetad, rpsid
    m, rho, dt, lam, l1, l2, G0 = P_[L.P_M], P_[L.P_RHO], P_[L.P_DT], P_[L.P_LAM], P_[L.P_L1], P_[L.P_L2], P_[L.P_G0]
    two = AF[A_TWO]
    u, v, w, V = IN[L.IN_U], IN[L.IN_V], IN[L.IN_W], IN[L.IN_AIRSPEED]
    phi, theta, psi, p, q, r = IN[L.IN_PHI], IN[L.IN_THETA], IN[L.IN_PSI], IN[L.IN_P], IN[L.IN_Q], IN[L.IN_R]
    rV, rVd = IN[L.IN_REF_V], IN[L.IN_REF_V_DOT]
    res = _sv(S, L.S_RES, 3)
    fm = _sv(S, L.S_FM, 6)
    om = _sv(S, L.S_OM, 3)
    om[0], om[1], om[2] = p, q, r
    # forces at the last command: F0 of (30)
    forces_moments_k(AF, u, v, w, p, q, r, X[L.X_LAST_DELTA], X[L.X_LAST_DELTA + 1], X[L.X_LAST_DELTA + 2], rho, fm)
    Fx, Fy, Fz = fm[0], fm[1], fm[2]
    # ----- speed loop ------------------------------------------------------------------------
    Vt = V - rV
    F1 = rV - IN[L.IN_BOUNDS + L.B_V_MIN]
    F2 = IN[L.IN_BOUNDS + L.B_V_MAX] - rV
    if not _scale(Vt, F1, F2, rVd - IN[L.IN_BOUNDS_DOT + L.B_V_MIN], IN[L.IN_BOUNDS_DOT + L.B_V_MAX] - rVd, res):
        INFO[0], INFO[1], INFO[2] = Vt, F1, F2
        return 1, 0.0, 0.0, 0.0, 0.0
    xi, eta, mu = res[0], res[1], res[2]
    zeta = u / (m * V)
    sf, cf, st, ct = math.sin(phi), math.cos(phi), math.sin(theta), math.cos(theta)
    gb0, gb1, gb2 = -G0 * st, G0 * sf * ct, G0 * cf * ct
    known = (u * (gb0 + Fx / m) + v * (gb1 + Fy / m) + w * (gb2 + Fz / m)) / V
    theta_rbf = _sv(S, L.S_THETA_RBF, L.RBF_DIM)  # Theta = [u v w, phi theta psi, p q r, delta_f] of (19)
    theta_rbf[0], theta_rbf[1], theta_rbf[2] = u, v, w
    theta_rbf[3], theta_rbf[4], theta_rbf[5], theta_rbf[6], theta_rbf[7], theta_rbf[8] = phi, theta, psi, p, q, r
    theta_rbf[9], theta_rbf[10], theta_rbf[11] = X[L.X_DELTA_F], X[L.X_DELTA_F + 1], X[L.X_DELTA_F + 2]
    ss_v = _rbf_sq_norm(theta_rbf, CV, P_[L.P_WIDTH_V])
    uvw2 = u * u + v * v + w * w
    vXi = xi * eta * uvw2 * ss_v
    V2 = V * V
    Phi_v, g_v, beta_v = X[L.X_PHI_V], X[L.X_G_V], X[L.X_BETA_V]
    c_v1, c_v2, eps_v, c2h1, c2h2 = P_[L.P_C_V1], P_[L.P_C_V2], P_[L.P_EPS_V], P_[L.P_C2H_V1], P_[L.P_C2H_V2]
    # with the speed feedforward, the known acceleration and the reference's are cancelled outside (30)
    if P_[L.P_SPEED_FF] != 0.0:
        kn, vrd = 0.0, 0.0
    else:
        kn, vrd = known, rVd
    # alpha_v of (30), term by term (kept in the scratch for FixedTimeFTC's term split)
    a_ft = c_v1 / eta * _sig(xi, P_[L.P_SIG_P_V]) + c_v2 / eta * _sig(xi, P_[L.P_SIG_Q_V])  # fixed-time terms
    a_rbf = Phi_v * vXi / (c2h1 * V2)  # the RBF estimate Phi^_v v'Xi_v / (2 h1^2 V^2)
    a_young = xi * eta * uvw2 / (c2h2 * V2)  # Young's inequality term xi eta v'v / (2 h2^2 V^2)
    a_mu = mu / eta
    alpha = a_ft + a_rbf + kn + a_young - vrd + a_mu
    parts = _sv(S, L.S_ALPHA_PARTS, 6)
    parts[0], parts[1], parts[2], parts[3], parts[4], parts[5] = a_ft, a_rbf, kn, a_young, -vrd, a_mu
    xe = xi * eta
    T0 = -(alpha * beta_v / zeta) * math.tanh(xe * alpha * beta_v / eps_v) - g_v * math.tanh(xe * g_v * zeta / eps_v)
    T_ff = 0.0
    T_int = 0.0
    if P_[L.P_SPEED_FF] != 0.0:  # cancelled outside (30): zeta_v T = V_r' - known
        T_ff = (known - rVd) / zeta
        T0 = T0 - T_ff
    if P_[L.P_GAMMA_V] > 0.0:  # the speed integral, cancelled outside (30): zeta_v T = -D^_v
        T_int = X[L.X_DV] / zeta
        T0 = T0 - T_int
    T_p = 0.0
    if P_[L.P_KP_V] > 0.0:  # the speed proportional term, outside (30): zeta_v T = -k_P (V - V_r)
        T_p = P_[L.P_KP_V] * Vt / zeta
        T0 = T0 - T_p
    sp = _sv(S, L.S_SPEED, 4)
    sp[0], sp[1], sp[2], sp[3] = zeta, T_ff, T_int, T_p
    gv1, gv2, gv3, sv1, sv2, sv3 = P_[L.P_GV1], P_[L.P_GV2], P_[L.P_GV3], P_[L.P_SV1], P_[L.P_SV2], P_[L.P_SV3]
    dPhi_v = gv1 * xe * vXi / (c2h1 * V2) - gv1 * sv1 * Phi_v
    dg_v = gv2 * abs(xe) * zeta - gv2 * sv2 * g_v
    dbeta_v = gv3 * xe * alpha - gv3 * sv3 * beta_v
    OUT[L.T_XI_V], OUT[L.T_ETA_V], OUT[L.T_MU_V], OUT[L.T_E_V], OUT[L.T_ALPHA_V] = xi, eta, mu, Vt, alpha
    OUT[L.T_PHI_V], OUT[L.T_G_V], OUT[L.T_BETA_V], OUT[L.T_T0] = Phi_v, g_v, beta_v, T0
    X[L.X_PHI_V] = Phi_v + dt * dPhi_v
    X[L.X_G_V] = g_v + dt * dg_v
    X[L.X_BETA_V] = beta_v + dt * dbeta_v
    D_v = X[L.X_DV]
    hold = (T0 >= P_[L.P_T_HI] and xe < 0.0) or (T0 <= P_[L.P_T_LO] and xe > 0.0)  # anti-windup
    if P_[L.P_GAMMA_V] > 0.0 and not hold:  # the speed integral, projected onto |D^_v| <= max (as Python)
        Dvm = P_[L.P_DV_MAX]
        x = D_v + dt * (P_[L.P_GAMMA_V] * xe)
        if -Dvm > x:
            x = -Dvm
        if Dvm < x:
            x = Dvm
        X[L.X_DV] = x
    # ----- attitude loop: distributed synchronisation error (25) ----------------------------
    err = _sv(S, L.S_ERR, 3)
    rate = _sv(S, L.S_RATE, 3)
    err[0] = phi - IN[L.IN_REF_ATT]
    err[1] = theta - IN[L.IN_REF_ATT + 1]
    err[2] = _wrap_pi(psi - IN[L.IN_REF_ATT + 2])
    tt = math.tan(theta)
    rate[0] = p + (sf * q + cf * r) * tt - IN[L.IN_REF_ATT_DOT]
    rate[1] = cf * q - sf * r - IN[L.IN_REF_ATT_DOT + 1]
    rate[2] = (sf * q + cf * r) / ct - IN[L.IN_REF_ATT_DOT + 2]
    for k in range(3):  # the broadcast's attitude error and rate (flightsim.control.attitude_error)
        MSG[L.MSG_ERR + k], MSG[L.MSG_ERR_RATE + k] = err[k], rate[k]
    e_phi = _sv(S, L.S_E_PHI, 3)
    nb_rate = _sz(S, L.S_NB_RATE, 3)
    for k in range(3):
        e_phi[k] = l1 * err[k]
    for n in range(NB_W.shape[0]):
        a = NB_W[n]
        has = NB[n, L.NB_RECEIVED] != 0.0
        for k in range(3):
            ej = NB[n, L.NB_ERR + k] if has else err[k]
            rj = NB[n, L.NB_ERR_RATE + k] if has else rate[k]
            e_phi[k] += l2 * a * (err[k] - ej)
            nb_rate[k] += a * rj
    xi_p, eta_p, mu_p = _sv(S, L.S_XI_P, 3), _sv(S, L.S_ETA_P, 3), _sv(S, L.S_MU_P, 3)
    for k in range(3):
        rr, rd = IN[L.IN_REF_ATT + k], IN[L.IN_REF_ATT_DOT + k]
        amax, amaxd = IN[L.IN_BOUNDS + L.B_ATT + k], IN[L.IN_BOUNDS_DOT + L.B_ATT + k]
        Fa, Fb = lam * (amax + rr), lam * (amax - rr)
        Fad, Fbd = lam * (amaxd + rd), lam * (amaxd - rd)
        if not _scale(e_phi[k], Fa, Fb, Fad, Fbd, res):
            INFO[0], INFO[1], INFO[2] = e_phi[k], Fa, Fb
            return 2 + k, 0.0, 0.0, 0.0, 0.0
        xi_p[k], eta_p[k], mu_p[k] = res[0], res[1], res[2]
    # body rates (28), (29)
    xi_w, eta_w, mu_w, K1 = _sv(S, L.S_XI_W, 3), _sv(S, L.S_ETA_W, 3), _sv(S, L.S_MU_W, 3), _sv(S, L.S_K1, 3)
    for k in range(3):
        F, Fd = IN[L.IN_BOUNDS + L.B_RATE + k], IN[L.IN_BOUNDS_DOT + L.B_RATE + k]
        if not _scale(om[k], F, F, Fd, Fd, res):
            INFO[0], INFO[1], INFO[2] = om[k], F, F
            return 5 + k, 0.0, 0.0, 0.0, 0.0
        xi_w[k], eta_w[k], mu_w[k] = res[0], res[1], res[2]
        K1[k] = (F + om[k]) * (F - om[k])  # E9
    # virtual control (54)
    t2, t3 = _sv(S, L.S_T2, 3), _sv(S, L.S_T3, 3)
    n_xp = _norm3(xi_p)
    _powvec(xi_p, n_xp, P_[L.P_P_PHI2], t2)
    _powvec(xi_p, n_xp, P_[L.P_Q_PHI2], t3)
    inner = _sv(S, L.S_INNER, 3)
    for k in range(3):
        K2, K3 = IN[L.IN_K2 + k], IN[L.IN_K3 + k]
        rd = IN[L.IN_REF_ATT_DOT + k]
        inner[k] = (K2 * t2[k] + K3 * t3[k]) / eta_p[k] + mu_p[k] / eta_p[k] - lam * rd - l2 * nb_rate[k]
    tth = st / ct
    R2 = _sm(S, L.S_R2)
    R2[0, 0], R2[0, 1], R2[0, 2] = 1.0, 0.0, -st
    R2[1, 0], R2[1, 1], R2[1, 2] = 0.0, cf, sf * ct
    R2[2, 0], R2[2, 1], R2[2, 2] = 0.0, -sf, cf * ct
    R2inv = _sm(S, L.S_R2INV)
    R2inv[0, 0], R2inv[0, 1], R2inv[0, 2] = 1.0, sf * tth, cf * tth
    R2inv[1, 0], R2inv[1, 1], R2inv[1, 2] = 0.0, cf, -sf
    R2inv[2, 0], R2inv[2, 1], R2inv[2, 2] = 0.0, sf / ct, cf / ct
    R2i = _sv(S, L.S_R2I, 3)
    _matvec(R2, inner, R2i)
    frac = P_[L.P_RATE_FRACTION]  # p's fraction; <= 0: no cap on any axis
    xi_wc = _sv(S, L.S_XI_WC, 3)
    shaping = int(P_[L.P_SHAPING])
    if frac > 0.0 and shaping == L.SH_EULER:  # the Euler-rate demand limited per axis, R2, then per body axis
        es = _sv(S, L.S_ES, 3)
        for k in range(3):
            lim = P_[L.P_EULER_CAP] * IN[L.IN_BOUNDS + L.B_RATE + k]
            x = -inner[k] / lam
            if -lim > x:  # min(max(x, -lim), lim) as Python does it
                x = -lim
            if lim < x:
                x = lim
            es[k] = x
        wb = _sv(S, L.S_WB, 3)
        _matvec(R2, es, wb)
        for k in range(3):
            lim = P_[L.P_RATE_FRACTION + k] * IN[L.IN_BOUNDS + L.B_RATE + k]
            w_c = lim * math.tanh(wb[k] / lim)
            xi_wc[k] = w_c / K1[k]
    elif frac > 0.0 and shaping == L.SH_VECTOR:  # w_c tanh(n) / n, n = max_k |w_c,k| / (s F_k)
        wv = _sv(S, L.S_WV, 3)
        n = 0.0
        for k in range(3):
            wv[k] = -R2i[k] / lam
            x = abs(wv[k]) / (P_[L.P_RATE_FRACTION + k] * IN[L.IN_BOUNDS + L.B_RATE + k])
            if k == 0 or x > n:
                n = x
        f = math.tanh(n) / n if n > 0.0 else 1.0
        for k in range(3):
            xi_wc[k] = wv[k] * f / K1[k]
    else:
        for k in range(3):
            w_c = -R2i[k] / lam  # the body rate (54) asks for, K1 xi_wc
            if frac > 0.0:
                lim = P_[L.P_RATE_FRACTION + k] * IN[L.IN_BOUNDS + L.B_RATE + k]
                w_c = lim * math.tanh(w_c / lim)
            xi_wc[k] = w_c / K1[k]
    # terms of zeta_w (34) that do not depend on the filter state
    tmp = _sv(S, L.S_TMP, 3)
    for k in range(3):
        tmp[k] = eta_p[k] * xi_p[k]
    cross = _sv(S, L.S_CROSS, 3)
    _matTvec(R2inv, tmp, cross)
    Jw = _sv(S, L.S_JW, 3)
    _matvec(J0, om, Jw)
    tmp[0] = -(om[1] * Jw[2] - om[2] * Jw[1])
    tmp[1] = -(om[2] * Jw[0] - om[0] * Jw[2])
    tmp[2] = -(om[0] * Jw[1] - om[1] * Jw[0])
    gyro = _sv(S, L.S_GYRO, 3)
    _matvec(J0inv, tmp, gyro)
    nominal = int(P_[L.P_NOMINAL_MOMENT])
    aero = _sz(S, L.S_AERO, 3)
    if nominal == L.NM_AERO:  # J0^-1 N0: the nominal moment without control
        forces_moments_k(AF, u, v, w, p, q, r, 0.0, 0.0, 0.0, rho, fm)
        _matvec(J0inv, fm[3:], aero)
    qbar = 0.5 * rho * V2
    C0 = _sm(S, L.S_C0)
    control_effectiveness_k(AF, qbar, C0)
    d_ff = _sz(S, L.S_D_FF, 3)
    if nominal == L.NM_CANCEL_TRIM:  # C0 d_ff = -N0(alpha, V; beta = 0, omega = 0, delta = 0)
        al = math.atan2(w, u)
        ut, wt = V * math.cos(al), V * math.sin(al)
        forces_moments_k(AF, ut, 0.0, wt, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, rho, fm)
        kb = P_[L.P_SIDESLIP_K]
        if kb > 0.0:  # blend in that share of the sideslip moments: N0s + kb (N0(u, v, w) - N0s)
            fb = _sv(S, L.S_FB, 6)
            forces_moments_k(AF, u, v, w, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, rho, fb)
            for k in range(3):
                fm[3 + k] = fm[3 + k] + kb * (fb[3 + k] - fm[3 + k])
        Ci = _sm(S, L.S_CI)
        if not _inv3(C0, Ci):
            return ERR_SINGULAR, 0.0, 0.0, 0.0, 0.0
        _matvec(Ci, fm[3:], tmp)
        for k in range(3):
            d_ff[k] = -tmp[k]
    ss_w = _rbf_sq_norm(theta_rbf, CW, P_[L.P_WIDTH_W])
    fixed = _sv(S, L.S_FIXED, 3)
    for k in range(3):
        fixed[k] = lam * K1[k] * cross[k] + eta_w[k] * gyro[k] + eta_w[k] * aero[k] + mu_w[k]
    Bm = _sm(S, L.S_BM)  # J0^-1 C0, as nominal_B
    for i in range(3):
        for j in range(3):
            acc = 0.0
            for k in range(3):
                acc += J0inv[i, k] * C0[k, j]
            Bm[i, j] = acc
    if int(P_[L.P_WEIGHTING]) == L.WT_SCHEDULED:
        for k in range(3):
            acc = 0.0
            for l in range(3):
                acc += abs(Bm[l, k]) ** two
            X[L.X_W + k] = 1.0 / acc
    gD = P_[L.P_GD]
    if gD > 0.0:  # cancel the estimated moment: B d_D = -D^
        Bi = _sm(S, L.S_BI)
        if not _inv3(Bm, Bi):
            return ERR_SINGULAR, 0.0, 0.0, 0.0, 0.0
        dD = _sv(S, L.S_DD, 3)
        _matvec(Bi, X[L.X_D : L.X_D + 3], dD)
        for k in range(3):
            d_ff[k] = d_ff[k] + -dD[k]
    r1, r2, kappa = P_[L.P_R1], P_[L.P_R2], P_[L.P_KAPPA]
    Phi_w, beta_w = X[L.X_PHI_W], X[L.X_BETA_W]
    xi_wd = _sv(S, L.S_XI_WD, 3)  # the filter state of (55) at t
    if X[L.X_STARTED] == 0.0:  # the first tick: the filter's initial state (the paper leaves it open)
        _initial_filter_state(S, X, IN, P_, xi_w, xi_wc, eta_w, fixed, Bm, d_ff, ss_w, Phi_w, beta_w, xi_wd)
        for k in range(3):
            X[L.X_XI_WD + k] = xi_wd[k]
        X[L.X_STARTED] = 1.0
    for k in range(3):
        xi_wd[k] = X[L.X_XI_WD + k]
    _control(S, IN, P_, X, xi_wd, xi_wc, xi_w, eta_w, fixed, Bm, d_ff, ss_w, Phi_w, beta_w)
    y, e_w = _sv(S, L.S_Y, 3), _sv(S, L.S_E_W, 3)
    Xi_w, zeta_w, delta0 = _sv(S, L.S_XI_W_RBF, 3), _sv(S, L.S_ZETA_W, 3), _sv(S, L.S_DELTA0, 3)
    c2hw1 = P_[L.P_C2H_W1]
    # adaptive laws (35), (36)
    gw1, gw2, sw1, sw2 = P_[L.P_GW1], P_[L.P_GW2], P_[L.P_SW1], P_[L.P_SW2]
    acc = 0.0
    for k in range(3):
        acc += e_w[k] * eta_w[k] * Xi_w[k]
    dPhi_w = gw1 * acc / c2hw1 - sw1 * gw1 * Phi_w
    acc = 0.0
    for k in range(3):
        acc += e_w[k] * zeta_w[k]
    dbeta_w = gw2 * acc - sw2 * gw2 * beta_w
    for k in range(3):
        o = L.T_ATT + L.T_ATT_STRIDE * k
        OUT[o + L.TA_NET], OUT[o + L.TA_NET_RATE], OUT[o + L.TA_E] = e_phi[k] - l1 * err[k], nb_rate[k], e_phi[k]
        OUT[o + L.TA_XI], OUT[o + L.TA_ETA], OUT[o + L.TA_MU] = xi_p[k], eta_p[k], mu_p[k]
        o = L.T_RATE + L.T_RATE_STRIDE * k
        OUT[o + L.TR_XI_W], OUT[o + L.TR_ETA_W], OUT[o + L.TR_MU_W] = xi_w[k], eta_w[k], mu_w[k]
        OUT[o + L.TR_XI_WC], OUT[o + L.TR_XI_WD] = xi_wc[k], X[L.X_XI_WD + k]
        OUT[o + L.TR_E_W], OUT[o + L.TR_ZETA_W] = e_w[k], zeta_w[k]
        o = L.T_SURF + L.T_SURF_STRIDE * k
        OUT[o + L.TS_DELTA0], OUT[o + L.TS_DELTA_F], OUT[o + L.TS_DELTA_FF] = delta0[k], X[L.X_DELTA_F + k], d_ff[k]
    OUT[L.T_PHI_W], OUT[L.T_BETA_W] = Phi_w, beta_w
    OUT[L.T_D_HAT], OUT[L.T_D_HAT + 1], OUT[L.T_D_HAT + 2] = X[L.X_D], X[L.X_D + 1], X[L.X_D + 2]
    OUT[L.T_D_HAT + 3] = D_v
    # integrate the filters and estimates to t + dt
    if gD > 0.0:  # the moment estimate, projected onto |D^_k| <= D_max (min(max(.)) as Python does it)
        Dm, sD = P_[L.P_DMAX], P_[L.P_SD]
        for k in range(3):
            Dk = X[L.X_D + k]
            if P_[L.P_D_LYAPUNOV] == 1.0:  # Gamma_k eta_w e_w, the proof's weighting
                Gk = P_[L.P_GAMMA_D + k]
                rate = Gk * eta_w[k] * e_w[k] - Gk * sD * Dk
            elif P_[L.P_D_LYAPUNOV] == 2.0:  # lyapunov_capped: Gamma_k(w), its gain capped
                ef = eta_w[k] * P_[L.P_F0SQ + k]
                Gk = P_[L.P_GAMMA_D + k] * min(1.0, P_[L.P_D_RATIO_MAX] / (ef * ef))
                rate = Gk * eta_w[k] * e_w[k] - Gk * sD * Dk
            else:  # gamma_D K1 e_w, the rate error
                rate = gD * (om[k] - K1[k] * X[L.X_XI_WD + k]) - gD * sD * Dk
            x = Dk + dt * rate
            if -Dm > x:
                x = -Dm
            if Dm < x:
                x = Dm
            X[L.X_D + k] = x
    _filter_step(y, kappa, r1, r2, dt, P_[L.P_SUBSTEPS], tmp)
    for k in range(3):
        X[L.X_XI_WD + k] = xi_wc[k] + tmp[k]
    X[L.X_PHI_W] = Phi_w + dt * dPhi_w
    X[L.X_BETA_W] = beta_w + dt * dbeta_w
    a_lp = P_[L.P_A_LP]  # Remark 2: low-pass on delta_0 for the RBF input
    for k in range(3):
        X[L.X_DELTA_F + k] = X[L.X_DELTA_F + k] + a_lp * (delta0[k] - X[L.X_DELTA_F + k])
        X[L.X_LAST_DELTA + k] = delta0[k]
    return 0, OUT[L.T_T0], delta0[0], delta0[1], delta0[2]
