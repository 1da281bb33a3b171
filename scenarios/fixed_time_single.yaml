# One UAV, no neighbours, constant references (50 m/s, wings level, heading 0) and no prefilter
# transient: the base of sweeps/fixed_time_initial_error.yaml, which starts the UAV off the
# reference by a random error in speed and each Euler angle (the set-up of
# flightsim/studies/fixed_time.py, generalised). Gains: the committed ones (paper tasks).
name: fixed_time_single
description: "One UAV holding 50 m/s and zero attitude from an initial error (fixed-time property, Lemma 1)"
aircraft: aerosonde
plant: jsbsim
duration_s: 15.0
dt_s: 0.002
seed: 0

uavs:
  - initial:
      position_m: {north: 0.0, east: 0.0, height: 1500.0}
      speed_mps: 50.0

graph:
  adjacency: [[0]]
  leader: [1]

reference:
  segments:
    - {start_s: 0.0, speed_mps: 50.0, attitude_deg: {phi: 0, theta: 0, psi: 0}}
  initial: {speed_mps: 50.0, attitude_deg: {phi: 0, theta: 0, psi: 0}}

constraints:
  on_breach: stop

controller:
  name: fixed-time-ftc
  gains:
    fixed-time-ftc:
      c_v1: 300
      c_v2: 0.05
      eps_v: 1.0e-6
      gamma_v: [1, 1, 1.0e+6]
      sigma_v: [0.001, 0.001, 1.0e-8]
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
      gamma_w: [1.0e-6, 1.0e-7]
      sigma_w: [0.001, 0.001]
      input_weighting: equalise_scheduled
      nominal_moment: cancel_trim
      sideslip_cancel_fraction: 0.5
      rate_command_fraction: 0.7
      rate_command_shaping: euler
      moment_estimate_gain: 150
      moment_estimate_weighting: lyapunov
      moment_estimate_max_radps2: 100
      start: trim
