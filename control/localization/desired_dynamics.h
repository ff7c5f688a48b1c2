#pragma once
// The desired dynamics of the localization paper (seed 001, section 3.2): each
// stabilized angle should obey the autonomous second-order equation (14), in
// the linear example form (15)
//
//   x'' = F(x', x, x0) = tau^-2 [ -2 a tau x' - x + x0 ]              (15)
//
// (time constant tau > 0 [s], damping a > 0; natural frequency 1/tau). The
// law works on the error e = x0 - x (wrapped into (-pi, pi] for bank and
// heading by the caller, localization_law.h), so F is also given as F(x', e).
//
// Step response from rest (x(0) = x' (0) = 0, x0 = A const), the closed form
// the tests and parameter_design.h use (w = 1/tau):
//   a < 1: x = A [1 - e^{-a w t} (cos wd t + a w / wd sin wd t)],  wd = w sqrt(1 - a^2)
//   a = 1: x = A [1 - e^{-w t} (1 + w t)]
//   a > 1: x = A [1 - (r2 e^{r1 t} - r1 e^{r2 t}) / (r2 - r1)],  r1,2 = -w (a -+ sqrt(a^2 - 1))
// and F(t) = x''(t), F(0) = A / tau^2 (parameter_design.h takes |F|max over a time grid).
#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

namespace control::localization {

struct DesiredDynamics {
  double tau_s = 5.0;  ///< tau of (15)
  double a = 0.7;      ///< a of (15)

  /// Throws std::invalid_argument unless tau > 0 and a > 0, finite.
  void validate(const char* which = "desired dynamics") const {
    if (!std::isfinite(tau_s) || tau_s <= 0.0) {
      throw std::invalid_argument(std::string(which) + ": tau_s must be finite and > 0, got " + std::to_string(tau_s));
    }
    if (!std::isfinite(a) || a <= 0.0) {
      throw std::invalid_argument(std::string(which) + ": a must be finite and > 0, got " + std::to_string(a));
    }
  }
  /// F(x', x, x0) of (15).
  double F(double x_dot, double x, double x0) const { return F_of_error(x_dot, x0 - x); }
  /// F with the error e = x0 - x given directly.
  double F_of_error(double x_dot, double e) const { return (-2.0 * a * tau_s * x_dot + e) / (tau_s * tau_s); }
};

/// One DesiredDynamics per angle, in the paper's order [theta, phi, psi].
struct DesiredDynamics3 {
  DesiredDynamics theta, phi, psi;
  const DesiredDynamics& operator[](int i) const { return i == 0 ? theta : (i == 1 ? phi : psi); }
  void validate() const {
    theta.validate("desired dynamics theta");
    phi.validate("desired dynamics phi");
    psi.validate("desired dynamics psi");
  }
  /// Componentwise F_of_error, vectors in the order [theta, phi, psi].
  Eigen::Vector3d F_of_error(const Eigen::Vector3d& x_dot, const Eigen::Vector3d& e) const {
    return {theta.F_of_error(x_dot(0), e(0)), phi.F_of_error(x_dot(1), e(1)), psi.F_of_error(x_dot(2), e(2))};
  }
};

/// Closed-form response of (15) from rest to a setpoint step of size A: {x, x', x''} at t >= 0.
inline Eigen::Vector3d desired_step_response(const DesiredDynamics& dd, double A, double t_s) {
  const double w = 1.0 / dd.tau_s, a = dd.a;
  double x, xd;
  if (std::abs(a - 1.0) < 1e-9) {
    const double e = std::exp(-w * t_s);
    x = A * (1.0 - e * (1.0 + w * t_s));
    xd = A * w * w * t_s * e;
  } else if (a < 1.0) {
    const double wd = w * std::sqrt(1.0 - a * a), e = std::exp(-a * w * t_s);
    x = A * (1.0 - e * (std::cos(wd * t_s) + a * w / wd * std::sin(wd * t_s)));
    xd = A * e * (w * w / wd) * std::sin(wd * t_s);
  } else {
    const double sq = std::sqrt(a * a - 1.0), r1 = -w * (a - sq), r2 = -w * (a + sq);
    x = A * (1.0 - (r2 * std::exp(r1 * t_s) - r1 * std::exp(r2 * t_s)) / (r2 - r1));
    xd = A * r1 * r2 * (std::exp(r2 * t_s) - std::exp(r1 * t_s)) / (r2 - r1);
  }
  return {x, xd, dd.F(xd, x, A)};
}

}  // namespace control::localization
