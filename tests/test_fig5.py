"""docs/comparison.md, "Fig. 5, reproduced": the table and the ranking it quotes, held.

- The generated block of docs/comparison.md is flightsim/data/fig5.json rendered (so the doc quotes
  the JSON's numbers and nothing else).
- The Task 2 table (every controller with its own rate-command cap) is flown again: the four other
  controllers here (about 20 s of CPU), the compared law's run shared with tests/test_paper_tasks.py
  and tests/test_ci_bands.py (conftest.PaperRuns, the same CI log rates the study uses). Every number
  of the table is within one unit of its last quoted digit, and every statement of the ranking is
  checked on the fresh runs with plain comparisons: the axes on which the compared law's RMSE (and
  max |error|) is below every other controller's, the cited baselines' RMSE ratios, the speed ratio
  and the margins.

The quoted numbers are read from the JSON, never written here: after a change that moves them,
`python -m flightsim.studies.fig5` regenerates the JSON, the block and the figures.
"""

from __future__ import annotations

import json

import pytest

from conftest import ROOT
from flightsim.studies import fig5 as F

QUOTED = json.loads(F.FIG5_JSON.read_text())


def test_comparison_md_block_is_fig5_json_rendered():
    assert F.doc_block((ROOT / "docs" / "comparison.md").read_text()) == F.render(QUOTED)
    assert set(QUOTED["held_by_test"]) == set(F.HELD) <= set(QUOTED["measurements"])


def _within(quoted: float, fresh: float, unit: float, where: str) -> None:
    assert abs(fresh - quoted) <= unit * (1 + 1e-9), (where, quoted, fresh)


def _sig_unit(x: float) -> float:
    """One unit of the last of RATIO_DIGITS significant digits of x."""
    import math

    return 10.0 ** (math.floor(math.log10(abs(x))) - F.RATIO_DIGITS + 1)


@pytest.fixture(scope="module")
def task2_fresh(paper_runs):
    m = QUOTED["measurements"]["task2.own"]
    compared = QUOTED["compared"]
    loaded = F.scenario("task2", "own", [])
    assert loaded.model.controller.name == compared and F.TASKS["task2"] == m["scenario"]
    rows = {}
    for name in m["rows"]:
        if name == compared:
            res, log = paper_runs.get(m["scenario"], QUOTED["plant"])
        else:
            res, log = F.fly_one(loaded, QUOTED["plant"], name)
        rows[name] = F.row(res, log, m["focus_uav"])
    return rows


def test_task2_table_holds(task2_fresh):
    m = QUOTED["measurements"]["task2.own"]
    assert list(task2_fresh) == list(m["rows"]) == F.controllers_in_order(QUOTED["compared"])
    unit = 10.0**-F.DECIMALS
    for name, q in m["rows"].items():
        f = task2_fresh[name]
        assert (f["end"], f["law"]) == (q["end"], q["law"]), name
        for k, v in q.items():
            if isinstance(v, float):
                _within(v, f[k], unit, f"{name} {k}")


def test_task2_ranking_holds(task2_fresh):
    """Each statement of the ranking, on the fresh runs (independent of fig5.ranking)."""
    rk = QUOTED["measurements"]["task2.own"]["ranking"]
    compared = QUOTED["compared"]
    me = task2_fresh[compared]
    others = {n: r for n, r in task2_fresh.items() if n != compared}
    cited = {n: r for n, r in others.items() if n in QUOTED["cited"]}
    assert len(cited) == 3
    for ax in F.AXES:
        below_rmse = all(me[f"{ax}_rmse"] < r[f"{ax}_rmse"] for r in others.values())
        below_max = all(me[f"{ax}_max"] < r[f"{ax}_max"] for r in others.values())
        assert below_rmse == (ax in rk["best_rmse_axes"]), ax
        assert below_max == (ax in rk["best_max_axes"]), ax
        ratios = [r[f"{ax}_rmse"] / me[f"{ax}_rmse"] for r in cited.values()]
        lo, hi = rk["rmse_ratio"][ax]
        _within(lo, min(ratios), _sig_unit(lo), f"{ax} ratio low")
        _within(hi, max(ratios), _sig_unit(hi), f"{ax} ratio high")
    v = [me["V_rmse"] / r["V_rmse"] for r in cited.values()]
    _within(rk["V_ratio"][0], min(v), _sig_unit(rk["V_ratio"][0]), "V ratio low")
    _within(rk["V_ratio"][1], max(v), _sig_unit(rk["V_ratio"][1]), "V ratio high")
    margins = [r["min_margin"] for r in cited.values()]
    _within(rk["cited_margin"][0], min(margins), 10.0**-F.DECIMALS, "cited margin low")
    _within(rk["cited_margin"][1], max(margins), 10.0**-F.DECIMALS, "cited margin high")
    # the prose of docs/comparison.md that is not generated: the speed loop is the worse one; the
    # compared law's heading lags the ramp behind a cited baseline's under their own caps; and it keeps
    # the states at least as far from their bounds as the cited baselines
    assert min(v) > 1.0
    assert min(r["psi_rmse"] for r in cited.values()) < me["psi_rmse"]
    assert me["min_margin"] >= min(margins)


def test_compare_hands_the_baselines_the_compared_law_fraction():
    """``flightsim compare --baseline-rate-fraction compared``: the baselines' gains get the compared
    law's rate_command_fraction; the compared law and pid (no such gain) are left as they were, and
    the attached text names the override."""
    from flightsim.analysis.compare import compared_rate_fraction, fraction_text, with_rate_fraction

    loaded = F.scenario("task2", "own", [])
    names = F.controllers_in_order(QUOTED["compared"])
    s = compared_rate_fraction(loaded)
    out = with_rate_fraction(loaded, names, s)
    g = out.model.controller.gains
    # the shipped law derives its fractions from (34)'s positivity condition: the shipped controller's own
    ctl = _shipped_controller(loaded)
    assert s == pytest.approx(tuple(ctl.rate_fractions), abs=1e-12)
    for n in F.CITED:
        assert tuple(g[n]["rate_command_fraction"]) == s
    assert "pid" not in g or "rate_command_fraction" not in g["pid"]
    assert g[QUOTED["compared"]] == loaded.model.controller.gains[QUOTED["compared"]]
    assert out.text.startswith(loaded.text) and f"--baseline-rate-fraction {fraction_text(s)}" in out.text
    assert QUOTED["measurements"]["task2.compared"]["baseline_rate_fraction"] == pytest.approx(list(s), abs=1e-3)


def _shipped_controller(loaded):
    """UAV 1's controller as the run builds it (its rate_fractions, as the kernel gets them)."""
    from flightsim.assembly import Assembly

    asm = Assembly(loaded, plant="analytic")
    try:
        return asm.controllers[0]
    finally:
        for p in asm.plants:
            p.close()


def test_the_study_names_its_controllers_so_a_users_controller_changes_nothing(monkeypatch):
    """A controller registered in-process, as an installed entry point would register it, is in the
    registry (so ``flightsim compare`` flies it) but not in the study's list, which is the JSON's rows."""
    from flightsim import controllers
    from flightsim.controllers.pid import PIDController

    before = F.controllers_in_order(QUOTED["compared"])
    controllers.available()
    monkeypatch.setattr(controllers.CONTROLLERS, "_entries", dict(controllers.CONTROLLERS._entries))

    class UserLaw(PIDController):
        pass

    controllers.register("aaa-user-law")(UserLaw)
    assert "aaa-user-law" in controllers.available()
    assert F.controllers_in_order(QUOTED["compared"]) == before == list(QUOTED["measurements"]["task2.own"]["rows"])
    assert set(before) <= set(controllers.available())  # every name the study flies is a shipped controller
