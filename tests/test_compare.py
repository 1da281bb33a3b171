"""``flightsim compare`` and ``flightsim compare-plants`` on short runs (analytic plant; compare-plants
also JSBSim): the tables' numbers are the metrics of the individual logs, the plant differences are
the differences of the two metrics, the in-memory log equals the MCAP file's, and bad input gives
one line naming what is wrong."""

import json
import math

import numpy as np
import pytest

from conftest import SCENARIOS
from flightsim import controllers
from flightsim.analysis import compare as C
from flightsim.cli import main
from flightsim.log.reader import read_log
from flightsim.scenario import load_scenario

TASK2 = str(SCENARIOS / "paper_task2_turn_climb.yaml")


def _flat_of(path):
    return C.flat_metrics(C.metrics_of(read_log(path)))


def test_compare_table_is_the_metrics_of_each_controllers_log(tmp_path, capsys):
    out = tmp_path / "cmp"
    argv = ["compare", TASK2, "--controllers", "fixed-time-ftc,pid", "--plant", "analytic", "--duration", "1.0"]
    assert main([*argv, "-o", str(out), "-q"]) == 0
    printed = capsys.readouterr().out
    table = json.loads((out / "compare.json").read_text())
    assert list(table["controllers"]) == ["fixed-time-ftc", "pid"]
    assert table["focus_uav"] == 2  # the UAV of the scenario's fault (UAV 2's elevator)
    assert table["duration_s"] == 1.0 and table["seed"] == 2
    md = (out / "compare.md").read_text()
    assert md.strip() in printed
    for name, c in table["controllers"].items():
        log_path = out / f"paper_task2_turn_climb-analytic-{name}.mcap"
        assert read_log(log_path).run["duration_s"] == "1.0"
        assert c["result"]["reason"] == "finished" and c["result"]["t_end_s"] == pytest.approx(1.0)
        assert c["flat"] == _flat_of(log_path)  # exactly, from the file
        phi = c["flat"]["2"]["phi.rmse"]
        assert f"{math.degrees(phi):.4g}" in md  # shown in degrees
    # the two controllers differ (it is not one run copied)
    a, b = (table["controllers"][n]["flat"]["2"]["theta.rmse"] for n in ("fixed-time-ftc", "pid"))
    assert a != b
    png = out / "fig5_attitude.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


def test_compare_defaults_to_every_registered_controller(tmp_path):
    out = tmp_path / "all"
    assert main(["compare", TASK2, "--plant", "analytic", "--duration", "0.1", "--no-logs", "-o", str(out), "-q"]) == 0
    table = json.loads((out / "compare.json").read_text())
    assert list(table["controllers"]) == controllers.available()
    assert not list(out.glob("*.mcap"))


def test_compare_plants_differences_are_jsbsim_minus_analytic(tmp_path, capsys):
    out = tmp_path / "plants"
    assert main(["compare-plants", TASK2, "--duration", "1.0", "-o", str(out), "-q"]) == 0
    capsys.readouterr()
    data = json.loads((out / "compare-plants.json").read_text())
    assert data["controller"] == "fixed-time-ftc" and data["bands"] is None  # a shortened run is not banded
    fj = _flat_of(out / "paper_task2_turn_climb-jsbsim-fixed-time-ftc.mcap")
    fa = _flat_of(out / "paper_task2_turn_climb-analytic-fixed-time-ftc.mcap")
    n = 0
    for i, rows in data["differences"].items():
        for k, v in rows.items():
            assert v["jsbsim"] == fj[i][k] and v["analytic"] == fa[i][k]
            if v["difference"] is None:
                assert fj[i][k] is None or fa[i][k] is None
            else:
                assert v["difference"] == fj[i][k] - fa[i][k]
                n += 1
    assert n > 50
    assert any(
        v["difference"] != 0.0 for rows in data["differences"].values() for v in rows.values() if v["difference"]
    )
    md = (out / "compare-plants.md").read_text()
    d = data["differences"]["1"]["theta.rmse"]["difference"]
    assert f"{math.degrees(d):.4g}" in md
    for f in ("plants_states.png", "plants_difference.png"):
        assert (out / f).read_bytes()[:4] == b"\x89PNG"


def test_in_memory_log_equals_the_mcap_file(tmp_path):
    loaded = C.with_duration(load_scenario(TASK2), 0.2)
    path = tmp_path / "run.mcap"
    res, mem = C.fly(loaded, "analytic", "pid", path)
    assert res.ok
    disk = read_log(path)
    assert mem.run == disk.run and mem.result == disk.result and mem.t0_ns == disk.t0_ns
    assert mem.attachments == disk.attachments
    assert set(mem.topics) <= set(disk.topics) and "/uav1/controller" in mem.topics
    for topic, tp in mem.topics.items():
        other = disk[topic]
        assert list(tp) == list(other), topic
        np.testing.assert_array_equal(tp.log_time_ns, other.log_time_ns)
        for k in tp:
            a, b = tp[k], other[k]
            if a.dtype == object:
                assert list(a) == list(b), (topic, k)
            else:
                np.testing.assert_array_equal(a, b, err_msg=f"{topic} {k}")


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (
            ["compare", TASK2, "--controllers", "fixed-time-ftc,nope", "--duration", "0.1"],
            "unknown controller 'nope'; known: ",
        ),
        (["compare-plants", TASK2, "--controller", "nope"], "unknown controller 'nope'; known: "),
        (["compare", "missing.yaml"], "missing.yaml"),
        (["compare-plants", str(SCENARIOS / "faults_showcase.yaml")], "turbulence.model: dryden needs plant jsbsim"),
        (["compare", TASK2, "--duration", "-1"], "--duration: expected a positive number"),
        (["compare", TASK2, "--baseline-rate-fraction", "half"], "--baseline-rate-fraction: expected a number in"),
        (["compare", TASK2, "--baseline-rate-fraction", "1.5"], "--baseline-rate-fraction: expected a number in"),
        (
            ["compare", str(SCENARIOS / "paper_task2_printed_law.yaml"), "--baseline-rate-fraction", "compared"],
            "rate_command_fraction: expected a number or rate_command_cap: derived (the compared law's cap), got None",
        ),
    ],
)
def test_bad_input_is_one_line_naming_it(argv, message, tmp_path, capsys):
    assert main([*argv, "-o", str(tmp_path / "x"), "-q"]) == 1
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1
    if "known" in message:
        assert all(n in err for n in controllers.available())


def test_plant_differences_of_synthetic_metrics():
    def m(v, ov):
        ch = {"rmse": v, "max_abs_error": 2 * v, "steady_state_error": 0.0, "settling_time_s": 1.0,
              "overshoot_pct": ov, "settled": True, "steps": []}  # fmt: skip
        return {"uavs": {"1": {"channels": {"phi": ch}, "margins": {}, "effort": {}, "T_max_s": {}}}}

    d = C.plant_differences(m(0.3, None), m(0.1, 5.0))["1"]
    assert d["phi.rmse"] == {"jsbsim": 0.3, "analytic": 0.1, "difference": pytest.approx(0.2)}
    assert d["phi.overshoot_pct"]["difference"] is None
    md = C.format_plant_differences({"1": d}, "t")
    assert f"| phi | rmse | deg | {math.degrees(0.3):.4g} | {math.degrees(0.1):.4g} |" in md
