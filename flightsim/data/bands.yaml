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
  paper_task1_penetration_uncertain30:
    scenario: paper_task1_penetration
    uncertainty: {level: 0.3}
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 11, diff: 0.16, diff_min: 0.028, unit: "s", why: "measured 8.233 + max(25 %, 0.1); diff measured 0.0571, band max(+25 %, +0.1); 299 x the same-model diff 0.00019: diff_min half"}
      V.overshoot_pct: {max: 1, diff: 1, unit: "%", why: "measured 0 + max(25 %, 1); diff measured 0, band max(+25 %, +1)"}
      V.steady_state_error: {max: 0.15, diff: 0.063, diff_min: 0.006, unit: "m/s", why: "measured 0.0909 + max(25 %, 0.05); diff measured 0.0121, band max(+25 %, +0.05); 411 x the same-model diff 2.9e-05: diff_min half"}
      V.rmse: {max: 0.31, diff: 0.085, diff_min: 0.017, unit: "m/s", why: "measured 0.2401 + max(25 %, 0.05); diff measured 0.0347, band max(+25 %, +0.05); 353 x the same-model diff 9.8e-05: diff_min half"}
      V.max_abs_error: {max: 1.1, diff: 0.18, diff_min: 0.061, unit: "m/s", why: "measured 0.8663 + max(25 %, 0.05); diff measured 0.123, band max(+25 %, +0.05); 65.3 x the same-model diff 0.0019: diff_min half"}
      phi.settling_time_s: {max: 0.31, diff: 0.12, diff_min: 0.0074, unit: "s", why: "measured 0.2082 + max(25 %, 0.1); diff measured 0.0149, band max(+25 %, +0.1); 80.5 x the same-model diff 0.00019: diff_min half"}
      phi.overshoot_pct: {max: 23, diff: 3.1, diff_min: 1, none_ok: true, unit: "%", why: "measured 17.8 + max(25 %, 1); diff measured 2.01, band max(+25 %, +1); 27.9 x the same-model diff 0.072: diff_min half; undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      phi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0006835 + max(25 %, 0.05); diff measured 0.00046, band max(+25 %, +0.05)"}
      phi.rmse: {max: 0.15, diff: 0.055, diff_min: 0.002, unit: "deg", why: "measured 0.09425 + max(25 %, 0.05); diff measured 0.00416, band max(+25 %, +0.05); 22.3 x the same-model diff 0.00019: diff_min half"}
      phi.max_abs_error: {max: 1.3, diff: 0.062, diff_min: 0.0058, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.0118, band max(+25 %, +0.05); 15.9 x the same-model diff 0.00074: diff_min half"}
      theta.settling_time_s: {max: 3.3, diff: 0.12, diff_min: 0.0063, unit: "s", why: "measured 2.579 + max(25 %, 0.1); diff measured 0.0127, band max(+25 %, +0.1); 12.6 x the same-model diff 0.001: diff_min half"}
      theta.overshoot_pct: {max: 1.3, diff: 1.1, unit: "%", why: "measured 0.2333 + max(25 %, 1); diff measured 0.0223, band max(+25 %, +1)"}
      theta.steady_state_error: {max: 0.052, diff: 0.051, unit: "deg", why: "measured 0.001046 + max(25 %, 0.05); diff measured 0.000657, band max(+25 %, +0.05)"}
      theta.rmse: {max: 0.12, diff: 0.096, diff_min: 0.022, unit: "deg", why: "measured 0.06823 + max(25 %, 0.05); diff measured 0.0453, band max(+25 %, +0.05); 64.5 x the same-model diff 0.0007: diff_min half"}
      theta.max_abs_error: {max: 0.3, diff: 0.21, diff_min: 0.077, unit: "deg", why: "measured 0.2345 + max(25 %, 0.05); diff measured 0.156, band max(+25 %, +0.05); 16.6 x the same-model diff 0.0094: diff_min half"}
      psi.settling_time_s: {max: 0.1, diff: 0.1, unit: "s", why: "measured 0 + max(25 %, 0.1); diff measured 0, band max(+25 %, +0.1)"}
      psi.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(+25 %, +1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      psi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0002599 + max(25 %, 0.05); diff measured 0.000174, band max(+25 %, +0.05)"}
      psi.rmse: {max: 0.057, diff: 0.053, unit: "deg", why: "measured 0.006747 + max(25 %, 0.05); diff measured 0.00211, band max(+25 %, +0.05)"}
      psi.max_abs_error: {max: 0.069, diff: 0.053, unit: "deg", why: "measured 0.01878 + max(25 %, 0.05); diff measured 0.00208, band max(+25 %, +0.05)"}
      margins.min: {min: 0.39, diff: 0.035, diff_min: 0.012, unit: "1", why: "paper: > 0 (no breach); band: measured 0.5234 - 25 %; diff measured 0.0242, band max(+25 %, +0.01); 36.5 x the same-model diff 0.00066: diff_min half"}
      effort.thrust: {max: 6.800e+04, diff_rel: 0.45, diff_min: 9.7e+03, unit: "N^2 s", why: "measured 5.431e+04 + max(25 %, 0); diff measured 35.9 % of analytic, band max(+25 %, +1 %-point); 616 x the same-model diff 32: diff_min half"}
      effort.aileron: {max: 3.4e-05, diff_rel: 0.94, diff_min: 5.7e-06, unit: "rad^2 s", why: "measured 2.694e-05 + max(25 %, 0); diff measured 75.1 % of analytic, band max(+25 %, +1 %-point); 34.2 x the same-model diff 3.4e-07: diff_min half"}
      effort.elevator: {max: 0.63, diff_rel: 4.4, diff_min: 0.19, unit: "rad^2 s", why: "measured 0.4977 + max(25 %, 0); diff measured 349 % of analytic, band max(+25 %, +1 %-point); 2.2e+03 x the same-model diff 0.00018: diff_min half"}
      effort.rudder: {max: 7.4e-05, diff_rel: 1.1, unit: "rad^2 s", why: "measured 5.903e-05 + max(25 %, 0); diff measured 80 % of analytic, band max(+25 %, +1 %-point)"}
  paper_task2_turn_climb_uncertain30:
    scenario: paper_task2_turn_climb
    uncertainty: {level: 0.3}
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 2.9, diff: 0.56, diff_min: 0.22, unit: "s", why: "measured 2.269 + max(25 %, 0.1); diff measured 0.446, band max(+25 %, +0.1); 1.16e+03 x the same-model diff 0.00038: diff_min half"}
      V.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(+25 %, +1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      V.steady_state_error: {max: 0.21, diff: 0.063, diff_min: 0.0061, unit: "m/s", why: "measured 0.1587 + max(25 %, 0.05); diff measured 0.0123, band max(+25 %, +0.05); 500 x the same-model diff 2.5e-05: diff_min half"}
      V.rmse: {max: 0.38, diff: 0.075, diff_min: 0.012, unit: "m/s", why: "measured 0.2981 + max(25 %, 0.05); diff measured 0.0249, band max(+25 %, +0.05); 1.2e+03 x the same-model diff 2.1e-05: diff_min half"}
      V.max_abs_error: {max: 1.1, diff: 0.11, diff_min: 0.028, unit: "m/s", why: "measured 0.8347 + max(25 %, 0.05); diff measured 0.0563, band max(+25 %, +0.05); 52.4 x the same-model diff 0.0011: diff_min half"}
      phi.settling_time_s: {max: 3.7, diff: 0.11, diff_min: 0.0016, unit: "s", why: "measured 2.923 + max(25 %, 0.1); diff measured 0.00339, band max(+25 %, +0.1); 22 x the same-model diff 0.00015: diff_min half"}
      phi.overshoot_pct: {max: 22, diff: 2.8, diff_min: 0.89, unit: "%", why: "measured 17.59 + max(25 %, 1); diff measured 1.79, band max(+25 %, +1); 24.9 x the same-model diff 0.072: diff_min half"}
      phi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0003372 + max(25 %, 0.05); diff measured 0.000122, band max(+25 %, +0.05)"}
      phi.rmse: {max: 0.15, diff: 0.057, diff_min: 0.0033, unit: "deg", why: "measured 0.09093 + max(25 %, 0.05); diff measured 0.00668, band max(+25 %, +0.05); 30.7 x the same-model diff 0.00022: diff_min half"}
      phi.max_abs_error: {max: 1.3, diff: 0.086, diff_min: 0.017, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.0353, band max(+25 %, +0.05); 47.6 x the same-model diff 0.00074: diff_min half"}
      theta.settling_time_s: {max: 3.7, diff: 0.11, unit: "s", why: "measured 2.915 + max(25 %, 0.1); diff measured 0.000494, band max(+25 %, +0.1)"}
      theta.overshoot_pct: {max: 1.6, diff: 1.2, unit: "%", why: "measured 0.502 + max(25 %, 1); diff measured 0.135, band max(+25 %, +1)"}
      theta.steady_state_error: {max: 0.052, diff: 0.052, unit: "deg", why: "measured 0.001683 + max(25 %, 0.05); diff measured 0.00131, band max(+25 %, +0.05)"}
      theta.rmse: {max: 0.078, diff: 0.054, diff_min: 0.0019, unit: "deg", why: "measured 0.02765 + max(25 %, 0.05); diff measured 0.004, band max(+25 %, +0.05); 44 x the same-model diff 9.1e-05: diff_min half"}
      theta.max_abs_error: {max: 0.2, diff: 0.074, unit: "deg", why: "measured 0.1458 + max(25 %, 0.05); diff measured 0.0233, band max(+25 %, +0.05)"}
      psi.settling_time_s: {max: 3.7, diff: 0.12, diff_min: 0.0077, unit: "s", why: "measured 2.936 + max(25 %, 0.1); diff measured 0.0155, band max(+25 %, +0.1); 49.2 x the same-model diff 0.00031: diff_min half"}
      psi.overshoot_pct: {max: 1.4, diff: 1.2, diff_min: 0.06, unit: "%", why: "measured 0.3901 + max(25 %, 1); diff measured 0.121, band max(+25 %, +1); 25.6 x the same-model diff 0.0047: diff_min half"}
      psi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0009556 + max(25 %, 0.05); diff measured 0.000686, band max(+25 %, +0.05)"}
      psi.rmse: {max: 0.18, diff: 0.1, diff_min: 0.024, unit: "deg", why: "measured 0.1297 + max(25 %, 0.05); diff measured 0.0495, band max(+25 %, +0.05); 51.2 x the same-model diff 0.00097: diff_min half"}
      psi.max_abs_error: {max: 0.64, diff: 0.23, diff_min: 0.086, unit: "deg", why: "measured 0.5087 + max(25 %, 0.05); diff measured 0.174, band max(+25 %, +0.05); 49.2 x the same-model diff 0.0035: diff_min half"}
      margins.min: {min: 0.22, diff: 0.025, unit: "1", why: "paper: > 0 (no breach); band: measured 0.3058 - 25 %; diff measured 0.0146, band max(+25 %, +0.01)"}
      effort.thrust: {max: 4.000e+04, diff_rel: 0.3, diff_min: 3.0e+03, unit: "N^2 s", why: "measured 3.14e+04 + max(25 %, 0); diff measured 23.8 % of analytic, band max(+25 %, +1 %-point); 3.35e+04 x the same-model diff 0.18: diff_min half"}
      effort.aileron: {max: 0.015, diff_rel: 0.67, diff_min: 0.0019, unit: "rad^2 s", why: "measured 0.01148 + max(25 %, 0); diff measured 53.2 % of analytic, band max(+25 %, +1 %-point); 1.67e+03 x the same-model diff 2.4e-06: diff_min half"}
      effort.elevator: {max: 0.22, diff_rel: 6.7, diff_min: 0.071, unit: "rad^2 s", why: "measured 0.1707 + max(25 %, 0); diff measured 535 % of analytic, band max(+25 %, +1 %-point); 779 x the same-model diff 0.00018: diff_min half"}
      effort.rudder: {max: 0.045, diff_rel: 2.2, diff_min: 0.011, unit: "rad^2 s", why: "measured 0.03597 + max(25 %, 0); diff measured 170 % of analytic, band max(+25 %, +1 %-point); 1.17e+03 x the same-model diff 1.9e-05: diff_min half"}
