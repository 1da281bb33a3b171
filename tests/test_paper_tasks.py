"""The paper's two tasks as shipped, flown with ``fixed-time-ftc`` on both plants: the bounds of the
controller issue, measured against the unsmoothed step references (not the prefiltered ones).

Task 1: |theta - theta_r| <= 1 deg on [9, 12] and [16, 18] s; |phi - phi_r|, |psi - psi_r| <= 1 deg
from 3 s; |V - 60| <= 1 m/s from 10 s (UAV 3 included, its disturbance acts on (6, 15] s).
Task 2: every attitude error <= 1 deg on [8, 15] and [18, 24] s (UAV 2's elevator fault acts on
(15, 18] s). Both: no state constraint breached by any UAV at any time; attitude spread across
UAVs below 0.5 deg once settled.

These are the controller issue's acceptance bounds (1 deg, 1 m/s), flown with the shipped
(extended) law; the errors the docs quote, far inside them, are held to their quoted precision by
tests/test_claims.py (docs/claims.md).
"""

import math

import numpy as np
import pytest

TASKS = {
    "paper_task1_penetration.yaml": [
        ("theta", 9, 12), ("theta", 16, 18), ("phi", 3, 18), ("psi", 3, 18), ("V", 10, 18)],
    "paper_task2_turn_climb.yaml": [
        ("phi", 8, 15), ("theta", 8, 15), ("psi", 8, 15), ("phi", 18, 24), ("theta", 18, 24), ("psi", 18, 24)],
}  # fmt: skip
SETTLED = {"paper_task1_penetration.yaml": [(3, 5), (9, 12), (16, 18)],
           "paper_task2_turn_climb.yaml": [(3, 5), (8, 15), (20, 24)]}  # fmt: skip  # 18-20 s: fault recovery


def check(runs, name, plant, bound=None):
    res, log = runs.get(name, plant)  # flown once per session (conftest.PaperRuns), shared with test_ci_bands
    assert res.ok, res.message
    assert min(res.min_margin.values()) > 0.1  # no constraint breached, with margin
    t = log.uav(1).state.t
    for i in (1, 2, 3):
        for ch, lo, hi in TASKS[name]:
            x = log.uav(i).state[ch]
            r = log.uav(i).reference[ch + "_step"]
            n = len(r)
            e = x[:n] - r
            if ch != "V":
                e = np.degrees((e + math.pi) % (2 * math.pi) - math.pi)
            m = (t[:n] >= lo) & (t[:n] <= hi)
            lim = 1.0 if bound is None else bound  # deg (V: m/s)
            assert np.max(np.abs(e[m])) <= lim, (i, ch, lo, hi, float(np.max(np.abs(e[m]))))
    for lo, hi in SETTLED[name]:
        m = (t >= lo) & (t <= hi)
        for ch in ("phi", "theta", "psi"):
            a = np.degrees(np.array([log.uav(i).state[ch] for i in (1, 2, 3)]))[:, m]
            assert np.max(a.max(0) - a.min(0)) < 0.5, (ch, lo, hi)


@pytest.mark.parametrize("plant", ["analytic", "jsbsim"])
@pytest.mark.parametrize("name", list(TASKS))
def test_paper_task_bounds(paper_runs, name, plant):
    check(paper_runs, name, plant)
