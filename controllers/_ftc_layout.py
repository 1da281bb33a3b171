"""The memory layout of ``fixed-time-ftc``: every float64 array the law and its kernel share, by field.

One definition, read by three users: the law (controllers/_ftc_law.py, run interpreted or compiled
by controllers/_ftc_kernel.py), the controller (controllers/fixed_time_ftc.py, which keeps the
persistent state in ``X``, fills ``IN`` and the neighbours' rows and reads ``OUT`` and, for the term
split, the scratch) and the packer (``FixedTimeFTC._pack``, :func:`pack_constants`,
:func:`pack_airframe`). Each array is a :class:`Layout`: fields added in order, each given the
next free offset, so the fields of an array are contiguous, never overlap, and the array's size is
the sum of their lengths. The offsets are plain module-level ints (``X_XI_WD``, ``IN_BOUNDS``, ...):
numba reads a global int as a compile-time constant, so ``IN[L.IN_BOUNDS + L.B_RATE + k]`` compiles
to the machine code of the literal ``IN[23 + k]``.

Arrays (all float64; lengths in floats):

- ``X``, the persistent state of one controller: the adaptive estimates of (31)-(33), (35), (36),
  the filter state xi_wd of (55), the low-passed deflections of Remark 2, the last command, the
  input weights W and the moment estimate D^ (rad/s^2).
- ``IN``, the kernel's inputs of one tick: this UAV's state (m/s, rad, rad/s), the reference, the
  state bounds and their time derivatives (:data:`flightsim.control.BOUND_FIELDS` order) and the
  gains K2..K5 in effect at t.
- ``OUT``, the telemetry, one float per key of :data:`TEL_KEYS` (the keys' order is the order the
  Python law first inserts them, which is the log's field order).
- ``INFO`` (x, F1, F2 of a scaling that left its bounds), ``MSG`` (the attitude error, rad, and its
  rate, rad/s, that the UAV broadcasts), ``SCRATCH`` (the kernel's temporaries, one field each).
- ``W``, the work array of one controller: X, IN, OUT, INFO, MSG, SCRATCH, then one ``NB`` row per
  neighbour (its last message's err, err_rate and 1.0 if a message was received).
- ``C``, the constants of one controller: the counts, ``P`` (constants derived from the gains once,
  by name), ``AF`` (the packed airframe), J0 and J0^-1 (kg m^2, row-major), then the RBF centres
  (``RBF_DIM`` per centre, v then w) and the neighbours' weights a_ij, whose lengths the counts give.

numba caches the compiled kernel keyed on the law's own file only and freezes the globals it read
(numba docs, "Cache Notes"), so an edit here would leave a stale kernel in ``__pycache__``: the law
checks :data:`LAYOUT_DIGEST` against the digest written in its own file (``COMPILED_FOR_LAYOUT``) at
import, and that edit of the law's file is what invalidates the cache.
"""

from __future__ import annotations

import hashlib

import numpy as np

from flightsim.airframe import Aero, Airframe
from flightsim.control import BOUND_FIELDS


class Layout:
    """The fields of one float64 array, in order: ``field(name, length)`` gives each the next free
    offset (so fields are contiguous and disjoint by construction); ``size`` is the total length."""

    def __init__(self, name: str) -> None:
        self.name = name
        self.fields: dict[str, tuple[int, int]] = {}  # name -> (offset, length)
        self.size = 0

    def field(self, name: str, length: int = 1) -> int:
        """Append a field of ``length`` floats; its offset."""
        if name in self.fields:
            raise ValueError(f"layout {self.name}: field {name!r} defined twice")
        if length < 1:
            raise ValueError(f"layout {self.name}: field {name!r}: expected a length >= 1, got {length}")
        offset = self.size
        self.fields[name] = (offset, length)
        self.size += length
        return offset

    def offset(self, name: str) -> int:
        return self.fields[name][0]

    def slice(self, first: str, last: str | None = None) -> slice:
        """The span of field ``first``, or of the fields ``first`` to ``last`` inclusive."""
        start = self.fields[first][0]
        o, n = self.fields[last or first]
        return slice(start, o + n)

    def names(self) -> tuple[str, ...]:
        return tuple(self.fields)


# -- X: the persistent state --------------------------------------------------------------------
X = Layout("X")
X_PHI_V = X.field("Phi_v")  # Phi^_v of (31)
X_G_V = X.field("g_v")  # g^_v of (32)
X_BETA_V = X.field("beta_v")  # beta^_v of (33)
X_PHI_W = X.field("Phi_w")  # Phi^_w of (35)
X_BETA_W = X.field("beta_w")  # beta^_w of (36)
X_XI_WD = X.field("xi_wd", 3)  # the filter state of (55)
X_DELTA_F = X.field("delta_f", 3)  # delta_0 low-passed for the RBF input (Remark 2), rad
X_LAST_DELTA = X.field("last_delta", 3)  # the last command's deflections (F0 of (30)), rad
X_W = X.field("W", 3)  # input weights of (34) (1.0 each in the printed law)
X_D = X.field("D_hat", 3)  # the moment estimate D^, rad/s^2 (an addition)
X_DV = X.field("D_hat_v")  # the speed integral's estimate D^_v, m/s^2 (an addition)
X_STARTED = X.field("started")  # 1.0 once the first tick has set the filter state xi_wd, else 0.0
X_SIZE = X.size

# -- IN: one tick's inputs ------------------------------------------------------------------------
IN = Layout("IN")
IN_U = IN.field("u")  # body velocity, m/s
IN_V = IN.field("v")
IN_W = IN.field("w")
IN_AIRSPEED = IN.field("V")  # m/s
IN_PHI = IN.field("phi")  # Euler angles, rad
IN_THETA = IN.field("theta")
IN_PSI = IN.field("psi")
IN_P = IN.field("p")  # body rates, rad/s
IN_Q = IN.field("q")
IN_R = IN.field("r")
IN_REF_V = IN.field("V_r")  # reference speed, m/s
IN_REF_V_DOT = IN.field("V_r_dot")  # m/s^2
IN_REF_ATT = IN.field("att_r", 3)  # reference angles phi, theta, psi, rad
IN_REF_ATT_DOT = IN.field("att_r_dot", 3)  # their rates, rad/s
IN_BOUNDS = IN.field("bounds", len(BOUND_FIELDS))  # BOUND_FIELDS order (B_* below)
IN_BOUNDS_DOT = IN.field("bounds_dot", len(BOUND_FIELDS))  # their time derivatives
IN_K2 = IN.field("K2", 3)  # the gains of (54), (34) in effect at t (the schedule's)
IN_K3 = IN.field("K3", 3)
IN_K4 = IN.field("K4", 3)
IN_K5 = IN.field("K5", 3)
IN_SIZE = IN.size
#: offsets inside ``bounds`` and ``bounds_dot``: V_min, V_max (m/s), the angle bounds phi, theta,
#: psi (rad) and the rate bounds p, q, r (rad/s)
B_V_MIN, B_V_MAX, B_ATT, B_RATE = (BOUND_FIELDS.index(k) for k in ("V_min", "V_max", "phi_max", "p_max"))
if BOUND_FIELDS[B_ATT : B_ATT + 3] != ("phi_max", "theta_max", "psi_max") or BOUND_FIELDS[B_RATE : B_RATE + 3] != (
    "p_max", "q_max", "r_max"
):  # fmt: skip
    raise ImportError(f"controllers._ftc_layout: expected the angle and the rate bounds in order, got {BOUND_FIELDS}")

# -- OUT: the telemetry ---------------------------------------------------------------------------
AXES, RATES, SURF = ("phi", "theta", "psi"), ("p", "q", "r"), ("aileron", "elevator", "rudder")
SPEED_KEYS = ("xi_v", "eta_v", "mu_v", "e_v", "alpha_v", "Phi_v", "g_v", "beta_v", "T0")
ATT_FIELDS = ("net", "net_rate", "e", "xi", "eta", "mu")  # per attitude axis
RATE_FIELDS = ("xi_w", "eta_w", "mu_w", "xi_wc", "xi_wd", "e_w", "zeta_w")  # per body rate
SURF_FIELDS = ("delta0", "delta_f", "delta_ff")  # per surface
TAIL_KEYS = ("Phi_w", "beta_w", "D_hat_p", "D_hat_q", "D_hat_r", "D_hat_v")
CONSTANT_KEYS = ("lambda_i", "T_max_v", "T_max_w", "T_max_v_error", "T_max_w_error")  # filled once
#: telemetry keys in the order the Python law first inserts them
TEL_KEYS = (
    SPEED_KEYS
    + tuple(f"{f}_{a}" for a in AXES for f in ATT_FIELDS)
    + tuple(f"{f}_{a}" for a in RATES for f in RATE_FIELDS)
    + tuple(f"{f}_{c}" for c in SURF for f in SURF_FIELDS)
    + TAIL_KEYS
    + CONSTANT_KEYS
)
OUT = Layout("OUT")
for _key in TEL_KEYS:
    OUT.field(_key)
del _key
N_TEL = OUT.size
T_XI_V, T_ETA_V, T_MU_V, T_E_V, T_ALPHA_V, T_PHI_V, T_G_V, T_BETA_V, T_T0 = (OUT.offset(k) for k in SPEED_KEYS)
T_ATT, T_RATE, T_SURF = OUT.offset("net_phi"), OUT.offset("xi_w_p"), OUT.offset("delta0_aileron")
#: an axis's, rate's, surface's block: its stride and the offsets inside it
T_ATT_STRIDE, T_RATE_STRIDE, T_SURF_STRIDE = len(ATT_FIELDS), len(RATE_FIELDS), len(SURF_FIELDS)
TA_NET, TA_NET_RATE, TA_E, TA_XI, TA_ETA, TA_MU = range(T_ATT_STRIDE)
TR_XI_W, TR_ETA_W, TR_MU_W, TR_XI_WC, TR_XI_WD, TR_E_W, TR_ZETA_W = range(T_RATE_STRIDE)
TS_DELTA0, TS_DELTA_F, TS_DELTA_FF = range(T_SURF_STRIDE)
T_PHI_W, T_BETA_W, T_D_HAT = OUT.offset("Phi_w"), OUT.offset("beta_w"), OUT.offset("D_hat_p")
T_CONSTANTS = OUT.offset(CONSTANT_KEYS[0])

# -- INFO, MSG, the neighbours' rows ----------------------------------------------------------------
INFO_SIZE = 3  # x, F1, F2
MSG = Layout("MSG")
MSG_ERR = MSG.field("err", 3)  # the attitude error, rad (flightsim.control.attitude_error)
MSG_ERR_RATE = MSG.field("err_rate", 3)  # its rate, rad/s
MSG_SIZE = MSG.size
NB = Layout("NB")  # one row per neighbour, filled in this order by FixedTimeFTC.update
NB_ERR = NB.field("err", 3)
NB_ERR_RATE = NB.field("err_rate", 3)
NB_RECEIVED = NB.field("received")  # 1.0 if a message was received, else 0.0
NB_ROW = NB.size

RBF_DIM = 12  # length of the RBF input Theta = [u v w, phi theta psi, p q r, da de dr] of (19)

# -- SCRATCH: the kernel's temporaries, one field each (written before read) -----------------------
SCRATCH = Layout("SCRATCH")
S_RES = SCRATCH.field("res", 3)  # xi, eta, mu of one scaling
S_FM = SCRATCH.field("fm", 6)  # forces (N) and moments (N m) of forces_moments_k
S_OM = SCRATCH.field("om", 3)  # p, q, r
S_THETA_RBF = SCRATCH.field("theta_rbf", RBF_DIM)  # the RBF input Theta of (19)
S_ERR = SCRATCH.field("err", 3)
S_RATE = SCRATCH.field("rate", 3)
S_E_PHI = SCRATCH.field("e_phi", 3)
S_NB_RATE = SCRATCH.field("nb_rate", 3)
S_XI_P = SCRATCH.field("xi_phi", 3)
S_ETA_P = SCRATCH.field("eta_phi", 3)
S_MU_P = SCRATCH.field("mu_phi", 3)
S_XI_W = SCRATCH.field("xi_w", 3)
S_ETA_W = SCRATCH.field("eta_w", 3)
S_MU_W = SCRATCH.field("mu_w", 3)
S_K1 = SCRATCH.field("K1", 3)
S_T2 = SCRATCH.field("t2", 3)
S_T3 = SCRATCH.field("t3", 3)
S_INNER = SCRATCH.field("inner", 3)
S_R2 = SCRATCH.field("R2", 9)
S_R2INV = SCRATCH.field("R2inv", 9)
S_R2I = SCRATCH.field("R2i", 3)
S_XI_WC = SCRATCH.field("xi_wc", 3)
S_WV = SCRATCH.field("w_c_vector", 3)
S_TMP = SCRATCH.field("tmp", 3)
S_CROSS = SCRATCH.field("cross", 3)
S_JW = SCRATCH.field("J0_omega", 3)
S_GYRO = SCRATCH.field("gyro", 3)
S_AERO = SCRATCH.field("aero", 3)
S_C0 = SCRATCH.field("C0", 9)
S_D_FF = SCRATCH.field("d_ff", 3)
S_FB = SCRATCH.field("fm_sideslip", 6)
S_CI = SCRATCH.field("C0inv", 9)
S_FIXED = SCRATCH.field("fixed", 3)
S_BM = SCRATCH.field("B", 9)
S_BI = SCRATCH.field("Binv", 9)
S_DD = SCRATCH.field("d_D", 3)
S_Y = SCRATCH.field("y", 3)
S_E_W = SCRATCH.field("e_w", 3)
S_YA = SCRATCH.field("y_r1", 3)
S_YB = SCRATCH.field("y_r2", 3)
S_T4 = SCRATCH.field("t4", 3)
S_T5 = SCRATCH.field("t5", 3)
S_XI_W_RBF = SCRATCH.field("Xi_w", 3)
S_ZETA_W = SCRATCH.field("zeta_w", 3)
S_BT_E = SCRATCH.field("Bt_e", 3)
S_DELTA0 = SCRATCH.field("delta0", 3)
S_ES = SCRATCH.field("euler_rate_demand", 3)
S_WB = SCRATCH.field("w_c_euler", 3)
S_ALPHA_PARTS = SCRATCH.field("alpha_parts", 6)  # alpha_v of (30) by term: fixed-time, rbf, nominal, young, -V_r', mu
S_SPEED = SCRATCH.field("speed", 4)  # zeta_v, the speed feedforward's, integral's and proportional term's thrust (N)
S_XI_WD = SCRATCH.field("xi_wd", 3)  # the filter state of (55) at t
S_XI_WD_DOT = SCRATCH.field("xi_wd_dot", 3)  # its rate, the right side of (55)
S_E_ETA = SCRATCH.field("e_over_eta", 3)  # eta_w^-1 e_w
S_GAIN = SCRATCH.field("gain")  # the scalar gain of (34), E11
S_M = SCRATCH.field("trim_M", 9)  # the first tick's trim start: W B' eta^-1
S_MINV = SCRATCH.field("trim_Minv", 9)
S_U_DIR = SCRATCH.field("trim_u", 3)  # the direction of e*
S_D_TRIM = SCRATCH.field("trim_delta", 3)  # the trim deflections less the feedforward
S_XI_WD_TRIAL = SCRATCH.field("trim_xi_wd", 3)  # a trial filter state of the bisection
SCRATCH_SIZE = SCRATCH.size

# -- W: the work array ------------------------------------------------------------------------------
W = Layout("W")
W_X = W.field("X", X_SIZE)
W_IN = W.field("IN", IN_SIZE)
W_OUT = W.field("OUT", N_TEL)
W_INFO = W.field("INFO", INFO_SIZE)
W_MSG = W.field("MSG", MSG_SIZE)
W_SCRATCH = W.field("SCRATCH", SCRATCH_SIZE)
W_NB = W.size  # then NB_ROW floats per neighbour


def work_size(n_neighbours: int) -> int:
    """Length of the work array W for a UAV with that many neighbours."""
    return W_NB + NB_ROW * n_neighbours


# -- P: constants derived from the gains once (FixedTimeFTC._pack fills every one by name) ----------
P = Layout("P")
P_M = P.field("m")  # mass, kg
P_RHO = P.field("rho")  # nominal air density, kg/m^3
P_DT = P.field("dt")  # control period, s
P_LAM = P.field("lam")  # lambda_i of (25)
P_L1 = P.field("l1")  # lambda1
P_L2 = P.field("l2")  # lambda2
P_G0 = P.field("G0")  # gravity, m/s^2
P_C_V1 = P.field("c_v1")
P_C_V2 = P.field("c_v2")
P_SIG_P_V = P.field("sig_p_v")  # 2 p_v - 1
P_SIG_Q_V = P.field("sig_q_v")  # 2 q_v - 1
P_EPS_V = P.field("eps_v")
P_C2H_V1 = P.field("c2h_v1")  # 2 h_v1^2
P_C2H_V2 = P.field("c2h_v2")  # 2 h_v2^2
P_GV1 = P.field("gv1")  # gamma_v
P_GV2 = P.field("gv2")
P_GV3 = P.field("gv3")
P_SV1 = P.field("sv1")  # sigma_v
P_SV2 = P.field("sv2")
P_SV3 = P.field("sv3")
P_WIDTH_V = P.field("width_v")  # RBF widths
P_WIDTH_W = P.field("width_w")
P_P_PHI2 = P.field("p_phi2")  # 2 p_phi - 2
P_Q_PHI2 = P.field("q_phi2")  # 2 q_phi - 2
P_R1 = P.field("r1")  # the filter's exponents r1 = 2 q_phi - 1, r2 = 2 p_phi - 1 (E8)
P_R2 = P.field("r2")
P_R1M1 = P.field("r1m1")  # r1 - 1
P_R2M1 = P.field("r2m1")  # r2 - 1
P_KAPPA = P.field("kappa")  # the filter's gain of (55)
P_EPS_W = P.field("eps_w")
P_C2H_W1 = P.field("c2h_w1")  # 2 h_w1^2
P_C2H_W2 = P.field("c2h_w2")  # 2 h_w2^2
P_GW1 = P.field("gw1")  # gamma_w
P_GW2 = P.field("gw2")
P_SW1 = P.field("sw1")  # sigma_w
P_SW2 = P.field("sw2")
P_A_LP = P.field("a_lp")  # dt / (tau + dt) of Remark 2's low-pass
P_SUBSTEPS = P.field("substeps")  # RK4 sub-steps of the filter
P_NOMINAL_MOMENT = P.field("nominal_moment")  # NM_* below
P_WEIGHTING = P.field("weighting")  # WT_* below
P_RATE_FRACTION = P.field("rate_fraction", 3)  # the rate-command cap s_k per axis p, q, r; <= 0: none
P_SIDESLIP_K = P.field("sideslip_k")  # sideslip_cancel_fraction
P_SHAPING = P.field("shaping")  # SH_* below
P_EULER_CAP = P.field("euler_cap")  # euler_rate_cap
P_GD = P.field("gD")  # moment_estimate_gain
P_SD = P.field("sD")  # moment_estimate_leakage
P_DMAX = P.field("Dmax")  # moment_estimate_max_radps2
P_D_LYAPUNOV = P.field("D_lyapunov")  # 1.0: Gamma_k eta_w e_w, 2.0: lyapunov_capped, 0.0: K1 e_w (the weighting)
P_GAMMA_D = P.field("Gamma_D", 3)  # Gamma_k = gamma_D F_k(0)^4 of the "lyapunov" weighting
P_D_RATIO_MAX = P.field("D_ratio_max")  # moment_estimate_gain_ratio_max of "lyapunov_capped"
P_F0SQ = P.field("F0sq", 3)  # F_k(0)^2, rad^2/s^2
P_GAMMA_V = P.field("Gamma_v")  # Gamma_v = speed_integral_gain (F_v1 F_v2)^2 of the speed integral (0: off)
P_DV_MAX = P.field("Dv_max")  # speed_integral_max_mps2
P_SPEED_FF = P.field("speed_ff")  # 1.0: speed_feedforward (the known acceleration cancelled outside (30))
P_T_LO = P.field("T_lo")  # the thrust actuator's range, N (the speed integral is held beyond it)
P_T_HI = P.field("T_hi")
P_START = P.field("start")  # START_* below: the filter's initial state (55)
P_TRIM_ELEVATOR = P.field("trim_elevator")  # the elevator of the UAV's initial trim, rad (start: trim)
P_KP_V = P.field("kp_v")  # speed_proportional_gain, 1/s (0: off)
N_P = P.size
NM_AERO, NM_NONE, NM_CANCEL_TRIM = 0, 1, 2  # nominal_moment: aero, none, cancel_trim
WT_NONE, WT_EQUALISE, WT_SCHEDULED = 0, 1, 2  # input_weighting: none, equalise, equalise_scheduled
SH_AXIS, SH_VECTOR, SH_EULER = 0, 1, 2  # rate_command_shaping: axis, vector, euler
START_VIRTUAL, START_TRIM = 0, 1  # start: filter_at_virtual_control, trim

# -- AF: the packed airframe (geometry, then every Aero field) ------------------------------------
AF_GEOMETRY = ("S_m2", "b_m", "c_m", "aspect_ratio", "two")
AERO_FIELDS = tuple(Aero.__dataclass_fields__)
AF = Layout("AF")
for _key in AF_GEOMETRY + AERO_FIELDS:
    AF.field(_key)
del _key
N_AF = AF.size


def pack_airframe(af: Airframe) -> np.ndarray:
    """The airframe's S (m^2), b, c (m), aspect ratio (as Python computes it), 2.0 and the aero
    derivatives, in ``AF`` order."""
    vals = [af.S_m2, af.b_m, af.c_m, af.aspect_ratio, 2.0] + [float(getattr(af.aero, k)) for k in AERO_FIELDS]
    return np.array(vals, dtype=np.float64)


# -- C: the constants ---------------------------------------------------------------------------------
C = Layout("C")
C_NV = C.field("n_v")  # RBF centres of the speed loop
C_NW = C.field("n_w")  # RBF centres of the attitude loop
C_NB = C.field("n_nb")  # neighbours
C_P = C.field("P", N_P)
C_AF = C.field("AF", N_AF)
C_J0 = C.field("J0", 9)
C_J0INV = C.field("J0inv", 9)
C_CENTRES = C.size  # then CV (12 n_v), CW (12 n_w), NB_W (n_nb)


def pack_constants(
    P: np.ndarray, AF: np.ndarray, J0: np.ndarray, J0inv: np.ndarray, CV: np.ndarray, CW: np.ndarray, NB_W: np.ndarray
) -> np.ndarray:
    """The constant array C of one controller from the gains' constants P (``P`` order), the packed
    airframe, J0 and J0^-1 (3x3, kg m^2 and its inverse), the RBF centres (n x 12 each) and the
    neighbours' weights a_ij."""
    if P.shape != (N_P,) or AF.shape != (N_AF,):
        raise ValueError(f"pack_constants: expected P of {N_P} and AF of {N_AF} floats, got {P.shape}, {AF.shape}")
    out = np.empty(C_CENTRES + CV.size + CW.size + NB_W.size, dtype=np.float64)
    out[C_NV], out[C_NW], out[C_NB] = CV.shape[0], CW.shape[0], NB_W.shape[0]
    out[C.slice("P")] = P
    out[C.slice("AF")] = AF
    out[C.slice("J0")] = J0.reshape(-1)
    out[C.slice("J0inv")] = J0inv.reshape(-1)
    out[C_CENTRES:] = np.concatenate((CV.reshape(-1), CW.reshape(-1), NB_W))
    return out


#: what the compiled kernel's offsets depend on: every layout's fields, in order
LAYOUTS = (X, IN, OUT, MSG, NB, SCRATCH, W, P, AF, C)
LAYOUT_DIGEST = hashlib.sha256(
    repr([(lay.name, list(lay.fields.items())) for lay in LAYOUTS] + [BOUND_FIELDS, INFO_SIZE]).encode()
).hexdigest()[:16]
