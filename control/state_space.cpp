#include "aero/eigen_dense.h"

#include "control/state_space.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

namespace control {
namespace {

std::string state_space_size(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("StateSpace: " + what); }

void check_finite(const Eigen::MatrixXd& M, const char* name) {
  for (Eigen::Index j = 0; j < M.cols(); ++j)
    for (Eigen::Index i = 0; i < M.rows(); ++i)
      if (!std::isfinite(M(i, j))) {
        std::ostringstream s;
        s << name << "(" << i << ", " << j << ") = " << M(i, j) << " is not finite";
        fail(s.str());
      }
}

std::string joined_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

void check_names(const std::vector<std::string>& names, Eigen::Index expected, const char* what,
                 const char* dim) {
  if (static_cast<Eigen::Index>(names.size()) != expected)
    fail(std::string(what) + " has " + std::to_string(names.size()) + " names but the model has " +
         std::to_string(expected) + " (" + dim + ")");
  std::unordered_set<std::string> seen;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k].empty()) fail(std::string(what) + "[" + std::to_string(k) + "] is empty");
    if (!seen.insert(names[k]).second)
      fail(std::string(what) + " lists '" + names[k] + "' twice: " + joined_names(names));
  }
}

std::vector<std::string> generated(std::vector<std::string> names, const char* prefix, Eigen::Index n) {
  if (!names.empty()) return names;
  for (Eigen::Index k = 0; k < n; ++k) names.push_back(prefix + std::to_string(k));
  return names;
}

Eigen::Index find_name(const std::vector<std::string>& names, const std::string& name, const char* kind) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw std::invalid_argument(std::string("StateSpace: unknown ") + kind + " '" + name + "'; valid " +
                                kind + "s: " + joined_names(names));
  return static_cast<Eigen::Index>(it - names.begin());
}

std::vector<Eigen::Index> find_all(const std::vector<std::string>& names,
                                   const std::vector<std::string>& wanted, const char* kind) {
  std::vector<Eigen::Index> idx;
  std::unordered_set<std::string> seen;
  for (const auto& w : wanted) {
    if (!seen.insert(w).second)
      throw std::invalid_argument(std::string("StateSpace::selected: ") + kind + " '" + w +
                                  "' requested twice");
    idx.push_back(find_name(names, w, kind));
  }
  return idx;
}

bool outputs_are_states(const StateSpace& sys) {
  return sys.output_names == sys.state_names && sys.C.isIdentity(0.0) && sys.D.isZero(0.0);
}

}  // namespace

void validate(const StateSpace& sys) {
  const Eigen::Index n = sys.A.rows();
  if (sys.A.rows() != sys.A.cols()) fail("A is " + state_space_size(sys.A) + " but must be square");
  if (n == 0) fail("A is 0x0; a model needs at least one state");
  const Eigen::Index m = sys.B.cols();
  if (sys.B.rows() != n)
    fail("B is " + state_space_size(sys.B) + " but A is " + state_space_size(sys.A) + ", so B must have " +
         std::to_string(n) + " rows");
  const Eigen::Index p = sys.C.rows();
  if (sys.C.cols() != n)
    fail("C is " + state_space_size(sys.C) + " but A is " + state_space_size(sys.A) + ", so C must have " +
         std::to_string(n) + " columns");
  if (sys.D.rows() != p || sys.D.cols() != m)
    fail("D is " + state_space_size(sys.D) + " but C is " + state_space_size(sys.C) + " and B is " + state_space_size(sys.B) +
         ", so D must be " + std::to_string(p) + "x" + std::to_string(m));
  check_finite(sys.A, "A");
  check_finite(sys.B, "B");
  check_finite(sys.C, "C");
  check_finite(sys.D, "D");
  check_names(sys.state_names, n, "state_names", "rows of A");
  check_names(sys.input_names, m, "input_names", "columns of B");
  check_names(sys.output_names, p, "output_names", "rows of C");
}

StateSpace make_state_space(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            std::vector<std::string> state_names, std::vector<std::string> input_names) {
  StateSpace sys;
  sys.A = A;
  sys.B = B;
  sys.C = Eigen::MatrixXd::Identity(A.rows(), A.rows());
  sys.D = Eigen::MatrixXd::Zero(A.rows(), B.cols());
  sys.state_names = generated(std::move(state_names), "x", A.rows());
  sys.input_names = generated(std::move(input_names), "u", B.cols());
  sys.output_names = sys.state_names;
  validate(sys);
  return sys;
}

StateSpace make_state_space(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                            const Eigen::MatrixXd& D, std::vector<std::string> state_names,
                            std::vector<std::string> input_names, std::vector<std::string> output_names) {
  StateSpace sys{A, B, C, D, generated(std::move(state_names), "x", A.rows()),
                 generated(std::move(input_names), "u", B.cols()),
                 generated(std::move(output_names), "y", C.rows())};
  validate(sys);
  return sys;
}

Eigen::VectorXcd poles(const StateSpace& sys) {
  validate(sys);
  Eigen::EigenSolver<Eigen::MatrixXd> es(sys.A, /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) throw std::runtime_error("StateSpace poles: eigenvalue iteration failed");
  Eigen::VectorXcd p = es.eigenvalues();
  std::sort(p.data(), p.data() + p.size(), [](const std::complex<double>& a, const std::complex<double>& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return p;
}

Eigen::Index state_index(const StateSpace& sys, const std::string& name) {
  return find_name(sys.state_names, name, "state");
}
Eigen::Index input_index(const StateSpace& sys, const std::string& name) {
  return find_name(sys.input_names, name, "input");
}
Eigen::Index output_index(const StateSpace& sys, const std::string& name) {
  return find_name(sys.output_names, name, "output");
}

StateSpace selected(const StateSpace& sys, const std::vector<std::string>& states,
                    const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
  validate(sys);
  if (states.empty()) throw std::invalid_argument("StateSpace::selected: no states requested");
  const auto s = find_all(sys.state_names, states, "state");
  const auto i = find_all(sys.input_names, inputs, "input");
  const auto o = find_all(sys.output_names, outputs, "output");
  StateSpace sub;
  sub.A = sys.A(s, s);
  sub.B = sys.B(s, i);
  sub.C = sys.C(o, s);
  sub.D = sys.D(o, i);
  sub.state_names = states;
  sub.input_names = inputs;
  sub.output_names = outputs;
  validate(sub);
  return sub;
}

StateSpace selected(const StateSpace& sys, const std::vector<std::string>& states,
                    const std::vector<std::string>& inputs) {
  validate(sys);
  if (outputs_are_states(sys)) {
    if (states.empty()) throw std::invalid_argument("StateSpace::selected: no states requested");
    const auto s = find_all(sys.state_names, states, "state");
    const auto i = find_all(sys.input_names, inputs, "input");
    return make_state_space(sys.A(s, s), sys.B(s, i), states, inputs);
  }
  // Keep the outputs that do not see any dropped state or input.
  std::vector<bool> keep_state(sys.state_names.size(), false), keep_input(sys.input_names.size(), false);
  for (const Eigen::Index k : find_all(sys.state_names, states, "state")) keep_state[k] = true;
  for (const Eigen::Index k : find_all(sys.input_names, inputs, "input")) keep_input[k] = true;
  std::vector<std::string> outputs;
  for (Eigen::Index r = 0; r < sys.num_outputs(); ++r) {
    bool ok = true;
    for (Eigen::Index c = 0; c < sys.num_states(); ++c) ok = ok && (keep_state[c] || sys.C(r, c) == 0.0);
    for (Eigen::Index c = 0; c < sys.num_inputs(); ++c) ok = ok && (keep_input[c] || sys.D(r, c) == 0.0);
    if (ok) outputs.push_back(sys.output_names[r]);
  }
  return selected(sys, states, inputs, outputs);
}

}  // namespace control
