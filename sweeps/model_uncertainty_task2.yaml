# Model uncertainty: the paper's Task 2 (three UAVs, turn and climb, 24 s) on JSBSim with the shipped
# fixed-time-ftc; the plant's mass, inertia tensor (one factor) and every aerodynamic derivative are
# each drawn from uniform [1 - level, 1 + level] per UAV (scenario uncertainty.level,
# flightsim/uncertainty.py), the controllers keep the nominal airframe. Levels 0, 10, 20, 30 %, three
# seeds each. Task 1: sweeps/model_uncertainty.yaml. Results: docs/campaigns.md.
# Run: flightsim sweep sweeps/model_uncertainty_task2.yaml; flightsim sweep-plot <results folder>
name: model_uncertainty_task2
description: "Task 2, plant uncertainty on mass, inertia and every aerodynamic derivative, 0-30 %"
base: ../scenarios/paper_task2_turn_climb.yaml
seed: 20
plant: jsbsim
controller: fixed-time-ftc
keep_logs: failed
grid:
  uncertainty.level: [0.0, 0.1, 0.2, 0.3]
samples:
  count: 3
