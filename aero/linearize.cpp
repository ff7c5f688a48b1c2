#include "aero/linearize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aero/rotation.h"

namespace aero {
namespace {

const std::vector<std::string> kStates = {"u", "v", "w", "p", "q", "r", "theta", "phi", "psi", "north", "east", "down"};
const std::vector<std::string> kStateUnits = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s",
                                              "rad", "rad", "rad", "m", "m", "m"};
const std::vector<std::string> kInputs = {"delta_e", "delta_a", "delta_r", "thrust"};
const std::vector<std::string> kInputUnits = {"rad", "rad", "rad", "N"};

int index_of(const std::vector<std::string>& names, const std::string& name, const char* what) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw std::out_of_range(std::string("no ") + what + " named '" + name + "' (have: " + list + ")");
  }
  return static_cast<int>(it - names.begin());
}

}  // namespace

RigidBodyState state_from_euler(const Eigen::Matrix<double, 12, 1>& x) {
  RigidBodyState s;
  s.v_B_m_s = x.segment<3>(0);
  s.w_B_rad_s = x.segment<3>(3);
  s.q_NB = quaternion_from_euler({x(7), x(6), x(8)});
  s.p_N_m = x.segment<3>(9);
  return s;
}

int LinearModel::state_index(const std::string& name) const { return index_of(states, name, "state"); }
int LinearModel::input_index(const std::string& name) const { return index_of(inputs, name, "input"); }

LinearModel LinearModel::select(const std::vector<std::string>& sel_states,
                                const std::vector<std::string>& sel_inputs) const {
  LinearModel out;
  const auto ns = static_cast<Eigen::Index>(sel_states.size());
  const auto ni = static_cast<Eigen::Index>(sel_inputs.size());
  out.A.resize(ns, ns);
  out.B.resize(ns, ni);
  for (Eigen::Index i = 0; i < ns; ++i) {
    const int si = state_index(sel_states[static_cast<size_t>(i)]);
    for (Eigen::Index j = 0; j < ns; ++j) out.A(i, j) = A(si, state_index(sel_states[static_cast<size_t>(j)]));
    for (Eigen::Index j = 0; j < ni; ++j) out.B(i, j) = B(si, input_index(sel_inputs[static_cast<size_t>(j)]));
    out.states.push_back(states[static_cast<size_t>(si)]);
    out.state_units.push_back(state_units[static_cast<size_t>(si)]);
  }
  for (const auto& n : sel_inputs) {
    out.inputs.push_back(n);
    out.input_units.push_back(input_units[static_cast<size_t>(input_index(n))]);
  }
  return out;
}

Eigen::Matrix<double, 12, 1> euler_state_of(const RigidBodyState& s) {
  const EulerAngles e = euler_from_quaternion(s.q_NB);
  Eigen::Matrix<double, 12, 1> x;
  x << s.v_B_m_s, s.w_B_rad_s, e.theta_rad, e.phi_rad, e.psi_rad, s.p_N_m;
  return x;
}

Eigen::Matrix<double, 12, 1> euler_state_derivative(const Eigen::Matrix<double, 12, 1>& x, const Controls& u,
                                                    const AeroModel& model, const RigidBodyConstants& k) {
  const RigidBodyState s = state_from_euler(x);
  const SixDofEvaluation ev = evaluate_six_dof(s, u, model, k);
  const Eigen::Vector3d rates = euler_rates({x(7), x(6), x(8)}, s.w_B_rad_s);  // (phi', theta', psi')
  Eigen::Matrix<double, 12, 1> f;
  f.segment<3>(0) = ev.x_dot.segment<3>(7);
  f.segment<3>(3) = ev.x_dot.segment<3>(10);
  f(6) = rates(1);
  f(7) = rates(0);
  f(8) = rates(2);
  f.segment<3>(9) = ev.x_dot.segment<3>(0);
  return f;
}

LinearModel linearize(const AeroModel& model, const RigidBodyConstants& k, const OperatingPoint& op) {
  const Eigen::Matrix<double, 12, 1> x0 = euler_state_of(op.state);
  const Eigen::Vector4d u0 = op.controls.as_vector();
  const double V = std::max(op.state.v_B_m_s.norm(), 1.0);
  const double thrust_scale = std::max(std::abs(u0(3)), 0.01 * k.params.mass.mass_kg * k.params.g_m_s2);
  const double scale[12] = {V, V, V, 1, 1, 1, 1, 1, 1, 100, 100, 100};
  const double u_scale[4] = {1, 1, 1, thrust_scale};
  constexpr double kRel = 6e-6;  // ~ cbrt(machine epsilon)

  LinearModel lin;
  lin.A.resize(12, 12);
  lin.B.resize(12, 4);
  for (int j = 0; j < 12; ++j) {
    const double h = kRel * std::max(std::abs(x0(j)), scale[j]);
    Eigen::Matrix<double, 12, 1> xp = x0, xm = x0;
    xp(j) += h;
    xm(j) -= h;
    lin.A.col(j) = (euler_state_derivative(xp, op.controls, model, k) -
                    euler_state_derivative(xm, op.controls, model, k)) / (2.0 * h);
  }
  for (int j = 0; j < 4; ++j) {
    const double h = kRel * std::max(std::abs(u0(j)), u_scale[j]);
    Eigen::Vector4d up = u0, um = u0;
    up(j) += h;
    um(j) -= h;
    lin.B.col(j) = (euler_state_derivative(x0, Controls::from_vector(up), model, k) -
                    euler_state_derivative(x0, Controls::from_vector(um), model, k)) / (2.0 * h);
  }
  lin.states = kStates;
  lin.state_units = kStateUnits;
  lin.inputs = kInputs;
  lin.input_units = kInputUnits;
  return lin;
}

namespace {
const std::vector<std::string> kLonStates = {"u", "w", "q", "theta"}, kLatStates = {"v", "p", "r", "phi", "psi"};
const std::vector<std::string> kLonInputs = {"delta_e", "thrust"}, kLatInputs = {"delta_a", "delta_r"};
}  // namespace

LinearModel longitudinal(const LinearModel& full) {
  return full.select(kLonStates, kLonInputs);
}

LinearModel lateral(const LinearModel& full) {
  return full.select(kLatStates, kLatInputs);
}

double lon_lat_coupling(const LinearModel& full) {
  const LinearModel c = coupled(full);
  const Eigen::Index nl = static_cast<Eigen::Index>(kLonStates.size());
  const Eigen::Index nt = static_cast<Eigen::Index>(kLatStates.size());
  const Eigen::Index ml = static_cast<Eigen::Index>(kLonInputs.size());
  const Eigen::Index mt = static_cast<Eigen::Index>(kLatInputs.size());
  const double a = c.A.cwiseAbs().maxCoeff(), b = c.B.cwiseAbs().maxCoeff();
  const double a_cross = std::max(c.A.topRightCorner(nl, nt).cwiseAbs().maxCoeff(),
                                  c.A.bottomLeftCorner(nt, nl).cwiseAbs().maxCoeff());
  const double b_cross = std::max(c.B.topRightCorner(nl, mt).cwiseAbs().maxCoeff(),
                                  c.B.bottomLeftCorner(nt, ml).cwiseAbs().maxCoeff());
  return std::max(a > 0.0 ? a_cross / a : a_cross, b > 0.0 ? b_cross / b : b_cross);
}

LinearModel coupled(const LinearModel& full) {
  std::vector<std::string> states = kLonStates, inputs = kLonInputs;
  states.insert(states.end(), kLatStates.begin(), kLatStates.end());
  inputs.insert(inputs.end(), kLatInputs.begin(), kLatInputs.end());
  return full.select(states, inputs);
}

}  // namespace aero
