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
      V.settling_time_s: {max: 11, diff: 0.1, unit: "s", why: "measured 8.233 + max(25 %, 0.1); diff measured 0.000108, band max(3 x, 0.1)"}
      V.overshoot_pct: {max: 1, diff: 1, unit: "%", why: "measured 0 + max(25 %, 1); diff measured 0, band max(3 x, 1)"}
      V.steady_state_error: {max: 0.15, diff: 0.05, unit: "m/s", why: "measured 0.09091 + max(25 %, 0.05); diff measured 2.96e-05, band max(3 x, 0.05)"}
      V.rmse: {max: 0.31, diff: 0.05, unit: "m/s", why: "measured 0.2401 + max(25 %, 0.05); diff measured 9.86e-05, band max(3 x, 0.05)"}
      V.max_abs_error: {max: 1.1, diff: 0.05, unit: "m/s", why: "measured 0.8681 + max(25 %, 0.05); diff measured 0.00189, band max(3 x, 0.05)"}
      phi.settling_time_s: {max: 0.3, diff: 0.1, unit: "s", why: "measured 0.1934 + max(25 %, 0.1); diff measured 0.000184, band max(3 x, 0.1)"}
      phi.overshoot_pct: {max: 20, diff: 1, none_ok: true, unit: "%", why: "measured 15.86 + max(25 %, 1); diff measured 0.07, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      phi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0003253 + max(25 %, 0.05); diff measured 0.000158, band max(3 x, 0.05)"}
      phi.rmse: {max: 0.15, diff: 0.05, unit: "deg", why: "measured 0.09014 + max(25 %, 0.05); diff measured 0.000187, band max(3 x, 0.05)"}
      phi.max_abs_error: {max: 1.3, diff: 0.05, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.000728, band max(3 x, 0.05)"}
      theta.settling_time_s: {max: 3.3, diff: 0.1, unit: "s", why: "measured 2.577 + max(25 %, 0.1); diff measured 0.000519, band max(3 x, 0.1)"}
      theta.overshoot_pct: {max: 1.3, diff: 1, unit: "%", why: "measured 0.247 + max(25 %, 1); diff measured 0.0736, band max(3 x, 1)"}
      theta.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0007679 + max(25 %, 0.05); diff measured 0.000622, band max(3 x, 0.05)"}
      theta.rmse: {max: 0.075, diff: 0.05, unit: "deg", why: "measured 0.02466 + max(25 %, 0.05); diff measured 0.000352, band max(3 x, 0.05)"}
      theta.max_abs_error: {max: 0.14, diff: 0.05, unit: "deg", why: "measured 0.0879 + max(25 %, 0.05); diff measured 0.00926, band max(3 x, 0.05)"}
      psi.settling_time_s: {max: 0.1, diff: 0.1, unit: "s", why: "measured 0 + max(25 %, 0.1); diff measured 0, band max(3 x, 0.1)"}
      psi.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      psi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0006299 + max(25 %, 0.05); diff measured 0.000328, band max(3 x, 0.05)"}
      psi.rmse: {max: 0.057, diff: 0.05, unit: "deg", why: "measured 0.006944 + max(25 %, 0.05); diff measured 0.000979, band max(3 x, 0.05)"}
      psi.max_abs_error: {max: 0.071, diff: 0.05, unit: "deg", why: "measured 0.02027 + max(25 %, 0.05); diff measured 0.000223, band max(3 x, 0.05)"}
      margins.min: {min: 0.4, diff: 0.01, unit: "1", why: "paper: > 0 (no breach); band: measured 0.5431 - 25 %; diff measured 0.00249, band max(3 x, 0.01)"}
      effort.thrust: {max: 6.800e+04, diff_rel: 0.01, unit: "N^2 s", why: "measured 5.434e+04 + max(25 %, 0); diff measured 0.056 % of analytic, band max(3 x, 1 %)"}
      effort.aileron: {max: 2.0e-05, diff_rel: 0.42, unit: "rad^2 s", why: "measured 1.589e-05 + max(25 %, 0); diff measured 14 % of analytic, band max(3 x, 1 %)"}
      effort.elevator: {max: 0.14, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.1113 + max(25 %, 0); diff measured 0.15 % of analytic, band max(3 x, 1 %)"}
      effort.rudder: {max: 7.9e-05, diff_rel: 1.4, unit: "rad^2 s", why: "measured 6.309e-05 + max(25 %, 0); diff measured 44 % of analytic, band max(3 x, 1 %)"}
  paper_task2_turn_climb:
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 2.8, diff: 0.1, unit: "s", why: "measured 2.212 + max(25 %, 0.1); diff measured 0.000296, band max(3 x, 0.1)"}
      V.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      V.steady_state_error: {max: 0.21, diff: 0.05, unit: "m/s", why: "measured 0.1537 + max(25 %, 0.05); diff measured 2.12e-05, band max(3 x, 0.05)"}
      V.rmse: {max: 0.36, diff: 0.05, unit: "m/s", why: "measured 0.2819 + max(25 %, 0.05); diff measured 2.05e-05, band max(3 x, 0.05)"}
      V.max_abs_error: {max: 1.1, diff: 0.05, unit: "m/s", why: "measured 0.8288 + max(25 %, 0.05); diff measured 0.00107, band max(3 x, 0.05)"}
      phi.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.936 + max(25 %, 0.1); diff measured 0.000108, band max(3 x, 0.1)"}
      phi.overshoot_pct: {max: 20, diff: 1, unit: "%", why: "measured 15.86 + max(25 %, 1); diff measured 0.07, band max(3 x, 1)"}
      phi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.000803 + max(25 %, 0.05); diff measured 0.000351, band max(3 x, 0.05)"}
      phi.rmse: {max: 0.17, diff: 0.05, unit: "deg", why: "measured 0.1158 + max(25 %, 0.05); diff measured 0.00031, band max(3 x, 0.05)"}
      phi.max_abs_error: {max: 1.3, diff: 0.05, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.00105, band max(3 x, 0.05)"}
      theta.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.933 + max(25 %, 0.1); diff measured 7.25e-05, band max(3 x, 0.1)"}
      theta.overshoot_pct: {max: 1.4, diff: 1, unit: "%", why: "measured 0.3729 + max(25 %, 1); diff measured 0.0171, band max(3 x, 1)"}
      theta.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0004369 + max(25 %, 0.05); diff measured 8.07e-05, band max(3 x, 0.05)"}
      theta.rmse: {max: 0.17, diff: 0.05, unit: "deg", why: "measured 0.1121 + max(25 %, 0.05); diff measured 0.000603, band max(3 x, 0.05)"}
      theta.max_abs_error: {max: 0.54, diff: 0.05, unit: "deg", why: "measured 0.4253 + max(25 %, 0.05); diff measured 0.00184, band max(3 x, 0.05)"}
      psi.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.928 + max(25 %, 0.1); diff measured 6.19e-05, band max(3 x, 0.1)"}
      psi.overshoot_pct: {max: 1.4, diff: 1, unit: "%", why: "measured 0.3269 + max(25 %, 1); diff measured 0.000946, band max(3 x, 1)"}
      psi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0006583 + max(25 %, 0.05); diff measured 0.000161, band max(3 x, 0.05)"}
      psi.rmse: {max: 0.17, diff: 0.05, unit: "deg", why: "measured 0.1154 + max(25 %, 0.05); diff measured 0.000557, band max(3 x, 0.05)"}
      psi.max_abs_error: {max: 0.57, diff: 0.05, unit: "deg", why: "measured 0.4546 + max(25 %, 0.05); diff measured 0.00161, band max(3 x, 0.05)"}
      margins.min: {min: 0.25, diff: 0.01, unit: "1", why: "paper: > 0 (no breach); band: measured 0.335 - 25 %; diff measured 0.000227, band max(3 x, 0.01)"}
      effort.thrust: {max: 3.200e+04, diff_rel: 0.01, unit: "N^2 s", why: "measured 2.547e+04 + max(25 %, 0); diff measured 0.0031 % of analytic, band max(3 x, 1 %)"}
      effort.aileron: {max: 0.0094, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.007468 + max(25 %, 0); diff measured 0.026 % of analytic, band max(3 x, 1 %)"}
      effort.elevator: {max: 0.034, diff_rel: 0.023, unit: "rad^2 s", why: "measured 0.02711 + max(25 %, 0); diff measured 0.74 % of analytic, band max(3 x, 1 %)"}
      effort.rudder: {max: 0.017, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.01337 + max(25 %, 0); diff measured 0.05 % of analytic, band max(3 x, 1 %)"}
