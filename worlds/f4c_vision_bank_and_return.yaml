# Bank and return fed by the camera (issue 6, "In the loop"): the steady-state
# LQ tracker of f4c_lq_tracker.yaml (paper (9), 50 Hz) banks the F-4C to
# 10 deg at 2 s and back to wings level at 15 s, seeing theta, phi, psi from
# the camera (30 Hz, 50 ms latency) instead of the truth. Twin:
# f4c_vision_bank_and_return_truth.yaml.
name: f4c_vision_bank_and_return
description: F-4C in Bullet, LQ tracker bank to 10 deg and back fed by the camera's attitude (30 Hz, 50 ms).
aircraft:
  - name: f4c
    file: aircraft/f4c.yaml
    initial:
      trim: {mode: level}
    actuators:
      lag_s: {delta_e: 0.05, delta_a: 0.05, delta_r: 0.05, thrust: 0.5}
    controllers:
      - type: lq_tracker
        sample_rate_hz: 50
        subsystem: attitude
        Q_diag: {u: 0.04, v: 0.04, w: 0.04, p: 25, q: 25, r: 25, theta: 820.7, phi: 131.3}
        R_diag: {delta_e: 32.83, delta_a: 32.83, delta_r: 32.83, thrust: 2.5e-9}
        reference:
          - {t_s: 2, phi_deg: 10}
          - {t_s: 15}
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
      on_loss: hold
      max_hold_s: 2
      feeds: all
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
