# LQ regulator of the F-4C's longitudinal motion (thesis example 5.4, Cook's
# data; worlds/aircraft/f4c.yaml), linearized at the file's reference
# condition: Mach 0.6 at 10668 m, V = 178 m/s, level flight.
#
# States u, w [m/s], q [rad/s], theta [rad]; inputs delta_e [rad] (positive
# trailing edge down, M_delta_e < 0) and thrust [N] (deviation from trim).
# Weights by Bryson's rule, 1 / (largest acceptable value)^2 (Bryson & Ho,
# Applied Optimal Control, 1975, 5.4; chosen here, not from the thesis):
#   u 5 m/s, w 5 m/s, q 0.1 rad/s, theta 0.1 rad; delta_e 0.1 rad, thrust 10 kN.
#
#   aerobullet lqr worlds/systems/f4c_longitudinal_lqr.yaml [--json]
name: f4c_longitudinal_lqr
aircraft: ../aircraft/f4c.yaml
model: auto
trim: {mode: level}          # the reference condition; e.g. add speed_m_s: 190, altitude_m: 9000
subsystem: longitudinal
Q_diag: {u: 0.04, w: 0.04, q: 100, theta: 100}
R_diag: {delta_e: 100, thrust: 1.0e-8}
