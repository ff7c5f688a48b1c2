name: navion_short
description: one second of trimmed Navion flight (bad-input corpus base)
simulation:
  duration_s: 0.1
  dt_s: 0.01
  engine: native
  world:
    ground: {enabled: true, altitude_m: 0}
output:
  log_every: 1
