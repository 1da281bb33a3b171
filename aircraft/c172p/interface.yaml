# Interface of the JSBSim aircraft 'c172p' (draft written by flightsim identify: check it;
# docs/aircraft.md). Surface maps measured from JSBSim; actuator dynamics and the throttle's lag are
# assumptions of the nominal model (the analytic plant and the controllers' limits), not JSBSim's.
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
