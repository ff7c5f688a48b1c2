name: f4c_longitudinal_lqr
aircraft: ../../../worlds/aircraft/f4c.yaml
model: auto
trim: {mode: level}
subsystem: longitudinal
Q_diag: {u: 0.04, w: 0.04, q: 100, theta: 100}
R_diag: {delta_e: 100}
