#include "aero/routh_hurwitz.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aero {

const char* to_string(Stability s) {
  switch (s) {
    case Stability::Stable: return "stable";
    case Stability::Marginal: return "marginal";
    case Stability::Unstable: return "unstable";
  }
  return "?";
}

namespace {

Polynomial monic_of(const Polynomial& p_in, const char* who) {
  if (!p_in.coefficients.allFinite())
    throw std::invalid_argument(std::string(who) + ": coefficients must be finite");
  const Polynomial p = trim_leading_zeros(p_in);
  if (p.coefficients.size() == 0)
    throw std::invalid_argument(std::string(who) + ": the zero polynomial has no stability verdict");
  return (1.0 / p.coefficients(0)) * p;
}

Eigen::MatrixXd hurwitz_of_monic(const Polynomial& monic) {
  const int n = monic.degree();
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int idx = 2 * i - j + 1;  // H(i+1, j+1) = a_{2(i+1)-(j+1)}, 1-based
      if (idx >= 0 && idx <= n) H(i, j) = monic.coefficients(idx);
    }
  return H;
}

int sign_changes(const Eigen::VectorXd& col, Eigen::Index from) {
  int changes = 0;
  for (Eigen::Index k = from + 1; k < col.size(); ++k)
    if ((col(k) > 0) != (col(k - 1) > 0)) ++changes;
  return changes;
}

}  // namespace

Eigen::MatrixXd hurwitz_matrix(const Polynomial& p) { return hurwitz_of_monic(monic_of(p, "hurwitz_matrix")); }

Eigen::VectorXd hurwitz_determinants(const Polynomial& p) {
  const Eigen::MatrixXd H = hurwitz_matrix(p);
  Eigen::VectorXd D(H.rows());
  for (Eigen::Index k = 1; k <= H.rows(); ++k) D(k - 1) = H.topLeftCorner(k, k).fullPivLu().determinant();
  return D;
}

RouthHurwitzResult routh_hurwitz(const Polynomial& p, const RouthHurwitzOptions& opt) {
  RouthHurwitzResult res;
  res.monic = monic_of(p, "routh_hurwitz");
  const int n = res.monic.degree();
  const Eigen::VectorXd& a = res.monic.coefficients;  // a(0) = 1
  const int w = n / 2 + 1;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n + 1, w);
  for (int j = 0; j < w; ++j) {
    if (2 * j <= n) R(0, j) = a(2 * j);
    if (n >= 1 && 2 * j + 1 <= n) R(1, j) = a(2 * j + 1);
  }

  for (int k = 1; k <= n; ++k) {
    if (k >= 2) {
      const double ratio = R(k - 2, 0) / R(k - 1, 0);  // R(k-1, 0) != 0: fixed below for every row
      for (int j = 0; j < w; ++j) {
        const double t1 = j + 1 < w ? R(k - 2, j + 1) : 0.0;
        const double t2 = j + 1 < w ? ratio * R(k - 1, j + 1) : 0.0;
        double v = t1 - t2;
        if (std::abs(v) <= opt.zero_rel_tol * (std::abs(t1) + std::abs(t2))) v = 0.0;
        R(k, j) = v;
      }
    }
    const double row_max = R.row(k).cwiseAbs().maxCoeff();
    if (row_max == 0.0) {
      // Row of zeros: auxiliary polynomial from the row above, replace by its derivative.
      const int m = n - k + 1;
      Eigen::VectorXd aux = Eigen::VectorXd::Zero(m + 1);
      for (int j = 0; 2 * j <= m && j < w; ++j) aux(2 * j) = R(k - 1, j);
      for (int j = 0; j < w; ++j) {
        const int power = m - 2 * j;
        R(k, j) = power > 0 ? power * R(k - 1, j) : 0.0;
      }
      res.zero_rows.push_back(k);
      res.auxiliary_polynomials.emplace_back(aux);
      res.notes.push_back("row s^" + std::to_string(n - k) +
                          " was all zero: replaced by the derivative of the auxiliary polynomial of degree " +
                          std::to_string(m) + " from row s^" + std::to_string(m) +
                          " (roots symmetric about the origin)");
    } else if (R(k, 0) == 0.0) {
      R(k, 0) = opt.epsilon_rel * row_max;
      res.epsilon_rows.push_back(k);
      res.notes.push_back("row s^" + std::to_string(n - k) +
                          ": zero first element replaced by epsilon = " + std::to_string(R(k, 0)) +
                          " (epsilon method, limit epsilon -> 0+)");
    }
  }

  res.routh_array = R;
  res.first_column = R.col(0);
  res.rhp_roots = sign_changes(res.first_column, 0);
  if (!res.zero_rows.empty()) {
    const int k1 = res.zero_rows.front();
    const int m = n - k1 + 1;
    const int sub = sign_changes(res.first_column, k1 - 1);
    res.imaginary_axis_roots = m - 2 * sub;
    if (res.imaginary_axis_roots < 0) {  // cannot happen in exact arithmetic
      res.notes.emplace_back("inconsistent auxiliary-polynomial count (rounding): imaginary-axis count clamped to 0");
      res.imaginary_axis_roots = 0;
    }
    res.repeated_symmetric_roots = res.zero_rows.size() > 1;
    if (res.repeated_symmetric_roots)
      res.notes.emplace_back("more than one row of zeros: the auxiliary polynomial has repeated roots");
  }
  res.lhp_roots = n - res.rhp_roots - res.imaginary_axis_roots;
  res.verdict = res.rhp_roots > 0                ? Stability::Unstable
                : res.imaginary_axis_roots > 0   ? Stability::Marginal
                                                 : Stability::Stable;

  // Hurwitz determinants (theorem 5.2), an independent computation of the same test.
  const Eigen::MatrixXd H = hurwitz_of_monic(res.monic);
  res.hurwitz_determinants.resize(n);
  bool any_negative = false, any_zero = false;
  for (int k = 1; k <= n; ++k) {
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(H.topLeftCorner(k, k));
    const double D = lu.determinant();
    res.hurwitz_determinants(k - 1) = D;
    const double min_pivot = lu.matrixLU().diagonal().cwiseAbs().minCoeff();
    if (min_pivot <= opt.hurwitz_zero_rel_tol * lu.maxPivot()) any_zero = true;
    else if (D < 0) any_negative = true;
  }
  if (any_negative) res.hurwitz_verdict = Stability::Unstable;
  else if (!any_zero) res.hurwitz_verdict = Stability::Stable;
  return res;
}

RouthHurwitzResult routh_hurwitz(const Eigen::MatrixXd& A, const RouthHurwitzOptions& options) {
  return routh_hurwitz(characteristic_polynomial(A), options);
}

}  // namespace aero
