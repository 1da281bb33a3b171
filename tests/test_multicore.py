"""One run over several processes (flightsim.multicore) writes the log one process writes.

The runs here fly a short five-UAV scenario with every kind of fault (command and surface placed,
ramps, lock-in-place), a disturbance, Dryden turbulence and a lossy, delayed network with a link down
window, on JSBSim, in one process and in 2 and 3 processes (shares of 2 + 3 and 1 + 2 + 2 UAVs, this
process stepping the first: the boundaries cut the graph's links, so messages cross every tick), and
compare the MCAP files byte for byte and their decoded messages record for record, and the outcome.
The stops are held the same way: a constraint breach in a worker's share (the UAVs after it
not written), a law that raises in a worker (a user's controller, loaded in the worker through its
entry point), a worker killed mid-run and Ctrl-C: each leaves a log that opens, with the end reason.
No timed assertion (the speed is measured by flightsim.studies.scale, docs/performance.md).
"""

from __future__ import annotations

import copy
import json
import os
import signal
import sys
from pathlib import Path

import pytest
import yaml
from mcap.reader import make_reader

from conftest import BASE, SCENARIOS, write_scenario
from flightsim.log.foxglove import open_log
from flightsim.log.reader import read_log
from flightsim.multicore import MulticoreSimulation, WorkerError, shares
from flightsim.scenario import load_scenario
from flightsim.sim import EndReason, Simulation

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


def _five_uavs() -> dict:
    """faults_showcase (Task 2, every fault kind, turbulence, wind) with five UAVs, its faults and link
    faults moved into the first 0.6 s, flown 0.6 s."""
    data = yaml.safe_load((SCENARIOS / "faults_showcase.yaml").read_text())
    data["duration_s"] = 0.6
    u = data["uavs"]
    for n, east in ((4, 40.0), (5, -40.0)):
        extra = copy.deepcopy(u[1])
        extra["name"] = f"uav{n}"
        extra["initial"]["position_m"]["east"] = east
        u.append(extra)
    data["graph"] = {
        "adjacency": [[0, 1, 0, 0, 1], [1, 0, 1, 0, 0], [0, 1, 0, 1, 1], [0, 0, 1, 0, 1], [1, 0, 1, 1, 0]],
        "leader": [1, 0, 0, 0, 0],
    }
    data["faults"] = [
        {"uav": 1, "channel": "aileron", "kind": "loss_of_effectiveness", "rho": 0.5, "ramp_s": 0.2,
         "start_s": 0.05, "end_s": 0.5},
        {"uav": 2, "channel": "thrust", "kind": "stuck", "value_N": 15.0, "start_s": 0.1, "end_s": 0.3,
         "at": "surface"},
        {"uav": 3, "channel": "thrust", "kind": "lock_in_place", "start_s": 0.15, "end_s": 0.4, "at": "surface"},
        {"uav": 4, "channel": "thrust", "kind": "bias", "bias_N": -10.0, "start_s": 0.2, "end_s": 0.5},
        {"uav": 5, "channel": "thrust", "kind": "hard_over", "sign": 1, "start_s": 0.25, "end_s": 0.35},
        {"uav": 4, "channel": "elevator", "kind": "loss_of_effectiveness", "rho": 0.9, "start_s": 0.3},
        {"uav": 5, "channel": "elevator", "kind": "float", "start_s": 0.4, "at": "surface"},
    ]  # fmt: skip
    data["disturbances"][0]["start_s"], data["disturbances"][0]["end_s"] = 0.1, 0.5
    data["network"] = {
        "links": [
            {"between": [1, 2], "delay_ticks": 25},
            {"between": [2, 3], "loss_probability": 0.2, "down": [{"start_s": 0.3, "end_s": 0.4}]},
            {"between": [3, 4], "loss_probability": 0.4, "delay_ticks": 3},
            {"between": [5, 1], "delay_ticks": 2, "one_way": True},
        ]
    }
    return data


def _messages(path: Path) -> list[tuple[str, int, dict]]:
    """Every message of an MCAP log: (topic, log time ns, decoded JSON)."""
    with open(path, "rb") as f:
        return [(c.topic, m.log_time, json.loads(m.data)) for _, c, m in make_reader(f).iter_messages()]


def _fly(path: Path, processes: int, plant: str | None = None, progress=None, **build):
    """Fly the scenario file ``path`` into ``path.with_suffix(f'.{processes}.mcap')``: (result, log path)."""
    loaded = load_scenario(path)
    out = path.with_suffix(f".{processes}.mcap")
    if plant is not None:
        build["plant"] = plant
    sim = Simulation(loaded, **build) if processes == 1 else MulticoreSimulation(loaded, processes=processes, **build)
    sink = open_log(out, loaded.model)
    try:
        res = sim.run(progress=progress, sink=sink)
    except BaseException as e:
        return e, out
    return res, out


def test_shares_are_contiguous_and_even():
    assert shares([1, 2, 3, 4, 5], 2) == [[1, 2], [3, 4, 5]]
    assert shares([1, 2, 3, 4, 5], 3) == [[1, 2], [3, 4], [5]]
    assert shares([1, 2], 4) == [[1], [2]]  # never an empty share
    # the first share (this process's, which also writes the log) smaller
    assert shares(list(range(1, 11)), 2, 0.75) == [[1, 2, 3, 4], [5, 6, 7, 8, 9, 10]]
    assert shares([1, 2, 3], 3, 0.1) == [[1], [2], [3]]


def test_two_and_three_processes_write_the_one_process_log_byte_for_byte(tmp_path):
    path = write_scenario(tmp_path, _five_uavs())
    res1, log1 = _fly(path, 1)
    assert res1.reason is EndReason.FINISHED
    one = log1.read_bytes()
    msgs1 = _messages(log1)
    # the faults and the link faults did something in the window flown
    topics = {t for t, _, _ in msgs1}
    assert {f"/uav{i}/network" for i in range(1, 6)} - {"/uav4/network"} <= topics
    lost = [r["lost_from_3"] for t, _, r in msgs1 if t == "/uav4/network"]
    assert lost[-1] > 0  # messages lost on the link 3 -> 4
    for processes in (2, 3):
        res, log = _fly(path, processes)
        assert (res.reason, res.t_end, res.ticks, res.message) == (res1.reason, res1.t_end, res1.ticks, res1.message)
        assert res.min_margin == res1.min_margin
        assert _messages(log) == msgs1  # record for record, decoded
        assert log.read_bytes() == one  # and the same bytes


def _five_analytic() -> dict:
    """Five analytic UAVs on a line graph under the PID baseline, 1 s."""
    data = copy.deepcopy(BASE)
    data["uavs"] = [copy.deepcopy(BASE["uavs"][k % 2]) for k in range(5)]
    for k, u in enumerate(data["uavs"]):
        u["initial"]["position_m"]["east"] = 20.0 * k
    data["graph"] = {"adjacency": [[1.0 if abs(i - j) == 1 else 0.0 for j in range(5)] for i in range(5)],
                     "leader": [1, 0, 0, 0, 0]}  # fmt: skip
    return data


def _breach_scenario() -> dict:
    """:func:`_five_analytic` under on_breach: stop, 0.15 s, the roll angle's bound closing in
    (20 - 100 t deg) on UAV 4, which starts banked at 15 deg: the run stops in UAV 4's state check
    at tick 27 (in the worker's share with 2 processes)."""
    data = _five_analytic()
    data["duration_s"] = 0.15
    data["uavs"][3]["initial"]["attitude_deg"] = {"phi": 15.0, "theta": 0.0, "psi": 0.0}
    data["constraints"] = {"attitude_deg": {"phi": "20 - 100*t", "theta": 30.0, "psi": 180.0}, "on_breach": "stop"}
    return data


def test_a_breach_in_a_workers_share_stops_where_one_process_stops(tmp_path):
    path = write_scenario(tmp_path, _breach_scenario())
    res1, log1 = _fly(path, 1)
    res2, log2 = _fly(path, 2)
    assert res1.reason is EndReason.CONSTRAINT_BREACHED and "uav4" in res1.message and res1.ticks > 0
    assert (res2.reason, res2.message, res2.ticks, res2.min_margin) == (
        res1.reason,
        res1.message,
        res1.ticks,
        res1.min_margin,
    )
    msgs = _messages(log2)
    assert msgs == _messages(log1)
    last = {topic: ns for topic, ns, _ in msgs}
    assert last["/uav5/state"] < last["/uav4/state"]  # the UAV after the stop: not written at its tick
    assert log2.read_bytes() == log1.read_bytes()


RAISING_LAW = '''
from flightsim.controllers.pid import PIDController


class RaisingPID(PIDController):
    """The PID baseline, raising in UAV 4's update from t = 0.1 s."""

    def update(self, t, state, reference, neighbours):
        if self.ctx.index == 4 and t >= 0.1:
            raise RuntimeError("law of uav4 failed on purpose")
        return super().update(t, state, reference, neighbours)


class OddMessage:
    """A message of the user's own: Message's fields, not a flightsim.control.Message."""

    def __init__(self, m):
        self.sender, self.t, self.err, self.err_rate = m.sender, m.t, m.err, m.err_rate


class OddMessagePID(PIDController):
    """The PID baseline (which reads no neighbour), broadcasting an OddMessage."""

    def broadcast(self, t, state, reference):
        return OddMessage(super().broadcast(t, state, reference))
'''


@pytest.fixture
def raising_law(tmp_path, monkeypatch):
    """A user's distribution declaring ``raising-pid`` (entry point group flightsim.controllers) on
    sys.path, which the spawned workers inherit."""
    site = tmp_path / "site"
    (site / "userlaws").mkdir(parents=True)
    (site / "userlaws" / "__init__.py").write_text(RAISING_LAW)
    info = site / "userlaws-0.1.dist-info"
    info.mkdir()
    info.joinpath("METADATA").write_text("Metadata-Version: 2.1\nName: userlaws\nVersion: 0.1\n")
    info.joinpath("entry_points.txt").write_text(
        "[flightsim.controllers]\nraising-pid = userlaws:RaisingPID\nodd-message-pid = userlaws:OddMessagePID\n"
    )
    from flightsim import controllers

    controllers.available()  # the shipped laws registered, then the registry copied (restored after)
    monkeypatch.setattr(controllers.CONTROLLERS, "_entries", dict(controllers.CONTROLLERS._entries))
    monkeypatch.setattr(controllers.CONTROLLERS, "_loaded", False)
    monkeypatch.syspath_prepend(str(site))
    yield "raising-pid"
    sys.modules.pop("userlaws", None)


def test_a_law_raising_in_a_worker_is_raised_and_logged_as_with_one_process(tmp_path, raising_law):
    data = _five_analytic()
    data["controller"] = {"name": raising_law}
    path = write_scenario(tmp_path, data)
    e1, log1 = _fly(path, 1)
    e2, log2 = _fly(path, 2)
    assert isinstance(e1, RuntimeError) and isinstance(e2, RuntimeError)
    assert str(e2) == str(e1) == "law of uav4 failed on purpose"
    assert any("worker process 1" in n for n in getattr(e2, "__notes__", []))  # where it came from
    log = read_log(log2)  # the log opens
    assert log.metadata["result"]["reason"] == "error"
    assert log.metadata["result"]["message"] == read_log(log1).metadata["result"]["message"]
    assert log2.read_bytes() == log1.read_bytes()


def test_a_broadcast_that_is_not_a_message_is_refused_over_processes_not_dropped(tmp_path, raising_law):
    data = _five_analytic()
    data["duration_s"] = 0.1
    data["controller"] = {"name": "odd-message-pid"}
    path = write_scenario(tmp_path, data)
    res1, _ = _fly(path, 1)
    assert res1.reason is EndReason.FINISHED  # one process carries any object
    e2, log2 = _fly(path, 2)
    assert isinstance(e2, TypeError) and "carries flightsim.control.Message broadcasts" in str(e2)
    assert read_log(log2).metadata["result"]["reason"] == "error"  # the log opens


def test_a_killed_worker_ends_the_run_with_an_error_and_a_log_that_opens(tmp_path):
    data = _five_analytic()
    path = write_scenario(tmp_path, data)
    loaded = load_scenario(path)
    sim = MulticoreSimulation(loaded, processes=2)
    victim = sim._procs[0].pid

    def kill(k: int) -> None:
        if k == 250:
            os.kill(victim, signal.SIGKILL)

    out = tmp_path / "killed.mcap"
    with pytest.raises(WorkerError, match=r"worker process 1 \(UAVs 3-5\) exited with code -9"):
        sim.run(progress=kill, sink=open_log(out, loaded.model))
    log = read_log(out)
    assert log.metadata["result"]["reason"] == "error"
    assert "WorkerError" in log.metadata["result"]["message"]
    assert len(log.topics["/uav5/state"].t) >= 250  # what came before the kill is kept
    assert all(not p.is_alive() for p in sim._procs)  # the other worker is stopped too


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT to this process")
def test_ctrl_c_ends_both_runs_at_the_same_tick_with_the_same_log(tmp_path):
    data = _five_analytic()
    path = write_scenario(tmp_path, data)

    def ctrl_c(k: int) -> None:
        if k == 250:
            signal.raise_signal(signal.SIGINT)  # the loop's handler sets its flag; the next tick stops

    res1, log1 = _fly(path, 1, progress=ctrl_c)
    res2, log2 = _fly(path, 2, progress=ctrl_c)
    assert res1.reason is EndReason.INTERRUPTED
    assert (res2.reason, res2.message, res2.ticks) == (res1.reason, res1.message, res1.ticks)
    assert read_log(log2).metadata["result"]["reason"] == "interrupted"
    assert log2.read_bytes() == log1.read_bytes()


def test_what_cannot_cross_to_the_workers_is_refused(tmp_path):
    loaded = load_scenario(write_scenario(tmp_path, copy.deepcopy(BASE)))
    with pytest.raises(TypeError, match="'instrument' cannot cross"):
        MulticoreSimulation(loaded, processes=2, instrument=lambda role, i, obj: obj)
    with pytest.raises(ValueError, match="processes: expected at least 1"):
        MulticoreSimulation(loaded, processes=0)


def test_the_bench_flies_its_runs_over_processes(capsys):
    import argparse

    from flightsim.bench import add_parser, cmd_bench

    ap = argparse.ArgumentParser()
    add_parser(ap.add_subparsers())
    args = ap.parse_args(["bench", "--json", "--duration", "0.04", "--uavs", "4", "--log", "core", "--repeat", "1",
                          "--processes", "2"])  # fmt: skip
    assert cmd_bench(args) == 0
    c = json.loads(capsys.readouterr().out)["closed_loop"]
    assert (c["processes"], c["uavs"], c["end"]) == (2, 4, "finished")
    # the logged and the unlogged run each had a worker, whose CPU over its ticks is reported
    assert len(c["rounds"]["workers_cpu_us"]) == 2 and all(x > 0 for x in c["rounds"]["workers_cpu_us"])
    args.processes = 0
    assert cmd_bench(args) == 1
    assert "--processes: expected at least 1" in capsys.readouterr().err


def test_flightsim_run_processes_writes_the_same_log(tmp_path, capsys):
    from flightsim.cli import main

    path = write_scenario(tmp_path, _five_analytic())
    one, two = tmp_path / "one.mcap", tmp_path / "two.mcap"
    assert main(["run", str(path), "-o", str(one), "-q"]) == 0
    assert main(["run", str(path), "-o", str(two), "-q", "--processes", "2"]) == 0
    assert two.read_bytes() == one.read_bytes()
    capsys.readouterr()
    assert main(["run", str(path), "-o", str(tmp_path / "x.mcap"), "--processes", "0"]) == 1
    assert "--processes: expected a number of processes >= 1, got 0" in capsys.readouterr().err


def test_the_api_run_over_processes_gives_the_same_result_and_file(tmp_path):
    from flightsim.api import run

    path = write_scenario(tmp_path, _five_analytic())
    one = run(path, duration_s=0.3, log=tmp_path / "one.mcap")
    two = run(path, duration_s=0.3, log=tmp_path / "two.mcap", processes=2)
    assert two.metrics.pop("log") == str(tmp_path / "two.mcap")  # (the metrics name their log)
    one.metrics.pop("log")
    assert (two.outcome, two.message, two.metrics) == (one.outcome, one.message, one.metrics)
    assert two.log_path.read_bytes() == one.log_path.read_bytes()
