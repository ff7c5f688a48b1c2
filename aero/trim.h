#pragma once
// Trim (thesis 3.2): find the steady state f(x~, u~) = 0 of the 6-DOF model.
//
// Unknowns (9): alpha, beta, phi, theta, delta_e, delta_a, delta_r, thrust,
// and the turn rate psi_dot. With the airspeed V and altitude given, the
// state is v_B = V (cos a cos b, sin b, sin a cos b) (2.17), Euler angles
// (phi, theta, psi = 0) and, for a steady turn (phi' = theta' = 0),
// w_B = psi_dot (-sin th, sin ph cos th, cos ph cos th) (from (2.22)).
// Residuals (9): the thesis's functional components u', v', w' (scaled by 1/g)
// and p', q', r' (rad/s^2), the flight-path angle gamma - gamma_target with
// sin gamma = -(R_NB v_B)_down / V, zero sideslip (coordination), and either
// psi_dot - target (straight flight: 0; turn at a rate) or phi - phi_target
// (turn at a bank angle). Solved by Levenberg-Marquardt (Eigen unsupported,
// MINPACK lmder) with central-difference Jacobians. Bounded unknowns (alpha
// inside the model's validity, surfaces inside their limits, thrust inside
// [min, max] when max > min) are mapped z = mid + half sin(y), so the solver
// never leaves the limits; a limit that binds shows as a residual that does
// not vanish with that unknown at its bound, and is reported by name.
//
// A steady wind (params.wind_N_m_s) is a Galilean shift: the trim is the
// calm-air trim of the air mass (Stevens & Lewis, 3rd ed., 3.6). V, alpha,
// beta and gamma are air-relative, psi = heading_rad is the body's heading (the
// ground track crabs off it), the returned v_B is over the ground
// (v_air_B + R_NB^T w_N), and the force residuals are the air-relative
// accelerations v_B' + w_B x wind_B. Straight flight in wind is a ground-frame
// equilibrium too; a steady turn in wind is steady only in the air mass (its
// ground-frame v_B turns with the wind in body axes).
#include <string>
#include <vector>

#include "aero/aero_model.h"
#include "aero/aircraft.h"
#include "aero/linearize.h"
#include "aero/six_dof.h"

namespace aero {

enum class TrimMode { Level, Climb, Turn };

/// Parses "level" | "climb" | "turn"; throws std::invalid_argument otherwise.
TrimMode parse_trim_mode(const std::string& name);

struct TrimRequest {
  TrimMode mode = TrimMode::Level;
  double V_m_s = 0.0;
  double altitude_m = 0.0;
  double gamma_rad = 0.0;        ///< Climb (and Turn: a climbing/descending spiral); Level forces 0
  bool turn_by_bank = false;     ///< Turn: true -> bank_rad given, false -> turn_rate_rad_s given
  double turn_rate_rad_s = 0.0;  ///< psi_dot, positive = turn right
  double bank_rad = 0.0;
  double heading_rad = 0.0;      ///< psi of the returned state
  double tolerance = 1e-9;       ///< on the residual 2-norm
  int max_evaluations = 4000;
};

/// The file's reference condition as a straight-flight request.
TrimRequest reference_trim_request(const Aircraft& aircraft);

struct TrimResult {
  bool converged = false;
  double residual = 0.0;  ///< 2-norm of the scaled residual vector
  int iterations = 0;
  int evaluations = 0;
  double alpha_rad = 0, beta_rad = 0, theta_rad = 0, phi_rad = 0, psi_dot_rad_s = 0, gamma_rad = 0;
  Controls controls;
  OperatingPoint point;                     ///< state and controls at the trim
  std::vector<std::string> binding_limits;  ///< e.g. "delta_e at max 0.4363 rad"
  std::string message;                      ///< one line: what converged, or why not
};

/// Never throws for an infeasible trim (converged = false and message say why);
/// throws std::invalid_argument for a malformed request (V <= 0, NaN, ...).
TrimResult trim(const Aircraft& aircraft, const AeroModel& model, const SixDofParams& params,
                const TrimRequest& request);

}  // namespace aero
