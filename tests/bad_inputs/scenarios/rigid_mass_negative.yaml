name: box_short
rigid_bodies:
  - name: box
    mass_kg: -100
    Ixx_kg_m2: 10
    Iyy_kg_m2: 20
    Izz_kg_m2: 25
    initial: {state: {altitude_m: 100, p_rad_s: 0.5}}
simulation:
  duration_s: 0.1
  dt_s: 0.01
  engine: native
