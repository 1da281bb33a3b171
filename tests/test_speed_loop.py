"""Issue 26, item 4: the speed loop's steady error on JSBSim (flightsim/studies/speed_loop.py): the
study's JSON meets the target, and the c172p's first segment flown again gives its row."""

from __future__ import annotations

import json

import pytest

from flightsim.studies import speed_loop as SL


def _data() -> dict:
    return json.loads(SL.SPEED_LOOP_JSON.read_text())


def test_shipped_speed_loop_meets_the_target_on_every_scenario() -> None:
    d = _data()
    assert set(d["runs"]) == {n.removesuffix(".yaml") for n in SL.SCENARIOS}
    for name, r in d["runs"].items():
        assert r["outcome"] == "finished", name
        errs = [x for v in r["mean_error_mps"].values() for x in v]
        assert max(abs(x) for x in errs) == pytest.approx(r["worst_abs_mps"])
        assert r["worst_abs_mps"] <= SL.TARGET_MPS, name  # docs/controller.md: |error| <= 0.2 m/s


def test_c172p_first_segment_flown_again_gives_the_studys_row() -> None:
    """The first 5 s of scenarios/c172p_turn_climb.yaml (its first segment) against the full run's first
    window: they agree to about 1e-4 m/s, not bit for bit (a shortened run is not an exact prefix of the full
    one here; not traced), so the check is to 1e-3 m/s, below the 0.01 m/s the docs quote."""
    d = _data()["runs"]["c172p_turn_climb"]
    r = SL.fly("c172p_turn_climb.yaml", duration_s=5.0)
    assert r["windows_s"] == [[2.0, 5.0]]
    for u, v in r["mean_error_mps"].items():
        assert v[0] == pytest.approx(d["mean_error_mps"][u][0], abs=1e-3)


def test_windows_are_the_last_seconds_of_each_segment() -> None:
    data = {"duration_s": 24.0, "reference": {"segments": [{"start_s": 0.0}, {"start_s": 5.0}, {"start_s": 15.0}]}}
    assert SL.windows(data) == [(2.0, 5.0), (12.0, 15.0), (21.0, 24.0)]
    assert SL.windows(data, 5.0) == [(2.0, 5.0)]
