# Aerosonde-class small fixed-wing UAV.
#
# Mass, inertia, geometry and aerodynamic derivatives: Beard & McLain, "Small Unmanned Aircraft:
# Theory and Practice" (2012), as in their current mavsim code (parameter set "B":
# randybeard/mavsim_public, mavsim_python/parameters/aerosonde_parameters.py).
# Choices of this project (reasons in docs/airframe.md):
#   - drag: quadratic polar C_D = C_Dp + C_L_lin^2 / (pi e AR) with C_Dp = 0.043 (the set's C_D0);
#     mavsim's own C_D_p = 0 gives L/D ~ 113, which no real aircraft reaches.
#   - thrust: an ideal body-x force at the CG, first-order lag, limits [0, 120] N.
#   - surfaces: first-order servo lag 50 rad/s, rate limit 250 deg/s, deflection limit 30 deg.
# Units: SI, angles in rad, unless the key says otherwise.
name: aerosonde
description: Aerosonde-class UAV, Beard & McLain (2012) / mavsim_public parameter set
source: "randybeard/mavsim_public mavsim_python/parameters/aerosonde_parameters.py"

mass_kg: 11.0
inertia_kgm2: {Jx: 0.8244, Jy: 1.135, Jz: 1.759, Jxz: 0.1204}
geometry: {S_m2: 0.55, b_m: 2.8956, c_m: 0.18994}

aero:
  # longitudinal
  C_L0: 0.23
  C_La: 5.61
  C_Lq: 7.95
  C_Lde: 0.13
  C_Dp: 0.043        # parasitic drag (project choice, see header)
  C_Dq: 0.0
  C_Dde: 0.0135
  C_m0: 0.0135
  C_ma: -2.74
  C_mq: -38.21
  C_mde: -0.99
  oswald_e: 0.9
  # stall blending of the lift curve (flat plate past stall)
  stall_M: 50.0
  stall_alpha0_rad: 0.47
  # lateral-directional
  C_Y0: 0.0
  C_Yb: -0.98
  C_Yp: 0.0
  C_Yr: 0.0
  C_Yda: 0.075
  C_Ydr: 0.19
  C_l0: 0.0
  C_lb: -0.13
  C_lp: -0.51
  C_lr: 0.25
  C_lda: 0.17
  C_ldr: 0.0024
  C_n0: 0.0
  C_nb: 0.073
  C_np: 0.069
  C_nr: -0.095
  C_nda: -0.011
  C_ndr: -0.069

actuators:
  thrust:   {bandwidth_radps: 10.0, rate_limit: 400.0, min: 0.0, max: 120.0}     # N, N/s
  aileron:  {bandwidth_radps: 50.0, rate_limit_degps: 250.0, limit_deg: 30.0}
  elevator: {bandwidth_radps: 50.0, rate_limit_degps: 250.0, limit_deg: 30.0}
  rudder:   {bandwidth_radps: 50.0, rate_limit_degps: 250.0, limit_deg: 30.0}
