#pragma once
// Linearization of the nonlinear 6-DOF model at an operating point (thesis
// 3.3.2): A = df/dx, B = df/du by central differences, on the Euler-angle
// state (the quaternion is mapped to 3-2-1 angles so the states match the
// thesis and the classical form):
//
//   x = [u v w p q r theta phi psi north east down]   (m/s, rad/s, rad, m)
//   u = [delta_e delta_a delta_r thrust]              (rad, N)
//
// f(x, u) = [v_B', w_B', theta', phi', psi', p_N'] with the implicit w_dot /
// alpha_dot term solved exactly (six_dof.h), so A, B include it.
// Separation (thesis 3.4): longitudinal x = [u w q theta], u = [delta_e thrust];
// lateral x = [v p r phi psi], u = [delta_a delta_r].
#include <Eigen/Core>
#include <string>
#include <vector>

#include "aero/aero_model.h"
#include "aero/six_dof.h"

namespace aero {

struct LinearModel {
  Eigen::MatrixXd A, B;
  std::vector<std::string> states, inputs;
  std::vector<std::string> state_units, input_units;
  /// Index of a state or input by name; throws std::out_of_range listing the names.
  int state_index(const std::string& name) const;
  int input_index(const std::string& name) const;
  /// Sub-model with the named states and inputs, in the order given.
  LinearModel select(const std::vector<std::string>& states, const std::vector<std::string>& inputs) const;
};

struct OperatingPoint {
  RigidBodyState state;
  Controls controls;
};

/// The Euler-state right-hand side used by linearize() (exposed for tests).
Eigen::Matrix<double, 12, 1> euler_state_derivative(const Eigen::Matrix<double, 12, 1>& x, const Controls& u,
                                                    const AeroModel& model, const RigidBodyConstants& k);
Eigen::Matrix<double, 12, 1> euler_state_of(const RigidBodyState& s);
/// Inverse of euler_state_of (quaternion from the 3-2-1 angles).
RigidBodyState state_from_euler(const Eigen::Matrix<double, 12, 1>& x);

/// Central differences with a step per variable h_i = 6e-6 * max(|x_i|, scale_i)
/// (scale: V for velocities, 1 rad/s, 1 rad, 100 m, 1 rad, max(|T|, 0.01 m g) N);
/// truncation error O(h^2), round-off O(eps/h). Throws what evaluate_six_dof throws.
LinearModel linearize(const AeroModel& model, const RigidBodyConstants& k, const OperatingPoint& op);

LinearModel longitudinal(const LinearModel& full);  ///< [u w q theta] x [delta_e thrust]
LinearModel lateral(const LinearModel& full);       ///< [v p r phi psi] x [delta_a delta_r]

/// The thesis's separation (3.4) holds at a wings-level trim (straight flight,
/// level or climbing): the longitudinal and lateral blocks do not couple.
/// In a turn they do (the Navion at 45 deg of bank: cross entries up to 6.9,
/// and the split's phugoid period 50 % off the coupled model's). This is the
/// largest cross entry of A (lateral states in the longitudinal rows and back)
/// and of B (lateral inputs in the longitudinal rows and back), each relative
/// to the largest entry of A or B over the nine states of coupled(): 0 to
/// rounding at a wings-level trim.
double lon_lat_coupling(const LinearModel& full);
/// Above this, lon_lat_coupling makes the split a wrong model (the tools then
/// analyse coupled(full)).
constexpr double kSeparableCoupling = 1e-9;
inline bool separable(const LinearModel& full) { return lon_lat_coupling(full) <= kSeparableCoupling; }
/// [u w q theta v p r phi psi] x [delta_e thrust delta_a delta_r]: the model
/// of the motion without the position, for a trim where the split does not hold.
LinearModel coupled(const LinearModel& full);

}  // namespace aero
