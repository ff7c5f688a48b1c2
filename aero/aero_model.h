#pragma once
// The interface every aerodynamic model implements: air data, body rates and
// controls in, body-axis wrench out.
//
// Models may depend on one kinematic rate s (w_dot for the thesis's
// perturbation model, alpha_dot for the coefficient model). The wrench is
// affine in s:  F_B = F0_B + dF_B_ds * s,  M_B = M0_B + dM_B_ds * s, and
// s = ds_dvrel . (d/dt v_rel_B). This lets the equations of motion solve the
// implicit ("not in normal form", thesis 3.5) system exactly, see six_dof.h.
#include <string>
#include <Eigen/Core>
#include <cmath>

#include "aero/air_data.h"
#include "aero/controls.h"

namespace aero {

struct AeroInputs {
  Eigen::Vector3d v_rel_B_m_s = Eigen::Vector3d::Zero();  ///< air-relative velocity of the CG, B axes
  AirData air;                                            ///< V, alpha, beta of v_rel_B
  Eigen::Vector3d w_B_rad_s = Eigen::Vector3d::Zero();    ///< body rates p, q, r
  double rho_kg_m3 = 0.0;                                 ///< air density at the aircraft
  double altitude_m = 0.0;
  Controls controls;
};

struct AeroWrench {
  Eigen::Vector3d F_B_N = Eigen::Vector3d::Zero();     ///< force at s = 0 (aero + thrust), B axes
  Eigen::Vector3d M_B_N_m = Eigen::Vector3d::Zero();   ///< moment about the CG at s = 0, B axes
  Eigen::Vector3d dF_B_ds = Eigen::Vector3d::Zero();   ///< sensitivity of F_B to the rate variable s
  Eigen::Vector3d dM_B_ds = Eigen::Vector3d::Zero();
  Eigen::Vector3d ds_dvrel = Eigen::Vector3d::Zero();  ///< s = ds_dvrel . v_rel_B_dot
};

class AeroModel {
 public:
  virtual ~AeroModel() = default;
  virtual AeroWrench evaluate(const AeroInputs& in) const = 0;
  /// Angle of attack range the model claims to be valid in (for runtime guards and trim).
  virtual double alpha_min_rad() const = 0;
  virtual double alpha_max_rad() const = 0;
  /// False for models that need no air data (a plain rigid body): the equations
  /// of motion then skip the atmosphere and air data, so they hold at any speed.
  virtual bool uses_air_data() const { return true; }
  /// Why the model cannot stand for a flight at this altitude and gravity
  /// ("" when it can): a model built for one condition only (the thesis's
  /// perturbation model) says so, and trim() refuses the request.
  virtual std::string condition_outside(double /*altitude_m*/, double /*g_m_s2*/) const { return {}; }
};

/// No aerodynamic force at all: a plain rigid body under gravity.
class ZeroAeroModel final : public AeroModel {
 public:
  AeroWrench evaluate(const AeroInputs&) const override { return {}; }
  double alpha_min_rad() const override { return -M_PI; }
  double alpha_max_rad() const override { return M_PI; }
  bool uses_air_data() const override { return false; }
};

}  // namespace aero
