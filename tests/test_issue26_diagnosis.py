"""Issue 26's diagnosis cases (tests/fixtures, not shipped scenarios and not tuned on): the shipped law
(the paper tasks' controller block, moment estimate weighted by ``lyapunov``) against the same law with
the ``lyapunov_capped`` weighting, a named addition that holds these two cases but is not shipped: on
the benchmark's initial-state-stress train seeds it loses far more draws than it saves
(docs/controller.md, "Issue 26").

- ``diagnosis_ring4_heading.yaml``: 4 UAVs on a ring at 30.95-33.64 m/s, attitude offsets 5-11 deg, a
  20 deg heading step: with ``lyapunov`` q reaches its bound at 0.686 s (JSBSim; the pitch rate at the
  derived cap 0.89 F_q, eta_w ~ 400-900, where that weighting's integral gain is eta_w^2 / eta_w(0)^2
  ~ 150-750 times the one at w = 0, and D^_q swings by 18 rad/s^2 within 20 ms);
- ``diagnosis_task1_dryden.yaml``: paper Task 1 in Dryden turbulence (W20 = 10 m/s, severity 3) and a
  5 m/s crosswind: with ``lyapunov`` p reaches its bound at 13.424 s.

``lyapunov_capped`` (the same weighting with its integral gain on the rate error held at 10 gamma_D near
the bounds, docs/controller.md) finishes both. JSBSim plant (the plant the breaches were seen on).
"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from flightsim.studies.common import fly, paper_gains

FIXTURES = Path(__file__).parent / "fixtures"


@pytest.mark.parametrize(
    "name,breach",
    [("diagnosis_ring4_heading.yaml", ("q", 0.686)), ("diagnosis_task1_dryden.yaml", ("p", 13.424))],
)
def test_the_capped_weighting_holds_the_diagnosis_cases_the_shipped_weighting_breaches(name, breach):
    data = yaml.safe_load((FIXTURES / name).read_text())
    shipped = paper_gains()
    assert shipped["moment_estimate_weighting"] == "lyapunov"
    capped = {**shipped, "moment_estimate_weighting": "lyapunov_capped", "moment_estimate_gain_ratio_max": 10}
    data["controller"]["gains"]["fixed-time-ftc"] = capped
    res, _ = fly(data, "jsbsim")
    assert res.reason.value == "finished", res.message
    assert min(res.min_margin.values()) > 0.05
    # the law shipped before issue 26's ceiling and speed terms (the one the cases were found with)
    drop = ("rate_command_cap_max", "speed_feedforward", "speed_integral_gain", "speed_proportional_gain")
    data["controller"]["gains"]["fixed-time-ftc"] = {k: v for k, v in shipped.items() if k not in drop}
    res, _ = fly(data, "jsbsim")
    state, t = breach
    assert res.reason.value == "constraint_breached"
    assert f"constraint on {state} breached" in res.message
    assert res.t_end == pytest.approx(t, abs=0.002)
