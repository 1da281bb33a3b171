"""The benchmark: every law scored on scenarios nobody picked (docs/benchmark.md).

Scenarios are drawn by seed from the families of a distribution file (flightsim.distributions; by
default the aircraft's shipped ``flightsim/data/distributions/<aircraft>.yaml``; a file's
``nominal_aircraft`` is the controllers' model, and the laws fly its shipped gains), with the seeds of
one split (``train``, ``test`` or ``ci``, ``flightsim/data/benchmark_seeds.yaml``). Each (law, family,
seed) is one run of flightsim.campaigns' :func:`~flightsim.campaigns.runner.run_one` on the local
process pool or Ray; rows are appended to ``DIR/results.jsonl`` as runs finish, and a rerun with the
same ``DIR`` flies only the runs whose key (law, plant, scenario text) is not there yet.

Per law, plant and family (:func:`summarise`): runs, successes (finished, and every constrained
state inside its bound for the whole run: on_breach stop ends a run at its first breach) and the
success rate with its Wilson 95 % interval; the breaches (time to the first, median, and which state
they were on); the median settling time over the (UAV, channel) pairs that settled and how many did
(the last step can come 1.5 s before the end: not every channel can), the median RMSE (speed; the
worst attitude channel), the median control effort (sum over UAVs of the squared surface commands'
integrals), the plant redraws; errors (runs that raised before flying, e.g. a start no trim can
hold) apart.

    python -m flightsim.studies.benchmark [--controllers A,B] [--family F,G] [--plant jsbsim|analytic]
        [--engine local|ray] [--workers N] [--split train|test|ci] [--count N] [-o DIR] [--publish]

(``flightsim benchmark`` is the same.) ``--publish`` also writes flightsim/data/benchmark.json, the
generated block of docs/benchmark.md and docs/figures/benchmark_success.png (from a source checkout).
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import json
import math
import os
import re
import statistics
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from flightsim.campaigns.runner import JSONL, NOT_DONE, _clean, read_rows, run_on_engine
from flightsim.campaigns.spec import RunSpec
from flightsim.distributions import (
    DistributionError,
    Draw,
    LoadedDistribution,
    draw_scenario,
    load_distribution,
    with_controller,
)
from flightsim.errors import FlightsimError
from flightsim.resources import data_file
from flightsim.yaml_input import format_validation_error

ROOT = Path(__file__).resolve().parents[2]
BENCHMARK_MD = ROOT / "docs" / "benchmark.md"
FIGURE = ROOT / "docs" / "figures" / "benchmark_success.png"
BENCHMARK_JSON = data_file("benchmark.json")
BEGIN = "<!-- BEGIN benchmark table (python -m flightsim.studies.benchmark --publish) -->"
END = "<!-- END benchmark -->"
SPLITS = ("train", "test", "ci")
#: z of a two-sided 95 % interval.
Z95 = 1.959963984540054
_BREACH = re.compile(r"constraint on (\w+) breached at t = ([0-9.]+)")


class BenchmarkError(FlightsimError, ValueError):
    """Bad benchmark input: an unknown law or family, a split without seeds, bad data files."""


# -- data ------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Law:
    """A law to score: its label in the tables, the registered controller, its gains for the
    aircraft, and whether they were chosen by the benchmark's protocol (``tuned``)."""

    id: str
    label: str
    controller: str
    gains: dict[str, Any]
    tuned: bool

    @property
    def table_label(self) -> str:
        return self.label + ("" if self.tuned else " (untuned)")


def shipped_gains(aircraft: str) -> dict[str, dict[str, Any]]:
    """The aircraft's shipped gain sets by controller (flightsim/data/shipped_gains.yaml)."""
    data = yaml.safe_load(data_file("shipped_gains.yaml").read_text()) or {}
    if aircraft not in data:
        raise BenchmarkError(f"{data_file('shipped_gains.yaml')}: no gain set for aircraft {aircraft!r}; "
                             f"expected one of {', '.join(data)}")  # fmt: skip
    return data[aircraft]


def default_laws(aircraft: str, nominal: str | None = None) -> list[Law]:
    """The default laws (flightsim/data/benchmark_laws.yaml) flown on ``aircraft`` by controllers
    whose model is ``nominal`` (None: the aircraft itself). A shipped set is the nominal's (the law
    flown on a plant is the gain set of its nominal aircraft); ``tuned`` is looked up for the plant
    ``aircraft`` (a set tuned on the nominal's train seeds is untuned on another plant)."""
    path = data_file("benchmark_laws.yaml")
    nominal = nominal or aircraft
    out = []
    for k, e in enumerate(yaml.safe_load(path.read_text())["laws"]):
        g = e.get("gains", "default")
        if g == "shipped":
            sets = shipped_gains(nominal)
            if e["controller"] not in sets:
                raise BenchmarkError(
                    f"{path}: laws[{k}].gains: shipped, but {nominal} ships no {e['controller']} gains"
                )
            g = sets[e["controller"]]
        elif g == "default":
            g = {}
        elif not isinstance(g, dict):
            raise BenchmarkError(f"{path}: laws[{k}].gains: expected shipped, default or a mapping, got {g!r}")
        tuned = e.get("tuned", False)  # a bool, or the aircraft whose shipped set the protocol tuned
        tuned = aircraft in tuned if isinstance(tuned, list) else bool(tuned)
        out.append(Law(e["id"], e["label"], e["controller"], copy.deepcopy(g), tuned))
    for law in out:  # the gains are checked once here, not by every run (each run validates its scenario too)
        _check_gains(law, path)
    return out


def _check_gains(law: Law, source: Any) -> None:
    from pydantic import ValidationError

    from flightsim import controllers

    if law.controller not in controllers.available():
        raise BenchmarkError(f"{source}: law {law.id}: controller {law.controller!r} is not registered; expected one "
                             f"of {', '.join(controllers.available())}")  # fmt: skip
    gm = controllers.get(law.controller).GainsModel
    try:
        gm.model_validate(law.gains)
    except ValidationError as e:
        raise BenchmarkError(format_validation_error(e, str(source), gm, ("laws", law.id, "gains"))) from None


def laws_for(names: list[str] | None, aircraft: str, nominal: str | None = None) -> list[Law]:
    """``names`` (ids of the default list or registered controller names; None: the default list).
    A registered controller that is not in the list is scored at its shipped gains for the nominal
    aircraft (``nominal``, default ``aircraft``) when there are some, else at its defaults, untuned."""
    from flightsim import controllers

    laws = default_laws(aircraft, nominal)
    if names is None:
        return laws
    out = []
    for n in names:
        by_label = [law for law in laws if law.id == n]
        by_name = [law for law in laws if law.controller == n]
        if by_label or by_name:
            out.append((by_label or by_name)[0])
        elif n in controllers.available():
            out.append(Law(n, n, n, copy.deepcopy(shipped_gains(nominal or aircraft).get(n, {})), False))
        else:
            raise BenchmarkError(f"--controllers: {n!r} is neither a law of {data_file('benchmark_laws.yaml')} "
                                 f"({', '.join(law.id for law in laws)}) nor a registered controller "
                                 f"({', '.join(controllers.available())})")  # fmt: skip
    return out


def seed_sets(path: Path | None = None) -> dict[str, dict[str, list[int]]]:
    """Per family and split its seeds (flightsim/data/benchmark_seeds.yaml; key ``default``: the sets
    of a family the file does not list); the three splits of a family must be disjoint."""
    path = path or data_file("benchmark_seeds.yaml")
    doc = yaml.safe_load(path.read_text())
    raw = dict(doc["families"])
    if "default" in doc:
        raw["default"] = doc["default"]
    out: dict[str, dict[str, list[int]]] = {}
    for fam, splits in raw.items():
        out[fam] = {}
        for sp in SPLITS:
            r = splits[sp]
            out[fam][sp] = list(range(int(r["first"]), int(r["first"]) + int(r["count"])))
        for i, a in enumerate(SPLITS):
            for b in SPLITS[i + 1 :]:
                if set(out[fam][a]) & set(out[fam][b]):
                    raise BenchmarkError(f"{path}: families.{fam}: the {a} and {b} seeds overlap")
    return out


def distribution(aircraft: str = "aerosonde") -> LoadedDistribution:
    """The aircraft's shipped distribution file."""
    path = data_file(f"distributions/{aircraft}.yaml")
    if not path.is_file():
        known = sorted(p.stem for p in path.parent.glob("*.yaml"))
        raise BenchmarkError(f"--aircraft: no shipped distribution file for {aircraft!r} ({path}); expected one of "
                             f"{', '.join(known)}, or --distribution FILE")  # fmt: skip
    return load_distribution(path)


def nominal_of(ld: LoadedDistribution) -> str:
    """The aircraft whose model (and shipped gains) the controllers of a distribution's draws get."""
    return ld.model.nominal_aircraft or ld.model.aircraft


# -- runs ------------------------------------------------------------------------------------------


@dataclass
class Skipped:
    """A (law, family) not flown on this plant, and why (e.g. turbulence on the analytic plant)."""

    law: str
    family: str
    reason: str


def specs(
    ld: LoadedDistribution,
    laws: list[Law],
    families: list[str],
    plant: str,
    split: str,
    count: int | None = None,
) -> tuple[list[RunSpec], list[Skipped]]:
    """One RunSpec per (law, family, seed of ``split``; the first ``count`` of them when given)."""
    seeds = seed_sets()
    out: list[RunSpec] = []
    skipped: list[Skipped] = []
    index = 0
    per_family: dict[str, list[RunSpec]] = {}
    for fam in families:
        if fam not in seeds and "default" not in seeds:
            raise BenchmarkError(f"--family: no seeds for {fam!r} in {data_file('benchmark_seeds.yaml')}")
        chosen = seeds.get(fam, seeds.get("default"))[split][: count if count is not None else None]
        if fam not in ld.model.families:
            raise BenchmarkError(f"--family: {ld.source} has no family {fam!r}; expected one of "
                                 f"{', '.join(ld.model.families)}")  # fmt: skip
        tb = ld.model.families[fam].environment.turbulence
        if plant == "analytic" and tb is not None and tb.probability > 0:
            skipped += [Skipped(law.table_label, fam, "Dryden turbulence needs the JSBSim plant") for law in laws]
            continue
        draws = {seed: draw_scenario(ld, fam, seed, plant=plant) for seed in chosen}  # once for every law
        for law in laws:
            ctrl: dict[str, Any] = {"name": law.controller}
            if law.gains:
                ctrl["gains"] = {law.controller: law.gains}
            for seed in chosen:
                d0 = draws[seed]
                where = f"{ld.source}: family {fam}, seed {seed}"
                d = Draw(d0.family, d0.seed, with_controller(d0.data, ctrl, where), d0.redraws)
                text = d.yaml()
                key = hashlib.sha256(f"{plant}\n{law.id}\n{text}".encode()).hexdigest()
                params = {"law": law.label, "law_id": law.id, "tuned": law.tuned, "family": fam, "split": split,
                          "draw_seed": seed, "redraws": d.redraws}  # fmt: skip
                spec = RunSpec(index, d.data["seed"], text, key, plant, law.controller, params, where)
                per_family.setdefault(fam, []).append(spec)
                index += 1
    # flown round-robin over the families, so that a benchmark stopped part-way has every family's first draws
    queues = list(per_family.values())
    for k in range(max((len(q) for q in queues), default=0)):
        out += [q[k] for q in queues if k < len(q)]
    return out, skipped


@dataclass
class BenchmarkRun:
    rows: list[dict[str, Any]]
    skipped: list[Skipped]
    flown: int
    wall_s: float
    out: Path


def run_benchmark(
    out: str | Path,
    laws: list[Law] | None = None,
    families: list[str] | None = None,
    plant: str = "jsbsim",
    split: str = "train",
    engine: str = "local",
    workers: int | None = None,
    address: str | None = None,
    count: int | None = None,
    aircraft: str = "aerosonde",
    progress: bool = True,
    dist: LoadedDistribution | None = None,
) -> BenchmarkRun:
    """Fly (or resume) the benchmark into ``out``; returns every row of the requested runs. ``dist``:
    the distribution file (default: the aircraft's shipped one)."""
    from tqdm import tqdm

    if split not in SPLITS:
        raise BenchmarkError(f"--split: expected one of {', '.join(SPLITS)}, got {split!r}")
    if engine not in ("local", "ray"):
        raise BenchmarkError(f"--engine: expected local or ray, got {engine!r}")
    ld = dist if dist is not None else distribution(aircraft)
    laws = laws if laws is not None else default_laws(ld.model.aircraft, nominal_of(ld))
    families = families or list(ld.model.families)
    todo_specs, skipped = specs(ld, laws, families, plant, split, count)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    done = {r["key"]: r for r in read_rows(out / JSONL) if r.get("reason") not in NOT_DONE}
    todo = [s for s in todo_specs if s.key not in done]
    if engine == "local" and workers is None:
        workers = os.cpu_count() or 1
    bar = tqdm(total=len(todo_specs), initial=len(todo_specs) - len(todo), unit="run", disable=not progress or None,
               file=sys.stderr)  # fmt: skip
    t0 = time.perf_counter()
    with (out / JSONL).open("a") as jf:

        def on_row(row: dict[str, Any]) -> None:
            row = _clean(row)
            jf.write(json.dumps(row, default=str, allow_nan=False) + "\n")
            jf.flush()
            done[row["key"]] = row
            bar.update(1)

        try:
            if todo:
                run_on_engine(todo, engine, workers, address, on_row)
        finally:
            bar.close()
    wall = time.perf_counter() - t0
    rows = [done[s.key] for s in todo_specs if s.key in done]
    nominal = {"nominal_aircraft": nominal_of(ld)} if ld.model.nominal_aircraft else {}
    manifest = {"aircraft": ld.model.aircraft, **nominal, "distribution": ld.source,
                "distribution_sha256": ld.sha256, "plant": plant, "split": split, "engine": engine,
                "workers": workers, "families": families, "laws": [law.label for law in laws],
                "runs": len(todo_specs), "flown_last_invocation": len(todo),
                "wall_s_last_invocation": wall}  # fmt: skip
    (out / "benchmark-manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    return BenchmarkRun(rows, skipped, len(todo), wall, out)


# -- summary ---------------------------------------------------------------------------------------


def wilson(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of k successes in n trials (95 % by default); (0, 1) for n = 0."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    den = 1.0 + z * z / n
    mid = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return max(0.0, mid - half), min(1.0, mid + half)


def _median(xs: list[float]) -> float | None:
    return statistics.median(xs) if xs else None


def run_metrics(row: dict[str, Any]) -> dict[str, Any]:
    """One row's benchmark quantities: success, breach (state, time), the settling times (s) of the
    (UAV, channel) pairs that settled (the largest over each channel's steps, flightsim.analysis.metrics)
    and how many pairs there are, the largest RMSE over UAVs of V (m/s) and of any attitude channel
    (deg), the surface effort summed over UAVs (rad^2 s)."""
    n = int(row.get("uavs") or 0)
    m = _BREACH.search(row.get("message") or "")
    breach = (m.group(1), float(m.group(2))) if row.get("reason") == "constraint_breached" and m else None
    settle, v_rmse, att_rmse, effort, channels = [], [], [], 0.0, 0
    for i in range(1, n + 1):
        for ch in ("V", "phi", "theta", "psi"):
            if f"uav{i}.{ch}.settling_time_s" in row:
                channels += 1
                st = row[f"uav{i}.{ch}.settling_time_s"]
                if st is not None:
                    settle.append(st)
            r = row.get(f"uav{i}.{ch}.rmse")
            if r is not None:
                (v_rmse if ch == "V" else att_rmse).append(r if ch == "V" else math.degrees(r))
        effort += sum(row.get(f"uav{i}.effort.{k}") or 0.0 for k in ("aileron", "elevator", "rudder"))
    return {
        "ok": bool(row.get("ok")),
        "error": row.get("reason") == "error",
        "breach": breach,
        "settling_s": settle,
        "channels": channels,
        "V_rmse_mps": max(v_rmse) if v_rmse else None,
        "att_rmse_deg": max(att_rmse) if att_rmse else None,
        "effort_rad2s": effort if n else None,
    }


def summarise(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per (law, plant, family), in the order first seen: see the module docstring."""
    groups: dict[tuple[str, str, str], list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r["param.law"], r["plant"], r["param.family"]), []).append(r)
    out = []
    for (law, plant, fam), rs in groups.items():
        ms = [run_metrics(r) for r in rs]
        n, k = len(rs), sum(m["ok"] for m in ms)
        lo, hi = wilson(k, n)
        breaches = [m["breach"] for m in ms if m["breach"]]
        states: dict[str, int] = {}
        for s, _ in breaches:
            states[s] = states.get(s, 0) + 1
        finished = [m for m in ms if m["ok"]]
        seeds = sorted(int(r["param.draw_seed"]) for r in rs)
        out.append({
            "law": law, "tuned": bool(rs[0].get("param.tuned")), "plant": plant, "family": fam,
            "split": rs[0].get("param.split"), "seeds": [seeds[0], seeds[-1]] if seeds else [], "runs": n,
            "successes": k, "success_rate": k / n if n else None, "wilson95": [lo, hi],
            "errors": sum(m["error"] for m in ms),
            "error_examples": sorted({(r.get("message") or "")[:160] for r in rs if r.get("reason") == "error"})[:3],
            "other_ends": sorted({r["reason"] for r in rs if r["reason"] not in ("finished", "constraint_breached",
                                                                                   "error")}),
            "breaches": len(breaches), "breach_states": dict(sorted(states.items(), key=lambda kv: -kv[1])),
            "first_breach_median_s": _median([t for _, t in breaches]),
            "channels_settled": [sum(len(m["settling_s"]) for m in finished), sum(m["channels"] for m in finished)],
            "settling_median_s": _median([x for m in finished for x in m["settling_s"]]),
            "V_rmse_median_mps": _median([m["V_rmse_mps"] for m in finished if m["V_rmse_mps"] is not None]),
            "att_rmse_median_deg": _median([m["att_rmse_deg"] for m in finished if m["att_rmse_deg"] is not None]),
            "effort_median_rad2s": _median([m["effort_rad2s"] for m in finished if m["effort_rad2s"] is not None]),
            "redraws": sum(int(r.get("param.redraws") or 0) for r in rs),
            "wall_s_mean": statistics.fmean(r.get("wall_s") or 0.0 for r in rs),
            "cpu_s_mean": statistics.fmean(cpu) if (cpu := [r["cpu_s"] for r in rs if r.get("cpu_s")]) else None,
            "cpu_s_runs": len(cpu),
        })  # fmt: skip
    return out


def _f(x: Any, nd: int = 2) -> str:
    return "-" if x is None else f"{x:.{nd}f}"


def render(summary: list[dict[str, Any]], skipped: list[Skipped], manifest: dict[str, Any]) -> str:
    """The Markdown table (every row says its split and seeds)."""
    nominal = f" (the controllers' model: {manifest['nominal_aircraft']})" if manifest.get("nominal_aircraft") else ""
    L = [BEGIN, "", f"Aircraft {manifest.get('aircraft')}{nominal}, plant {manifest.get('plant')}, split "
         f"**{manifest.get('split')}** (seeds per family in the table), distribution "
         f"`{Path(str(manifest.get('distribution'))).name}` (sha256 {str(manifest.get('distribution_sha256'))[:12]}). "
         "Success: finished with every constrained state inside its bound for the whole run; interval: Wilson 95 %. "
         "Medians over the successful runs. \"untuned\": gains not chosen by this protocol. CPU s per run: the mean "
         "CPU time of a run's worker process (a machine-load-independent cost; '-' where a row has none).", "",
         "| law | family | seeds | success | 95 % interval | errors | breaches (median first, s; states) | "
         "settling median (s; channels settled) | V RMSE (m/s) | attitude RMSE (deg) | effort (rad^2 s) | redraws | "
         "CPU s per run |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for s in summary:
        label = s["law"] + ("" if s["tuned"] else " (untuned)")
        st = ", ".join(f"{k} {v}" for k, v in s["breach_states"].items())
        L.append(
            f"| {label} | {s['family']} | {s['split']} {s['seeds'][0]}-{s['seeds'][-1]} | {s['successes']}/{s['runs']} "
            f"({100 * s['success_rate']:.0f} %) | {100 * s['wilson95'][0]:.0f}-{100 * s['wilson95'][1]:.0f} % | "
            f"{s['errors']} | {s['breaches']} ({_f(s['first_breach_median_s'])}; {st or '-'}) | "
            f"{_f(s['settling_median_s'])} ({s['channels_settled'][0]}/{s['channels_settled'][1]}) | "
            f"{_f(s['V_rmse_median_mps'], 3)} | "
            f"{_f(s['att_rmse_median_deg'], 3)} | {_f(s['effort_median_rad2s'], 4)} | {s['redraws']} | "
            f"{_f(s.get('cpu_s_mean'), 2)} |"
        )
    for sk in skipped:
        L.append(f"| {sk.law} | {sk.family} | - | not flown: {sk.reason} | | | | | | | | | |")
    L += ["", END]
    return "\n".join(L)


def figure(summary: list[dict[str, Any]], path: Path) -> Path:
    """Success rate per law and family with the Wilson 95 % intervals (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fams = list(dict.fromkeys(s["family"] for s in summary))
    laws = list(dict.fromkeys(s["law"] for s in summary))
    fig, ax = plt.subplots(figsize=(max(6.0, 1.4 * len(fams)), 4.2), layout="constrained")
    width = 0.8 / max(len(laws), 1)
    by = {(s["law"], s["family"]): s for s in summary}
    for j, law in enumerate(laws):
        xs, ys, lo, hi = [], [], [], []
        for i, fam in enumerate(fams):
            s = by.get((law, fam))
            if s is None:
                continue
            xs.append(i - 0.4 + width * (j + 0.5))
            ys.append(s["success_rate"])
            lo.append(max(0.0, s["success_rate"] - s["wilson95"][0]))  # (k = 0: the bound is 0 up to rounding)
            hi.append(max(0.0, s["wilson95"][1] - s["success_rate"]))
        tuned = next(s["tuned"] for s in summary if s["law"] == law)
        ax.bar(xs, ys, width * 0.9, yerr=[lo, hi], capsize=2, label=law + ("" if tuned else " (untuned)"))
    ax.set_xticks(range(len(fams)), fams, rotation=20, ha="right")
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate (Wilson 95 % interval)")
    split = summary[0]["split"] if summary else "?"
    ax.set_title(f"benchmark, split {split}, plant {summary[0]['plant'] if summary else '?'}")
    fig.legend(loc="outside lower center", ncols=min(3, max(len(laws), 1)), fontsize=8)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def doc_block(text: str) -> str:
    a, b = text.find(BEGIN), text.find(END)
    if a < 0 or b < a:
        raise ValueError(f"{BENCHMARK_MD}: no block between {BEGIN!r} and {END!r}")
    return text[a : b + len(END)]


def write_outputs(res: BenchmarkRun, manifest: dict[str, Any], publish: bool) -> tuple[str, list[dict[str, Any]]]:
    """``DIR/benchmark.md``, ``DIR/benchmark.json`` and ``DIR/benchmark_success.png``; with ``publish``
    also flightsim/data/benchmark.json, docs/benchmark.md's block and docs/figures/benchmark_success.png."""
    summary = summarise(res.rows)
    block = render(summary, res.skipped, manifest)
    data = {"manifest": manifest, "summary": summary, "skipped": [vars(s) for s in res.skipped]}
    text = json.dumps(_clean(data), indent=1) + "\n"
    (res.out / "benchmark.md").write_text(block + "\n")
    (res.out / "benchmark.json").write_text(text)
    if summary:
        figure(summary, res.out / "benchmark_success.png")
    if publish:
        BENCHMARK_JSON.write_text(text)
        doc = BENCHMARK_MD.read_text()
        BENCHMARK_MD.write_text(doc.replace(doc_block(doc), block))
        if summary:
            figure(summary, FIGURE)
    return block, summary


def write_scenarios(
    folder: Path, laws: list[Law], families: list[str] | None, plant: str, split: str, count: int | None,
    ld: LoadedDistribution,
) -> int:  # fmt: skip
    """Every run's scenario as a file ``<family>-<seed>-<law id>.yaml`` in ``folder`` (``flightsim run``
    flies it exactly as the benchmark does: the same text)."""
    folder.mkdir(parents=True, exist_ok=True)
    todo, skipped = specs(ld, laws, families or list(ld.model.families), plant, split, count)
    for s in todo:
        p = s.params
        (folder / f"{p['family']}-{p['draw_seed']}-{p['law_id']}.yaml").write_text(s.scenario_text)
    for sk in skipped:
        print(f"{sk.family}: not written for {sk.law}: {sk.reason}", file=sys.stderr)
    print(f"{len(todo)} scenarios in {folder}")
    return 0


# -- the CI gate -----------------------------------------------------------------------------------

CI_THRESHOLDS = data_file("benchmark_thresholds.yaml")
#: The law the CI gate flies.
CI_LAW = "ftc-extended"


def ci_plant(ld: LoadedDistribution, family: str) -> str:
    """The plant the CI gate flies a family on: JSBSim where the family draws turbulence (the
    analytic plant has none), the analytic plant otherwise."""
    tb = ld.model.families[family].environment.turbulence
    return "jsbsim" if tb is not None and tb.probability > 0 else "analytic"


def fly_ci(out: Path, workers: int = 2, progress: bool = False, aircraft: str = "aerosonde") -> list[dict[str, Any]]:
    """Fly (or resume, in ``out/<plant>/``) the ci seeds of every family with :data:`CI_LAW`; the rows."""
    ld = distribution(aircraft)
    laws = laws_for([CI_LAW], aircraft, nominal_of(ld))
    rows: list[dict[str, Any]] = []
    for plant in ("analytic", "jsbsim"):
        fams = [f for f in ld.model.families if ci_plant(ld, f) == plant]
        if fams:
            res = run_benchmark(out / plant, laws, fams, plant=plant, split="ci", workers=workers, progress=progress,
                                aircraft=aircraft, dist=ld)  # fmt: skip
            rows += res.rows
    return rows


def write_thresholds(rows: list[dict[str, Any]], path: Path = CI_THRESHOLDS) -> str:
    """The CI thresholds file from the CI gate's rows: per family the plant, the runs and the successes
    measured now (the threshold a later change must not fall below)."""
    import subprocess

    try:
        commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True, check=True).stdout.strip()  # fmt: skip
    except (OSError, subprocess.CalledProcessError):
        commit = "unknown"
    fams = {s["family"]: s for s in summarise(rows)}
    lines = ["# The benchmark's CI gate (tests/test_benchmark_ci.py, docs/benchmark.md): the shipped law on the ci",
             "# seeds of every family must succeed at least min_successes times. Measured, not wished: written by",
             "#   python -m flightsim.studies.benchmark --set-ci-thresholds",
             f"# at commit {commit} (the law as it was there); a change that raises a count may raise its threshold.",
             f"law: {CI_LAW}", "families:"]  # fmt: skip
    for fam, s in fams.items():
        lines.append(f"  {fam}: {{plant: {s['plant']}, runs: {s['runs']}, min_successes: {s['successes']}}}")
    text = "\n".join(lines) + "\n"
    path.write_text(text)
    return text


def add_arguments(ap: argparse.ArgumentParser) -> None:
    """The options of ``flightsim benchmark`` and ``python -m flightsim.studies.benchmark``."""
    ap.add_argument("--controllers", help="comma-separated laws (ids of the default list) or controller names")
    ap.add_argument("--family", help="comma-separated families (default: every family of the distribution file)")
    ap.add_argument("--plant", default="jsbsim", choices=("jsbsim", "analytic"))
    ap.add_argument("--engine", default="local", choices=("local", "ray"))
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--address", default=None, help="a Ray cluster to join (--engine ray)")
    ap.add_argument("--split", default="train", choices=SPLITS)
    ap.add_argument("--count", type=int, default=None, help="only the first N seeds of the split per family")
    ap.add_argument("--aircraft", default="aerosonde")
    ap.add_argument(
        "--distribution",
        default=None,
        help="a distribution file (default: the aircraft's flightsim/data/distributions/<aircraft>.yaml)",
    )
    ap.add_argument("-o", "--out", default=None, help="output folder (default logs/benchmark/<split>-<plant>/)")
    ap.add_argument(
        "--publish",
        action="store_true",
        help="also write flightsim/data/benchmark.json, docs/benchmark.md's table and its figure",
    )
    ap.add_argument(
        "--write-scenarios",
        action="store_true",
        help="write every drawn scenario as a scenario file to DIR/scenarios/ and fly nothing",
    )
    ap.add_argument(
        "--set-ci-thresholds",
        action="store_true",
        help="fly the CI gate's runs (ci seeds, the shipped law) and write flightsim/data/"
        "benchmark_thresholds.yaml from the successes measured (into -o DIR, default logs/benchmark/ci-gate/)",
    )
    ap.add_argument("-q", "--quiet", action="store_true")


def run_from_args(a: argparse.Namespace) -> int:
    if a.publish and not BENCHMARK_MD.is_file():
        raise BenchmarkError(f"--publish: {BENCHMARK_MD} does not exist: the published table is rewritten in a "
                             "source checkout (pip install -e .)")  # fmt: skip
    if a.set_ci_thresholds:
        print(write_thresholds(fly_ci(Path(a.out or "logs/benchmark/ci-gate"), a.workers or 2, not a.quiet)), end="")
        return 0
    names = [x.strip() for x in a.controllers.split(",")] if a.controllers else None
    fams = [x.strip() for x in a.family.split(",")] if a.family else None
    out = Path(a.out or f"logs/benchmark/{a.split}-{a.plant}")
    try:
        ld = load_distribution(a.distribution) if a.distribution else distribution(a.aircraft)
        aircraft = ld.model.aircraft
        laws = laws_for(names, aircraft, nominal_of(ld))
        if a.write_scenarios:
            return write_scenarios(out / "scenarios", laws, fams, a.plant, a.split, a.count, ld)
        res = run_benchmark(out, laws, fams, a.plant, a.split, a.engine, a.workers, a.address, a.count, aircraft,
                            progress=not a.quiet, dist=ld)  # fmt: skip
    except DistributionError as e:
        raise BenchmarkError(str(e)) from None
    manifest = json.loads((out / "benchmark-manifest.json").read_text())
    block, _ = write_outputs(res, manifest, a.publish)
    print(block)
    print(f"{len(res.rows)} runs ({res.flown} flown now, {res.wall_s:.1f} s wall) in {out}", file=sys.stderr)
    return 0


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Register ``flightsim benchmark`` on a CLI's subparsers."""
    b = subparsers.add_parser("benchmark", help="score laws on scenarios drawn from distributions (docs/benchmark.md)")
    add_arguments(b)
    b.set_defaults(func=run_from_args)
    return b


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_arguments(ap)
    try:
        sys.exit(run_from_args(ap.parse_args(argv)))
    except FlightsimError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
