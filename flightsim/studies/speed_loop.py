"""The speed loop's steady error (issue 26, item 4): mean V - V_r over the last 3 s of each reference
segment, per UAV, on JSBSim, for the shipped scenarios' controllers as committed.

    python -m flightsim.studies.speed_loop            # fly and print
    python -m flightsim.studies.speed_loop --write    # and write flightsim/data/speed_loop.json

docs/controller.md ("Issue 26", speed loop) quotes the JSON inline (flightsim.studies.quotes);
tests/test_speed_loop.py holds the JSON to the target (|error| <= 0.2 m/s) and flies the c172p's
first segment again against its row.
"""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from flightsim.resources import data_file, shipped_dir

SPEED_LOOP_JSON = data_file("speed_loop.json")
SCENARIOS = ("c172p_turn_climb.yaml", "paper_task1_penetration.yaml", "paper_task2_turn_climb.yaml")
WINDOW_S = 3.0
TARGET_MPS = 0.2


def windows(data: dict[str, Any], duration_s: float | None = None) -> list[tuple[float, float]]:
    """The last WINDOW_S seconds of each reference segment of a scenario's data, (start, end) in s."""
    end = float(duration_s if duration_s is not None else data["duration_s"])
    starts = [float(s["start_s"]) for s in data["reference"]["segments"]]
    ends = [s for s in starts[1:] if s < end] + [end]
    return [(b - WINDOW_S, b) for b in ends[: len(ends)]]


def steady_errors(records: dict[str, list], wins: list[tuple[float, float]]) -> dict[str, list[float]]:
    """Per UAV (a str from 1), the mean of V - V_r (m/s) over each window, from a run's records (MemorySink)."""
    out = {}
    u = 1
    while f"/uav{u}/state" in records:
        st = {round(r["t"], 6): r["V"] for _, r in records[f"/uav{u}/state"]}
        rf = {round(r["t"], 6): r["V"] for _, r in records[f"/uav{u}/reference"]}
        t = np.array(sorted(set(st) & set(rf)))
        e = np.array([st[x] - rf[x] for x in t])
        out[str(u)] = [float(np.mean(e[(t >= a - 1e-9) & (t <= b + 1e-9)])) for a, b in wins]
        u += 1
    return out


#: the speed additions; ``before``: the scenario's controller without them (the law shipped until issue 26)
SPEED_ADDITIONS = ("speed_feedforward", "speed_integral_gain", "speed_proportional_gain")


def fly(name: str, duration_s: float | None = None, before: bool = False) -> dict[str, Any]:
    """Fly the shipped scenario ``name`` on JSBSim (``duration_s``: only its first seconds)."""
    import yaml

    from flightsim.studies.common import fly as fly_data

    data = yaml.safe_load((shipped_dir("scenarios") / name).read_text())
    data["plant"] = "jsbsim"
    if before:
        g = data["controller"]["gains"]["fixed-time-ftc"]
        for k in SPEED_ADDITIONS:
            g.pop(k, None)
    if duration_s is not None:
        data["duration_s"] = duration_s
    wins = windows(data)
    res, sink = fly_data(data, "jsbsim")
    errs = steady_errors(sink.records, wins)
    worst = max(abs(x) for v in errs.values() for x in v)
    return {
        "windows_s": [list(w) for w in wins],
        "mean_error_mps": errs,
        "worst_abs_mps": worst,
        "outcome": str(res.reason),
    }


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m flightsim.studies.speed_loop", description=__doc__.split("\n\n")[0])
    ap.add_argument("--write", action="store_true")
    a = ap.parse_args(argv)
    d: dict[str, Any] = {"plant": "jsbsim", "window_s": WINDOW_S, "target_mps": TARGET_MPS, "runs": {}}
    d["before"] = {}
    for name in SCENARIOS:
        for key, before in (("runs", False), ("before", True)):
            r = d[key][name.removesuffix(".yaml")] = fly(name, before=before)
            print(f"{name} ({'without' if before else 'with'} the speed additions): {r['outcome']}, worst |V - V_r| "
                  f"{r['worst_abs_mps']:.3f} m/s;",
                  " | ".join(" ".join(f"{x:+.2f}" for x in v) for v in r["mean_error_mps"].values()))  # fmt: skip
    if a.write:
        SPEED_LOOP_JSON.write_text(json.dumps(d, indent=1) + "\n")


if __name__ == "__main__":
    main()
