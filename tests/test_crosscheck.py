"""Cross-checks of the JSBSim plant against the analytic plant: same airframe, same trimmed start,
same inputs.

The models differ on purpose in a few ways (docs/jsbsim.md); every tolerance below names the
difference it allows for:

- gravity: JSBSim's rotating WGS84 Earth with J2 gravity gives an effective (gravitation plus
  centrifugal) g of about 9.796 m/s^2 at the origin's 34.25 deg latitude, against the analytic
  plant's flat-Earth g0 = 9.80665: the airframe is 0.1 % lighter in JSBSim (dg = 0.0104 m/s^2).
  Its effect is bounded by dg t (speed), dg t^2 / 2 (position) and dg t / V (flight-path angle).
- Coriolis: 2 Omega x v pushes an aircraft flying north at V sideways by Omega sin(lat) V t^2.
- integration and timing: JSBSim integrates (Adams-Bashforth 3, chosen in
  flightsim.plants.jsbsim_plant.INTEGRATORS) with the derivatives of the previous frame, the
  analytic plant with RK4 over the current one: inputs act one frame (dt) later, partly offset by
  the AB3 extrapolation. A time shift of at most dt changes a signal x by at most dt max |x'|
  (``one_frame`` below, taken from the analytic response); the measured errors are about half of it.
- tables: JSBSim interpolates C_L, C_D in alpha (error below 2e-5 in the linear range).
"""

import math

import numpy as np
import pytest

from conftest import SCENARIOS
from flightsim.aero import drag_coefficient_alpha, forces_moments, lift_coefficient_alpha
from flightsim.airframe import load_airframe
from flightsim.assembly import initial_condition
from flightsim.atmosphere import G0, isa_density
from flightsim.frames import R3
from flightsim.jsbsim_model import FT_M, LBF_N, LBFFT_NM, SLUG_KG
from flightsim.log.sink import MemorySink, NullSink
from flightsim.plants.analytic import AnalyticPlant
from flightsim.plants.base import STATE_FIELDS, ZERO_DISTURBANCE, Command, InitialCondition
from flightsim.plants.jsbsim_plant import JSBSimPlant
from flightsim.scenario import LoadedScenario, LogSpec, load_scenario
from flightsim.sim import Simulation
from flightsim.trim import trim

AF = load_airframe("aerosonde")
DT = 0.002
LAT_DEG, LON_DEG = 34.25, 108.95
ORIGIN = dict(origin_altitude_m=0.0, origin_latitude_deg=LAT_DEG, origin_longitude_deg=LON_DEG)
HEIGHT = 150.0
OMEGA_EARTH = 7.292115e-5  # rad/s, WGS84 (also JSBSim's FGInertial)
COL = {f: i for i, f in enumerate(STATE_FIELDS)}


def normal_gravity(lat: float, h: float) -> float:
    """WGS84 normal gravity (m/s^2) at geodetic latitude ``lat`` (rad) and height ``h`` (m):
    Somigliana's formula and the second-order free-air correction (NIMA TR8350.2, eqs. 4-1, 4-3)."""
    s2 = math.sin(lat) ** 2
    g = 9.7803253359 * (1 + 0.00193185265241 * s2) / math.sqrt(1 - 0.00669437999013 * s2)
    a, f, m = 6378137.0, 1 / 298.257223563, 0.00344978650684
    return g * (1 - 2 / a * (1 + f + m - 2 * f * s2) * h + 3 * h * h / (a * a))


G_LOCAL = normal_gravity(math.radians(LAT_DEG), HEIGHT)
DG = G0 - G_LOCAL


def test_normal_gravity_reference_values():
    # WGS84 normal gravity on the ellipsoid: 9.7803253359 at the equator, 9.8321849378 at the poles
    assert normal_gravity(0.0, 0.0) == pytest.approx(9.7803253359, abs=1e-10)
    assert normal_gravity(math.pi / 2, 0.0) == pytest.approx(9.8321849378, abs=1e-9)
    assert 0.0100 < DG < 0.0106


# -- open loop: trim, doublets, thrust step -------------------------------------------------------
DURATION = 6.0
DOUBLET = math.radians(2.0)


def open_loop_input(t: float, T0: float, de0: float) -> Command:
    """Trim; elevator doublet on [0.5, 1.5) s, aileron on [2, 3), rudder on [3.5, 4.5) (+-2 deg,
    0.5 s each way); thrust step of +10 N at 5 s."""

    def doublet(t0: float) -> float:
        return DOUBLET if t0 <= t < t0 + 0.5 else -DOUBLET if t0 + 0.5 <= t < t0 + 1.0 else 0.0

    return Command(T0 + (10.0 if t >= 5.0 else 0.0), doublet(2.0), de0 + doublet(0.5), doublet(3.5))


def fly(plant, ic: InitialCondition, T0: float, de0: float) -> np.ndarray:
    out = [list(plant.reset(ic).as_dict().values())]
    for k in range(int(round(DURATION / DT))):
        out.append(list(plant.step(open_loop_input(k * DT, T0, de0), ZERO_DISTURBANCE).as_dict().values()))
    plant.close()
    return np.array(out)


@pytest.fixture(scope="module", params=[40.0, 60.0], ids=["40mps", "60mps"])
def open_loop(request):
    V = request.param
    tp = trim(AF, V, isa_density(HEIGHT))
    ic = InitialCondition(
        0.0, 0.0, -HEIGHT, tp.u, 0.0, tp.w, 0.0, tp.theta, 0.0, 0.0, 0.0, 0.0, Command(tp.thrust, 0.0, tp.elevator, 0.0)
    )
    args = (ic, tp.thrust, tp.elevator)
    return {
        "V": V,
        "jsbsim": fly(JSBSimPlant(AF, DT, **ORIGIN), *args),
        "analytic": fly(AnalyticPlant(AF, DT, **ORIGIN), *args),
        "analytic_local_g": fly(AnalyticPlant(AF, DT, gravity_mps2=G_LOCAL, **ORIGIN), *args),
    }


def _err(run: dict, ref: str = "analytic") -> dict[str, float]:
    d = np.abs(run["jsbsim"] - run[ref]).max(axis=0)
    return {f: d[i] for f, i in COL.items()}


def test_open_loop_response_is_large_enough_to_mean_something(open_loop):
    x = open_loop["analytic"]
    peak = {f: np.max(np.abs(x[:, i] - x[0, i])) for f, i in COL.items()}
    assert peak["p"] > 0.6 and peak["q"] > 0.2 and peak["r"] > 0.4  # rad/s
    assert peak["phi"] > 0.15 and peak["beta"] > 0.07 and peak["theta"] > 0.03  # rad
    assert peak["V"] > 0.5  # m/s


def test_open_loop_trajectories_agree(open_loop):
    """Trim, elevator/aileron/rudder doublets and a thrust step over 6 s: JSBSim tracks the analytic
    plant within the bound of the modelled differences (module docstring), with 25 % margin."""
    V, T = open_loop["V"], DURATION
    ref = open_loop["analytic"]
    one_frame = np.abs(np.diff(ref, axis=0)).max(axis=0)  # dt max |x'| per state
    lag = {f: one_frame[i] for f, i in COL.items()}
    coriolis_acc = 2 * OMEGA_EARTH * math.sin(math.radians(LAT_DEG)) * V  # m/s^2, sideways
    bound = {
        # positions: gravity (dg t^2/2) along the flight path and vertically; Coriolis sideways
        "north": DG * T * T / 2,
        "east": coriolis_acc * T * T / 2,
        "h": DG * T * T / 2,
        # speeds: gravity (dg t) along track; Coriolis (2 Omega sin(lat) V t) sideways; time shift
        "u": DG * T + lag["u"],
        "V": DG * T + lag["V"],
        "v": coriolis_acc * T + lag["v"],
        "w": lag["w"],
        # angles: time shift; gravity turns the flight path by dg t / V; Earth rate on the heading
        "alpha": lag["alpha"],
        "beta": lag["beta"],
        "phi": lag["phi"],
        "theta": DG * T / V + lag["theta"],
        "psi": OMEGA_EARTH * math.sin(math.radians(LAT_DEG)) * T + lag["psi"],
        # body rates: time shift only (the Earth rate, 7e-5 rad/s, is far below)
        "p": lag["p"],
        "q": lag["q"],
        "r": lag["r"],
    }
    err = _err(open_loop)
    for f, b in bound.items():
        assert err[f] < 1.25 * b, f"{f}: |JSBSim - analytic| = {err[f]:.3g} > 1.25 x {b:.3g}"


def test_longitudinal_differences_are_the_gravity_difference(open_loop):
    """Fed the local normal gravity instead of g0, the analytic plant moves much closer to JSBSim in
    height, speed and pitch (so those differences are gravity); sideways, Coriolis stays."""
    e0, eg = _err(open_loop), _err(open_loop, "analytic_local_g")
    for f in ("h", "V", "u", "theta", "north"):
        assert eg[f] < e0[f] / 2, f
    assert eg["h"] < 0.04 and eg["V"] < 0.01
    V, T = open_loop["V"], DURATION
    coriolis = OMEGA_EARTH * math.sin(math.radians(LAT_DEG)) * V * T * T
    assert eg["east"] == pytest.approx(coriolis, rel=0.1)


# -- trim hold -----------------------------------------------------------------------------------
@pytest.mark.parametrize("V", [40.0, 60.0])
def test_the_projects_trim_holds_in_jsbsim_for_10_s(V):
    """UAV 2 of the paper's Task 1 (150 m, wings level, theta = 0) trimmed by flightsim.trim as the
    loop does it, flown open loop on JSBSim for 10 s. theta = 0 with alpha = -0.3 deg (40 m/s) or
    -1.5 deg (60 m/s) is a steady climb at gamma = -alpha. Measured drifts (40 / 60 m/s): V 0.031 /
    0.004 m/s (the 0.1 % lighter airframe starts a slow phugoid), theta 0.039 / 0.028 deg, phi
    0.010 deg and psi 0.054 / 0.049 deg (Coriolis side force), alpha and beta below 0.001 deg,
    body rates below 3e-4 rad/s. Bounds are about twice that."""
    sc = load_scenario(SCENARIOS / "paper_task1_penetration.yaml").model
    uav = sc.uavs[1].model_copy(update={"initial": sc.uavs[1].initial.model_copy(update={"speed_mps": V})})
    sc = sc.model_copy(update={"uavs": [uav]})
    ic, tp = initial_condition(sc, 0, AF)
    P = JSBSimPlant(
        AF,
        DT,
        origin_altitude_m=sc.origin.altitude_m,
        origin_latitude_deg=sc.origin.latitude_deg,
        origin_longitude_deg=sc.origin.longitude_deg,
    )
    s0 = P.reset(ic)
    X = [s0]
    for _ in range(5000):
        X.append(P.step(ic.actuator, ZERO_DISTURBANCE))
    dev = {f: max(abs(getattr(s, f) - getattr(s0, f)) for s in X) for f in STATE_FIELDS}
    deg = math.radians
    assert dev["V"] < 0.06
    assert dev["theta"] < deg(0.08) and dev["phi"] < deg(0.03) and dev["psi"] < deg(0.1)
    assert dev["alpha"] < deg(0.005) and dev["beta"] < deg(0.005)
    assert max(dev["p"], dev["q"], dev["r"]) < 1e-3
    # the height follows the steady climb V sin(gamma) t (curvature adds 0.01 m over 400-600 m)
    climb = V * math.sin(tp.gamma) * 10.0
    assert X[-1].h - s0.h == pytest.approx(climb, abs=0.5)  # measured 0.19 / 0.23 m higher (lighter)
    assert X[-1].t == 10.0


# -- forces and moments at given states ------------------------------------------------------------
# (V, alpha, beta, p, q, r, da, de, dr); alpha on the tables' 0.5 deg grid so the tables are exact
STATES = [
    (40.0, math.radians(2.5), 0.0, 0.0, 0.0, 0.0, 0.0, 0.02, 0.0),
    (25.0, math.radians(6.5), 0.0, 0.0, 0.3, 0.0, 0.0, -0.1, 0.0),
    (55.0, math.radians(-3.0), 0.0, 0.4, -0.1, -0.3, 0.05, 0.03, -0.04),
]
SIDESLIP_STATES = [
    (40.0, math.radians(3.0), 0.08, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    (35.0, math.radians(5.5), -0.05, 0.3, -0.2, 0.25, 0.05, -0.03, 0.04),
    (60.0, math.radians(-1.5), 0.12, -0.2, 0.1, 0.15, -0.02, 0.04, 0.1),
]


def jsbsim_forces_moments(state) -> tuple[np.ndarray, np.ndarray, float]:
    """Body aerodynamic force (N) and moment (N m) JSBSim computes after run_ic at ``state``,
    and its air density (kg/m^3)."""
    V, a, b, p, q, r, da, de, dr = state
    u, v, w = V * math.cos(a) * math.cos(b), V * math.sin(b), V * math.sin(a) * math.cos(b)
    P = JSBSimPlant(AF, DT, **ORIGIN)
    s = P.reset(InitialCondition(0.0, 0.0, -HEIGHT, u, v, w, 0.0, 0.0, 0.0, p, q, r, Command(0.0, da, de, dr)))
    assert (s.alpha, s.beta) == pytest.approx((a, b), abs=1e-12)
    get = P.read_property
    f = np.array([get(f"forces/fb{c}-aero-lbs") for c in "xyz"]) * LBF_N
    m = np.array([get(f"moments/{c}-aero-lbsft") for c in "lmn"]) * LBFFT_NM
    rho = get("atmosphere/rho-slugs_ft3") * SLUG_KG / FT_M**3
    P.close()
    return f, m, rho


def paper_7(state, rho: float) -> np.ndarray:
    """Body force of the paper's (7), F = qbar S R3^T [-C_D, C_Y, -C_L], written out independently."""
    V, a, b, p, q, r, da, de, dr = state
    c = AF.aero
    cq, bq = AF.c_m / (2 * V), AF.b_m / (2 * V)
    CL = lift_coefficient_alpha(c, a) + c.C_Lq * cq * q + c.C_Lde * de
    CD = drag_coefficient_alpha(c, a, AF.aspect_ratio) + c.C_Dq * cq * q + c.C_Dde * de
    CY = c.C_Y0 + c.C_Yb * b + c.C_Yp * bq * p + c.C_Yr * bq * r + c.C_Yda * da + c.C_Ydr * dr
    return 0.5 * rho * V * V * AF.S_m2 * R3(a, b).T @ np.array([-CD, CY, -CL])


@pytest.mark.parametrize("state", STATES + SIDESLIP_STATES)
def test_jsbsim_forces_are_the_papers_wind_axis_build_up(state):
    """JSBSim's DRAG/SIDE/LIFT axes with its Tw2b are the paper's (7) with R3^T (side force
    positive along the wind y axis); moments are flightsim.aero's, in body axes about the CG."""
    f, m, rho = jsbsim_forces_moments(state)
    scale = 0.5 * rho * state[0] ** 2 * AF.S_m2  # qbar S (N)
    np.testing.assert_allclose(f, paper_7(state, rho), rtol=0, atol=1e-9 * scale)
    V, a, b, p, q, r, da, de, dr = state
    u, v, w = V * math.cos(a) * math.cos(b), V * math.sin(b), V * math.sin(a) * math.cos(b)
    ref = forces_moments(AF, u, v, w, p, q, r, da, de, dr, rho)
    np.testing.assert_allclose(m, ref[3:], rtol=0, atol=1e-9 * scale * AF.b_m)


@pytest.mark.parametrize("state", STATES)
def test_forces_match_flightsim_aero_without_sideslip(state):
    f, m, rho = jsbsim_forces_moments(state)
    V, a, b, p, q, r, da, de, dr = state
    ref = forces_moments(AF, V * math.cos(a), 0.0, V * math.sin(a), p, q, r, da, de, dr, rho)
    scale = 0.5 * rho * V * V * AF.S_m2
    np.testing.assert_allclose(np.concatenate([f, m]), ref, rtol=0, atol=1e-9 * scale * AF.b_m)


@pytest.mark.parametrize("state", SIDESLIP_STATES)
def test_forces_in_sideslip_match_flightsim_aero(state):
    f, _, rho = jsbsim_forces_moments(state)
    V, a, b, p, q, r, da, de, dr = state
    u, v, w = V * math.cos(a) * math.cos(b), V * math.sin(b), V * math.sin(a) * math.cos(b)
    ref = forces_moments(AF, u, v, w, p, q, r, da, de, dr, rho)
    np.testing.assert_allclose(f, ref[:3], rtol=0, atol=1e-6)


# -- closed loop: the paper's scenarios on JSBSim ----------------------------------------------------
def _decimated(path, every: int = 10) -> LoadedScenario:
    loaded = load_scenario(path)
    sc = loaded.model
    names = ("reference", "command", "applied", "actuator", "margins", "controller")
    dec = {"/uav{i}/state": every, **{f"/uav{{i}}/{n}": 10**9 for n in names}}
    sc = sc.model_copy(update={"log": LogSpec(decimation=dec, start_time_utc=sc.log.start_time_utc)})
    return LoadedScenario(sc, loaded.path, loaded.text)


def test_task1_closed_loop_on_jsbsim_tracks_like_the_analytic_plant():
    """Task 1 (3 UAVs, 40 -> 60 m/s, pitch -10 deg, disturbance on UAV 3) with the pid baseline:
    JSBSim flies it to the end, and every UAV's state stays within small bounds of the analytic run
    (measured: V 0.0027 m/s, attitude 1.5e-4 rad, rates 2.1e-4 rad/s, height 0.037 m, north 0.018 m,
    east 0.086 m from Coriolis; the bounds are 2-3 times that)."""
    runs = {}
    for kind in ("jsbsim", "analytic"):
        sink = MemorySink()
        task1 = _decimated(SCENARIOS / "paper_task1_penetration.yaml")
        res = Simulation(task1, sink, plant=kind, controller="pid").run()
        assert res.ok, res.message
        runs[kind] = sink
    for i in (1, 2, 3):
        topic = f"/uav{i}/state"
        j = {f: np.array(runs["jsbsim"].series(topic, f)) for f in STATE_FIELDS}
        a = {f: np.array(runs["analytic"].series(topic, f)) for f in STATE_FIELDS}
        assert j["t"][-1] == 18.0 and np.array_equal(j["t"], a["t"])
        assert np.max(np.abs(j["V"] - a["V"])) < 0.008
        assert j["V"][-1] > 55.0  # it did accelerate from 40 m/s towards 60
        for f in ("phi", "theta", "psi"):
            assert np.max(np.abs(j[f] - a[f])) < 4e-4, f
        for f in ("p", "q", "r"):
            assert np.max(np.abs(j[f] - a[f])) < 6e-4, f
        assert np.max(np.abs(j["h"] - a["h"])) < 0.08
        assert np.max(np.abs(j["north"] - a["north"])) < 0.04
        assert np.max(np.abs(j["east"] - a["east"])) < 0.2


def test_task2_closed_loop_flies_to_the_end_on_jsbsim():
    sc = load_scenario(SCENARIOS / "paper_task2_turn_climb.yaml")
    res = Simulation(sc, NullSink(), plant="jsbsim", controller="pid").run()
    assert res.ok, res.message
    assert res.t_end == 24.0 and min(res.min_margin.values()) > 0.0
