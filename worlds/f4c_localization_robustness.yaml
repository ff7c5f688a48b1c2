# One robustness case of the localization controller (issue 5): the turn
# manoeuvre of worlds/f4c_localization_turn.yaml flown by a controller whose
# INTERNAL model is off (it believes 20 % more mass, 20 % less inertia and
# 20 % more control power than the aircraft has; the aircraft flown is the
# true F-4C), that sees the angles through white Gaussian noise (sigma 0.05
# deg, seeded), in light Dryden turbulence. The loop gain u^-2 B K0 k kbar
# then scales by inertia / control_derivatives = 0.8 / 1.2 = 0.67
# (K0 = (S L B1)^-1 J T_omega^-1, (16)); mass does not enter the filtered law.
# The cases one at a time: tests/plugin/localization_robustness_test.cpp.
name: f4c_localization_robustness
description: F-4C in Bullet, localization control with model errors, angle noise and light turbulence.
aircraft:
  - name: f4c
    file: aircraft/f4c.yaml
    initial:
      trim: {mode: level}
    controllers:
      - type: speed_hold
        sample_rate_hz: 50
        gain: 2000
      - type: localization
        sample_rate_hz: 100
        requirements: {tau_s: 5, a: 0.7, d0: 0.2, steady_error_max_rad: 0.0174}
        heading_setpoint: coordinated_turn
        model_error: {mass: 1.2, inertia: 0.8, control_derivatives: 1.2}
        measurement_noise: {sigma_deg: 0.05, seed: 7}
        setpoints:
          - {t_s: 2, phi_deg: 30}
          - {t_s: 20, theta_deg: 5}
          - {t_s: 40, psi_deg: 20}
wind:
  turbulence: {model: dryden, intensity: light, seed: 42}
simulation:
  duration_s: 60
  dt_s: 0.01
  substeps: 2
  engine: bullet
output:
  log_every: 2
