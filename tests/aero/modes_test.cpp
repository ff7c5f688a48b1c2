// Tests of aero/modes.h.  Truth:
//  * The thesis's F-4C matrices (example 5.4, printed digits): eigenvalues from
//    an exact rational characteristic polynomial (Faddeev-LeVerrier in Python
//    fractions) and Durand-Kerner roots, computed outside this code base; the
//    factorisation (5.2) Delta = (s^2 + 2 zeta_p w_p s + w_p^2)(s^2 + 2 zeta_s w_s s + w_s^2)
//    is checked against a Faddeev-LeVerrier polynomial written here.
//  * The thesis's damping ratios zeta_s = 0.705, zeta_p = 0.0841 (section 5.2.3).
//  * Block-triangular structure: the 12-state model's eigenvalues are those of
//    its longitudinal and lateral blocks plus zeros.
//  * Closed forms for a synthetic oscillator.
#include "aero/modes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "tests/aero/faddeev_leverrier.h"
#include "tests/aero/thesis_f4c_example.h"

namespace {

using aero::Mode;

using test_support::faddeev_leverrier;

const Mode& get(const std::vector<Mode>& modes, const char* name) {
  const Mode* m = aero::find_mode(modes, name);
  if (!m) throw std::runtime_error(std::string("mode not found: ") + name);
  return *m;
}

// Every mode's vector satisfies A x = lambda x (or, when flagged generalized,
// A x lies in the span of the zero-root states: A^2 x = 0 for these models).
void expect_eigenpairs(const Eigen::MatrixXd& A, const std::vector<Mode>& modes) {
  for (const Mode& m : modes) {
    const Eigen::VectorXcd Ax = A.cast<std::complex<double>>() * m.eigenvector;
    if (m.generalized_eigenvector) {
      EXPECT_EQ(m.eigenvalue, std::complex<double>(0.0)) << m.name;
      EXPECT_LT((A.cast<std::complex<double>>() * Ax).norm(), 1e-9 * A.norm() * A.norm() * m.eigenvector.norm()) << m.name;
    } else {
      EXPECT_LT((Ax - m.eigenvalue * m.eigenvector).norm(), 1e-9 * A.norm() * m.eigenvector.norm()) << m.name;
    }
  }
}

TEST(Modes, ThesisF4cLongitudinal) {
  const Eigen::MatrixXd A = f4c::longitudinal_A();
  const auto modes = aero::modal_analysis(A, f4c::longitudinal_states(), f4c::kV0_m_s);
  ASSERT_EQ(modes.size(), 2u);
  const Mode& sp = get(modes, "short_period");
  const Mode& ph = get(modes, "phugoid");
  // Exact-rational reference (Python, see file header): lambda_sp = -0.992565640005 +- 0.996248488744 i,
  // lambda_ph = -0.0074843599953 +- 0.0797528622601 i.
  EXPECT_NEAR(sp.eigenvalue.real(), -0.992565640005, 1e-9);
  EXPECT_NEAR(sp.eigenvalue.imag(), 0.996248488744, 1e-9);
  EXPECT_NEAR(sp.wn_rad_s, 1.406306368, 1e-8);
  EXPECT_NEAR(sp.zeta, 0.705796164, 1e-8);
  EXPECT_NEAR(ph.eigenvalue.real(), -0.0074843599953, 1e-10);
  EXPECT_NEAR(ph.eigenvalue.imag(), 0.0797528622601, 1e-10);
  EXPECT_NEAR(ph.wn_rad_s, 0.08010327511, 1e-9);
  EXPECT_NEAR(ph.zeta, 0.09343388251, 1e-8);
  // Thesis 5.2.3: zeta_s = 0.705 -- the printed matrix reproduces it (0.7058,
  // +0.0008).  zeta_p = 0.0841 -- the printed matrix gives 0.0934, 0.0093
  // (11 %) higher.  Phugoid damping is the most sensitive number here (it
  // hangs on the 4-digit x_u, z_u, x_w entries); we assert what the printed
  // matrix gives and record the thesis value's distance, not force it.
  EXPECT_NEAR(sp.zeta, 0.705, 1e-3);
  EXPECT_NEAR(ph.zeta - 0.0841, 0.0093, 1e-4);
  // Well-damped short period, lightly damped phugoid (thesis 5.1.1).
  EXPECT_GT(sp.zeta, 0.5);
  EXPECT_LT(ph.zeta, 0.15);
  EXPECT_GT(sp.wn_rad_s, 10 * ph.wn_rad_s);
  // Formulas: period = 2 pi / |Im|, t_half = ln 2 / (-Re), no t_double.
  ASSERT_TRUE(ph.period_s && ph.t_half_s);
  EXPECT_NEAR(*ph.period_s, 2 * std::numbers::pi / 0.0797528622601, 1e-6);
  EXPECT_NEAR(*ph.t_half_s, std::numbers::ln2 / 0.0074843599953, 1e-5);
  EXPECT_FALSE(ph.t_double_s.has_value());
  EXPECT_TRUE(sp.oscillatory && ph.oscillatory);
  // Thesis (5.2): Delta(s) is the product of the two oscillator quadratics.
  const Eigen::VectorXd fl = faddeev_leverrier(A);
  const double ws = sp.wn_rad_s, zs = sp.zeta, wp = ph.wn_rad_s, zp = ph.zeta;
  const double q[5] = {1.0, 2 * zs * ws + 2 * zp * wp, ws * ws + wp * wp + 4 * zs * ws * zp * wp,
                       2 * zs * ws * wp * wp + 2 * zp * wp * ws * ws, ws * ws * wp * wp};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(q[k], fl(k), 1e-10) << k;
  // Participation: phugoid in u and theta, short period in w (alpha) and q.
  EXPECT_TRUE(ph.dominant_state == "theta" || ph.dominant_state == "u") << ph.dominant_state;
  EXPECT_TRUE(sp.dominant_state == "q" || sp.dominant_state == "w") << sp.dominant_state;
  EXPECT_NEAR(sp.participation.sum(), 1.0, 1e-12);
  expect_eigenpairs(A, modes);
}

TEST(Modes, ThesisF4cLateral) {
  const Eigen::MatrixXd A = f4c::lateral_A();
  const auto modes = aero::modal_analysis(A, f4c::lateral_states(), f4c::kV0_m_s);
  ASSERT_EQ(modes.size(), 4u);  // dutch roll (pair), roll, spiral, heading
  for (const char* name : {"dutch_roll", "roll_subsidence", "spiral", "heading"})
    EXPECT_EQ(aero::count_modes(modes, name), 1) << name;
  const Mode& dr = get(modes, "dutch_roll");
  const Mode& roll = get(modes, "roll_subsidence");
  const Mode& sp = get(modes, "spiral");
  const Mode& hd = get(modes, "heading");
  // Exact-rational reference (Python): -0.136362108197 +- 1.80985205781 i,
  // -0.674591057943, -0.0409847256639, 0.
  EXPECT_NEAR(dr.eigenvalue.real(), -0.136362108197, 1e-9);
  EXPECT_NEAR(dr.eigenvalue.imag(), 1.80985205781, 1e-9);
  EXPECT_NEAR(dr.wn_rad_s, 1.814981844, 1e-8);
  EXPECT_NEAR(dr.zeta, 0.07513138967, 1e-8);
  EXPECT_NEAR(roll.eigenvalue.real(), -0.674591057943, 1e-9);
  EXPECT_EQ(roll.eigenvalue.imag(), 0.0);
  EXPECT_NEAR(sp.eigenvalue.real(), -0.0409847256639, 1e-10);
  EXPECT_EQ(hd.eigenvalue, std::complex<double>(0.0));
  // Real modes: zeta = 1, no period; the zero root has nothing but wn = 0.
  EXPECT_EQ(roll.zeta, 1.0);
  EXPECT_FALSE(roll.period_s.has_value());
  EXPECT_NEAR(*roll.t_half_s, std::numbers::ln2 / 0.674591057943, 1e-8);
  EXPECT_EQ(hd.wn_rad_s, 0.0);
  EXPECT_EQ(hd.zeta, 0.0);
  EXPECT_FALSE(hd.period_s || hd.t_half_s || hd.t_double_s);
  // Heading root's vector by hand: the null vector of A is (0, 0, 0, 1.6022, -9.6783)
  // (columns phi and psi of A are parallel; phi' = p, psi' = r force p = r = 0).
  EXPECT_EQ(hd.dominant_state, "psi");
  EXPECT_NEAR(std::abs(hd.eigenvector(3) / hd.eigenvector(4) + 1.6022 / 9.6783), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(hd.eigenvector(0)) + std::abs(hd.eigenvector(1)) + std::abs(hd.eigenvector(2)), 0.0, 1e-9);
  // Roll subsidence is the fast bank mode, spiral the slow one.
  EXPECT_TRUE(roll.dominant_state == "p" || roll.dominant_state == "phi");
  EXPECT_GT(roll.wn_rad_s, 10 * sp.wn_rad_s);
  // Order: decreasing wn, zero roots last.
  EXPECT_EQ(modes.front().name, "dutch_roll");
  EXPECT_EQ(modes.back().name, "heading");
  expect_eigenpairs(A, modes);
}

TEST(Modes, UnstableSpiralKeepsItsLabel) {
  // Positive L_v (anhedral effect, p row, v column) makes the F-4C spiral divergent.
  Eigen::MatrixXd A = f4c::lateral_A();
  A(1, 0) = 0.03;
  const auto modes = aero::modal_analysis(A, f4c::lateral_states(), f4c::kV0_m_s);
  const Mode& sp = get(modes, "spiral");
  EXPECT_GT(sp.eigenvalue.real(), 0.0);
  EXPECT_EQ(sp.zeta, -1.0);
  ASSERT_TRUE(sp.t_double_s.has_value());
  EXPECT_NEAR(*sp.t_double_s, std::numbers::ln2 / sp.eigenvalue.real(), 1e-12);
  EXPECT_FALSE(sp.t_half_s.has_value());
  EXPECT_EQ(aero::count_modes(modes, "roll_subsidence"), 1);
  EXPECT_EQ(aero::count_modes(modes, "dutch_roll"), 1);
}

// 12-state model in the lead's order, assembled from the thesis's blocks plus
// the linearised navigation equations at wings-level trim (theta_e = alpha_e,
// U_e = V cos alpha, W_e = V sin alpha):
//   north' = cos(theta_e) u + sin(theta_e) w
//   east'  = v + V psi - W_e phi
//   down'  = -sin(theta_e) u + cos(theta_e) w - V theta
Eigen::MatrixXd full_model(bool cook_psi_term) {
  const Eigen::MatrixXd Al = f4c::longitudinal_A(), At = f4c::lateral_A();
  const int lon[4] = {0, 2, 4, 6}, lat[5] = {1, 3, 5, 7, 8};
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(12, 12);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) A(lon[i], lon[j]) = Al(i, j);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) A(lat[i], lat[j]) = At(i, j);
  if (!cook_psi_term) A(1, 8) = 0.0;  // v' independent of psi, as in the nonlinear 6-DOF
  const double V = f4c::kV0_m_s, th = f4c::kAlpha_rad, We = V * std::sin(th);
  A(9, 0) = std::cos(th);
  A(9, 2) = std::sin(th);
  A(10, 1) = 1.0;
  A(10, 8) = V;
  A(10, 7) = -We;
  A(11, 0) = -std::sin(th);
  A(11, 2) = std::cos(th);
  A(11, 6) = -V;
  return A;
}

const std::vector<std::string> kFull = {"u", "v", "w", "p", "q", "r", "theta", "phi", "psi", "north", "east", "down"};

TEST(Modes, FullTwelveStateModel) {
  for (bool cook : {true, false}) {
    SCOPED_TRACE(cook ? "with Cook's g sin(theta_e) psi term" : "without psi term");
    const Eigen::MatrixXd A = full_model(cook);
    const auto modes = aero::modal_analysis(A, kFull, f4c::kV0_m_s);
    for (const char* name : {"short_period", "phugoid", "dutch_roll", "roll_subsidence", "spiral", "heading", "altitude"})
      EXPECT_EQ(aero::count_modes(modes, name), 1) << name;
    EXPECT_EQ(aero::count_modes(modes, "position"), 2);
    EXPECT_EQ(aero::count_modes(modes, "unlabelled"), 0);
    // 12 roots: 3 pairs + 2 real + 4 zero.
    int roots = 0;
    for (const Mode& m : modes) roots += m.oscillatory ? 2 : 1;
    EXPECT_EQ(roots, 12);
    // Block-triangular: longitudinal modes equal the 4-state model's exactly.
    const auto lon = aero::modal_analysis(f4c::longitudinal_A(), f4c::longitudinal_states(), f4c::kV0_m_s);
    for (const char* name : {"short_period", "phugoid"})
      EXPECT_NEAR(std::abs(get(modes, name).eigenvalue - get(lon, name).eigenvalue), 0.0, 1e-12) << name;
    if (cook) {  // the lateral block is then exactly the thesis's 5-state matrix
      const auto lat = aero::modal_analysis(f4c::lateral_A(), f4c::lateral_states(), f4c::kV0_m_s);
      for (const char* name : {"dutch_roll", "roll_subsidence", "spiral"})
        EXPECT_NEAR(std::abs(get(modes, name).eigenvalue - get(lat, name).eigenvalue), 0.0, 1e-12) << name;
    }
    // Heading feeds east position (east' = V psi + ...): defective zero root.
    EXPECT_TRUE(get(modes, "heading").generalized_eigenvector);
    EXPECT_FALSE(get(modes, "altitude").generalized_eigenvector);
    for (const Mode& m : modes)
      if (m.name == "heading" || m.name == "altitude" || m.name == "position") {
        EXPECT_EQ(m.eigenvalue, std::complex<double>(0.0));
      }
    expect_eigenpairs(A, modes);
  }
}

TEST(Modes, DensityGradientHeightMode) {
  // A density gradient makes u', w', q' depend on down (entries of the size the
  // coefficient-model Jacobian of worlds/aircraft/navion.yaml shows:
  // -1.16e-4, -9.4e-4, 1.6e-5 per metre).  Down is then no kinematic zero
  // root: the longitudinal block [u w q theta down] gets a fifth, slow real
  // root -- the height mode -- labelled "altitude" by its participation factor.
  Eigen::MatrixXd A = full_model(false);
  A(0, 11) = -1.16e-4;
  A(2, 11) = -9.4e-4;
  A(4, 11) = 1.6e-5;
  const auto modes = aero::modal_analysis(A, kFull, f4c::kV0_m_s);
  for (const char* name : {"short_period", "phugoid", "dutch_roll", "roll_subsidence", "spiral", "heading", "altitude"})
    EXPECT_EQ(aero::count_modes(modes, name), 1) << name;
  EXPECT_EQ(aero::count_modes(modes, "position"), 2);
  const Mode& h = get(modes, "altitude");
  EXPECT_FALSE(h.oscillatory);
  EXPECT_GT(std::abs(h.eigenvalue), 1e-4);
  // Independent check: lambda is a root of the 5 x 5 block's characteristic
  // polynomial (Faddeev-LeVerrier, this file).
  const int idx[5] = {0, 2, 4, 6, 11};
  Eigen::MatrixXd L(5, 5);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) L(i, j) = A(idx[i], idx[j]);
  const Eigen::VectorXd c = faddeev_leverrier(L);
  double value = 0.0, scale = 0.0;
  for (int k = 0; k <= 5; ++k) {
    value = value * h.eigenvalue.real() + c(k);
    scale = scale * std::abs(h.eigenvalue.real()) + std::abs(c(k));
  }
  EXPECT_LT(std::abs(value), 1e-10 * scale);
  expect_eigenpairs(A, modes);
}

TEST(Modes, LabelsDoNotDependOnStateOrder) {
  const Eigen::MatrixXd A = full_model(false);
  std::vector<int> perm(12);
  std::iota(perm.begin(), perm.end(), 0);
  std::reverse(perm.begin(), perm.end());
  std::swap(perm[2], perm[7]);
  Eigen::MatrixXd P(12, 12);
  std::vector<std::string> names(12);
  for (int i = 0; i < 12; ++i) {
    names[static_cast<std::size_t>(i)] = kFull[static_cast<std::size_t>(perm[static_cast<std::size_t>(i)])];
    for (int j = 0; j < 12; ++j) P(i, j) = A(perm[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(j)]);
  }
  const auto a = aero::modal_analysis(A, kFull, f4c::kV0_m_s);
  const auto b = aero::modal_analysis(P, names, f4c::kV0_m_s);
  for (const char* name : {"short_period", "phugoid", "dutch_roll", "roll_subsidence", "spiral", "heading", "altitude"}) {
    ASSERT_NE(aero::find_mode(b, name), nullptr) << name;
    EXPECT_NEAR(std::abs(get(a, name).eigenvalue - get(b, name).eigenvalue), 0.0, 1e-12) << name;
    EXPECT_EQ(get(a, name).dominant_state, get(b, name).dominant_state) << name;
  }
}

TEST(Modes, OscillatorClosedForm) {
  // x'' + 2 zeta wn x' + wn^2 x = 0 with wn = 2, zeta = 0.3: lambda = -0.6 +- 2 sqrt(0.91) i.
  const double wn = 2.0, z = 0.3;
  Eigen::Matrix2d A;
  A << 0, 1, -wn * wn, -2 * z * wn;
  const auto modes = aero::modal_analysis(A, {"x", "xdot"}, 1.0);
  ASSERT_EQ(modes.size(), 1u);
  const Mode& m = modes[0];
  EXPECT_EQ(m.name, "unlabelled");  // neither longitudinal nor lateral states
  EXPECT_NEAR(m.wn_rad_s, wn, 1e-14);
  EXPECT_NEAR(m.zeta, z, 1e-14);
  EXPECT_NEAR(*m.period_s, 2 * std::numbers::pi / (wn * std::sqrt(1 - z * z)), 1e-13);
  EXPECT_NEAR(*m.t_half_s, std::numbers::ln2 / (z * wn), 1e-13);
  EXPECT_GT(m.eigenvalue.imag(), 0.0);
  // Dominant component normalised to exactly 1.
  Eigen::Index k = 0;
  m.participation.maxCoeff(&k);
  EXPECT_EQ(m.eigenvector(k), std::complex<double>(1.0));
}

TEST(Modes, Errors) {
  const Eigen::MatrixXd A = f4c::longitudinal_A();
  EXPECT_THROW(aero::modal_analysis(A, {"u", "w", "q"}, 178.0), std::invalid_argument);
  EXPECT_THROW(aero::modal_analysis(A, {"u", "w", "q", "q"}, 178.0), std::invalid_argument);
  EXPECT_THROW(aero::modal_analysis(A, f4c::longitudinal_states(), 0.0), std::invalid_argument);
  EXPECT_THROW(aero::modal_analysis(Eigen::MatrixXd(2, 3), {"a", "b"}, 1.0), std::invalid_argument);
}

}  // namespace
