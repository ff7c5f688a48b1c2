name: navion_short
description: one second of trimmed Navion flight (bad-input corpus base)
aircraft:
  - name: navion
    file: ../../../worlds/aircraft/navion.yaml
