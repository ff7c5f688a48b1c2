#include "control/simulate.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "control/discretize.h"

namespace control {
namespace {

[[noreturn]] void simulate_fail(const char* who, const std::string& what) {
  throw std::invalid_argument(std::string(who) + ": " + what);
}

/// Mean step of a uniform grid; throws if the grid is not uniform and increasing.
double uniform_step(const Eigen::VectorXd& t_s) {
  const Eigen::Index N = t_s.size();
  const double dt = (t_s(N - 1) - t_s(0)) / static_cast<double>(N - 1);
  if (!(dt > 0.0)) simulate_fail("lsim", "time grid must be strictly increasing");
  for (Eigen::Index k = 0; k + 1 < N; ++k) {
    const double step = t_s(k + 1) - t_s(k);
    if (std::abs(step - dt) > 1e-6 * dt) {
      std::ostringstream s;
      s.precision(17);
      s << "time grid is not uniform: t_s(" << k + 1 << ") - t_s(" << k << ") = " << step
        << " but the mean step is " << dt;
      simulate_fail("lsim", s.str());
    }
  }
  return dt;
}

Eigen::Index checked_input(const StateSpace& sys, Eigen::Index input, const char* who) {
  if (input < 0 || input >= sys.num_inputs())
    simulate_fail(who, "input index " + std::to_string(input) + " is outside [0, " + std::to_string(sys.num_inputs()) +
                  ")");
  return input;
}

SimulationResult free_or_forced(const StateSpace& sys, Eigen::Index input, double amplitude, double t_end_s,
                                double dt_s, bool impulse, const char* who) {
  validate(sys);
  checked_input(sys, input, who);
  if (!std::isfinite(amplitude)) simulate_fail(who, "amplitude is not finite");
  const Eigen::VectorXd t = uniform_time_grid(t_end_s, dt_s);
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(t.size(), sys.num_inputs());
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(sys.num_states());
  if (impulse)
    x0 = amplitude * sys.B.col(input);
  else
    u.col(input).setConstant(amplitude);
  return lsim(sys, u, t, x0, InputHold::zoh);
}

}  // namespace

Eigen::VectorXd uniform_time_grid(double t_end_s, double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) simulate_fail("uniform_time_grid", "dt_s must be finite and > 0");
  if (!std::isfinite(t_end_s) || t_end_s < 0.0) simulate_fail("uniform_time_grid", "t_end_s must be finite and >= 0");
  const double K = std::floor(t_end_s / dt_s + 1e-9);
  if (K + 1.0 > 1e8) {
    std::ostringstream s;
    s << "t_end_s / dt_s = " << t_end_s / dt_s << " gives more than 1e8 samples";
    simulate_fail("uniform_time_grid", s.str());
  }
  const Eigen::Index N = static_cast<Eigen::Index>(K) + 1;
  Eigen::VectorXd t(N);
  for (Eigen::Index k = 0; k < N; ++k) t(k) = static_cast<double>(k) * dt_s;
  return t;
}

SimulationResult lsim(const StateSpace& sys, const Eigen::MatrixXd& u, const Eigen::VectorXd& t_s,
                      const Eigen::VectorXd& x0, InputHold hold) {
  validate(sys);
  const Eigen::Index n = sys.num_states(), m = sys.num_inputs(), N = t_s.size();
  if (N < 1) simulate_fail("lsim", "the time grid is empty");
  if (u.rows() != N || u.cols() != m)
    simulate_fail("lsim", "u is " + std::to_string(u.rows()) + "x" + std::to_string(u.cols()) + " but must be " +
                     std::to_string(N) + "x" + std::to_string(m) + " (samples x inputs)");
  if (x0.size() != 0 && x0.size() != n)
    simulate_fail("lsim", "x0 has " + std::to_string(x0.size()) + " entries but the model has " + std::to_string(n) +
                     " states");
  if (!t_s.allFinite()) simulate_fail("lsim", "t_s has a non-finite entry");
  if (!u.allFinite()) simulate_fail("lsim", "u has a non-finite entry");
  if (!x0.allFinite()) simulate_fail("lsim", "x0 has a non-finite entry");

  SimulationResult r;
  r.t_s = t_s;
  r.u = u;
  r.x.resize(N, n);
  for (Eigen::Index i = 0; i < n; ++i) r.x(0, i) = x0.size() == 0 ? 0.0 : x0(i);
  if (N > 1) {
    const double dt = uniform_step(t_s);
    // Forcing terms of all steps in one product, F (N-1 x n), row k = (Bd u_k)^T
    // or (B0 u_k + B1 u_{k+1})^T; then the recursion x_{k+1} = Ad x_k + F_k.
    Eigen::MatrixXd Ad, F;
    if (hold == InputHold::zoh) {
      ZohMatrices z = zoh_matrices(sys.A, sys.B, dt);
      Ad = std::move(z.Ad);
      F.noalias() = u.topRows(N - 1) * z.Bd.transpose();
    } else {
      FohMatrices f = foh_matrices(sys.A, sys.B, dt);
      Ad = std::move(f.Ad);
      F.noalias() = u.topRows(N - 1) * f.B0.transpose();
      F.noalias() += u.bottomRows(N - 1) * f.B1.transpose();
    }
    // Plain loops: for the small n of flight models this is several times faster
    // than a dynamic-size Eigen matrix-vector product per step, and it writes
    // the N x n result in place (no transpose).
    for (Eigen::Index k = 0; k + 1 < N; ++k)
      for (Eigen::Index i = 0; i < n; ++i) {
        double s = F(k, i);
        for (Eigen::Index j = 0; j < n; ++j) s += Ad(i, j) * r.x(k, j);
        r.x(k + 1, i) = s;
      }
  }
  r.y = r.x * sys.C.transpose() + u * sys.D.transpose();
  r.state_names = sys.state_names;
  r.input_names = sys.input_names;
  r.output_names = sys.output_names;
  return r;
}

SimulationResult step_response(const StateSpace& sys, Eigen::Index input, double amplitude, double t_end_s,
                               double dt_s) {
  return free_or_forced(sys, input, amplitude, t_end_s, dt_s, /*impulse=*/false, "step_response");
}

SimulationResult step_response(const StateSpace& sys, const std::string& input, double amplitude,
                               double t_end_s, double dt_s) {
  return step_response(sys, input_index(sys, input), amplitude, t_end_s, dt_s);
}

SimulationResult impulse_response(const StateSpace& sys, Eigen::Index input, double amplitude, double t_end_s,
                                  double dt_s) {
  return free_or_forced(sys, input, amplitude, t_end_s, dt_s, /*impulse=*/true, "impulse_response");
}

SimulationResult impulse_response(const StateSpace& sys, const std::string& input, double amplitude,
                                  double t_end_s, double dt_s) {
  return impulse_response(sys, input_index(sys, input), amplitude, t_end_s, dt_s);
}

}  // namespace control
