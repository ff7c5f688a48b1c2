#include "control/localization/localization_flight_controller.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "aero/atmosphere.h"
#include "aero/linearize.h"
#include "aero/rotation.h"
#include "control/localization/control_moments.h"
#include "control/localization/euler_kinematics.h"
#include "control/localization/parameter_design.h"

namespace control::localization {

namespace {

constexpr std::size_t kMaxTrace = 1000000;

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream o;
  o << "(" << v(0) << ", " << v(1) << ", " << v(2) << ")";
  return o.str();
}

}  // namespace

LocalizationFlightController::LocalizationFlightController(FlightControllerConfig config, double period_s)
    : c_(std::move(config)),
      ctl_(c_.law, c_.mu_s, c_.d, period_s > 0.0 ? period_s : 1.0, FilterHold::Linear, c_.signals),
      period_s_(period_s),
      k_(c_.params),
      schedule_(SetpointScheduleConfig{c_.trim_angles_rad, c_.setpoints, c_.heading, c_.law.desired.phi,
                                       c_.turn_V_ref_m_s, c_.params.g_m_s2}),
      noise_(c_.noise.seed) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw std::invalid_argument("localization controller: period_s must be finite and > 0");
  }
  if (c_.exact && c_.model == nullptr) {
    throw std::invalid_argument("localization controller: derivatives 'exact' needs the aircraft's model");
  }
  if (!c_.noise.sigma_rad.allFinite() || (c_.noise.sigma_rad.array() < 0.0).any()) {
    throw std::invalid_argument("localization controller: measurement noise sigma must be finite and >= 0");
  }
  if (!std::isfinite(c_.control_derivative_factor) || c_.control_derivative_factor <= 0.0) {
    throw std::invalid_argument("localization controller: control_derivative_factor must be finite and > 0");
  }
}

aero::Controls LocalizationFlightController::update(double t_s, const SignalFrame& z, const aero::Controls& xi) {
  Eigen::VectorXd x = z.x;  // the state as the controller sees it
  if (c_.noise.any()) {
    for (int i = 0; i < 3; ++i) {
      const double n = noise_.next();  // drawn for every angle and sample: the sequence does not depend on sigma
      x(6 + i) += c_.noise.sigma_rad(i) * n;
    }
  }
  const Eigen::Vector3d angles(x(6), x(7), x(8));
  const Eigen::Vector3d x0 = schedule_.advance(t_s);
  const double u = z.airspeed_m_s * std::cos(z.alpha_rad) * std::cos(z.beta_rad);
  LawOutput out;
  LocalizationTraceSample tr;
  try {
    double rho = 0.0;
    if (c_.law.scheduling == GainScheduling::DynamicPressure) rho = aero::isa1976(-z.x(11)).rho_kg_m3;
    if (c_.exact) {
      const aero::RigidBodyState s = aero::state_from_euler(x);
      EulerAffineForm af = euler_affine_form(*c_.model, k_, s, xi.thrust_N);
      af.B *= c_.control_derivative_factor;
      LawInputs li;
      li.angles_rad = angles;
      li.rates_rad_s = af.rates_rad_s;
      li.setpoints_rad = x0;
      li.u_m_s = u;
      li.alpha_rad = z.alpha_rad;
      li.beta_rad = z.beta_rad;
      li.V_m_s = z.airspeed_m_s;
      li.rho_kg_m3 = rho;
      out = ctl_.law().evaluate_ideal(li, af.f, af.B);
      tr.rates_rad_s = af.rates_rad_s;
      tr.accelerations_rad_s2 = af.f + af.B * out.delta_rad;
    } else {
      LocalizationController::StepInputs si;
      si.angles_rad = angles;
      si.setpoints_rad = x0;
      si.u_m_s = u;
      si.alpha_rad = z.alpha_rad;
      si.beta_rad = z.beta_rad;
      si.V_m_s = z.airspeed_m_s;
      si.rho_kg_m3 = rho;
      out = ctl_.step(period_s_, si);
      for (int i = 0; i < 3; ++i) {
        tr.rates_rad_s(i) = ctl_.estimates()[static_cast<std::size_t>(i)].x_dot;
        tr.accelerations_rad_s2(i) = ctl_.estimates()[static_cast<std::size_t>(i)].x_ddot;
      }
    }
  } catch (const std::exception& e) {  // domain_error of the law, out_of_range of the atmosphere, ...
    std::ostringstream o;
    o << "localization controller at t = " << t_s << " s: " << e.what();
    throw std::runtime_error(o.str());
  }
  if (trace_.size() < kMaxTrace) {
    tr.t_s = t_s;
    tr.angles_rad = angles;
    tr.setpoints_rad = x0;
    tr.F = out.F;
    tr.delta_rad = out.delta_rad;
    tr.saturated = out.saturated;
    trace_.push_back(tr);
  }
  aero::Controls c = out.controls;
  c.thrust_N = xi.thrust_N;
  return c;
}

std::string LocalizationFlightController::describe() const {
  const LocalizationLawConfig& l = c_.law;
  std::ostringstream o;
  o << "localization (" << (c_.exact ? "exact derivatives (40)" : "filters (37)") << ", F of "
    << (c_.signals == FilteredSignals::Paper ? "paper" : "consistent") << " signals, K1 "
    << (l.scheduling == GainScheduling::PaperSpeedSquared ? "k u^-2 kbar" : "k rho_d/(rho V^2) kbar") << ") at "
    << 1.0 / period_s_ << " Hz: tau = " << vec({l.desired.theta.tau_s, l.desired.phi.tau_s, l.desired.psi.tau_s})
    << " s, a = " << vec({l.desired.theta.a, l.desired.phi.a, l.desired.psi.a}) << ", mu = " << vec(c_.mu_s)
    << " s, d = " << vec(c_.d) << ", k = " << l.k << ", kbar = " << vec(l.kbar) << ", "
    << c_.setpoints.size() << " setpoint entries"
    << (c_.heading == aero::LocalizationHeadingSetpoint::CoordinatedTurn ? ", heading: coordinated turn" : "");
  if (c_.model_error.any()) {
    o << ", model error (mass " << c_.model_error.mass << ", inertia " << c_.model_error.inertia
      << ", control derivatives " << c_.model_error.control_derivatives << ")";
  }
  if (c_.noise.any()) o << ", angle noise sigma = " << vec(c_.noise.sigma_rad) << " rad (seed " << c_.noise.seed << ")";
  return o.str();
}

std::unique_ptr<LocalizationFlightController> make_localization_controller(const aero::ControllerSpec& spec,
                                                                           const ControllerContext& ctx,
                                                                           double period_s) {
  const aero::LocalizationSpec& s = spec.localization;
  if (ctx.model == nullptr) throw std::invalid_argument(spec.where + ": no aero model for the localization controller");
  const aero::RigidBodyConstants k(ctx.params);
  FlightControllerConfig c;
  LocalizationLawConfig& l = c.law;
  try {
    const aero::AeroInputs in0 = aero::make_aero_inputs(ctx.trim.state, ctx.trim.controls, ctx.params);
    const Eigen::Matrix3d SLB1_B = control_moment_per_dynamic_pressure(
        control_moment_derivatives_fd(*ctx.model, in0), in0.rho_kg_m3, in0.air.V_m_s);
    l.moment_axes = s.moment_axes == aero::LocalizationMomentAxes::Body
                        ? MomentAxes::Body
                        : (s.moment_axes == aero::LocalizationMomentAxes::Stability ? MomentAxes::Stability
                                                                                    : MomentAxes::Wind);
    l.SLB1 = moment_rotation_to_body(l.moment_axes, in0.air.alpha_rad, in0.air.beta_rad).transpose() * SLB1_B;
    l.J_B = ctx.params.mass.inertia_B();
    l.limits = ctx.limits;
    l.thrust_N = ctx.trim.controls.thrust_N;
    l.feedforward_rad = s.trim_feedforward ? Eigen::Vector3d(ctx.trim.controls.delta_e_rad,
                                                             ctx.trim.controls.delta_a_rad,
                                                             ctx.trim.controls.delta_r_rad)
                                           : Eigen::Vector3d::Zero();
    l.scheduling = s.scheduling == aero::LocalizationScheduling::Paper ? GainScheduling::PaperSpeedSquared
                                                                       : GainScheduling::DynamicPressure;
    l.rho_design_kg_m3 = in0.rho_kg_m3;
    l.desired.theta = {s.tau_s(0), s.a(0)};
    l.desired.phi = {s.tau_s(1), s.a(1)};
    l.desired.psi = {s.tau_s(2), s.a(2)};
    if (s.from_requirements) {
      if (!ctx.trimmed) {
        throw std::invalid_argument("the requirements are designed at a trim; the aircraft starts from an explicit "
                                    "state (fix: start it with 'initial: {trim: ...}' or give 'parameters:')");
      }
      DesignRequirements req;
      req.tau_s = s.tau_s;
      req.a = s.a;
      req.d0 = s.d0;
      req.delta_s_max_rad = s.steady_error_max_rad;
      req.transient_fraction = s.transient_fraction;
      req.step_rad = s.step_rad;
      req.mu_fraction = s.mu_fraction;
      req.k = s.k_fixed;
      req.feedforward_rad = l.feedforward_rad;
      const ParameterDesign d = design_parameters(req, *ctx.model, k, {ctx.trim}, ctx.limits);
      l.k = d.k;
      l.kbar = d.kbar;
      c.mu_s = Eigen::Vector3d::Constant(d.mu_s);
      c.d = d.d;
      c.design_text = d.explanation;
    } else {
      l.k = s.k;
      l.kbar = s.kbar;
      c.mu_s = s.mu_s;
      c.d = s.d;
    }
    c.signals = s.filtered_signals == aero::LocalizationSignals::Paper ? FilteredSignals::Paper
                                                                      : FilteredSignals::Consistent;
    c.exact = s.derivatives == aero::LocalizationDerivatives::Exact;
    c.model = ctx.model;
    c.params = ctx.params;
    c.trim_angles_rad = paper_order(aero::euler_from_quaternion(ctx.trim.state.q_NB));
    c.setpoints = s.setpoints;
    c.heading = s.heading_setpoint;
    c.turn_V_ref_m_s = in0.air.V_m_s;
    c.noise = s.measurement_noise;
    // What the controller believes (applied after the design, which used the true model).
    const aero::LocalizationModelError& me = s.model_error;
    if (!(me.mass > 0.0) || !(me.inertia > 0.0) || !(me.control_derivatives > 0.0) || !std::isfinite(me.mass) ||
        !std::isfinite(me.inertia) || !std::isfinite(me.control_derivatives)) {
      throw std::invalid_argument("model_error factors must be finite and > 0");
    }
    c.model_error = me;
    l.J_B *= me.inertia;
    l.SLB1 *= me.control_derivatives;
    c.control_derivative_factor = me.control_derivatives;
    c.params.mass.mass_kg *= me.mass;
    c.params.mass.Ixx_kg_m2 *= me.inertia;
    c.params.mass.Iyy_kg_m2 *= me.inertia;
    c.params.mass.Izz_kg_m2 *= me.inertia;
    c.params.mass.Ixz_kg_m2 *= me.inertia;
    return std::make_unique<LocalizationFlightController>(std::move(c), period_s);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(spec.where + ": " + e.what());
  } catch (const std::domain_error& e) {
    throw std::invalid_argument(spec.where + ": " + e.what());
  }
}

}  // namespace control::localization
