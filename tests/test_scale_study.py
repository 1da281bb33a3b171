"""The scale study (flightsim.studies.scale): its scenarios are what its docstring says, and the table in
docs/performance.md is its JSON rendered, with the JSON's medians those of its rounds. No timed
assertion: the figures are measured by ``python -m flightsim.studies.scale``, not here."""

from __future__ import annotations

import json
import statistics

import pytest
import yaml

from conftest import ROOT
from flightsim.scenario import parse_scenario
from flightsim.studies import scale
from flightsim.studies.quotes import block


@pytest.mark.parametrize("n", [3, 10, 30, 100])
@pytest.mark.parametrize("graph", ["ring", "random"])
def test_the_graphs_are_connected_symmetric_and_of_mean_degree_4(n, graph):
    A = scale.adjacency(n, graph)
    assert all(A[i][j] == A[j][i] for i in range(n) for j in range(n))
    assert all(A[i][i] == 0.0 for i in range(n))
    degrees = [sum(row) for row in A]
    assert sum(degrees) / n == (2.0 if n == 3 else 4.0)  # n = 3: the complete graph
    seen, todo = {0}, [0]
    while todo:  # connected: every UAV reached from UAV 1
        i = todo.pop()
        for j in range(n):
            if A[i][j] and j not in seen:
                seen.add(j)
                todo.append(j)
    assert seen == set(range(n))
    if graph == "ring" and n > 4:
        assert degrees == [4.0] * n  # each UAV hears the two before and the two after it


def test_the_scaled_scenarios_validate_with_their_uavs_and_graph():
    for n in (3, 100):
        data = yaml.safe_load(scale.scaled(n, "random"))
        sc = parse_scenario(data, f"scaled {n}")
        assert len(sc.uavs) == n
        assert sc.graph.adjacency == scale.adjacency(n, "random")


def _data() -> dict:
    if not scale.SCALE_JSON.is_file():
        pytest.fail(f"{scale.SCALE_JSON}: missing; run python -m flightsim.studies.scale")
    return json.loads(scale.SCALE_JSON.read_text())


def test_the_docs_table_is_the_json_rendered():
    text = (ROOT / "docs" / "performance.md").read_text()
    assert block(text, scale.BLOCK, "docs/performance.md") == scale.render(_data())


def test_the_jsons_figures_are_the_medians_of_its_rounds():
    data = _data()
    assert data["targets"] == scale.targets(data)
    assert {(r["uavs"], r["graph"]) for r in data["runs"]} == {(n, g) for n in scale.UAVS for g in scale.GRAPHS}
    for r in data["runs"]:
        rounds = r["rounds"]
        assert len(rounds["bare_s"]) == len(rounds["one_s"]) == len(rounds["multi_s"]) == data["repeat"]
        assert {k: r[k] for k in ("one", "multi", "bare_us_per_step")} == scale.summary(rounds, r["uavs"], r["ticks"])
        ratios = [w / b for w, b in zip(rounds["multi_s"], rounds["bare_s"])]
        assert r["multi"]["overhead_ratio"] == round(statistics.median(ratios), scale.RATIO_DECIMALS)
