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
# same-model difference (the comparison must keep seeing the plant's difference). Entries
# <task>_hifi (aircraft: JSBSim's aircraft) hold the same for the corrected aerosonde-hifi (its own
# aerodynamics, mass and propeller, docs/airframe.md) against the analytic plant on the nominal.
# Entries ultrastick_task* (aircraft: ultrastick25e) hold UASLab's JSBSim Ultra Stick 25e against the
# analytic plant on its identified nominal; the same-model reference is the analytic plant itself
# (difference 0), so diff_min is half the measured where that is at least the floor.
# Measured on the committed code (2-core machine, deterministic runs, so the numbers do not depend on it).
tasks:
  paper_task1_penetration:
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 9.7, diff: 0.1, unit: "s", why: "measured 7.74 + max(25 %, 0.1); diff measured 0.000778, band max(3 x, 0.1)"}
      V.overshoot_pct: {max: 2.6, diff: 1, unit: "%", why: "measured 1.51 + max(25 %, 1); diff measured 0.00522, band max(3 x, 1)"}
      V.steady_state_error: {max: 0.081, diff: 0.05, unit: "m/s", why: "measured 0.03047 + max(25 %, 0.05); diff measured 0.00174, band max(3 x, 0.05)"}
      V.rmse: {max: 0.25, diff: 0.05, unit: "m/s", why: "measured 0.1995 + max(25 %, 0.05); diff measured 0.000477, band max(3 x, 0.05)"}
      V.max_abs_error: {max: 0.63, diff: 0.05, unit: "m/s", why: "measured 0.5 + max(25 %, 0.05); diff measured 0.000267, band max(3 x, 0.05)"}
      phi.settling_time_s: {max: 0.31, diff: 0.1, unit: "s", why: "measured 0.2064 + max(25 %, 0.1); diff measured 0.000172, band max(3 x, 0.1)"}
      phi.overshoot_pct: {max: 21, diff: 1, none_ok: true, unit: "%", why: "measured 16.5 + max(25 %, 1); diff measured 0.0676, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      phi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0006774 + max(25 %, 0.05); diff measured 0.000418, band max(3 x, 0.05)"}
      phi.rmse: {max: 0.15, diff: 0.05, unit: "deg", why: "measured 0.09321 + max(25 %, 0.05); diff measured 0.000193, band max(3 x, 0.05)"}
      phi.max_abs_error: {max: 1.3, diff: 0.05, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.000726, band max(3 x, 0.05)"}
      theta.settling_time_s: {max: 3.3, diff: 0.1, unit: "s", why: "measured 2.572 + max(25 %, 0.1); diff measured 0.000368, band max(3 x, 0.1)"}
      theta.overshoot_pct: {max: 1.3, diff: 1, unit: "%", why: "measured 0.225 + max(25 %, 1); diff measured 0.0299, band max(3 x, 1)"}
      theta.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0008028 + max(25 %, 0.05); diff measured 0.000339, band max(3 x, 0.05)"}
      theta.rmse: {max: 0.081, diff: 0.05, unit: "deg", why: "measured 0.03072 + max(25 %, 0.05); diff measured 0.000188, band max(3 x, 0.05)"}
      theta.max_abs_error: {max: 0.15, diff: 0.05, unit: "deg", why: "measured 0.09216 + max(25 %, 0.05); diff measured 0.00122, band max(3 x, 0.05)"}
      psi.settling_time_s: {max: 0.1, diff: 0.1, unit: "s", why: "measured 0 + max(25 %, 0.1); diff measured 0, band max(3 x, 0.1)"}
      psi.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      psi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0005968 + max(25 %, 0.05); diff measured 0.000425, band max(3 x, 0.05)"}
      psi.rmse: {max: 0.057, diff: 0.05, unit: "deg", why: "measured 0.00693 + max(25 %, 0.05); diff measured 0.000343, band max(3 x, 0.05)"}
      psi.max_abs_error: {max: 0.07, diff: 0.05, unit: "deg", why: "measured 0.01981 + max(25 %, 0.05); diff measured 0.00295, band max(3 x, 0.05)"}
      margins.min: {min: 0.4, diff: 0.01, unit: "1", why: "paper: > 0 (no breach); band: measured 0.5463 - 25 %; diff measured 0.00115, band max(3 x, 0.01)"}
      effort.thrust: {max: 6.900e+04, diff_rel: 0.01, unit: "N^2 s", why: "measured 5.487e+04 + max(25 %, 0); diff measured 0.059 % of analytic, band max(3 x, 1 %)"}
      effort.aileron: {max: 2.0e-05, diff_rel: 0.18, unit: "rad^2 s", why: "measured 1.534e-05 + max(25 %, 0); diff measured 5.7 % of analytic, band max(3 x, 1 %)"}
      effort.elevator: {max: 0.15, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.1122 + max(25 %, 0); diff measured 0.15 % of analytic, band max(3 x, 1 %)"}
      effort.rudder: {max: 6.2e-05, diff_rel: 0.45, unit: "rad^2 s", why: "measured 4.935e-05 + max(25 %, 0); diff measured 15 % of analytic, band max(3 x, 1 %)"}
  paper_task2_turn_climb:
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 0.11, diff: 0.1, unit: "s", why: "measured 0.002188 + max(25 %, 0.1); diff measured 0.00219, band max(3 x, 0.1)"}
      V.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(3 x, 1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      V.steady_state_error: {max: 0.069, diff: 0.05, unit: "m/s", why: "measured 0.01896 + max(25 %, 0.05); diff measured 0.00169, band max(3 x, 0.05)"}
      V.rmse: {max: 0.15, diff: 0.05, unit: "m/s", why: "measured 0.09769 + max(25 %, 0.05); diff measured 0.000389, band max(3 x, 0.05)"}
      V.max_abs_error: {max: 0.63, diff: 0.05, unit: "m/s", why: "measured 0.5 + max(25 %, 0.05); diff measured 6.93e-05, band max(3 x, 0.05)"}
      phi.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.936 + max(25 %, 0.1); diff measured 5.96e-05, band max(3 x, 0.1)"}
      phi.overshoot_pct: {max: 21, diff: 1, unit: "%", why: "measured 16.5 + max(25 %, 1); diff measured 0.0676, band max(3 x, 1)"}
      phi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0004638 + max(25 %, 0.05); diff measured 0.000378, band max(3 x, 0.05)"}
      phi.rmse: {max: 0.15, diff: 0.05, unit: "deg", why: "measured 0.09025 + max(25 %, 0.05); diff measured 0.000224, band max(3 x, 0.05)"}
      phi.max_abs_error: {max: 1.3, diff: 0.05, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.00095, band max(3 x, 0.05)"}
      theta.settling_time_s: {max: 3.7, diff: 0.1, unit: "s", why: "measured 2.918 + max(25 %, 0.1); diff measured 0.000236, band max(3 x, 0.1)"}
      theta.overshoot_pct: {max: 2.2, diff: 1, unit: "%", why: "measured 1.165 + max(25 %, 1); diff measured 0.0123, band max(3 x, 1)"}
      theta.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0002334 + max(25 %, 0.05); diff measured 0.000233, band max(3 x, 0.05)"}
      theta.rmse: {max: 0.082, diff: 0.05, unit: "deg", why: "measured 0.03108 + max(25 %, 0.05); diff measured 0.000257, band max(3 x, 0.05)"}
      theta.max_abs_error: {max: 0.25, diff: 0.05, unit: "deg", why: "measured 0.197 + max(25 %, 0.05); diff measured 0.000577, band max(3 x, 0.05)"}
      psi.settling_time_s: {max: 4, diff: 0.1, unit: "s", why: "measured 3.13 + max(25 %, 0.1); diff measured 0.000908, band max(3 x, 0.1)"}
      psi.overshoot_pct: {max: 1.9, diff: 1, unit: "%", why: "measured 0.8713 + max(25 %, 1); diff measured 0.0123, band max(3 x, 1)"}
      psi.steady_state_error: {max: 0.051, diff: 0.05, unit: "deg", why: "measured 0.0005037 + max(25 %, 0.05); diff measured 0.000255, band max(3 x, 0.05)"}
      psi.rmse: {max: 0.29, diff: 0.05, unit: "deg", why: "measured 0.2273 + max(25 %, 0.05); diff measured 0.000871, band max(3 x, 0.05)"}
      psi.max_abs_error: {max: 1.1, diff: 0.05, unit: "deg", why: "measured 0.8032 + max(25 %, 0.05); diff measured 0.00284, band max(3 x, 0.05)"}
      margins.min: {min: 0.3, diff: 0.01, unit: "1", why: "paper: > 0 (no breach); band: measured 0.402 - 25 %; diff measured 0.000682, band max(3 x, 0.01)"}
      effort.thrust: {max: 3.300e+04, diff_rel: 0.01, unit: "N^2 s", why: "measured 2.607e+04 + max(25 %, 0); diff measured 0.0014 % of analytic, band max(3 x, 1 %)"}
      effort.aileron: {max: 0.0088, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.006988 + max(25 %, 0); diff measured 0.045 % of analytic, band max(3 x, 1 %)"}
      effort.elevator: {max: 0.037, diff_rel: 0.022, unit: "rad^2 s", why: "measured 0.02882 + max(25 %, 0); diff measured 0.71 % of analytic, band max(3 x, 1 %)"}
      effort.rudder: {max: 0.016, diff_rel: 0.01, unit: "rad^2 s", why: "measured 0.01247 + max(25 %, 0); diff measured 0.26 % of analytic, band max(3 x, 1 %)"}
  paper_task1_penetration_uncertain30:
    scenario: paper_task1_penetration
    uncertainty: {level: 0.3}
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 17, diff: 6.8, diff_min: 2.7, unit: "s", why: "measured 13.16 + max(25 %, 0.1); diff measured 5.42, band max(+25 %, +0.1); 6.96e+03 x the same-model diff 0.00078: diff_min half"}
      V.overshoot_pct: {max: 4.8, diff: 4.3, diff_min: 1.6, unit: "%", why: "measured 3.73 + max(25 %, 1); diff measured 3.26, band max(+25 %, +1); 623 x the same-model diff 0.0052: diff_min half"}
      V.steady_state_error: {max: 0.5, diff: 0.47, diff_min: 0.18, unit: "m/s", why: "measured 0.3943 + max(25 %, 0.05); diff measured 0.37, band max(+25 %, +0.05); 212 x the same-model diff 0.0017: diff_min half"}
      V.rmse: {max: 0.73, diff: 0.49, diff_min: 0.19, unit: "m/s", why: "measured 0.5834 + max(25 %, 0.05); diff measured 0.384, band max(+25 %, +0.05); 805 x the same-model diff 0.00048: diff_min half"}
      V.max_abs_error: {max: 1.2, diff: 0.73, diff_min: 0.28, unit: "m/s", why: "measured 0.9498 + max(25 %, 0.05); diff measured 0.579, band max(+25 %, +0.05); 2.17e+03 x the same-model diff 0.00027: diff_min half"}
      phi.settling_time_s: {max: 0.33, diff: 0.12, diff_min: 0.0076, unit: "s", why: "measured 0.2216 + max(25 %, 0.1); diff measured 0.0154, band max(+25 %, +0.1); 89.2 x the same-model diff 0.00017: diff_min half"}
      phi.overshoot_pct: {max: 24, diff: 3.2, diff_min: 1, none_ok: true, unit: "%", why: "measured 18.55 + max(25 %, 1); diff measured 2.12, band max(+25 %, +1); 31.3 x the same-model diff 0.068: diff_min half; undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      phi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0007678 + max(25 %, 0.05); diff measured 0.000147, band max(+25 %, +0.05)"}
      phi.rmse: {max: 0.15, diff: 0.055, diff_min: 0.0021, unit: "deg", why: "measured 0.09735 + max(25 %, 0.05); diff measured 0.00421, band max(+25 %, +0.05); 21.9 x the same-model diff 0.00019: diff_min half"}
      phi.max_abs_error: {max: 1.3, diff: 0.062, diff_min: 0.0056, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.0113, band max(+25 %, +0.05); 15.5 x the same-model diff 0.00073: diff_min half"}
      theta.settling_time_s: {max: 3.3, diff: 0.12, diff_min: 0.0052, unit: "s", why: "measured 2.575 + max(25 %, 0.1); diff measured 0.0105, band max(+25 %, +0.1); 28.4 x the same-model diff 0.00037: diff_min half"}
      theta.overshoot_pct: {max: 1.3, diff: 1.1, unit: "%", why: "measured 0.2219 + max(25 %, 1); diff measured 0.0121, band max(+25 %, +1)"}
      theta.steady_state_error: {max: 0.052, diff: 0.052, unit: "deg", why: "measured 0.001177 + max(25 %, 0.05); diff measured 0.00115, band max(+25 %, +0.05)"}
      theta.rmse: {max: 0.12, diff: 0.087, diff_min: 0.018, unit: "deg", why: "measured 0.06593 + max(25 %, 0.05); diff measured 0.0365, band max(+25 %, +0.05); 194 x the same-model diff 0.00019: diff_min half"}
      theta.max_abs_error: {max: 0.3, diff: 0.21, diff_min: 0.075, unit: "deg", why: "measured 0.2371 + max(25 %, 0.05); diff measured 0.15, band max(+25 %, +0.05); 124 x the same-model diff 0.0012: diff_min half"}
      psi.settling_time_s: {max: 0.1, diff: 0.1, unit: "s", why: "measured 0 + max(25 %, 0.1); diff measured 0, band max(+25 %, +0.1)"}
      psi.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(+25 %, +1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      psi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0005239 + max(25 %, 0.05); diff measured 0.000352, band max(+25 %, +0.05)"}
      psi.rmse: {max: 0.057, diff: 0.052, unit: "deg", why: "measured 0.00693 + max(25 %, 0.05); diff measured 0.00112, band max(+25 %, +0.05)"}
      psi.max_abs_error: {max: 0.07, diff: 0.054, unit: "deg", why: "measured 0.01981 + max(25 %, 0.05); diff measured 0.00316, band max(+25 %, +0.05)"}
      margins.min: {min: 0.38, diff: 0.041, diff_min: 0.015, unit: "1", why: "paper: > 0 (no breach); band: measured 0.5175 - 25 %; diff measured 0.0303, band max(+25 %, +0.01); 26.3 x the same-model diff 0.0012: diff_min half"}
      effort.thrust: {max: 6.900e+04, diff_rel: 0.43, diff_min: 9.2e+03, unit: "N^2 s", why: "measured 5.484e+04 + max(25 %, 0); diff measured 33.8 % of analytic, band max(+25 %, +1 %-point); 575 x the same-model diff 32: diff_min half"}
      effort.aileron: {max: 3.2e-05, diff_rel: 0.93, diff_min: 5.3e-06, unit: "rad^2 s", why: "measured 2.53e-05 + max(25 %, 0); diff measured 74.2 % of analytic, band max(+25 %, +1 %-point); 31.1 x the same-model diff 3.5e-07: diff_min half"}
      effort.elevator: {max: 0.64, diff_rel: 4.5, diff_min: 0.19, unit: "rad^2 s", why: "measured 0.5094 + max(25 %, 0); diff measured 356 % of analytic, band max(+25 %, +1 %-point); 2.33e+03 x the same-model diff 0.00017: diff_min half"}
      effort.rudder: {max: 6.1e-05, diff_rel: 0.87, unit: "rad^2 s", why: "measured 4.835e-05 + max(25 %, 0); diff measured 69.5 % of analytic, band max(+25 %, +1 %-point)"}
  paper_task2_turn_climb_uncertain30:
    scenario: paper_task2_turn_climb
    uncertainty: {level: 0.3}
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 0.11, diff: 0.11, unit: "s", why: "measured 0.00279 + max(25 %, 0.1); diff measured 0.00279, band max(+25 %, +0.1)"}
      V.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(+25 %, +1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      V.steady_state_error: {max: 0.34, diff: 0.32, diff_min: 0.12, unit: "m/s", why: "measured 0.2641 + max(25 %, 0.05); diff measured 0.25, band max(+25 %, +0.05); 148 x the same-model diff 0.0017: diff_min half"}
      V.rmse: {max: 0.4, diff: 0.35, diff_min: 0.13, unit: "m/s", why: "measured 0.3146 + max(25 %, 0.05); diff measured 0.273, band max(+25 %, +0.05); 702 x the same-model diff 0.00039: diff_min half"}
      V.max_abs_error: {max: 0.63, diff: 0.5, diff_min: 0.19, unit: "m/s", why: "measured 0.5 + max(25 %, 0.05); diff measured 0.395, band max(+25 %, +0.05); 5.7e+03 x the same-model diff 6.9e-05: diff_min half"}
      phi.settling_time_s: {max: 3.7, diff: 0.11, diff_min: 0.0015, unit: "s", why: "measured 2.936 + max(25 %, 0.1); diff measured 0.00302, band max(+25 %, +0.1); 50.7 x the same-model diff 6e-05: diff_min half"}
      phi.overshoot_pct: {max: 23, diff: 2.8, diff_min: 0.89, unit: "%", why: "measured 18.23 + max(25 %, 1); diff measured 1.8, band max(+25 %, +1); 26.6 x the same-model diff 0.068: diff_min half"}
      phi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0004404 + max(25 %, 0.05); diff measured 0.000283, band max(+25 %, +0.05)"}
      phi.rmse: {max: 0.15, diff: 0.058, diff_min: 0.0038, unit: "deg", why: "measured 0.09579 + max(25 %, 0.05); diff measured 0.00761, band max(+25 %, +0.05); 33.9 x the same-model diff 0.00022: diff_min half"}
      phi.max_abs_error: {max: 1.3, diff: 0.095, diff_min: 0.022, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.0441, band max(+25 %, +0.05); 46.4 x the same-model diff 0.00095: diff_min half"}
      theta.settling_time_s: {max: 3.7, diff: 0.11, unit: "s", why: "measured 2.917 + max(25 %, 0.1); diff measured 0.00125, band max(+25 %, +0.1)"}
      theta.overshoot_pct: {max: 2.4, diff: 1.3, diff_min: 0.1, unit: "%", why: "measured 1.342 + max(25 %, 1); diff measured 0.205, band max(+25 %, +1); 16.8 x the same-model diff 0.012: diff_min half"}
      theta.steady_state_error: {max: 0.052, diff: 0.052, unit: "deg", why: "measured 0.001972 + max(25 %, 0.05); diff measured 0.00174, band max(+25 %, +0.05)"}
      theta.rmse: {max: 0.086, diff: 0.055, diff_min: 0.0023, unit: "deg", why: "measured 0.0355 + max(25 %, 0.05); diff measured 0.00468, band max(+25 %, +0.05); 18.2 x the same-model diff 0.00026: diff_min half"}
      theta.max_abs_error: {max: 0.26, diff: 0.065, diff_min: 0.007, unit: "deg", why: "measured 0.2074 + max(25 %, 0.05); diff measured 0.0141, band max(+25 %, +0.05); 24.4 x the same-model diff 0.00058: diff_min half"}
      psi.settling_time_s: {max: 4, diff: 0.13, diff_min: 0.014, unit: "s", why: "measured 3.158 + max(25 %, 0.1); diff measured 0.0288, band max(+25 %, +0.1); 31.7 x the same-model diff 0.00091: diff_min half"}
      psi.overshoot_pct: {max: 2, diff: 1.3, diff_min: 0.11, unit: "%", why: "measured 0.9987 + max(25 %, 1); diff measured 0.222, band max(+25 %, +1); 18 x the same-model diff 0.012: diff_min half"}
      psi.steady_state_error: {max: 0.051, diff: 0.051, unit: "deg", why: "measured 0.0005037 + max(25 %, 0.05); diff measured 0.000417, band max(+25 %, +0.05)"}
      psi.rmse: {max: 0.33, diff: 0.079, diff_min: 0.014, unit: "deg", why: "measured 0.256 + max(25 %, 0.05); diff measured 0.029, band max(+25 %, +0.05); 33.3 x the same-model diff 0.00087: diff_min half"}
      psi.max_abs_error: {max: 1.2, diff: 0.16, diff_min: 0.05, unit: "deg", why: "measured 0.9029 + max(25 %, 0.05); diff measured 0.1, band max(+25 %, +0.05); 35.3 x the same-model diff 0.0028: diff_min half"}
      margins.min: {min: 0.3, diff: 0.012, unit: "1", why: "paper: > 0 (no breach); band: measured 0.4011 - 25 %; diff measured 0.0016, band max(+25 %, +0.01)"}
      effort.thrust: {max: 4.000e+04, diff_rel: 0.29, diff_min: 2.9e+03, unit: "N^2 s", why: "measured 3.182e+04 + max(25 %, 0); diff measured 23 % of analytic, band max(+25 %, +1 %-point); 1.67e+04 x the same-model diff 0.36: diff_min half"}
      effort.aileron: {max: 0.014, diff_rel: 0.65, diff_min: 0.0018, unit: "rad^2 s", why: "measured 0.01061 + max(25 %, 0); diff measured 51.8 % of analytic, band max(+25 %, +1 %-point); 1.16e+03 x the same-model diff 3.1e-06: diff_min half"}
      effort.elevator: {max: 0.23, diff_rel: 6.6, diff_min: 0.074, unit: "rad^2 s", why: "measured 0.178 + max(25 %, 0); diff measured 522 % of analytic, band max(+25 %, +1 %-point); 761 x the same-model diff 0.0002: diff_min half"}
      effort.rudder: {max: 0.042, diff_rel: 2.1, diff_min: 0.01, unit: "rad^2 s", why: "measured 0.03314 + max(25 %, 0); diff measured 166 % of analytic, band max(+25 %, +1 %-point); 650 x the same-model diff 3.2e-05: diff_min half"}
  paper_task1_penetration_hifi:
    scenario: paper_task1_penetration
    aircraft: aerosonde-hifi
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 9.7, diff: 0.1, none_ok: true, unit: "s", why: "measured 7.74 + max(25 %, 0.1); diff measured 0, band max(+25 %, +0.1); undefined on some UAV (a step that never enters its band, see docs/comparison.md)"}
      V.overshoot_pct: {max: 2.6, diff: 2.6, diff_min: 0.75, unit: "%", why: "measured 1.51 + max(25 %, 1); diff measured 1.51, band max(+25 %, +1); 289 x the same-model diff 0.0052: diff_min half"}
      V.steady_state_error: {max: 33, diff: 33, diff_min: 12, unit: "m/s", why: "measured 25.86 + max(25 %, 0.05); diff measured 25.8, band max(+25 %, +0.05); 1.48e+04 x the same-model diff 0.0017: diff_min half"}
      V.rmse: {max: 26, diff: 26, diff_min: 10, unit: "m/s", why: "measured 20.75 + max(25 %, 0.05); diff measured 20.6, band max(+25 %, +0.05); 4.32e+04 x the same-model diff 0.00048: diff_min half"}
      V.max_abs_error: {max: 33, diff: 33, diff_min: 12, unit: "m/s", why: "measured 26.07 + max(25 %, 0.05); diff measured 25.8, band max(+25 %, +0.05); 9.68e+04 x the same-model diff 0.00027: diff_min half"}
      phi.settling_time_s: {max: 0.33, diff: 0.12, diff_min: 0.0081, unit: "s", why: "measured 0.2224 + max(25 %, 0.1); diff measured 0.0162, band max(+25 %, +0.1); 94.1 x the same-model diff 0.00017: diff_min half"}
      phi.overshoot_pct: {max: 26, diff: 5.5, diff_min: 2.1, none_ok: true, unit: "%", why: "measured 20.8 + max(25 %, 1); diff measured 4.36, band max(+25 %, +1); 64.5 x the same-model diff 0.068: diff_min half; undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      phi.steady_state_error: {max: 0.055, diff: 0.054, unit: "deg", why: "measured 0.004262 + max(25 %, 0.05); diff measured 0.00358, band max(+25 %, +0.05)"}
      phi.rmse: {max: 0.16, diff: 0.06, diff_min: 0.0048, unit: "deg", why: "measured 0.1 + max(25 %, 0.05); diff measured 0.00975, band max(+25 %, +0.05); 50.6 x the same-model diff 0.00019: diff_min half"}
      phi.max_abs_error: {max: 1.3, diff: 0.087, diff_min: 0.018, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.0362, band max(+25 %, +0.05); 49.8 x the same-model diff 0.00073: diff_min half"}
      theta.settling_time_s: {max: 3.3, diff: 0.13, diff_min: 0.011, unit: "s", why: "measured 2.595 + max(25 %, 0.1); diff measured 0.0229, band max(+25 %, +0.1); 62.3 x the same-model diff 0.00037: diff_min half"}
      theta.overshoot_pct: {max: 2, diff: 1.8, diff_min: 0.35, unit: "%", why: "measured 0.9086 + max(25 %, 1); diff measured 0.714, band max(+25 %, +1); 23.9 x the same-model diff 0.03: diff_min half"}
      theta.steady_state_error: {max: 0.06, diff: 0.06, diff_min: 0.0046, unit: "deg", why: "measured 0.009756 + max(25 %, 0.05); diff measured 0.00925, band max(+25 %, +0.05); 27.3 x the same-model diff 0.00034: diff_min half"}
      theta.rmse: {max: 0.13, diff: 0.093, diff_min: 0.021, unit: "deg", why: "measured 0.07204 + max(25 %, 0.05); diff measured 0.0421, band max(+25 %, +0.05); 224 x the same-model diff 0.00019: diff_min half"}
      theta.max_abs_error: {max: 0.56, diff: 0.45, diff_min: 0.17, unit: "deg", why: "measured 0.4406 + max(25 %, 0.05); diff measured 0.355, band max(+25 %, +0.05); 293 x the same-model diff 0.0012: diff_min half"}
      psi.settling_time_s: {max: 0.1, diff: 0.1, unit: "s", why: "measured 0 + max(25 %, 0.1); diff measured 0, band max(+25 %, +0.1)"}
      psi.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(+25 %, +1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      psi.steady_state_error: {max: 0.052, diff: 0.052, unit: "deg", why: "measured 0.001723 + max(25 %, 0.05); diff measured 0.00155, band max(+25 %, +0.05)"}
      psi.rmse: {max: 0.061, diff: 0.054, diff_min: 0.0019, unit: "deg", why: "measured 0.01082 + max(25 %, 0.05); diff measured 0.004, band max(+25 %, +0.05); 11.7 x the same-model diff 0.00034: diff_min half"}
      psi.max_abs_error: {max: 0.079, diff: 0.059, unit: "deg", why: "measured 0.02805 + max(25 %, 0.05); diff measured 0.00824, band max(+25 %, +0.05)"}
      margins.min: {min: 0.37, diff: 0.063, diff_min: 0.025, unit: "1", why: "paper: > 0 (no breach); band: measured 0.4974 - 25 %; diff measured 0.05, band max(+25 %, +0.01); 43.4 x the same-model diff 0.0012: diff_min half"}
      effort.thrust: {max: 1.800e+15, diff_rel: 3.300e+10, diff_min: 7.100e+14, unit: "N^2 s", why: "measured 1.431e+15 + max(25 %, 0); diff measured 2.62e+12 % of analytic, band max(+25 %, +1 %-point); 4.44e+13 x the same-model diff 32: diff_min half"}
      effort.aileron: {max: 0.0012, diff_rel: 160, diff_min: 0.00043, unit: "rad^2 s", why: "measured 0.0008823 + max(25 %, 0); diff measured 1.25e+04 % of analytic, band max(+25 %, +1 %-point); 2.5e+03 x the same-model diff 3.5e-07: diff_min half"}
      effort.elevator: {max: 0.15, diff_rel: 0.71, diff_min: 0.031, unit: "rad^2 s", why: "measured 0.112 + max(25 %, 0); diff measured 56.7 % of analytic, band max(+25 %, +1 %-point); 372 x the same-model diff 0.00017: diff_min half"}
      effort.rudder: {max: 0.0092, diff_rel: 190, diff_min: 0.0036, unit: "rad^2 s", why: "measured 0.007319 + max(25 %, 0); diff measured 1.5e+04 % of analytic, band max(+25 %, +1 %-point); 1.58e+03 x the same-model diff 4.6e-06: diff_min half"}
  paper_task2_turn_climb_hifi:
    scenario: paper_task2_turn_climb
    aircraft: aerosonde-hifi
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {max: 0.1, diff: 0.1, none_ok: true, unit: "s", why: "measured 0 + max(25 %, 0.1); diff measured 0, band max(+25 %, +0.1); undefined on some UAV (a step that never enters its band, see docs/comparison.md)"}
      V.overshoot_pct: {max: 1, diff: 1, none_ok: true, unit: "%", why: "measured 0 + max(25 %, 1); diff measured 0, band max(+25 %, +1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      V.steady_state_error: {max: 9.7, diff: 9.6, diff_min: 3.8, unit: "m/s", why: "measured 7.69 + max(25 %, 0.05); diff measured 7.68, band max(+25 %, +0.05); 4.54e+03 x the same-model diff 0.0017: diff_min half"}
      V.rmse: {max: 12, diff: 11, diff_min: 4.3, unit: "m/s", why: "measured 8.844 + max(25 %, 0.05); diff measured 8.78, band max(+25 %, +0.05); 2.26e+04 x the same-model diff 0.00039: diff_min half"}
      V.max_abs_error: {max: 15, diff: 15, diff_min: 5.8, unit: "m/s", why: "measured 11.72 + max(25 %, 0.05); diff measured 11.6, band max(+25 %, +0.05); 1.68e+05 x the same-model diff 6.9e-05: diff_min half"}
      phi.settling_time_s: {max: 3.7, diff: 0.11, diff_min: 0.0016, unit: "s", why: "measured 2.94 + max(25 %, 0.1); diff measured 0.00338, band max(+25 %, +0.1); 56.7 x the same-model diff 6e-05: diff_min half"}
      phi.overshoot_pct: {max: 26, diff: 5.5, diff_min: 2.1, unit: "%", why: "measured 20.8 + max(25 %, 1); diff measured 4.36, band max(+25 %, +1); 64.5 x the same-model diff 0.068: diff_min half"}
      phi.steady_state_error: {max: 0.054, diff: 0.054, unit: "deg", why: "measured 0.003272 + max(25 %, 0.05); diff measured 0.00305, band max(+25 %, +0.05)"}
      phi.rmse: {max: 0.24, diff: 0.18, diff_min: 0.061, unit: "deg", why: "measured 0.1854 + max(25 %, 0.05); diff measured 0.123, band max(+25 %, +0.05); 549 x the same-model diff 0.00022: diff_min half"}
      phi.max_abs_error: {max: 1.3, diff: 0.46, diff_min: 0.18, unit: "deg", why: "measured 1 + max(25 %, 0.05); diff measured 0.365, band max(+25 %, +0.05); 384 x the same-model diff 0.00095: diff_min half"}
      theta.settling_time_s: {max: 3.7, diff: 0.11, diff_min: 0.0013, unit: "s", why: "measured 2.919 + max(25 %, 0.1); diff measured 0.00272, band max(+25 %, +0.1); 11.5 x the same-model diff 0.00024: diff_min half"}
      theta.overshoot_pct: {max: 2.6, diff: 1.5, diff_min: 0.21, unit: "%", why: "measured 1.583 + max(25 %, 1); diff measured 0.43, band max(+25 %, +1); 35.1 x the same-model diff 0.012: diff_min half"}
      theta.steady_state_error: {max: 0.057, diff: 0.057, diff_min: 0.0032, unit: "deg", why: "measured 0.006566 + max(25 %, 0.05); diff measured 0.00656, band max(+25 %, +0.05); 28.1 x the same-model diff 0.00023: diff_min half"}
      theta.rmse: {max: 0.18, diff: 0.15, diff_min: 0.047, unit: "deg", why: "measured 0.1255 + max(25 %, 0.05); diff measured 0.095, band max(+25 %, +0.05); 370 x the same-model diff 0.00026: diff_min half"}
      theta.max_abs_error: {max: 0.56, diff: 0.32, diff_min: 0.12, unit: "deg", why: "measured 0.4406 + max(25 %, 0.05); diff measured 0.256, band max(+25 %, +0.05); 443 x the same-model diff 0.00058: diff_min half"}
      psi.settling_time_s: {max: 4, diff: 0.1, none_ok: true, unit: "s", why: "measured 3.13 + max(25 %, 0.1); diff measured 0, band max(+25 %, +0.1); undefined on some UAV (a step that never enters its band, see docs/comparison.md)"}
      psi.overshoot_pct: {max: 180, diff: 180, diff_min: 70, unit: "%", why: "measured 141.8 + max(25 %, 1); diff measured 141, band max(+25 %, +1); 1.14e+04 x the same-model diff 0.012: diff_min half"}
      psi.steady_state_error: {max: 12, diff: 12, diff_min: 4.6, unit: "deg", why: "measured 9.383 + max(25 %, 0.05); diff measured 9.38, band max(+25 %, +0.05); 3.67e+04 x the same-model diff 0.00026: diff_min half"}
      psi.rmse: {max: 10, diff: 9.8, diff_min: 3.8, unit: "deg", why: "measured 7.993 + max(25 %, 0.05); diff measured 7.77, band max(+25 %, +0.05); 8.92e+03 x the same-model diff 0.00087: diff_min half"}
      psi.max_abs_error: {max: 18, diff: 17, diff_min: 6.6, unit: "deg", why: "measured 14.18 + max(25 %, 0.05); diff measured 13.4, band max(+25 %, +0.05); 4.71e+03 x the same-model diff 0.0028: diff_min half"}
      margins.min: {min: 0.28, diff: 0.028, diff_min: 0.0085, unit: "1", why: "paper: > 0 (no breach); band: measured 0.3858 - 25 %; diff measured 0.0171, band max(+25 %, +0.01); 25.2 x the same-model diff 0.00068: diff_min half"}
      effort.thrust: {max: 4.900e+12, diff_rel: 1.900e+08, diff_min: 1.900e+12, unit: "N^2 s", why: "measured 3.893e+12 + max(25 %, 0); diff measured 1.49e+10 % of analytic, band max(+25 %, +1 %-point); 1.09e+13 x the same-model diff 0.36: diff_min half"}
      effort.aileron: {max: 0.14, diff_rel: 18, diff_min: 0.048, unit: "rad^2 s", why: "measured 0.1047 + max(25 %, 0); diff measured 1.4e+03 % of analytic, band max(+25 %, +1 %-point); 3.12e+04 x the same-model diff 3.1e-06: diff_min half"}
      effort.elevator: {max: 0.13, diff_rel: 3.5, diff_min: 0.036, unit: "rad^2 s", why: "measured 0.1006 + max(25 %, 0); diff measured 278 % of analytic, band max(+25 %, +1 %-point); 369 x the same-model diff 0.0002: diff_min half"}
      effort.rudder: {max: 160, diff_rel: 1.300e+04, diff_min: 61, unit: "rad^2 s", why: "measured 123.5 + max(25 %, 0); diff measured 9.99e+05 % of analytic, band max(+25 %, +1 %-point); 3.88e+06 x the same-model diff 3.2e-05: diff_min half"}
  ultrastick_task1_penetration:
    scenario: ultrastick_task1_penetration
    aircraft: ultrastick25e
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {diff: 0.1, none_ok: true, unit: "s", why: "diff measured 0, band max(+25 %, +0.1); undefined on some UAV (a step that never enters its band, see docs/comparison.md)"}
      V.overshoot_pct: {max: 1, diff: 1, unit: "%", why: "measured 0 + max(25 %, 1); diff measured 0, band max(+25 %, +1)"}
      V.steady_state_error: {max: 1.9, diff: 0.16, diff_min: 0.051, unit: "m/s", why: "measured 1.506 + max(25 %, 0.05); diff measured 0.102, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      V.rmse: {max: 3.2, diff: 0.33, diff_min: 0.13, unit: "m/s", why: "measured 2.498 + max(25 %, 0.05); diff measured 0.264, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      V.max_abs_error: {max: 5, diff: 0.13, diff_min: 0.037, unit: "m/s", why: "measured 3.93 + max(25 %, 0.05); diff measured 0.0755, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      phi.settling_time_s: {max: 23, diff: 23, diff_min: 8.9, unit: "s", why: "measured 17.99 + max(25 %, 0.1); diff measured 18, band max(+25 %, +0.1); the same-model reference differs by 0, the measured by >= 0.1: diff_min half"}
      phi.overshoot_pct: {max: 460, diff: 450, diff_min: 170, none_ok: true, unit: "%", why: "measured 364 + max(25 %, 1); diff measured 352, band max(+25 %, +1); the same-model reference differs by 0, the measured by >= 1: diff_min half; undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      phi.steady_state_error: {max: 0.48, diff: 0.48, diff_min: 0.19, unit: "deg", why: "measured 0.3833 + max(25 %, 0.05); diff measured 0.383, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      phi.rmse: {max: 2, diff: 1.9, diff_min: 0.75, unit: "deg", why: "measured 1.562 + max(25 %, 0.05); diff measured 1.52, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      phi.max_abs_error: {max: 5, diff: 4.8, diff_min: 1.9, unit: "deg", why: "measured 3.966 + max(25 %, 0.05); diff measured 3.8, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      theta.settling_time_s: {diff: 0.1, none_ok: true, unit: "s", why: "diff measured 0, band max(+25 %, +0.1); undefined on some UAV (a step that never enters its band, see docs/comparison.md)"}
      theta.overshoot_pct: {max: 31, diff: 17, diff_min: 6.7, unit: "%", why: "measured 24.76 + max(25 %, 1); diff measured 13.5, band max(+25 %, +1); the same-model reference differs by 0, the measured by >= 1: diff_min half"}
      theta.steady_state_error: {max: 2.2, diff: 1.1, diff_min: 0.42, unit: "deg", why: "measured 1.758 + max(25 %, 0.05); diff measured 0.844, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      theta.rmse: {max: 3.3, diff: 1.3, diff_min: 0.48, unit: "deg", why: "measured 2.592 + max(25 %, 0.05); diff measured 0.967, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      theta.max_abs_error: {max: 6.6, diff: 1.8, diff_min: 0.71, unit: "deg", why: "measured 5.235 + max(25 %, 0.05); diff measured 1.43, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      psi.settling_time_s: {max: 22, diff: 22, diff_min: 8.7, unit: "s", why: "measured 17.44 + max(25 %, 0.1); diff measured 17.4, band max(+25 %, +0.1); the same-model reference differs by 0, the measured by >= 0.1: diff_min half"}
      psi.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(+25 %, +1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      psi.steady_state_error: {max: 0.34, diff: 0.34, diff_min: 0.13, unit: "deg", why: "measured 0.2684 + max(25 %, 0.05); diff measured 0.268, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      psi.rmse: {max: 0.73, diff: 0.72, diff_min: 0.28, unit: "deg", why: "measured 0.5762 + max(25 %, 0.05); diff measured 0.569, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      psi.max_abs_error: {max: 1.6, diff: 1.6, diff_min: 0.62, unit: "deg", why: "measured 1.28 + max(25 %, 0.05); diff measured 1.25, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      margins.min: {min: 0.23, diff: 0.012, unit: "1", why: "paper: > 0 (no breach); band: measured 0.3146 - 25 %; diff measured 0.00189, band max(+25 %, +0.01)"}
      effort.thrust: {max: 420, diff_rel: 0.44, diff_min: 42, unit: "N^2 s", why: "measured 330.7 + max(25 %, 0); diff measured 34.5 % of analytic, band max(+25 %, +1 %-point); the same-model reference differs by 0, the measured by >= 0: diff_min half"}
      effort.aileron: {max: 0.00047, diff_rel: 6.8e+03, diff_min: 0.00018, unit: "rad^2 s", why: "measured 0.0003718 + max(25 %, 0); diff measured 5.4e+05 % of analytic, band max(+25 %, +1 %-point); the same-model reference differs by 0, the measured by >= 0: diff_min half"}
      effort.elevator: {max: 0.077, diff_rel: 0.3, diff_min: 0.0073, unit: "rad^2 s", why: "measured 0.06131 + max(25 %, 0); diff measured 23.9 % of analytic, band max(+25 %, +1 %-point); the same-model reference differs by 0, the measured by >= 0: diff_min half"}
      effort.rudder: {max: 0.00084, diff_rel: 1.200e+04, diff_min: 0.00033, unit: "rad^2 s", why: "measured 0.0006666 + max(25 %, 0); diff measured 9.28e+05 % of analytic, band max(+25 %, +1 %-point); the same-model reference differs by 0, the measured by >= 0: diff_min half"}
  ultrastick_task2_turn_climb:
    scenario: ultrastick_task2_turn_climb
    aircraft: ultrastick25e
    controller: fixed-time-ftc
    metrics:
      V.settling_time_s: {diff: 0.1, none_ok: true, unit: "s", why: "diff measured 0, band max(+25 %, +0.1); undefined on some UAV (a step that never enters its band, see docs/comparison.md)"}
      V.overshoot_pct: {diff: 1, none_ok: true, unit: "%", why: "diff measured 0, band max(+25 %, +1); undefined on some UAV (a step smaller than its settling band has no overshoot)"}
      V.steady_state_error: {max: 1.3, diff: 0.14, diff_min: 0.044, unit: "m/s", why: "measured 1.008 + max(25 %, 0.05); diff measured 0.0881, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      V.rmse: {max: 1.7, diff: 0.096, unit: "m/s", why: "measured 1.325 + max(25 %, 0.05); diff measured 0.0459, band max(+25 %, +0.05)"}
      V.max_abs_error: {max: 3.3, diff: 0.17, diff_min: 0.058, unit: "m/s", why: "measured 2.607 + max(25 %, 0.05); diff measured 0.118, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      phi.settling_time_s: {max: 12, diff: 0.1, none_ok: true, unit: "s", why: "measured 8.977 + max(25 %, 0.1); diff measured 0, band max(+25 %, +0.1); undefined on some UAV (a step that never enters its band, see docs/comparison.md)"}
      phi.overshoot_pct: {max: 15, diff: 2.1, diff_min: 0.51, unit: "%", why: "measured 11.65 + max(25 %, 1); diff measured 1.02, band max(+25 %, +1); the same-model reference differs by 0, the measured by >= 1: diff_min half"}
      phi.steady_state_error: {max: 0.5, diff: 0.39, diff_min: 0.15, unit: "deg", why: "measured 0.3968 + max(25 %, 0.05); diff measured 0.309, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      phi.rmse: {max: 2.9, diff: 1.4, diff_min: 0.52, unit: "deg", why: "measured 2.318 + max(25 %, 0.05); diff measured 1.06, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      phi.max_abs_error: {max: 7.4, diff: 3.1, diff_min: 1.2, unit: "deg", why: "measured 5.848 + max(25 %, 0.05); diff measured 2.48, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      theta.settling_time_s: {max: 11, diff: 5.7, diff_min: 2.2, unit: "s", why: "measured 8.441 + max(25 %, 0.1); diff measured 4.51, band max(+25 %, +0.1); the same-model reference differs by 0, the measured by >= 0.1: diff_min half"}
      theta.overshoot_pct: {max: 21, diff: 15, diff_min: 5.9, unit: "%", why: "measured 16.34 + max(25 %, 1); diff measured 12, band max(+25 %, +1); the same-model reference differs by 0, the measured by >= 1: diff_min half"}
      theta.steady_state_error: {max: 0.31, diff: 0.26, diff_min: 0.1, unit: "deg", why: "measured 0.2477 + max(25 %, 0.05); diff measured 0.206, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      theta.rmse: {max: 1.1, diff: 0.33, diff_min: 0.13, unit: "deg", why: "measured 0.8771 + max(25 %, 0.05); diff measured 0.261, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      theta.max_abs_error: {max: 2.8, diff: 0.45, diff_min: 0.17, unit: "deg", why: "measured 2.233 + max(25 %, 0.05); diff measured 0.359, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      psi.settling_time_s: {max: 23, diff: 1.3, diff_min: 0.48, unit: "s", why: "measured 17.84 + max(25 %, 0.1); diff measured 0.962, band max(+25 %, +0.1); the same-model reference differs by 0, the measured by >= 0.1: diff_min half"}
      psi.overshoot_pct: {max: 8.3, diff: 1.2, unit: "%", why: "measured 6.613 + max(25 %, 1); diff measured 0.126, band max(+25 %, +1)"}
      psi.steady_state_error: {max: 0.33, diff: 0.25, diff_min: 0.097, unit: "deg", why: "measured 0.2599 + max(25 %, 0.05); diff measured 0.195, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      psi.rmse: {max: 1.6, diff: 0.22, diff_min: 0.081, unit: "deg", why: "measured 1.263 + max(25 %, 0.05); diff measured 0.163, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      psi.max_abs_error: {max: 5.4, diff: 0.63, diff_min: 0.25, unit: "deg", why: "measured 4.248 + max(25 %, 0.05); diff measured 0.501, band max(+25 %, +0.05); the same-model reference differs by 0, the measured by >= 0.05: diff_min half"}
      margins.min: {min: 0.15, diff: 0.021, diff_min: 0.0051, unit: "1", why: "paper: > 0 (no breach); band: measured 0.2081 - 25 %; diff measured 0.0103, band max(+25 %, +0.01); the same-model reference differs by 0, the measured by >= 0.01: diff_min half"}
      effort.thrust: {max: 280, diff_rel: 0.1, diff_min: 8.2, unit: "N^2 s", why: "measured 222.3 + max(25 %, 0); diff measured 8 % of analytic, band max(+25 %, +1 %-point); the same-model reference differs by 0, the measured by >= 0: diff_min half"}
      effort.aileron: {max: 0.014, diff_rel: 0.98, diff_min: 0.0023, unit: "rad^2 s", why: "measured 0.01089 + max(25 %, 0); diff measured 77.9 % of analytic, band max(+25 %, +1 %-point); the same-model reference differs by 0, the measured by >= 0: diff_min half"}
      effort.elevator: {max: 0.23, diff_rel: 0.3, diff_min: 0.02, unit: "rad^2 s", why: "measured 0.1798 + max(25 %, 0); diff measured 23.2 % of analytic, band max(+25 %, +1 %-point); the same-model reference differs by 0, the measured by >= 0: diff_min half"}
      effort.rudder: {max: 0.015, diff_rel: 0.35, diff_min: 0.0016, unit: "rad^2 s", why: "measured 0.01198 + max(25 %, 0); diff measured 27.3 % of analytic, band max(+25 %, +1 %-point); the same-model reference differs by 0, the measured by >= 0: diff_min half"}
