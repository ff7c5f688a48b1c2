#include "control/native_engine.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "aero/adams_bashforth_moulton.h"
#include "aero/dormand_prince.h"
#include "aero/rk4.h"

namespace control {

NativeIntegrator parse_native_integrator(const std::string& name) {
  if (name == "rk4") return NativeIntegrator::Rk4;
  if (name == "dormand_prince") return NativeIntegrator::DormandPrince;
  if (name == "abm") return NativeIntegrator::AdamsBashforthMoulton;
  throw std::invalid_argument("unknown integrator '" + name + "' (use rk4, dormand_prince or abm)");
}

std::string check_state(const aero::RigidBodyState& s, double ground_altitude_m) {
  if (!s.pack().allFinite()) {
    std::ostringstream o;
    o << "state is not finite (diverged): p_N = (" << s.p_N_m.transpose() << ") m, v_B = (" << s.v_B_m_s.transpose()
      << ") m/s, w_B = (" << s.w_B_rad_s.transpose() << ") rad/s, q_NB = (" << s.q_NB.coeffs().transpose() << ")";
    return o.str();
  }
  if (s.altitude_m() < ground_altitude_m) {
    std::ostringstream o;
    o << "ground contact: altitude " << s.altitude_m() << " m below the ground at " << ground_altitude_m << " m";
    return o.str();
  }
  return {};
}

bool begin_engine_step(FlightLog& log, AircraftChain& chain, const RunOptions& o, long k,
                       const aero::RigidBodyState& s) {
  const double t = static_cast<double>(k) * o.dt_s;
  if (o.progress && k % std::max(o.progress_every, 1L) == 0) o.progress(t);
  if (o.stop_requested && o.stop_requested()) {
    log.status = {false, log.name + ": " + kInterruptedReason, t};
    return false;
  }
  std::string bad = check_state(s, o.ground_altitude_m);
  if (bad.empty()) bad = chain.check_guards(t, s);
  log.warnings = chain.warnings();
  if (!bad.empty()) {
    log.status = {false, log.name + ": " + bad, t};
    return false;
  }
  chain.begin_step(t, o.dt_s, s);
  if (k % std::max(o.log_every, 1) == 0) {
    log.samples.push_back(make_sample(t, s, chain.deflections(), chain.constants().params));
  }
  return k < o.steps;
}

FlightLog run_native(const std::string& name, AircraftChain& chain, const aero::RigidBodyState& initial,
                     const NativeOptions& o) {
  FlightLog log{name, "native", {}, {}, {}, {}};
  log.samples.reserve(static_cast<size_t>(o.steps / std::max(o.log_every, 1) + 2));
  aero::StateVector x = initial.pack();
  auto f = [&chain](double, const aero::StateVector& y) -> aero::StateVector { return chain.derivative(y); };
  aero::AdamsBashforthMoulton4<aero::StateVector> abm(o.dt_s);
  aero::Controls previous_deflections;
  Eigen::Vector3d previous_gust = Eigen::Vector3d::Zero();

  for (long k = 0; k <= o.steps; ++k) {
    const double t = static_cast<double>(k) * o.dt_s;
    try {
      if (!begin_engine_step(log, chain, o, k, aero::RigidBodyState::unpack(x))) break;
      switch (o.integrator) {
        case NativeIntegrator::Rk4:
          x = aero::rk4_step(f, t, x, o.dt_s);
          break;
        case NativeIntegrator::DormandPrince: {
          aero::DormandPrinceOptions dpo;
          dpo.rtol = o.rtol;
          dpo.atol = o.atol;
          dpo.h_init = o.dt_s;
          aero::DormandPrince<aero::StateVector> dp(dpo);
          const auto r = dp.integrate(f, t, x, t + o.dt_s);
          if (!r.ok()) throw std::runtime_error(r.message);
          x = r.x;
          break;
        }
        case NativeIntegrator::AdamsBashforthMoulton: {
          const aero::Controls& d = chain.deflections();
          if (k == 0 || d.as_vector() != previous_deflections.as_vector() || chain.gust_B_m_s() != previous_gust) {
            abm.reset();  // the right-hand side changed: restart the multistep history
          }
          previous_deflections = d;
          previous_gust = chain.gust_B_m_s();
          x = abm.step(f, t, x);
          break;
        }
      }
      aero::normalize_quaternion(x);
    } catch (const std::exception& e) {
      log.status = {false, log.name + ": " + e.what(), t};
      break;
    }
  }
  return log;
}

}  // namespace control
