# The shipped law: one gain set per aircraft and controller, the same for every draw of that aircraft
# (flightsim.studies.benchmark, docs/benchmark.md). aerosonde / fixed-time-ftc: the extended law's gains
# as committed in the paper tasks' scenarios (scenarios/paper_task1_penetration.yaml, identical in
# paper_task2_turn_climb.yaml). They were tuned on the two paper tasks (docs/controller.md), not on the
# benchmark's train seeds: a retune by the benchmark's protocol (train seeds only) replaces them here.
aerosonde:
  fixed-time-ftc:
    law: extended
    c_v1: 300
    c_v2: 0.05
    eps_v: 1.0e-06
    gamma_v: [1, 1, 1000000.0]
    sigma_v: [0.001, 0.001, 1.0e-08]
    lambda1: 1.0
    lambda2: 0.5
    K2: [0.65, 0.65, 0.65]
    K3: [1.8, 1.8, 1.8]
    K4: [33, 33, 33]
    K5: [44, 44, 44]
    kappa_filter: 6.0
    eps_w: 400
    h_w1: 1000
    h_w2: 30
    gamma_w: [1.0e-06, 1.0e-07]
    sigma_w: [0.001, 0.001]
    input_weighting: equalise_scheduled
    nominal_moment: cancel_trim
    sideslip_cancel_fraction: 0.5
    rate_command_cap: derived
    rate_command_cap_safety: 0.9
    rate_command_cap_max: 0.6
    rate_command_shaping: euler
    moment_estimate_gain: 150
    moment_estimate_weighting: lyapunov
    moment_estimate_max_radps2: 100
    start: trim
    speed_feedforward: true
    speed_integral_gain: 0.1
    speed_proportional_gain: 0.6
# ultrastick25e / fixed-time-ftc: the extended law with the Ultra Stick 25e gain set (docs/controller.md,
# "Ultra Stick 25e gains"), tuned by the protocol: chosen on train seeds 0-39 of family benign of
# flightsim/data/distributions/ultrastick25e.yaml (JSBSim), never on the shipped files;
# scenarios/ultrastick_task*.yaml and ultrastick_stuck_aileron.yaml carry the same set (tests/test_ultrastick.py).
ultrastick25e:
  fixed-time-ftc:
    law: extended
    c_v1: 0.3
    c_v2: 0.05
    eps_v: 0.03
    gamma_v: [1, 1, 1000.0]
    sigma_v: [0.001, 0.001, 1.0e-08]
    lambda1: 1.0
    lambda2: 0.5
    K2: [0.065, 0.065, 0.065]
    K3: [0.18, 0.18, 0.18]
    K4: [3.3, 3.3, 3.3]
    K5: [4.4, 4.4, 4.4]
    kappa_filter: 6.0
    eps_w: 400
    h_w1: 1000
    h_w2: 30
    gamma_w: [1.0e-06, 1.0e-07]
    sigma_w: [0.001, 0.001]
    input_weighting: equalise_scheduled
    nominal_moment: cancel_trim
    sideslip_cancel_fraction: 0.5
    rate_command_cap: derived
    rate_command_cap_safety: 0.45
    rate_command_shaping: euler
    moment_estimate_gain: 30
    moment_estimate_weighting: lyapunov
    moment_estimate_max_radps2: 100
    start: trim
