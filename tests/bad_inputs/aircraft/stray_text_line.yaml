oops
# the Navion
name: Ryan Navion
description: >
  Nelson, Flight Stability and Automatic Control, 2nd ed., Appendix B. Thrust
  range and control limits are assumptions (see comments).
mass:
  weight_lb: 2750
  Ixx_slug_ft2: 1048
  Iyy_slug_ft2: 3000
  Izz_slug_ft2: 3530
  Ixz_slug_ft2: 0
geometry:
  S_ft2: 184
  cbar_ft: 5.7
  b_ft: 33.4
reference:
  altitude_ft: 0
  V_ft_s: 176
  alpha_deg: 0
  gamma_deg: 0
thrust:
  reference_lb: 339
  min_lb: 0
  max_lb: 460
  X_per_N: 1
  Z_per_N: 0
  M_ft: 0
limits:
  elevator: {min_deg: -25, max_deg: 25, rate_deg_s: 60}
  aileron:  {min_deg: -20, max_deg: 20, rate_deg_s: 60}
  rudder:   {min_deg: -30, max_deg: 30, rate_deg_s: 60}
aerodynamics:
  form: coefficients
  coefficients:
    CL0: 0.41
    CLa_per_rad: 4.44
    CLq: 3.8
    CLadot: 0
    CLde_per_rad: 0.355
    CD0: 0.05
    CDa_per_rad: 0.33
    Cm0: 0
    Cma_per_rad: -0.683
    Cmq: -9.96
    Cmadot: -4.36
    Cmde_per_rad: -0.923
    CYb_per_rad: -0.564
    Clb_per_rad: -0.074
    Cnb_per_rad: 0.071
    Clp: -0.410
    Cnp: -0.0575
    Clr: 0.107
    Cnr: -0.125
    Clda_per_rad: -0.134
    Cnda_per_rad: -0.0035
    CYdr_per_rad: 0.157
    Cldr_per_rad: 0.107
    Cndr_per_rad: -0.072
    alpha_min_deg: -10
    alpha_max_deg: 15
    beta_max_deg: 20
