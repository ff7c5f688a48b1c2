// Rate- and position-limited first-order actuators; equations in actuator.h.
#include "aero/actuator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace aero {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

[[noreturn]] void fail(const std::string& channel, const std::string& what) {
  throw std::invalid_argument("actuator '" + channel + "': " + what);
}

void check_position(const ActuatorParams& p, const std::string& channel, double x, const char* what) {
  if (!std::isfinite(x)) fail(channel, std::string(what) + " " + number(x) + " is not finite");
  if (x < p.min || x > p.max)
    fail(channel, std::string(what) + " " + number(x) + " is outside the limits [" + number(p.min) + ", " +
                      number(p.max) + "]");
}

[[noreturn, gnu::cold, gnu::noinline]] void fail_command(const std::string& channel, double u) {
  fail(channel, "command " + number(u) + " is not finite (a diverged controller?)");
}

inline void check_command(const std::string& channel, double u) {
  if (!std::isfinite(u)) fail_command(channel, u);
}

void check_dt(const std::string& channel, double dt_s) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s))
    fail(channel, "time step dt_s = " + number(dt_s) + " must be finite and >= 0");
}

/// Exact solution of dx/dt = sat_r((u - x)/tau) after dt (no position limit);
/// em1 = expm1(-dt / tau) (unused for tau = 0).
[[gnu::always_inline]] inline double exact_step(double x, double u, double tau, double r, double dt, double em1) {
  const double e = u - x;
  if (e == 0.0) return x;
  const double sign = e > 0.0 ? 1.0 : -1.0;
  if (tau == 0.0) return x + std::clamp(e, -r * dt, r * dt);  // r = inf: x + e = u
  const double band = r * tau;                                // |u - x| at which the ramp ends (inf if r = inf)
  if (std::fabs(e) <= band) return x - e * em1;  // = u + (x - u) e^{-dt/tau}
  const double t1 = (std::fabs(e) - band) / r;                      // duration of the ramp
  if (dt <= t1) return x + sign * r * dt;
  return u - sign * band * std::exp(-(dt - t1) / tau);
}

/// Exact lag step from x, change clamped to +-r dt (JSBSim FGActuator's rate limiter).
[[gnu::always_inline]] inline double clamped_step(double x, double u, double tau, double r, double dt, double em1) {
  const double e = u - x;
  const double lag_change = tau == 0.0 ? e : -e * em1;
  return x + std::clamp(lag_change, -r * dt, r * dt);
}

}  // namespace

void validate_actuator_params(const ActuatorParams& p, const std::string& channel) {
  if (std::isnan(p.lag_s) || p.lag_s < 0.0 || std::isinf(p.lag_s))
    fail(channel, "lag_s = " + number(p.lag_s) + " must be finite and >= 0");
  if (std::isnan(p.min)) fail(channel, "min is NaN");
  if (std::isnan(p.max)) fail(channel, "max is NaN");
  if (p.min > p.max) fail(channel, "min (" + number(p.min) + ") > max (" + number(p.max) + ")");
  if (p.min == kInf || p.max == -kInf)
    fail(channel, "limits [" + number(p.min) + ", " + number(p.max) + "] leave no finite position");
  if (std::isnan(p.rate_per_s) || p.rate_per_s <= 0.0)
    fail(channel, "rate_per_s = " + number(p.rate_per_s) + " must be > 0 (inf = no rate limit)");
  if (p.rate_model != RateLimitModel::ExactContinuous && p.rate_model != RateLimitModel::ClampStepChange)
    fail(channel, "unknown rate_model");
}

ActuatorParams actuator_params(const SurfaceLimits& limits, double lag_s, RateLimitModel model) {
  ActuatorParams p;
  p.lag_s = lag_s;
  p.min = limits.min_rad;
  p.max = limits.max_rad;
  p.rate_per_s = limits.rate_rad_s;
  p.rate_model = model;
  return p;
}

Actuator::Actuator(const ActuatorParams& params, double initial, std::string channel)
    : p_(params), channel_(std::move(channel)) {
  validate_actuator_params(p_, channel_);
  check_position(p_, channel_, initial, "initial position");
  x_ = initial;
}

void Actuator::reset(double position) {
  check_position(p_, channel_, position, "reset position");
  x_ = position;
}

double Actuator::step(double command, double dt_s) {
  check_command(channel_, command);
  check_dt(channel_, dt_s);
  return step_checked(command, dt_s);
}

[[gnu::always_inline]] inline double Actuator::step_checked(double command, double dt_s) {
  if (dt_s == 0.0) return x_;
  if (dt_s != decay_dt_s_) {  // the same value every step of a run: computed once
    decay_expm1_ = p_.lag_s > 0.0 ? std::expm1(-dt_s / p_.lag_s) : 0.0;
    decay_dt_s_ = dt_s;
  }
  const double x = p_.rate_model == RateLimitModel::ExactContinuous
                       ? exact_step(x_, command, p_.lag_s, p_.rate_per_s, dt_s, decay_expm1_)
                       : clamped_step(x_, command, p_.lag_s, p_.rate_per_s, dt_s, decay_expm1_);
  x_ = std::clamp(x, p_.min, p_.max);
  return x_;
}

ActuatorSet::ActuatorSet(const ActuatorParams& elevator_params, const ActuatorParams& aileron_params,
                         const ActuatorParams& rudder_params, const ActuatorParams& thrust_params,
                         const Controls& initial)
    : elevator(elevator_params, initial.delta_e_rad, "elevator"),
      aileron(aileron_params, initial.delta_a_rad, "aileron"),
      rudder(rudder_params, initial.delta_r_rad, "rudder"),
      thrust(thrust_params, initial.thrust_N, "thrust") {}

namespace {
ActuatorParams thrust_params_of(const ThrustModel& t, double lag_s, double rate_N_s, RateLimitModel model) {
  ActuatorParams p;
  p.lag_s = lag_s;
  if (t.max_N > t.min_N) {
    p.min = t.min_N;
    p.max = t.max_N;
  }
  p.rate_per_s = rate_N_s;
  p.rate_model = model;
  return p;
}
}  // namespace

ActuatorSet::ActuatorSet(const Aircraft& aircraft, const ActuatorLags& lags, const Controls& initial,
                         double thrust_rate_N_s, RateLimitModel model)
    : ActuatorSet(actuator_params(aircraft.limits.elevator, lags.elevator_s, model),
                  actuator_params(aircraft.limits.aileron, lags.aileron_s, model),
                  actuator_params(aircraft.limits.rudder, lags.rudder_s, model),
                  thrust_params_of(aircraft.thrust, lags.thrust_s, thrust_rate_N_s, model), initial) {}

Controls ActuatorSet::step(const Controls& command, double dt_s) {
  check_command(elevator.channel(), command.delta_e_rad);
  check_command(aileron.channel(), command.delta_a_rad);
  check_command(rudder.channel(), command.delta_r_rad);
  check_command(thrust.channel(), command.thrust_N);
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s))
    throw std::invalid_argument("actuator set: time step dt_s = " + number(dt_s) + " must be finite and >= 0");
  Controls out;
  step_prechecked(command, dt_s, out);
  return out;
}

void ActuatorSet::step_prechecked(const Controls& command, double dt_s, Controls& out) {
  out.delta_e_rad = elevator.step_checked(command.delta_e_rad, dt_s);
  out.delta_a_rad = aileron.step_checked(command.delta_a_rad, dt_s);
  out.delta_r_rad = rudder.step_checked(command.delta_r_rad, dt_s);
  out.thrust_N = thrust.step_checked(command.thrust_N, dt_s);
}

Controls ActuatorSet::position() const {
  return {elevator.position(), aileron.position(), rudder.position(), thrust.position()};
}

void ActuatorSet::reset(const Controls& position) {
  check_position(elevator.params(), elevator.channel(), position.delta_e_rad, "reset position");
  check_position(aileron.params(), aileron.channel(), position.delta_a_rad, "reset position");
  check_position(rudder.params(), rudder.channel(), position.delta_r_rad, "reset position");
  check_position(thrust.params(), thrust.channel(), position.thrust_N, "reset position");
  elevator.reset(position.delta_e_rad);
  aileron.reset(position.delta_a_rad);
  rudder.reset(position.delta_r_rad);
  thrust.reset(position.thrust_N);
}

}  // namespace aero
