# CI bands: tests/test_ci_bands.py flies each task with its shipped controller on both plants and
# fails when a run ends early, any constraint is reached, or a metric leaves its band; `flightsim
# compare-plants` prints the same check. Format and semantics: flightsim/analysis/bands.py.
# Metrics (flightsim.analysis.compare.flat_metrics) per UAV, against the prefiltered reference;
# angles in deg here (converted to rad when loaded). Each value band holds on both plants for every UAV.
# Rule (python -m flightsim.studies.bands regenerates this file from fresh runs):
# - max: the worst measured value over plants and UAVs + max(25 %, a floor: 0.05 deg, 0.05 m/s,
#   0.1 s, 1 %-point); margins.min: the paper guarantees > 0, the band is measured - 25 %;
# - diff (the cross-check, |JSBSim - analytic| per UAV): max(3 x the measured largest, the floor);
#   effort: diff_rel, max(3 x the measured relative difference, 1 %);
# - none_ok: the metric is undefined on some UAV in the measured runs (why given).
# Measured on the committed code (2-core machine, deterministic runs, so the numbers do not depend on it).
tasks:
  paper_task1_penetration:
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 11, diff: 0.1, unit: "s", why: "measured 8.233 + max(25 %, 0.1); diff measured 0.000205, band max(3 x, 0.1)"}
      V.overshoot_pct: {max: 1, diff: 1, unit: "%", why: "measured 0 + max(25 %, 1); diff measured 0, band max(3 x, 1)"}
      V.steady_state_error: {max: 0.15, diff: 0.05, unit: "m/s", why: "measured 0.09089 + max(25 %, 0.05); diff measured 2.88e-05, band max(3 x, 0.05)"}
      V.rmse: {max: 0.31, diff: 0.05, unit: "m/s", why: "measured 0.2401 + max(25 %, 0.05); diff measured 9.85e-05, band max(3 x, 0.05)"}
      V.max_abs_error: {max: 1.1, diff: 0.05, unit: "m/s", why: "measured 0.8681 + max(25 %, 0.05); diff measured 0.00189, band max(3 x, 0.05)"}
      phi.settling_time_s: {max: 0.3, diff: 0.1, unit: "s", why: "measured 0.1922 + max(25 %, 0.1); diff measured 0.000191, band max(3 x, 0.1)"}
      phi.overshoot_pct: {max: 22, diff: 1, none_ok: true, unit: "%", why: "measured 17.32 + max(25 %, 1); diff measured 0.067, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      phi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0006507 + max(25 %, 0.05); diff measured 0.000483, band max(3 x, 0.05)"}
      phi.rmse: {max: 0.15, diff: 0.05, unit: "deg", why: "measured 0.09019 + max(25 %, 0.05); diff measured 0.00019, band max(3 x, 0.05)"}
      phi.max_abs_error: {max: 1.3, diff: 0.05, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.000709, band max(3 x, 0.05)"}
      theta.settling_time_s: {max: 3.3, diff: 0.1, unit: "s", why: "measured 2.581 + max(25 %, 0.1); diff measured 0.000719, band max(3 x, 0.1)"}
      theta.overshoot_pct: {max: 1.3, diff: 1, unit: "%", why: "measured 0.2048 + max(25 %, 1); diff measured 0.0373, band max(3 x, 1)"}
      theta.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0007545 + max(25 %, 0.05); diff measured 0.000503, band max(3 x, 0.05)"}
      theta.rmse: {max: 0.073, diff: 0.05, unit: "deg", why: "measured 0.02258 + max(25 %, 0.05); diff measured 0.000575, band max(3 x, 0.05)"}
      theta.max_abs_error: {max: 0.14, diff: 0.05, unit: "deg", why: "measured 0.08736 + max(25 %, 0.05); diff measured 0.00864, band max(3 x, 0.05)"}
      psi.settling_time_s: {max: 0.1, diff: 0.1, unit: "s", why: "measured 0 + max(25 %, 0.1); diff measured 0, band max(3 x, 0.1)"}
      psi.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      psi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0006774 + max(25 %, 0.05); diff measured 0.000589, band max(3 x, 0.05)"}
      psi.rmse: {max: 0.057, diff: 0.05, unit: "deg", why: "measured 0.006953 + max(25 %, 0.05); diff measured 0.000364, band max(3 x, 0.05)"}
      psi.max_abs_error: {max: 0.07, diff: 0.05, unit: "deg", why: "measured 0.01932 + max(25 %, 0.05); diff measured 0.00159, band max(3 x, 0.05)"}
      margins.min: {min: 0.4, diff: 0.01, unit: "1", why: "paper: > 0 (no breach); band: measured 0.545 - 25 %; diff measured 0.00302, band max(3 x, 0.01)"}
      effort.thrust: {max: 6.800e+04, diff_rel: 0.01, unit: "N^2 s", why: "measured 5.434e+04 + max(25 %, 0); diff measured 0.058 % of analytic, band max(3 x, 1 %)"}
      effort.aileron: {max: 2.1e-05, diff_rel: 0.029, unit: "rad^2 s", why: "measured 1.606e-05 + max(25 %, 0); diff measured 0.94 % of analytic, band max(3 x, 1 %)"}
      effort.elevator: {max: 0.14, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.1113 + max(25 %, 0); diff measured 0.16 % of analytic, band max(3 x, 1 %)"}
      effort.rudder: {max: 9.3e-05, diff_rel: 0.34, unit: "rad^2 s", why: "measured 7.37e-05 + max(25 %, 0); diff measured 11 % of analytic, band max(3 x, 1 %)"}
  paper_task2_turn_climb:
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 2.8, diff: 0.1, unit: "s", why: "measured 2.212 + max(25 %, 0.1); diff measured 0.000848, band max(3 x, 0.1)"}
      V.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      V.steady_state_error: {max: 0.21, diff: 0.05, unit: "m/s", why: "measured 0.1536 + max(25 %, 0.05); diff measured 1.94e-05, band max(3 x, 0.05)"}
      V.rmse: {max: 0.36, diff: 0.05, unit: "m/s", why: "measured 0.2816 + max(25 %, 0.05); diff measured 1.99e-05, band max(3 x, 0.05)"}
      V.max_abs_error: {max: 1.1, diff: 0.05, unit: "m/s", why: "measured 0.8288 + max(25 %, 0.05); diff measured 0.00107, band max(3 x, 0.05)"}
      phi.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.919 + max(25 %, 0.1); diff measured 0.000169, band max(3 x, 0.1)"}
      phi.overshoot_pct: {max: 22, diff: 1, unit: "%", why: "measured 17.32 + max(25 %, 1); diff measured 0.067, band max(3 x, 1)"}
      phi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0006718 + max(25 %, 0.05); diff measured 0.000456, band max(3 x, 0.05)"}
      phi.rmse: {max: 0.14, diff: 0.05, unit: "deg", why: "measured 0.08425 + max(25 %, 0.05); diff measured 0.000107, band max(3 x, 0.05)"}
      phi.max_abs_error: {max: 1.3, diff: 0.05, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.000709, band max(3 x, 0.05)"}
      theta.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.919 + max(25 %, 0.1); diff measured 0.000756, band max(3 x, 0.1)"}
      theta.overshoot_pct: {max: 1.4, diff: 1, unit: "%", why: "measured 0.3634 + max(25 %, 1); diff measured 0.0114, band max(3 x, 1)"}
      theta.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0005209 + max(25 %, 0.05); diff measured 0.000404, band max(3 x, 0.05)"}
      theta.rmse: {max: 0.074, diff: 0.05, unit: "deg", why: "measured 0.02391 + max(25 %, 0.05); diff measured 0.000401, band max(3 x, 0.05)"}
      theta.max_abs_error: {max: 0.19, diff: 0.05, unit: "deg", why: "measured 0.1375 + max(25 %, 0.05); diff measured 0.00151, band max(3 x, 0.05)"}
      psi.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.921 + max(25 %, 0.1); diff measured 0.000896, band max(3 x, 0.1)"}
      psi.overshoot_pct: {max: 1.3, diff: 1, unit: "%", why: "measured 0.2927 + max(25 %, 1); diff measured 0.00828, band max(3 x, 1)"}
      psi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.000695 + max(25 %, 0.05); diff measured 0.000391, band max(3 x, 0.05)"}
      psi.rmse: {max: 0.11, diff: 0.05, unit: "deg", why: "measured 0.05116 + max(25 %, 0.05); diff measured 0.00194, band max(3 x, 0.05)"}
      psi.max_abs_error: {max: 0.31, diff: 0.05, unit: "deg", why: "measured 0.2461 + max(25 %, 0.05); diff measured 0.00852, band max(3 x, 0.05)"}
      margins.min: {min: 0.22, diff: 0.01, unit: "1", why: "paper: > 0 (no breach); band: measured 0.2995 - 25 %; diff measured 0.00225, band max(3 x, 0.01)"}
      effort.thrust: {max: 3.200e+04, diff_rel: 0.01, unit: "N^2 s", why: "measured 2.555e+04 + max(25 %, 0); diff measured 0.0018 % of analytic, band max(3 x, 1 %)"}
      effort.aileron: {max: 0.0095, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.007541 + max(25 %, 0); diff measured 0.056 % of analytic, band max(3 x, 1 %)"}
      effort.elevator: {max: 0.034, diff_rel: 0.021, unit: "rad^2 s", why: "measured 0.02707 + max(25 %, 0); diff measured 0.7 % of analytic, band max(3 x, 1 %)"}
      effort.rudder: {max: 0.017, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.01346 + max(25 %, 0); diff measured 0.22 % of analytic, band max(3 x, 1 %)"}
