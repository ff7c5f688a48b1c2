# One hour of flight of the trimmed F-4C with the thesis's pitch-attitude SAS
# (worlds/f4c_pitch_sas.yaml: section 5.2.2, K_theta = -0.1 with Cook's
# elevator sign): the 2-s, 1-deg elevator pulse, then 3596 s of hands-off
# flight. The reliability test (tests/plugin/long_run_test.cpp) flies it on
# every engine and checks no NaN, the state back at the trim within a bound
# derived from the linear closed loop, and no memory growth between 10 and
# 60 minutes.
#
# Logging: one sample per second (log_every 100). With log_every: 1 the run
# keeps all 360 001 samples in memory (README "Reliability").
name: f4c_one_hour_sas
description: Trimmed F-4C, 2-s elevator pulse, pitch-attitude SAS K_theta = -0.1, one hour of flight.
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
      - {type: pitch_attitude, gain: -0.1}     # delta_e = xi + 0.1 (theta - theta_trim)
simulation:
  duration_s: 3600
  dt_s: 0.01
  substeps: 2
  engine: bullet
  world:
    ground: {enabled: true, altitude_m: 0}
output:
  log_every: 100
