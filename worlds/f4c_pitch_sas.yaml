# The thesis's pitch-attitude SAS (section 5.2.2, (5.3); figure 18) flown on the
# nonlinear F-4C in Bullet: the demo's 2-s elevator pulse (1 deg, nose up), with
# the loop delta_e = xi - K_theta (theta - theta_trim) closed every step.
#
# The thesis chooses K_theta = 0.1 with its elevator sign; our aircraft files
# keep Cook's sign (M_delta_e < 0: trailing edge down pitches the nose down), so
# the same loop is K_theta = -0.1 here (README "Stability augmentation").
# Without the SAS the phugoid rings (zeta 0.09, period 82 s: worlds/
# f4c_step_and_recovery.yaml); with it the pitch attitude returns to the trim
# within about 20 s and the phugoid (zeta 0.09 -> 0.49 by `aerobullet modes
# --feedback theta:delta_e:-0.1`) no longer rings.
name: f4c_pitch_sas
description: Trimmed F-4C in Bullet, 2-s elevator pulse, pitch-attitude SAS K_theta = -0.1 (thesis fig. 18).
aircraft:
  - name: f4c
    file: aircraft/f4c.yaml
    initial:
      trim: {mode: level, speed_m_s: 178, altitude_m: 10668, heading_deg: 0}
    inputs:
      - {channel: delta_e, type: step, amplitude_deg: -1, t_start_s: 2}
      - {channel: delta_e, type: step, amplitude_deg: 1, t_start_s: 4}
    actuators:
      lag_s: {delta_e: 0.05, delta_a: 0.05, delta_r: 0.05, thrust: 0.5}
    controllers:
      - {type: pitch_attitude, gain: -0.1}     # u = xi - K z: delta_e = xi + 0.1 (theta - theta_trim)
simulation:
  duration_s: 200
  dt_s: 0.01
  substeps: 2
  engine: bullet
  world:
    ground: {enabled: true, altitude_m: 0}
output:
  log_every: 2
