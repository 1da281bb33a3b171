# Task 2 of Zhang et al. (IEEE Syst. J. 2022), Sec. IV: "coordinated turn and climb", 0-24 s.
# The references are the paper's: phi = theta = psi = 10 deg on (5, 15] s, then psi = 10 deg only.
# Holding phi = 10 deg with psi constant is a rudder-held skid, not a coordinated turn (see docs).
# Fault: UAV 2's elevator at 90 % effectiveness on (15, 18] s (erratum E15: UAV 2, not "follower 1").
name: paper_task2_turn_climb
description: "Paper Task 2: attitude steps to 10 deg at 5 s and 15 s, V_r = 40 m/s; UAV 2 elevator rho = 0.9 on (15, 18] s"
aircraft: aerosonde
plant: jsbsim
duration_s: 24.0
dt_s: 0.002
seed: 2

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
  # Steps are ramped (3 m/s^2, 3.5 deg/s) then smoothed by a critically damped 2nd-order filter
  # (flightsim/reference.py): the rates stay inside |q| < 10 deg/s and |r| < 5 deg/s. 3.5 deg/s was
  # chosen as the yaw rate of the extended law's former fixed cap (0.7 x 5 deg/s); it is kept as the
  # task's reference: the derived cap (rate_command_cap: derived) commands at most about 2.97 deg/s
  # of yaw rate, so psi lags the ramp by up to about 1 deg (docs/controller.md); wn = 10 rad/s keeps
  # the smoothing of the ramp's corners short.
  prefilter:
    speed_natural_frequency_radps: 2.0
    speed_max_rate_mps2: 3.0
    attitude_natural_frequency_radps: 10.0
    attitude_max_rate_degps: 3.5
  segments:
    - {start_s: 0.0, speed_mps: 40.0, attitude_deg: {phi: 0, theta: 0, psi: 0}}
    - {start_s: 5.0, speed_mps: 40.0, attitude_deg: {phi: 10, theta: 10, psi: 10}}
    - {start_s: 15.0, speed_mps: 40.0, attitude_deg: {phi: 0, theta: 0, psi: 10}}

constraints:
  speed_mps: {min: 0.0, max: 100.0}
  attitude_deg: {phi: 60.0, theta: 60.0, psi: 180.0}
  rates_degps: {p: 10.0, q: 10.0, r: 5.0}
  on_breach: stop

controller:
  name: fixed-time-ftc
  gains:
    # Tuned for this airframe on both paper tasks and both plants; how: docs/controller.md.
    fixed-time-ftc:
      # the extended law: the printed one plus the project's additions below (docs/controller.md);
      # the printed law on the same task: paper_task*_printed_law.yaml
      law: extended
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
      rate_command_cap: derived
      rate_command_cap_safety: 0.9
      rate_command_cap_max: 0.6
      rate_command_shaping: euler
      moment_estimate_gain: 150
      moment_estimate_weighting: lyapunov
      moment_estimate_max_radps2: 100
      speed_feedforward: true
      speed_integral_gain: 0.1
      speed_proportional_gain: 0.6
      start: trim

faults:
  - uav: 2
    channel: elevator
    kind: loss_of_effectiveness
    rho: 0.9
    start_s: 15.0
    end_s: 18.0
