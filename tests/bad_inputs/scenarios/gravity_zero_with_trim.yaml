name: navion_short
description: one second of trimmed Navion flight (bad-input corpus base)
aircraft:
  - name: navion
    file: ../../../worlds/aircraft/navion.yaml
    initial:
      trim: {mode: level, speed_m_s: 53.6, altitude_m: 1000, heading_deg: 0}
    inputs:
      - {channel: delta_e, type: step, amplitude_deg: -1, t_start_s: 0.05}
    actuators:
      lag_s: 0.05
    controllers:
      - {type: pitch_damper, gain: 0.1}
simulation:
  duration_s: 0.1
  gravity_m_s2: 0
  dt_s: 0.01
  engine: native
  world:
    ground: {enabled: true, altitude_m: 0}
output:
  log_every: 1
