"""End-to-end runs: the log contract, determinism, end reasons, and the CLI."""

import hashlib
import json
import math
import os
import signal
import subprocess

import jsonschema
import numpy as np
import pytest

from conftest import PYTHON, SCENARIOS, AtCall, raising, sigint_as_in_a_terminal, wrapping, write_scenario
from flightsim.cli import main
from flightsim.errors import ConstraintViolation
from flightsim.log.mcap_sink import McapSink, epoch_ns
from flightsim.log.reader import read_log
from flightsim.log.sink import MemorySink
from flightsim.scenario import load_scenario
from flightsim.sim import EndReason, Simulation

CONTRACT = {
    "state": [
        "t",
        "north",
        "east",
        "down",
        "h",
        "u",
        "v",
        "w",
        "V",
        "alpha",
        "beta",
        "phi",
        "theta",
        "psi",
        "p",
        "q",
        "r",
    ],
    "reference": ["V", "phi", "theta", "psi", "V_dot", "phi_dot", "theta_dot", "psi_dot"],
    "command": ["thrust", "aileron", "elevator", "rudder"],
    "applied": ["thrust", "aileron", "elevator", "rudder"],
    "actuator": ["thrust", "aileron", "elevator", "rudder"],
}


@pytest.fixture(scope="module")
def task1_log(tmp_path_factory):
    """The paper's Task 1 on the analytic plant with the pid baseline, through the CLI."""
    out = tmp_path_factory.mktemp("logs") / "task1.mcap"
    rc = main(
        [
            "run",
            str(SCENARIOS / "paper_task1_penetration.yaml"),
            "--plant",
            "analytic",
            "--controller",
            "pid",
            "-o",
            str(out),
            "-q",
        ]
    )
    assert rc == 0
    return read_log(out)


def test_task1_log_follows_the_contract(task1_log):
    L = task1_log
    assert L.uav_ids() == [1, 2, 3]
    n = 9001  # 18 s at 2 ms, both ends
    for i in (1, 2, 3):
        for name, fields in CONTRACT.items():
            topic = f"/uav{i}/{name}"
            assert topic in L.topics, topic
            for f in fields:
                assert f in L[topic], (topic, f)
                assert np.all(np.isfinite(L[topic][f]))
            # every payload validates against its channel's JSON schema (sampled)
            schema = L.schemas[topic]
            for k in (0, len(L[topic]["t"]) // 2):
                jsonschema.validate({f: float(L[topic][f][k]) for f in L[topic]}, schema)
        assert len(L[f"/uav{i}/state"]["t"]) == n
        assert len(L[f"/uav{i}/command"]["t"]) == n - 1
    run = L.metadata["run"]
    text = L.attachments["scenario.yaml"]
    assert run["scenario_sha256"] == hashlib.sha256(text).hexdigest()
    assert run["plant"] == "analytic" and run["controller"] == "pid" and run["seed"] == "1"
    assert {"flightsim_version", "jsbsim_version", "numpy_version", "python_version"} <= set(run)
    assert L.metadata["result"]["reason"] == "finished"
    # log time = epoch + sim time, non-decreasing
    t0 = epoch_ns("2000-01-01T12:00:00Z")
    s = L["/uav1/state"]
    np.testing.assert_array_equal(L.log_time_ns["/uav1/state"], t0 + np.round(s["t"] * 1e9).astype(np.int64))


def test_task1_disturbance_only_on_uav3_and_tracking_is_sane(task1_log):
    L = task1_log
    v1, v2, v3 = (L[f"/uav{i}/state"] for i in (1, 2, 3))
    t = v1["t"]
    # UAV 2 and 3 fly wings level (no lateral motion) until the lateral d_v of UAV 3 starts at 6 s
    before = t <= 6.0
    assert np.max(np.abs(v3["beta"][before])) < 1e-9 and np.max(np.abs(v3["p"][before])) < 1e-9
    during = (t > 6.5) & (t < 15)
    assert np.max(np.abs(v2["beta"][during] - v3["beta"][during])) > 1e-4
    # the pid flies the task: speed reaches 60 m/s, theta follows the -10 deg step
    assert abs(v1["V"][-1] - 60.0) < 2.0
    k = np.searchsorted(t, 11.0)
    assert abs(math.degrees(v1["theta"][k]) + 10.0) < 2.0


def _run_to_bytes(path, tmp_path, name):
    loaded = load_scenario(path)
    out = tmp_path / name
    Simulation(loaded, McapSink(out, 0), plant="analytic").run()
    return out.read_bytes()


def test_same_scenario_and_seed_give_an_identical_log(tmp_path, base_scenario):
    base_scenario["faults"] = [
        {"uav": 2, "channel": "elevator", "kind": "loss_of_effectiveness", "rho": 0.9, "start_s": 0.2, "end_s": 0.6},
        {"uav": 1, "channel": "rudder", "kind": "lock_in_place", "start_s": 0.3, "end_s": 0.5, "at": "surface"},
    ]
    base_scenario["disturbances"] = [{"uav": 1, "dv_mps2": ["0.5*sin(3*t)", 0, 0]}]
    base_scenario["network"] = {"links": [{"between": [1, 2], "delay_ticks": 3, "loss_probability": 0.3}]}
    p = write_scenario(tmp_path, base_scenario)
    a = _run_to_bytes(p, tmp_path, "a.mcap")
    b = _run_to_bytes(p, tmp_path, "b.mcap")
    assert a == b and len(a) > 10_000


def test_fault_shows_only_on_its_uav_and_channel(tmp_path, base_scenario):
    base_scenario["faults"] = [
        {"uav": 2, "channel": "elevator", "kind": "loss_of_effectiveness", "rho": 0.9, "start_s": 0.2, "end_s": 0.6}
    ]
    sink = MemorySink()
    Simulation(load_scenario(write_scenario(tmp_path, base_scenario)), sink).run()
    for i in (1, 2):
        cmd, ap = sink.records[f"/uav{i}/command"], sink.records[f"/uav{i}/applied"]
        for (t, c), (_, a) in zip(cmd, ap):
            for ch in ("thrust", "aileron", "rudder"):
                assert a[ch] == c[ch]
            inside = i == 2 and 0.2 < t <= 0.6
            assert a["elevator"] == (0.9 * c["elevator"] if inside else c["elevator"])


def test_ground_hit_ends_the_run_and_the_log_still_opens(tmp_path, base_scenario):
    base_scenario["duration_s"] = 20.0
    base_scenario["uavs"][0]["initial"]["position_m"]["height"] = 5.0
    base_scenario["constraints"] = {"on_breach": "log"}
    base_scenario["reference"]["segments"] = [{"start_s": 0.0, "speed_mps": 40.0, "attitude_deg": {"theta": -30}}]
    out = tmp_path / "g.mcap"
    res = Simulation(load_scenario(write_scenario(tmp_path, base_scenario)), McapSink(out, 0)).run()
    assert res.reason is EndReason.GROUND_HIT and res.t_end < 20.0
    L = read_log(out)
    assert L.metadata["result"]["reason"] == "ground_hit"
    assert L["/uav1/state"]["h"][-1] <= 0.0


def test_constraint_breach_stops_when_asked(tmp_path, base_scenario):
    # a yaw-acceleration disturbance of 2 rad/s^2 on UAV 1 pushes r past 5 deg/s within 0.1 s
    base_scenario["disturbances"] = [{"uav": 1, "start_s": 0.1, "end_s": 0.5, "dw_radps2": [0, 0, 2.0]}]
    base_scenario["constraints"] = {"on_breach": "stop"}
    res = Simulation(load_scenario(write_scenario(tmp_path, base_scenario)), MemorySink()).run()
    assert res.reason is EndReason.CONSTRAINT_BREACHED and "uav1: constraint on r" in res.message
    assert 0.1 < res.t_end < 0.5
    base_scenario["constraints"]["on_breach"] = "log"
    res = Simulation(load_scenario(write_scenario(tmp_path, base_scenario)), MemorySink()).run()
    assert res.reason is EndReason.FINISHED and res.min_margin[1] <= 0.0


def _Boom(inner, exc):
    """A controller wrapper raising KeyboardInterrupt (Ctrl-C) or an error at tick 100."""
    return AtCall(inner, "update", 100, before=raising(exc))


@pytest.mark.parametrize("exc", [KeyboardInterrupt(), RuntimeError("boom")])
def test_interrupted_or_failed_run_leaves_a_readable_log(tmp_path, base_scenario, exc):
    out = tmp_path / "i.mcap"
    boom = wrapping("controller", 1, lambda c: _Boom(c, exc))
    sim = Simulation(load_scenario(write_scenario(tmp_path, base_scenario)), McapSink(out, 0), instrument=boom)
    if isinstance(exc, KeyboardInterrupt):
        res = sim.run()
        assert res.reason is EndReason.INTERRUPTED
    else:
        with pytest.raises(RuntimeError):
            sim.run()
    L = read_log(out)
    assert L.metadata["result"]["reason"] == ("interrupted" if isinstance(exc, KeyboardInterrupt) else "error")
    assert 95 <= len(L["/uav1/state"]["t"]) <= 101


def _SigintAt(inner):
    """A controller wrapper that sends this process a real SIGINT during its update at tick 100."""
    return AtCall(inner, "update", 100, before=lambda: os.kill(os.getpid(), signal.SIGINT))


def test_sigint_stops_the_run_at_a_tick_boundary_and_restores_the_handler(tmp_path, base_scenario, ctrl_c):
    """Ctrl-C mid-tick does not cut a record: the tick completes, the run stops before the next one
    (every per-UAV topic then has the same number of records) and the caller's handler is back."""
    out = tmp_path / "s.mcap"
    sigint = wrapping("controller", 1, _SigintAt)
    sim = Simulation(load_scenario(write_scenario(tmp_path, base_scenario)), McapSink(out, 0), instrument=sigint)
    before = signal.getsignal(signal.SIGINT)
    res = sim.run()
    assert res.reason is EndReason.INTERRUPTED and res.ticks == 100  # stopped at the start of tick 100
    assert signal.getsignal(signal.SIGINT) is before
    L = read_log(out)
    assert L.metadata["result"]["reason"] == "interrupted"
    assert len(L.uav_ids()) == len(base_scenario["uavs"])
    for i in L.uav_ids():
        assert len(L[f"/uav{i}/command"]["t"]) == len(L[f"/uav{i}/applied"]["t"]) == 100
        assert len(L[f"/uav{i}/state"]["t"]) == 100


def test_nan_from_a_controller_ends_with_non_finite(tmp_path, base_scenario):
    class NaNCtrl:
        def __init__(self, inner):
            self.inner = inner

        def __getattr__(self, n):
            return getattr(self.inner, n)

        def update(self, t, s, r, nb):
            c = self.inner.update(t, s, r, nb)
            c.aileron = math.nan if t > 0.1 else c.aileron
            return c

    loaded = load_scenario(write_scenario(tmp_path, base_scenario))
    sim = Simulation(loaded, MemorySink(), instrument=wrapping("controller", 2, NaNCtrl))
    res = sim.run()
    assert res.reason is EndReason.NON_FINITE and res.message.startswith("uav2")


def test_cli_validate_and_errors(tmp_path, base_scenario, capsys):
    assert main(["validate", str(SCENARIOS / "paper_task1_penetration.yaml")]) == 0
    base_scenario["dt_s"] = -1
    p = write_scenario(tmp_path, base_scenario)
    assert main(["validate", str(p)]) == 1
    err = capsys.readouterr().err
    assert str(p) in err and "dt_s" in err
    assert main(["run", str(p)]) == 1
    assert main(["run", str(SCENARIOS / "paper_task1_penetration.yaml"), "--controller", "nope"]) == 1
    assert "unknown controller 'nope'" in capsys.readouterr().err


def test_console_script_runs_in_a_subprocess(tmp_path, base_scenario):
    """The installed entry point works from another working directory (no cwd-relative paths)."""
    p = write_scenario(tmp_path, base_scenario)
    env = dict(os.environ)
    r = subprocess.run(
        [*PYTHON, "-m", "flightsim", "run", str(p), "-o", "out.mcap", "-q"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr
    assert "finished" in r.stdout
    assert sorted(x.name for x in tmp_path.iterdir()) == ["out.mcap", "s.yaml"]
    assert read_log(tmp_path / "out.mcap").metadata["result"]["reason"] == "finished"
    json.dumps(read_log(tmp_path / "out.mcap").metadata)


def test_saturated_actuators_are_logged_as_such(tmp_path, base_scenario):
    """A command beyond the 30 deg limit (a stuck-at-45-deg fault) is clipped by the actuator, and
    the clip is flagged on /uav{i}/actuator, never hidden."""
    base_scenario["faults"] = [{"uav": 1, "channel": "elevator", "kind": "stuck", "value_deg": 45.0,
                                "start_s": 0.1, "end_s": 0.3}]  # fmt: skip
    base_scenario["constraints"] = {"on_breach": "log"}
    sink = MemorySink()
    Simulation(load_scenario(write_scenario(tmp_path, base_scenario)), sink).run()
    act = sink.records["/uav1/actuator"]
    sat = [t for t, r in act if r["elevator_saturated"] == 1.0]
    assert sat[0] == pytest.approx(0.102) and sat[-1] == pytest.approx(0.3)  # the fault window (0.1, 0.3]
    assert len(sat) == 100
    top = max(r["elevator"] for _, r in act)
    assert math.radians(29.9) < top <= math.radians(30.0)  # the limit, approached through lag and rate limit
    assert all(r["elevator_saturated"] == 0.0 for _, r in sink.records["/uav2/actuator"])


def test_time_varying_bounds_reach_the_loop_and_the_controller(tmp_path, base_scenario):
    """The loop's margins use the bound at t, and the paper's controller gets F(t) and F'(t)."""
    base_scenario["constraints"] = {"rates_degps": {"p": "10 + 5*sin(2*t)"}, "on_breach": "log"}
    base_scenario["controller"] = {"name": "fixed-time-ftc"}
    base_scenario["duration_s"] = 0.5
    sink = MemorySink()
    Simulation(load_scenario(write_scenario(tmp_path, base_scenario)), sink).run()
    for t, r in sink.records["/uav2/margins"][::50]:
        p = [s for tt, s in sink.records["/uav2/state"] if tt == t][0]["p"]
        assert r["p"] == pytest.approx(math.radians(10 + 5 * math.sin(2 * t)) - abs(p), abs=1e-12)
    # mu_w of (29) with F = F(t): -w [F' F + F F'] / ((F + w)^2 (F - w)^2) (both bounds equal)
    for t, r in sink.records["/uav2/controller"][10::60]:
        p = [s for tt, s in sink.records["/uav2/state"] if tt == t][0]["p"]
        F, Fd = math.radians(10 + 5 * math.sin(2 * t)), math.radians(10 * math.cos(2 * t))
        assert r["mu_w_p"] == pytest.approx(-p * 2 * F * Fd / ((F + p) ** 2 * (F - p) ** 2), rel=1e-9, abs=1e-15)


def test_sigint_to_the_cli_leaves_a_log_that_opens(tmp_path, base_scenario):
    """Ctrl-C (a real SIGINT to the process) ends the run with 'interrupted' and exit code 130;
    the log written so far opens, has its result record and its Foxglove topics, and the report's
    metrics read it."""
    import time

    from flightsim.analysis import metrics as M

    base_scenario["duration_s"] = 600.0  # far longer than the test waits
    p = write_scenario(tmp_path, base_scenario)
    out = tmp_path / "cut.mcap"
    proc = subprocess.Popen([*PYTHON, "-m", "flightsim", "run", str(p), "-o", str(out), "-q"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=sigint_as_in_a_terminal)  # fmt: skip

    def written() -> int:  # the log grows in its hidden temp file beside the path until it is renamed
        return sum(f.stat().st_size for f in tmp_path.glob(f".{out.name}.*.tmp"))

    deadline = time.monotonic() + 60
    while written() < 200_000 and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not out.exists() and written() >= 200_000, "the run did not write its log where expected"
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    L = read_log(out)
    assert L.metadata["result"]["reason"] == "interrupted"
    assert 0 < len(L["/uav1/state"]["t"]) < 600 / 0.002
    assert L.result["reason"] == "interrupted"
    n = L.uav(1).state.n
    assert 0 < n < 600 / 0.002 and abs(L.uav(1).tf.n - (n - 1) / 5) <= 2  # the Foxglove topics went with it
    m = M.metrics_of(L)
    assert m["result"]["reason"] == "interrupted" and m["uavs"]["1"]["channels"]["V"]["rmse"] is not None


@pytest.mark.parametrize("exc", [ConstraintViolation("phi beyond its bound"), RuntimeError("boom")])
def test_a_law_failing_mid_tick_leaves_the_uavs_before_it_logged(tmp_path, base_scenario, exc):
    """The loop runs every UAV's law first, then each UAV's broadcast, faults and records in order:
    when UAV 2's law raises at tick 99, the log holds UAV 1's records of that tick and UAV 2's network
    record (written before its law ran, in the UAV-by-UAV order), and none of UAV 2's commands."""
    base_scenario["log"] = {"decimation": {"/uav{i}/network": 1}}
    sink = MemorySink()
    fail = wrapping("controller", 2, lambda c: AtCall(c, "update", 100, before=raising(exc)))
    sim = Simulation(load_scenario(write_scenario(tmp_path, base_scenario)), sink, plant="analytic", instrument=fail)
    if isinstance(exc, ConstraintViolation):
        res = sim.run()
        assert res.reason is EndReason.CONSTRAINT_BREACHED and res.ticks == 99
        assert res.message.startswith("uav2: phi beyond its bound at t = 0.198 s")
    else:
        with pytest.raises(RuntimeError, match="boom"):
            sim.run()
        assert sink.meta["result"]["reason"] == "error"
    t_fail = 99 * sim.dt
    last = {topic: recs[-1][0] for topic, recs in sink.records.items()}
    for name in ("reference", "command", "applied", "controller"):
        assert last[f"/uav1/{name}"] == t_fail  # UAV 1 went through the whole tick
        assert last[f"/uav2/{name}"] == 98 * sim.dt  # UAV 2 did not get past its law
    assert last["/uav1/network"] == last["/uav2/network"] == t_fail
    assert last["/uav1/state"] == last["/uav2/state"] == t_fail


@pytest.mark.parametrize("verb", ["run", "compare-plants"])
def test_an_unknown_aircraft_option_is_one_line_naming_the_option(verb, capsys):
    from flightsim.cli import main

    assert main([verb, str(SCENARIOS / "paper_task2_turn_climb.yaml"), "--aircraft", "nosuch"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: --aircraft: unknown aircraft 'nosuch'") and "aerosonde" in err[0]
