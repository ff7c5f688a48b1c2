aircraft:
  name: navion
  file: ../../../worlds/aircraft/navion.yaml
simulation: {duration_s: 0.1, dt_s: 0.01}
