#include "aero/trim.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <unsupported/Eigen/NonLinearOptimization>

#include "aero/rotation.h"

namespace aero {
namespace {

constexpr int kN = 9;
enum Unknown { ALPHA = 0, BETA, PHI, THETA, DE, DA, DR, THRUST, PSIDOT };
const char* const kUnknownNames[kN] = {"alpha", "beta", "phi", "theta", "delta_e",
                                       "delta_a", "delta_r", "thrust", "psi_dot"};

struct Bound {
  bool bounded = false;
  double lo = 0, hi = 0;
  double mid() const { return 0.5 * (lo + hi); }
  double half() const { return 0.5 * (hi - lo); }
  double to_physical(double y) const { return bounded ? mid() + half() * std::sin(y) : y; }
  double to_solver(double z) const {
    if (!bounded) return z;
    return std::asin(std::clamp((z - mid()) / half(), -1.0, 1.0));
  }
};

struct TrimProblem {
  const AeroModel* model;
  const RigidBodyConstants* k;
  TrimRequest req;
  Bound bounds[kN];

  Eigen::Matrix<double, kN, 1> physical(const Eigen::VectorXd& y) const {
    Eigen::Matrix<double, kN, 1> z;
    for (int i = 0; i < kN; ++i) z(i) = bounds[i].to_physical(y(i));
    return z;
  }

  // The air-relative velocity (V, alpha, beta) in B; the state's v_B is over
  // the ground: v_B = v_air_B + R_NB^T w_N (a steady wind: trim.h).
  Eigen::Vector3d v_air_B(const Eigen::Matrix<double, kN, 1>& z) const {
    return velocity_from_air_data(req.V_m_s, z(ALPHA), z(BETA));
  }

  OperatingPoint point(const Eigen::Matrix<double, kN, 1>& z) const {
    OperatingPoint op;
    op.state.q_NB = quaternion_from_euler({z(PHI), z(THETA), req.heading_rad});
    op.state.v_B_m_s = v_air_B(z) + op.state.q_NB.conjugate() * k->params.wind_N_m_s;
    const double st = std::sin(z(THETA)), ct = std::cos(z(THETA));
    const double sp = std::sin(z(PHI)), cp = std::cos(z(PHI));
    op.state.w_B_rad_s = z(PSIDOT) * Eigen::Vector3d(-st, sp * ct, cp * ct);
    op.state.p_N_m = Eigen::Vector3d(0, 0, -req.altitude_m);
    op.controls = {z(DE), z(DA), z(DR), z(THRUST)};
    return op;
  }

  Eigen::Matrix<double, kN, 1> residual(const Eigen::Matrix<double, kN, 1>& z) const {
    const OperatingPoint op = point(z);
    const SixDofEvaluation ev = evaluate_six_dof(op.state, op.controls, *model, *k);
    const double g = k->params.g_m_s2;
    const Eigen::Vector3d v_air_N = op.state.q_NB * v_air_B(z);
    const double gamma = std::asin(std::clamp(-v_air_N.z() / req.V_m_s, -1.0, 1.0));
    // The air-relative acceleration v_air_B' = v_B' + w_B x wind_B (six_dof.h):
    // zero in steady flight through the air mass. v_B' itself is not zero in a
    // turn in wind: the wind turns in body axes as the aircraft does.
    const Eigen::Vector3d wind_B = op.state.q_NB.conjugate() * k->params.wind_N_m_s;
    Eigen::Matrix<double, kN, 1> r;
    r.segment<3>(0) = (ev.x_dot.segment<3>(7) + op.state.w_B_rad_s.cross(wind_B)) / g;
    r.segment<3>(3) = ev.x_dot.segment<3>(10);
    r(6) = gamma - req.gamma_rad;
    r(7) = z(BETA);
    if (req.mode == TrimMode::Turn && req.turn_by_bank) {
      r(8) = z(PHI) - req.bank_rad;
    } else {
      r(8) = z(PSIDOT) - (req.mode == TrimMode::Turn ? req.turn_rate_rad_s : 0.0);
    }
    return r;
  }
};

// Functor in the form Eigen's MINPACK port expects.
struct TrimFunctor {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

  const TrimProblem* problem;
  mutable int evaluations = 0;
  int inputs() const { return kN; }
  int values() const { return kN; }

  int operator()(const Eigen::VectorXd& y, Eigen::VectorXd& f) const {
    ++evaluations;
    f = problem->residual(problem->physical(y));
    return f.allFinite() ? 0 : -1;
  }
  int df(const Eigen::VectorXd& y, Eigen::MatrixXd& J) const {
    J.resize(kN, kN);
    for (int j = 0; j < kN; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(y(j)));
      Eigen::VectorXd yp = y, ym = y;
      yp(j) += h;
      ym(j) -= h;
      evaluations += 2;
      J.col(j) = (problem->residual(problem->physical(yp)) - problem->residual(problem->physical(ym))) / (2 * h);
    }
    return J.allFinite() ? 0 : -1;
  }
};

Bound surface_bound(const SurfaceLimits& s) { return {s.max_rad > s.min_rad, s.min_rad, s.max_rad}; }

std::string trim_number(double x) {
  std::ostringstream o;
  o.precision(4);
  o << x;
  return o.str();
}

}  // namespace

TrimMode parse_trim_mode(const std::string& name) {
  if (name == "level") return TrimMode::Level;
  if (name == "climb") return TrimMode::Climb;
  if (name == "turn") return TrimMode::Turn;
  throw std::invalid_argument("unknown trim mode '" + name + "' (use level, climb or turn)");
}

TrimRequest reference_trim_request(const Aircraft& aircraft) {
  TrimRequest r;
  r.mode = aircraft.reference.gamma_rad == 0.0 ? TrimMode::Level : TrimMode::Climb;
  r.V_m_s = aircraft.reference.V_m_s;
  r.altitude_m = aircraft.reference.altitude_m;
  r.gamma_rad = aircraft.reference.gamma_rad;
  return r;
}

TrimResult trim(const Aircraft& aircraft, const AeroModel& model, const SixDofParams& params,
                const TrimRequest& request_in) {
  TrimRequest req = request_in;
  if (!(std::isfinite(req.V_m_s) && req.V_m_s > 0)) {
    throw std::invalid_argument("trim: speed must be finite and > 0 m/s (got " + trim_number(req.V_m_s) + ")");
  }
  if (!std::isfinite(req.altitude_m) || !std::isfinite(req.gamma_rad) || !std::isfinite(req.turn_rate_rad_s) ||
      !std::isfinite(req.bank_rad) || !std::isfinite(req.heading_rad)) {
    throw std::invalid_argument("trim: altitude, flight-path angle, turn rate, bank and heading must be finite");
  }
  // The residuals are accelerations in g (trim.h), and a trim balances the weight.
  if (!(std::isfinite(params.g_m_s2) && params.g_m_s2 > 0)) {
    throw std::invalid_argument("trim: gravity must be finite and > 0 m/s^2 (got " + trim_number(params.g_m_s2) +
                                "): a trim balances the weight");
  }
  if (const std::string why = model.condition_outside(req.altitude_m, params.g_m_s2); !why.empty()) {
    throw std::invalid_argument("trim: " + why);
  }

  if (req.mode == TrimMode::Level) req.gamma_rad = 0.0;
  if (req.mode == TrimMode::Turn && req.turn_by_bank && std::abs(req.bank_rad) >= M_PI / 2 - 1e-3) {
    throw std::invalid_argument("trim: a steady turn needs |bank| < 90 deg (got " + trim_number(req.bank_rad * 180 / M_PI) +
                                " deg)");
  }

  const RigidBodyConstants k(params);
  TrimProblem prob{&model, &k, req, {}};
  prob.bounds[ALPHA] = {true, model.alpha_min_rad(), model.alpha_max_rad()};
  prob.bounds[DE] = surface_bound(aircraft.limits.elevator);
  prob.bounds[DA] = surface_bound(aircraft.limits.aileron);
  prob.bounds[DR] = surface_bound(aircraft.limits.rudder);
  prob.bounds[THRUST] = {aircraft.thrust.max_N > aircraft.thrust.min_N, aircraft.thrust.min_N, aircraft.thrust.max_N};

  // Initial guess: the reference alpha (inside the bounds), wings level, thrust at
  // the reference (or 10 % of the weight for a coefficient model with no reference).
  Eigen::Matrix<double, kN, 1> z0 = Eigen::Matrix<double, kN, 1>::Zero();
  z0(ALPHA) = std::clamp(aircraft.reference.alpha_rad, model.alpha_min_rad() * 0.9, model.alpha_max_rad() * 0.9);
  z0(THETA) = z0(ALPHA) + req.gamma_rad;
  z0(THRUST) = aircraft.thrust.reference_N;
  if (aircraft.coefficients && aircraft.thrust.reference_N == 0.0) z0(THRUST) = 0.1 * params.mass.mass_kg * params.g_m_s2;
  if (prob.bounds[THRUST].bounded) z0(THRUST) = std::clamp(z0(THRUST), prob.bounds[THRUST].lo, prob.bounds[THRUST].hi);
  if (req.mode == TrimMode::Turn) {
    if (req.turn_by_bank) {
      z0(PHI) = req.bank_rad;
      z0(PSIDOT) = params.g_m_s2 * std::tan(req.bank_rad) / req.V_m_s;
    } else {
      z0(PSIDOT) = req.turn_rate_rad_s;
      z0(PHI) = std::atan(req.turn_rate_rad_s * req.V_m_s / params.g_m_s2);
    }
  }
  Eigen::VectorXd y(kN);
  for (int i = 0; i < kN; ++i) y(i) = prob.bounds[i].to_solver(z0(i));

  TrimFunctor functor{&prob};
  Eigen::LevenbergMarquardt<TrimFunctor> lm(functor);
  lm.parameters.maxfev = req.max_evaluations;
  lm.parameters.ftol = 1e-14;
  lm.parameters.xtol = 1e-14;
  TrimResult res;
  try {
    lm.minimize(y);
  } catch (const std::exception& e) {
    res.converged = false;
    res.message = std::string("trim failed: the model could not be evaluated (") + e.what() + ")";
    return res;
  }

  const Eigen::Matrix<double, kN, 1> z = prob.physical(y);
  const Eigen::Matrix<double, kN, 1> r = prob.residual(z);
  res.residual = r.norm();
  res.iterations = static_cast<int>(lm.iter);
  res.evaluations = functor.evaluations;
  res.converged = std::isfinite(res.residual) && res.residual <= req.tolerance;
  // theta is unbounded, so an equilibrium can come out with the nose beyond
  // the vertical: (phi, theta, psi) = (0, pi - t, 0) is the attitude
  // (pi, t, pi), the aircraft inverted on the opposite heading (the F-4C's
  // perturbation model at 20 m/s, far outside its validity: theta 177.6 deg).
  // Steady flight of this solver's requests has cos(theta) > 0 (a climb
  // with gamma + alpha beyond 90 deg is no steady flight it offers).
  const bool reversed = res.converged && !(std::cos(z(THETA)) > 0.0);
  if (reversed) res.converged = false;
  res.alpha_rad = z(ALPHA);
  res.beta_rad = z(BETA);
  res.phi_rad = z(PHI);
  res.theta_rad = z(THETA);
  res.psi_dot_rad_s = z(PSIDOT);
  res.gamma_rad = req.gamma_rad + r(6);
  res.point = prob.point(z);
  res.controls = res.point.controls;

  for (int i = 0; i < kN; ++i) {
    const Bound& b = prob.bounds[i];
    if (!b.bounded) continue;
    const double s = (z(i) - b.mid()) / b.half();
    if (std::abs(s) > 0.999) {
      res.binding_limits.push_back(std::string(kUnknownNames[i]) + " at " + (s > 0 ? "max " : "min ") +
                                   trim_number(s > 0 ? b.hi : b.lo) + (i == THRUST ? " N" : " rad"));
    }
  }
  if (reversed) {
    res.message = "trim infeasible at V = " + trim_number(req.V_m_s) + " m/s, altitude " + trim_number(req.altitude_m) +
                  " m: the only equilibrium found has theta = " + trim_number(z(THETA) * 180.0 / M_PI) +
                  " deg (nose beyond the vertical: the aircraft " +
                  (std::cos(z(PHI)) > 0 ? "inverted on" : "flying") +
                  " the opposite heading), no steady flight of the "
                  "request; the model is likely used far from where it holds (a perturbation model far from its "
                  "reference speed)";
  } else if (res.converged) {
    res.message = "trim converged: residual " + trim_number(res.residual) + " after " + std::to_string(res.iterations) +
                  " iterations";
  } else {
    std::string limits;
    for (const auto& l : res.binding_limits) limits += (limits.empty() ? "" : ", ") + l;
    // Which equilibrium condition is furthest from holding (the residual's rows, see TrimProblem::residual).
    static const char* const kConditions[kN] = {
        "u_dot = 0 (x-force balance, in g)",      "v_dot = 0 (side-force balance, in g)",
        "w_dot = 0 (z-force balance, in g)",      "p_dot = 0 (rolling-moment balance, rad/s^2)",
        "q_dot = 0 (pitching-moment balance, rad/s^2)", "r_dot = 0 (yawing-moment balance, rad/s^2)",
        "gamma = requested flight-path angle (rad)", "beta = 0 (coordinated flight, rad)",
        "the requested bank angle or turn rate"};
    Eigen::Index worst = 0;
    if (r.allFinite()) r.cwiseAbs().maxCoeff(&worst);
    res.message = "trim infeasible at V = " + trim_number(req.V_m_s) + " m/s, altitude " + trim_number(req.altitude_m) +
                  " m: best residual " + trim_number(res.residual) + " after " + std::to_string(res.iterations) +
                  " iterations; the condition furthest from holding: " + kConditions[worst] + " off by " +
                  trim_number(r(worst)) + "; " +
                  (limits.empty() ? std::string("no limit binds (the model has no equilibrium here)")
                                  : "binding limit: " + limits);
  }
  return res;
}

}  // namespace aero
