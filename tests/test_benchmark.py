"""The benchmark study (flightsim.studies.benchmark): its data (seed sets, laws, shipped gains), the
Wilson interval against scipy's, the summary of rows, and a resumable run of a short distribution on
the analytic plant through the campaign runner (the CI gate is tests/test_benchmark_ci.py)."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest
import yaml

from flightsim import controllers
from flightsim.distributions import LoadedDistribution, parse_distribution
from flightsim.resources import data_file
from flightsim.studies import benchmark as bm


def test_seed_sets_are_disjoint_and_large_enough() -> None:
    seeds = bm.seed_sets()
    families = set(bm.distribution().model.families)
    assert set(seeds) == families | {"default"}
    for fam, s in seeds.items():
        assert len(s["test"]) >= 300, fam  # issue 25: >= 300 test draws per family (>= 2,100 in all)
        assert 10 <= len(s["ci"]) <= 20, fam
        assert len(s["train"]) >= len(s["test"])
        assert not (set(s["train"]) & set(s["test"]) or set(s["train"]) & set(s["ci"]) or set(s["test"]) & set(s["ci"]))
    assert sum(len(s["test"]) for f, s in seeds.items() if f != "default") >= 2100


def test_overlapping_seed_sets_are_refused(tmp_path: Path) -> None:
    p = tmp_path / "seeds.yaml"
    p.write_text(yaml.safe_dump({"families": {"benign": {"train": {"first": 0, "count": 10},
                                                         "test": {"first": 5, "count": 10},
                                                         "ci": {"first": 100, "count": 10}}}}))  # fmt: skip
    with pytest.raises(bm.BenchmarkError, match="families.benign: the train and test seeds overlap"):
        bm.seed_sets(p)


def test_default_laws_are_registered_and_their_gains_valid() -> None:
    laws = bm.default_laws("aerosonde")
    assert [law.controller for law in laws][:2] == ["fixed-time-ftc", "fixed-time-ftc"]
    assert {"nonlinear", "adaptive-backstepping-ftc", "finite-time-ftc", "pid"} <= {law.controller for law in laws}
    for law in laws:
        gm = controllers.get(law.controller).GainsModel.model_validate(law.gains)
        if law.id == "ftc-extended":
            assert gm.law_info()[0] == "extended"
        if law.id == "ftc-printed":
            assert gm.law_info()[0] == "printed"
    shipped = bm.shipped_gains("aerosonde")["fixed-time-ftc"]
    from flightsim.resources import shipped_dir

    task = yaml.safe_load((shipped_dir("scenarios") / "paper_task1_penetration.yaml").read_text())
    assert shipped == task["controller"]["gains"]["fixed-time-ftc"]  # the shipped law is the paper tasks' set
    assert all("(untuned)" in law.table_label for law in laws if not law.tuned)


def test_laws_by_id_or_controller_name_and_unknown_names_refused() -> None:
    assert [law.id for law in bm.laws_for(["ftc-printed", "pid"], "aerosonde")] == ["ftc-printed", "pid"]
    assert bm.laws_for(["fixed-time-ftc"], "aerosonde")[0].id == "ftc-extended"
    with pytest.raises(bm.BenchmarkError, match="'nope' is neither a law"):
        bm.laws_for(["nope"], "aerosonde")


@pytest.mark.parametrize("k,n", [(0, 10), (3, 10), (8, 10), (10, 10), (81, 263), (299, 300)])
def test_wilson_interval_matches_scipy(k: int, n: int) -> None:
    from scipy.stats import binomtest

    ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    lo, hi = bm.wilson(k, n)
    assert lo == pytest.approx(ci.low, abs=1e-12) and hi == pytest.approx(ci.high, abs=1e-12)


def _row(ok: bool, fam: str = "benign", reason: str = "finished", message: str = "", seed: int = 0) -> dict:
    return {"param.law": "L", "param.tuned": False, "plant": "analytic", "param.family": fam, "param.split": "train",
            "param.draw_seed": seed, "param.redraws": 1, "reason": reason, "ok": ok, "message": message, "uavs": 1,
            "uav1.V.settling_time_s": 2.0 if ok else None, "uav1.V.rmse": 0.5, "uav1.phi.rmse": 0.01,
            "uav1.effort.aileron": 0.1, "wall_s": 1.0, "cpu_s": 0.9}  # fmt: skip


def test_summary_counts_successes_breaches_and_their_states() -> None:
    breach = "uav1: constraint on {} breached at t = {} s (margin -0.01)"
    rows = [_row(True, seed=0), _row(True, seed=1),
            _row(False, reason="constraint_breached", message=breach.format("r", "4.500"), seed=2),
            _row(False, reason="constraint_breached", message=breach.format("q", "6.500"), seed=3),
            _row(False, reason="error", message="TrimError: uavs[0] (uav1): cannot start", seed=4)]  # fmt: skip
    (s,) = bm.summarise(rows)
    assert (s["runs"], s["successes"], s["errors"], s["breaches"]) == (5, 2, 1, 2)
    assert s["breach_states"] == {"r": 1, "q": 1} and s["first_breach_median_s"] == pytest.approx(5.5)
    assert s["wilson95"] == list(bm.wilson(2, 5)) and s["seeds"] == [0, 4] and s["redraws"] == 5
    assert s["channels_settled"] == [2, 2] and s["settling_median_s"] == 2.0  # V settled in both successes
    assert s["att_rmse_median_deg"] == pytest.approx(0.5729578, rel=1e-6)
    text = bm.render([s], [], {"split": "train"})
    assert "| L (untuned) | benign | train 0-4 | 2/5 (40 %) |" in text


def _short_distribution() -> LoadedDistribution:
    raw = yaml.safe_load(data_file("distributions/aerosonde.yaml").read_text())
    fam = copy.deepcopy(raw["families"]["benign"])
    fam["duration_s"] = 0.6
    fam["team"]["uavs"] = {"min": 2, "max": 2}
    fam["reference"].update(steps={"min": 1, "max": 1}, first_step_s={"min": 0.3, "max": 0.3})
    raw["families"] = {
        "benign": fam,
        "turbulence": {**fam, "environment": raw["families"]["turbulence"]["environment"]},
    }
    return LoadedDistribution(parse_distribution(raw, "short.yaml"), None, yaml.safe_dump(raw))


def test_a_benchmark_resumes_and_skips_turbulence_on_the_analytic_plant(tmp_path: Path) -> None:
    ld = _short_distribution()
    laws = bm.laws_for(["ftc-extended", "pid"], "aerosonde")
    kw = dict(plant="analytic", split="ci", count=2, workers=2, progress=False, dist=ld)
    first = bm.run_benchmark(tmp_path, laws, ["benign", "turbulence"], **kw)
    assert first.flown == 4 and len(first.rows) == 4
    assert {(s.family, s.reason) for s in first.skipped} == {("turbulence", "Dryden turbulence needs the JSBSim plant")}
    assert {r["param.law_id"] for r in first.rows} == {"ftc-extended", "pid"}
    assert all(r["param.split"] == "ci" and r["param.draw_seed"] in bm.seed_sets()["benign"]["ci"] for r in first.rows)
    again = bm.run_benchmark(tmp_path, laws, ["benign", "turbulence"], **kw)
    assert again.flown == 0 and [r["key"] for r in again.rows] == [r["key"] for r in first.rows]
    lines = (tmp_path / "results.jsonl").read_text().splitlines()
    (tmp_path / "results.jsonl").write_text("\n".join(lines[:-1]) + "\n")  # as if stopped before the last run
    third = bm.run_benchmark(tmp_path, laws, ["benign", "turbulence"], **kw)
    assert third.flown == 1
    strip = ("wall_s", "cpu_s")
    assert [{k: v for k, v in r.items() if k not in strip} for r in third.rows] == [
        {k: v for k, v in r.items() if k not in strip} for r in first.rows
    ]  # the re-flown run is the same run
    manifest = json.loads((tmp_path / "benchmark-manifest.json").read_text())
    block, summary = bm.write_outputs(third, manifest, publish=False)
    assert (tmp_path / "benchmark_success.png").stat().st_size > 0
    assert "| - | not flown: Dryden turbulence needs the JSBSim plant |" in block
    assert json.loads((tmp_path / "benchmark.json").read_text())["summary"][0]["runs"] == 2


def test_cli_writes_each_runs_scenario_as_a_file_that_validates(tmp_path: Path, capsys) -> None:
    from flightsim.cli import main
    from flightsim.scenario import load_scenario

    args = ["benchmark", "--write-scenarios", "--split", "test", "--count", "2", "--family", "benign,scale",
            "--controllers", "ftc-extended,pid", "--plant", "analytic", "-o", str(tmp_path)]  # fmt: skip
    assert main(args) == 0
    files = sorted(p.name for p in (tmp_path / "scenarios").iterdir())
    assert files == [f"{f}-{s}-{law}.yaml" for f in ("benign", "scale") for s in (1000000, 1000001)
                     for law in ("ftc-extended", "pid")]  # fmt: skip
    sc = load_scenario(tmp_path / "scenarios" / "scale-1000001-pid.yaml").model
    assert sc.controller.name == "pid" and sc.plant == "analytic" and 6 <= len(sc.uavs) <= 8
    assert main(["benchmark", "--controllers", "nope", "--count", "1", "-o", str(tmp_path)]) == 1
    assert "'nope' is neither a law" in capsys.readouterr().err


def test_the_published_table_is_the_rendering_of_the_published_json() -> None:
    """docs/benchmark.md's generated block and flightsim/data/benchmark.json come from one command
    (python -m flightsim.studies.benchmark --publish): the block is what its JSON renders to."""
    doc = Path(__file__).resolve().parents[1] / "docs" / "benchmark.md"
    data = json.loads(bm.BENCHMARK_JSON.read_text())
    skipped = [bm.Skipped(**s) for s in data["skipped"]]
    assert bm.doc_block(doc.read_text()) == bm.render(data["summary"], skipped, data["manifest"])


def test_the_figure_takes_families_with_no_and_with_every_success(tmp_path: Path) -> None:
    rows = [_row(False, fam="a", reason="constraint_breached", message="x", seed=s) for s in range(10)]
    rows += [_row(True, fam="b", seed=s) for s in range(10)]
    summary = bm.summarise(rows)
    assert [s["successes"] for s in summary] == [0, 10]
    assert bm.figure(summary, tmp_path / "f.png").stat().st_size > 0


def test_a_plant_that_is_not_the_nominal_flies_the_nominals_shipped_gains() -> None:
    """aerosonde-hifi ships no gains: the law flown on it is the nominal aerosonde's set (its
    distribution file names the nominal); tuned is the plant's (listed for ultrastick25e only)."""
    hifi = bm.distribution("aerosonde-hifi")
    assert bm.nominal_of(hifi) == "aerosonde" and bm.nominal_of(bm.distribution()) == "aerosonde"
    assert bm.nominal_of(bm.distribution("ultrastick25e")) == "ultrastick25e"
    with pytest.raises(bm.BenchmarkError, match="no gain set for aircraft 'aerosonde-hifi'"):
        bm.default_laws("aerosonde-hifi")
    laws = {law.id: law for law in bm.default_laws("aerosonde-hifi", "aerosonde")}
    assert laws["ftc-extended"].gains == bm.shipped_gains("aerosonde")["fixed-time-ftc"]
    assert not laws["ftc-extended"].tuned and bm.laws_for(["ftc-extended"], "ultrastick25e")[0].tuned
    assert bm.laws_for(["fixed-time-ftc"], "aerosonde-hifi", "aerosonde")[0].gains == laws["ftc-extended"].gains
    with pytest.raises(bm.BenchmarkError, match="--aircraft: no shipped distribution file for 'c172p'"):
        bm.distribution("c172p")
    text = bm.render([], [], {"aircraft": "aerosonde-hifi", "nominal_aircraft": "aerosonde", "split": "train"})
    assert "Aircraft aerosonde-hifi (the controllers' model: aerosonde), plant" in text


def test_cli_writes_hifi_scenarios_with_the_nominal_and_its_gains(tmp_path: Path) -> None:
    from flightsim.cli import main
    from flightsim.scenario import load_scenario

    args = ["benchmark", "--aircraft", "aerosonde-hifi", "--write-scenarios", "--split", "train", "--count", "1",
            "--controllers", "ftc-extended,pid", "-o", str(tmp_path)]  # fmt: skip
    assert main(args) == 0
    files = sorted((tmp_path / "scenarios").iterdir())
    assert len(files) == 2 * 7
    for p in files:
        sc = load_scenario(p).model
        assert (sc.aircraft, sc.plant, sc.controller.nominal_aircraft) == ("aerosonde-hifi", "jsbsim", "aerosonde")
        assert all(20.0 <= s.speed_mps <= 28.0 for s in sc.reference.segments), p.name
        assert (sc.constraints.speed_mps.min, sc.constraints.speed_mps.max) == (15.0, 40.0)
    sc = load_scenario(tmp_path / "scenarios" / "uncertainty-0-ftc-extended.yaml").model
    assert sc.controller.gains["fixed-time-ftc"] == bm.shipped_gains("aerosonde")["fixed-time-ftc"]
    assert all(u.uncertainty is not None for u in sc.uavs)
