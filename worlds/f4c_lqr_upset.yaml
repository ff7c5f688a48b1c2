# An LQR attitude regulator (seed 001, section 2, the steady-state law (9):
# u = -W (x - xbar)) flying the nonlinear F-4C in Bullet near its operating
# point: released at 20 deg bank, 3 deg nose up and 5 deg/s roll rate from the
# trim, two discrete LQRs designed on the linearization at the trim (exact ZOH
# at 50 Hz) bring it back: a longitudinal one on [u w q theta] driving the
# elevator and thrust, a lateral one on [v p r phi psi] driving ailerons and
# rudder (the 12-state model with the three moment controls alone is not
# stabilizable: the speed needs the throttle; README "LQR and LQ tracking").
name: f4c_lqr_upset
description: F-4C in Bullet released from a 20-deg bank upset, longitudinal + lateral discrete LQR at 50 Hz.
aircraft:
  - name: f4c
    file: aircraft/f4c.yaml
    initial:
      trim: {mode: level}
      perturbation: {phi_deg: 20, theta_deg: 3, p_deg_s: 5}
    actuators:
      lag_s: {delta_e: 0.05, delta_a: 0.05, delta_r: 0.05, thrust: 0.5}
    controllers:
      - type: lqr
        sample_rate_hz: 50
        subsystem: longitudinal
        Q_diag: {u: 0.01, w: 0.01, q: 10, theta: 100}
        R_diag: {delta_e: 100, thrust: 1.0e-8}
      - type: lqr
        sample_rate_hz: 50
        subsystem: lateral
        Q_diag: {v: 0.01, p: 10, r: 10, phi: 100, psi: 10}
        R_diag: {delta_a: 100, delta_r: 100}
simulation:
  duration_s: 40
  dt_s: 0.01
  substeps: 2
  engine: bullet
output:
  log_every: 2
