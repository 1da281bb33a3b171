"""One source for the numbers the documentation quotes about the paper's tasks.

Flies both paper tasks with both laws of ``fixed-time-ftc`` (``extended``: the shipped
``paper_task*.yaml``; ``printed``: ``paper_task*_printed_law.yaml``) on each plant, measures what
docs/controller.md, docs/comparison.md and README.md quote, and writes ``docs/claims.md`` (tables)
and ``flightsim/data/claims.json`` (every number with the decimals it is quoted with).
tests/test_claims.py flies the same runs and holds each number to its quoted precision.

    python -m flightsim.studies.claims [--plants jsbsim,analytic] [--aircraft NAME] [--no-write]

``--aircraft`` flies the same scenarios on another aircraft of aircraft/ (for example a
high-fidelity model once it exists), with the scenarios' gains unchanged; the claims are then those
of that aircraft and are written only where ``--md``/``--json`` say (not over the shipped files).

Measured per run (law, task, plant):
- how it ended (``finished`` or the breach: time, UAV, state), the smallest normalised margin;
- the errors of tests/test_paper_tasks.py's windows against the unsmoothed step (worst UAV, deg or m/s);
- along the run, the quadratic form of (34): the feedback term of e_w' e_w' is -g e' M e with
  M = eta_w B rho W B' eta_w^-1 (B = J0^-1 C0, W the input weighting, rho the fault's efficiency):
  the smallest eigenvalue of M's symmetric part (the proof needs it > 0) and the sign of e' M e,
  and the largest |r| / F_r;
- what does the work: per channel, the rms of each term's share of the command (flightsim's
  FixedTimeFTC._terms: the terms of zeta_w in (34), the feedforward, the moment estimate; the terms
  of alpha_v in (30) and the bias estimate), read from the law's arrays after every command (either build).
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from flightsim.aero import control_effectiveness
from flightsim.airframe import load_airframe
from flightsim.atmosphere import isa_density
from flightsim.resources import data_file, shipped_dir

SCENARIOS = shipped_dir("scenarios")
#: the package data the tests hold the documentation to
CLAIMS_JSON = data_file("claims.json")
#: docs/claims.md of the repository: only beside a source checkout installed with ``pip install -e .``
#: (a regular install has no docs/; tests/test_claims.py reads the repository's)
CLAIMS_MD = Path(__file__).resolve().parents[2] / "docs" / "claims.md"

#: (law, task) -> scenario file
RUNS = {
    ("extended", "task1"): "paper_task1_penetration.yaml",
    ("extended", "task2"): "paper_task2_turn_climb.yaml",
    ("printed", "task1"): "paper_task1_printed_law.yaml",
    ("printed", "task2"): "paper_task2_printed_law.yaml",
}
#: runs beyond the tasks: name -> the law and task flown, the plant, and what is changed: ``faults``
#: replace the task's, ``gains`` override its gains, ``terms`` measures the command split too.
#: - a surface locked in place is case 4 of (12) (rho = 0), which the paper claims and its proof,
#:   which divides by rho, does not cover (docs/paper-errata.md, E18): UAV 2's aileron held from 6 s;
#: - the RBF network of (34)-(35) made to act (gamma_w1 1 instead of 1e-6, h_w1 30 instead of 1000).
#: ``scenario`` replaces the task's file, ``uncertainty`` adds a plant uncertainty block; ``hold_terms``:
#: tests/test_claims.py holds the term split too (a short run).
EXTRA: dict[str, dict[str, Any]] = {
    "extended.task2_stuck_aileron.analytic": {"law": "extended", "task": "task2", "plant": "analytic", "faults": [
        {"uav": 2, "channel": "aileron", "kind": "lock_in_place", "start_s": 6.0, "end_s": 18.0}]},
    "extended.task1_rbf_acting.analytic": {"law": "extended", "task": "task1", "plant": "analytic",
                                           "gains": {"h_w1": 30.0, "gamma_w": [1.0, 1.0e-7]}, "terms": True},
    # the high-fidelity aircraft (aircraft/aerosonde-hifi in JSBSim, the controllers on the nominal
    # aerosonde): the paper's speeds are beyond its propulsion (docs/airframe.md), so its cruise scenario
    "extended.hifi_cruise.jsbsim": {"law": "extended", "task": "hifi_cruise", "plant": "jsbsim",
                                    "scenario": "hifi_cruise.yaml", "terms": True, "hold_terms": True},
    # the project's model uncertainty at 30 % (flightsim/uncertainty.py; as the <task>_uncertain30 entries
    # of flightsim/data/bands.yaml): per UAV the plant's mass, inertia and 29 derivatives drawn from
    # uniform [0.7, 1.3], the controllers on the nominal model
    "extended.task2_uncertain30.jsbsim": {"law": "extended", "task": "task2", "plant": "jsbsim",
                                          "uncertainty": {"level": 0.3}, "terms": True},
}  # fmt: skip
#: the error windows of tests/test_paper_tasks.py: (channel, start s, end s)
WINDOWS = {
    "task1": [("theta", 9, 12), ("theta", 16, 18), ("phi", 3, 18), ("psi", 3, 18), ("V", 10, 18)],
    "task2": [("phi", 8, 15), ("theta", 8, 15), ("psi", 8, 15), ("phi", 18, 24), ("theta", 18, 24), ("psi", 18, 24)],
    # scenarios/hifi_cruise.yaml: the 10 deg bank ramped at 4.5 deg/s from 2 s, level again from 6 s,
    # the 2 m/s speed step at 1 m/s^2 from 2 s; each window from 2 s after its step
    "hifi_cruise": [("phi", 4, 6), ("phi", 8, 10), ("theta", 4, 10), ("psi", 4, 10), ("V", 6, 10)],
}
DEG = 180.0 / math.pi
#: the topics the claims do not read, off (the controller's telemetry stays at every tick)
DECIMATION = {f"/uav{{i}}/{n}": 10**9 for n in ("applied", "actuator", "network")}


def _round(x: float, decimals: int) -> float:
    return float(round(x, decimals))


def window_errors(log: Any, task: str) -> dict[str, float]:
    """Worst |error| over the UAVs in each window of ``task`` against the unsmoothed step (deg; V m/s).
    A window the run did not reach is left out."""
    out = {}
    ids = log.uav_ids()
    t = log.uav(ids[0]).state.t
    for ch, lo, hi in WINDOWS[task]:
        worst = None
        for i in ids:
            x, r = log.uav(i).state[ch], log.uav(i).reference[ch + "_step"]
            n = min(len(x), len(r))
            e = x[:n] - r[:n]
            if ch != "V":
                e = np.degrees((e + math.pi) % (2 * math.pi) - math.pi)
            m = (t[:n] >= lo) & (t[:n] <= hi)
            if m.any():
                worst = max(worst or 0.0, float(np.max(np.abs(e[m]))))
        if worst is not None and t[-1] >= hi:
            out[f"{ch}_{lo}_{hi}"] = worst
    return out


def quadratic_form(log: Any, airframe: Any, rho_air: dict[int, float], weighting: str) -> dict[str, float]:
    """Along the run, over every UAV and tick: the smallest eigenvalue of the symmetric part of
    M = eta B W B' eta^-1 normalised by lambda_min(B W B') (so 1 means no loss, < 0 indefinite), the
    first time it is < 0, the share of ticks with e' M e < 0, and the largest |r| / F_r."""
    lam_min, first_neg, n_neg, n_all, r_max = math.inf, math.inf, 0, 0, 0.0
    for i in log.uav_ids():
        c, s = log.uav(i).controller, log.uav(i).state
        n = min(len(c.t), len(s.t))
        F_r = float(log.scenario_model().constraints.rates_degps.r) / DEG
        for k in range(0, n, 5):
            V = float(s.V[k])
            C0 = np.array(control_effectiveness(airframe, 0.5 * rho_air[i] * V * V))
            B = np.linalg.inv(np.array(airframe.inertia)) @ C0
            W = np.diag(1.0 / (B**2).sum(0)) if weighting != "none" else np.eye(3)
            eta = np.array([c[f"eta_w_{a}"][k] for a in "pqr"])
            M = np.diag(eta) @ B @ W @ B.T @ np.diag(1.0 / eta)
            ref = np.linalg.eigvalsh(B @ W @ B.T)[0]
            lm = float(np.linalg.eigvalsh(0.5 * (M + M.T))[0]) / ref
            e = np.array([c[f"e_w_{a}"][k] for a in "pqr"])
            lam_min = min(lam_min, lm)
            if lm < 0.0:
                first_neg = min(first_neg, float(c.t[k]))
            n_neg += int(e @ M @ e < 0.0)
            n_all += 1
            r_max = max(r_max, abs(float(s.r[k])) / F_r)
    return {"lambda_min_rel": lam_min, "first_indefinite_s": first_neg, "share_negative": n_neg / max(n_all, 1),
            "r_over_F_max": r_max}  # fmt: skip


def positivity_caps(
    airframe: Any, weighting: str, F: tuple[float, float, float], V: float = 40.0, rho: float = 1.225
) -> dict[str, float | None]:
    """Per body axis alone, the largest |w_k| / F_k below which the symmetric part of
    M = eta_w B W B' eta_w^-1 (the feedback term of (34)'s e_w subsystem, rho = I) stays positive
    definite, with the other rates 0 (bisection to 1e-4); None when it stays so up to the bound. B
    scales with the dynamic pressure as a whole, and positivity does not depend on a positive scalar,
    so neither do these (V in m/s and rho in kg/m^3 only fix the shape of B)."""
    B = np.linalg.inv(np.array(airframe.inertia)) @ np.array(control_effectiveness(airframe, 0.5 * rho * V * V))
    W = np.diag(1.0 / (B**2).sum(0)) if weighting != "none" else np.eye(3)
    Fa = np.array(F)

    def lam(k: int, s: float) -> float:
        w = np.zeros(3)
        w[k] = s * Fa[k]
        eta = (Fa**2 + w**2) / (Fa**2 - w**2) ** 2
        M = np.diag(eta) @ B @ W @ B.T @ np.diag(1.0 / eta)
        return float(np.linalg.eigvalsh(0.5 * (M + M.T))[0])

    out: dict[str, float | None] = {}
    for k, name in enumerate("pqr"):
        grid = np.linspace(0.0, 0.999, 1000)
        bad = next((x for x in grid if lam(k, x) <= 0.0), None)
        if bad is None:
            out[name] = None
            continue
        lo, hi = 0.0, float(bad)
        while hi - lo > 1e-4:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if lam(k, mid) > 0.0 else (lo, mid)
        out[name] = lo
    return out


def fly_with_terms(loaded: Any, plant: str) -> tuple[Any, Any, dict[int, list]]:
    """Fly ``loaded`` recording every command's split (FixedTimeFTC.term_log)."""
    from flightsim.log.reader import RunLogSink
    from flightsim.scenario import LoadedScenario
    from flightsim.sim import Simulation

    sc = loaded.model
    spec = sc.log.model_copy(update={"decimation": {**sc.log.decimation, **DECIMATION}})
    sc = sc.model_copy(update={"log": spec})
    mem = RunLogSink(path=f"<{loaded.name}-{plant}>")
    sim = Simulation(LoadedScenario(sc, loaded.path, loaded.text), mem, plant=plant, controller="fixed-time-ftc")
    terms = {}
    for i, c in zip(sim.parts.ids, sim.controllers):
        c.term_log = terms[i] = []
    res = sim.run()
    return res, mem.log(), terms


def estimates(log: Any) -> dict[str, float]:
    """How far the adaptive estimates moved over the run, every UAV: the largest |Phi_w^|, |Phi_v^|,
    |g_v^| and |D^| (rad/s^2), and beta^ at the end over beta^ at the start (largest over the UAVs)."""
    out = {"Phi_w_max": 0.0, "Phi_v_max": 0.0, "g_v_max": 0.0, "D_hat_max": 0.0, "beta_w_ratio": 0.0,
           "beta_v_ratio": 0.0}  # fmt: skip
    for i in log.uav_ids():
        c = log.uav(i).controller
        for k in ("Phi_w", "Phi_v", "g_v"):
            out[f"{k}_max"] = max(out[f"{k}_max"], float(np.max(np.abs(c[k]))))
        out["D_hat_max"] = max([out["D_hat_max"]] + [float(np.max(np.abs(c[f"D_hat_{a}"]))) for a in "pqr"])
        for k in ("beta_w", "beta_v"):
            out[f"{k}_ratio"] = max(out[f"{k}_ratio"], float(c[k][-1] / c[k][0]))
    return out


CHANNELS = {"w": ("aileron", "elevator", "rudder"), "v": ("thrust",)}


#: a run that ends early is measured up to this long before its end (s), or up to half its length when
#: that is shorter: the last ticks before a breach, where
#: eta_w -> infinity, would otherwise decide every rms
CUT_BEFORE_END_S = 0.5


def term_rms(terms: dict[int, list], dt: float, t_end: float | None = None) -> dict[str, dict[str, float]]:
    """rms over every UAV and tick of each term's share, per channel: {channel: {term: rms}}
    (deflections in deg, thrust in N); up to ``t_end`` - min(CUT_BEFORE_END_S, ``t_end`` / 2) when
    ``t_end`` is given."""
    out: dict[str, dict[str, float]] = {}
    n = None if t_end is None else max(int((t_end - min(CUT_BEFORE_END_S, 0.5 * t_end)) / dt), 1)
    rows = [r for log in terms.values() for r in log[:n]]
    if not rows:
        return out
    for key in rows[0]:
        loop, name = key.split(".")
        arr = np.array([r[key] for r in rows])
        for k, ch in enumerate(CHANNELS[loop]):
            scale = DEG if loop == "w" else 1.0
            out.setdefault(ch, {})[name] = float(np.sqrt(np.mean(arr[:, k] ** 2))) * scale
    return out


def measure(
    law: str,
    task: str,
    plant: str,
    aircraft: str | None = None,
    terms: bool = True,
    faults: list | None = None,
    gains: dict | None = None,
    scenario: str | None = None,
    uncertainty: dict | None = None,
) -> dict[str, Any]:
    """Every claim of one run (law, task, plant), unrounded (SI except angles in deg); ``faults``
    (scenario entries) replace the task's faults, ``gains`` override fixed-time-ftc's, ``scenario``
    (a file of scenarios/) replaces the task's file (``task`` then names its WINDOWS), ``uncertainty``
    (a scenario ``uncertainty:`` block) is added to the plant, when given."""
    import yaml

    from flightsim.analysis.compare import fly
    from flightsim.scenario import LoadedScenario, load_scenario, parse_scenario

    name = scenario or RUNS[(law, task)]
    loaded = load_scenario(SCENARIOS / name)
    if faults is not None or gains is not None or uncertainty is not None:
        data = yaml.safe_load(loaded.text)
        if faults is not None:
            data["faults"] = faults
        if uncertainty is not None:
            data["uncertainty"] = uncertainty
        data["controller"]["gains"]["fixed-time-ftc"].update(gains or {})
        loaded = LoadedScenario(parse_scenario(data, str(loaded.path)), loaded.path, yaml.safe_dump(data))
    if aircraft is not None:
        loaded = LoadedScenario(loaded.model.model_copy(update={"aircraft": aircraft}), loaded.path, loaded.text)
    if terms:
        res, log, tl = fly_with_terms(loaded, plant)
    else:
        res, log = fly(loaded, plant, "fixed-time-ftc", decimation=DECIMATION)
        tl = {}
    sc = loaded.model
    af = load_airframe(sc.controller.nominal_aircraft or sc.aircraft)  # the model the law's B and W come from
    rho_air = {i: isa_density(sc.origin.altitude_m + u.initial.position_m.height) for i, u in enumerate(sc.uavs, 1)}
    g = sc.controller.gains["fixed-time-ftc"]
    out: dict[str, Any] = {
        "scenario": name,
        "law": log.run.get("law"),
        "additions": log.run.get("additions"),
        "end": res.reason.value,
        "t_end_s": res.t_end,
        "message": res.message,
        "min_margin": min(res.min_margin.values()),
        "errors": window_errors(log, task),
        "quadratic_form": quadratic_form(log, af, rho_air, g.get("input_weighting", "none")),
    }
    out["estimates"] = estimates(log)
    if tl:
        out["terms_rms"] = term_rms(tl, sc.dt_s, None if res.ok else res.t_end)
    return out


def study(plants: tuple[str, ...] = ("jsbsim", "analytic"), aircraft: str | None = None) -> dict[str, Any]:
    """Every run's claims: {"runs": {"<law>.<task>.<plant>": measure(...)}}."""
    runs = {}
    for law, task in RUNS:
        for plant in plants:
            # the term split: once per (law, task), on the first plant
            runs[f"{law}.{task}.{plant}"] = measure(law, task, plant, aircraft, terms=plant == plants[0])
    for key, x in EXTRA.items():
        if x["plant"] in plants:
            runs[key] = measure(x["law"], x["task"], x["plant"], aircraft, x.get("terms", False), x.get("faults"),
                                x.get("gains"), x.get("scenario"), x.get("uncertainty"))  # fmt: skip
    af = load_airframe(aircraft or "aerosonde")
    F = tuple(math.radians(x) for x in (10.0, 10.0, 5.0))  # the tasks' rate bounds
    caps = {w: positivity_caps(af, w, F) for w in ("none", "equalise_scheduled")}
    return {
        "aircraft": aircraft or "as in the scenarios",
        "plants": list(plants),
        "runs": runs,
        "positivity_caps": caps,
        "derived_caps": derived_caps(af, F),
    }


def derived_caps(airframe: Any, F: tuple[float, float, float]) -> dict[str, dict[str, float]]:
    """The extended law's ``rate_command_cap: derived`` for each W: the controller's positivity box
    (controllers.fixed_time_ftc.positivity_box: per-axis limits scaled until sym(M) is positive definite
    on a grid with the box's corners; fractions of the bounds, ``box_scale`` the scale) and the cap
    s_k = min(safety x box_k, rate_command_cap_max) it commands at most, with the shipped tasks' safety
    factor and ceiling (issue 26)."""
    from flightsim.controllers.fixed_time_ftc import cap_matrix, positivity_box
    from flightsim.scenario import load_scenario

    g = load_scenario(SCENARIOS / RUNS[("extended", "task2")]).model.controller.gains["fixed-time-ftc"]
    safety = float(g.get("rate_command_cap_safety", 0.9))
    ceiling = g.get("rate_command_cap_max")  # issue 26's ceiling: s_k = min(safety x box_k, ceiling)
    top = float(ceiling) if ceiling is not None else math.inf
    out = {}
    for w in ("none", "equalise_scheduled"):
        b = positivity_box(cap_matrix(airframe, w), F)
        out[w] = {**{f"box_{a}": b["box"][k] for k, a in enumerate("pqr")}, "box_scale": b["scale"][0],
                  **{f"cap_{a}": min(safety * b["box"][k], top) for k, a in enumerate("pqr")},
                  "safety": safety}  # fmt: skip
    return out


#: how many decimals each quantity is quoted with (docs/claims.md); the test enforces +-1 unit of the
#: last one (0.02 quoted: within [0.01, 0.03])
DECIMALS = {"caps": 2, "errors": 2, "min_margin": 2, "t_end_s": 2, "terms_rms": 3, "lambda_min_rel": 2,
            "share_negative": 2, "r_over_F_max": 2, "first_indefinite_s": 2}  # fmt: skip


#: quantities quoted with significant digits instead (the estimates span many decades); the test
#: enforces +-1 unit of the last one
SIGNIFICANT = {"estimates": 3}


def sig_round(x: float, digits: int) -> float:
    return float(f"{x:.{digits}g}")


def rounded(claims: dict[str, Any]) -> dict[str, Any]:
    """The claims as quoted: every number rounded to its DECIMALS (or SIGNIFICANT digits)."""

    def rnd(key: str, v: Any) -> Any:
        if isinstance(v, dict):
            return {k: rnd(key if key in ("errors", "terms_rms", "estimates") else k, x) for k, x in v.items()}
        if isinstance(v, (float, int)) and not isinstance(v, bool):
            v = float(v)
            if not math.isfinite(v):
                return None
            if key in SIGNIFICANT:
                return sig_round(v, SIGNIFICANT[key])
            return _round(v, DECIMALS.get(key, 3))
        return v

    out = {**claims, "runs": {k: {f: rnd(f, x) for f, x in r.items()} for k, r in claims["runs"].items()}}
    if "derived_caps" in claims:
        out["derived_caps"] = {w: {k: rnd("caps", x) for k, x in c.items()} for w, c in claims["derived_caps"].items()}
    if "positivity_caps" in claims:
        out["positivity_caps"] = {
            w: {k: rnd("caps", x) for k, x in c.items()} for w, c in claims["positivity_caps"].items()
        }
    return out


def terms_held(key: str) -> bool:
    """Whether tests/test_claims.py flies run ``key`` and holds its term split: the
    printed law's runs (they end early) and the EXTRA runs with ``hold_terms`` (short ones)."""
    return EXTRA[key].get("hold_terms", False) if key in EXTRA else key.startswith("printed.")


def _fmt(x: Any, d: int = 2) -> str:
    return "-" if x is None else f"{x:.{d}f}"


def render(claims: dict[str, Any]) -> str:
    """docs/claims.md from the rounded claims."""
    runs = claims["runs"]
    plants = claims["plants"]
    L = ["# The numbers the docs quote (generated)", "",
         "Written by `python -m flightsim.studies.claims` (do not edit by hand); the same numbers in",
         "`flightsim/data/claims.json`; `tests/test_claims.py` flies the runs and holds each number to +-1 unit",
         f"of its last quoted digit. Aircraft: {claims['aircraft']}. `extended` = the shipped `paper_task*.yaml`",
         "(the printed law plus the additions listed); `printed` = `paper_task*_printed_law.yaml` (no addition).",
         "Errors against the unsmoothed step, worst of the three UAVs (deg; V in m/s).", ""]  # fmt: skip
    L += ["## How each run ends", "", "| law | task | plant | additions | end | t (s) | min margin |",
          "|---|---|---|---|---|---|---|"]  # fmt: skip
    for key, r in runs.items():
        law, task, plant = key.split(".")
        end = r["end"] if r["end"] == "finished" else f"{r['end']}: {r['message']}"
        L.append(f"| {law} | {task} | {plant} | {r['additions'] or 'none'} | {end} | {_fmt(r['t_end_s'])} "
                 f"| {_fmt(r['min_margin'])} |")  # fmt: skip
    for task in ("task1", "task2"):
        keys = [f"{law}.{task}.{p}" for law in ("extended", "printed") for p in plants]
        cols = [w for w in runs[keys[0]]["errors"]]
        L += ["", f"## {task}: errors in the windows of tests/test_paper_tasks.py", "",
              "| law, plant | " + " | ".join(c.replace("_", " ", 1).replace("_", "-") + " s" for c in cols) + " |",
              "|---|" + "---|" * len(cols)]  # fmt: skip
        for k in keys:
            e = runs[k]["errors"]
            L.append(f"| {k.split('.')[0]}, {k.split('.')[2]} | " + " | ".join(_fmt(e.get(c)) for c in cols) + " |")
    L += ["", "## The quadratic form of (34) along each run", "",
          "lambda = the smallest eigenvalue of sym(eta_w B W B' eta_w^-1) over lambda_min(B W B') (1: no loss;",
          "< 0: the feedback term of the e_w subsystem can inject energy, the barrier proof's step fails);",
          "first t it is < 0; share of ticks (every 5th) with e' M e < 0; largest |r| / F_r.", "",
          "| law | task | plant | min lambda | first t < 0 (s) | share e'Me < 0 | max abs(r) / F_r |",
          "|---|---|---|---|---|---|---|"]  # fmt: skip
    for key, r in runs.items():
        q = r["quadratic_form"]
        L.append(f"| {' | '.join(key.split('.'))} | {_fmt(q['lambda_min_rel'])} | {_fmt(q['first_indefinite_s'])} "
                 f"| {_fmt(q['share_negative'])} | {_fmt(q['r_over_F_max'])} |")  # fmt: skip
    caps = claims.get("positivity_caps")
    if caps:
        L += ["", "Where the positivity condition ends, per axis alone (`positivity_caps`: the largest |w_k| / F_k",
              "with sym(M) positive definite, the other rates 0; `-`: up to the bound; rate bounds 10, 10, 5 deg/s;",
              "the same at any speed and density):", "",
              "| W | p | q | r |", "|---|---|---|---|"]  # fmt: skip
        for w, c in caps.items():
            L.append(f"| {w} | " + " | ".join(_fmt(c[k]) for k in "pqr") + " |")
    dc = claims.get("derived_caps")
    if dc:
        L += ["", "The extended law's `rate_command_cap: derived` (controllers/fixed_time_ftc.py, `positivity_box`):",
              "the box of rates (fractions of the bounds, every axis at once) on which sym(M) is positive definite",
              "at every point of an 11^3 grid with its corners (the per-axis limits times box scale; 0.99: the",
              "search's end), and the cap = min(safety x box, the ceiling rate_command_cap_max of issue 26)",
              "that the virtual rate command of (54) is held to:", "",
              "| W | box p | box q | box r | box scale | safety | cap p | cap q | cap r |",
              "|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for w, c in dc.items():
            L.append(f"| {w} | " + " | ".join(_fmt(c[k]) for k in ("box_p", "box_q", "box_r", "box_scale", "safety",
                                                                      "cap_p", "cap_q", "cap_r")) + " |")  # fmt: skip
    L += ["", "## How far the adaptive estimates moved", "",
          "Largest |Phi_w^| (35), |Phi_v^| (31), |g_v^| (32), |D^| (rad/s^2) over every UAV and tick; beta^ at the",
          "end of the run over its initial value (largest over the UAVs; 1: it did not move).", "",
          "| law | task | plant | Phi_w max | Phi_v max | g_v max | D^ max | beta_w end/start | beta_v end/start |",
          "|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for key, r in runs.items():
        e = r["estimates"]
        L.append(f"| {' | '.join(key.split('.'))} | " + " | ".join(f"{e[k]:.3g}" for k in ("Phi_w_max", "Phi_v_max",
                 "g_v_max", "D_hat_max", "beta_w_ratio", "beta_v_ratio")) + " |")  # fmt: skip
    L += ["", "## What does the work: rms of each term's share of the command", "",
          "Per channel, over every UAV and tick of the run (flown on the first plant): the feedback deflection",
          "of (34) split by each term's share of |zeta_w|^2 (fixed_time = K4, K5 terms; coupling = lambda K1",
          "(R2^-1)' eta_phi xi_phi; nominal = eta_w J0^-1 (gyro + N0); mu; rbf = the Phi_w term (35); young =",
          "the h_w2 term; filter = -xi_wd'), the feedforward (trim and sideslip) and the moment estimate",
          "-B^-1 D^; the sum of these is the command. beta_effect (not in the sum): command less the command",
          "with beta_w^ at its initial value. Thrust (30): alpha_v's terms, the bias estimate g^_v. deg; N.",
          f"A run that breaches is measured up to {CUT_BEFORE_END_S:g} s before the breach, or up to half its length",
          "when that is shorter (eta_w grows without bound there and its last ticks would decide every rms).",
          "tests/test_claims.py holds the rows of the printed law's runs and of the extra runs marked `held`;",
          "the others (the extended law's full runs) are the study's output.",
          ""]  # fmt: skip
    for key, r in runs.items():
        if "terms_rms" not in r:
            continue
        tr = r["terms_rms"]
        names = list(tr["aileron"])
        held = " (held)" if terms_held(key) else ""
        L += [f"{key}{held}:", "", "| channel | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
        for ch in ("aileron", "elevator", "rudder"):
            L.append(f"| {ch} | " + " | ".join(_fmt(tr[ch][n], 3) for n in names) + " |")
        vn = list(tr["thrust"])
        L += ["", "| thrust | " + " | ".join(vn) + " |", "|---|" + "---|" * len(vn),
              "| N | " + " | ".join(_fmt(tr["thrust"][n], 3) for n in vn) + " |", ""]  # fmt: skip
    return "\n".join(L) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plants", default="jsbsim,analytic")
    ap.add_argument("--aircraft", default=None, help="fly the scenarios on this aircraft instead of theirs")
    ap.add_argument("--md", default=None, help=f"output Markdown (default {CLAIMS_MD}, or none with --aircraft)")
    ap.add_argument("--json", default=None, help=f"output JSON (default {CLAIMS_JSON}, or none with --aircraft)")
    a = ap.parse_args()
    md_path = a.md or (None if a.aircraft else CLAIMS_MD)
    js_path = a.json or (None if a.aircraft else CLAIMS_JSON)
    if md_path == CLAIMS_MD and not CLAIMS_MD.parent.is_dir():
        ap.error(f"{CLAIMS_MD.parent} does not exist: the shipped claims are rewritten from a source checkout "
                 "installed with pip install -e . (or give --md and --json)")  # fmt: skip
    claims = rounded(study(tuple(p.strip() for p in a.plants.split(",") if p.strip()), a.aircraft))
    text = json.dumps(claims, indent=1, sort_keys=True) + "\n"
    md = render(json.loads(text))  # from the JSON as written, so that the two agree (tests/test_claims.py)
    if md_path:
        Path(md_path).write_text(md)
    if js_path:
        Path(js_path).write_text(text)
    print(md)


if __name__ == "__main__":
    main()
