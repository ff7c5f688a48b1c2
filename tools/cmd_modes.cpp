#include <algorithm>
#include <sstream>
#include <cmath>
#include <iomanip>
#include <memory>

#include <nlohmann/json.hpp>

#include "aero/classical_model.h"
#include "aero/controllability.h"
#include "aero/linearize.h"
#include "aero/modes.h"
#include "aero/routh_hurwitz.h"
#include "aero/transfer_function.h"
#include "control/feedback.h"
#include "control/flying_qualities.h"
#include "control/state_space.h"
#include "tools/commands.h"
#include "tools/flight_condition.h"
#include "tools/json_io.h"

namespace tools {
namespace {

nlohmann::json optional_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); }

nlohmann::json vector_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

struct SubsystemAnalysis {
  std::string name;
  aero::LinearModel model;
  std::vector<aero::Mode> modes;
  std::vector<control::ModeQualities> qualities;  ///< per mode, same order
  aero::RouthHurwitzResult routh;
  aero::RankReport controllability;
  aero::TransferMatrix tf;
};

SubsystemAnalysis analyse(const std::string& name, const aero::LinearModel& m, double V_ref) {
  SubsystemAnalysis a{name, m, aero::modal_analysis(m.A, m.states, V_ref), {}, aero::routh_hurwitz(m.A),
                      aero::controllability(m.A, m.B),
                      aero::transfer_matrix(m.A, m.B, Eigen::MatrixXd::Identity(m.A.rows(), m.A.rows()),
                                            Eigen::MatrixXd())};
  return a;
}

nlohmann::json subsystem_json(const SubsystemAnalysis& a) {
  nlohmann::json numerators = nlohmann::json::object();
  for (size_t i = 0; i < a.model.states.size(); ++i) {
    for (size_t j = 0; j < a.model.inputs.size(); ++j) {
      numerators[a.model.states[i] + "/" + a.model.inputs[j]] = vector_json(a.tf.numerators[i][j].coefficients);
    }
  }
  return {{"characteristic_polynomial", vector_json(a.tf.denominator.coefficients)},
          {"routh_hurwitz",
           {{"verdict", aero::to_string(a.routh.verdict)},
            {"rhp_roots", a.routh.rhp_roots},
            {"imaginary_axis_roots", a.routh.imaginary_axis_roots},
            {"first_column", vector_json(a.routh.first_column)},
            {"hurwitz_determinants", vector_json(a.routh.hurwitz_determinants)},
            {"notes", a.routh.notes}}},
          {"controllable",
           {{"rank", a.controllability.kalman.rank},
            {"n", a.controllability.n},
            {"controllable", a.controllability.full_rank},
            {"pbh_controllable", a.controllability.pbh_full_rank}}},
          {"numerators", numerators}};
}

nlohmann::json mode_json(const aero::Mode& m, const control::ModeQualities& fq, const std::string& subsystem) {
  return {{"name", m.name},
          {"level", fq.level ? nlohmann::json(*fq.level) : nlohmann::json()},
          {"deciding_requirement", fq.deciding_requirement},
          {"subsystem", subsystem},
          {"eigenvalue", {m.eigenvalue.real(), m.eigenvalue.imag()}},
          {"oscillatory", m.oscillatory},
          {"wn_rad_s", m.wn_rad_s},
          {"zeta", m.zeta},
          {"period_s", optional_json(m.period_s)},
          {"t_half_s", optional_json(m.t_half_s)},
          {"t_double_s", optional_json(m.t_double_s)},
          {"dominant_state", m.dominant_state}};
}

void print_table(std::ostream& out, const std::vector<SubsystemAnalysis>& subs) {
  out << std::left << std::setw(16) << "mode" << std::right << std::setw(24) << "eigenvalue [1/s]" << std::setw(11)
      << "wn [rad/s]" << std::setw(9) << "zeta" << std::setw(11) << "period [s]" << std::setw(13)
      << "t1/2|t2 [s]" << std::setw(7) << "level" << "  deciding requirement (MIL-F-8785C)\n";
  for (const auto& s : subs) {
    for (size_t i = 0; i < s.modes.size(); ++i) {
      const aero::Mode& m = s.modes[i];
      const control::ModeQualities& fq = s.qualities[i];
      std::ostringstream ev;
      ev << std::setprecision(4) << m.eigenvalue.real();
      if (m.oscillatory) ev << " +- " << std::setprecision(4) << m.eigenvalue.imag() << "i";
      out << std::left << std::setw(16) << m.name << std::right << std::setw(24) << ev.str() << std::fixed
          << std::setprecision(4) << std::setw(11) << m.wn_rad_s << std::setw(9) << m.zeta << std::setw(11);
      if (m.period_s) out << std::setprecision(2) << *m.period_s; else out << "-";
      out << std::setw(13);
      if (m.t_half_s) out << std::setprecision(2) << *m.t_half_s;
      else if (m.t_double_s) out << ("x2 " + std::to_string(*m.t_double_s).substr(0, 6));
      else out << "-";
      out << std::setw(7) << (fq.level ? (*fq.level > 3 ? std::string(">3") : std::to_string(*fq.level)) : "-")
          << "  " << (fq.level ? fq.deciding_requirement : "") << std::defaultfloat << "\n";
    }
  }
  for (const auto& s : subs) {
    out << "\n" << s.name << ": characteristic polynomial";
    for (Eigen::Index i = 0; i < s.tf.denominator.coefficients.size(); ++i) {
      out << " " << std::setprecision(6) << s.tf.denominator.coefficients(i);
    }
    out << "\n  Routh-Hurwitz: " << aero::to_string(s.routh.verdict) << " (" << s.routh.rhp_roots
        << " roots with Re > 0, " << s.routh.imaginary_axis_roots << " on the imaginary axis)";
    for (const auto& n : s.routh.notes) out << "\n    " << n;
    out << "\n  controllability matrix rank " << s.controllability.kalman.rank << " of " << s.controllability.n
        << (s.controllability.full_rank ? " (controllable)" : " (NOT controllable)") << "\n";
  }
}

/// One --feedback MEASURED:INPUT:K, e.g. theta:delta_e:-0.1 (u = xi - K z, feedback.h).
control::SingleLoop parse_feedback(const std::string& text) {
  const auto a = text.find(':'), b = text.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos || text.find(':', b + 1) != std::string::npos) {
    throw std::runtime_error("--feedback '" + text + "': expected MEASURED:INPUT:K, e.g. theta:delta_e:-0.1");
  }
  control::SingleLoop l{text.substr(0, a), text.substr(a + 1, b - a - 1), 0.0};
  const std::string k = text.substr(b + 1);
  std::size_t used = 0;
  try {
    l.gain = std::stod(k, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != k.size() || k.empty() || !std::isfinite(l.gain)) {
    throw std::runtime_error("--feedback '" + text + "': the gain '" + k + "' is not a finite number");
  }
  return l;
}

bool has_state(const aero::LinearModel& m, const std::string& name) {
  return std::find(m.states.begin(), m.states.end(), name) != m.states.end();
}
bool has_input(const aero::LinearModel& m, const std::string& name) {
  return std::find(m.inputs.begin(), m.inputs.end(), name) != m.inputs.end();
}

/// Closes the loops that belong to this subsystem (both names in it).
aero::LinearModel close_subsystem_loops(const aero::LinearModel& m, const std::vector<control::SingleLoop>& loops) {
  std::vector<control::SingleLoop> mine;
  for (const auto& l : loops) {
    if (has_state(m, l.measured) && has_input(m, l.input)) mine.push_back(l);
  }
  if (mine.empty()) return m;
  const control::StateSpace cl =
      control::close_loops(control::make_state_space(m.A, m.B, m.states, m.inputs), mine);
  // An eigenvalue solver's absolute error is ~ eps |A|, and the characteristic
  // polynomial takes roots below 1e-12 |A| as zero: with loop gains that make
  // |A_cl| large against |A| the slow modes (phugoid, spiral) are lost in it
  // (theta:delta_e:1e300 printed four zero eigenvalues; at 1e8, 8e7 times |A|,
  // a root at +0.0005 became 0 and Routh-Hurwitz miscounted). 1e6 keeps 100
  // times the margin below that (gains of physical size give 10 to 1000).
  const double open_norm = m.A.norm(), closed_norm = cl.A.norm();
  if (!cl.A.allFinite() || closed_norm > 1e6 * std::max(open_norm, 1e-300)) {
    std::ostringstream why;
    why << "--feedback: the loop gains make the closed-loop matrix " << closed_norm / std::max(open_norm, 1e-300)
        << " times the open loop's (|A_cl| = " << closed_norm << ", |A| = " << open_norm
        << "): its eigenvalues cannot be resolved in double precision; use gains of physical size";
    throw std::invalid_argument(why.str());
  }
  aero::LinearModel out = m;
  out.A = cl.A;
  out.B = cl.B;
  return out;
}

}  // namespace

Command add_modes_command(CLI::App& app) {
  auto* sub = app.add_subcommand("modes", "eigenvalues, labelled modes, flying-qualities levels (MIL-F-8785C), "
                                          "Routh-Hurwitz and controllability, open or closed loop");
  auto o = std::make_shared<FlightConditionOptions>();
  struct Extra {
    std::string form = "jacobian";
    std::vector<std::string> feedback;
    std::string aircraft_class = "IV", phase = "A";
  };
  auto x = std::make_shared<Extra>();
  o->add_to(*sub);
  sub->add_option("--form", x->form, "jacobian (exact, at the trim) | classical (thesis 4.1, at the file's reference)")
      ->check(CLI::IsMember({"jacobian", "classical"}));
  sub->add_option("--feedback", x->feedback,
                  "close a loop u = xi - K z: MEASURED:INPUT:K, e.g. theta:delta_e:-0.1 (repeatable; both names in "
                  "the longitudinal [u w q theta | delta_e thrust] or lateral [v p r phi psi | delta_a delta_r] set)")
      ->allow_extra_args(false);
  sub->add_option("--class", x->aircraft_class, "MIL-F-8785C aircraft class for the levels (I, II, III, IV)")
      ->check(CLI::IsMember({"I", "II", "III", "IV"}));
  sub->add_option("--phase", x->phase, "MIL-F-8785C flight-phase category (A, B, C)")
      ->check(CLI::IsMember({"A", "B", "C"}));
  return [o, x](std::ostream& out) {
    std::vector<control::SingleLoop> loops;
    for (const auto& f : x->feedback) {
      loops.push_back(parse_feedback(f));
      for (size_t i = 0; i + 1 < loops.size(); ++i) {
        if (loops[i].measured == loops.back().measured && loops[i].input == loops.back().input) {
          throw std::invalid_argument("--feedback " + loops.back().measured + ":" + loops.back().input +
                                      " is given twice (their gains would add up); give one gain per signal and "
                                      "input");
        }
      }
    }
    // The textbook form is built from the derivatives at the file's reference
    // condition; a trim option would be silently ignored (checked before the trim).
    if (x->form == "classical" &&
        (!o->mode.empty() || o->speed_m_s || o->altitude_m || o->gamma_deg || o->turn_rate_deg_s || o->bank_deg)) {
      throw std::invalid_argument("--form classical is the thesis's form at the file's reference condition: the "
                                  "trim options (--mode, --speed, --altitude, ...) do not apply; drop them, or use "
                                  "--form jacobian to linearize at another condition");
    }
    const TrimmedAircraft t = trim_from_options(*o, true);
    // The separated models where the split holds (a wings-level trim); in a
    // turn, where the blocks couple, the coupled nine-state model (the split's
    // modes there are wrong: the Navion's phugoid period 50 % off at 45 deg).
    std::vector<std::pair<std::string, aero::LinearModel>> models;
    double coupling = 0.0;
    if (x->form == "classical") {
      const aero::ClassicalModel cl = aero::classical_model(t.aircraft, t.params.g_m_s2);
      models = {{"longitudinal", cl.longitudinal}, {"lateral", cl.lateral}};
    } else {
      const aero::LinearModel full = aero::linearize(*t.model, aero::RigidBodyConstants(t.params), t.trim.point);
      coupling = aero::lon_lat_coupling(full);
      if (coupling <= aero::kSeparableCoupling) {
        models = {{"longitudinal", aero::longitudinal(full)}, {"lateral", aero::lateral(full)}};
      } else {
        models = {{"coupled", aero::coupled(full)}};
      }
    }
    for (const auto& l : loops) {
      bool inside = false;
      for (const auto& [name, m] : models) inside = inside || (has_state(m, l.measured) && has_input(m, l.input));
      if (!inside) {
        throw std::runtime_error("--feedback " + l.measured + ":" + l.input +
                                 ": the signal and the input must both be longitudinal (u w q theta; delta_e thrust) "
                                 "or both lateral (v p r phi psi; delta_a delta_r)");
      }
    }
    const double V = t.request.V_m_s;
    std::vector<SubsystemAnalysis> subs;
    subs.reserve(models.size());
    for (const auto& [name, m] : models) subs.push_back(analyse(name, close_subsystem_loops(m, loops), V));
    const control::AircraftClass ac = control::parse_aircraft_class(x->aircraft_class);
    const control::FlightPhase ph = control::parse_flight_phase(x->phase);
    for (auto& s : subs) {
      control::FlyingQualitiesOptions fo;
      if (const aero::Mode* d = aero::find_mode(s.modes, "dutch_roll")) {
        fo.dutch_roll_phi_over_beta = control::dutch_roll_phi_over_beta(*d, s.model.states, V);
      }
      s.qualities = control::assess_modes(s.modes, ac, ph, fo);
    }
    nlohmann::json fb = nlohmann::json::array();
    for (const auto& l : loops) fb.push_back({{"measured", l.measured}, {"input", l.input}, {"gain", l.gain}});
    if (o->json) {
      nlohmann::json modes = nlohmann::json::array();
      for (const auto& s : subs) {
        for (size_t i = 0; i < s.modes.size(); ++i) modes.push_back(mode_json(s.modes[i], s.qualities[i], s.name));
      }
      nlohmann::json j{{"form", x->form},
                       {"feedback", fb},
                       {"flying_qualities", {{"standard", "MIL-F-8785C"}, {"class", x->aircraft_class},
                                             {"phase", x->phase}}},
                       {"modes", modes},
                       {"separated", subs.size() == 2},
                       {"lon_lat_coupling", coupling}};
      for (const auto& ss : subs) {
        const nlohmann::json js = subsystem_json(ss);
        j["routh_hurwitz"][ss.name] = js["routh_hurwitz"];
        j["controllable"][ss.name] = js["controllable"];
        j[ss.name] = js;
      }
      out << j.dump(2) << "\n";
      return;
    }
    out << (loops.empty() ? "modes of " : "closed-loop modes of ") << t.aircraft.name << " (" << x->form
        << " form) at V = " << V << " m/s, altitude " << t.request.altitude_m << " m";
    for (const auto& l : loops) out << "; " << l.input << " = xi - (" << l.gain << ") " << l.measured;
    out << "\nflying qualities: MIL-F-8785C class " << x->aircraft_class << ", category " << x->phase << "\n";
    if (subs.size() == 1) {
      out << "the trim couples the longitudinal and lateral motion (largest cross term " << coupling
          << " of the largest entry): modes of the coupled model [u w q theta v p r phi psi]\n";
    }
    out << "\n";
    print_table(out, subs);
  };
}

}  // namespace tools
