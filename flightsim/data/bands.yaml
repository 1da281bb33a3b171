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
      V.settling_time_s: {max: 11, diff: 0.1, unit: "s", why: "measured 8.233 + max(25 %, 0.1); diff measured 0.000191, band max(3 x, 0.1)"}
      V.overshoot_pct: {max: 1, diff: 1, unit: "%", why: "measured 0 + max(25 %, 1); diff measured 0, band max(3 x, 1)"}
      V.steady_state_error: {max: 0.15, diff: 0.05, unit: "m/s", why: "measured 0.0909 + max(25 %, 0.05); diff measured 2.95e-05, band max(3 x, 0.05)"}
      V.rmse: {max: 0.31, diff: 0.05, unit: "m/s", why: "measured 0.2401 + max(25 %, 0.05); diff measured 9.82e-05, band max(3 x, 0.05)"}
      V.max_abs_error: {max: 1.1, diff: 0.05, unit: "m/s", why: "measured 0.8681 + max(25 %, 0.05); diff measured 0.00189, band max(3 x, 0.05)"}
      phi.settling_time_s: {max: 0.3, diff: 0.1, unit: "s", why: "measured 0.1934 + max(25 %, 0.1); diff measured 0.000186, band max(3 x, 0.1)"}
      phi.overshoot_pct: {max: 20, diff: 1, none_ok: true, unit: "%", why: "measured 15.87 + max(25 %, 1); diff measured 0.0719, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      phi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0006835 + max(25 %, 0.05); diff measured 0.000432, band max(3 x, 0.05)"}
      phi.rmse: {max: 0.15, diff: 0.05, unit: "deg", why: "measured 0.09016 + max(25 %, 0.05); diff measured 0.000187, band max(3 x, 0.05)"}
      phi.max_abs_error: {max: 1.3, diff: 0.05, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.000742, band max(3 x, 0.05)"}
      theta.settling_time_s: {max: 3.3, diff: 0.1, unit: "s", why: "measured 2.577 + max(25 %, 0.1); diff measured 0.001, band max(3 x, 0.1)"}
      theta.overshoot_pct: {max: 1.3, diff: 1, unit: "%", why: "measured 0.2339 + max(25 %, 1); diff measured 0.0594, band max(3 x, 1)"}
      theta.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0005556 + max(25 %, 0.05); diff measured 0.000273, band max(3 x, 0.05)"}
      theta.rmse: {max: 0.076, diff: 0.05, unit: "deg", why: "measured 0.02501 + max(25 %, 0.05); diff measured 0.000701, band max(3 x, 0.05)"}
      theta.max_abs_error: {max: 0.15, diff: 0.05, unit: "deg", why: "measured 0.09371 + max(25 %, 0.05); diff measured 0.00936, band max(3 x, 0.05)"}
      psi.settling_time_s: {max: 0.1, diff: 0.1, unit: "s", why: "measured 0 + max(25 %, 0.1); diff measured 0, band max(3 x, 0.1)"}
      psi.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      psi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0002311 + max(25 %, 0.05); diff measured 0.000209, band max(3 x, 0.05)"}
      psi.rmse: {max: 0.057, diff: 0.05, unit: "deg", why: "measured 0.006747 + max(25 %, 0.05); diff measured 0.000421, band max(3 x, 0.05)"}
      psi.max_abs_error: {max: 0.069, diff: 0.05, unit: "deg", why: "measured 0.01878 + max(25 %, 0.05); diff measured 0.00119, band max(3 x, 0.05)"}
      margins.min: {min: 0.4, diff: 0.01, unit: "1", why: "paper: > 0 (no breach); band: measured 0.5451 - 25 %; diff measured 0.000662, band max(3 x, 0.01)"}
      effort.thrust: {max: 6.800e+04, diff_rel: 0.01, unit: "N^2 s", why: "measured 5.434e+04 + max(25 %, 0); diff measured 0.058 % of analytic, band max(3 x, 1 %)"}
      effort.aileron: {max: 2.0e-05, diff_rel: 0.16, unit: "rad^2 s", why: "measured 1.569e-05 + max(25 %, 0); diff measured 5.1 % of analytic, band max(3 x, 1 %)"}
      effort.elevator: {max: 0.14, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.1113 + max(25 %, 0); diff measured 0.16 % of analytic, band max(3 x, 1 %)"}
      effort.rudder: {max: 7.4e-05, diff_rel: 0.39, unit: "rad^2 s", why: "measured 5.903e-05 + max(25 %, 0); diff measured 13 % of analytic, band max(3 x, 1 %)"}
  paper_task2_turn_climb:
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 2.8, diff: 0.1, unit: "s", why: "measured 2.212 + max(25 %, 0.1); diff measured 0.000384, band max(3 x, 0.1)"}
      V.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      V.steady_state_error: {max: 0.21, diff: 0.05, unit: "m/s", why: "measured 0.1536 + max(25 %, 0.05); diff measured 2.47e-05, band max(3 x, 0.05)"}
      V.rmse: {max: 0.36, diff: 0.05, unit: "m/s", why: "measured 0.2816 + max(25 %, 0.05); diff measured 2.07e-05, band max(3 x, 0.05)"}
      V.max_abs_error: {max: 1.1, diff: 0.05, unit: "m/s", why: "measured 0.8288 + max(25 %, 0.05); diff measured 0.00107, band max(3 x, 0.05)"}
      phi.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.922 + max(25 %, 0.1); diff measured 0.000154, band max(3 x, 0.1)"}
      phi.overshoot_pct: {max: 20, diff: 1, unit: "%", why: "measured 15.87 + max(25 %, 1); diff measured 0.0718, band max(3 x, 1)"}
      phi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0005062 + max(25 %, 0.05); diff measured 0.000315, band max(3 x, 0.05)"}
      phi.rmse: {max: 0.14, diff: 0.05, unit: "deg", why: "measured 0.08564 + max(25 %, 0.05); diff measured 0.000217, band max(3 x, 0.05)"}
      phi.max_abs_error: {max: 1.3, diff: 0.05, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.000742, band max(3 x, 0.05)"}
      theta.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.915 + max(25 %, 0.1); diff measured 0.000119, band max(3 x, 0.1)"}
      theta.overshoot_pct: {max: 1.4, diff: 1, unit: "%", why: "measured 0.3667 + max(25 %, 1); diff measured 0.0185, band max(3 x, 1)"}
      theta.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0005148 + max(25 %, 0.05); diff measured 0.000373, band max(3 x, 0.05)"}
      theta.rmse: {max: 0.074, diff: 0.05, unit: "deg", why: "measured 0.02365 + max(25 %, 0.05); diff measured 9.08e-05, band max(3 x, 0.05)"}
      theta.max_abs_error: {max: 0.18, diff: 0.05, unit: "deg", why: "measured 0.1242 + max(25 %, 0.05); diff measured 0.00647, band max(3 x, 0.05)"}
      psi.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.921 + max(25 %, 0.1); diff measured 0.000315, band max(3 x, 0.1)"}
      psi.overshoot_pct: {max: 1.3, diff: 1, unit: "%", why: "measured 0.2965 + max(25 %, 1); diff measured 0.00473, band max(3 x, 1)"}
      psi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0002696 + max(25 %, 0.05); diff measured 0.000219, band max(3 x, 0.05)"}
      psi.rmse: {max: 0.14, diff: 0.05, unit: "deg", why: "measured 0.08113 + max(25 %, 0.05); diff measured 0.000968, band max(3 x, 0.05)"}
      psi.max_abs_error: {max: 0.43, diff: 0.05, unit: "deg", why: "measured 0.3386 + max(25 %, 0.05); diff measured 0.00353, band max(3 x, 0.05)"}
      margins.min: {min: 0.23, diff: 0.013, unit: "1", why: "paper: > 0 (no breach); band: measured 0.3101 - 25 %; diff measured 0.00404, band max(3 x, 0.01)"}
      effort.thrust: {max: 3.200e+04, diff_rel: 0.01, unit: "N^2 s", why: "measured 2.555e+04 + max(25 %, 0); diff measured 0.00071 % of analytic, band max(3 x, 1 %)"}
      effort.aileron: {max: 0.0094, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.007496 + max(25 %, 0); diff measured 0.032 % of analytic, band max(3 x, 1 %)"}
      effort.elevator: {max: 0.034, diff_rel: 0.023, unit: "rad^2 s", why: "measured 0.02705 + max(25 %, 0); diff measured 0.75 % of analytic, band max(3 x, 1 %)"}
      effort.rudder: {max: 0.017, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.01336 + max(25 %, 0); diff measured 0.14 % of analytic, band max(3 x, 1 %)"}
