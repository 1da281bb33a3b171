# JSBSim's A4 (a single-jet attack aircraft nobody here wrote) on its identified nominal model
# (aircraft/a4: `flightsim identify A4 --speeds 120,140,160`, interface.yaml, thrust_map.yaml;
# docs/aircraft.md): the c172p task (scenarios/c172p_turn_climb.yaml) at 140 m/s, with the c172p's
# gains. A second aircraft class beside the c172p.
name: a4_turn_climb
description: "JSBSim A4 (identified nominal): attitude steps phi = psi = 10, theta = 5 deg at 5 s, back at 15 s, V_r = 140 m/s; UAV 2 elevator rho = 0.8 on (15, 18] s"
aircraft: a4
plant: jsbsim
duration_s: 24.0
dt_s: 0.002
seed: 2
origin: {altitude_m: 900.0}

uavs:
  - name: uav1
    initial:
      position_m: {north: 20.0, east: 0.0, height: 100.0}
      speed_mps: 140.0
      attitude_deg: {phi: 1.0, theta: 0.0, psi: 0.0}
  - name: uav2
    initial:
      position_m: {north: 0.0, east: 20.0, height: 100.0}
      speed_mps: 140.0
  - name: uav3
    initial:
      position_m: {north: 0.0, east: -20.0, height: 100.0}
      speed_mps: 139.5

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
    - {start_s: 0.0, speed_mps: 140.0, attitude_deg: {phi: 0, theta: 0, psi: 0}}
    - {start_s: 5.0, speed_mps: 140.0, attitude_deg: {phi: 10, theta: 5, psi: 10}}
    - {start_s: 15.0, speed_mps: 140.0, attitude_deg: {phi: 0, theta: 0, psi: 10}}

constraints:
  speed_mps: {min: 0.0, max: 250.0}
  attitude_deg: {phi: 60.0, theta: 60.0, psi: 180.0}
  rates_degps: {p: 10.0, q: 10.0, r: 5.0}
  on_breach: stop

controller:
  name: fixed-time-ftc
  gains:
    # The c172p's gains (scenarios/c172p_turn_climb.yaml: the Aerosonde's with K2..K5 x 0.25 and
    # gamma_v3 = 1e4) and a larger initial speed-loop estimate beta_v0 = 6: with 1 the speed law (30)
    # leaves a steady error of -4.3 m/s at 140 m/s, with 3 -1.7 m/s, with 6 -0.8 m/s (docs/aircraft.md).
    fixed-time-ftc:
      c_v1: 300
      c_v2: 0.05
      eps_v: 1.0e-6
      gamma_v: [1, 1, 1.0e+4]
      beta_v0: 6.0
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
      start: trim

faults:
  - uav: 2
    channel: elevator
    kind: loss_of_effectiveness
    rho: 0.8
    start_s: 15.0
    end_s: 18.0
