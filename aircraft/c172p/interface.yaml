# Interface of JSBSim's c172p (the jsbsim package's aircraft/c172p/c172p.xml, loaded from there):
# which properties flightsim writes and reads, and the nominal model's actuator assumptions.
# Format: docs/aircraft.md. First written by `flightsim identify c172p` (surface maps measured from
# JSBSim: its aerosurface_scale components, gain 0.01745 per deg, so 23 deg reads 22.9957), then checked
# and edited by hand:
#   - throttle.bandwidth_radps 0.7, rate_limit_n_per_s 800: the engine's thrust response measured with
#     the airframe held (throttle 0.5 -> 0.7 at 45 m/s, 1000 m: 63 % in 1.5 s, 90 % in 2.5 s); the
#     analytic plant's thrust lag and the controllers' rate limit, not JSBSim's (JSBSim runs the engine);
#   - surfaces: JSBSim's c172p has no surface actuator dynamics (the command sets the position); the
#     bandwidth and rate limits are the analytic plant's servo (the generated Aerosonde's values);
#   - throttle.range starts at 0.3: below it the thrust falls with throttle at some speeds
#     (windmilling), so the thrust map has no monotone inverse there (identify finds the 0.3).
model: c172p
setup: {fcs/mixture-cmd-norm: 1.0}
engine:
  start: {propulsion/set-running: -1}
  settle_s: 60.0
surfaces:
  aileron:
    command: fcs/aileron-cmd-norm
    position: fcs/left-aileron-pos-rad
    map_deg:
    - [-1.0, -19.996227]
    - [0.0, 0.0]
    - [1.0, 14.99717]
    bandwidth_radps: 50.0
    rate_limit_degps: 250.0
  elevator:
    command: fcs/elevator-cmd-norm
    position: fcs/elevator-pos-rad
    map_deg:
    - [-1.0, -27.994718]
    - [0.0, 0.0]
    - [1.0, 22.995661]
    bandwidth_radps: 50.0
    rate_limit_degps: 250.0
  rudder:
    command: fcs/rudder-cmd-norm
    position: fcs/rudder-pos-rad
    map_deg:
    - [-1.0, -15.996982]
    - [0.0, 0.0]
    - [1.0, 15.996982]
    bandwidth_radps: 50.0
    rate_limit_degps: 250.0
throttle:
  command: fcs/throttle-cmd-norm
  position: fcs/throttle-pos-norm
  range: [0.3, 1.0]
  thrust_lbf: forces/fbx-prop-lbs
  thrust_map: thrust_map.yaml
  bandwidth_radps: 0.7
  rate_limit_n_per_s: 800.0
