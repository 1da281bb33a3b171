"""The two laws of fixed-time-ftc named apart, and the numbers docs/claims.md quotes held to their
quoted precision.

- ``law``: ``printed`` refuses any addition (one message naming the gain), ``extended`` needs one,
  unset it is named from the additions; the run metadata and ``flightsim run`` say which law flew.
- The command split of FixedTimeFTC._terms sums to the command the law gave (so the "what does the
  work" table adds up to what flew).
- docs/claims.md is flightsim/data/claims.json rendered; every run of the claims study flown again
  gives each quoted number within one unit of its last quoted digit (0.02 quoted: 0.01-0.03; the
  estimates, quoted with 3 significant digits, within one unit of the third).
"""

from __future__ import annotations

import json
import math

import pytest
from pydantic import ValidationError

from conftest import ROOT
from flightsim.analysis.plots import command_split as plot_split
from flightsim.controllers.fixed_time_ftc import ADDITIONS, FixedTimeGains
from flightsim.studies import claims as C
from flightsim.studies.common import paper_gains

#: the additions the shipped paper tasks fly (docs/controller.md, "The two laws")
SHIPPED_ADDITIONS = tuple(ADDITIONS)  # issue 26: every addition is on in the shipped tasks


def test_printed_law_refuses_additions():
    with pytest.raises(ValidationError, match=r"law printed: expected every addition off, got moment_estimate_gain"):
        FixedTimeGains(law="printed", moment_estimate_gain=150.0)
    with pytest.raises(ValidationError, match="law extended: expected at least one addition"):
        FixedTimeGains(law="extended")
    assert FixedTimeGains().law_info() == ("printed", ())
    assert FixedTimeGains(start="trim").law_info() == ("extended", ("trim_start",))


def test_shipped_tasks_name_their_additions():
    g = FixedTimeGains.model_validate(paper_gains())
    # every addition is on in the shipped tasks (issue 26 shipped the ceiling and the speed loop's three)
    assert g.law_info() == ("extended", SHIPPED_ADDITIONS)


def test_run_metadata_and_cli_name_the_law(tmp_path, capsys):
    from flightsim.analysis.compare import fly, with_duration
    from flightsim.cli import main
    from flightsim.scenario import load_scenario

    for law, adds in (("printed", ""), ("extended", ",".join(SHIPPED_ADDITIONS))):
        loaded = with_duration(load_scenario(C.SCENARIOS / C.RUNS[(law, "task1")]), 0.02)
        _, log = fly(loaded, "analytic", "fixed-time-ftc")
        assert (log.run["law"], log.run["additions"]) == (law, adds)
    _, log = fly(with_duration(load_scenario(C.SCENARIOS / C.RUNS[("printed", "task1")]), 0.02), "analytic", "pid")
    assert "law" not in log.run  # a controller without a printed/extended law
    out = tmp_path / "x.mcap"
    src = (C.SCENARIOS / C.RUNS[("printed", "task1")]).read_text().replace("duration_s: 18.0", "duration_s: 0.02")
    (tmp_path / "s.yaml").write_text(src)
    assert main(["run", str(tmp_path / "s.yaml"), "--plant", "analytic", "-o", str(out), "-q"]) == 0
    assert "fixed-time-ftc (printed law): finished" in capsys.readouterr().out


def test_term_split_sums_to_the_command():
    from flightsim.analysis.compare import with_duration
    from flightsim.scenario import load_scenario

    for law in ("extended", "printed"):
        loaded = with_duration(load_scenario(C.SCENARIOS / C.RUNS[(law, "task2")]), 0.3)
        res, log, terms = C.fly_with_terms(loaded, "analytic")
        assert res.ok
        c = log.uav(2).controller
        additive = [k for k in terms[2][0] if k.startswith("w.") and k != "w.beta_effect"]
        for n, row in enumerate(terms[2]):
            for k, ch in enumerate(("aileron", "elevator", "rudder")):
                total = sum(row[a][k] for a in additive)
                assert total == pytest.approx(float(c[f"delta0_{ch}"][n]), rel=1e-9, abs=1e-12)
            vsum = sum(v[0] for key, v in row.items() if key.startswith("v.") and key != "v.beta_effect")
            assert vsum == pytest.approx(float(c.T0[n]), rel=1e-9, abs=1e-9)
        # flightsim plot's split, computed from the log alone, against the law's own
        split = plot_split(log, 2)
        for k, ch in enumerate(("aileron", "elevator", "rudder")):
            law_D = [row["w.moment_estimate"][k] for row in terms[2]]
            law_ff = [row["w.feedforward"][k] for row in terms[2]]
            assert split[ch]["moment_estimate"] == pytest.approx(law_D, rel=1e-9, abs=1e-12)
            assert split[ch]["feedforward"] == pytest.approx(law_ff, rel=1e-9, abs=1e-12)


def test_claims_md_is_claims_json_rendered():
    data = json.loads(C.CLAIMS_JSON.read_text())
    assert C.render(data) == (ROOT / "docs" / "claims.md").read_text()


def _close(quoted, fresh, decimals: int, where: str) -> None:
    if quoted is None:  # quoted as "-" (not reached, or never)
        assert fresh is None or not math.isfinite(fresh), where
        return
    assert fresh is not None and abs(fresh - quoted) <= 10.0**-decimals + 1e-12, (where, quoted, fresh)


def _check(quoted: dict, fresh: dict, key: str) -> None:
    assert (fresh["end"], fresh["law"], fresh["additions"]) == (quoted["end"], quoted["law"], quoted["additions"]), key
    _close(quoted["t_end_s"], fresh["t_end_s"], C.DECIMALS["t_end_s"], key + " t_end")
    _close(quoted["min_margin"], fresh["min_margin"], C.DECIMALS["min_margin"], key + " margin")
    assert set(fresh["errors"]) == set(quoted["errors"]), key
    for w, v in quoted["errors"].items():
        _close(v, fresh["errors"][w], C.DECIMALS["errors"], f"{key} {w}")
    for f, v in quoted["quadratic_form"].items():
        _close(v, fresh["quadratic_form"][f], C.DECIMALS[f], f"{key} {f}")
    for f, v in quoted["estimates"].items():
        unit = 10.0 ** (math.floor(math.log10(abs(v))) - C.SIGNIFICANT["estimates"] + 1) if v else 1e-300
        assert abs(fresh["estimates"][f] - v) <= unit * (1 + 1e-9), (key, f, v, fresh["estimates"][f])
    for ch, row in quoted.get("terms_rms", {}).items():
        for name, v in row.items():
            _close(v, fresh["terms_rms"][ch][name], C.DECIMALS["terms_rms"], f"{key} {ch} {name}")


@pytest.mark.parametrize("key", sorted(json.loads(C.CLAIMS_JSON.read_text())["runs"]))
def test_quoted_numbers_hold(key):
    quoted = json.loads(C.CLAIMS_JSON.read_text())["runs"][key]
    if key in C.EXTRA:  # the term split is the study's only, unless the run is short
        x = C.EXTRA[key]
        terms = C.terms_held(key)
        fresh = C.measure(x["law"], x["task"], x["plant"], terms=terms, faults=x.get("faults"), gains=x.get("gains"),
                          scenario=x.get("scenario"), uncertainty=x.get("uncertainty"))  # fmt: skip
        if not terms:
            quoted = {k: v for k, v in quoted.items() if k != "terms_rms"}
        _check(quoted, C.rounded({"runs": {key: fresh}})["runs"][key], key)
        return
    law, task, plant = key.split(".")
    # the term split: checked where the study measured it on the runs that
    # end early (the printed law's), the rest of each run's claims with the compiled law
    terms = "terms_rms" in quoted and C.terms_held(key)
    if not terms:
        quoted = {k: v for k, v in quoted.items() if k != "terms_rms"}
    _check(quoted, C.rounded({"runs": {key: C.measure(law, task, plant, terms=terms)}})["runs"][key], key)


@pytest.mark.parametrize("weighting", ["lyapunov", "rate_error"])
def test_moment_estimate_cancels_its_lyapunov_cross_term(weighting):
    """Along a trajectory (Task 2, extended law, through the yaw ramp where |r| nears its cap 0.6 F_r), the
    numerical derivative of L_D = sum_k (D_k - D^_k)^2 / (2 Gamma_k) for a constant D must equal
    -sum_k (D_k - D^_k) eta_w,k e_w,k, the term it has to cancel in the e_w subsystem's Lyapunov
    function (docs/controller.md). Gamma_k = gamma_D F_k^4. The "lyapunov" weighting satisfies it
    exactly once the explicit Euler step's own term is accounted for (to 1e-6 relative, rounding); the
    rate-error weighting K1 e_w does not once the rates are away from 0."""
    import numpy as np
    import yaml

    from flightsim.analysis.compare import fly
    from flightsim.scenario import LoadedScenario, parse_scenario

    data = yaml.safe_load((C.SCENARIOS / C.RUNS[("extended", "task2")]).read_text())
    g = data["controller"]["gains"]["fixed-time-ftc"]
    g["moment_estimate_weighting"] = weighting
    data["duration_s"] = 7.5
    res, log = fly(LoadedScenario(parse_scenario(data, "t"), None, yaml.safe_dump(data)), "analytic", "fixed-time-ftc")
    assert res.ok
    c = log.uav(2).controller
    F = np.radians([10.0, 10.0, 5.0])
    Gam = g["moment_estimate_gain"] * F**4
    D = np.array([3.0, -2.0, 1.0])  # any constant moment uncertainty (rad/s^2)
    Dh = np.stack([c[f"D_hat_{a}"] for a in "pqr"], axis=1)  # the estimate in use at each tick
    eta = np.stack([c[f"eta_w_{a}"] for a in "pqr"], axis=1)
    e = np.stack([c[f"e_w_{a}"] for a in "pqr"], axis=1)
    dt = float(c.t[1] - c.t[0])
    L = ((D - Dh) ** 2 / (2 * Gam)).sum(1)
    dL = (L[1:] - L[:-1]) / dt  # over tick n -> n + 1
    cross = -((D - Dh[:-1]) * eta[:-1] * e[:-1]).sum(1)
    m = (c.t[:-1] > 5.5) & (np.abs(cross) > 1e-3 * np.abs(cross).max())  # the ramp; |r| up to 0.6 F_r
    assert np.max(np.abs(np.degrees(log.uav(2).state.r))) > 2.5
    # explicit Euler adds its own step term exactly: L(n+1) - L(n) = -(D - D^_n) . dD^ / Gamma + |dD^|^2 / (2 Gamma)
    step = (((Dh[1:] - Dh[:-1]) ** 2) / (2 * Gam)).sum(1) / dt
    rel = np.abs(dL[m] - step[m] - cross[m]) / np.abs(cross[m])
    if weighting == "lyapunov":
        assert np.max(rel) < 1e-6
    else:
        assert np.max(rel) > 0.3  # K1 / eta_w differs from F^4 by (F^2 - w^2)^3 / ((F^2 + w^2) F^4)


@pytest.mark.parametrize("weighting,ratio", [("rate_error", None), ("lyapunov_capped", 2.0)])
def test_weightings_are_the_lyapunov_law_with_a_state_dependent_gain(weighting, ratio):
    """``rate_error``, D^'_k = gamma_D K1_k e_w,k, and ``lyapunov_capped`` (issue 26, not shipped), D^'_k = Gamma_k
    eta_w,k e_w,k min(1, c / (eta_w,k F_k^2)^2), are the proof's D^' = Gamma eta_w e_w with a state-dependent
    gain Gamma_k(w): gamma_D K1_k / eta_w,k, and gamma_D F_k^4 min(1, c / (eta_w,k F_k^2)^2) (docs/controller.md,
    "Issue 26"). Along Task 2 (extended law, analytic plant, through the yaw ramp; c = 2 so that the cap acts
    there) the numerical derivative of L_D = sum_k (D_k - D^_k)^2 / (2 Gamma_k(w)) for a constant D must equal
    the cross term -sum_k (D_k - D^_k) eta_w,k e_w,k, the explicit Euler step's own term, and the term the
    state-dependent gain adds, sum_k (D_k - D^_k)^2 d(1 / (2 Gamma_k)) / dt, to rounding (with Gamma_k held
    constant the rate_error law fails the test above by more than 30 %)."""
    import numpy as np
    import yaml

    from flightsim.analysis.compare import fly
    from flightsim.scenario import LoadedScenario, parse_scenario

    data = yaml.safe_load((C.SCENARIOS / C.RUNS[("extended", "task2")]).read_text())
    g = data["controller"]["gains"]["fixed-time-ftc"]
    assert g["moment_estimate_weighting"] == "lyapunov"  # the shipped law
    g["moment_estimate_weighting"] = weighting
    if ratio is not None:
        g["moment_estimate_gain_ratio_max"] = ratio
    data["duration_s"] = 7.5
    res, log = fly(LoadedScenario(parse_scenario(data, "t"), None, yaml.safe_dump(data)), "analytic", "fixed-time-ftc")
    assert res.ok
    c, st = log.uav(2).controller, log.uav(2).state
    F = np.radians([10.0, 10.0, 5.0])
    w = np.stack([st[a] for a in "pqr"], axis=1)[: len(c.t)]
    eta = np.stack([c[f"eta_w_{a}"] for a in "pqr"], axis=1)
    e = np.stack([c[f"e_w_{a}"] for a in "pqr"], axis=1)
    if weighting == "rate_error":  # Gamma_k(w) = gamma_D K1_k / eta_w,k
        Gam = g["moment_estimate_gain"] * (F + w) * (F - w) / eta
    else:  # Gamma_k(w) = gamma_D F_k^4 min(1, c / (eta_w,k F_k^2)^2)
        Gam = g["moment_estimate_gain"] * F**4 * np.minimum(1.0, ratio / (eta * F**2) ** 2)
    D = np.array([3.0, -2.0, 1.0])
    Dh = np.stack([c[f"D_hat_{a}"] for a in "pqr"], axis=1)
    dt = float(c.t[1] - c.t[0])
    dL = (((D - Dh[1:]) ** 2 / (2 * Gam[1:])).sum(1) - ((D - Dh[:-1]) ** 2 / (2 * Gam[:-1])).sum(1)) / dt
    cross = -((D - Dh[:-1]) * eta[:-1] * e[:-1]).sum(1)
    step = (((Dh[1:] - Dh[:-1]) ** 2) / (2 * Gam[:-1])).sum(1) / dt
    gain_term = ((D - Dh[1:]) ** 2 * (1 / (2 * Gam[1:]) - 1 / (2 * Gam[:-1]))).sum(1) / dt
    m = (c.t[:-1] > 5.5) & (np.abs(cross) > 1e-3 * np.abs(cross).max())
    assert np.max(np.abs(np.degrees(st.r))) > 2.5
    assert np.max(np.abs(gain_term[m])) > 1e-3 * np.max(np.abs(cross[m]))  # the gain does move along the ramp
    rel = np.abs(dL[m] - step[m] - gain_term[m] - cross[m]) / np.abs(cross[m])
    assert np.max(rel) < 1e-6


def _robustness() -> dict:
    from flightsim.studies.robustness import ROBUSTNESS_JSON

    return json.loads(ROBUSTNESS_JSON.read_text())


def test_controller_md_block_is_robustness_json_rendered():
    from flightsim.studies import robustness as R
    from flightsim.studies.quotes import block

    q = _robustness()
    assert block((ROOT / "docs" / "controller.md").read_text(), R.BLOCK) == R.render(q)
    # the plants' differences the prose quotes are those of the two plants' rows
    other = (q["other"]["plant"], q["other"]["cases"])
    assert R.data(q["cases"], q["plant"], q["commit"], q["seed"], q["controller"], other) == q
    assert len(q["cases"]) == 10 and q["other"]["same_ends"]


@pytest.mark.parametrize("case", [4, 6])
def test_robustness_rows_hold_on_two_small_cases(case):
    """docs/controller.md, "Scenarios it was not tuned on": the two-UAV cases 4 and 6 (the others cost
    too long for the suite; the study reruns them all) flown again on the JSON's plant with the
    shipped law give their rows of flightsim/data/robustness.json (the table's), to the quoted
    precision (+-0.01)."""
    from flightsim.studies import robustness as R

    q = _robustness()
    data = R.cases(q["seed"], case + 1, q["controller"], paper_gains())[case]
    assert len(data["uavs"]) == 2
    out = R.measure(data, q["plant"], q["controller"])
    row = q["cases"][case]
    assert (out["end"], out["uavs"], out["edges"]) == (row["end"], row["uavs"], row["edges"]), out
    for k in ("min_margin", "max_err_phi", "max_err_theta", "max_err_psi", "max_err_V", "max_spread_deg"):
        assert abs(out[k] - row[k]) <= 0.01 + 1e-9, (k, out, row)


def test_report_explains_t_max_and_flags_the_vacuous_bounds():
    from flightsim.analysis.compare import fly, with_duration
    from flightsim.analysis.metrics import metrics_of
    from flightsim.analysis.report import format_report
    from flightsim.scenario import load_scenario

    _, log = fly(with_duration(load_scenario(C.SCENARIOS / C.RUNS[("extended", "task1")]), 0.02), "analytic",
                 "fixed-time-ftc")  # fmt: skip
    text = format_report(metrics_of(log))
    assert "chi1 = min(c_v1 2^p_v, sigma_v)" in text
    # every bound (T_max_w_error 9.9 s the shortest) is longer than this 0.02 s run
    assert "vacuous for this 0.02 s run (longer than it): T_max_v, T_max_w, T_max_v_error, T_max_w_error" in text


def test_positivity_caps_hold():
    """The per-axis limits of (34)'s positivity condition that docs/claims.md quotes, recomputed."""
    from flightsim.airframe import load_airframe

    quoted = json.loads(C.CLAIMS_JSON.read_text())["positivity_caps"]
    F = tuple(math.radians(x) for x in (10.0, 10.0, 5.0))
    for w, caps in quoted.items():
        fresh = C.positivity_caps(load_airframe("aerosonde"), w, F)
        for k, v in caps.items():
            _close(v, fresh[k], C.DECIMALS["caps"], f"{w} {k}")
    assert quoted["equalise_scheduled"]["r"] < 0.7  # the former fixed cap 0.7 on r lay beyond it


def test_derived_caps_hold_and_fly():
    """The derived cap docs/claims.md quotes, recomputed; its box agrees with the claims study's own
    per-axis bisection where an axis binds; and what the shipped controller of Task 2 commands is
    the quoted cap (each UAV's rate_fractions), under the edge of the positivity condition."""
    from flightsim.airframe import load_airframe
    from flightsim.controllers.fixed_time_ftc import FixedTimeFTC
    from flightsim.log.sink import MemorySink
    from flightsim.scenario import load_scenario
    from flightsim.sim import Simulation

    claims = json.loads(C.CLAIMS_JSON.read_text())
    F = tuple(math.radians(x) for x in (10.0, 10.0, 5.0))
    fresh = C.derived_caps(load_airframe("aerosonde"), F)
    for w, caps in claims["derived_caps"].items():
        for k, v in caps.items():
            _close(v, fresh[w][k], C.DECIMALS["caps"], f"{w} {k}")
        for a in "pqr":
            alone = claims["positivity_caps"][w][a]
            if alone is not None:
                assert caps[f"box_{a}"] == pytest.approx(alone, abs=0.011), (w, a)
                assert caps[f"cap_{a}"] < alone
    loaded = load_scenario(C.SCENARIOS / C.RUNS[("extended", "task2")])
    sim = Simulation(loaded, MemorySink(), plant="analytic")  # built, not flown: the analytic plants hold nothing
    q = claims["derived_caps"]["equalise_scheduled"]
    for c in sim.controllers:
        assert isinstance(c, FixedTimeFTC)
        for k, a in enumerate("pqr"):
            _close(q[f"cap_{a}"], c.rate_fractions[k], C.DECIMALS["caps"], a)


def test_plot_split_uses_the_nominal_model_the_law_used():
    """hifi_cruise: the plant flies aerosonde-hifi, the law the nominal aerosonde (the run metadata's
    nominal_aircraft); flightsim plot's moment-estimate split is the law's own, so it is computed on the
    nominal, and differs from what the plant's airframe would give."""
    import numpy as np

    from flightsim.analysis.compare import with_duration
    from flightsim.scenario import load_scenario

    loaded = with_duration(load_scenario(C.SCENARIOS / "hifi_cruise.yaml"), 0.3)
    assert loaded.model.controller.name == "fixed-time-ftc"
    res, log, terms = C.fly_with_terms(loaded, "analytic")
    assert res.ok and (log.run["aircraft"], log.run["nominal_aircraft"]) == ("aerosonde-hifi", "aerosonde")
    split = plot_split(log, 1)
    for k, ch in enumerate(("aileron", "elevator", "rudder")):
        law_D = [row["w.moment_estimate"][k] for row in terms[1]]
        assert split[ch]["moment_estimate"] == pytest.approx(law_D, rel=1e-9, abs=1e-12)
    # the plant's airframe gives another split (the figure was wrong with it)
    log.metadata["run"] = {**log.run, "nominal_aircraft": "aerosonde-hifi"}
    other = plot_split(log, 1)
    assert np.abs(split["elevator"]["moment_estimate"]).max() > 1e-4  # (D^_q moves from the first tick)
    assert not np.allclose(other["elevator"]["moment_estimate"], split["elevator"]["moment_estimate"], rtol=1e-3)
