#include "control/state_feedback.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "control/discretize.h"

namespace control {

StateFeedbackController::StateFeedbackController(StateFeedbackLaw law, double period_s, std::string label)
    : law_(std::move(law)), period_s_(period_s), label_(std::move(label)) {
  const auto n = static_cast<Eigen::Index>(law_.states.size());
  const auto m = static_cast<Eigen::Index>(law_.inputs.size());
  if (n == 0 || m == 0) throw std::invalid_argument("StateFeedbackController: needs at least one state and one input");
  if (law_.K.rows() != m || law_.K.cols() != n || law_.x_ref.size() != n) {
    throw std::invalid_argument("StateFeedbackController: K must be " + std::to_string(m) + " x " + std::to_string(n) +
                                " and x_ref of size " + std::to_string(n));
  }
  if (!law_.K.allFinite() || !law_.x_ref.allFinite()) {
    throw std::invalid_argument("StateFeedbackController: K and x_ref must be finite");
  }
  for (std::size_t i = 0; i < law_.states.size(); ++i) {
    if (std::count(law_.states.begin(), law_.states.end(), law_.states[i]) > 1) {
      throw std::invalid_argument(std::string("StateFeedbackController: state ") + to_string(law_.states[i]) +
                                  " listed twice");
    }
  }
  for (std::size_t j = 0; j < law_.inputs.size(); ++j) {
    if (std::count(law_.inputs.begin(), law_.inputs.end(), law_.inputs[j]) > 1) {
      throw std::invalid_argument(std::string("StateFeedbackController: input ") + aero::to_string(law_.inputs[j]) +
                                  " listed twice");
    }
  }
  if (!(period_s_ > 0.0) || !std::isfinite(period_s_)) {
    throw std::invalid_argument("StateFeedbackController: sample period must be > 0 s and finite");
  }
}

aero::Controls StateFeedbackController::update(double, const SignalFrame& z, const aero::Controls& xi) {
  const auto n = static_cast<Eigen::Index>(law_.states.size());
  Eigen::VectorXd dx(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Signal s = law_.states[static_cast<std::size_t>(i)];
    dx(i) = signal_difference(s, z.value(s), law_.x_ref(i));
  }
  const Eigen::VectorXd du = -law_.K * dx;
  Eigen::Vector4d u = xi.as_vector();
  for (std::size_t j = 0; j < law_.inputs.size(); ++j) u(static_cast<int>(law_.inputs[j])) += du(static_cast<Eigen::Index>(j));
  return aero::Controls::from_vector(u);
}

std::string StateFeedbackController::describe() const {
  std::ostringstream o;
  o << label_ << ", period " << period_s_ << " s: [";
  for (std::size_t j = 0; j < law_.inputs.size(); ++j) o << (j ? " " : "") << aero::to_string(law_.inputs[j]);
  o << "] = xi - K [";
  for (std::size_t i = 0; i < law_.states.size(); ++i) o << (i ? " " : "") << to_string(law_.states[i]);
  o << "] - ref), K = [";
  for (Eigen::Index r = 0; r < law_.K.rows(); ++r) {
    o << (r ? "; " : "");
    for (Eigen::Index c = 0; c < law_.K.cols(); ++c) o << (c ? " " : "") << law_.K(r, c);
  }
  o << "]";
  return o.str();
}

LqrDesign design_lqr(const aero::ControllerSpec& spec, const aero::LinearModel& full, const aero::OperatingPoint& trim,
                     double period_s) {
  const std::string where = spec.where.empty() ? std::string("lqr") : spec.where;
  LqrDesign d;
  d.discrete = spec.discrete;
  try {
    d.model = full.select(spec.states, spec.inputs);
  } catch (const std::exception& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
  const auto n = static_cast<Eigen::Index>(spec.states.size());
  const auto m = static_cast<Eigen::Index>(spec.inputs.size());
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n), R = Eigen::MatrixXd::Zero(m, m);
  for (const auto& [name, w] : spec.Q_diag) Q(d.model.state_index(name), d.model.state_index(name)) = w;
  for (const auto& [name, w] : spec.R_diag) R(d.model.input_index(name), d.model.input_index(name)) = w;
  try {
    if (spec.discrete) {
      const ZohMatrices zoh = zoh_matrices(d.model.A, d.model.B, period_s);
      d.lqr = dlqr(zoh.Ad, zoh.Bd, Q, R);
    } else {
      d.lqr = lqr(d.model.A, d.model.B, Q, R);
    }
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": LQR design failed: " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(where + ": LQR design failed: " + e.what());
  }
  const Eigen::Matrix<double, 12, 1> x_trim = aero::euler_state_of(trim.state);
  d.law.K = d.lqr.K;
  d.law.x_ref.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string& name = spec.states[static_cast<std::size_t>(i)];
    d.law.states.push_back(parse_signal(name));
    double offset = 0.0;
    for (const auto& [sp, v] : spec.setpoint) {
      if (sp == name) offset = v;
    }
    d.law.x_ref(i) = x_trim(static_cast<int>(d.law.states.back())) + offset;
  }
  for (const std::string& in : spec.inputs) d.law.inputs.push_back(*aero::parse_input_channel(in));
  return d;
}

}  // namespace control
