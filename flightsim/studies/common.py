"""Helpers shared by the studies: build a scenario in memory, fly it, measure settling."""

from __future__ import annotations

import copy
import math

import numpy as np
import yaml

from flightsim.log.sink import MemorySink
from flightsim.resources import shipped_dir
from flightsim.scenario import LoadedScenario, load_scenario, parse_scenario
from flightsim.sim import RunResult, Simulation

SCENARIOS = shipped_dir("scenarios")


def paper_gains(controller: str = "fixed-time-ftc") -> dict:
    """The gains committed in the paper's Task 1 scenario for ``controller``."""
    sc = load_scenario(SCENARIOS / "paper_task1_penetration.yaml").model
    return copy.deepcopy(sc.controller.gains.get(controller, {}))


def fly(data: dict, plant: str, controller: str = "fixed-time-ftc") -> tuple[RunResult, MemorySink]:
    """Validate and fly a scenario given as a dict; returns the result and the in-memory log."""
    sc = parse_scenario(data, f"<{data.get('name', 'study')}>")
    sink = MemorySink()
    res = Simulation(LoadedScenario(sc, None, yaml.safe_dump(data)), sink, plant=plant, controller=controller).run()
    return res, sink


def series(sink: MemorySink, topic: str, field: str) -> np.ndarray:
    return np.array([r[field] for _, r in sink.records[topic]])


def settling_time(t: np.ndarray, err: np.ndarray, band: float) -> float:
    """First time after which |err| stays within ``band`` (nan if it never settles)."""
    outside = np.nonzero(np.abs(err) > band)[0]
    if len(outside) == 0:
        return float(t[0])
    k = outside[-1] + 1
    return float(t[k]) if k < len(t) else math.nan
