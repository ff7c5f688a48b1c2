# The localization controller (seed 001, section 3: the law (44) with the
# differentiating filters (37), desired dynamics (15), matching (16)-(17))
# flying the nonlinear F-4C in Bullet through three single-axis attitude
# steps: bank 30 deg at t = 2 s, pitch +5 deg at t = 20 s (bank back to the
# trim), heading +20 deg at t = 40 s (pitch back to the trim). Each setpoint
# entry gives all three offsets from the trim (an angle it does not name has
# offset 0). The parameters are designed from the paper's section 3.11
# requirements (tau = 5 s, a = 0.7, d0 = 0.2, |Delta^s|max = 0.0174 rad) at the
# trim by its rules (35), (36), (41), (42) (control/localization/parameter_design.h).
# The paper leaves the throttle outside the law: a speed_hold loop
# (airspeed -> thrust) runs first, the localization law then sets the three
# surfaces and passes the thrust through.
name: f4c_localization_manoeuvre
description: F-4C in Bullet, localization attitude control (paper's section 3.11 requirements), bank / pitch / heading steps.
aircraft:
  - name: f4c
    file: aircraft/f4c.yaml
    initial:
      trim: {mode: level}
    controllers:
      - type: speed_hold
        sample_rate_hz: 50
        gain: 2000            # N per m/s: thrust = xi - K (V - V_trim)
      - type: localization
        sample_rate_hz: 100   # every step: at 50 Hz the fast roll loop (12.6 rad/s, damping 0.2) limit-cycles on the aileron limits
        requirements: {tau_s: 5, a: 0.7, d0: 0.2, steady_error_max_rad: 0.0174}
        setpoints:
          - {t_s: 2, phi_deg: 30}
          - {t_s: 20, theta_deg: 5}
          - {t_s: 40, psi_deg: 20}
simulation:
  duration_s: 60
  dt_s: 0.01
  substeps: 2
  engine: bullet
output:
  log_every: 2
