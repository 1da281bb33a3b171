# Nominal model of the JSBSim aircraft 'c172p' (c172p.xml), identified from JSBSim
# by flightsim 0.1.0 with jsbsim 1.3.3: flightsim identify c172p --speeds 35,45,55 --altitude 1000 -o aircraft/c172p/airframe.yaml
# Method (flightsim/identify.py): mass, inertia and geometry read from JSBSim; trim (straight, level) at
# 35, 45, 55 m/s, altitude 1000 m; JSBSim's aerodynamic forces and moments evaluated
# (run_ic, no time step) at perturbed states about each trim; one line fitted per coefficient; the
# value is the mean over the speeds. Do not edit by hand: run the command again.
# coefficient: value, residual (RMS of the fit / its change), spread over the speeds (max-min)/|mean|
#   C_L0: 0.25863, residual 1.1e-02, spread 2.8e-02
#   C_La: 5.36923, residual 1.1e-02, spread 3.1e-03
#   C_m0: 0.0878429, residual 3.5e-02, spread 3.5e-01
#   C_ma: -1.65483, residual 3.5e-02, spread 4.2e-02
#   C_Dp: 0.0266718, residual 4.2e-03, spread 6.3e-03
#   oswald_e: 0.510799, residual 4.2e-03, spread 9.9e-03
#   C_Y0: 3.38125e-17, residual 0.0e+00, spread 1.1e-16
#   C_l0: -0.0015859, residual 0.0e+00, spread 8.8e-01
#   C_n0: 9.80374e-05, residual 0.0e+00, spread 9.0e-01
#   C_Yb: -0.39255, residual 2.7e-15, spread 2.2e-14
#   C_lb: -0.115339, residual 3.2e-04, spread 1.9e-02
#   C_nb: 0.059893, residual 1.4e-03, spread 1.8e-03
#   C_Yp: -0.108232, residual 6.4e-16, spread 6.2e-01
#   C_lp: -0.489457, residual 2.2e-10, spread 6.9e-03
#   C_np: -0.0275272, residual 3.8e-10, spread 6.2e-03
#   C_Yr: 0.239161, residual 5.1e-16, spread 2.1e-01
#   C_lr: 0.142676, residual 1.0e-04, spread 7.4e-01
#   C_nr: -0.0943041, residual 9.7e-06, spread 1.4e-03
#   C_Lq: 5.53913, residual 8.3e-04, spread 3.6e-14
#   C_Dq: -5.11997e-16, residual 0.0e+00, spread 4.8e-15
#   C_mq: -19.6035, residual 1.0e-03, spread 9.5e-03
#   C_Yda: 8.14217e-32, residual 0.0e+00, spread 5.5e-31
#   C_lda: 0.229, residual 5.5e-17, spread 0.0e+00
#   C_nda: -0.0053, residual 6.1e-17, spread 8.2e-16
#   C_Lde: 0.424279, residual 3.8e-05, spread 5.2e-14
#   C_Dde: 0.0112826, residual 2.5e-01, spread 1.1e+01
#   C_mde: -1.10427, residual 2.8e-03, spread 4.4e-02
#   C_Ydr: 0.187, residual 6.0e-17, spread 3.0e-16
#   C_ldr: 0.0241287, residual 1.4e-06, spread 1.8e-08
#   C_ndr: -0.0433222, residual 7.4e-08, spread 9.0e-03
#   stall_M: 32.4416, residual 0.0e+00, spread 0.0e+00
#   stall_alpha0_rad: 0.352555, residual 0.0e+00, spread 0.0e+00
# Not in the nominal form:
#   C_m0: nonlinear: the line's RMS residual is 3.5 % of its change
#   C_m0: varies with speed by 35 % (0.07006, 0.09244, 0.101 at 35, 45, 55 m/s)
#   C_ma: nonlinear: the line's RMS residual is 3.5 % of its change
#   C_l0: varies with speed by 88 % (-0.002363, -0.001434, -0.0009605 at 35, 45, 55 m/s)
#   C_n0: varies with speed by 90 % (4.81e-05, 0.0001099, 0.0001361 at 35, 45, 55 m/s)
#   C_Yp: varies with speed by 62 % (-0.145, -0.1021, -0.0776 at 35, 45, 55 m/s)
#   C_Yr: varies with speed by 21 % (0.267, 0.2345, 0.216 at 35, 45, 55 m/s)
#   C_lr: varies with speed by 74 % (0.2003, 0.1331, 0.09464 at 35, 45, 55 m/s)
#   C_Dde: nonlinear: the line's RMS residual is 25.1 % of its change
#   C_Dde: varies with speed by 1064 % (-0.06, 0.03385, 0.06 at 35, 45, 55 m/s)
#   C_l0 = -0.00159 identified, written as 0 (flightsim/trim.py trims a symmetric airframe)
#   C_n0 = 9.8e-05 identified, written as 0 (flightsim/trim.py trims a symmetric airframe)
#   dC_l/dq = -0.0173 (not in the nominal form): 2.2 % of the largest nominal C_l term over the same perturbation (at 55 m/s)
#   stall_M, stall_alpha0_rad: the blend fits JSBSim's C_L(alpha) to an RMS of 0.489
# Units: SI, angles in rad, unless the key says otherwise.
name: c172p
description: nominal model of the JSBSim aircraft c172p, identified by flightsim identify
source: c172p.xml
mass_kg: 852.7536438
inertia_kgm2: {Jx: 2066.903657, Jy: 1876.808226, Jz: 3424.203289, Jxz: 22.63489858}
geometry: {S_m2: 16.16512896, b_m: 10.91184, c_m: 1.49352}
actuators:
  thrust: {bandwidth_radps: 0.7, rate_limit: 800.0, min: 247.3211265, max: 2048.368406}
  aileron: {bandwidth_radps: 50.0, rate_limit_degps: 250.0, limit_deg: 14.99717}
  elevator: {bandwidth_radps: 50.0, rate_limit_degps: 250.0, limit_deg: 22.995661}
  rudder: {bandwidth_radps: 50.0, rate_limit_degps: 250.0, limit_deg: 15.996982}
aero:
  C_L0: 0.2586296499
  C_La: 5.369230297
  C_Lq: 5.539134719
  C_Lde: 0.4242786213
  C_Dp: 0.02667180962
  C_Dq: 0.0
  C_Dde: 0.01128256889
  C_m0: 0.08784293924
  C_ma: -1.654828912
  C_mq: -19.60347262
  C_mde: -1.104266753
  oswald_e: 0.5107993303
  stall_M: 32.44157394
  stall_alpha0_rad: 0.3525554444
  C_Y0: 0.0
  C_Yb: -0.3925501433
  C_Yp: -0.1082319794
  C_Yr: 0.2391613558
  C_Yda: 0.0
  C_Ydr: 0.187
  C_l0: 0.0
  C_lb: -0.1153389433
  C_lp: -0.4894571081
  C_lr: 0.1426764598
  C_lda: 0.229
  C_ldr: 0.02412872439
  C_n0: 0.0
  C_nb: 0.05989296635
  C_np: -0.02752715797
  C_nr: -0.09430412478
  C_nda: -0.0053
  C_ndr: -0.04332216263
