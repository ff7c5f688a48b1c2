// `aerobullet lqr SYSTEM.yaml [--discrete --dt S] [--json]`: the LQ regulator
// of a linear model (tools/lqr_system.h), continuous (control::lqr) or on the
// exact zero-order-hold model (control::discretize.h, control::dlqr).
#include <Eigen/Cholesky>
#include <cmath>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "control/discretize.h"
#include "control/lqr.h"
#include "tools/cli_validators.h"
#include "tools/commands.h"
#include "tools/json_io.h"
#include "tools/lqr_system.h"

namespace tools {
namespace {

/// The regulator of sys, u = -K x, for J = int (or sum) x^T Q x + u^T R u + 2 x^T N u.
/// A cross weight is removed by the standard change of input u = v - R^{-1} N^T x
/// (Kwakernaak & Sivan 1972, 3.4; Franklin, Powell & Workman 9.2): the cost
/// becomes x^T (Q - N R^{-1} N^T) x + v^T R v on x' = (A - B R^{-1} N^T) x + B v,
/// whose regulator K_bar gives K = K_bar + R^{-1} N^T, i.e. R^{-1} (B^T S + N^T)
/// (continuous) or (R + B^T S B)^{-1} (B^T S A + N^T) (discrete), with the same S.
/// The closed loop A - B K = (A - B R^{-1} N^T) - B K_bar.
control::LqrResult solve(const LqrSystem& s, const std::optional<double>& dt_s) {
  Eigen::MatrixXd A = s.A, B = s.B;
  if (dt_s) {
    try {
      const control::ZohMatrices z = control::zoh_matrices(s.A, s.B, *dt_s);
      A = z.Ad;
      B = z.Bd;
    } catch (const std::exception& e) {
      std::ostringstream m;
      m << "--dt " << std::setprecision(6) << *dt_s << ": " << e.what();
      throw std::runtime_error(m.str());
    }
  }
  std::ostringstream dt_text;
  if (dt_s) dt_text << std::setprecision(6) << *dt_s;  // 1e-300 printed as such, not 0.000000
  const std::string where = dt_s ? " (of the ZOH model sampled at dt = " + dt_text.str() + " s)" : "";
  try {
    if (!s.has_cross_weight) return dt_s ? control::dlqr(A, B, s.Q, s.R) : control::lqr(A, B, s.Q, s.R);
    const Eigen::MatrixXd Rinv_Nt = s.R.llt().solve(s.N.transpose());
    const Eigen::MatrixXd A_bar = A - B * Rinv_Nt;
    const Eigen::MatrixXd Q_bar = s.Q - s.N * Rinv_Nt;
    control::LqrResult r = dt_s ? control::dlqr(A_bar, B, 0.5 * (Q_bar + Q_bar.transpose()), s.R)
                                : control::lqr(A_bar, B, 0.5 * (Q_bar + Q_bar.transpose()), s.R);
    r.K += Rinv_Nt;
    return r;
  } catch (const std::exception& e) {
    std::string why = e.what();
    for (const char* prefix : {"solve_care: ", "solve_dare: ", "lqr: "}) {
      if (why.rfind(prefix, 0) == 0) why = why.substr(std::string(prefix).size());
    }
    // A failure of the sampled model alone is the option's, not the file's.
    if (dt_s) {
      bool continuous_ok = true;
      try {
        control::lqr(s.A, s.B, s.Q, s.R);
      } catch (const std::exception&) {
        continuous_ok = false;
      }
      if (continuous_ok) {
        throw std::runtime_error("--dt " + dt_text.str() + ": the continuous regulator exists, but " + why + where +
                                 "; a sample period this far from the plant's time scales makes the sampled model "
                                 "numerically degenerate: choose a --dt nearer them");
      }
    }
    if (why.find("stabilizable") != std::string::npos) {
      s.fail(s.plant, why + where,
             s.plant.field == "subsystem" ? "this subsystem has an uncontrollable unstable mode; choose another"
                                          : "make every unstable mode of A reachable through B");
    }
    if (why.find("orders of magnitude") != std::string::npos) {
      s.fail(s.q, why + where, "scale Q and R toward each other: only their ratio sets the gain");
    }
    if (why.find("relative residual") != std::string::npos) {
      s.fail(s.q, "no accurate Riccati solution" + where + ": " + why,
             "the equation is badly conditioned at these weights: scale each weight as 1 / (largest acceptable "
             "value)^2 (Bryson's rule), or the units (e.g. thrust in kN)");
    }
    s.fail(s.q, "no stabilizing Riccati solution" + where + ": " + why,
           "weigh in Q every state whose open-loop mode lies on the imaginary axis (unit circle), e.g. integrators");
  }
}

nlohmann::json poles_json(const Eigen::VectorXcd& p) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < p.size(); ++i) a.push_back({p(i).real(), p(i).imag()});
  return a;
}

void print_matrix(std::ostream& out, const Eigen::MatrixXd& M, const std::vector<std::string>& rows,
                  const std::vector<std::string>& cols) {
  out << std::setw(12) << "";
  for (const auto& c : cols) out << std::setw(14) << c;
  out << "\n";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    out << std::setw(12) << rows[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < M.cols(); ++j) out << std::setw(14) << std::setprecision(6) << M(i, j);
    out << "\n";
  }
}

}  // namespace

Command add_lqr_command(CLI::App& app) {
  auto* sub = app.add_subcommand("lqr", "linear-quadratic regulator u = -K x of a system file (matrices or aircraft)");
  struct Options {
    std::string system;
    bool discrete = false;
    std::optional<double> dt_s;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("system", o->system, "system file (worlds/systems/*.yaml)")->required();
  auto* discrete = sub->add_flag("--discrete", o->discrete, "discretize by zero-order hold and use the DARE (dlqr)");
  auto* dt_opt = sub->add_option("--dt", o->dt_s, "sample period [s] of the discrete regulator")->check(kPositiveNumber);
  discrete->needs(dt_opt);
  dt_opt->needs(discrete);
  sub->add_flag("--json", o->json, "print JSON instead of tables");
  return [o](std::ostream& out) {
    const LqrSystem s = load_lqr_system(o->system);
    // --discrete needs --dt (CLI11 checks both ways), so dt_s is set when discrete.
    const double dt_s = o->discrete ? o->dt_s.value_or(0.0) : 0.0;
    const control::LqrResult r = solve(s, o->discrete ? o->dt_s : std::nullopt);
    if (o->json) {
      out << nlohmann::json{{"K", matrix_json(r.K)},
                            {"S", matrix_json(r.S)},
                            {"closed_loop_poles", poles_json(r.closed_loop_poles)},
                            {"states", s.states},
                            {"inputs", s.inputs},
                            {"relative_residual", r.relative_residual},
                            {"dt_s", o->discrete ? nlohmann::json(dt_s) : nlohmann::json()}}
                 .dump(2)
          << "\n";
      return;
    }
    out << "LQR of " << o->system << ": " << s.description << "\n";
    if (o->discrete) {
      out << "discrete: zero-order hold at dt = " << dt_s << " s, u_k = -K x_k, J = sum x'Qx + u'Ru"
          << (s.has_cross_weight ? " + 2x'Nu" : "") << "\n\n";
    } else {
      out << "continuous: u = -K x, J = int x'Qx + u'Ru" << (s.has_cross_weight ? " + 2x'Nu" : "") << " dt\n\n";
    }
    out << "K (" << r.K.rows() << "x" << r.K.cols() << "):\n";
    print_matrix(out, r.K, s.inputs, s.states);
    out << "\nS (" << r.S.rows() << "x" << r.S.cols() << "), cost-to-go x'Sx:\n";
    print_matrix(out, r.S, s.states, s.states);
    out << "\nclosed-loop poles (" << (o->discrete ? "z-plane" : "s-plane, 1/s") << "):\n";
    for (Eigen::Index i = 0; i < r.closed_loop_poles.size(); ++i) {
      const auto p = r.closed_loop_poles(i);
      out << "  " << std::setprecision(6) << p.real();
      if (p.imag() != 0.0) out << (p.imag() < 0 ? " - " : " + ") << std::abs(p.imag()) << "i";
      if (o->discrete) out << "   |z| = " << std::abs(p);
      out << "\n";
    }
    out << "\nrelative residual of the Riccati equation: " << std::setprecision(3) << r.relative_residual << "\n";
  };
}

}  // namespace tools
