"""The baselines of the paper's Fig. 5 (``nonlinear``, ``adaptive-backstepping-ftc``,
``finite-time-ftc``): registered, flying both paper tasks, and structural checks of each law on the
analytic plant (closed-form linear error dynamics, the direction of the adaptive estimates, the
finite-time settling of the sig^a terms)."""

import copy
import dataclasses
import math

import numpy as np
import pytest
import scipy.linalg
import yaml

from conftest import BASE, SCENARIOS
from flightsim import controllers
from flightsim.airframe import load_airframe
from flightsim.atmosphere import isa_density
from flightsim.control import Bounds, ControllerContext
from flightsim.controllers._backstepping import CascadeController
from flightsim.controllers.finite_time_ftc import (
    FiniteTimeFTC,
    FiniteTimeGains,
    attitude_settling_bound,
    settling_bound,
)
from flightsim.log.sink import MemorySink
from flightsim.plants.base import State
from flightsim.reference import PiecewiseReference
from flightsim.scenario import LoadedScenario, LogSpec, load_scenario, parse_scenario
from flightsim.sim import Simulation
from flightsim.trim import trim

BASELINES = ("nonlinear", "adaptive-backstepping-ftc", "finite-time-ftc")
QUIET = {f"/uav{{i}}/{n}": 10**9 for n in ("command", "applied", "actuator", "margins")}


def _run(loaded: LoadedScenario, controller: str, duration_s: float | None = None, quiet=QUIET):
    sc = loaded.model
    upd = {"log": LogSpec(decimation=quiet, start_time_utc=sc.log.start_time_utc)}
    if duration_s is not None:
        upd["duration_s"] = duration_s
    sc = sc.model_copy(update=upd)
    sink = MemorySink()
    res = Simulation(LoadedScenario(sc, loaded.path, loaded.text), sink, plant="analytic", controller=controller).run()
    return res, sink


def _series(sink, topic, field):
    return np.array([r[field] for _, r in sink.records[topic]])


def one_uav(controller: str, gains: dict | None = None, duration_s: float = 2.0, **initial) -> dict:
    """A one-UAV scenario at 40 m/s, constant zero-attitude reference; ``initial`` overrides the IC."""
    d = copy.deepcopy(BASE)
    d["uavs"] = d["uavs"][:1]
    d["uavs"][0]["initial"].update(initial)
    d["graph"] = {"adjacency": [[0]], "leader": [1]}
    d["duration_s"] = duration_s
    d["controller"] = {"name": controller, "gains": {controller: gains or {}}}
    return d


def fly_dict(d: dict):
    sc = parse_scenario(d, "<test>")
    return _run(LoadedScenario(sc, None, yaml.safe_dump(d)), d["controller"]["name"], quiet={})


def test_registered_with_documented_telemetry():
    af = load_airframe("aerosonde")
    rho = isa_density(150.0)
    tp = trim(af, 40.0, rho)
    r = math.radians
    b = Bounds(0.0, 100.0, r(60), r(60), r(180), r(10), r(10), r(5))
    ctx = ControllerContext(1, 0.002, af, b, {2: 1.0}, 1.0, tp, rho)
    s = State(0.0, 0, 0, -150, 150, tp.u, 0.0, tp.w, tp.V, tp.alpha, 0.0, 0.01, tp.theta, 0.0, 0.0, 0.0, 0.0)
    ref = PiecewiseReference([0.0], [(40.0, 0.0, 0.0, 0.0)], (40.0, 0.0, 0.0, 0.0), (1.0, 1.3, 1.3, 1.3))(0.0)
    for name in BASELINES:
        cls = controllers.get(name)
        assert issubclass(cls, CascadeController) and cls.name == name
        c = cls(ctx, cls.GainsModel())
        c.reset(s, ref)
        c.update(0.0, s, ref, {})
        assert set(c.telemetry()) == set(cls.TELEMETRY), name  # stable, documented field names
        assert all(math.isfinite(v) for v in c.telemetry().values())
        with pytest.raises(ValueError):
            cls.GainsModel.model_validate({"k_att": [1.0, 2.0]})


TASKS = {"paper_task1_penetration.yaml": 5.6, "paper_task2_turn_climb.yaml": 5.6}  # s: past the steps at 5 s


@pytest.mark.parametrize("name", BASELINES)
@pytest.mark.parametrize("task", list(TASKS))
def test_flies_the_paper_tasks(task, name):
    """Default gains (the scenario carries none for the baselines), analytic plant, shortened."""
    res, sink = _run(load_scenario(SCENARIOS / task), name, TASKS[task])
    assert res.ok, res.message
    assert min(res.min_margin.values()) > 0.0
    t = _series(sink, "/uav1/state", "t")
    for i in (1, 2, 3):
        assert _series(sink, f"/uav{i}/state", "h").min() > 100.0
        for ch in ("phi", "theta", "psi"):  # follows the prefiltered reference within 2 deg
            x, r = _series(sink, f"/uav{i}/state", ch), _series(sink, f"/uav{i}/reference", ch)
            n = len(r)
            e = np.degrees(x[:n] - r)[t[:n] > 1.0]
            assert np.max(np.abs(e)) < 2.0, (i, ch, float(np.max(np.abs(e))))


@pytest.fixture
def ideal_actuators(monkeypatch):
    """The analytic plant with ideal servos (bandwidth 2/dt: the Tustin lag becomes a half-step
    average; no rate limit), so that a test sees the law and not the actuator dynamics."""
    import flightsim.assembly

    def load(name):
        af = load_airframe(name)
        acts = {k: dataclasses.replace(a, bandwidth_radps=2 / 0.002, rate_limit=1e9) for k, a in af.actuators.items()}
        return dataclasses.replace(af, actuators=acts)

    monkeypatch.setattr(flightsim.assembly, "load_airframe", load)


@pytest.mark.parametrize("axis", ["phi", "theta"])
def test_nonlinear_error_dynamics_match_the_closed_form(axis, ideal_actuators):
    """No fault or disturbance, the analytic plant with ideal actuators, the rate-command shaping
    off, one UAV (lambda_i = lambda1): a 2 deg roll or pitch error and a 2 m/s speed error follow the
    linear dynamics the gains design (w = p or q, R2 = I to first order, e = v + xi):
        v' = -k_att v + lambda e_w,  e_w' = -k_rate e_w - mu lambda v  (mu = coupling = 1 here),
        xi' = -k_att xi + lambda (w_d - w_c0),  w_d' = (w_c0 - w_d) / tau,  w_c0 = -k_att e / lambda,
        e_V = e_V(0) exp(-k_V t).
    Measured: within 0.5 % of the initial errors; 15 % more gain or dropping the backstepping
    coupling lambda e_w / -mu lambda v each move the solution by more than 1 %."""
    k1, k2, kV, tau, lam, mu = 2.0, 12.0, 1.0, 0.04, 1.0, 1.0
    g = {"k_att": [k1, k1, 1.5], "k_rate": [k2, k2, 8.0], "k_V": kV, "filter_tau_s": tau, "coupling": mu,
         "rate_command_fraction": None}  # fmt: skip
    att = {"phi": 0.0, "theta": 0.0, "psi": 0.0, axis: 2.0}
    res, sink = fly_dict(one_uav("nonlinear", g, 2.0, speed_mps=38.0, attitude_deg=att))
    assert res.ok, res.message
    tt = _series(sink, "/uav1/controller", "t")
    e = _series(sink, "/uav1/controller", f"e_{axis}")
    eV = _series(sink, "/uav1/controller", "e_v")
    e0, eV0 = math.radians(2.0), -2.0
    assert np.allclose(np.diff(tt), tt[1] - tt[0])

    def propagate(A, x0):  # x(t_k) = expm(A dt)^k x0 on the log's uniform time grid
        M, out, x = scipy.linalg.expm(A * (tt[1] - tt[0])), [], x0
        for _ in tt:
            out.append(x)
            x = M @ x
        return np.array(out)

    def linear(k_att, c=1.0):  # x = [v, e_w, xi, w_d]; e = v + xi
        A = np.array([[-k_att, c * lam, 0.0, 0.0], [-c * mu * lam, -k2, 0.0, 0.0],
                      [k_att, 0.0, 0.0, lam],
                      [-k_att / (lam * tau), 0.0, -k_att / (lam * tau), -1 / tau]])  # fmt: skip
        # xi' = -k xi + lam (w_d - w_c0) with w_c0 = -k (v + xi) / lam: = k v + lam w_d (the xi terms cancel)
        wd0 = -k_att * e0 / lam
        x = propagate(A, np.array([e0, -wd0, 0.0, wd0]))
        return x[:, 0] + x[:, 2]

    assert np.max(np.abs(e - linear(k1))) < 0.01 * e0, np.max(np.abs(e - linear(k1))) / e0
    assert np.max(np.abs(e - linear(1.15 * k1))) > 0.03 * e0  # the check tells the gains apart
    assert np.max(np.abs(e - linear(k1, c=0.0))) > 0.01 * e0  # and sees the backstepping coupling
    assert np.max(np.abs(eV - eV0 * np.exp(-kV * tt))) < 0.01 * abs(eV0)
    assert np.max(np.abs(eV - eV0 * np.exp(-1.15 * kV * tt))) > 0.03 * abs(eV0)


def _elevator_run(rho: float):
    d = one_uav("adaptive-backstepping-ftc", {}, 4.0)
    if rho != 1.0:
        d["faults"] = [{"uav": 1, "channel": ch, "kind": "loss_of_effectiveness", "rho": rho, "start_s": 0.5,
                        "end_s": 4.0} for ch in ("elevator", "thrust")]  # fmt: skip
    res, sink = fly_dict(d)
    assert res.ok, res.message
    return {k: _series(sink, "/uav1/controller", k) for k in ("theta_elevator", "theta_thrust", "theta_aileron")}


def test_adaptive_effectiveness_estimates_move_as_the_fault_requires():
    """A constant loss of effectiveness rho < 1 on the elevator and the thrust needs more command:
    the estimates of 1/rho grow above 1 (healthy: they stay at 1 to within the model's noise)."""
    healthy, faulty = _elevator_run(1.0), _elevator_run(0.7)
    for ch in ("theta_elevator", "theta_thrust"):
        assert abs(healthy[ch][-1] - 1.0) < 0.01, ch
        assert faulty[ch][-1] > 1.0 + 0.03, (ch, faulty[ch][-1])
        assert faulty[ch][-1] <= 1 / 0.7 + 0.05  # does not overshoot the true 1/rho
    assert abs(faulty["theta_aileron"][-1] - 1.0) < 0.01  # the healthy channel is left alone


def test_finite_time_scalar_settling_matches_the_bound():
    """x' = -(k x + c sig(x)^a) through the controller's own feedback term reaches 0 at
    T = ln(1 + k |x0|^(1-a) / c) / (k (1-a)); the linear part alone would still be at e^-kT x0."""
    g = FiniteTimeGains()
    af = load_airframe("aerosonde")
    rho = isa_density(150.0)
    b = Bounds(0.0, 100.0, 1.0, 1.0, 3.0, 0.2, 0.2, 0.1)
    c = FiniteTimeFTC(ControllerContext(1, 0.002, af, b, {}, 1.0, trim(af, 40.0, rho), rho), g)
    k, cc, a, x0 = g.k_att[1], g.c_att[1], g.a, 0.05
    T = math.log(1 + k * x0 ** (1 - a) / cc) / (k * (1 - a))
    assert T == pytest.approx(settling_bound(2 * k, 2 ** ((1 + a) / 2) * cc, (1 + a) / 2, x0 * x0 / 2))
    x, t, dt, at_09 = x0, 0.0, 1e-4, None
    while t < 1.02 * T:
        x -= dt * c.fb_att([0.0, x, 0.0])[1]
        t += dt
        if at_09 is None and t >= 0.9 * T:
            at_09 = x
    assert abs(x) < 1e-6 * x0  # settled (up to the Euler step's chatter)
    assert abs(at_09) > 1e-5 * x0  # not much earlier than the bound: it is tight
    assert x0 * math.exp(-k * T) > 0.03 * x0  # without sig^a it would not be there


def test_finite_time_closed_loop_settles_within_the_bound():
    """One UAV with a 2 deg pitch error: the error enters a 0.001 deg band before the bound of the
    attitude cascade (plus 0.3 s for the command filter and actuator lags it leaves out) and stays;
    the linear law (``nonlinear``, same k) decays exponentially and is still outside the band then."""
    gains = {"rate_command_fraction": None}
    att = {"phi": 0.0, "theta": 2.0, "psi": 0.0}
    res, sink = fly_dict(one_uav("finite-time-ftc", gains, 3.0, attitude_deg=att))
    assert res.ok, res.message
    tt = _series(sink, "/uav1/controller", "t")
    e = _series(sink, "/uav1/controller", "e_theta")
    ew = _series(sink, "/uav1/controller", "e_w_q")
    sig_term = _series(sink, "/uav1/controller", "sig_e_theta")
    g = FiniteTimeGains(**gains)
    assert sig_term[0] == pytest.approx(g.c_att[1] * abs(e[0]) ** g.a * np.sign(e[0]))
    T = attitude_settling_bound(g, 0.5 * (e[0] ** 2 + ew[0] ** 2))
    late = tt >= T + 0.3
    assert late.sum() > 50
    assert np.max(np.abs(np.degrees(e[late]))) < 1e-3, float(np.max(np.abs(np.degrees(e[late]))))
    res, sink = fly_dict(one_uav("nonlinear", gains, float(tt[late][0]) + 0.01, attitude_deg=att))
    e_lin = _series(sink, "/uav1/controller", "e_theta")
    assert abs(np.degrees(e_lin[-1])) > 1e-3
