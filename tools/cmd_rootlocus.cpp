// `aerobullet rootlocus AIRCRAFT.yaml --loop MEASURED:INPUT --gains START:STOP:STEP`:
// the closed-loop poles of u_input = xi - K z_measured (control/feedback.h) on
// the aircraft linearized at a trim, over a gain grid (control/root_locus.h),
// and optionally the gain giving a mode a target damping ratio.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "aero/linearize.h"
#include "control/feedback.h"
#include "control/gain_design.h"
#include "control/state_space.h"
#include "tools/text_split.h"
#include "tools/commands.h"
#include "tools/flight_condition.h"
#include "tools/plot.h"

namespace tools {
namespace {

constexpr double kMaxGains = 1e6;

std::string fmt(double x, int digits = 10) {
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}


/// A whole-string number, or throws naming the option and the part.
double parse_number(const std::string& text, const std::string& option, const std::string& part) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0') {
    throw std::invalid_argument(option + ": " + part + " '" + text + "' is not a number");
  }
  if (!std::isfinite(x) || errno == ERANGE) {
    throw std::invalid_argument(option + ": " + part + " must be finite (got '" + text + "')");
  }
  return x;
}

/// START:STOP:STEP -> START, START + STEP, ..., the last <= STOP (STOP itself
/// when it lies on the grid within 1e-9 STEP). STEP > 0, STOP >= START, at
/// most 1e6 gains, strictly ascending in double precision.
std::vector<double> parse_gains(const std::string& text) {
  const std::string opt = "--gains";
  const std::vector<std::string> p = split(text, ':');
  if (p.size() != 3) {
    throw std::invalid_argument(opt + ": expected START:STOP:STEP (e.g. 0:0.5:0.005, or --gains=-0.5:0:0.005), got '" +
                                text + "'");
  }
  const double start = parse_number(p[0], opt, "START"), stop = parse_number(p[1], opt, "STOP"),
               step = parse_number(p[2], opt, "STEP");
  if (!(step > 0.0)) throw std::invalid_argument(opt + ": STEP must be > 0 (got " + p[2] + ")");
  if (stop < start) throw std::invalid_argument(opt + ": STOP (" + p[1] + ") must be >= START (" + p[0] + ")");
  const double intervals = (stop - start) / step;
  if (!(intervals < kMaxGains)) {  // also catches an overflow to inf
    throw std::invalid_argument(opt + ": " + text + " gives more than 1e6 gains; use a larger STEP");
  }
  const auto n = static_cast<std::size_t>(std::floor(intervals + 1e-9)) + 1;
  std::vector<double> g(n);
  for (std::size_t i = 0; i < n; ++i) g[i] = start + static_cast<double>(i) * step;
  if (std::abs(g.back() - stop) <= 1e-9 * step) g.back() = stop;
  for (std::size_t i = 1; i < n; ++i) {
    if (!(g[i] > g[i - 1])) {
      throw std::invalid_argument(opt + ": STEP " + p[2] + " is below the resolution of doubles near " + fmt(g[i]));
    }
  }
  return g;
}

struct Loop {
  std::string measured, input;
};

Loop parse_loop(const std::string& text, const aero::LinearModel& full) {
  const std::vector<std::string> p = split(text, ':');
  if (p.size() != 2 || p[0].empty() || p[1].empty()) {
    throw std::invalid_argument("--loop: expected MEASURED:INPUT (e.g. theta:delta_e), got '" + text + "'");
  }
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  if (std::find(full.states.begin(), full.states.end(), p[0]) == full.states.end()) {
    throw std::invalid_argument("--loop: '" + p[0] + "' is not a state of the linearized model (states: " +
                                join(full.states) + ")");
  }
  if (std::find(full.inputs.begin(), full.inputs.end(), p[1]) == full.inputs.end()) {
    throw std::invalid_argument("--loop: '" + p[1] + "' is not an input of the linearized model (inputs: " +
                                join(full.inputs) + ")");
  }
  return {p[0], p[1]};
}

struct TargetZeta {
  std::string mode;
  double zeta = 0.0;
};

TargetZeta parse_target(const std::string& text) {
  const std::vector<std::string> p = split(text, ':');
  const std::vector<std::string> modes = {"short_period", "phugoid", "dutch_roll"};
  if (p.size() != 2) {
    throw std::invalid_argument("--target-zeta: expected MODE:ZETA (e.g. phugoid:0.5), got '" + text + "'");
  }
  if (std::find(modes.begin(), modes.end(), p[0]) == modes.end()) {
    throw std::invalid_argument("--target-zeta: mode '" + p[0] +
                                "' is not an oscillatory mode label (short_period, phugoid, dutch_roll)");
  }
  const double z = parse_number(p[1], "--target-zeta", "ZETA");
  if (z < -1.0 || z > 1.0) throw std::invalid_argument("--target-zeta: ZETA must lie in [-1, 1] (got " + p[1] + ")");
  return {p[0], z};
}

bool contains_all(const std::vector<std::string>& set, const std::vector<std::string>& names) {
  return std::all_of(names.begin(), names.end(),
                     [&set](const std::string& n) { return std::find(set.begin(), set.end(), n) != set.end(); });
}

nlohmann::json complex_json(const Eigen::VectorXcd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back({v(i).real(), v(i).imag()});
  return a;
}

std::vector<std::complex<double>> to_vector(const Eigen::VectorXcd& v) { return {v.data(), v.data() + v.size()}; }

std::string complex_text(std::complex<double> z) {
  std::ostringstream s;
  s << std::setprecision(4) << z.real();
  if (z.imag() != 0.0) s << (z.imag() < 0 ? "-" : "+") << std::setprecision(4) << std::abs(z.imag()) << "i";
  return s.str();
}

}  // namespace

Command add_rootlocus_command(CLI::App& app) {
  auto* sub = app.add_subcommand("rootlocus", "root locus of one loop u = xi - K z on the linearized aircraft");
  struct Options {
    FlightConditionOptions fc;
    std::string loop, gains, target, plot;
    std::optional<double> mark_gain;
  };
  auto o = std::make_shared<Options>();
  o->fc.add_to(*sub);
  sub->add_option("--loop", o->loop, "MEASURED:INPUT, e.g. theta:delta_e (u_input = xi - K measured)")->required();
  sub->add_option("--gains", o->gains,
                  "START:STOP:STEP of K, e.g. 0:0.5:0.005; a negative START as --gains=-0.5:0:0.005 or "
                  "--gains -0.5:0:0.005")
      ->required();
  sub->add_option("--target-zeta", o->target, "MODE:ZETA: the gain in [START, STOP] giving that damping ratio");
  sub->add_option("--mark-gain", o->mark_gain, "also mark the closed-loop poles at this gain on the plot and table");
  sub->add_option("--plot", o->plot, "PNG of the loci (gnuplot)");
  return [o](std::ostream& out) {
    const std::vector<double> gains = parse_gains(o->gains);
    const std::optional<TargetZeta> target = o->target.empty() ? std::nullopt : std::optional(parse_target(o->target));
    if (target && gains.size() < 2) throw std::invalid_argument("--target-zeta needs a gain range (STOP > START)");
    if (o->mark_gain && !std::isfinite(*o->mark_gain)) throw std::invalid_argument("--mark-gain must be finite");
    if (!o->plot.empty()) {
      std::error_code ec;
      if (std::filesystem::equivalent(o->fc.aircraft_path, o->plot, ec)) {
        throw std::runtime_error("refusing to overwrite the input '" + o->fc.aircraft_path + "' with the plot");
      }
    }
    const TrimmedAircraft t = trim_from_options(o->fc, true);
    const aero::LinearModel full = aero::linearize(*t.model, aero::RigidBodyConstants(t.params), t.trim.point);
    const Loop loop = parse_loop(o->loop, full);
    const aero::LinearModel lon = aero::longitudinal(full), lat = aero::lateral(full), both = aero::coupled(full);
    std::string subsystem = "full";
    const aero::LinearModel* m = &full;
    if (!aero::separable(full) && contains_all(both.states, {loop.measured}) &&
        contains_all(both.inputs, {loop.input})) {
      subsystem = "coupled";  // a turn: the separated blocks do not hold (aero::lon_lat_coupling)
      m = &both;
    } else if (contains_all(lon.states, {loop.measured}) && contains_all(lon.inputs, {loop.input})) {
      subsystem = "longitudinal";
      m = &lon;
    } else if (contains_all(lat.states, {loop.measured}) && contains_all(lat.inputs, {loop.input})) {
      subsystem = "lateral";
      m = &lat;
    }
    const control::StateSpace sys = control::make_state_space(m->A, m->B, m->states, m->inputs);
    const double V = t.request.V_m_s;

    // Branches tracked on a refined grid that contains every requested gain.
    control::RootLocus rl;
    if (gains.size() >= 2) {
      rl = control::root_locus(sys, loop.measured, loop.input, gains);
    } else {
      const aero::TransferFunction g = control::loop_transfer_function(sys, loop.measured, loop.input);
      const aero::Polynomial num = aero::trim_leading_zeros(g.numerator);
      rl.gains = gains;
      rl.poles = {control::poles(control::close_loop(sys, {loop.measured, loop.input, gains[0]}))};
      rl.open_loop_poles = control::poles(sys);
      rl.open_loop_zeros = num.degree() > 0 ? aero::roots(num) : Eigen::VectorXcd(0);
    }
    std::vector<std::size_t> at_requested;  // index into rl of each requested gain
    for (std::size_t i = 0, j = 0; i < rl.gains.size() && j < gains.size(); ++i) {
      if (rl.gains[i] == gains[j]) at_requested.push_back(i), ++j;
    }
    if (at_requested.size() != gains.size()) throw std::logic_error("rootlocus: refined grid lost a requested gain");

    std::optional<control::GainDesign> design;
    if (target) {
      design = control::design_gain_for_damping(sys, loop.measured, loop.input, target->mode, target->zeta,
                                                gains.front(), gains.back(), V);
      if (!design->found) throw std::runtime_error("--target-zeta " + o->target + ": " + design->report);
      // design_gain_for_damping brackets a sign change of zeta(K) - target, which
      // a label swap (modal_analysis naming another root pair X as K crosses the
      // bracket) also produces; such a "design" misses the target.
      if (!(std::abs(design->zeta - target->zeta) <= 1e-6)) {
        throw std::runtime_error("--target-zeta " + o->target + ": no gain found; the search ended at K = " +
                                 fmt(design->gain, 6) + " where the mode labelled " + target->mode +
                                 " has zeta = " + fmt(design->zeta, 6) +
                                 " (the label moves to another root pair there); try another --gains range");
      }
    }
    const auto poles_at = [&](double k) {
      return control::poles(control::close_loop(sys, {loop.measured, loop.input, k}));
    };
    // The target damping on one mode says nothing of the others: a designed
    // gain that destabilizes another mode is reported as such (a review: the
    // F-4C's short period at zeta 0.9 gave poles at +0.871 and +0.017).
    std::vector<std::complex<double>> unstable_at_design;
    if (design) {
      const Eigen::VectorXcd p = poles_at(design->gain);
      const double scale = std::max(1.0, p.cwiseAbs().maxCoeff());
      for (Eigen::Index i = 0; i < p.size(); ++i)
        if (p(i).real() > 1e-9 * scale) unstable_at_design.push_back(p(i));
    }

    if (!o->plot.empty()) {
      RootLocusPlot p;
      p.branches.resize(static_cast<std::size_t>(rl.branches()));
      for (const auto& poles : rl.poles) {
        for (Eigen::Index b = 0; b < poles.size(); ++b) p.branches[static_cast<std::size_t>(b)].push_back(poles(b));
      }
      p.open_loop_poles = to_vector(rl.open_loop_poles);
      p.zeros = to_vector(rl.open_loop_zeros);
      if (design) {
        p.marked.push_back({"K = " + fmt(design->gain, 6) + " (" + target->mode + " zeta " + fmt(target->zeta) + ")",
                            to_vector(poles_at(design->gain))});
      }
      if (o->mark_gain) p.marked.push_back({"K = " + fmt(*o->mark_gain), to_vector(poles_at(*o->mark_gain))});
      plot_root_locus(p, t.aircraft.name + ": " + loop.input + " = xi - K " + loop.measured + " (" + subsystem + ")",
                      o->plot);
    }

    if (o->fc.json) {
      nlohmann::json poles = nlohmann::json::array();
      for (std::size_t i : at_requested) poles.push_back(complex_json(rl.poles[i]));
      nlohmann::json j = {{"loop", {{"measured", loop.measured}, {"input", loop.input}}},
                          {"gains", gains},
                          {"poles", poles},
                          {"open_loop_poles", complex_json(rl.open_loop_poles)},
                          {"zeros", complex_json(rl.open_loop_zeros)}};
      if (design) {
        nlohmann::json unstable = nlohmann::json::array();
        for (const auto& z : unstable_at_design) unstable.push_back({z.real(), z.imag()});
        j["design"] = {{"mode", design->mode},
                       {"zeta", design->zeta},
                       {"gain", design->gain},
                       {"closed_loop_stable", unstable_at_design.empty()},
                       {"unstable_poles", unstable}};
      }
      out << j.dump(2) << "\n";
      return;
    }

    out << "root locus of " << loop.input << " = xi - K " << loop.measured << " on the " << subsystem << " model of "
        << t.aircraft.name << " at V = " << V << " m/s, altitude " << t.request.altitude_m << " m\n"
        << "states: ";
    for (const auto& s : m->states) out << s << " ";
    out << "\nopen-loop poles:";
    for (Eigen::Index i = 0; i < rl.open_loop_poles.size(); ++i) out << "  " << complex_text(rl.open_loop_poles(i));
    out << "\nzeros of " << loop.measured << "/" << loop.input << ":";
    if (rl.open_loop_zeros.size() == 0) out << "  none";
    for (Eigen::Index i = 0; i < rl.open_loop_zeros.size(); ++i) out << "  " << complex_text(rl.open_loop_zeros(i));
    const std::size_t rows = std::min<std::size_t>(gains.size(), 21);
    out << "\n\n" << std::setw(12) << "K" << "  closed-loop poles [1/s] (branch order)";
    if (rows < gains.size()) out << "; " << rows << " of " << gains.size() << " gains, --json for all";
    out << "\n";
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t g = rows == 1 ? 0 : r * (gains.size() - 1) / (rows - 1);
      out << std::setw(12) << fmt(gains[g]);
      const Eigen::VectorXcd& p = rl.poles[at_requested[g]];
      for (Eigen::Index b = 0; b < p.size(); ++b) out << std::setw(20) << complex_text(p(b));
      out << "\n";
    }
    const auto print_modes = [&out](const std::vector<aero::Mode>& modes) {
      for (const auto& md : modes) {
        out << "    " << std::left << std::setw(16) << md.name << std::right << std::setw(20)
            << complex_text(md.eigenvalue) << "  zeta " << std::setprecision(4) << md.zeta << "  wn "
            << md.wn_rad_s << " rad/s\n";
      }
    };
    if (o->mark_gain) {
      out << "\nat K = " << fmt(*o->mark_gain) << ":\n";
      print_modes(aero::modal_analysis(control::close_loop(sys, {loop.measured, loop.input, *o->mark_gain}).A,
                                       sys.state_names, V));
    }
    if (design) {
      out << "\ndesign: " << design->report << "\n";
      if (!unstable_at_design.empty()) {
        out << "  WARNING: the closed loop is UNSTABLE at this gain; poles with Re > 0:";
        for (const auto& z : unstable_at_design) out << "  " << complex_text(z);
        out << "\n";
      }
      out << "  closed-loop modes at K = " << fmt(design->gain) << ":\n";
      print_modes(design->modes);
    }
  };
}

}  // namespace tools
