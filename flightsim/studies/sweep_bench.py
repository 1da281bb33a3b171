"""Sweep throughput: runs per minute with 1 and 2 workers, local process pool and Ray.

The same small sweep each time (``--runs`` runs of the fixed-time base scenario on JSBSim with
fixed-time-ftc, ``--duration`` s of sim time each, random initial errors), into a fresh temporary
folder. Wall time is measured around :func:`flightsim.campaigns.runner.run_sweep`, so it includes
starting the pool's worker processes (local) or Ray's workers; Ray itself is started before the
timer (its start-up, several seconds, is reported on its own as ``ray_init_s``).

    python -m flightsim.studies.sweep_bench [--runs 8] [--duration 5] [--json]
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import platform
import tempfile
import time
from pathlib import Path

import yaml

from flightsim.campaigns.runner import run_sweep
from flightsim.campaigns.spec import load_sweep
from flightsim.resources import shipped_dir

SWEEP = shipped_dir("sweeps") / "fixed_time_initial_error.yaml"


def bench(runs: int, duration_s: float, workers: tuple[int, ...] = (1, 2), engines: tuple[str, ...] = ("local", "ray")):
    """Rows ``{engine, workers, runs, wall_s, runs_per_min}`` and the Ray start-up time (s)."""
    data = yaml.safe_load(SWEEP.read_text())
    data["samples"]["count"] = runs
    data["set"] = {"duration_s": duration_s}
    data["keep_logs"] = "none"
    data["base"] = str((SWEEP.parent / data["base"]).resolve())
    out: dict = {"rows": [], "ray_init_s": None}
    with tempfile.TemporaryDirectory() as tmp:
        p = Path(tmp) / "bench.yaml"
        p.write_text(yaml.safe_dump(data, sort_keys=False))
        ls = load_sweep(p)
        for engine in engines:
            for n in workers:
                if engine == "ray":
                    import ray

                    t = time.perf_counter()
                    ray.init(num_cpus=n, include_dashboard=False, log_to_driver=False)
                    out["ray_init_s"] = max(out["ray_init_s"] or 0.0, time.perf_counter() - t)
                try:
                    t = time.perf_counter()
                    res = run_sweep(ls, Path(tmp) / f"{engine}-{n}", engine=engine, workers=n, progress=False)
                    wall = time.perf_counter() - t
                finally:
                    if engine == "ray":
                        ray.shutdown()
                assert res.flown == runs
                out["rows"].append(
                    {"engine": engine, "workers": n, "runs": runs, "wall_s": wall, "runs_per_min": 60.0 * runs / wall}
                )
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=8)
    ap.add_argument("--duration", type=float, default=5.0, help="sim time per run (s)")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--engines", default="local,ray", help="comma-separated: local, ray (default both)")
    a = ap.parse_args()
    engines = tuple(e.strip() for e in a.engines.split(",") if e.strip())
    if any(e not in ("local", "ray") for e in engines):
        ap.error(f"--engines: expected local and/or ray, got {a.engines!r}")
    if "ray" in engines and importlib.util.find_spec("ray") is None:
        ap.error('--engines: ray is not installed (pip install "flightsim[ray]", or --engines local)')
    res = bench(a.runs, a.duration, engines=engines)
    res.update(cpu_count=os.cpu_count(), load_before=os.getloadavg(), python=platform.python_version())
    if a.json:
        print(json.dumps(res, indent=1))
        return
    print(f"{a.runs} runs of {a.duration:g} s (1 UAV, JSBSim, fixed-time-ftc); {os.cpu_count()} cores")
    print("| engine | workers | wall (s) | runs per minute |")
    print("|---|---|---|---|")
    for r in res["rows"]:
        print(f"| {r['engine']} | {r['workers']} | {r['wall_s']:.1f} | {r['runs_per_min']:.1f} |")
    if res["ray_init_s"] is not None:
        print(f"ray.init: {res['ray_init_s']:.1f} s (not in the wall times)")


if __name__ == "__main__":
    main()
