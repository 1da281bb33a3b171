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
# Entries <task>_uncertain30 (scenario: the task, uncertainty: the JSBSim plant's block) hold the real
# difference: JSBSim with that seeded plant uncertainty against the analytic plant on the nominal;
# diff: the measured + max(25 %, the floor); diff_min: half the measured where it is >= 10 x the
# same-model difference (the comparison must keep seeing the plant's difference).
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
  paper_task1_penetration_uncertain30:
    scenario: paper_task1_penetration
    uncertainty: {level: 0.3}
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 11, diff: 0.16, diff_min: 0.028, unit: "s", why: "measured 8.233 + max(25 %, 0.1); diff measured 0.0569, band max(+25 %, +0.1); 277 x the same-model diff 0.00021: diff_min half"}
      V.overshoot_pct: {max: 1, diff: 1, unit: "%", why: "measured 0 + max(25 %, 1); diff measured 0, band max(+25 %, +1)"}
      V.steady_state_error: {max: 0.15, diff: 0.063, diff_min: 0.006, unit: "m/s", why: "measured 0.09089 + max(25 %, 0.05); diff measured 0.0121, band max(+25 %, +0.05); 421 x the same-model diff 2.9e-05: diff_min half"}
      V.rmse: {max: 0.31, diff: 0.085, diff_min: 0.017, unit: "m/s", why: "measured 0.2401 + max(25 %, 0.05); diff measured 0.0346, band max(+25 %, +0.05); 352 x the same-model diff 9.8e-05: diff_min half"}
      V.max_abs_error: {max: 1.1, diff: 0.18, diff_min: 0.061, unit: "m/s", why: "measured 0.8663 + max(25 %, 0.05); diff measured 0.123, band max(+25 %, +0.05); 65.3 x the same-model diff 0.0019: diff_min half"}
      phi.settling_time_s: {max: 0.31, diff: 0.12, diff_min: 0.0073, unit: "s", why: "measured 0.2068 + max(25 %, 0.1); diff measured 0.0148, band max(+25 %, +0.1); 77.3 x the same-model diff 0.00019: diff_min half"}
      phi.overshoot_pct: {max: 25, diff: 3.4, diff_min: 1.1, none_ok: true, unit: "%", why: "measured 19.55 + max(25 %, 1); diff measured 2.3, band max(+25 %, +1); 34.4 x the same-model diff 0.067: diff_min half; undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      phi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0006507 + max(25 %, 0.05); diff measured 0.000545, band max(+25 %, +0.05)"}
      phi.rmse: {max: 0.15, diff: 0.055, diff_min: 0.0021, unit: "deg", why: "measured 0.09433 + max(25 %, 0.05); diff measured 0.00426, band max(+25 %, +0.05); 22.4 x the same-model diff 0.00019: diff_min half"}
      phi.max_abs_error: {max: 1.3, diff: 0.063, diff_min: 0.006, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.012, band max(+25 %, +0.05); 17 x the same-model diff 0.00071: diff_min half"}
      theta.settling_time_s: {max: 3.3, diff: 0.11, diff_min: 0.0049, unit: "s", why: "measured 2.583 + max(25 %, 0.1); diff measured 0.00996, band max(+25 %, +0.1); 13.9 x the same-model diff 0.00072: diff_min half"}
      theta.overshoot_pct: {max: 1.3, diff: 1.1, unit: "%", why: "measured 0.2128 + max(25 %, 1); diff measured 0.0377, band max(+25 %, +1)"}
      theta.steady_state_error: {max: 0.052, diff: 0.051, unit: "deg", why: "measured 0.001019 + max(25 %, 0.05); diff measured 0.000529, band max(+25 %, +0.05)"}
      theta.rmse: {max: 0.094, diff: 0.073, diff_min: 0.011, unit: "deg", why: "measured 0.04369 + max(25 %, 0.05); diff measured 0.0227, band max(+25 %, +0.05); 39.4 x the same-model diff 0.00058: diff_min half"}
      theta.max_abs_error: {max: 0.22, diff: 0.15, diff_min: 0.046, unit: "deg", why: "measured 0.1654 + max(25 %, 0.05); diff measured 0.0928, band max(+25 %, +0.05); 10.7 x the same-model diff 0.0086: diff_min half"}
      psi.settling_time_s: {max: 0.1, diff: 0.1, unit: "s", why: "measured 0 + max(25 %, 0.1); diff measured 0, band max(+25 %, +0.1)"}
      psi.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(+25 %, +1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      psi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0004833 + max(25 %, 0.05); diff measured 0.000395, band max(+25 %, +0.05)"}
      psi.rmse: {max: 0.057, diff: 0.052, unit: "deg", why: "measured 0.006953 + max(25 %, 0.05); diff measured 0.00161, band max(+25 %, +0.05)"}
      psi.max_abs_error: {max: 0.07, diff: 0.054, unit: "deg", why: "measured 0.01932 + max(25 %, 0.05); diff measured 0.00359, band max(+25 %, +0.05)"}
      margins.min: {min: 0.39, diff: 0.029, unit: "1", why: "paper: > 0 (no breach); band: measured 0.5286 - 25 %; diff measured 0.0182, band max(+25 %, +0.01)"}
      effort.thrust: {max: 6.800e+04, diff_rel: 0.45, diff_min: 9.7e+03, unit: "N^2 s", why: "measured 5.431e+04 + max(25 %, 0); diff measured 36 % of analytic, band max(+25 %, +1 %-point); 621 x the same-model diff 31: diff_min half"}
      effort.aileron: {max: 3.6e-05, diff_rel: 0.95, diff_min: 6.0e-06, unit: "rad^2 s", why: "measured 2.814e-05 + max(25 %, 0); diff measured 75.3 % of analytic, band max(+25 %, +1 %-point); 144 x the same-model diff 8.4e-08: diff_min half"}
      effort.elevator: {max: 0.63, diff_rel: 4.4, diff_min: 0.19, unit: "rad^2 s", why: "measured 0.4977 + max(25 %, 0); diff measured 349 % of analytic, band max(+25 %, +1 %-point); 2.13e+03 x the same-model diff 0.00018: diff_min half"}
      effort.rudder: {max: 9.3e-05, diff_rel: 1.1, unit: "rad^2 s", why: "measured 7.37e-05 + max(25 %, 0); diff measured 80.7 % of analytic, band max(+25 %, +1 %-point)"}
  paper_task2_turn_climb_uncertain30:
    scenario: paper_task2_turn_climb
    uncertainty: {level: 0.3}
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 2.9, diff: 0.56, diff_min: 0.22, unit: "s", why: "measured 2.269 + max(25 %, 0.1); diff measured 0.447, band max(+25 %, +0.1); 527 x the same-model diff 0.00085: diff_min half"}
      V.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(+25 %, +1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      V.steady_state_error: {max: 0.21, diff: 0.063, diff_min: 0.0061, unit: "m/s", why: "measured 0.1587 + max(25 %, 0.05); diff measured 0.0123, band max(+25 %, +0.05); 636 x the same-model diff 1.9e-05: diff_min half"}
      V.rmse: {max: 0.38, diff: 0.075, diff_min: 0.012, unit: "m/s", why: "measured 0.2981 + max(25 %, 0.05); diff measured 0.0249, band max(+25 %, +0.05); 1.25e+03 x the same-model diff 2e-05: diff_min half"}
      V.max_abs_error: {max: 1.1, diff: 0.11, diff_min: 0.028, unit: "m/s", why: "measured 0.8347 + max(25 %, 0.05); diff measured 0.0564, band max(+25 %, +0.05); 52.4 x the same-model diff 0.0011: diff_min half"}
      phi.settling_time_s: {max: 3.7, diff: 0.11, diff_min: 0.0013, unit: "s", why: "measured 2.919 + max(25 %, 0.1); diff measured 0.00275, band max(+25 %, +0.1); 16.3 x the same-model diff 0.00017: diff_min half"}
      phi.overshoot_pct: {max: 24, diff: 2.9, diff_min: 0.93, unit: "%", why: "measured 19.13 + max(25 %, 1); diff measured 1.88, band max(+25 %, +1); 28 x the same-model diff 0.067: diff_min half"}
      phi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0006718 + max(25 %, 0.05); diff measured 0.000384, band max(+25 %, +0.05)"}
      phi.rmse: {max: 0.14, diff: 0.056, diff_min: 0.0028, unit: "deg", why: "measured 0.08929 + max(25 %, 0.05); diff measured 0.00562, band max(+25 %, +0.05); 52.5 x the same-model diff 0.00011: diff_min half"}
      phi.max_abs_error: {max: 1.3, diff: 0.074, diff_min: 0.011, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.0232, band max(+25 %, +0.05); 32.8 x the same-model diff 0.00071: diff_min half"}
      theta.settling_time_s: {max: 3.7, diff: 0.11, unit: "s", why: "measured 2.918 + max(25 %, 0.1); diff measured 0.00246, band max(+25 %, +0.1)"}
      theta.overshoot_pct: {max: 1.5, diff: 1.2, diff_min: 0.06, unit: "%", why: "measured 0.4851 + max(25 %, 1); diff measured 0.122, band max(+25 %, +1); 10.7 x the same-model diff 0.011: diff_min half"}
      theta.steady_state_error: {max: 0.052, diff: 0.052, unit: "deg", why: "measured 0.001589 + max(25 %, 0.05); diff measured 0.00118, band max(+25 %, +0.05)"}
      theta.rmse: {max: 0.078, diff: 0.054, unit: "deg", why: "measured 0.02743 + max(25 %, 0.05); diff measured 0.00385, band max(+25 %, +0.05)"}
      theta.max_abs_error: {max: 0.21, diff: 0.082, diff_min: 0.015, unit: "deg", why: "measured 0.1532 + max(25 %, 0.05); diff measured 0.0313, band max(+25 %, +0.05); 20.8 x the same-model diff 0.0015: diff_min half"}
      psi.settling_time_s: {max: 3.7, diff: 0.11, unit: "s", why: "measured 2.92 + max(25 %, 0.1); diff measured 0.0025, band max(+25 %, +0.1)"}
      psi.overshoot_pct: {max: 1.4, diff: 1.1, unit: "%", why: "measured 0.308 + max(25 %, 1); diff measured 0.048, band max(+25 %, +1)"}
      psi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.000695 + max(25 %, 0.05); diff measured 0.000481, band max(+25 %, +0.05)"}
      psi.rmse: {max: 0.12, diff: 0.062, unit: "deg", why: "measured 0.06223 + max(25 %, 0.05); diff measured 0.0111, band max(+25 %, +0.05)"}
      psi.max_abs_error: {max: 0.37, diff: 0.094, unit: "deg", why: "measured 0.2892 + max(25 %, 0.05); diff measured 0.0431, band max(+25 %, +0.05)"}
      margins.min: {min: 0.22, diff: 0.013, unit: "1", why: "paper: > 0 (no breach); band: measured 0.2995 - 25 %; diff measured 0.00252, band max(+25 %, +0.01)"}
      effort.thrust: {max: 4.000e+04, diff_rel: 0.3, diff_min: 3.0e+03, unit: "N^2 s", why: "measured 3.139e+04 + max(25 %, 0); diff measured 23.8 % of analytic, band max(+25 %, +1 %-point); 1.32e+04 x the same-model diff 0.46: diff_min half"}
      effort.aileron: {max: 0.015, diff_rel: 0.68, diff_min: 0.002, unit: "rad^2 s", why: "measured 0.01158 + max(25 %, 0); diff measured 53.7 % of analytic, band max(+25 %, +1 %-point); 957 x the same-model diff 4.2e-06: diff_min half"}
      effort.elevator: {max: 0.22, diff_rel: 6.7, diff_min: 0.071, unit: "rad^2 s", why: "measured 0.1707 + max(25 %, 0); diff measured 535 % of analytic, band max(+25 %, +1 %-point); 765 x the same-model diff 0.00019: diff_min half"}
      effort.rudder: {max: 0.046, diff_rel: 2.2, diff_min: 0.011, unit: "rad^2 s", why: "measured 0.03669 + max(25 %, 0); diff measured 173 % of analytic, band max(+25 %, +1 %-point); 793 x the same-model diff 2.9e-05: diff_min half"}
