#include "aero/eigen_dense.h"

#include "aero/modes.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

namespace aero {

namespace {

enum class Group { Longitudinal, Lateral, None };

struct StateInfo {
  Group group = Group::None;
  bool velocity = false;  ///< scaled by V_ref
  bool position = false;  ///< excluded from participation
};

StateInfo info_of(const std::string& s) {
  if (s == "u" || s == "w") return {Group::Longitudinal, true, false};
  if (s == "v") return {Group::Lateral, true, false};
  if (s == "q" || s == "theta" || s == "alpha") return {Group::Longitudinal, false, false};
  if (s == "p" || s == "r" || s == "phi" || s == "psi" || s == "beta") return {Group::Lateral, false, false};
  if (s == "north" || s == "east" || s == "down") return {Group::None, false, true};
  return {};
}

std::string zero_root_label(const std::string& state) {
  if (state == "psi") return "heading";
  if (state == "down") return "altitude";
  if (state == "north" || state == "east") return "position";
  return "unlabelled";
}

struct Raw {
  Mode mode;
  bool zero = false;
  std::string deflated_state;  ///< non-empty for a structurally removed state
  std::string top_factor_state;  ///< state with the largest participation factor |l_k x_k| (empty if unknown)
};

void fill_timing(Mode& m) {
  const std::complex<double> l = m.eigenvalue;
  m.wn_rad_s = std::abs(l);
  m.oscillatory = l.imag() != 0.0;
  if (m.wn_rad_s == 0.0) {
    m.zeta = 0.0;
    return;
  }
  m.zeta = -l.real() / m.wn_rad_s;
  if (m.oscillatory) m.period_s = 2.0 * std::numbers::pi / std::abs(l.imag());
  if (l.real() < 0) m.t_half_s = std::numbers::ln2 / (-l.real());
  if (l.real() > 0) m.t_double_s = std::numbers::ln2 / l.real();
}

// Participation, dominant state, and normalisation of the vector (dominant component -> 1).
// position_scale_m = 0: positions excluded; > 0: positions measured in that unit.
void fill_participation(Mode& m, const std::vector<std::string>& names, const std::vector<StateInfo>& info,
                        double V_ref, double position_scale_m) {
  const Eigen::Index n = m.eigenvector.size();
  m.participation = Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const StateInfo& si = info[static_cast<std::size_t>(k)];
    if (si.position && position_scale_m <= 0.0) continue;
    const double scale = si.position ? position_scale_m : si.velocity ? V_ref : 1.0;
    m.participation(k) = std::abs(m.eigenvector(k)) / scale;
  }
  double sum = m.participation.sum();
  if (sum == 0.0) {  // a pure position vector: use the raw magnitudes
    m.participation = m.eigenvector.cwiseAbs();
    sum = m.participation.sum();
  }
  if (sum == 0.0) return;
  m.participation /= sum;
  Eigen::Index dom = 0;
  m.participation.maxCoeff(&dom);
  m.dominant_state = names[static_cast<std::size_t>(dom)];
  m.eigenvector /= m.eigenvector(dom);
  m.eigenvector(dom) = 1.0;
}

double weight(const Mode& m, const std::vector<StateInfo>& info, Group g) {
  double w = 0.0;
  for (std::size_t k = 0; k < info.size(); ++k)
    if (info[k].group == g) w += m.participation(static_cast<Eigen::Index>(k));
  return w;
}

double part_of(const Mode& m, const std::vector<std::string>& names, const char* state) {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == state) return m.participation(static_cast<Eigen::Index>(k));
  return 0.0;
}

// Dominant state among the lateral ones.
std::string dominant_in(const Mode& m, const std::vector<std::string>& names, const std::vector<StateInfo>& info,
                        Group g) {
  double best = -1.0;
  std::string s;
  for (std::size_t k = 0; k < names.size(); ++k)
    if (info[k].group == g && m.participation(static_cast<Eigen::Index>(k)) > best) {
      best = m.participation(static_cast<Eigen::Index>(k));
      s = names[k];
    }
  return s;
}

}  // namespace

std::vector<Mode> modal_analysis(const Eigen::MatrixXd& A, const std::vector<std::string>& names,
                                 double V_ref_m_s, const ModalOptions& opt) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || n == 0)
    throw std::invalid_argument("modal_analysis: A must be square with n >= 1, got " + std::to_string(A.rows()) +
                                " x " + std::to_string(A.cols()));
  if (!A.allFinite()) throw std::invalid_argument("modal_analysis: A has NaN or infinite entries");
  if (static_cast<Eigen::Index>(names.size()) != n)
    throw std::invalid_argument("modal_analysis: " + std::to_string(names.size()) + " state names for " +
                                std::to_string(n) + " states");
  if (std::set<std::string>(names.begin(), names.end()).size() != names.size())
    throw std::invalid_argument("modal_analysis: state names must be distinct");
  if (!(V_ref_m_s > 0.0) || !std::isfinite(V_ref_m_s))
    throw std::invalid_argument("modal_analysis: V_ref_m_s must be positive and finite, got " +
                                std::to_string(V_ref_m_s));

  std::vector<StateInfo> info;
  info.reserve(names.size());
  for (const auto& s : names) info.push_back(info_of(s));

  // Kinematic deflation: states whose column vanishes on the remaining states.
  const double thr = opt.structural_zero_rel_tol * A.cwiseAbs().maxCoeff();
  std::vector<Eigen::Index> remaining, deflated;
  for (Eigen::Index i = 0; i < n; ++i) remaining.push_back(i);
  for (bool removed = true; removed;) {
    removed = false;
    for (std::size_t a = 0; a < remaining.size(); ++a) {
      const Eigen::Index j = remaining[a];
      bool zero_col = true;
      for (Eigen::Index i : remaining) zero_col = zero_col && std::abs(A(i, j)) <= thr;
      if (zero_col) {
        deflated.push_back(j);
        remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(a));
        removed = true;
        break;
      }
    }
  }
  const auto r = static_cast<Eigen::Index>(remaining.size());
  const auto d = static_cast<Eigen::Index>(deflated.size());
  auto sub = [&A](const std::vector<Eigen::Index>& rows, const std::vector<Eigen::Index>& cols) {
    Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = 0; j < cols.size(); ++j)
        M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = A(rows[i], cols[j]);
    return M;
  };
  const Eigen::MatrixXd Arr = sub(remaining, remaining), Adr = sub(deflated, remaining),
                        Add = sub(deflated, deflated);
  const double a_norm = A.norm();

  std::vector<Raw> raw;
  for (Eigen::Index j : deflated) {
    Raw rm;
    rm.zero = true;
    rm.deflated_state = names[static_cast<std::size_t>(j)];
    rm.mode.eigenvalue = 0.0;
    rm.mode.eigenvector = Eigen::VectorXcd::Zero(n);
    rm.mode.eigenvector(j) = 1.0;
    rm.mode.generalized_eigenvector = A.col(j).cwiseAbs().maxCoeff() > thr;
    raw.push_back(rm);
  }
  if (r > 0) {
    Eigen::EigenSolver<Eigen::MatrixXd> es(Arr, /*computeEigenvectors=*/true);
    if (es.info() != Eigen::Success) throw std::runtime_error("modal_analysis: eigenvalue iteration failed");
    const Eigen::VectorXcd& lambda = es.eigenvalues();
    const Eigen::MatrixXcd V = es.eigenvectors();
    // Left eigenvectors (rows of V^-1) for the participation factors |l_k x_k|.
    // For lambda != 0 the left eigenvector vanishes on the deflated states.
    const Eigen::FullPivLU<Eigen::MatrixXcd> Vlu(V);
    const bool have_left = Vlu.isInvertible();
    const Eigen::MatrixXcd W = have_left ? Eigen::MatrixXcd(Vlu.inverse()) : Eigen::MatrixXcd();
    for (Eigen::Index i = 0; i < r; ++i) {
      if (lambda(i).imag() < 0.0) continue;  // the conjugate of a pair listed with Im > 0
      Raw rm;
      std::complex<double> l = lambda(i);
      if (have_left) {
        Eigen::Index top = 0;
        W.row(i).transpose().cwiseProduct(V.col(i)).cwiseAbs().maxCoeff(&top);
        rm.top_factor_state = names[static_cast<std::size_t>(remaining[static_cast<std::size_t>(top)])];
      }
      const Eigen::VectorXcd xr = V.col(i);
      Eigen::VectorXcd xd = Eigen::VectorXcd::Zero(d);
      rm.zero = std::abs(l) <= opt.zero_eigenvalue_tol_rad_s;
      if (d > 0) {
        const Eigen::VectorXcd rhs = Adr.cast<std::complex<double>>() * xr;
        if (rm.zero) {
          // 0 = A_dr x_r + A_dd x_d, solvable only if the zero root is not defective.
          const Eigen::MatrixXcd Addc = Add.cast<std::complex<double>>();
          xd = Addc.completeOrthogonalDecomposition().solve(-rhs);
          if ((Addc * xd + rhs).norm() > 1e-9 * a_norm * xr.norm()) {
            xd.setZero();
            rm.mode.generalized_eigenvector = true;
          }
        } else {
          const Eigen::MatrixXcd M = l * Eigen::MatrixXcd::Identity(d, d) - Add.cast<std::complex<double>>();
          xd = M.partialPivLu().solve(rhs);
        }
      }
      if (rm.zero) l = 0.0;
      rm.mode.eigenvalue = l;
      rm.mode.eigenvector = Eigen::VectorXcd::Zero(n);
      for (Eigen::Index k = 0; k < r; ++k) rm.mode.eigenvector(remaining[static_cast<std::size_t>(k)]) = xr(k);
      for (Eigen::Index k = 0; k < d; ++k) rm.mode.eigenvector(deflated[static_cast<std::size_t>(k)]) = xd(k);
      raw.push_back(rm);
    }
  }

  for (Raw& rm : raw) {
    fill_timing(rm.mode);
    // Zero roots: positions count too, in units of the distance flown at V_ref in 1 s.
    fill_participation(rm.mode, names, info, V_ref_m_s, rm.zero ? V_ref_m_s * 1.0 : 0.0);
    rm.mode.name = "unlabelled";
  }

  // Labels.
  std::vector<Raw*> long_pairs, lat_pairs, lat_real;
  for (Raw& rm : raw) {
    Mode& m = rm.mode;
    if (rm.zero) {
      m.name = zero_root_label(rm.deflated_state.empty() ? m.dominant_state : rm.deflated_state);
      continue;
    }
    if (!m.oscillatory && rm.top_factor_state == "down") {  // height mode of a density-gradient model
      m.name = "altitude";
      continue;
    }
    const double wl = weight(m, info, Group::Longitudinal), wt = weight(m, info, Group::Lateral);
    if (wl == 0.0 && wt == 0.0) continue;
    const bool longitudinal = wl >= wt;
    if (m.oscillatory) (longitudinal ? long_pairs : lat_pairs).push_back(&rm);
    else if (!longitudinal) lat_real.push_back(&rm);
  }
  auto by_wn_desc = [](const Raw* a, const Raw* b) { return a->mode.wn_rad_s > b->mode.wn_rad_s; };
  std::sort(long_pairs.begin(), long_pairs.end(), by_wn_desc);
  if (long_pairs.size() >= 2) {
    long_pairs.front()->mode.name = "short_period";
    long_pairs.back()->mode.name = "phugoid";
  } else if (long_pairs.size() == 1) {
    Mode& m = long_pairs.front()->mode;
    m.name = part_of(m, names, "u") > part_of(m, names, "w") ? "phugoid" : "short_period";
  }
  if (!lat_pairs.empty()) {
    auto yaw = [&names](const Raw* x) { return part_of(x->mode, names, "v") + part_of(x->mode, names, "r"); };
    (*std::max_element(lat_pairs.begin(), lat_pairs.end(),
                       [&yaw](const Raw* a, const Raw* b) { return yaw(a) < yaw(b); }))
        ->mode.name = "dutch_roll";
  }
  std::sort(lat_real.begin(), lat_real.end(), by_wn_desc);
  Raw* roll = nullptr;
  for (Raw* x : lat_real) {
    const std::string dom = dominant_in(x->mode, names, info, Group::Lateral);
    if (dom == "p" || dom == "phi") { roll = x; break; }  // sorted: the first is the largest |lambda|
  }
  if (roll) roll->mode.name = "roll_subsidence";
  for (auto it = lat_real.rbegin(); it != lat_real.rend(); ++it)
    if (*it != roll) { (*it)->mode.name = "spiral"; break; }

  std::vector<Mode> out;
  out.reserve(raw.size());
  for (Raw& rm : raw) out.push_back(std::move(rm.mode));
  std::stable_sort(out.begin(), out.end(), [](const Mode& a, const Mode& b) { return a.wn_rad_s > b.wn_rad_s; });
  return out;
}

const Mode* find_mode(const std::vector<Mode>& modes, std::string_view name) {
  for (const Mode& m : modes)
    if (m.name == name) return &m;
  return nullptr;
}

int count_modes(const std::vector<Mode>& modes, std::string_view name) {
  return static_cast<int>(std::count_if(modes.begin(), modes.end(), [name](const Mode& m) { return m.name == name; }));
}

}  // namespace aero
