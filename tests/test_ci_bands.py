"""CI: the paper's two tasks, flown with their shipped controller on both plants (the runs of
tests/test_paper_tasks.py, shared through conftest.PaperRuns), stay inside the committed bands
(flightsim/data/bands.yaml): no run ends early, no constraint is reached, every banded metric is in
its band on each plant and JSBSim agrees with the analytic plant within the difference band.

The real difference: the entries <task>_uncertain30 fly each task on JSBSim under a fixed, seeded
plant uncertainty (30 % on the mass, the inertia tensor and every aerodynamic derivative) against
the analytic plant on the nominal model, and their bands hold that difference (``diff_min``: the
comparison must see it; the same-model runs fail it).

The corrected aerosonde-hifi: the entries <task>_hifi fly each task on JSBSim with that aircraft
(its own aerodynamics, mass and propeller; the controllers on the nominal) against the analytic
plant on the nominal, with diff_min bands the same-model runs fail, as the uncertain30 entries.

The comparison report (metric differences and the band check) is written to
logs/ci/compare-plants-<task>.md (git-ignored) and its path printed (``pytest -s -m ci_bands``).
The checker itself is tested on synthetic metrics, so a band violation is seen to fail it.
"""

import copy
import json
import math

import pytest

from conftest import ROOT
from flightsim.analysis import bands as B
from flightsim.analysis.compare import fly, format_plant_differences, plant_differences
from flightsim.analysis.metrics import metrics_of
from flightsim.errors import FlightsimError

TASKS = ["paper_task1_penetration", "paper_task2_turn_climb"]
DIFFERENCE = [f"{t}_uncertain30" for t in TASKS]
HIFI = [f"{t}_hifi" for t in TASKS]
REPORTS = ROOT / "logs" / "ci"


@pytest.mark.ci_bands
@pytest.mark.parametrize("task", TASKS)
def test_paper_task_stays_in_its_bands_on_both_plants(paper_runs, task):
    bands = B.load_bands()
    assert bands["tasks"][task]["controller"] == "fixed-time-ftc"  # the shipped one
    runs = {p: paper_runs.get(f"{task}.yaml", p) for p in ("jsbsim", "analytic")}
    ms = {p: metrics_of(log) for p, (_, log) in runs.items()}
    results = {p: res for p, (res, _) in runs.items()}
    verdict = B.check(bands, task, ms["jsbsim"], ms["analytic"], results)
    report = _report(task, verdict, ms, results)
    # every band of the file was checked on both plants
    assert [r["metric"] for r in verdict["rows"]] == list(bands["tasks"][task]["metrics"])
    assert verdict["ok"], f"{len(verdict['violations'])} violation(s), see {report}:\n" + "\n".join(
        verdict["violations"]
    )


def _report(name: str, verdict: dict, ms: dict, results: dict) -> str:
    md = format_plant_differences(plant_differences(ms["jsbsim"], ms["analytic"]), f"CI: {name}", results)
    REPORTS.mkdir(parents=True, exist_ok=True)
    report = REPORTS / f"compare-plants-{name}.md"
    report.write_text(md + "\n\n" + B.format_check(verdict) + "\n")
    print(f"\ncomparison report: {report}")
    return str(report)


@pytest.mark.ci_bands
@pytest.mark.parametrize("entry", DIFFERENCE)
def test_paper_task_on_an_uncertain_plant_against_the_analytic_nominal(paper_runs, entry):
    """JSBSim with the entry's seeded plant uncertainty against the analytic plant on the nominal
    (the paper's model): both finish inside the constraints, every metric in its band, and the
    difference inside its band and above its diff_min; the same-model runs (JSBSim on the nominal)
    fail those diff_min bands, so the entry measures the plant's difference, not the implementations'."""
    bands = B.load_bands()
    spec = bands["tasks"][entry]
    name = spec["scenario"]
    loaded = B.task_scenario(bands, entry)
    assert loaded.model.uncertainty is not None and spec["controller"] == loaded.model.controller.name
    res, log = fly(loaded, "jsbsim", spec["controller"], decimation=B.CI_DECIMATION)
    drawn = json.loads(log.metadata["run"]["uncertainty"])
    assert sorted(drawn) == ["uav1", "uav2", "uav3"] and all(len(f) > 20 for f in drawn.values())  # every UAV perturbed
    res_a, log_a = paper_runs.get(f"{name}.yaml", "analytic")
    assert json.loads(log_a.metadata["run"]["uncertainty"]) == {}  # the baseline is the nominal
    ms = {"jsbsim": metrics_of(log), "analytic": metrics_of(log_a)}
    results = {"jsbsim": res, "analytic": res_a}
    verdict = B.check(bands, entry, ms["jsbsim"], ms["analytic"], results)
    report = _report(entry, verdict, ms, results)
    assert [r["metric"] for r in verdict["rows"]] == list(spec["metrics"])
    assert verdict["ok"], f"{len(verdict['violations'])} violation(s), see {report}:\n" + "\n".join(
        verdict["violations"]
    )
    resolved = [k for k, b in spec["metrics"].items() if "diff_min" in b]
    assert len(resolved) >= 10, resolved
    same = B.check(bands, entry, metrics_of(paper_runs.get(f"{name}.yaml", "jsbsim")[1]), ms["analytic"])
    assert {v.split(":")[0] for v in same["violations"] if "diff_min" in v} == set(resolved)


@pytest.mark.ci_bands
@pytest.mark.parametrize("entry", HIFI)
def test_paper_task_on_corrected_hifi_against_the_analytic_nominal(paper_runs, entry):
    """JSBSim on the corrected aerosonde-hifi against the analytic plant on the nominal: both finish
    inside the constraints, every metric in its band, the difference inside its band and above its
    diff_min; the same-model runs fail every diff_min band (the entry sees the plant's difference)."""
    bands = B.load_bands()
    spec = bands["tasks"][entry]
    name = spec["scenario"]
    assert spec["aircraft"] == "aerosonde-hifi" and not spec.get("uncertainty")
    res, log = paper_runs.get(f"{name}.yaml", "jsbsim", aircraft=spec["aircraft"])
    assert (log.metadata["run"]["aircraft"], log.metadata["run"]["nominal_aircraft"]) == ("aerosonde-hifi", "aerosonde")
    res_a, log_a = paper_runs.get(f"{name}.yaml", "analytic")
    ms = {"jsbsim": metrics_of(log), "analytic": metrics_of(log_a)}
    results = {"jsbsim": res, "analytic": res_a}
    verdict = B.check(bands, entry, ms["jsbsim"], ms["analytic"], results)
    report = _report(entry, verdict, ms, results)
    assert [r["metric"] for r in verdict["rows"]] == list(spec["metrics"])
    assert verdict["ok"], f"{len(verdict['violations'])} violation(s), see {report}:\n" + "\n".join(
        verdict["violations"]
    )
    resolved = [k for k, b in spec["metrics"].items() if "diff_min" in b]
    assert len(resolved) >= 10, resolved
    same = B.check(bands, entry, metrics_of(paper_runs.get(f"{name}.yaml", "jsbsim")[1]), ms["analytic"])
    assert {v.split(":")[0] for v in same["violations"] if "diff_min" in v} == set(resolved)


ULTRASTICK = ["ultrastick_task1_penetration", "ultrastick_task2_turn_climb"]


@pytest.mark.ci_bands
@pytest.mark.parametrize("entry", ULTRASTICK)
def test_ultrastick_scaled_task_on_jsbsim_against_its_identified_nominal(entry):
    """UASLab's JSBSim Ultra Stick 25e (its own XML files: servo delay and hysteresis, propeller,
    drag polar) against the analytic plant on its identified nominal: both finish inside the
    constraints, every metric in its band, the difference inside its band and above its diff_min.
    The same-model reference is the analytic plant itself (docs/comparison.md): it fails every
    diff_min band, so the entry holds the plants' difference."""
    bands = B.load_bands()
    spec = bands["tasks"][entry]
    loaded = B.task_scenario(bands, entry)
    assert spec["aircraft"] == loaded.model.aircraft == "ultrastick25e" and not spec.get("uncertainty")
    runs = {p: fly(loaded, p, spec["controller"], decimation=B.CI_DECIMATION) for p in ("jsbsim", "analytic")}
    assert runs["jsbsim"][1].metadata["run"]["aircraft"] == "ultrastick25e"
    ms = {p: metrics_of(log) for p, (_, log) in runs.items()}
    results = {p: res for p, (res, _) in runs.items()}
    verdict = B.check(bands, entry, ms["jsbsim"], ms["analytic"], results)
    report = _report(entry, verdict, ms, results)
    assert [r["metric"] for r in verdict["rows"]] == list(spec["metrics"])
    assert verdict["ok"], f"{len(verdict['violations'])} violation(s), see {report}:\n" + "\n".join(
        verdict["violations"]
    )
    resolved = [k for k, b in spec["metrics"].items() if "diff_min" in b]
    assert len(resolved) >= 10, resolved
    same = B.check(bands, entry, ms["analytic"], ms["analytic"])
    assert {v.split(":")[0] for v in same["violations"] if "diff_min" in v} == set(resolved)
    assert B.entry_for(bands, entry, "ultrastick25e", "ultrastick25e", "fixed-time-ftc") == entry


def test_compare_plants_picks_the_entry_of_the_aircraft_it_flies():
    """``flightsim compare-plants``: the same-model entry on the nominal, the hifi entry with
    ``--aircraft aerosonde-hifi``, none for an aircraft or a controller the file has no entry for."""
    bands = B.load_bands()
    for t in TASKS:
        assert B.entry_for(bands, t, "aerosonde", "aerosonde", "fixed-time-ftc") == t
        assert B.entry_for(bands, t, "aerosonde-hifi", "aerosonde", "fixed-time-ftc") == f"{t}_hifi"
        assert B.entry_for(bands, t, "c172p", "aerosonde", "fixed-time-ftc") is None
        assert B.entry_for(bands, t, "aerosonde", "aerosonde", "pid") is None


# -- the checker on synthetic metrics -------------------------------------------------------------


def _metrics(phi_rmse_deg: float, margin: float = 0.5, breached: bool = False, settle: float | None = 1.0) -> dict:
    ch = {
        "rmse": math.radians(phi_rmse_deg),
        "max_abs_error": math.radians(1.0),
        "steady_state_error": -math.radians(0.01),
        "settling_time_s": settle,
        "settled": settle is not None,
        "overshoot_pct": None,
        "steps": [],
    }
    u = {
        "channels": {"phi": ch},
        "margins": {"min": {"min": margin, "t_s": 0.0, "breached": breached}},
        "effort": {"thrust": {"integral_sq": 100.0, "unit": "N^2 s"}},
        "T_max_s": {},
        "breached": breached,
    }
    return {"uavs": {"1": copy.deepcopy(u), "2": copy.deepcopy(u)}}


SYNTH = """\
tasks:
  t:
    controller: pid
    metrics:
      phi.rmse: {max: 0.5, diff: 0.1, unit: deg, why: "synthetic"}
      phi.steady_state_error: {max: 0.05, unit: deg, why: "synthetic, by magnitude"}
      phi.settling_time_s: {max: 2, unit: s, why: "synthetic"}
      phi.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "synthetic: undefined allowed"}
      margins.min: {min: 0.3, unit: "1", why: "synthetic"}
      effort.thrust: {max: 200, diff_rel: 0.05, unit: "N^2 s", why: "synthetic"}
"""


@pytest.fixture
def synth(tmp_path):
    p = tmp_path / "bands.yaml"
    p.write_text(SYNTH)
    return B.load_bands(p)


def test_band_check_passes_inside_and_fails_outside_each_band(synth):
    assert synth["tasks"]["t"]["metrics"]["phi.rmse"]["max"] == pytest.approx(math.radians(0.5))  # loaded in SI
    assert B.check(synth, "t", _metrics(0.40), _metrics(0.35))["ok"]
    v = B.check(synth, "t", _metrics(0.60), _metrics(0.55))  # both plants above max 0.5 deg
    assert not v["ok"] and sum("phi.rmse" in x and "> max" in x for x in v["violations"]) == 4  # 2 plants x 2 UAVs
    v = B.check(synth, "t", _metrics(0.45), _metrics(0.30))  # each inside, but they differ by 0.15 > 0.1 deg
    assert not v["ok"] and all("jsbsim - analytic" in x for x in v["violations"]) and len(v["violations"]) == 2
    assert v["rows"][0]["max_diff"] == pytest.approx(math.radians(0.15))
    assert not B.check(synth, "t", _metrics(0.4, margin=0.2), _metrics(0.4))["ok"]  # below min
    assert not B.check(synth, "t", _metrics(0.4, settle=None), _metrics(0.4, settle=None))["ok"]  # never settled
    v = B.check(synth, "t", _metrics(0.4, breached=True), _metrics(0.4))
    assert any("breached" in x for x in v["violations"])
    big = _metrics(0.4)
    big["uavs"]["2"]["effort"]["thrust"]["integral_sq"] = 110.0  # 10 % above the analytic 100 > 5 %
    v = B.check(synth, "t", big, _metrics(0.4))
    assert v["violations"] == [v["violations"][0]] and "uav2: effort.thrust" in v["violations"][0]
    gone = _metrics(0.4)
    del gone["uavs"]["1"]["effort"]["thrust"]  # a metric the bands name but the log lacks fails too
    assert any("no such metric" in x for x in B.check(synth, "t", gone, _metrics(0.4))["violations"])


def test_band_check_fails_on_a_run_that_ended_early(synth):
    class Res:
        ok = False
        message = "uav1: constraint on q breached at t = 3.800 s"

        class reason:  # noqa: N801
            value = "constraint_breached"

    v = B.check(synth, "t", _metrics(0.4), _metrics(0.4), {"jsbsim": Res()})
    assert not v["ok"] and "jsbsim: run ended early: constraint_breached" in v["violations"][0]
    assert "FAIL" in B.format_check(v) and "constraint_breached" in B.format_check(v)


def test_bands_file_errors_name_the_field(tmp_path):
    p = tmp_path / "b.yaml"
    p.write_text(SYNTH.replace("unit: deg, why", "unit: rad, why", 1))
    with pytest.raises(FlightsimError, match=r"tasks\.t\.metrics\.phi\.rmse\.unit: expected 'deg'"):
        B.load_bands(p)
    p.write_text(SYNTH.replace('why: "synthetic"}', "}", 1))
    with pytest.raises(FlightsimError, match=r"phi\.rmse\.why"):
        B.load_bands(p)
    with pytest.raises(FlightsimError, match="no such bands file"):
        B.load_bands(tmp_path / "missing.yaml")


def test_committed_bands_have_a_reason_and_a_cross_check_each():
    bands = B.load_bands()
    assert set(TASKS) <= set(bands["tasks"])
    # docs/comparison.md: the real-difference entries require a difference on 34 metrics (31 before issue 26)
    assert sum("diff_min" in b for e in DIFFERENCE for b in bands["tasks"][e]["metrics"].values()) == 34
    assert all(bands["tasks"][e]["uncertainty"] == {"level": 0.3} for e in DIFFERENCE)
    # ... and the corrected aerosonde-hifi's on 40 (37 before issue 26)
    assert sum("diff_min" in b for e in HIFI for b in bands["tasks"][e]["metrics"].values()) == 40
    assert all(bands["tasks"][e]["aircraft"] == "aerosonde-hifi" for e in HIFI)
    for task in TASKS:
        for key, b in bands["tasks"][task]["metrics"].items():
            assert b["why"].strip() and "\n" not in b["why"], key
            assert "diff" in b or "diff_rel" in b, key  # the JSBSim-vs-analytic band


@pytest.mark.parametrize("x", [2e-05, 1.9e-05, 7.9e-05, 0.5, 0.051, 3.0, 123.0, 6.8e4, 1.2e-12])
def test_proposed_numbers_read_back_as_floats(x):
    """PyYAML (YAML 1.1) reads "2e-05" as a string; the generator must spell every number as a number."""
    import yaml

    s = B._yaml_num(x)
    v = yaml.safe_load(f"v: {s}")["v"]
    assert isinstance(v, (int, float)) and not isinstance(v, bool) and v == pytest.approx(x, rel=5e-3)


def test_diff_min_fails_when_the_plants_do_not_differ_enough(tmp_path):
    p = tmp_path / "b.yaml"
    p.write_text(
        "tasks:\n  t:\n    scenario: paper_task1_penetration\n    uncertainty: {level: 0.3}\n    controller: pid\n"
        '    metrics:\n      phi.rmse: {max: 1, diff: 0.5, diff_min: 0.1, unit: deg, why: "synthetic"}\n'
    )
    b = B.load_bands(p)
    assert b["tasks"]["t"]["metrics"]["phi.rmse"]["diff_min"] == pytest.approx(math.radians(0.1))
    assert B.check(b, "t", _metrics(0.45), _metrics(0.30))["ok"]  # differ by 0.15 deg >= 0.1
    v = B.check(b, "t", _metrics(0.35), _metrics(0.30))  # 0.05 deg < 0.1: the plants look the same
    assert v["violations"] == [v["violations"][0]] and "< diff_min" in v["violations"][0]
    assert "largest >= 0.1" in B.format_check(v)
    loaded = B.task_scenario(b, "t")  # the shipped task with the block appended to its text
    assert loaded.model.uncertainty.level == 0.3 and 'uncertainty: {"level": 0.3}' in loaded.text
    text = p.read_text()
    for bad, field, where in (
        ("scenario: paper_task1_penetration", "scenario: [x]", "scenario"),
        ("{level: 0.3}", "3", "uncertainty"),
    ):
        p.write_text(text.replace(bad, field))
        with pytest.raises(FlightsimError, match=rf"tasks\.t\.{where}: expected"):
            B.load_bands(p)
