name: f4c_longitudinal_lqr
aircraft: ../../../worlds/aircraft/f4c.yaml
model: auto
trim: {mode: level}
subsystem: longitudinal
A: [[1]]
Q_diag: {u: 0.04, w: 0.04, q: 100, theta: 100}
R_diag: {delta_e: 100, thrust: 1.0e-8}
