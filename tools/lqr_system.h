#pragma once
// SYSTEM.yaml files of `aerobullet lqr`: a linear model x' = A x + B u with
// the weights of J = int (x^T Q x + u^T R u + 2 x^T N u) dt, written out as
// matrices or taken from an aircraft linearized at a trim (aero/linearize.h).
//
// FORMAT (also in the README, "aerobullet lqr"). One YAML mapping, either
// (a) matrices:
//
//   A: [[0, 1], [0, 0]]      # n x n, a list of rows of numbers (a 1 x 1 matrix may be one number)
//   B: [[0], [1]]            # n x m
//   Q: [[1, 0], [0, 1]]      # n x n, symmetric >= 0   } or Q_diag: {x: 1, v: 1} by state name
//   R: [[1]]                 # m x m, symmetric > 0    } or R_diag: {f: 1} by input name
//   N: [[0], [0]]            # optional n x m cross weight; [[Q, N], [N^T, R]] >= 0
//   states: [x, v]           # optional, default x0, x1, ...
//   inputs: [f]              # optional, default u0, u1, ...
//
// or (b) an aircraft:
//
//   aircraft: ../aircraft/f4c.yaml   # required; relative to this file's directory, or absolute
//   model: auto                      # auto (default) | perturbation | coefficient
//   trim: {mode: level, speed_m_s: 178, altitude_m: 10668}
//                                    # optional, default the aircraft file's reference condition;
//                                    # keys as a scenario's initial.trim: mode, speed_m_s | speed_kt |
//                                    # speed_ft_s | speed_km_h | mach, altitude_m | altitude_ft,
//                                    # gamma_deg | gamma_rad, bank_deg | bank_rad,
//                                    # turn_rate_deg_s | turn_rate_rad_s
//   subsystem: longitudinal          # required: longitudinal [u w q theta] x [delta_e thrust] |
//                                    # lateral [v p r phi psi] x [delta_a delta_r] | full (12 x 4)
//   Q_diag: {u: 1, q: 10, theta: 100}   # by state name; states not named weigh 0 (or Q as a matrix)
//   R_diag: {delta_e: 1, thrust: 1e-8}  # by input name; every input needs a weight > 0 (or R)
//   N: ...                           # optional, as in (a)
//
// Every problem is an aero::LoadError "FILE:LINE: field 'Q[1][0]': reason;
// fix: ..." (aero/yaml_fields.h): unknown keys (nearest suggested), a form
// mixed with the other, non-numbers, ragged rows, sizes that do not match A
// and B, Q not symmetric >= 0 (|Q - Q^T| <= 1e-10 max(1, |Q|), smallest
// eigenvalue >= -1e-10 max(1, |lambda|max)), R not symmetric > 0 (smallest
// eigenvalue > 1e-12 |lambda|max), Q - N R^{-1} N^T not >= 0, unknown state or
// input names, a trim that does not converge.  The same tests as
// control/riccati.h, so a file that loads fails the solve only for an
// unstabilizable pair or no stabilizing solution; LqrSystem::fail() reports
// those at the field they come from.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace tools {

/// Where in the file a quantity came from (for errors found after loading).
struct FieldRef {
  std::string field;  ///< e.g. "B", "Q_diag", "subsystem"
  int line = 0;       ///< 1-based; 0 = unknown
};

struct LqrSystem {
  std::string file;         ///< the SYSTEM.yaml path as given
  std::string description;  ///< "2 states, 1 input" or "<aircraft>, longitudinal, at V = ... m/s, h = ... m"
  Eigen::MatrixXd A, B;     ///< n x n, n x m (continuous time)
  Eigen::MatrixXd Q, R, N;  ///< n x n, m x m, n x m (N zero when not given)
  bool has_cross_weight = false;
  std::vector<std::string> states, inputs;
  FieldRef plant;  ///< the pair (A, B): "B" (form a) or "subsystem" (form b)
  FieldRef q, r;   ///< "Q" or "Q_diag", "R" or "R_diag"

  /// Throws aero::LoadError(file, at.line, at.field, reason, fix).
  [[noreturn]] void fail(const FieldRef& at, const std::string& reason, const std::string& fix) const;
};

/// Reads and validates SYSTEM.yaml (see FORMAT).  Throws aero::LoadError.
LqrSystem load_lqr_system(const std::string& path);

}  // namespace tools
