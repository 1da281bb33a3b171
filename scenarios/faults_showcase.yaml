# Every kind of actuator fault, a disturbance, steady wind, Dryden turbulence and each link fault
# (delay, packet loss, a link-down window), on the paper's Task 2 (coordinated turn and climb, three
# UAVs, the same references, graph and fixed-time-ftc gains). Flown on JSBSim:
#   flightsim run scenarios/faults_showcase.yaml
# The outcome (which constraints held, which errors settled) is written in docs/scenarios.md.
name: faults_showcase
description: "Task 2 with every fault kind, a disturbance, wind, Dryden turbulence, link delay, loss and a down window"
aircraft: aerosonde
plant: jsbsim
duration_s: 24.0
dt_s: 0.002
seed: 7

uavs:
  - name: uav1
    initial:
      position_m: {north: 20.0, east: 0.0, height: 150.0}
      speed_mps: 40.0
      attitude_deg: {phi: 1.0, theta: 0.0, psi: 0.0}
  - name: uav2
    initial:
      position_m: {north: 0.0, east: 20.0, height: 150.0}
      speed_mps: 40.0
  - name: uav3
    initial:
      position_m: {north: 0.0, east: -20.0, height: 150.0}
      speed_mps: 39.5

graph:
  adjacency:
    - [0, 1, 0]
    - [1, 0, 1]
    - [0, 1, 0]
  leader: [1, 0, 0]

reference:
  # Steps are ramped (3 m/s^2, 4.5 deg/s) then smoothed by a critically damped 2nd-order filter
  # (flightsim/reference.py): the rates stay inside |q| < 10 deg/s and |r| < 5 deg/s.
  prefilter:
    speed_natural_frequency_radps: 2.0
    speed_max_rate_mps2: 3.0
    attitude_natural_frequency_radps: 5.0
    attitude_max_rate_degps: 4.5
  segments:
    - {start_s: 0.0, speed_mps: 40.0, attitude_deg: {phi: 0, theta: 0, psi: 0}}
    - {start_s: 5.0, speed_mps: 40.0, attitude_deg: {phi: 10, theta: 10, psi: 10}}
    - {start_s: 15.0, speed_mps: 40.0, attitude_deg: {phi: 0, theta: 0, psi: 10}}

constraints:
  speed_mps: {min: 0.0, max: 100.0}
  attitude_deg: {phi: 60.0, theta: 60.0, psi: 180.0}
  rates_degps: {p: 10.0, q: 10.0, r: 5.0}
  on_breach: log   # record breaches and fly on, so the run shows the whole story

controller:
  name: fixed-time-ftc
  gains:
    # Tuned for this airframe on both paper tasks and both plants; how: docs/controller.md.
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
      moment_estimate_max_radps2: 100
      start: trim

environment:
  wind_ned_mps: [3.0, -2.0, 0.0]          # steady air-mass velocity (NED): towards the north and the west
  turbulence: {model: dryden, wind_speed_at_6m_mps: 5.0, severity: 2}

faults:
  # faults on one channel compose in list order; windows are (start_s, end_s]
  - {uav: 1, channel: aileron, kind: loss_of_effectiveness, rho: 0.5, ramp_s: 1.0, start_s: 3.0, end_s: 9.0}
  - {uav: 2, channel: thrust, kind: stuck, value_N: 15.0, start_s: 6.0, end_s: 8.0, at: surface}
  - {uav: 3, channel: thrust, kind: lock_in_place, start_s: 9.0, end_s: 11.0, at: surface}
  - {uav: 1, channel: thrust, kind: bias, bias_N: -10.0, start_s: 10.0, end_s: 14.0}
  - {uav: 2, channel: thrust, kind: hard_over, sign: 1, start_s: 12.0, end_s: 13.0}
  - {uav: 2, channel: elevator, kind: loss_of_effectiveness, rho: 0.9, start_s: 15.0, end_s: 18.0}   # the paper's
  - {uav: 1, channel: elevator, kind: float, start_s: 19.0, at: surface}   # to the end of the run

disturbances:
  # the paper's Task 1 d_v on UAV 3, with a small rolling d_w
  - uav: 3
    start_s: 6.0
    end_s: 15.0
    dv_mps2: ["0.5*sin(3*t)", "0.3*cos(2*t)", "0.6*sin(2*t)"]
    dw_radps2: ["0.05*sin(t)", 0.0, 0.0]

network:
  links:
    - {between: [1, 2], delay_ticks: 25}                                   # 50 ms each way
    - {between: [2, 3], loss_probability: 0.2, down: [{start_s: 16.0, end_s: 17.0}]}
