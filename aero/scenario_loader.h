#pragma once
// Loading and validating scenario files (worlds/*.yaml) into aero::Scenario
// (aero/scenario.h). Same rules as the aircraft files (aero/aircraft_loader.h):
// every dimensional key names its unit, exactly one spelling of a quantity,
// conversion to SI at load time only, and every problem is an aero::LoadError
// "FILE:LINE: field 'a.b[0].c': reason; fix: ..." (unknown keys get the nearest
// known key suggested).
//
// FORMAT (also in worlds/README.md). One YAML mapping:
//
//   name: f4c_elevator_step            # optional, default: the file's stem
//   description: free text             # optional
//   aircraft:                          # list; optional when rigid_bodies has entries (>= 1 body in all)
//     - name: f4c                      #   required, unique among all bodies; letters, digits, _ . -
//       file: aircraft/f4c.yaml        #   required; relative to this file's directory, or absolute
//       model: auto                    #   auto (default) | perturbation | coefficient (aero_model_factory.h)
//       initial:                       #   optional; default: trim at the aircraft file's reference condition
//         trim:                        #   either trim (all fields optional) ...
//           mode: level                #     level | climb | turn; default: turn if bank/turn_rate given,
//                                      #     else climb if gamma given (or the reference has gamma != 0), else level
//           speed_m_s: 178             #     or speed_kt, speed_ft_s, speed_km_h, mach; default: reference speed
//           altitude_m: 10668          #     or altitude_ft; default: reference altitude (ISA 1976 range)
//           gamma_deg: 0               #     or gamma_rad; climb: required unless the reference has one; not with level
//           bank_deg: 30               #     or bank_rad           } turn: exactly one of the two;
//           turn_rate_deg_s: 3         #     or turn_rate_rad_s    } not with level or climb
//           heading_deg: 0             #     or heading_rad; default 0
//           north_m: 0                 #     or north_ft; where the trimmed aircraft starts; default 0
//           east_m: 0                  #     or east_ft (several aircraft: keep them apart)
//         perturbation: {phi_deg: 20}  #   optional with trim: upset at t = 0 (phi/theta/psi _deg|_rad,
//                                      #     p/q/r _deg_s|_rad_s); AircraftInitial::Perturbation
//         state:                       #   ... or an explicit state (not both)
//           north_m: 0                 #     or _ft; default 0 (likewise east_m)
//           altitude_m: 10668          #     or _ft; required for an aircraft
//           u_m_s: 178                 #     or u_ft_s, u_kt; body axes; required (> 0) for an aircraft
//           v_m_s: 0                   #     (likewise w); default 0
//           p_rad_s: 0                 #     or p_deg_s (likewise q, r); default 0
//           phi_deg: 0                 #     or phi_rad (likewise theta, psi; 3-2-1 Euler angles); default 0
//           controls:                  #     optional: held at t = 0; default zero deflections and the
//             delta_e_deg: 0           #       aircraft's reference thrust; or _rad (delta_a, delta_r likewise);
//             thrust_N: 0              #       or thrust_lb; inside the aircraft file's limits
//       inputs:                        #   optional list of signals (aero/input_signal.h); signals on a channel add
//         - {channel: delta_e, type: step, amplitude_rad: 0.005556, t_start_s: 1}
//         - {channel: delta_e, type: doublet, amplitude_deg: 1, t_start_s: 1, width_s: 1}
//         - {channel: delta_e, type: triangle, amplitude_deg: 1, t_start_s: 1, rise_s: 1, fall_s: 1}
//         - {channel: thrust, type: table, points_N: [[0, 0], [10, 1000], [20, 0]]}
//         # channel: delta_e | delta_a | delta_r (amplitude_rad / _deg, points_rad / _deg)
//         #          | thrust (amplitude_N / _lb, points_N / _lb); type: step | doublet | triangle | table;
//         # t_start_s >= 0, default 0; width_s > 0; rise_s, fall_s >= 0 with rise + fall > 0;
//         # points: [[t_s, value], ...], >= 1 point, times strictly increasing
//       actuators:                     #   optional
//         lag_s: 0.05                  #     first-order lag on every channel, or per channel:
//                                      #     lag_s: {delta_e: 0.05, delta_a: 0.05, delta_r: 0.05, thrust: 0.5}; default 0
//         use_rate_limits: true        #     the aircraft file's rate limits; default true
//       controllers:                   #   optional list (aero/controller_spec.h; types and fields:
//         - {type: pitch_attitude, gain: -0.1}   # worlds/README.md "Controllers")
//       camera: {resolution: [640, 480], hfov_deg: 60, depression_deg: 10, rate_hz: 30, latency_s: 0.05}
//                                      #   optional synthetic camera (aero/camera_spec.h; worlds/README.md
//       vision: {estimator: combined, on_loss: hold, feeds: all}   # "Camera and vision"); vision needs camera
//   scene:                             # optional: sky/ground colours, texture, runway, markers (same section)
//   rigid_bodies:                      # optional list: plain rigid bodies, no aerodynamics
//     - name: box                      #   required, unique
//       mass_kg: 17642                 #   the aircraft files' mass keys (mass_slug, weight_lb, ...)
//       Ixx_kg_m2: 33898               #   Ixx, Iyy, Izz required; Ixz optional (default 0)
//       Iyy_kg_m2: 165669
//       Izz_kg_m2: 189496
//       Ixz_kg_m2: 2952
//       initial: {state: {p_rad_s: 0.5, ...}}   # optional; state as above without controls; default at rest
//   wind:                              # optional; default calm
//     steady_N_m_s: [0, 5, 0]          #   air velocity over ground, NED; or speed_m_s / speed_kt + from_deg / from_rad
//     turbulence:                      #   optional; plain data for the turbulence model
//       model: dryden                  #     dryden | none; required in the section
//       intensity: light               #     light | moderate | severe, or W20_m_s / W20_kt,
//                                      #     or sigma_m_s / sigma_ft_s with length_m / length_ft; exactly one
//       seed: 42                       #     whole number >= 0; default 0
//   simulation:                        # required
//     duration_s: 600                  #   required, > 0
//     dt_s: 0.01                       #   required, > 0, <= duration; duration / dt <= 1e8 steps
//     substeps: 1                      #   engine bullet: substeps per step (>= 1); default 1
//     engine: bullet                   #   bullet (default) | native | linear
//     integrator: rk4                  #   engine native: rk4 (default) | dormand_prince | abm
//     gravity_m_s2: 9.80665            #   >= 0; default 9.80665
//     world:                           #   optional
//       up_axis: z                     #     y | z (default z), the Bullet world's up axis (plugin/world_frame.h)
//       ground: {enabled: true, altitude_m: 0}  # optional; enabled defaults to true when the section is given
//       on_ground_contact: stop        #     stop (default) | physical
//     guards:                          #   optional: runtime guards of every aircraft (control/run_guards.h)
//       min_airspeed_m_s: 1            #     or min_airspeed_kt; >= 0; the run stops below it; default 1 m/s (0: off)
//       on_validity: stop              #     stop (default) | warn: alpha or beta beyond the aero model's
//                                      #     stated validity (alpha_min/max, beta_max) stops the run or warns
//       max_saturation_s: 5            #     > 0; a command beyond its actuator limits for longer stops the
//                                      #     run; default: no limit
//   output:                            # optional
//     log_every: 1                     #   log every N-th step, N >= 1; default 1
//     columns: [alpha_deg, mach]       #   extra log columns after the standard ones, no repeats: the
//                                      #   derived quantities of aero/derived_quantities.h (alpha_deg,
//                                      #   beta_deg, phi_deg, theta_deg, psi_deg, gamma_deg, p_deg_s,
//                                      #   q_deg_s, r_deg_s, delta_e_deg, delta_a_deg, delta_r_deg, V_kt,
//                                      #   alt_ft, mach, qbar_Pa, rho_kg_m3, ground_speed_m_s)
//
// Cross checks: at least one body; names unique across aircraft and rigid
// bodies; model coefficient only for coefficient-form aircraft files; an
// aircraft file that fails to load is reported at the scenario's 'file' line
// with the aircraft file's own file:line:field:reason; with the ground
// enabled, no body starts below it.
#include <string>

#include "aero/load_error.h"
#include "aero/scenario.h"

namespace aero {

/// Loads, converts and validates a scenario file and the aircraft files it
/// names. Throws LoadError for any problem; nothing else escapes.
Scenario load_scenario(const std::string& path);

/// Same, from YAML text. `file_name` is used in messages; relative aircraft
/// files resolve against `base_dir` (empty: the directory of `file_name`).
Scenario load_scenario_from_string(const std::string& yaml_text, const std::string& file_name = "<string>",
                                   const std::string& base_dir = "");

}  // namespace aero
