#include "control/localization/differentiating_filter.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace control::localization {

namespace {

void check_positive(double v, const char* name) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(std::string("differentiating filter: ") + name + " must be finite and > 0, got " +
                                std::to_string(v));
  }
}

}  // namespace

FilterDiscretization discretize_filter(double mu_s, double d, double h_s, FilterHold hold) {
  check_positive(mu_s, "mu_s");
  check_positive(d, "d");
  check_positive(h_s, "h_s");
  Eigen::Matrix2d A;
  A << 0.0, 1.0, -1.0 / (mu_s * mu_s), -2.0 * d / mu_s;
  const double s = -d / mu_s;
  const double q2 = (d * d - 1.0) / (mu_s * mu_s);
  const double x = q2 * h_s * h_s;  // (q h)^2, negative when underdamped
  // Phi = e^{sh} (cosh(qh) I + sinh(qh)/q (A - s I)); ec = e^{sh} cosh(qh), eS = e^{sh} sinh(qh)/q.
  double ec, eS;
  if (std::abs(x) < 1e-4) {
    // Series of cosh(qh) and sinh(qh)/q in x = (qh)^2: relative error < x^4/9!.
    const double e = std::exp(s * h_s);
    ec = e * (1.0 + x / 2.0 + x * x / 24.0 + x * x * x / 720.0);
    eS = e * h_s * (1.0 + x / 6.0 + x * x / 120.0 + x * x * x / 5040.0);
  } else if (x > 0.0) {
    // Overdamped: in the two real exponents (s +- q) h <= 0, never e^{sh} cosh(qh)
    // as two factors, which is 0 * inf once qh > ~710 (a stiff filter over a long
    // step: mu 0.05 s, d 50, h 1 s gave NaN).
    const double q = std::sqrt(q2);
    const double slow = std::exp((s + q) * h_s), ratio = std::exp(-2.0 * q * h_s);  // e^{(s-q)h} / e^{(s+q)h}
    ec = 0.5 * slow * (1.0 + ratio);
    eS = -0.5 * slow * std::expm1(-2.0 * q * h_s) / q;
  } else {
    const double wd = std::sqrt(-q2), e = std::exp(s * h_s);
    ec = e * std::cos(wd * h_s);
    eS = e * std::sin(wd * h_s) / wd;
  }
  FilterDiscretization D;
  D.Phi = ec * Eigen::Matrix2d::Identity() + eS * (A - s * Eigen::Matrix2d::Identity());
  const Eigen::Vector2d e1(1.0, 0.0);
  D.G0 = (Eigen::Matrix2d::Identity() - D.Phi) * e1;
  D.G1.setZero();
  if (hold == FilterHold::Linear) {
    Eigen::Matrix2d A_inv;
    A_inv << -2.0 * d * mu_s, -mu_s * mu_s, 1.0, 0.0;
    D.G1 = e1 - A_inv * (D.Phi - Eigen::Matrix2d::Identity()) * e1 / h_s;
  }
  return D;
}

DifferentiatingFilter::DifferentiatingFilter(double mu_s, double d, double h_s, FilterHold hold)
    : mu_(mu_s), d_(d), h_(h_s), hold_(hold), D_(discretize_filter(mu_s, d, h_s, hold)) {}

void DifferentiatingFilter::set_sample_time(double h_s) {
  D_ = discretize_filter(mu_, d_, h_s, hold_);
  h_ = h_s;
}

void DifferentiatingFilter::reset(double x, double x_dot) {
  z_ = Eigen::Vector2d(x, x_dot);
  x_prev_ = x;
  first_ = true;
}

FilterEstimate DifferentiatingFilter::step(double x_measured) {
  if (!std::isfinite(x_measured)) {
    throw std::invalid_argument("differentiating filter: x_measured is not finite");
  }
  if (!first_) {
    z_ = D_.Phi * z_ + D_.G0 * x_prev_ + D_.G1 * (x_measured - x_prev_);
  }
  first_ = false;
  x_prev_ = x_measured;
  FilterEstimate est;
  est.x = z_(0);
  est.x_dot = z_(1);
  est.x_ddot = (x_measured - z_(0) - 2.0 * d_ * mu_ * z_(1)) / (mu_ * mu_);
  return est;
}

}  // namespace control::localization
