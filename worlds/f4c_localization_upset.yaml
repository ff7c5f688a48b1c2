# The localization controller (seed 001, section 3) recovering the nonlinear
# F-4C in Bullet from an upset well outside the linear range the LQR of
# worlds/f4c_lqr_upset.yaml is designed for: released at 60 deg bank, 10 deg
# nose up and 10 deg/s roll rate from the trim. Setpoints: the trim angles.
# Parameters from the paper's section 3.11 requirements at the trim; a
# speed_hold loop (airspeed -> thrust) holds the speed, since the paper's law
# leaves the throttle out.
name: f4c_localization_upset
description: F-4C in Bullet released from a 60-deg bank upset, localization attitude control + speed hold.
aircraft:
  - name: f4c
    file: aircraft/f4c.yaml
    initial:
      trim: {mode: level}
      perturbation: {phi_deg: 60, theta_deg: 10, p_deg_s: 10}
    controllers:
      - type: speed_hold
        sample_rate_hz: 50
        gain: 2000
      - type: localization
        sample_rate_hz: 100   # every step: at 50 Hz the fast roll loop (12.6 rad/s, damping 0.2) limit-cycles on the aileron limits
        requirements: {tau_s: 5, a: 0.7, d0: 0.2, steady_error_max_rad: 0.0174}
simulation:
  duration_s: 40
  dt_s: 0.01
  substeps: 2
  engine: bullet
output:
  log_every: 2
