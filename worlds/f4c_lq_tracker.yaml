# The paper's LQ tracker (seed 001, section 2, steady-state form (9):
# u = -W x + H xbar) flying the nonlinear F-4C in Bullet near its operating
# point: bank to 10 deg at t = 2 s, then also 1 deg more pitch attitude at
# t = 20 s, back to wings level at t = 40 s. Designed on the attitude model
# [u v w p q r theta phi] with all four controls (the paper's 12 states with
# the three moment controls alone are not stabilizable; README "LQ tracking"),
# exact ZOH at 50 Hz, Bryson's-rule weights (5 m/s, 0.2 rad/s, 2 deg pitch,
# 5 deg bank, 10 deg surfaces, 20 kN thrust).
name: f4c_lq_tracker
description: F-4C in Bullet, steady-state LQ tracker (paper (9)) following bank and pitch references at 50 Hz.
aircraft:
  - name: f4c
    file: aircraft/f4c.yaml
    initial:
      trim: {mode: level}
    actuators:
      lag_s: {delta_e: 0.05, delta_a: 0.05, delta_r: 0.05, thrust: 0.5}
    controllers:
      - type: lq_tracker
        sample_rate_hz: 50
        subsystem: attitude
        Q_diag: {u: 0.04, v: 0.04, w: 0.04, p: 25, q: 25, r: 25, theta: 820.7, phi: 131.3}
        R_diag: {delta_e: 32.83, delta_a: 32.83, delta_r: 32.83, thrust: 2.5e-9}
        reference:
          - {t_s: 2, phi_deg: 10}
          - {t_s: 20, phi_deg: 10, theta_deg: 1}
          - {t_s: 40}
simulation:
  duration_s: 60
  dt_s: 0.01
  substeps: 2
  engine: bullet
output:
  log_every: 2
