#include "aero/eigen_dense.h"

#include "tools/lqr_system.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "aero/aero_model_factory.h"
#include "aero/aircraft_loader.h"
#include "aero/atmosphere.h"
#include "aero/linearize.h"
#include "aero/six_dof.h"
#include "aero/trim.h"
#include "aero/yaml_fields.h"
#include "tools/lqr_matrix_reader.h"

namespace tools {

using aero::yaml_fields::Alts;
using aero::yaml_fields::fail_at;
using aero::yaml_fields::line_of;
using aero::yaml_fields::Quantity;
using aero::yaml_fields::Reader;
using aero::yaml_fields::Section;

void LqrSystem::fail(const FieldRef& at, const std::string& reason, const std::string& fix) const {
  throw aero::LoadError(file, at.line, at.field, reason, fix);
}

namespace {

namespace yf = aero::yaml_fields;

std::string lqr_number(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

using lqr_detail::dims;
using lqr_detail::MatrixRead;
using lqr_detail::read_diag;
using lqr_detail::read_matrix;

// ---- matrices (read by tools/lqr_matrix_reader.h) ---------------------------------------------

Eigen::VectorXd sym_eigenvalues(const Eigen::MatrixXd& M) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (M + M.transpose()), Eigen::EigenvaluesOnly)
      .eigenvalues();
}

// The tests of control/riccati.h, at load time, with the file's lines.
void check_symmetric(const Reader& r, const MatrixRead& m, const std::string& name) {
  const double scale = std::max(1.0, m.M.cwiseAbs().maxCoeff());
  const double asym = (m.M - m.M.transpose()).cwiseAbs().maxCoeff();
  if (asym > 1e-10 * scale) {
    r.fail(m.mark, m.ref.field, name + " must be symmetric, but max |" + name + " - " + name + "^T| = " + lqr_number(asym),
           "make entry (i, j) equal to entry (j, i)");
  }
}

void check_psd(const Reader& r, const MatrixRead& m, const std::string& name) {
  check_symmetric(r, m, name);
  const Eigen::VectorXd ev = sym_eigenvalues(m.M);
  if (ev.minCoeff() < -1e-10 * std::max(1.0, ev.cwiseAbs().maxCoeff())) {
    r.fail(m.mark, m.ref.field,
           name + " must be positive semidefinite, but its smallest eigenvalue is " + lqr_number(ev.minCoeff()),
           "use weights >= 0 (a state weight matrix has no negative eigenvalue)");
  }
}

void check_pd(const Reader& r, const MatrixRead& m, const std::vector<std::string>& inputs, bool by_name) {
  if (by_name) {
    for (Eigen::Index i = 0; i < m.M.rows(); ++i) {
      if (m.M(i, i) <= 0.0) {
        r.fail(m.mark, m.ref.field,
               "gives no weight > 0 to input '" + inputs[static_cast<std::size_t>(i)] +
                   "' (R must be positive definite: every input needs a weight > 0)",
               "add '" + inputs[static_cast<std::size_t>(i)] + ": <weight > 0>'");
      }
    }
  }
  check_symmetric(r, m, "R");
  const Eigen::VectorXd ev = sym_eigenvalues(m.M);
  const double lmax = ev.cwiseAbs().maxCoeff();
  if (!(ev.minCoeff() > 1e-12 * lmax) || lmax == 0.0) {
    r.fail(m.mark, m.ref.field,
           "R must be positive definite, but its smallest eigenvalue is " + lqr_number(ev.minCoeff()) + " (largest " +
               lqr_number(lmax) + ")",
           "weigh every input with a weight > 0 (R symmetric with positive eigenvalues)");
  }
}

std::vector<std::string> read_names(const Section& s, const std::string& key, Eigen::Index count,
                                    const std::string& kind, const std::string& prefix) {
  std::vector<std::string> names;
  const auto list = s.list(key, false, kind + " names", "");
  if (!list) {
    for (Eigen::Index i = 0; i < count; ++i) names.push_back(prefix + std::to_string(i));
    return names;
  }
  const Reader& r = s.reader();
  for (std::size_t i = 0; i < list->size(); ++i) {
    const YAML::Node n = list->at(i);
    if (!n.IsScalar() || n.Scalar().empty()) {
      r.fail(list->mark_of(i), list->field(i), "must be a name, got " + yf::describe_kind(n), "write plain names");
    }
    if (std::find(names.begin(), names.end(), n.Scalar()) != names.end()) {
      r.fail(list->mark_of(i), list->field(i), "'" + n.Scalar() + "' appears twice", "give every " + kind + " its own name");
    }
    names.push_back(n.Scalar());
  }
  if (static_cast<Eigen::Index>(names.size()) != count) {
    r.fail(list->mark, list->path,
           "has " + std::to_string(names.size()) + " names but there are " + std::to_string(count) + " " + kind + "s",
           "give one name per " + kind);
  }
  return names;
}

// ---- the aircraft form ------------------------------------------------------------------------------

const Alts kSpeed = {{"speed_m_s", 1.0},          {"speed_kt", yf::kKt}, {"speed_ft_s", yf::kFt},
                     {"speed_km_h", 1.0 / 3.6}, {"mach", yf::kMachMarker}};
const Alts kAltitude = {{"altitude_m", 1.0}, {"altitude_ft", yf::kFt}};
const Alts kGamma = {{"gamma_rad", 1.0}, {"gamma_deg", yf::kDeg}};
const Alts kBank = {{"bank_rad", 1.0}, {"bank_deg", yf::kDeg}};
const Alts kTurnRate = {{"turn_rate_rad_s", 1.0}, {"turn_rate_deg_s", yf::kDeg}};

/// The trim request: the aircraft's reference, with the `trim:` section's
/// overrides (the rules of a scenario's initial.trim, aero/scenario_loader.h).
aero::TrimRequest read_trim(const Section& root, const aero::Aircraft& ac) {
  aero::TrimRequest t = aero::reference_trim_request(ac);
  const auto sec = root.sub("trim", yf::keys_of({&kSpeed, &kAltitude, &kGamma, &kBank, &kTurnRate}, {"mode"}),
                            "the trim request (mode, speed, altitude, gamma, bank or turn rate)", false);
  if (!sec) return t;
  const Section& s = *sec;
  const Reader& r = s.reader();
  const bool has_turn = s.has("bank_deg") || s.has("bank_rad") || s.has("turn_rate_deg_s") || s.has("turn_rate_rad_s");
  const bool has_gamma = s.has("gamma_deg") || s.has("gamma_rad");
  const std::string inferred = has_turn ? "turn" : (has_gamma || ac.reference.gamma_rad != 0.0) ? "climb" : "level";
  const std::string mode = s.choice("mode", {"level", "climb", "turn"}, inferred, "trim mode");
  t.mode = aero::parse_trim_mode(mode);

  const Quantity h = s.quantity(kAltitude, false, ac.reference.altitude_m, "the trim altitude");
  if (!aero::isa1976_in_range(h.si)) {
    fail_at(r, h, "is outside the ISA 1976 atmosphere (-5000 m .. 86000 m)", "give an altitude in that range");
  }
  t.altitude_m = h.si;
  Quantity V = s.quantity(kSpeed, false, ac.reference.V_m_s, "the true airspeed of the trim");
  if (V.present) {
    yf::require_positive(r, V, "give the true airspeed (> 0)");
    if (V.to_si == yf::kMachMarker) V.si *= aero::isa1976(h.si).a_m_s;
  }
  t.V_m_s = V.si;
  const Quantity g = s.quantity(kGamma, false, ac.reference.gamma_rad, "the flight-path angle");
  if (!(std::abs(g.si) < M_PI / 2)) fail_at(r, g, "must lie between -90 and 90 deg", "check the unit (_deg or _rad)");
  if (t.mode == aero::TrimMode::Level && g.present && g.si != 0.0) {
    fail_at(r, g, "does not apply to mode level (level flight has gamma = 0)", "use 'mode: climb', or remove it");
  }
  t.gamma_rad = t.mode == aero::TrimMode::Level ? 0.0 : g.si;
  const Quantity bank = s.quantity(kBank, false, 0.0, "the bank angle of the turn");
  const Quantity rate = s.quantity(kTurnRate, false, 0.0, "the turn rate (positive = right)");
  if (t.mode != aero::TrimMode::Turn && (bank.present || rate.present)) {
    fail_at(r, bank.present ? bank : rate, "does not apply to mode " + mode + " (only a turn has one)",
            "use 'mode: turn', or remove it");
  }
  if (t.mode == aero::TrimMode::Turn) {
    if (bank.present == rate.present) {
      r.fail(s.mark(), s.path(), "mode turn needs exactly one of bank_deg / bank_rad or turn_rate_deg_s / turn_rate_rad_s",
             "give the bank angle or the turn rate, not both and not neither");
    }
    t.turn_by_bank = bank.present;
    t.bank_rad = bank.si;
    t.turn_rate_rad_s = rate.si;
  }
  return t;
}

void read_aircraft_form(const Section& root, const std::filesystem::path& base_dir, LqrSystem& out) {
  const Reader& r = root.reader();
  const std::string file = root.string("aircraft", true, "add 'aircraft: <path to an aircraft file>'");
  const Section::Entry* fe = root.find("aircraft");
  std::filesystem::path p(file);
  if (p.is_relative()) p = base_dir / p;
  const std::string resolved = p.lexically_normal().string();
  aero::Aircraft ac;
  try {
    ac = aero::load_aircraft(resolved);
  } catch (const aero::LoadError& e) {
    r.fail(fe->value.Mark(), "aircraft", std::string("the aircraft file does not load: ") + e.what(),
           e.line() == 0 ? "check the path; a relative path starts at this file's directory (" + base_dir.string() + ")"
                         : "correct the aircraft file");
  }
  const std::string model_name = root.choice("model", {"auto", "perturbation", "coefficient"}, "auto", "aero model");
  const aero::TrimRequest request = read_trim(root, ac);
  const std::string subsystem =
      root.choice("subsystem", {"longitudinal", "lateral", "full"}, "", "subsystem");
  out.plant = {"subsystem", line_of(root.key_mark("subsystem"))};

  aero::SixDofParams params;
  params.mass = ac.mass;
  params.g_m_s2 = yf::kG0;
  std::unique_ptr<aero::AeroModel> model;
  try {
    model = aero::make_aero_model(ac, aero::parse_aero_model_kind(model_name), params.g_m_s2);
  } catch (const std::exception& e) {
    r.fail(root.key_mark("model"), "model", e.what(), "use 'model: auto'");
  }
  const aero::TrimResult trim = aero::trim(ac, *model, params, request);
  if (!trim.converged) {
    r.fail(root.key_mark("trim"), "trim", "the trim does not converge: " + trim.message,
           "choose a flight condition the aircraft can hold");
  }
  const aero::LinearModel full = aero::linearize(*model, aero::RigidBodyConstants(params), trim.point);
  if (subsystem != "full" && !aero::separable(full)) {
    r.fail(root.key_mark("subsystem"), "subsystem",
           "the trim couples the longitudinal and lateral motion (largest cross term " +
               lqr_number(aero::lon_lat_coupling(full)) + " of the largest entry), so the " + subsystem +
               " block alone is a wrong model here",
           "use 'subsystem: full', or a wings-level trim");
  }
  const aero::LinearModel m = subsystem == "longitudinal" ? aero::longitudinal(full)
                              : subsystem == "lateral"    ? aero::lateral(full)
                                                          : full;
  out.A = m.A;
  out.B = m.B;
  out.states = m.states;
  out.inputs = m.inputs;
  out.description = ac.name + ", " + subsystem + " model at V = " + lqr_number(request.V_m_s) + " m/s, h = " +
                    lqr_number(request.altitude_m) + " m";
}

void read_matrix_form(const Section& root, LqrSystem& out) {
  const Reader& r = root.reader();
  for (const char* key : {"A", "B"}) {
    if (!root.has(key)) {
      r.fail(root.mark(), key, "missing (a system file gives A and B, or 'aircraft:')",
             "add 'A: [[...], ...]' and 'B: [[...], ...]', or 'aircraft: <file>' with 'subsystem:'");
    }
  }
  const MatrixRead A = read_matrix(root, "A", -1, -1, "");
  if (A.M.rows() != A.M.cols()) {
    r.fail(A.mark, "A", "is " + dims(A.M.rows(), A.M.cols()) + " but must be square", "give A as n rows of n entries");
  }
  const Eigen::Index n = A.M.rows();
  const MatrixRead B = read_matrix(root, "B", n, -1, "A is " + dims(n, n));
  out.A = A.M;
  out.B = B.M;
  out.plant = B.ref;
  out.states = read_names(root, "states", n, "state", "x");
  out.inputs = read_names(root, "inputs", B.M.cols(), "input", "u");
  out.description = std::to_string(n) + (n == 1 ? " state, " : " states, ") + std::to_string(B.M.cols()) +
                    (B.M.cols() == 1 ? " input" : " inputs");
}

/// Exactly one of the two keys; fails when both or none are given.
const char* one_of(const Section& root, const char* full, const char* diag, const std::string& what) {
  const Reader& r = root.reader();
  if (root.has(full) && root.has(diag)) {
    r.fail(root.key_mark(diag), diag, std::string("cannot be given together with '") + full + "' (line " +
                                          std::to_string(line_of(root.key_mark(full))) + ")",
           "keep one of them");
  }
  if (!root.has(full) && !root.has(diag)) {
    r.fail(root.mark(), full, "missing (required: " + what + ")",
           std::string("add '") + full + ": [[...]]' or '" + diag + ": {name: weight, ...}'");
  }
  return root.has(full) ? full : diag;
}

LqrSystem read_system(const Reader& r, const YAML::Node& doc, const std::filesystem::path& base_dir) {
  const Section root(r, doc, "", doc.Mark(),
                     {"name", "description", "A", "B", "Q", "R", "N", "Q_diag", "R_diag", "states", "inputs",
                      "aircraft", "model", "trim", "subsystem"},
                     "an LQR system (A, B, Q, R, or aircraft, subsystem, Q_diag, R_diag)");
  root.string("name", false, "write the name as text");
  root.string("description", false, "write the description as text");
  LqrSystem out;
  out.file = r.file();
  if (root.has("aircraft")) {
    root.only({"name", "description", "aircraft", "model", "trim", "subsystem", "Q", "R", "N", "Q_diag", "R_diag"},
              "a system given by 'aircraft:'");
    read_aircraft_form(root, base_dir, out);
  } else {
    root.only({"name", "description", "A", "B", "Q", "R", "N", "Q_diag", "R_diag", "states", "inputs"},
              "a system given by matrices");
    read_matrix_form(root, out);
  }
  const Eigen::Index n = out.A.rows(), m = out.B.cols();
  const std::string n_why = "A is " + dims(n, n), m_why = "B has " + std::to_string(m) + " columns";
  const std::string q_key = one_of(root, "Q", "Q_diag", "the state weight");
  const MatrixRead Q = q_key == "Q" ? read_matrix(root, "Q", n, n, n_why) : read_diag(root, "Q_diag", out.states, "state");
  check_psd(r, Q, "Q");
  const std::string r_key = one_of(root, "R", "R_diag", "the input weight");
  const MatrixRead R = r_key == "R" ? read_matrix(root, "R", m, m, m_why) : read_diag(root, "R_diag", out.inputs, "input");
  check_pd(r, R, out.inputs, r_key == "R_diag");
  out.Q = 0.5 * (Q.M + Q.M.transpose());
  out.R = 0.5 * (R.M + R.M.transpose());
  out.q = Q.ref;
  out.r = R.ref;
  out.N = Eigen::MatrixXd::Zero(n, m);
  if (root.has("N")) {
    const MatrixRead N = read_matrix(root, "N", n, m, n_why + ", " + m_why);
    out.N = N.M;
    out.has_cross_weight = true;
    // [[Q, N], [N^T, R]] >= 0 with R > 0  <=>  Q - N R^{-1} N^T >= 0 (Schur complement).
    const Eigen::MatrixXd Qn = out.Q - out.N * out.R.llt().solve(out.N.transpose());
    const Eigen::VectorXd ev = sym_eigenvalues(Qn);
    if (ev.minCoeff() < -1e-10 * std::max(1.0, ev.cwiseAbs().maxCoeff())) {
      r.fail(N.mark, "N",
             "the cost is not >= 0: Q - N R^-1 N^T has the eigenvalue " + lqr_number(ev.minCoeff()) +
                 " ([[Q, N], [N^T, R]] must be positive semidefinite)",
             "reduce the cross weight N or increase Q, R");
    }
  }
  return out;
}

}  // namespace

LqrSystem load_lqr_system(const std::string& path) {
  const Reader r(path, "write the system as 'key: value' lines (A, B, Q, R, or aircraft, subsystem, Q_diag, R_diag)");
  const YAML::Node doc = yf::parse_document(r, yf::read_text_file(path, "a system file"),
                                            "write a system (A, B, Q, R; see the README, aerobullet lqr)",
                                            "keep one system per file");
  const std::filesystem::path p(path);
  const std::filesystem::path base_dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  try {
    return read_system(r, doc, base_dir);
  } catch (const aero::LoadError&) {
    throw;
  } catch (const YAML::Exception& e) {
    r.fail(e.mark, "", std::string("unexpected YAML structure: ") + e.what(), "check the file against the format");
  }
}

}  // namespace tools
