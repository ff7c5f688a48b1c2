#include "aero/eigen_dense.h"

#include "aero/polynomial.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace aero {

Polynomial::Polynomial(std::initializer_list<double> coefficients_highest_first)
    : coefficients(static_cast<Eigen::Index>(coefficients_highest_first.size())) {
  Eigen::Index i = 0;
  for (double c : coefficients_highest_first) coefficients(i++) = c;
}

int Polynomial::degree() const {
  for (Eigen::Index i = 0; i < coefficients.size(); ++i)
    if (coefficients(i) != 0.0) return static_cast<int>(coefficients.size() - 1 - i);
  return -1;
}

double Polynomial::coefficient_of_power(int k) const {
  const Eigen::Index n = coefficients.size();
  if (k < 0 || k >= n) return 0.0;
  return coefficients(n - 1 - k);
}

double Polynomial::operator()(double s) const {
  double acc = 0.0;
  for (Eigen::Index i = 0; i < coefficients.size(); ++i) acc = acc * s + coefficients(i);
  return acc;
}

std::complex<double> Polynomial::operator()(std::complex<double> s) const {
  std::complex<double> acc = 0.0;
  for (Eigen::Index i = 0; i < coefficients.size(); ++i) acc = acc * s + coefficients(i);
  return acc;
}

Polynomial trim_leading_zeros(const Polynomial& p, double rel_tol) {
  const Eigen::Index n = p.coefficients.size();
  const double scale = n > 0 ? p.coefficients.cwiseAbs().maxCoeff() : 0.0;
  Eigen::Index first = 0;
  while (first < n && (p.coefficients(first) == 0.0 ||
                       std::abs(p.coefficients(first)) <= rel_tol * scale))
    ++first;
  return Polynomial(Eigen::VectorXd(p.coefficients.tail(n - first)));
}

namespace {

// Right-aligned sum: coefficient vectors are aligned at the constant term.
Polynomial add_scaled(const Polynomial& a, const Polynomial& b, double kb) {
  const Eigen::Index na = a.coefficients.size(), nb = b.coefficients.size();
  const Eigen::Index n = std::max(na, nb);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
  c.tail(na) += a.coefficients;
  c.tail(nb) += kb * b.coefficients;
  return Polynomial(std::move(c));
}

}  // namespace

Polynomial operator+(const Polynomial& a, const Polynomial& b) { return add_scaled(a, b, 1.0); }
Polynomial operator-(const Polynomial& a, const Polynomial& b) { return add_scaled(a, b, -1.0); }

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
  const Eigen::Index na = a.coefficients.size(), nb = b.coefficients.size();
  if (na == 0 || nb == 0) return Polynomial();
  Eigen::VectorXd c = Eigen::VectorXd::Zero(na + nb - 1);
  for (Eigen::Index i = 0; i < na; ++i)
    for (Eigen::Index j = 0; j < nb; ++j) c(i + j) += a.coefficients(i) * b.coefficients(j);
  return Polynomial(std::move(c));
}

Polynomial operator*(double k, const Polynomial& p) { return Polynomial(Eigen::VectorXd(k * p.coefficients)); }

Polynomial derivative(const Polynomial& p) {
  const Eigen::Index n = p.coefficients.size();  // stored degree n - 1
  if (n <= 1) return Polynomial();
  Eigen::VectorXd c(n - 1);
  for (Eigen::Index i = 0; i < n - 1; ++i)
    c(i) = static_cast<double>(n - 1 - i) * p.coefficients(i);
  return Polynomial(std::move(c));
}

Polynomial from_roots(const Eigen::VectorXcd& roots_in, double pair_rel_tol) {
  const Eigen::Index n = roots_in.size();
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  Polynomial p{1.0};
  for (Eigen::Index i = 0; i < n; ++i) {
    if (used[static_cast<std::size_t>(i)]) continue;
    const std::complex<double> r = roots_in(i);
    if (!std::isfinite(r.real()) || !std::isfinite(r.imag()))
      throw std::invalid_argument("from_roots: root " + std::to_string(i) + " is not finite");
    used[static_cast<std::size_t>(i)] = true;
    const double tol = pair_rel_tol * std::max(1.0, std::abs(r));
    if (std::abs(r.imag()) <= tol) {
      p = p * Polynomial{1.0, -r.real()};
      continue;
    }
    Eigen::Index best = -1;
    double best_dist = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (used[static_cast<std::size_t>(j)]) continue;
      const double d = std::abs(roots_in(j) - std::conj(r));
      if (best < 0 || d < best_dist) { best = j; best_dist = d; }
    }
    if (best < 0 || best_dist > tol)
      throw std::invalid_argument("from_roots: complex root " + std::to_string(i) + " (" +
                                  std::to_string(r.real()) + (r.imag() < 0 ? " - " : " + ") +
                                  std::to_string(std::abs(r.imag())) +
                                  "i) has no conjugate partner; real polynomials need conjugate pairs");
    used[static_cast<std::size_t>(best)] = true;
    const std::complex<double> m = 0.5 * (r + std::conj(roots_in(best)));
    p = p * Polynomial{1.0, -2.0 * m.real(), std::norm(m)};
  }
  return p;
}

namespace {

void require_square_finite(const Eigen::MatrixXd& A, const char* who) {
  if (A.rows() != A.cols())
    throw std::invalid_argument(std::string(who) + ": matrix must be square, got " +
                                std::to_string(A.rows()) + " x " + std::to_string(A.cols()));
  if (!A.allFinite()) throw std::invalid_argument(std::string(who) + ": matrix has NaN or infinite entries");
}

}  // namespace

CharacteristicPolynomialWithScale characteristic_polynomial_with_scale(
    const Eigen::MatrixXd& A, const CharacteristicPolynomialOptions& options) {
  require_square_finite(A, "characteristic_polynomial");
  const Eigen::Index n = A.rows();

  // 1. Structural deflation of exactly zero rows / columns.
  std::vector<Eigen::Index> keep(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) keep[static_cast<std::size_t>(i)] = i;
  int zero_roots = 0;
  for (bool removed = true; removed && !keep.empty();) {
    removed = false;
    for (std::size_t a = 0; a < keep.size(); ++a) {
      const Eigen::Index j = keep[a];
      bool col_zero = true, row_zero = true;
      for (Eigen::Index i : keep) {
        col_zero = col_zero && A(i, j) == 0.0;
        row_zero = row_zero && A(j, i) == 0.0;
      }
      if (col_zero || row_zero) {
        keep.erase(keep.begin() + static_cast<std::ptrdiff_t>(a));
        ++zero_roots;
        removed = true;
        break;
      }
    }
  }
  const auto r = static_cast<Eigen::Index>(keep.size());
  Eigen::MatrixXd M(r, r);
  for (Eigen::Index i = 0; i < r; ++i)
    for (Eigen::Index j = 0; j < r; ++j)
      M(i, j) = A(keep[static_cast<std::size_t>(i)], keep[static_cast<std::size_t>(j)]);

  Polynomial p{1.0}, mag{1.0};
  if (r > 0) {
    // 2. Real Schur form, one factor per diagonal block.
    Eigen::RealSchur<Eigen::MatrixXd> schur(M, /*computeU=*/false);
    if (schur.info() != Eigen::Success)
      throw std::runtime_error("characteristic_polynomial: real Schur iteration did not converge");
    const Eigen::MatrixXd& T = schur.matrixT();
    const double zero_bound = options.zero_eigenvalue_rel_tol * A.norm();
    for (Eigen::Index i = 0; i < r;) {
      if (i + 1 < r && T(i + 1, i) != 0.0) {
        double tr = T(i, i) + T(i + 1, i + 1);
        double det = T(i, i) * T(i + 1, i + 1) - T(i, i + 1) * T(i + 1, i);
        if (std::abs(tr) <= zero_bound && std::sqrt(std::abs(det)) <= zero_bound) tr = det = 0.0;
        p = p * Polynomial{1.0, -tr, det};
        const double modulus = std::sqrt(std::abs(det));  // |lambda| of the pair (det > 0 for a complex pair)
        mag = mag * Polynomial{1.0, 2.0 * modulus, modulus * modulus};
        i += 2;
      } else {
        double t = T(i, i);
        if (std::abs(t) <= zero_bound) t = 0.0;
        p = p * Polynomial{1.0, -t};
        mag = mag * Polynomial{1.0, std::abs(t)};
        i += 1;
      }
    }
  }
  // 3. Exact zero roots from the deflation: multiply by s^zero_roots.
  if (zero_roots > 0) {
    const Eigen::Index m = p.coefficients.size();
    Eigen::VectorXd c = Eigen::VectorXd::Zero(m + zero_roots), cm = Eigen::VectorXd::Zero(m + zero_roots);
    c.head(m) = p.coefficients;
    cm.head(m) = mag.coefficients;
    p = Polynomial(std::move(c));
    mag = Polynomial(std::move(cm));
  }
  return {p, mag};
}

Polynomial characteristic_polynomial(const Eigen::MatrixXd& A,
                                     const CharacteristicPolynomialOptions& options) {
  return characteristic_polynomial_with_scale(A, options).polynomial;
}

namespace {

// Parlett-Reinsch balancing (as LAPACK xGEBAL without permutations, Numerical
// Recipes "balanc"): D^-1 M D with D a diagonal of powers of 2, so the scaling
// itself makes no rounding error.
void balance(Eigen::MatrixXd& M) {
  constexpr double radix = 2.0, sqrdx = radix * radix;
  const Eigen::Index n = M.rows();
  for (bool done = false; !done;) {
    done = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::abs(M(j, i));
        r += std::abs(M(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      double g = r / radix, f = 1.0;
      const double s = c + r;
      while (c < g) { f *= radix; c *= sqrdx; }
      g = r * radix;
      while (c > g) { f /= radix; c /= sqrdx; }
      if ((c + r) / f < 0.95 * s) {
        done = false;
        M.row(i) /= f;
        M.col(i) *= f;
      }
    }
  }
}

}  // namespace

Eigen::VectorXcd roots(const Polynomial& p_in) {
  if (!p_in.coefficients.allFinite()) throw std::invalid_argument("roots: coefficients must be finite");
  const Polynomial p = trim_leading_zeros(p_in);
  const Eigen::Index len = p.coefficients.size();
  if (len == 0) throw std::invalid_argument("roots: the zero polynomial has no well-defined roots");
  Eigen::Index trailing = 0;
  while (trailing < len - 1 && p.coefficients(len - 1 - trailing) == 0.0) ++trailing;
  const Eigen::Index d = len - 1;       // degree
  const Eigen::Index m = d - trailing;  // degree of the part with non-zero constant term
  Eigen::VectorXcd out = Eigen::VectorXcd::Zero(d);
  if (m > 0) {
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(m, m);
    const double lead = p.coefficients(0);
    for (Eigen::Index j = 0; j < m; ++j) C(0, j) = -p.coefficients(j + 1) / lead;
    for (Eigen::Index i = 1; i < m; ++i) C(i, i - 1) = 1.0;
    balance(C);
    Eigen::EigenSolver<Eigen::MatrixXd> es(C, /*computeEigenvectors=*/false);
    if (es.info() != Eigen::Success) throw std::runtime_error("roots: companion eigenvalue iteration did not converge");
    out.head(m) = es.eigenvalues();
  }
  return out;
}

}  // namespace aero
