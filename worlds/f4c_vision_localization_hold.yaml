# Attitude hold by the localization controller fed by the camera (issue 6,
# "In the loop": the estimates "feed the differentiating filters and the
# localization controller"): the paper's law (44) with the filters (37),
# parameters from the section 3.11 requirements as in
# f4c_localization_manoeuvre.yaml (100 Hz, speed_hold on the throttle), holds
# the trimmed F-4C in light Dryden turbulence, seeing theta, phi, psi from the
# camera (30 Hz, 50 ms latency, landmarks when in view, else the horizon).
# Twin: f4c_vision_localization_hold_truth.yaml (the same gusts, the truth).
# Between frames the angles are the gyro's Euler-rate integral corrected toward
# each estimate at its capture time with a 1-s time constant
# (between_frames: integrate_rates, control/vision/rate_blended_attitude.h). With the
# held, delayed estimate (between_frames: hold) this loop diverges: the fast
# roll loop (damping d0 = 0.2, phase margin about 23 deg) oscillates at about
# 10 rad/s, where 50 ms of latency plus half a 30-Hz frame cost 39 deg of
# phase, and alpha leaves the model's validity at 8.8 s (README "Vision in the
# loop", tests/plugin/vision_localization_test.cpp).
name: f4c_vision_localization_hold
description: F-4C in Bullet, localization attitude hold in light turbulence fed by the camera's attitude (30 Hz, 50 ms).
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
    camera:
      resolution: [640, 480]
      hfov_deg: 60
      depression_deg: 25        # horizon ~25 deg above the image centre, ground 0.5-17 km ahead in view
      rate_hz: 30
      latency_s: 0.05
      noise_sigma: 2
      seed: 1
    vision:
      estimator: combined       # landmarks when seen, else the horizon
      on_loss: integrate_rates
      between_frames: integrate_rates   # gyro between frames, the camera corrects (control/vision/rate_blended_attitude.h)
      correction_time_s: 1              # the blend's time constant: frame errors low-passed at 1 rad/s
      max_hold_s: 2
      feeds: [localization]
wind:
  # Light turbulence of the 10668-m cruise (MIL-F-8785C figure 7, 10^-2 curve at
  # 35 000 ft: sigma 0.4 ft/s; L 1750 ft), given as sigma and length: the altitude
  # model takes the height above the ground, and this ground is raised to 600 m
  # below only for the camera (at 600 m "light" is 2.08 m/s, 17 times stronger).
  turbulence: {model: dryden, sigma_m_s: 0.12192, length_m: 533.4, seed: 42}
simulation:
  duration_s: 30
  dt_s: 0.01
  substeps: 2
  engine: bullet
  world: {ground: {enabled: true, altitude_m: 10068}}
output:
  log_every: 2
scene:
  # The ground plane 600 m below the trimmed F-4C (simulation.world.ground): the
  # flight is the thesis's reference condition (10668 m, fixed derivatives), the
  # camera sees a ground it can measure. 50 ArUco markers (all of DICT_4X4_50),
  # 80 m squares in two rows 300 m apart along the northbound track, every 300 m
  # from 600 m to 7800 m north: several are in view at 1-2 km throughout.
  texture_seed: 7
  texture_scale_m: 400
  runway: {north_m: 9500, east_m: 0, heading_deg: 0, length_m: 3000, width_m: 45}
  markers:
    - {id: 0, north_m: 600, east_m: -150, size_m: 80}
    - {id: 1, north_m: 600, east_m: 150, size_m: 80}
    - {id: 2, north_m: 900, east_m: -150, size_m: 80}
    - {id: 3, north_m: 900, east_m: 150, size_m: 80}
    - {id: 4, north_m: 1200, east_m: -150, size_m: 80}
    - {id: 5, north_m: 1200, east_m: 150, size_m: 80}
    - {id: 6, north_m: 1500, east_m: -150, size_m: 80}
    - {id: 7, north_m: 1500, east_m: 150, size_m: 80}
    - {id: 8, north_m: 1800, east_m: -150, size_m: 80}
    - {id: 9, north_m: 1800, east_m: 150, size_m: 80}
    - {id: 10, north_m: 2100, east_m: -150, size_m: 80}
    - {id: 11, north_m: 2100, east_m: 150, size_m: 80}
    - {id: 12, north_m: 2400, east_m: -150, size_m: 80}
    - {id: 13, north_m: 2400, east_m: 150, size_m: 80}
    - {id: 14, north_m: 2700, east_m: -150, size_m: 80}
    - {id: 15, north_m: 2700, east_m: 150, size_m: 80}
    - {id: 16, north_m: 3000, east_m: -150, size_m: 80}
    - {id: 17, north_m: 3000, east_m: 150, size_m: 80}
    - {id: 18, north_m: 3300, east_m: -150, size_m: 80}
    - {id: 19, north_m: 3300, east_m: 150, size_m: 80}
    - {id: 20, north_m: 3600, east_m: -150, size_m: 80}
    - {id: 21, north_m: 3600, east_m: 150, size_m: 80}
    - {id: 22, north_m: 3900, east_m: -150, size_m: 80}
    - {id: 23, north_m: 3900, east_m: 150, size_m: 80}
    - {id: 24, north_m: 4200, east_m: -150, size_m: 80}
    - {id: 25, north_m: 4200, east_m: 150, size_m: 80}
    - {id: 26, north_m: 4500, east_m: -150, size_m: 80}
    - {id: 27, north_m: 4500, east_m: 150, size_m: 80}
    - {id: 28, north_m: 4800, east_m: -150, size_m: 80}
    - {id: 29, north_m: 4800, east_m: 150, size_m: 80}
    - {id: 30, north_m: 5100, east_m: -150, size_m: 80}
    - {id: 31, north_m: 5100, east_m: 150, size_m: 80}
    - {id: 32, north_m: 5400, east_m: -150, size_m: 80}
    - {id: 33, north_m: 5400, east_m: 150, size_m: 80}
    - {id: 34, north_m: 5700, east_m: -150, size_m: 80}
    - {id: 35, north_m: 5700, east_m: 150, size_m: 80}
    - {id: 36, north_m: 6000, east_m: -150, size_m: 80}
    - {id: 37, north_m: 6000, east_m: 150, size_m: 80}
    - {id: 38, north_m: 6300, east_m: -150, size_m: 80}
    - {id: 39, north_m: 6300, east_m: 150, size_m: 80}
    - {id: 40, north_m: 6600, east_m: -150, size_m: 80}
    - {id: 41, north_m: 6600, east_m: 150, size_m: 80}
    - {id: 42, north_m: 6900, east_m: -150, size_m: 80}
    - {id: 43, north_m: 6900, east_m: 150, size_m: 80}
    - {id: 44, north_m: 7200, east_m: -150, size_m: 80}
    - {id: 45, north_m: 7200, east_m: 150, size_m: 80}
    - {id: 46, north_m: 7500, east_m: -150, size_m: 80}
    - {id: 47, north_m: 7500, east_m: 150, size_m: 80}
    - {id: 48, north_m: 7800, east_m: -150, size_m: 80}
    - {id: 49, north_m: 7800, east_m: 150, size_m: 80}
