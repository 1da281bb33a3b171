# Nominal model of the JSBSim aircraft 'A4' (A4.xml), identified from JSBSim
# by flightsim 0.1.0 with jsbsim 1.3.3: flightsim identify A4 --speeds 120,140,160 --altitude 1000 -o aircraft/a4/airframe.yaml
# Method (flightsim/identify.py): mass, inertia and geometry read from JSBSim; trim (straight, level) at
# 120, 140, 160 m/s, altitude 1000 m; JSBSim's aerodynamic forces and moments evaluated
# (run_ic, no time step) at perturbed states about each trim; one line fitted per coefficient; the
# value is the mean over the speeds. Do not edit by hand: run the command again.
# coefficient: value, residual (RMS of the fit / its change), spread over the speeds (max-min)/|mean|
#   C_L0: 0.0808852, residual 7.4e-04, spread 3.4e-15
#   C_La: 3.5279, residual 7.4e-04, spread 3.8e-16
#   C_m0: 0.00335192, residual 1.2e-02, spread 1.4e-01
#   C_ma: -0.388364, residual 1.2e-02, spread 2.6e-05
#   C_Dp: 0.0416171, residual 1.1e-02, spread 5.0e-16
#   oswald_e: 1.11065, residual 1.1e-02, spread 8.0e-16
#   C_Y0: 5.38777e-17, residual 0.0e+00, spread 2.0e-16
#   C_l0: 7.63506e-18, residual 0.0e+00, spread 2.8e-17
#   C_n0: -6.96262e-18, residual 0.0e+00, spread 2.3e-17
#   C_Yb: -1, residual 1.5e-15, spread 1.0e-14
#   C_lb: -0.140117, residual 1.9e-04, spread 2.1e-03
#   C_nb: 0.12, residual 1.5e-15, spread 1.0e-14
#   C_Yp: -6.17153e-31, residual 0.0e+00, spread 1.9e-30
#   C_lp: -0.4, residual 3.2e-16, spread 1.1e-14
#   C_np: 7.10538e-32, residual 0.0e+00, spread 2.1e-31
#   C_Yr: -8.12043e-31, residual 0.0e+00, spread 2.4e-30
#   C_lr: 0.171, residual 1.4e-02, spread 3.2e-15
#   C_nr: -0.36, residual 6.9e-02, spread 1.5e-15
#   C_Lq: 5.85139e-16, residual 0.0e+00, spread 7.9e-15
#   C_Dq: -1.46285e-16, residual 0.0e+00, spread 2.2e-16
#   C_mq: -4.7, residual 4.7e-16, spread 9.3e-15
#   C_Yda: -1.62843e-31, residual 0.0e+00, spread 4.9e-31
#   C_lda: 0.0948113, residual 9.1e-17, spread 4.6e-02
#   C_nda: 1.97738e-32, residual 0.0e+00, spread 5.9e-32
#   C_Lde: 0.2, residual 2.7e-15, spread 3.7e-14
#   C_Dde: -0.0106467, residual 2.4e+00, spread 1.5e+00
#   C_mde: -0.439025, residual 1.7e-03, spread 4.7e-02
#   C_Ydr: -1.44233e-31, residual 0.0e+00, spread 4.3e-31
#   C_ldr: 0.01, residual 6.2e-17, spread 0.0e+00
#   C_ndr: -0.1, residual 4.7e-17, spread 0.0e+00
#   stall_M: 29.0724, residual 0.0e+00, spread 0.0e+00
#   stall_alpha0_rad: 0.377232, residual 0.0e+00, spread 0.0e+00
# Not in the nominal form:
#   C_m0: varies with speed by 14 % (0.0031, 0.003385, 0.003571 at 120, 140, 160 m/s)
#   C_nr: nonlinear: the line's RMS residual is 6.9 % of its change
#   C_Dde: nonlinear: the line's RMS residual is 235.1 % of its change
#   C_Dde: varies with speed by 152 % (-0.01891, -0.01027, -0.002762 at 120, 140, 160 m/s)
#   stall_M, stall_alpha0_rad: the blend fits JSBSim's C_L(alpha) to an RMS of 0.118
# Units: SI, angles in rad, unless the key says otherwise.
name: a4
description: nominal model of the JSBSim aircraft A4, identified by flightsim identify
source: A4.xml
mass_kg: 6010.09882
inertia_kgm2: {Jx: 7833.916105, Jy: 35115.68486, Jz: 27227.53604, Jxz: 0.0}
geometry: {S_m2: 24.1547904, b_m: 8.382, c_m: 2.88036}
actuators:
  thrust: {bandwidth_radps: 3.0, rate_limit: 20000.0, min: 611.7824994, max: 41018.36475}
  aileron: {bandwidth_radps: 50.0, rate_limit_degps: 250.0, limit_deg: 20.053523}
  elevator: {bandwidth_radps: 50.0, rate_limit_degps: 250.0, limit_deg: 17.188734}
  rudder: {bandwidth_radps: 50.0, rate_limit_degps: 250.0, limit_deg: 7.018733}
aero:
  C_L0: 0.08088520503
  C_La: 3.527895182
  C_Lq: 0.0
  C_Lde: 0.2
  C_Dp: 0.04161712966
  C_Dq: 0.0
  C_Dde: -0.01064674536
  C_m0: 0.003351924458
  C_ma: -0.3883644483
  C_mq: -4.7
  C_mde: -0.4390249231
  oswald_e: 1.110654711
  stall_M: 29.07239282
  stall_alpha0_rad: 0.3772316629
  C_Y0: 0.0
  C_Yb: -1.0
  C_Yp: 0.0
  C_Yr: 0.0
  C_Yda: 0.0
  C_Ydr: 0.0
  C_l0: 0.0
  C_lb: -0.1401166733
  C_lp: -0.4
  C_lr: 0.171
  C_lda: 0.09481129083
  C_ldr: 0.01
  C_n0: 0.0
  C_nb: 0.12
  C_np: 0.0
  C_nr: -0.36
  C_nda: 0.0
  C_ndr: -0.1
