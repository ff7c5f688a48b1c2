# The F-4C's three dampers, in Bullet: a rudder doublet excites the lightly
# damped dutch roll (zeta 0.09 open loop), an aileron pulse the roll. A yaw
# damper (r -> delta_r through a 1-s washout, so a steady turn is not opposed),
# a roll damper (p -> delta_a) and a pitch damper (q -> delta_e) act on it.
# Gains in u = xi - K z with the signs the aircraft file's Cook derivatives need
# (N_delta_r < 0, L_delta_a > 0, M_delta_e < 0; tests/control/sas_test.cpp).
name: f4c_dampers
description: F-4C in Bullet with yaw damper (washout 1 s), roll and pitch dampers; rudder doublet and aileron pulse.
aircraft:
  - name: f4c
    file: aircraft/f4c.yaml
    inputs:
      - {channel: delta_r, type: doublet, amplitude_deg: 2, t_start_s: 1, width_s: 1}
      - {channel: delta_a, type: doublet, amplitude_deg: 2, t_start_s: 10, width_s: 0.5}
    actuators:
      lag_s: 0.05
    controllers:
      - {type: yaw_damper, gain: -1.0, washout_s: 1.0}
      - {type: roll_damper, gain: 0.3}
      - {type: pitch_damper, gain: -0.2}
simulation:
  duration_s: 30
  dt_s: 0.01
  substeps: 2
  engine: bullet
output:
  log_every: 2
