name: McDonnell F-4C Phantom (Mach 0.6, 35000 ft)
description: >
  Thesis example 5.4 / Cook, Flight Dynamics Principles. Limits and thrust range
  are assumptions (see comments); everything else is the thesis's data.
mass:
  mass_kg: 17642
  Ixx_kg_m2: 33898
  Iyy_kg_m2: 165669
  Izz_kg_m2: 189496
  Ixz_kg_m2: 78000
geometry:
  S_m2: 49.239
  cbar_m: 4.889
  b_m: 11.787
reference:
  altitude_m: 10668
  V_m_s: 178
  alpha_rad: 0.164
  gamma_rad: 0
  density_kg_m3: 0.3809
thrust:
  reference_N: 0
  min_N: -20000
  max_N: 20000
  X_per_N: 1
  Z_per_N: 0
  M_m: 0
limits:
  elevator: {min_deg: -25, max_deg: 25, rate_deg_s: 60}
  aileron:  {min_deg: -20, max_deg: 20, rate_deg_s: 60}
  rudder:   {min_deg: -30, max_deg: 30, rate_deg_s: 60}
aerodynamics:
  form: cook_dimensionless
  derivatives:
    X_u: 0.0076
    X_w: 0.0483
    X_wdot: 0
    X_q: 0
    X_de: 0.0618
    Z_u: -0.7273
    Z_w: -3.1245
    Z_wdot: -0.3997
    Z_q: -1.2109
    Z_de: -0.3741
    M_u: 0.0340
    M_w: -0.2169
    M_wdot: -0.5910
    M_q: -1.2732
    M_de: -0.5581
    Y_v: -0.5974
    Y_p: 0
    Y_r: 0
    Y_da: -0.0159
    Y_dr: 0.1193
    L_v: -0.1048
    L_p: -0.1164
    L_r: 0.0455
    L_da: 0.0454
    L_dr: 0.0086
    N_v: 0.0987
    N_p: -0.0045
    N_r: -0.1132
    N_da: 0.00084
    N_dr: -0.0741
