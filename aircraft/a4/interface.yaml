# Interface of JSBSim's A4 (the jsbsim package's aircraft/A4/A4.xml, loaded from there), a single-jet
# attack aircraft: a second class beside the c172p. Format: docs/aircraft.md. First written by
# `flightsim identify A4` (surface maps measured from JSBSim), then checked and edited by hand:
#   - throttle.bandwidth_radps 3.0, rate_limit_n_per_s 20000: the J52's thrust response measured with
#     the airframe held (throttle 0.4 -> 0.6 at 140 m/s, 1000 m: 63 % in 0.32 s, 90 % in 0.42 s, at most
#     23 kN/s); the analytic plant's thrust lag and the controllers' rate limit, not JSBSim's;
#   - surfaces: the bandwidth and rate limits are the analytic plant's servo (assumed).
model: A4
setup: {fcs/mixture-cmd-norm: 1.0}
engine:
  start: {propulsion/set-running: -1}
  settle_s: 60.0
surfaces:
  aileron:
    command: fcs/aileron-cmd-norm
    position: fcs/left-aileron-pos-rad
    map_deg:
    - [-1.0, -20.053523]
    - [0.0, 0.0]
    - [1.0, 20.053523]
    bandwidth_radps: 50.0
    rate_limit_degps: 250.0
  elevator:
    command: fcs/elevator-cmd-norm
    position: fcs/elevator-pos-rad
    map_deg:
    - [-1.0, -20.053523]
    - [0.0, 0.0]
    - [1.0, 17.188734]
    bandwidth_radps: 50.0
    rate_limit_degps: 250.0
  rudder:
    command: fcs/rudder-cmd-norm
    position: fcs/rudder-pos-rad
    map_deg:
    - [-0.35, -7.018733]
    - [-0.325, -6.517395]
    - [-0.3, -6.016057]
    - [-0.275, -5.514719]
    - [-0.25, -5.013381]
    - [-0.225, -4.512043]
    - [-0.2, -4.010705]
    - [-0.175, -3.509366]
    - [-0.15, -3.008028]
    - [-0.125, -2.50669]
    - [-0.1, -2.005352]
    - [-0.075, -1.504014]
    - [-0.05, -1.002676]
    - [-0.025, -0.501338]
    - [0.0, 0.0]
    - [0.025, 0.501338]
    - [0.05, 1.002676]
    - [0.075, 1.504014]
    - [0.1, 2.005352]
    - [0.125, 2.50669]
    - [0.15, 3.008028]
    - [0.175, 3.509366]
    - [0.2, 4.010705]
    - [0.225, 4.512043]
    - [0.25, 5.013381]
    - [0.275, 5.514719]
    - [0.3, 6.016057]
    - [0.325, 6.517395]
    - [0.35, 7.018733]
    bandwidth_radps: 50.0
    rate_limit_degps: 250.0
throttle:
  command: fcs/throttle-cmd-norm
  position: fcs/throttle-pos-norm
  range: [0.0, 1.0]
  thrust_lbf: forces/fbx-prop-lbs
  thrust_map: thrust_map.yaml
  bandwidth_radps: 3.0
  rate_limit_n_per_s: 20000.0
