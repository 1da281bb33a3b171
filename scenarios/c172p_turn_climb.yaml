# JSBSim's c172p (a model nobody here wrote) flying a paper-style task on its identified nominal model
# (aircraft/c172p: airframe.yaml by `flightsim identify c172p --speeds 35,45,55`, interface.yaml,
# thrust_map.yaml; docs/aircraft.md). Three aircraft at 45 m/s (in the c172p's envelope: it trims
# from 35 to 55 m/s at 1000 m), steps to phi = psi = 10 deg and theta = 5 deg (a climb of about
# 3 deg: ~450 N of the ~2000 N full throttle gives at 45 m/s), back to level at 15 s with psi = 10 deg.
# Fault: UAV 2's elevator at 80 % effectiveness on (15, 18] s (the paper's (12), at the command).
name: c172p_turn_climb
description: "JSBSim c172p (identified nominal): attitude steps phi = psi = 10, theta = 5 deg at 5 s, back at 15 s, V_r = 45 m/s; UAV 2 elevator rho = 0.8 on (15, 18] s"
aircraft: c172p
plant: jsbsim
duration_s: 24.0
dt_s: 0.002
seed: 2
origin: {altitude_m: 900.0}

uavs:
  - name: uav1
    initial:
      position_m: {north: 20.0, east: 0.0, height: 100.0}
      speed_mps: 45.0
      attitude_deg: {phi: 1.0, theta: 0.0, psi: 0.0}
  - name: uav2
    initial:
      position_m: {north: 0.0, east: 20.0, height: 100.0}
      speed_mps: 45.0
  - name: uav3
    initial:
      position_m: {north: 0.0, east: -20.0, height: 100.0}
      speed_mps: 44.5

graph:
  adjacency:
    - [0, 1, 0]
    - [1, 0, 1]
    - [0, 1, 0]
  leader: [1, 0, 0]

reference:
  # Steps are ramped (3 m/s^2, 3.5 deg/s) then smoothed by a critically damped 2nd-order filter
  # (flightsim/reference.py): the rates stay inside |q| < 10 deg/s and |r| < 5 deg/s. 3.5 deg/s is
  # the yaw rate fixed-time-ftc commands at most (rate_command_fraction 0.7 x 5 deg/s), so the
  # reference never asks for a heading rate the controller will not command; wn = 10 rad/s keeps
  # the smoothing of the ramp's corners short (docs/controller.md).
  prefilter:
    speed_natural_frequency_radps: 2.0
    speed_max_rate_mps2: 3.0
    attitude_natural_frequency_radps: 10.0
    attitude_max_rate_degps: 3.5
  segments:
    - {start_s: 0.0, speed_mps: 45.0, attitude_deg: {phi: 0, theta: 0, psi: 0}}
    - {start_s: 5.0, speed_mps: 45.0, attitude_deg: {phi: 10, theta: 5, psi: 10}}
    - {start_s: 15.0, speed_mps: 45.0, attitude_deg: {phi: 0, theta: 0, psi: 10}}

constraints:
  speed_mps: {min: 0.0, max: 100.0}
  attitude_deg: {phi: 60.0, theta: 60.0, psi: 180.0}
  rates_degps: {p: 10.0, q: 10.0, r: 5.0}
  on_breach: stop

controller:
  name: fixed-time-ftc
  gains:
    # The Aerosonde's gains (scenarios/paper_task2_turn_climb.yaml, docs/controller.md) with the
    # attitude and rate loops slowed (K2, K3, K4, K5 x 0.25): the c172p's surfaces give 1/25 to 1/45
    # of the Aerosonde's angular accelerations, and the Aerosonde's gains saturate every surface.
    fixed-time-ftc:
      c_v1: 300
      c_v2: 0.05
      eps_v: 1.0e-6
      gamma_v: [1, 1, 1.0e+4]
      sigma_v: [0.001, 0.001, 1.0e-8]
      lambda1: 1.0
      lambda2: 0.5
      K2: [0.1625, 0.1625, 0.1625]
      K3: [0.45, 0.45, 0.45]
      K4: [8.25, 8.25, 8.25]
      K5: [11, 11, 11]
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
      moment_estimate_max_radps2: 100
      speed_feedforward: true
      speed_integral_gain: 0.1
      speed_proportional_gain: 0.6
      start: trim

faults:
  - uav: 2
    channel: elevator
    kind: loss_of_effectiveness
    rho: 0.8
    start_s: 15.0
    end_s: 18.0
