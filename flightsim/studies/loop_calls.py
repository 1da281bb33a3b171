"""The loop's Python calls (cProfile) over a short run: a deterministic measure of the loop's cost
that the machine's load does not move (docs/performance.md, issue 19).

    python -m flightsim.studies.loop_calls [scenario] [plant] [seconds]

Flies ``scenario`` (default the paper's Task 1) cut to ``seconds`` (default 2) on ``plant`` (default
jsbsim) into a NullSink, once to warm up (numba's cache, JSBSim's first load), then once under
cProfile, and prints the ticks and the number of calls.
"""

from __future__ import annotations

import cProfile
import pstats
import re
import sys

import yaml

from flightsim.log.sink import NullSink
from flightsim.resources import shipped_dir
from flightsim.scenario import LoadedScenario, parse_scenario
from flightsim.sim import Simulation


def loop_calls(name: str = "paper_task1_penetration.yaml", plant: str = "jsbsim", seconds: float = 2.0) -> tuple:
    """(ticks, Python calls) of ``Simulation.run`` over ``seconds`` of scenario ``name``."""
    src = shipped_dir("scenarios") / name
    text = re.sub(r"(?m)^duration_s: .*$", f"duration_s: {seconds}", src.read_text())
    loaded = LoadedScenario(parse_scenario(yaml.safe_load(text), str(src)), src, text)
    Simulation(loaded, NullSink(), plant=plant).run()  # warm-up
    sim = Simulation(loaded, NullSink(), plant=plant)
    prof = cProfile.Profile()
    prof.enable()
    res = sim.run()
    prof.disable()
    return res.ticks, pstats.Stats(prof).total_calls


if __name__ == "__main__":
    args = sys.argv[1:]
    ticks, calls = loop_calls(*(args[:2]), *(float(a) for a in args[2:3]))
    print(f"ticks {ticks} calls {calls}")
