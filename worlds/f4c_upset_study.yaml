# The base of `aerobullet upset-study` for the F-4C (tools/upset_study.h): the
# aircraft, its level trim, the actuators and the simulation every case shares.
# No controllers and no perturbation here: the study sets the perturbation per
# grid case and takes each candidate's controllers from its own file, e.g.
#   aerobullet upset-study worlds/f4c_upset_study.yaml \
#     --controllers lqr=worlds/f4c_lqr_upset.yaml,localization=worlds/f4c_localization_upset.yaml
# Actuators: the lags of worlds/f4c_lqr_upset.yaml for both candidates, so
# that they fly with the same actuator limits and dynamics.
name: f4c_upset_study
description: F-4C level trim at Mach 0.6, 35000 ft; base scenario of the upset-recovery study.
aircraft:
  - name: f4c
    file: aircraft/f4c.yaml
    initial:
      trim: {mode: level}
    actuators:
      lag_s: {delta_e: 0.05, delta_a: 0.05, delta_r: 0.05, thrust: 0.5}
simulation:
  duration_s: 30
  dt_s: 0.01
  substeps: 2
  engine: bullet
output:
  log_every: 2
