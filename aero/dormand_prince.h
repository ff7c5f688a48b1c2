#pragma once
// Dormand-Prince 5(4) explicit Runge-Kutta with error control and dense output.
//
// Method: J. R. Dormand & P. J. Prince, "A family of embedded Runge-Kutta
// formulae", J. Comp. Appl. Math. 6 (1980) 19-26 ("RK5(4)7M"); tableau as in
// Hairer, Norsett & Wanner, "Solving ODEs I", 2nd ed. (HNW), II.5 Table 5.2:
//
//    0    |
//   1/5   | 1/5
//   3/10  | 3/40        9/40
//   4/5   | 44/45      -56/15       32/9
//   8/9   | 19372/6561 -25360/2187  64448/6561 -212/729
//    1    | 9017/3168  -355/33      46732/5247  49/176  -5103/18656
//    1    | 35/384      0           500/1113    125/192 -2187/6784    11/84
//   ------+------------------------------------------------------------------
//   x5    | 35/384      0           500/1113    125/192 -2187/6784    11/84    0
//   x4    | 5179/57600  0           7571/16695  393/640 -92097/339200 187/2100 1/40
//
// The step advances with the order-5 solution x5 (local extrapolation); the
// error estimate is  e = x5 - x4 = h sum_i (b_i - b*_i) k_i  (order 4). Seven
// stages, six new f evaluations per accepted step: the last stage is
// f(t+h, x5), re-used as k1 of the next step (FSAL, "first same as last").
//
// Error control (HNW II.4, (4.10)-(4.13), and their code DOPRI5):
//   sc_i = atol + rtol max(|x_i|, |x5_i|),  err = sqrt(1/n sum (e_i / sc_i)^2)
//   (sc_i = 0, atol = 0 on an exact zero: the component counts 0 if e_i = 0, else without bound)
//   accept if err <= 1;  h_new = h / clamp(err^(1/5 - 0.75 beta) / err_old^beta / safety,
//                                          1/fac_max, 1/fac_min)
// (beta > 0 is the PI / Lund stabilization, HNW IV.2; beta = 0 is the classic
// I controller); no growth right after a rejection. Initial step: HNW II.4
// "starting step size" algorithm unless h_init is given.
//
// Dense output (HNW II.6, (6.12)ff. and DOPRI5's CONTD5; coefficients d_i of
// L. F. Shampine, "Some practical Runge-Kutta formulas", Math. Comp. 46 (1986)
// 135-150): with theta = (t - t_n)/h in [0, 1],
//   x(t) ~ x_n + theta (dx + (1-theta) (h k1 - dx + theta (r4 + (1-theta) r5))),
//   dx = x_{n+1} - x_n,  r4 = 2 dx - h (k1 + k7),  r5 = h sum_i d_i k_i,
// a continuous extension of order 4 (local error O(h^5)) that interpolates x_n,
// x_{n+1} and both end slopes. Sampling at output times therefore never
// shortens steps.
//
// Preconditions: f as in ode.h, smooth (C^5) between the times where the
// caller restarts; atol, rtol >= 0, not both 0. Non-stiff problems only (an
// explicit method: a stiff problem shows as a huge number of tiny steps).
// Failures (h below h_min or round-off, max_steps, non-finite state or
// derivative) are reported as a status and a message naming the time, never
// thrown from step()/integrate(); IntegrationResult::value_or_throw() throws.
// Fixed-size states: no heap allocation per step (only a failure message
// allocates). Invalid options or misuse (step before initialize, dense output
// outside the last step) throw std::invalid_argument / std::logic_error /
// std::out_of_range.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "aero/ode.h"

namespace aero {

struct DormandPrinceOptions {
  double rtol = 1e-6;   ///< relative tolerance (per component, RMS norm)
  double atol = 1e-9;   ///< absolute tolerance, in the state's units
  double h_init = 0.0;  ///< first |h|, units of t; 0 = automatic (HNW II.4)
  double h_min = 0.0;   ///< smallest |h| allowed; a round-off floor 16 eps max(|t|, 1e-300) applies anyway
  double h_max = std::numeric_limits<double>::infinity();  ///< largest |h|
  long max_steps = 100000;  ///< attempted steps (accepted + rejected) allowed since initialize()
  double safety = 0.9;      ///< safety factor of the controller, in (0, 1]
  double fac_min = 0.2;     ///< h_new >= fac_min h, in (0, 1)
  double fac_max = 10.0;    ///< h_new <= fac_max h, > 1
  double beta = 0.04;       ///< PI stabilization exponent, [0, 0.2); DOPRI5's default
};

namespace detail {
struct Dp5 {  // HNW Table 5.2; e_i = b_i - b*_i; d_i: Shampine (1986)
  static constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static constexpr double a21 = 1.0 / 5;
  static constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  static constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  static constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                          a54 = -212.0 / 729;
  static constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                          a65 = -5103.0 / 18656;
  static constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784,
                          b6 = 11.0 / 84;
  static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                          e6 = 22.0 / 525, e7 = -1.0 / 40;
  static constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                          d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                          d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
};

/// Stages 2..6 and the order-5 solution, given k[0] = f(t, x). t_new = t + h
/// (passed so that a step landing on an end time evaluates exactly there).
template <OdeState State, class F>
void dp5_stages(F& f, double t, double t_new, double h, const State& x, std::array<State, 7>& k, State& xs,
                State& x_new) {
  using C = Dp5;
  xs = x + (h * C::a21) * k[0];
  k[1] = f(t + C::c2 * h, xs);
  xs = x + h * (C::a31 * k[0] + C::a32 * k[1]);
  k[2] = f(t + C::c3 * h, xs);
  xs = x + h * (C::a41 * k[0] + C::a42 * k[1] + C::a43 * k[2]);
  k[3] = f(t + C::c4 * h, xs);
  xs = x + h * (C::a51 * k[0] + C::a52 * k[1] + C::a53 * k[2] + C::a54 * k[3]);
  k[4] = f(t + C::c5 * h, xs);
  xs = x + h * (C::a61 * k[0] + C::a62 * k[1] + C::a63 * k[2] + C::a64 * k[3] + C::a65 * k[4]);
  k[5] = f(t_new, xs);
  x_new = x + h * (C::b1 * k[0] + C::b3 * k[2] + C::b4 * k[3] + C::b5 * k[4] + C::b6 * k[5]);
}
}  // namespace detail

/// One fixed Dormand-Prince step (order 5, no error control, 6 f evaluations):
/// the approximation of x(t + h). For convergence studies and fixed-step use.
template <OdeState State, OdeRhs<State> F>
State dormand_prince_step(F&& f, double t, const State& x, double h) {
  std::array<State, 7> k;
  State xs, x_new;
  k[0] = f(t, x);
  detail::dp5_stages(f, t, t + h, h, x, k, xs, x_new);
  return x_new;
}

/// Adaptive Dormand-Prince 5(4). Typical use:
///   DormandPrince<Vec13> dp({.rtol = 1e-8, .atol = 1e-10});
///   auto r = dp.integrate(f, 0.0, x0, 10.0);            // r.ok(), r.x, r.message
/// or step by step, sampling with dense output:
///   dp.initialize(f, t0, x0);
///   while (dp.t() < t_end && dp.step(f, t_end) == IntegrationStatus::ok)
///     for (; t_s <= dp.t(); t_s += dt_s) log(t_s, dp.dense(t_s));
/// Integrates backward when t_end < t().
template <OdeState State>
class DormandPrince {
 public:
  using Options = DormandPrinceOptions;

  /// Throws std::invalid_argument for inconsistent options.
  explicit DormandPrince(const Options& options = {}) : opt_(options) {
    const Options& o = opt_;
    if (!(o.rtol >= 0 && o.atol >= 0 && o.rtol + o.atol > 0) || !(o.h_init >= 0) || !(o.h_min >= 0) ||
        !(o.h_max > o.h_min) || o.max_steps < 1 || !(o.safety > 0 && o.safety <= 1) ||
        !(o.fac_min > 0 && o.fac_min < 1) || !(o.fac_max > 1) || !(o.beta >= 0 && o.beta < 0.2))
      throw std::invalid_argument(
          "DormandPrince: invalid options (need rtol, atol >= 0 not both 0; h_init, h_min >= 0; "
          "h_max > h_min; max_steps >= 1; 0 < safety <= 1; 0 < fac_min < 1 < fac_max; 0 <= beta < 0.2)");
  }

  /// Start at (t0, x0): evaluates f(t0, x0), resets statistics, step-size
  /// history and failure status. Returns non_finite if x0 or f(t0, x0) is not finite.
  template <OdeRhs<State> F>
  IntegrationStatus initialize(F&& f, double t0, const State& x0) {
    t_ = t_prev_ = t0;
    x_ = x0;
    stats_ = {};
    h_ = 0.0;
    err_old_beta_ = std::pow(1e-4, opt_.beta);
    initialized_ = true;
    return restart(f);
  }

  /// Re-evaluate f at the current (t, x), keeping the step-size proposal and the
  /// statistics. Call after the inputs of f change discontinuously (a new control
  /// value), since FSAL would otherwise re-use f evaluated with the old input.
  template <OdeRhs<State> F>
  IntegrationStatus restart(F&& f) {
    if (!initialized_) throw std::logic_error("DormandPrince::restart before initialize()");
    status_ = IntegrationStatus::ok;
    message_.clear();
    dense_valid_ = fsal_pending_ = false;
    k_[0] = f(t_, x_);
    ++stats_.n_f_evals;
    if (!x_.allFinite() || !k_[0].allFinite())
      fail(IntegrationStatus::non_finite, 0.0, "the state or f(t, x) at it is not finite");
    return status_;
  }
  /// Replace the state at the current time (a projection such as quaternion
  /// renormalization, or a state jump) and re-evaluate f there.
  template <OdeRhs<State> F>
  IntegrationStatus restart(F&& f, const State& x) {
    if (!initialized_) throw std::logic_error("DormandPrince::restart before initialize()");
    x_ = x;
    return restart(f);
  }

  /// One accepted step from t() toward t_end, never past it: the step that
  /// reaches t_end ends exactly on it. Returns ok (also when t() == t_end, doing
  /// nothing) or the failure, which is sticky until initialize()/restart().
  /// After ok, dense() is valid on [t_prev(), t()].
  template <OdeRhs<State> F>
  IntegrationStatus step(F&& f, double t_end) {
    if (!initialized_) throw std::logic_error("DormandPrince::step before initialize()");
    if (!std::isfinite(t_end)) throw std::invalid_argument("DormandPrince::step: t_end is not finite");
    if (status_ != IntegrationStatus::ok || t_end == t_) return status_;
    if (fsal_pending_) k_[0] = k_[6];  // FSAL: f(t, x) of the last accepted step
    fsal_pending_ = dense_valid_ = false;
    const double dir = t_end > t_ ? 1.0 : -1.0;
    if (h_ == 0.0) h_ = initial_step(f, dir);
    double h = std::min(h_, opt_.h_max);  // |h| the controller asks for
    bool rejected = false, non_finite = false;
    for (;;) {
      if (stats_.n_accepted + stats_.n_rejected >= opt_.max_steps)
        return fail(IntegrationStatus::max_steps_exceeded, h, "more than max_steps attempted steps");
      const double floor = std::max(opt_.h_min, 16 * kEps * std::max(std::abs(t_), 1e-300));
      if (!(h >= floor))
        return non_finite ? fail(IntegrationStatus::non_finite, h,
                                 "non-finite stages at every step size down to the floor")
                          : fail(IntegrationStatus::step_size_too_small, h,
                                 "error test failing below the step-size floor (singularity, discontinuity "
                                 "or stiffness?)");
      const double remaining = std::abs(t_end - t_);
      // Stretch (by <= 1%, within h_max) or clip the step to end exactly on t_end, as DOPRI5 does.
      const bool lands = std::min(1.01 * h, opt_.h_max) >= remaining;
      const double h_step = lands ? remaining : h;
      const double hs = lands ? t_end - t_ : dir * h;
      const double t_new = lands ? t_end : t_ + hs;
      detail::dp5_stages(f, t_, t_new, hs, x_, k_, xs_, x_new_);
      k_[6] = f(t_new, x_new_);
      stats_.n_f_evals += 6;
      const double err = error_norm(hs);
      if (!std::isfinite(err) || !x_new_.allFinite() || !k_[6].allFinite()) {
        non_finite = rejected = true;
        ++stats_.n_rejected;
        h = h_step * opt_.fac_min;
        continue;
      }
      non_finite = false;
      const double fac11 = std::pow(std::max(err, 1e-300), 0.2 - 0.75 * opt_.beta);
      if (err <= 1.0) {
        const double fac =
            std::clamp(fac11 / err_old_beta_ / opt_.safety, 1.0 / opt_.fac_max, 1.0 / opt_.fac_min);
        double h_new = h_step / fac;
        if (rejected)
          h_new = std::min(h_new, h_step);  // no growth right after a rejection (HNW II.4)
        else if (lands)
          h_new = std::max(h_new, h);  // a step clipped to end on t_end says little about the natural h
        err_old_beta_ = std::pow(std::max(err, 1e-4), opt_.beta);
        t_prev_ = t_;
        x_prev_ = x_;
        t_ = t_new;
        x_ = x_new_;
        h_last_ = hs;
        h_ = std::min(h_new, opt_.h_max);
        ++stats_.n_accepted;
        fsal_pending_ = dense_valid_ = true;
        return status_;
      }
      rejected = true;
      ++stats_.n_rejected;
      h = h_step / std::min(1.0 / opt_.fac_min, fac11 / opt_.safety);
    }
  }

  /// initialize(f, t0, x0), then step() until t_end or failure.
  template <OdeRhs<State> F>
  IntegrationResult<State> integrate(F&& f, double t0, const State& x0, double t_end) {
    if (initialize(f, t0, x0) == IntegrationStatus::ok)
      while (t_ != t_end && step(f, t_end) == IntegrationStatus::ok) continue;
    return result();
  }

  /// As integrate(f, t0, x0, t_end), and calls sink(t_out[i], x(t_out[i])) for
  /// each output time, in order, from dense output (exact step values where an
  /// output time is a step end). t_out must be monotone in the direction of
  /// integration and inside [t0, t_end] (else std::invalid_argument); times
  /// after a failure are not emitted.
  template <OdeRhs<State> F, class Sink>
    requires std::invocable<Sink&, double, const State&>
  IntegrationResult<State> integrate(F&& f, double t0, const State& x0, double t_end,
                                     std::span<const double> t_out, Sink&& sink) {
    const double dir = t_end >= t0 ? 1.0 : -1.0;
    for (std::size_t i = 0; i < t_out.size(); ++i)
      if ((t_out[i] - t0) * dir < 0 || (t_out[i] - t_end) * dir > 0 ||
          (i > 0 && (t_out[i] - t_out[i - 1]) * dir < 0))
        throw std::invalid_argument(
            "DormandPrince::integrate: output times must be monotone and inside [t0, t_end]");
    std::size_t i = 0;
    if (initialize(f, t0, x0) == IntegrationStatus::ok) {
      for (; i < t_out.size() && t_out[i] == t0; ++i) sink(t0, x_);
      while (t_ != t_end && step(f, t_end) == IntegrationStatus::ok)
        for (; i < t_out.size() && (t_out[i] - t_) * dir <= 0; ++i) {
          if (t_out[i] == t_)
            sink(t_out[i], x_);
          else
            sink(t_out[i], dense(t_out[i]));
        }
    }
    return result();
  }

  /// x(t) for t in [t_prev(), t()] (the last accepted step) by the order-4
  /// continuous extension. Throws std::logic_error if no step was accepted since
  /// the last (re)start, std::out_of_range outside the step.
  State dense(double t) const {
    State out;
    dense(t, out);
    return out;
  }
  void dense(double t, State& out) const {
    if (!dense_valid_)
      throw std::logic_error("DormandPrince::dense: no accepted step since the last (re)start");
    const double theta = (t - t_prev_) / h_last_;
    if (!(theta >= -1e-12 && theta <= 1.0 + 1e-12)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "DormandPrince::dense: t = %.17g outside the last step [%.17g, %.17g]",
                    t, t_prev_, t_);
      throw std::out_of_range(buf);
    }
    using C = detail::Dp5;
    const double th1 = 1.0 - theta, h = h_last_;
    const State dx = x_ - x_prev_;
    const State b = h * k_[0] - dx;
    const State r4 = dx - h * k_[6] - b;
    out =
        x_prev_ +
        theta * (dx + th1 * (b + theta * (r4 + (th1 * h) * (C::d1 * k_[0] + C::d3 * k_[2] + C::d4 * k_[3] +
                                                            C::d5 * k_[4] + C::d6 * k_[5] + C::d7 * k_[6]))));
  }

  double t() const { return t_; }                                      ///< time of the current state
  const State& x() const { return x_; }                                ///< current (last accepted) state
  const State& dxdt() const { return fsal_pending_ ? k_[6] : k_[0]; }  ///< f(t(), x())
  double t_prev() const { return t_prev_; }                            ///< start of the last accepted step
  double h_last() const { return h_last_; }  ///< signed size of the last accepted step
  double h_next() const { return h_; }       ///< |h| the controller proposes next (0 before the first step)
  IntegrationStatus status() const { return status_; }
  const std::string& message() const { return message_; }  ///< empty unless failed
  const IntegrationStats& stats() const { return stats_; }
  const Options& options() const { return opt_; }

 private:
  static constexpr double kEps = std::numeric_limits<double>::epsilon();

  // sqrt(1/n sum (v_i / sc_i)^2); sc_i = 0: see the header comment (0 / 0 made it NaN).
  template <class V, class S>
  static double scaled_rms(const V& v, const S& sc) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const double r = sc[i] > 0.0 ? v[i] / sc[i] : (v[i] == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
      sum += r * r;
    }
    return std::sqrt(sum / static_cast<double>(v.size()));
  }

  double error_norm(double hs) const {
    using C = detail::Dp5;
    const State sc = (opt_.atol + opt_.rtol * x_.cwiseAbs().cwiseMax(x_new_.cwiseAbs()).array()).matrix();
    const State e =
        hs * (C::e1 * k_[0] + C::e3 * k_[2] + C::e4 * k_[3] + C::e5 * k_[4] + C::e6 * k_[5] + C::e7 * k_[6]);
    return scaled_rms(e, sc);
  }

  // HNW II.4 "starting step size": h0 = 0.01 ||x0|| / ||f0||, one Euler step,
  // h1 = (0.01 / max(||f0||, ||f1 - f0|| / h0))^(1/5), h = min(100 h0, h1).
  template <class F>
  double initial_step(F& f, double dir) {
    if (opt_.h_init > 0) return std::min(opt_.h_init, opt_.h_max);
    const State sc = (opt_.atol + opt_.rtol * x_.cwiseAbs().array()).matrix();
    const double d0 = scaled_rms(x_, sc);
    const double d1 = scaled_rms(k_[0], sc);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, opt_.h_max);
    xs_ = x_ + (dir * h0) * k_[0];
    const State f1 = f(t_ + dir * h0, xs_);
    ++stats_.n_f_evals;
    if (!f1.allFinite()) return h0;
    const double d2 = scaled_rms(State(f1 - k_[0]), sc) / h0;
    const double d12 = std::max(d1, d2);
    const double h1 = d12 <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / d12, 0.2);
    return std::min({100 * h0, h1, opt_.h_max});
  }

  IntegrationStatus fail(IntegrationStatus s, double h, const char* reason) {
    status_ = s;
    char buf[320];
    std::snprintf(
        buf, sizeof buf,
        "Dormand-Prince: %s at t = %.17g: %s (|h| = %.3g, h_min = %.3g, %ld of max_steps = %ld steps)",
        to_string(s), t_, reason, h, opt_.h_min, stats_.n_accepted + stats_.n_rejected, opt_.max_steps);
    message_ = buf;
    return s;
  }

  IntegrationResult<State> result() const { return {status_, t_, x_, stats_, message_}; }

  Options opt_;
  double t_ = 0.0, t_prev_ = 0.0, h_last_ = 0.0, h_ = 0.0;
  double err_old_beta_ = 1.0;  // err_old^beta of the PI controller (err_old >= 1e-4, DOPRI5)
  State x_, x_prev_, xs_, x_new_;
  std::array<State, 7> k_;  // stages of the last attempted step; k_[0] = f(t_, x_) until FSAL copy
  IntegrationStats stats_;
  IntegrationStatus status_ = IntegrationStatus::ok;
  std::string message_;
  bool initialized_ = false, dense_valid_ = false, fsal_pending_ = false;
};

}  // namespace aero
