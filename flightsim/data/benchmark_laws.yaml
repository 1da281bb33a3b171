# The benchmark's default laws (flightsim benchmark without --controllers; docs/benchmark.md).
# id: the name --controllers takes (a registered controller's name picks the first law using it);
# label: the name in every table; controller: a registered controller; gains: "shipped" (the set in
# flightsim/data/shipped_gains.yaml of the controllers' nominal aircraft: the distribution file's
# nominal_aircraft, else its aircraft), a mapping (these gains for every aircraft) or
# "default" (the controller's own GainsModel defaults); tuned: whether the gains were chosen by the
# benchmark's protocol (train seeds only), or the list of aircraft (plants) for which they were - a law with
# tuned: false (or an aircraft not listed) is labelled untuned in every table.
laws:
  - id: ftc-extended
    label: fixed-time-ftc extended (shipped)
    controller: fixed-time-ftc
    gains: shipped
    # the aircraft whose shipped set was chosen on train seeds: the Ultra Stick 25e's (train 0-39 of its
    # benign family, docs/controller.md); the Aerosonde's was tuned on the paper tasks, not on train seeds
    tuned: [ultrastick25e]
  - id: ftc-printed
    label: fixed-time-ftc printed
    controller: fixed-time-ftc
    # the printed law with the same gains, as scenarios/paper_task1_printed_law.yaml flies it
    gains: {K2: [0.65, 0.65, 0.65], K3: [1.8, 1.8, 1.8], K4: [33, 33, 33], K5: [44, 44, 44], c_v1: 300, c_v2: 0.05, eps_v: 1.0e-06, eps_w: 400, gamma_v: [1, 1, 1000000.0], gamma_w: [1.0e-06, 1.0e-10], h_w1: 1000, h_w2: 30, kappa_filter: 6.0, lambda1: 1.0, lambda2: 0.5, law: printed, nominal_moment: none, sigma_v: [0.001, 0.001, 1.0e-08], sigma_w: [0.001, 0.001]}
    tuned: false
  - id: nonlinear
    label: nonlinear [31]
    controller: nonlinear
    gains: default
    tuned: false
  - id: adaptive-backstepping-ftc
    label: adaptive-backstepping-ftc [26]
    controller: adaptive-backstepping-ftc
    gains: default
    tuned: false
  - id: finite-time-ftc
    label: finite-time-ftc [13]
    controller: finite-time-ftc
    gains: default
    tuned: false
  - id: pid
    label: pid
    controller: pid
    gains: default
    tuned: false
