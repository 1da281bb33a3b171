"""The loop's Python calls (cProfile) over a short run: a deterministic measure of the loop's cost
that the machine's load does not move (docs/performance.md, issue 19).

    python -m flightsim.studies.loop_calls [scenario] [plant] [seconds] [--time N]

Flies ``scenario`` (default the paper's Task 1) cut to ``seconds`` (default 2) on ``plant`` (default
jsbsim) into a NullSink, once to warm up (numba's cache, JSBSim's first load), then once under
cProfile, and prints the ticks and the number of calls. With ``--time N`` it times N plain runs
instead (wall seconds each, ``time.perf_counter``): run two versions at once, one per core
(``taskset -c 0`` / ``taskset -c 1``, then swapped), so that both see the same machine.
"""

from __future__ import annotations

import cProfile
import pstats
import re
import sys
import time

import yaml

from flightsim.log.sink import NullSink
from flightsim.resources import shipped_dir
from flightsim.scenario import LoadedScenario, parse_scenario
from flightsim.sim import Simulation


def _loaded(name: str, seconds: float) -> LoadedScenario:
    src = shipped_dir("scenarios") / name
    text = re.sub(r"(?m)^duration_s: .*$", f"duration_s: {seconds}", src.read_text())
    return LoadedScenario(parse_scenario(yaml.safe_load(text), str(src)), src, text)


def loop_calls(name: str = "paper_task1_penetration.yaml", plant: str = "jsbsim", seconds: float = 2.0) -> tuple:
    """(ticks, Python calls) of ``Simulation.run`` over ``seconds`` of scenario ``name``."""
    loaded = _loaded(name, seconds)
    Simulation(loaded, NullSink(), plant=plant).run()  # warm-up
    sim = Simulation(loaded, NullSink(), plant=plant)
    prof = cProfile.Profile()
    prof.enable()
    res = sim.run()
    prof.disable()
    return res.ticks, pstats.Stats(prof).total_calls


def loop_time(
    name: str = "paper_task1_penetration.yaml", plant: str = "jsbsim", seconds: float = 18.0, repeats: int = 5
) -> list[float]:
    """Wall seconds of ``repeats`` runs of ``Simulation.run`` into a NullSink (after one warm-up)."""
    loaded = _loaded(name, seconds)
    Simulation(loaded, NullSink(), plant=plant).run()  # warm-up
    out = []
    for _ in range(repeats):
        sim = Simulation(loaded, NullSink(), plant=plant)
        t0 = time.perf_counter()
        sim.run()
        out.append(time.perf_counter() - t0)
    return out


if __name__ == "__main__":
    args = sys.argv[1:]
    if "--time" in args:
        k = args.index("--time")
        n, args = int(args[k + 1]), args[:k] + args[k + 2 :]
        ts = loop_time(*(args[:2]), *(float(a) for a in args[2:3]), repeats=n)
        print(" ".join(f"{t:.4f}" for t in ts))
    else:
        ticks, calls = loop_calls(*(args[:2]), *(float(a) for a in args[2:3]))
        print(f"ticks {ticks} calls {calls}")
