"""Shared test helpers."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"

BASE = {
    "name": "unit",
    "plant": "analytic",
    "duration_s": 1.0,
    "dt_s": 0.002,
    "seed": 3,
    "uavs": [
        {"initial": {"position_m": {"north": 0.0, "east": 0.0, "height": 150.0}, "speed_mps": 40.0}},
        {"initial": {"position_m": {"north": 0.0, "east": 20.0, "height": 150.0}, "speed_mps": 40.0}},
    ],
    "graph": {"adjacency": [[0, 1], [1, 0]], "leader": [1, 0]},
    "reference": {"segments": [{"start_s": 0.0, "speed_mps": 40.0}]},
    "controller": {"name": "pid"},
}


@pytest.fixture
def base_scenario() -> dict:
    """A small valid two-UAV scenario as a dict (a fresh copy per test)."""
    return copy.deepcopy(BASE)


def write_scenario(tmp_path: Path, data: dict, name: str = "s.yaml") -> Path:
    p = tmp_path / name
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p
