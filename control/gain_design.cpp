#include "control/gain_design.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "control/feedback.h"
#include "control/root_locus_detail.h"

namespace control {

using detail::match;
using detail::state_space_locus;
using detail::uniform;

namespace {

struct Evaluator {
  const StateSpace& sys;
  const std::string& measured;
  const std::string& input;
  double V_ref;
  const GainDesignOptions& opt;
  int evaluations = 0;

  std::vector<aero::Mode> modes(double k) {
    ++evaluations;
    const StateSpace cl = close_loop(sys, SingleLoop{measured, input, k});
    return aero::modal_analysis(cl.A, cl.state_names, V_ref, opt.modal);
  }
};

double min_damping(const std::vector<aero::Mode>& modes, const aero::ModalOptions& opt, std::string* which) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& m : modes) {
    if (std::abs(m.eigenvalue) <= opt.zero_eigenvalue_tol_rad_s) continue;
    if (m.zeta < best) {
      best = m.zeta;
      if (which) *which = m.name;
    }
  }
  return best;
}

void check_design_args(double k_min, double k_max, double V_ref, const GainDesignOptions& opt, const char* who) {
  if (!std::isfinite(k_min) || !std::isfinite(k_max) || !(k_min < k_max))
    throw std::invalid_argument(std::string(who) + ": need finite k_min < k_max");
  if (!(V_ref > 0.0) || !std::isfinite(V_ref))
    throw std::invalid_argument(std::string(who) + ": V_ref_m_s must be positive");
  if (opt.scan_samples < 3) throw std::invalid_argument(std::string(who) + ": scan_samples must be >= 3");
  if (!(opt.gain_tol_rel > 0.0)) throw std::invalid_argument(std::string(who) + ": gain_tol_rel must be positive");
}

}  // namespace

GainDesign design_gain_for_damping(const StateSpace& sys, const std::string& measured, const std::string& input,
                                   const std::string& mode, double zeta_target, double k_min, double k_max,
                                   double V_ref_m_s, const GainDesignOptions& options) {
  constexpr const char* who = "design_gain_for_damping";
  check_design_args(k_min, k_max, V_ref_m_s, options, who);
  if (!std::isfinite(zeta_target) || zeta_target < -1.0 || zeta_target > 1.0)
    throw std::invalid_argument("design_gain_for_damping: zeta_target must be in [-1, 1]");
  if (!(options.zeta_tol > 0.0)) throw std::invalid_argument("design_gain_for_damping: zeta_tol must be positive");
  Evaluator ev{sys, measured, input, V_ref_m_s, options};
  const std::vector<double> ks = uniform(k_min, k_max, options.scan_samples, who);
  GainDesign d;
  d.mode = mode;

  // 1. Anchor: the scan gain nearest the open loop (smallest |K|) where the label exists.
  std::vector<std::size_t> order(ks.size());
  for (std::size_t i = 0; i < ks.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return std::abs(ks[i]) < std::abs(ks[j]); });
  double k_anchor = 0.0;
  std::complex<double> p_anchor;
  bool anchored = false;
  for (const std::size_t i : order) {
    const auto ms = ev.modes(ks[i]);
    if (const aero::Mode* m = aero::find_mode(ms, mode)) {
      k_anchor = ks[i];
      p_anchor = m->eigenvalue;
      anchored = true;
      break;
    }
  }
  if (!anchored) {
    std::ostringstream s;
    s << "no gain in [" << k_min << ", " << k_max << "] gives " << mode << " zeta = " << zeta_target
      << "; the closed loop has no mode labelled " << mode << " at any of the " << ks.size() << " scan gains";
    d.report = s.str();
    d.evaluations = ev.evaluations;
    return d;
  }

  // 2. The branch through the anchor pole, on the refined locus.
  const RootLocus rl = state_space_locus(sys, measured, input, ks, options.tracking, &ev.evaluations);
  const auto at_anchor = std::find(rl.gains.begin(), rl.gains.end(), k_anchor);
  if (at_anchor == rl.gains.end()) throw std::logic_error("design_gain_for_damping: anchor gain lost in the locus");
  const std::size_t ia = static_cast<std::size_t>(at_anchor - rl.gains.begin());
  Eigen::Index branch = 0;
  (rl.poles[ia].array() - p_anchor).abs().minCoeff(&branch);
  const double zero_tol = options.modal.zero_eigenvalue_tol_rad_s;
  const auto damping = [zero_tol](std::complex<double> p) {
    const double r = std::abs(p);
    return r <= zero_tol ? 0.0 : -p.real() / r;
  };
  std::vector<double> fs(rl.gains.size());
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  for (std::size_t i = 0; i < rl.gains.size(); ++i) {
    const double z = damping(rl.poles[i](branch));
    fs[i] = z - zeta_target;
    z_lo = std::min(z_lo, z);
    z_hi = std::max(z_hi, z);
  }

  // 3. Brackets on the tracked branch: sign changes (or exact hits) between neighbouring locus gains.
  std::vector<std::size_t> brackets;  // index i: [gains[i], gains[i + 1]]
  for (std::size_t i = 0; i + 1 < rl.gains.size(); ++i)
    if (fs[i] == 0.0 || fs[i] * fs[i + 1] < 0.0) brackets.push_back(i);
  if (fs.back() == 0.0) brackets.push_back(rl.gains.size() - 2);
  const auto effort = [&](std::size_t i) { return std::min(std::abs(rl.gains[i]), std::abs(rl.gains[i + 1])); };
  std::stable_sort(brackets.begin(), brackets.end(), [&](std::size_t i, std::size_t j) { return effort(i) < effort(j); });

  // 4. Bisection on the branch, each midpoint matched to the branch at the lower end; verify.
  const double tol = options.gain_tol_rel * (k_max - k_min);
  const auto poles_at = [&](double k) {
    ++ev.evaluations;
    return poles(close_loop(sys, SingleLoop{measured, input, k}));
  };
  std::ostringstream rejected;
  int n_rejected = 0;
  for (const std::size_t ib : brackets) {
    double a = rl.gains[ib], b = rl.gains[ib + 1], fa = fs[ib];
    Eigen::VectorXcd Pa = rl.poles[ib];
    for (int it = 0; it < options.max_iterations && b - a > tol && fa != 0.0; ++it) {
      const double m = 0.5 * (a + b);
      Eigen::VectorXcd Pm = match(Pa, poles_at(m));
      const double fm = damping(Pm(branch)) - zeta_target;
      if (fm == 0.0) {  // an exact hit (e.g. target 0 and a root inside the zero tolerance)
        a = b = m;
        fa = 0.0;
        Pa = std::move(Pm);
      } else if ((fa < 0.0) != (fm < 0.0)) {
        b = m;
      } else {
        a = m;
        fa = fm;
        Pa = std::move(Pm);
      }
    }
    const double k = fa == 0.0 ? a : 0.5 * (a + b);
    const std::complex<double> p = k == a ? Pa(branch) : match(Pa, poles_at(k))(branch);
    const double z = damping(p);
    if (std::abs(z - zeta_target) > options.zeta_tol) {
      rejected << (n_rejected++ ? ", " : "") << "K = " << k << " (zeta " << damping(rl.poles[ib](branch)) << " -> "
               << damping(rl.poles[ib + 1](branch)) << " jumps)";
      continue;
    }
    d.found = true;
    d.gain = k;
    d.zeta = z;
    d.pole = p.imag() < 0.0 ? std::conj(p) : p;
    d.bracket_low = a;
    d.bracket_high = b;
    break;
  }

  std::ostringstream s;
  if (d.found) {
    d.modes = ev.modes(d.gain);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& m : d.modes) {
      const double dist = std::abs(m.eigenvalue - d.pole);
      if (dist < best) best = dist, d.label_at_gain = m.name;
    }
    s << "K = " << d.gain << " gives the " << mode << " branch (labelled at K = " << k_anchor
      << ", followed by continuity) zeta = " << d.zeta << " (target " << zeta_target << "), pole " << d.pole
      << ", which modal_analysis labels " << d.label_at_gain << " there; chosen from " << brackets.size()
      << " crossing(s) in [" << k_min << ", " << k_max << "] as the verified one with the smallest |K|";
    if (n_rejected) s << "; rejected as jumps: " << rejected.str();
  } else {
    s << "no gain in [" << k_min << ", " << k_max << "] gives " << mode << " zeta = " << zeta_target
      << " (not reachable); along the " << mode << " branch (labelled at K = " << k_anchor
      << ", followed by continuity) zeta spans [" << z_lo << ", " << z_hi << "]";
    if (n_rejected) s << "; sign changes that are jumps, not crossings: " << rejected.str();
  }
  d.evaluations = ev.evaluations;
  d.report = s.str();
  return d;
}

GainDesign design_gain_max_min_damping(const StateSpace& sys, const std::string& measured, const std::string& input,
                                       double k_min, double k_max, double V_ref_m_s,
                                       const GainDesignOptions& options) {
  check_design_args(k_min, k_max, V_ref_m_s, options, "design_gain_max_min_damping");
  Evaluator ev{sys, measured, input, V_ref_m_s, options};
  const auto g = [&](double k) { return min_damping(ev.modes(k), options.modal, nullptr); };
  const std::vector<double> ks = uniform(k_min, k_max, options.scan_samples, "design_gain_max_min_damping");
  std::size_t best = 0;
  double gbest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ks.size(); ++i) {
    const double v = g(ks[i]);
    if (v > gbest) gbest = v, best = i;
  }
  double a = ks[best == 0 ? 0 : best - 1], b = ks[std::min(best + 1, ks.size() - 1)];
  const double invphi = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - invphi * (b - a), e = a + invphi * (b - a);
  double gc = g(c), ge = g(e);
  const double tol = options.gain_tol_rel * (k_max - k_min);
  for (int it = 0; it < options.max_iterations && b - a > tol; ++it) {
    if (gc >= ge) {
      b = e, e = c, ge = gc;
      c = b - invphi * (b - a);
      gc = g(c);
    } else {
      a = c, c = e, gc = ge;
      e = a + invphi * (b - a);
      ge = g(e);
    }
  }
  GainDesign d;
  d.found = true;
  // The golden-section point, unless a scan sample was better (then the optimum is at the range end).
  d.gain = 0.5 * (a + b);
  d.bracket_low = a;
  d.bracket_high = b;
  d.modes = ev.modes(d.gain);
  d.zeta = min_damping(d.modes, options.modal, &d.mode);
  if (gbest > d.zeta) {
    d.gain = ks[best];
    d.modes = ev.modes(d.gain);
    d.zeta = min_damping(d.modes, options.modal, &d.mode);
  }
  std::ostringstream s;
  s << "K = " << d.gain << " maximizes the minimum damping ratio over [" << k_min << ", " << k_max
    << "]: zeta_min = " << d.zeta << ", limited by the " << d.mode << " mode";
  d.evaluations = ev.evaluations;
  d.report = s.str();
  return d;
}

}  // namespace control
