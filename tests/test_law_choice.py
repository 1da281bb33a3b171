"""Issue 26's shipped change, the derived cap's ceiling (docs/controller.md, "Issue 26"): its fractions,
its validation, the eta_w ratios the section quotes, and the train table's block against its JSON."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from flightsim.airframe import load_airframe
from flightsim.controllers._scaling import scale
from flightsim.controllers.fixed_time_ftc import ADDITIONS, FixedTimeGains, rate_fractions_for
from flightsim.studies import law_choice as LC
from flightsim.studies import quotes as Q
from flightsim.studies.benchmark import shipped_gains

DEG = 3.141592653589793 / 180.0
F_AEROSONDE = (10 * DEG, 10 * DEG, 5 * DEG)  # the paper's rate bounds, rad/s


def _gains(**change) -> FixedTimeGains:
    g = dict(shipped_gains("aerosonde")["fixed-time-ftc"])
    g.update(change)
    return FixedTimeGains.model_validate({k: v for k, v in g.items() if v is not None})


def test_ceiling_limits_the_derived_fractions_and_keeps_the_box_below_it() -> None:
    af = load_airframe("aerosonde")
    free = rate_fractions_for(_gains(rate_command_cap_max=None), af, F_AEROSONDE)
    capped = rate_fractions_for(_gains(), af, F_AEROSONDE)
    # docs/controller.md: 0.83 on p, 0.89 on q, 0.59 on r without the ceiling; min(0.9 box, 0.6) with it
    assert [round(x, 2) for x in free] == [0.83, 0.89, 0.59]
    assert capped == pytest.approx([min(x, 0.6) for x in free], abs=1e-12)
    assert capped[2] == free[2] < 0.6  # the yaw axis (Task 2's ramp) is commanded as before


def test_ceiling_is_an_addition_and_needs_the_derived_cap() -> None:
    assert "rate_command_ceiling" in _gains().additions()
    assert "rate_command_ceiling" not in _gains(rate_command_cap_max=None).additions()
    assert "rate_command_ceiling" in ADDITIONS
    with pytest.raises(ValueError, match="rate_command_cap_max: expected it with rate_command_cap: derived"):
        _gains(rate_command_cap="fraction", rate_command_fraction=0.7, rate_command_cap_safety=0.9)


@pytest.mark.parametrize("s, quoted", [(0.3, 1.3), (0.6, 3.3), (0.8, 12.7), (0.89, 41.0)])
def test_eta_w_ratios_quoted_in_the_section(s: float, quoted: float) -> None:
    F = 0.2
    ratio = scale(s * F, F, F)[1] / scale(0.0, F, F)[1]
    assert ratio == pytest.approx((1 + s * s) / (1 - s * s) ** 2, rel=1e-12)
    assert round(ratio, 1 if quoted < 40 else 0) == quoted


def test_integral_gain_ratios_quoted_in_the_section() -> None:
    r = lambda s: ((1 + s * s) / (1 - s * s) ** 2) ** 2  # noqa: E731  the lyapunov weighting's gain ratio
    assert round(r(0.6)) == 11
    assert round(r(0.89), -2) == 1700
    # the decade of lyapunov_capped (c = 10) is met at s = 0.59
    assert r(0.585) < 10 < r(0.595)


def test_law_choice_block_is_its_json_rendered() -> None:
    d = json.loads(LC.LAW_CHOICE_JSON.read_text())
    text = (Path(__file__).resolve().parents[1] / "docs" / "controller.md").read_text()  # the checkout's
    assert Q.block(text, LC.BLOCK, "docs/controller.md") == LC.render(d)
    assert d["split"] == "train" and d["plant"] == "jsbsim"
    shipped = {r["family"]: r for r in d["rows"] if r["law"] == LC.CANDIDATES["c60s"][0]}
    assert set(shipped) == set(LC.FAMILIES)
    assert LC.laws()[2].gains == shipped_gains("aerosonde")["fixed-time-ftc"]  # the shipped candidate is shipped
