#include "plugin/scenario_runner.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "aero/aero_model_factory.h"
#include "aero/coefficient_model.h"
#include "aero/rotation.h"
#include "aero/trim.h"
#include "aero/turbulence.h"
#include "control/controller_factory.h"
#include "control/linear_engine.h"
#include "control/native_engine.h"
#include "plugin/bullet_engine.h"

namespace plugin {
namespace {

// MIL-F-8785C's altitude model takes the height above ground: the chain's
// altitude (above sea level) less the ground plane's.
control::GustSource make_gust(const aero::TurbulenceSettings& t, std::uint64_t seed, double period_s,
                              double ground_altitude_m) {
  if (t.model == aero::TurbulenceModel::None) return {};
  aero::DrydenParams params;
  switch (t.spec) {
    case aero::TurbulenceSpec::Sigma: {
      aero::DrydenScales s;
      s.sigma_u_m_s = s.sigma_v_m_s = s.sigma_w_m_s = t.sigma_m_s;
      s.L_u_m = s.L_v_m = s.L_w_m = t.length_m;
      params = aero::DrydenParams::fixed_scales(s);
      break;
    }
    case aero::TurbulenceSpec::W20:
    case aero::TurbulenceSpec::Intensity: {
      const aero::TurbulenceSeverity sev = t.intensity == aero::TurbulenceIntensity::Light ? aero::TurbulenceSeverity::Light
                                           : t.intensity == aero::TurbulenceIntensity::Moderate
                                               ? aero::TurbulenceSeverity::Moderate
                                               : aero::TurbulenceSeverity::Severe;
      params = t.spec == aero::TurbulenceSpec::W20
                   ? aero::DrydenParams::mil_f_8785c(t.W20_m_s, aero::severity_exceedance(sev))
                   : aero::DrydenParams::mil_f_8785c(sev);
      break;
    }
  }
  // The gust is drawn on the scenario's step grid, t_k = k * period, and held
  // in between (zero-order hold), by the time the chain has stepped: Bullet
  // steps the chain every substep, the native and linear engines every step,
  // and all of them then fly the same gust samples (differing only through the
  // V and h at the sample instants), whatever the substep count.
  struct Sampled {
    aero::DrydenTurbulence dryden;
    double period_s;
    double elapsed_s = 0.0;
    long next_k = 0;
    Eigen::Vector3d held_B_m_s = Eigen::Vector3d::Zero();
  };
  auto g = std::make_shared<Sampled>(Sampled{aero::DrydenTurbulence(params, seed), period_s});
  return [g, ground_altitude_m](double dt, double V, double h) {
    if (g->elapsed_s >= (static_cast<double>(g->next_k) - 1e-6) * g->period_s) {
      g->held_B_m_s = g->dryden.step(g->period_s, V, h - ground_altitude_m);
      ++g->next_k;
    }
    g->elapsed_s += dt;
    return g->held_B_m_s;
  };
}

// The largest |beta| the model claims: the coefficient set's beta_max. The
// other models state no sideslip validity (AeroModel states only its alpha
// range; the perturbation model's is +-15 deg around the reference), so no check.
double beta_validity_rad(const aero::AeroModel& model, const aero::Aircraft& aircraft) {
  if (dynamic_cast<const aero::CoefficientModel*>(&model) && aircraft.coefficients) {
    return aircraft.coefficients->beta_max_rad;
  }
  return M_PI;
}

aero::ActuatorSet make_actuators(const aero::ScenarioAircraft& a, const aero::Controls& initial) {
  aero::Aircraft ac = a.aircraft;
  if (!a.actuators.use_rate_limits) {
    for (aero::SurfaceLimits* s : {&ac.limits.elevator, &ac.limits.aileron, &ac.limits.rudder}) s->rate_rad_s = 1e300;
  }
  const aero::ActuatorLags lags{a.actuators.lag_delta_e_s, a.actuators.lag_delta_a_s, a.actuators.lag_delta_r_s,
                                a.actuators.lag_thrust_s};
  return aero::ActuatorSet(ac, lags, initial);
}

/// As control::make_command_source with a SignalSource, but only the
/// controllers listed in `fed` see its signals; the others see the truth.
control::CommandSource fed_command_source(control::PilotCommand pilot,
                                          std::vector<std::shared_ptr<control::SampledController>> controllers,
                                          const std::vector<int>& fed, const Eigen::Vector3d& wind_N_m_s,
                                          control::SignalSource signals) {
  std::vector<bool> sees(controllers.size(), false);
  for (int i : fed) sees.at(static_cast<std::size_t>(i)) = true;
  return [pilot = std::move(pilot), controllers = std::move(controllers), sees, wind_N_m_s,
          signals = std::move(signals)](double t, const aero::RigidBodyState& s) {
    const control::SignalFrame truth = control::read_signals(s, wind_N_m_s);
    const control::SignalFrame seen = signals(t, s, truth);
    aero::Controls u = pilot(t);
    for (std::size_t i = 0; i < controllers.size(); ++i) u = controllers[i]->step(t, sees[i] ? seen : truth, u);
    return u;
  };
}

}  // namespace

namespace {
std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}
}  // namespace

PreparedRun prepare_run(const aero::Scenario& sc, const RunOverrides& ov) {
  PreparedRun run;
  run.settings = sc.simulation;
  aero::SimulationSettings& st = run.settings;
  if (ov.engine) st.engine = *ov.engine;
  if (ov.integrator) st.integrator = *ov.integrator;
  if (ov.dt_s) st.dt_s = *ov.dt_s;
  if (ov.duration_s) st.duration_s = *ov.duration_s;
  if (ov.substeps) st.substeps = *ov.substeps;
  // The file's values were checked by the loader; an override (--dt,
  // --duration, --substeps) gets the same checks here.
  if (!(st.dt_s > 0) || !(st.duration_s > 0) || !std::isfinite(st.dt_s) || !std::isfinite(st.duration_s)) {
    throw std::runtime_error("simulation needs a finite dt > 0 and duration > 0 (dt_s / --dt, duration_s / --duration)");
  }
  if (st.substeps < 1 || st.substeps > 1000000) {
    throw std::runtime_error("simulation: substeps " + std::to_string(st.substeps) +
                             " must lie between 1 and 10^6 (substeps / --substeps)");
  }
  if (st.dt_s > st.duration_s) {
    throw std::runtime_error("simulation: the step dt " + short_number(st.dt_s) + " s is longer than the duration " +
                             short_number(st.duration_s) + " s (dt_s / --dt, duration_s / --duration)");
  }
  const double n = st.duration_s / st.dt_s;
  if (!(n <= 1e8)) {  // compared as a double: a cast of 3e300 to long long is undefined
    throw std::runtime_error("simulation: more than 1e8 steps (duration / dt = " + short_number(n) +
                             "; dt_s / --dt, duration_s / --duration)");
  }
  st.steps = std::abs(n - std::round(n)) < 1e-9 * std::max(1.0, n) ? std::llround(n) : static_cast<long long>(std::ceil(n));

  run.log_every = sc.output.log_every;
  run.columns = sc.output.columns;
  if (st.engine == aero::EngineKind::Linear && !sc.rigid_bodies.empty()) {
    throw std::invalid_argument(sc.source_file + ": field 'rigid_bodies[0]': rigid body '" + sc.rigid_bodies[0].name +
                                "' cannot run on the linear engine (it linearizes aircraft at a trim); fix: run "
                                "rigid bodies on the bullet or native engine");
  }
  std::uint64_t index = 0;
  for (const auto& a : sc.aircraft) {
    if (a.vision.present && !run.world) run.world = std::make_shared<WorldSnapshot>();
  }
  aero::SharedAeroModels models;  // one model per aircraft type: the Bullet engine batches their wrenches
  for (size_t ai = 0; ai < sc.aircraft.size(); ++ai) {
    const aero::ScenarioAircraft& a = sc.aircraft[ai];
    const std::string where = sc.source_file + ": field 'aircraft[" + std::to_string(ai) + "]";
    PreparedBody b;
    b.name = a.name;
    std::shared_ptr<const aero::AeroModel> model = models.make(a.aircraft, a.model, st.gravity_m_s2);
    aero::SixDofParams p;
    p.mass = a.aircraft.mass;
    p.g_m_s2 = st.gravity_m_s2;
    p.wind_N_m_s = sc.wind.steady_N_m_s;  // the trim is the air mass's (aero/trim.h)
    if (a.initial.kind == aero::InitialKind::Trim) {
      if (!(st.gravity_m_s2 > 0.0)) {
        throw std::invalid_argument(sc.source_file + ": field 'simulation.gravity_m_s2': is " +
                                    short_number(st.gravity_m_s2) + " m/s^2, but aircraft '" + a.name +
                                    "' starts from a trim, which balances its weight; fix: give g > 0, or start it "
                                    "from an explicit state (initial.state)");
      }
      const aero::TrimResult t = aero::trim(a.aircraft, *model, p, a.initial.trim);
      if (!t.converged) {
        throw std::runtime_error(where + ".initial.trim': aircraft '" + a.name + "' (" + a.resolved_file + "): " +
                                 t.message + "; fix: choose a speed, altitude or manoeuvre the aircraft can hold "
                                 "(`aerobullet trim` explores them)");
      }
      b.trim = t.point;
      b.trim.state.p_N_m.x() = a.initial.north_m;
      b.trim.state.p_N_m.y() = a.initial.east_m;
    } else {
      b.trim.state = a.initial.state;
      b.trim.controls = a.initial.controls;
    }
    b.initial = a.initial.kind == aero::InitialKind::Trim ? aero::perturbed(b.trim.state, a.initial.perturbation)
                                                          : b.trim.state;
    const aero::Controls u0 = b.trim.controls;
    const aero::InputSchedule inputs = a.inputs;
    control::ControllerContext cc;
    cc.model = model.get();
    cc.params = p;
    cc.trim = b.trim;
    cc.trimmed = a.initial.kind == aero::InitialKind::Trim;
    cc.engine_dt_s = st.dt_s;
    cc.limits = a.aircraft.limits;
    b.controllers = control::make_controllers(a.controllers, cc);
    control::RunGuards guards;
    guards.min_airspeed_m_s = st.guards.min_airspeed_m_s;
    guards.alpha_min_rad = model->alpha_min_rad();
    guards.alpha_max_rad = model->alpha_max_rad();
    guards.beta_max_rad = beta_validity_rad(*model, a.aircraft);
    guards.on_validity = st.guards.on_validity == aero::ValidityAction::Stop ? control::ValidityAction::Stop
                                                                            : control::ValidityAction::Warn;
    if (st.guards.max_saturation_s > 0.0) guards.max_saturation_s = st.guards.max_saturation_s;
    control::PilotCommand pilot = [inputs, u0](double t) { return inputs.command(t, u0); };
    control::CommandSource command;
    if (a.vision.present) {
      const VisionLink link = make_vision_link(sc, index, run.world);
      b.vision_sensor = link.sensor;
      b.vision_records = link.records;
      command = a.vision.feeds_all ? control::make_command_source(pilot, b.controllers, p.wind_N_m_s, link.source)
                                   : fed_command_source(pilot, b.controllers, a.vision.feeds, p.wind_N_m_s, link.source);
    } else {
      command = control::make_command_source(pilot, b.controllers, p.wind_N_m_s);
    }
    control::GustSource gust = make_gust(sc.wind.turbulence, sc.wind.turbulence.seed + index, st.dt_s,
                                          st.world.ground.altitude_m);
    if (!a.vision.present && b.controllers.empty()) {  // open loop: the Bullet engine needs no quaternion per substep
      b.chain = std::make_unique<control::AircraftChain>(model, p, make_actuators(a, u0), std::move(pilot),
                                                         std::move(gust));
    } else {
      b.chain = std::make_unique<control::AircraftChain>(model, p, make_actuators(a, u0), std::move(command),
                                                         std::move(gust));
    }
    b.chain->set_guards(guards);
    ++index;
    run.bodies.push_back(std::move(b));
  }
  for (const aero::ScenarioRigidBody& r : sc.rigid_bodies) {
    PreparedBody b;
    b.name = r.name;
    b.is_aircraft = false;
    aero::SixDofParams p;
    p.mass = r.mass;
    p.g_m_s2 = st.gravity_m_s2;
    aero::Aircraft limits_only;
    limits_only.thrust.min_N = limits_only.thrust.max_N = 0.0;
    b.chain = std::make_unique<control::AircraftChain>(
        std::make_shared<aero::ZeroAeroModel>(), p, aero::ActuatorSet(limits_only, {}, {}),
        [](double, const aero::RigidBodyState&) { return aero::Controls{}; });
    b.initial = r.initial;
    b.trim.state = r.initial;
    run.bodies.push_back(std::move(b));
  }
  return run;
}

std::vector<control::FlightLog> run_prepared(PreparedRun& run) {
  const aero::SimulationSettings& st = run.settings;
  std::vector<control::FlightLog> logs;
  const double ground = st.world.ground.enabled ? st.world.ground.altitude_m : -1e300;
  if (run.on_step && st.engine != aero::EngineKind::Bullet) {
    throw std::invalid_argument(std::string("cameras render the Bullet world: run on the bullet engine, not ") +
                                aero::to_string(st.engine));
  }
  switch (st.engine) {
    case aero::EngineKind::Bullet: {
      BulletOptions o;
      o.log_every = run.log_every;
      o.progress = run.progress;
      o.stop_requested = run.stop_requested;
      if (run.world) {
        o.on_step = [world = run.world, user = run.on_step](double t, const std::vector<aero::RigidBodyState>& s) {
          world->states = s;
          if (user) user(t, s);
        };
      } else {
        o.on_step = run.on_step;
      }
      o.dt_s = st.dt_s;
      o.steps = st.steps;
      o.substeps = st.substeps;
      o.g_m_s2 = st.gravity_m_s2;
      o.up_axis = st.world.up_axis == aero::WorldUpAxis::Y ? UpAxis::Y : UpAxis::Z;
      o.ground = st.world.ground.enabled;
      o.ground_altitude_m = st.world.ground.altitude_m;
      o.contact = st.world.on_ground_contact == aero::GroundContact::Stop ? ContactPolicy::StopRun
                                                                          : ContactPolicy::Physical;
      std::vector<BulletBody> bodies;
      for (auto& b : run.bodies) bodies.push_back({b.name, b.chain.get(), b.initial});
      logs = run_bullet(bodies, o);
      break;
    }
    case aero::EngineKind::Native: {
      control::NativeOptions o;
      o.log_every = run.log_every;
      o.progress = run.progress;
      o.stop_requested = run.stop_requested;
      o.dt_s = st.dt_s;
      o.steps = st.steps;
      o.ground_altitude_m = ground;
      o.integrator = st.integrator == aero::IntegratorKind::Rk4 ? control::NativeIntegrator::Rk4
                     : st.integrator == aero::IntegratorKind::DormandPrince
                         ? control::NativeIntegrator::DormandPrince
                         : control::NativeIntegrator::AdamsBashforthMoulton;
      for (auto& b : run.bodies) logs.push_back(control::run_native(b.name, *b.chain, b.initial, o));
      break;
    }
    case aero::EngineKind::Linear: {
      control::RunOptions o;
      o.log_every = run.log_every;
      o.progress = run.progress;
      o.stop_requested = run.stop_requested;
      o.dt_s = st.dt_s;
      o.steps = st.steps;
      o.ground_altitude_m = ground;
      for (auto& b : run.bodies) {
        if (!b.is_aircraft) {
          throw std::invalid_argument("rigid body '" + b.name + "' (field 'rigid_bodies'): the linear engine "
                                      "linearizes aircraft at a trim; run rigid bodies on the bullet or native engine");
        }
        logs.push_back(control::run_linear(b.name, *b.chain, b.trim, o, b.initial));
      }
      break;
    }
  }
  for (std::size_t i = 0; i < logs.size() && i < run.bodies.size(); ++i) {
    if (run.bodies[i].vision_records) append_vision_columns(logs[i], *run.bodies[i].vision_records);
  }
  for (control::FlightLog& log : logs) control::append_derived_columns(log, run.columns);
  return logs;
}

}  // namespace plugin
