# The manoeuvre of worlds/f4c_localization_manoeuvre.yaml (bank 30 deg at
# t = 2 s, pitch +5 deg at 20 s, heading +20 deg at 40 s; localization law
# (44) with the filters (37), parameters from the paper's section 3.11
# requirements) with the heading setpoint following the turn:
#   psi0(t) = psi_trim + offset_psi(t) + int_0^t g tan(phi_ref) / V dt
# (a coordinated level turn, thesis section 3.2.3; phi_ref = the bank of the
# desired dynamics (15), V = the trim airspeed; control/localization/
# setpoint_schedule.h). Holding the heading in the bank asks for a steady
# sideslip that fights the bank (12.7 deg of 30 in the manoeuvre file);
# following the turn, the bank reaches its setpoint.
name: f4c_localization_turn
description: F-4C in Bullet, localization attitude control, bank / pitch / heading steps, heading setpoint following the coordinated turn.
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
        sample_rate_hz: 100
        requirements: {tau_s: 5, a: 0.7, d0: 0.2, steady_error_max_rad: 0.0174}
        heading_setpoint: coordinated_turn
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
