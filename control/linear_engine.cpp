#include "control/linear_engine.h"

#include <cmath>
#include <stdexcept>

#include "control/discretize.h"

namespace control {
namespace {

using Vec12 = Eigen::Matrix<double, 12, 1>;

// G = d f / d gust_B by central differences (the gust enters only through v_rel).
Eigen::Matrix<double, 12, 3> gust_jacobian(const AircraftChain& chain, const aero::OperatingPoint& trim) {
  Eigen::Matrix<double, 12, 3> G;
  const Vec12 x0 = aero::euler_state_of(trim.state);
  for (int j = 0; j < 3; ++j) {
    aero::SixDofParams p = chain.constants().params;
    const double h = 1e-4 * std::max(1.0, trim.state.v_B_m_s.norm());
    p.gust_B_m_s = chain.constants().params.gust_B_m_s;
    p.gust_B_m_s(j) += h;
    const Vec12 fp = aero::euler_state_derivative(x0, trim.controls, chain.model(), aero::RigidBodyConstants(p));
    p.gust_B_m_s(j) -= 2 * h;
    const Vec12 fm = aero::euler_state_derivative(x0, trim.controls, chain.model(), aero::RigidBodyConstants(p));
    G.col(j) = (fp - fm) / (2 * h);
  }
  return G;
}

}  // namespace

FlightLog run_linear(const std::string& name, AircraftChain& chain, const aero::OperatingPoint& trim,
                     const RunOptions& o, const std::optional<aero::RigidBodyState>& initial) {
  if (trim.state.w_B_rad_s.norm() > 1e-9) {
    throw std::invalid_argument("the linear engine needs a straight-flight trim (the trim has body rates " +
                                std::to_string(trim.state.w_B_rad_s.norm()) + " rad/s)");
  }
  FlightLog log{name, "linear", {}, {}, {}, {}};
  log.samples.reserve(static_cast<size_t>(o.steps / std::max(o.log_every, 1) + 2));  // as run_native: no 2x growth
  const aero::LinearModel lin = aero::linearize(chain.model(), chain.constants(), trim);
  Eigen::MatrixXd BG(12, 7);
  BG << lin.B, gust_jacobian(chain, trim);
  const ZohMatrices d = zoh_matrices(lin.A, BG, o.dt_s);
  const Vec12 x_star = aero::euler_state_of(trim.state);
  const Vec12 f_star = aero::euler_state_derivative(x_star, trim.controls, chain.model(), chain.constants());
  const Eigen::Vector4d u_star = trim.controls.as_vector();

  Vec12 dx = Vec12::Zero();
  if (initial) {
    dx = aero::euler_state_of(*initial) - x_star;
    for (int i = 6; i < 9; ++i) dx(i) = std::remainder(dx(i), 2.0 * M_PI);  // wrap to [-pi, pi]
  }
  for (long k = 0; k <= o.steps; ++k) {
    const double t = static_cast<double>(k) * o.dt_s;
    try {
      if (!begin_engine_step(log, chain, o, k, aero::state_from_euler(x_star + f_star * t + dx))) break;
      Eigen::Matrix<double, 7, 1> w;
      w << chain.deflections().as_vector() - u_star, chain.gust_B_m_s();
      dx = d.Ad * dx + d.Bd * w;
    } catch (const std::exception& e) {
      log.status = {false, log.name + ": " + e.what(), t};
      break;
    }
  }
  return log;
}

}  // namespace control
