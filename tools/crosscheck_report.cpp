#include "tools/crosscheck_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <stdexcept>

#include "tools/plot.h"

namespace tools {
namespace {

const std::vector<std::string> kShown = {"u_m_s", "w_m_s", "q_rad_s", "theta_rad", "p_rad_s", "r_rad_s",
                                         "phi_rad", "psi_rad", "down_m"};

}  // namespace

void print_crosscheck(std::ostream& out, const CrosscheckResult& r) {
  out << "cross-check of '" << r.body << "': largest |error| against the native reference (Dormand-Prince, "
      << "rtol 1e-10, same dt and held inputs)\n";
  out << std::left << std::setw(8) << "engine" << std::right << std::setw(10) << "dt [s]";
  for (const auto& q : kShown) out << std::setw(11) << q;
  out << "\n";
  for (const auto& run : r.runs) {
    out << std::left << std::setw(8) << run.engine << std::right << std::setw(10) << std::setprecision(4)
        << run.dt_s;
    for (const auto& q : kShown) out << std::setw(11) << std::setprecision(3) << run.max_abs_error.at(q);
    if (!run.log.status.ok) out << "  (stopped: " << run.log.status.reason << ")";
    out << "\n";
  }
  for (const auto& [engine, per_q] : r.observed_order) {
    out << std::left << std::setw(8) << engine << std::right << std::setw(10) << "order";
    for (const auto& q : kShown) {
      const auto& v = per_q.at(q);
      double mean = 0;
      int n = 0;
      for (double x : v) {
        if (std::isfinite(x)) {
          mean += x;
          ++n;
        }
      }
      if (n) {
        out << std::setw(11) << std::setprecision(3) << mean / n;
      } else {
        out << std::setw(11) << "-";
      }
    }
    out << "   (mean observed order over the dt pairs; -: no error to measure)\n";
  }
}

void plot_crosscheck(const CrosscheckResult& r, const std::string& title, const std::string& png_path) {
  std::vector<XyCurve> curves;
  for (const std::string engine : {"bullet", "linear"}) {
    for (const std::string q : {"u_m_s", "q_rad_s", "theta_rad", "down_m"}) {
      XyCurve c{engine + " " + q, {}, {}};
      for (const auto& run : r.runs) {
        if (run.engine == engine && std::isfinite(run.max_abs_error.at(q)) && run.max_abs_error.at(q) > 0) {
          c.x.push_back(run.dt_s);
          c.y.push_back(run.max_abs_error.at(q));
        }
      }
      if (!c.x.empty()) curves.push_back(c);
    }
  }
  if (curves.empty()) {
    throw std::runtime_error("cross-check plot " + png_path +
                             ": every plotted error (u, q, theta, down) is exactly 0 or not finite: nothing to draw "
                             "on log axes (the printed table and the JSON hold the values)");
  }
  // A first-order guide (error proportional to dt: Bullet's semi-implicit
  // Euler), a factor 3 below the lowest Bullet point at the largest step.
  double x_min = HUGE_VAL, x_max = 0, y_at_max = HUGE_VAL;
  for (const auto& run : r.runs) {
    if (run.engine != "bullet") continue;
    x_min = std::min(x_min, run.dt_s);
    x_max = std::max(x_max, run.dt_s);
  }
  for (const XyCurve& c : curves) {
    if (c.label.rfind("bullet", 0) != 0) continue;
    for (size_t j = 0; j < c.x.size(); ++j)
      if (c.x[j] == x_max) y_at_max = std::min(y_at_max, c.y[j]);
  }
  if (x_min < x_max && std::isfinite(y_at_max)) {
    const double y1 = y_at_max / 3.0;
    curves.push_back(XyCurve{"slope 1 (first order)", {x_min, x_max}, {y1 * x_min / x_max, y1}, true});
  }
  plot_loglog(curves, title + ": largest error vs the native reference", "dt [s]", "max |error| (SI)", png_path);
}

}  // namespace tools
