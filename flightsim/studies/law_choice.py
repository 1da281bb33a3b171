"""Issue 26's choice of the shipped law, flown through the benchmark's protocol (train seeds only).

The candidate laws are the shipped Aerosonde gain set (flightsim/data/shipped_gains.yaml) and the
same set with one change each (:data:`CANDIDATES`); every candidate flies the same train draws of
the same families on JSBSim (flightsim.studies.benchmark.run_benchmark, resumable), and the table
says which seeds it used. Test seeds are never flown here.

    python -m flightsim.studies.law_choice [--count 20] [-o DIR] [--workers N]   # fly (or resume), print
    python -m flightsim.studies.law_choice --write                                # and write the JSON + block

``--write`` writes ``flightsim/data/law_choice.json`` and the generated block ``law_choice`` of
docs/controller.md (section "Issue 26"); tests/test_law_choice.py holds the block to the JSON.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from flightsim.resources import data_file
from flightsim.studies import quotes as Q
from flightsim.studies.benchmark import BenchmarkRun, Law, run_benchmark, shipped_gains, summarise

LAW_CHOICE_JSON = data_file("law_choice.json")
CONTROLLER_MD = Q.ROOT / "docs" / "controller.md"
BLOCK = "law_choice"
COMMAND = "python -m flightsim.studies.law_choice --write"
FAMILIES = ("benign", "initial-state-stress", "faults-within-proof", "turbulence", "uncertainty", "scale")
#: id -> (label, the change to the shipped gains: a key set to None is removed)
_NO_SPEED = {"speed_feedforward": None, "speed_integral_gain": None, "speed_proportional_gain": None}
CANDIDATES: dict[str, tuple[str, dict[str, Any]]] = {
    "ftc-extended": ("before issue 26", {"rate_command_cap_max": None, **_NO_SPEED}),
    "c60": ("ceiling 0.6", dict(_NO_SPEED)),
    "c60s": ("ceiling 0.6 + speed FF, P, I (shipped)", {}),
}


#: train seeds per family for a candidate (default: --count)
COUNTS: dict[str, int] = {}


def laws() -> list[Law]:
    """The candidates as benchmark laws (the shipped Aerosonde set with each change)."""
    base = shipped_gains("aerosonde")["fixed-time-ftc"]
    out = []
    for lid, (label, change) in CANDIDATES.items():
        g = {k: v for k, v in base.items() if not (k in change and change[k] is None)}
        g.update({k: v for k, v in change.items() if v is not None})
        out.append(Law(lid, label, "fixed-time-ftc", g, False))
    return out


def measure(out: Path, count: int, workers: int | None = None) -> dict[str, Any]:
    """Fly (or resume) every candidate on the first ``count`` train seeds of :data:`FAMILIES`."""
    res = BenchmarkRun([], [], 0, 0.0, out)
    for law in laws():
        n = min(count, COUNTS.get(law.id, count))
        one = run_benchmark(out, laws=[law], families=list(FAMILIES), plant="jsbsim", split="train", count=n,
                            workers=workers, progress=False)  # fmt: skip
        res.rows.extend(one.rows)
    # rows flown before under another label keep their key (plant, law id, scenario text): label them by id
    res.rows[:] = [{**r, "param.law": CANDIDATES[r["param.law_id"]][0]} for r in res.rows]
    rows = []
    ok = [r for r in res.rows if r["ok"]]
    for s in summarise(res.rows):
        fails = [r for r in res.rows if r["param.law"] == s["law"] and r["param.family"] == s["family"]
                 and not r["ok"]]  # fmt: skip
        lo, hi = s["wilson95"]
        rows.append({"law": s["law"], "family": s["family"], "runs": s["runs"], "successes": s["successes"],
                     "wilson_lo": lo, "wilson_hi": hi, "seeds": "-".join(str(x) for x in s["seeds"]),
                     "failures": [f"seed {r['param.draw_seed']}: {r['message'].split(': ', 1)[-1]}" for r in fails],
                     "min_margin_ok": min((r["min_margin"] for r in ok if r["param.law"] == s["law"]
                                           and r["param.family"] == s["family"]), default=None)})  # fmt: skip
    return {"split": "train", "plant": "jsbsim", "aircraft": "aerosonde", "count": count, "rows": rows,
            "candidates": {CANDIDATES[k][0]: CANDIDATES[k][1] for k in CANDIDATES}}  # fmt: skip


def render(d: dict[str, Any]) -> str:
    """The table of docs/controller.md: per family, each candidate's successes and its worst case."""
    labels = [c[0] for c in CANDIDATES.values()]
    L = [Q.begin_marker(BLOCK, COMMAND, "flightsim/data/law_choice.json"),
         "JSBSim, the Aerosonde, train seeds only (the first N of each family's train set, the seeds in each row; "
         "no test seed), successes with the Wilson 95 % interval, the smallest margin of a finished run, each failure:",
         "", "| family | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]  # fmt: skip
    by = {(r["family"], r["law"]): r for r in d["rows"]}
    for fam in FAMILIES:
        cells = []
        for lab in labels:
            r = by.get((fam, lab))
            if r is None:
                cells.append("not flown")
                continue
            lo, hi = 100 * r["wilson_lo"], 100 * r["wilson_hi"]
            c = f"seeds {r['seeds']}: {r['successes']}/{r['runs']} ({lo:.0f}-{hi:.0f} %)"
            if r["min_margin_ok"] is not None:
                c += f", margin >= {r['min_margin_ok']:.2f}"
            if r["failures"]:
                c += "; " + "; ".join(r["failures"])
            cells.append(c)
        L.append(f"| {fam} | " + " | ".join(cells) + " |")
    return "\n".join(L + [Q.end_marker(BLOCK)])


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m flightsim.studies.law_choice", description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=20)
    ap.add_argument("-o", "--out", default="logs/benchmark/law-choice")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--write", action="store_true")
    ap.add_argument("--render-only", action="store_true")
    a = ap.parse_args(argv)
    if a.render_only:
        Q.replace_block(CONTROLLER_MD, BLOCK, render(json.loads(LAW_CHOICE_JSON.read_text())))
        return
    d = measure(Path(a.out), a.count, a.workers)
    print(render(d))
    if a.write:
        LAW_CHOICE_JSON.write_text(json.dumps(d, indent=1) + "\n")
        Q.replace_block(CONTROLLER_MD, BLOCK, render(d))


if __name__ == "__main__":
    main()
