# The benchmark's scenario families for aerosonde-hifi (flightsim.distributions, docs/benchmark.md,
# "The aerosonde-hifi families"): the plant is aerosonde-hifi (the 2012 book's aerodynamics and mass,
# corrected by issue 27, and mavsim's motor and propeller in JSBSim; docs/airframe.md), the
# controllers' model is the nominal aerosonde (nominal_aircraft; the benchmark gives them the
# nominal's shipped gains). The Aerosonde's families (flightsim/data/distributions/aerosonde.yaml),
# same names and sections, moved into what the hifi's propulsion holds. Departures from the
# Aerosonde's file, each marked below (numbers: python -m flightsim.studies.hifi_envelope, 300 m):
# - speeds: starts and reference 20-28 m/s (the Aerosonde's 30-45 and 32-48 are beyond the
#   propeller: 22.5 N at full throttle at 30 m/s, 0 near 38 m/s; top level speed about 32.3 m/s);
#   at 28 m/s a +5 deg pitch step needs 18.9 N of the 28.0 N full throttle gives (20.2 N with mass
#   and C_Dp 20 % up), at 30 m/s 21.9 N of 22.5 N (24.1 N uncertain: not held);
# - the speed bounds 15-40 m/s (the Aerosonde's 0-100): 1.2 times the lowest level trim (12.5 m/s,
#   alpha 23 deg) and above the propeller's zero-thrust speed; scenarios/hifi_cruise.yaml's bounds;
# - the speed prefilter's rate 1 m/s^2 (the Aerosonde's 3): the level excess of full throttle at
#   28 m/s is 1.12 m/s^2 (15.1 N on 13.5 kg); 3 m/s^2 would need 40.5 N more than the drag;
# - initial-state stress speeds 18-31 m/s (the Aerosonde's 28-48: its benign starts widened by
#   2 m/s below and 3 above, the same here; 31 m/s is held level, 15.1 of 19.7 N).
# Everything else is the Aerosonde's: bounds p, q 10, r 5 deg/s, phi, theta 60 deg (the paper's),
# team, offsets, rates, heading and pitch steps, ramps, faults, wind and turbulence, uncertainty,
# scale, stress offsets. The factors of the uncertainty family scale the plant's airframe (the
# hifi's), never the controllers' model. The seeds are the benchmark's (benchmark_seeds.yaml): a
# draw depends on (family, seed) only, so seed s of a family draws the same team, graph, offsets,
# faults and quantiles of every range as the Aerosonde's seed s.
name: aerosonde-hifi
description: "aerosonde-hifi benchmark families: the Aerosonde's, at the speeds the hifi's propulsion holds, flown by controllers on the nominal aerosonde"
aircraft: aerosonde-hifi
nominal_aircraft: aerosonde

constraints:
  # departs: 15-40 m/s (the Aerosonde's 0-100), the header's reason
  speed_mps: {min: 15.0, max: 40.0}
  attitude_deg: {phi: 60.0, theta: 60.0, psi: 180.0}
  rates_degps: {p: 10.0, q: 10.0, r: 5.0}
  on_breach: stop

families:
  benign: &benign
    description: "2-5 UAVs, starts 20-28 m/s, offsets up to phi 10, theta 6, psi 12 deg, small body rates, 2-3 steps in speed (20-28 m/s), heading and pitch; no fault, no wind"
    duration_s: 20.0
    dt_s: 0.002
    team: &team
      uavs: {min: 2, max: 5}
      topology: [chain, ring, star, random]
      leaders: {min: 1, max: 3}
      spacing_m: {min: 20.0, max: 40.0}
      north_jitter_m: 10.0
      height_m: {min: 200.0, max: 400.0}
    initial: &initial
      # departs: 20-28 m/s (the Aerosonde's 30-45), the header's reason
      speed_mps: {min: 20.0, max: 28.0}
      attitude_deg:
        phi: {min: -10.0, max: 10.0}
        theta: {min: -6.0, max: 6.0}
        psi: {min: -12.0, max: 12.0}
      rates_degps:
        p: {min: -2.0, max: 2.0}
        q: {min: -2.0, max: 2.0}
        r: {min: -1.0, max: 1.0}
    reference: &reference
      steps: {min: 2, max: 3}
      first_step_s: {min: 2.5, max: 3.5}
      step_gap_s: {min: 6.6, max: 7.5}
      # departs: 20-28 m/s (the Aerosonde's 32-48): a +5 deg pitch step held with margin at 28 m/s
      speed_mps: {min: 20.0, max: 28.0}
      heading_step_deg: {min: -25.0, max: 25.0}
      climb_deg: {min: -5.0, max: 5.0}
      prefilter:
        speed_natural_frequency_radps: 2.0
        # departs: 1 m/s^2 (the Aerosonde's 3): what full throttle gives at 28 m/s level (1.12 m/s^2)
        speed_max_rate_mps2: 1.0
        attitude_natural_frequency_radps: 5.0
        attitude_max_rate_degps: 4.5

  faults-within-proof:
    <<: *benign
    description: "benign, plus 1-2 faults the paper's (12)/(16) covers: loss of effectiveness (rho 0.5-0.9), bias (1-3 deg) or thrust loss, onset 3-12 s"
    faults:
      count: {min: 1, max: 2}
      kinds: {loss_of_effectiveness: 0.5, bias: 0.25, thrust_loss: 0.25}
      channels: [aileron, elevator, rudder]
      onset_s: {min: 3.0, max: 12.0}
      rho: {min: 0.5, max: 0.9}
      bias_deg: {min: 1.0, max: 3.0}

  faults-outside-proof:
    <<: *benign
    description: "benign, plus one fault no rho in (0, 1] expresses: stuck (-5..5 deg), lock-in-place, float or hard-over, onset 3-12 s"
    faults:
      count: {min: 1, max: 1}
      kinds: {stuck: 0.25, lock_in_place: 0.25, float: 0.25, hard_over: 0.25}
      channels: [aileron, elevator, rudder]
      onset_s: {min: 3.0, max: 12.0}
      stuck_deg: {min: -5.0, max: 5.0}

  turbulence:
    <<: *benign
    description: "benign, plus steady wind up to 5 m/s and Dryden turbulence, W20 4-10 m/s (light, MIL-F-8785C); JSBSim only"
    environment:
      wind: {speed_mps: {min: 0.0, max: 5.0}}
      turbulence: {probability: 1.0, w20_mps: {min: 4.0, max: 10.0}, severity: 1}

  uncertainty:
    <<: *benign
    description: "benign, plus per UAV a plant with mass, each inertia entry and every aerodynamic derivative of the hifi airframe scaled by uniform factors in [1 - L, 1 + L], L 0.2-0.4 (the controllers keep the nominal aerosonde)"
    uncertainty: {probability: 1.0, level: {min: 0.2, max: 0.4}}

  scale:
    <<: *benign
    description: "benign with 6-8 UAVs, and on about half the links a delay of 1-5 ticks and 0-5 % loss"
    team:
      <<: *team
      uavs: {min: 6, max: 8}
    network:
      link_probability: 0.5
      delay_ticks: {min: 1, max: 5}
      loss_probability: {min: 0.0, max: 0.05}

  initial-state-stress:
    <<: *benign
    description: "benign with offsets and body rates up to 80 % of the bounds (phi 48, theta 20, psi 30 deg; p, q 8, r 4 deg/s) and speeds 18-31 m/s"
    initial:
      # departs: 18-31 m/s (the Aerosonde's 28-48): benign's starts widened as the Aerosonde's are
      speed_mps: {min: 18.0, max: 31.0}
      attitude_deg:
        phi: {min: -48.0, max: 48.0}
        theta: {min: -20.0, max: 20.0}
        psi: {min: -30.0, max: 30.0}
      rates_degps:
        p: {min: -8.0, max: 8.0}
        q: {min: -8.0, max: 8.0}
        r: {min: -4.0, max: 4.0}
