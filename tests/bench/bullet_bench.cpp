// Benchmarks of the Bullet engine and of the plugin's cost per body-tick, all in
// one executable run so that the ratios between them mean something on a noisy
// machine. Run: build/tests/bench/aerobullet_bench --benchmark_filter='Bullet|Native'
//
// Issue targets:
//   plugin overhead <= 10 % per body-tick (BM_BulletPluginWrenchOnly/N and
//     BM_BulletWithPlugin/N against BM_BulletPlain/N);
//   one aircraft at 240 Hz > 2000x real time (BM_BulletWithPlugin/1, x_realtime);
//   1000 aircraft > 6x real time on one core (BM_BulletWithPlugin/1000, x_realtime);
//   native RK4 step at 240 Hz > 8000x real time (BM_NativeRk4Step240Hz, x_realtime).
//
// One benchmark iteration is one tick: stepSimulation(1/240, 1, 1/240), i.e.
// exactly one Bullet substep of 1/240 s (timeStep == fixedTimeStep, so
// m_localTime is exactly 0 after each call). The Bullet cases step the
// same N bodies (Navion mass and principal inertia, worlds/aircraft/navion.yaml;
// the box AeroWorld makes by default, a uniform solid box with that inertia;
// Bullet's default implicit body-axis gyroscopic term; never deactivating; the
// Navion's trimmed state plus body rates of 0.01 rad/s (grid_states),
// shifted on a horizontal square grid 50 m apart, so the bodies fly in
// parallel and never touch; no ground):
//   BM_BulletPlain/N:            plain btRigidBody, Bullet's own world gravity.
//   BM_BulletPluginWrenchOnly/N: the bodies as plugin::AeroWorld aircraft with a
//                                provider returning a zero wrench: the Bullet glue
//                                alone (callback, contact scan, state read B <-> U,
//                                clear + gravity + wrench per substep).
//   BM_BulletWithPlugin/N:       each aircraft is a plugin::ChainProvider of its own
//                                control::AircraftChain (coefficient model shared,
//                                actuators from the aircraft file with lags, an
//                                open-loop square wave about the trim keeping
//                                every actuator moving), as the bullet
//                                engine runs it: the full per-substep actuator +
//                                air data + aero path, the wrenches of the fleet
//                                evaluated up to eight at a time where the CPU
//                                has AVX-512 or AVX2 (aero/six_dof_wrench_batch.h).
//   BM_BulletPluginHeldDeflections/N: the same chains' wrenches (batched as
//                                above) at the deflections they hold, without
//                                the per-substep command and actuator step:
//                                with WrenchOnly, splits the plugin's cost
//                                into glue, wrench, and command + actuators.
//                                (Its aircraft damp their rates below 0.001
//                                rad/s, where Bullet skips a sine: about 1
//                                point of Bullet's work falls to the command
//                                + actuator share; README "Measured figures".)
//   *AircraftSettings/N:         plain, glue only and full with plugin/world_settings.h on both
//                                sides (dbvt velocity prediction 1, no continuous
//                                AABBs, no motion states): the ratios with
//                                identical Bullet settings.
// Counters: per_body_tick = time per tick / N; x_realtime = simulated seconds
// per second = (1/240 s) / (time per tick). Both counters are rates over the
// benchmark's CPU time of the (single) benchmark thread, so on a loaded machine
// they measure one core's work; the Time column is the wall time.
// Every 10 simulated seconds the bodies are put back at their initial state
// (timing paused), so the aircraft stay near the trim and the plain bodies do
// not fall without bound. A plugin benchmark whose AeroWorld stops (provider
// threw, non-finite state, contact), or whose aircraft 0 has drifted from the
// trim at the end, fails with an error instead of reporting a gravity-only time.
#include <benchmark/benchmark.h>

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "aero/actuator.h"
#include "aero/aircraft_loader.h"
#include "aero/coefficient_model.h"
#include "aero/rk4.h"
#include "aero/trim.h"
#include "control/aircraft_chain.h"
#include "plugin/aero_world.h"
#include "plugin/chain_provider.h"
#include "plugin/principal_axes.h"
#include "plugin/world_frame.h"
#include "plugin/world_settings.h"

namespace {

constexpr double kDt = 1.0 / 240.0;   // s: the tick and the substep
constexpr long kResetTicks = 2400;    // 10 simulated seconds between resets
constexpr int kWarmupTicks = 8;       // untimed ticks before the loop (caches, broadphase tree)
constexpr double kSpacing_m = 50.0;   // grid spacing: the Navion box is about 6 m x 3.2 m x 1.8 m
constexpr double kMinTime_s = 0.5;

// Actuator lags: the aircraft file states limits and rates but no lags; these
// are generic light-aircraft values (servo 50 ms, engine 0.5 s). The command
// (Navion::make_chain) is a square wave about the trim on every channel, so
// all four actuators are moving through their lag in every substep (with the
// trim command itself they would sit at rest on it).
constexpr aero::ActuatorLags kLags{0.05, 0.05, 0.05, 0.5};

// The Navion, its model and its trim at the file's reference condition, made once.
struct Navion {
  aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/navion.yaml");
  std::shared_ptr<const aero::AeroModel> model = std::make_shared<aero::CoefficientModel>(ac);
  aero::SixDofParams params = [this] {
    aero::SixDofParams p;
    p.mass = ac.mass;
    return p;
  }();
  aero::TrimResult trim = aero::trim(ac, *model, params, aero::reference_trim_request(ac));
  plugin::PrincipalAxes axes = plugin::principal_axes(ac.mass);

  // The trim command plus a square wave of period 1 s: +-0.002 rad on the
  // elevator, aileron and rudder (the latter two in opposite phase), +-1 % thrust.
  control::AircraftChain make_chain() const {
    const aero::Controls u = trim.controls;
    auto command = [u](double t_s) {
      const double s = (static_cast<long>(2.0 * t_s) & 1) != 0 ? 1.0 : -1.0;
      return aero::Controls{u.delta_e_rad + 0.002 * s, u.delta_a_rad - 0.002 * s, u.delta_r_rad + 0.002 * s,
                            u.thrust_N * (1.0 + 0.01 * s)};
    };
    return control::AircraftChain(model, params, aero::ActuatorSet(ac, kLags, u), control::OpenLoopCommand(command));
  }
};

const Navion& navion() {
  static const Navion n;
  return n;
}

// The trimmed state shifted north / east on a square grid (same altitude,
// heading 0), with body rates of 0.01 rad/s about each axis. The rates make
// the plain bodies rotate as the aircraft do under their square-wave command:
// Bullet's integrateTransform takes a cheaper branch (no sine) for a body with
// |w| < 0.001 rad/s, so bodies at rest beside rotating aircraft would charge
// Bullet's own extra work to the plugin.
std::vector<aero::RigidBodyState> grid_states(int n) {
  aero::RigidBodyState x0 = navion().trim.point.state;
  x0.w_B_rad_s += Eigen::Vector3d(0.01, 0.01, 0.01);
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::vector<aero::RigidBodyState> out;
  out.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    aero::RigidBodyState x = x0;
    x.p_N_m += Eigen::Vector3d((i / side) * kSpacing_m, (i % side) * kSpacing_m, 0.0);
    out.push_back(x);
  }
  return out;
}

// Half extents of the uniform solid box with principal moments I (as AeroWorld's default box).
btVector3 box_half_extents(double m, const Eigen::Vector3d& I) {
  Eigen::Vector3d h(I.y() + I.z() - I.x(), I.x() + I.z() - I.y(), I.x() + I.y() - I.z());
  h = (h * (1.5 / m)).cwiseMax(0.0).cwiseSqrt();
  h = h.cwiseMax(0.01 * h.maxCoeff());
  return plugin::as_bt(h);
}

struct Bullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  plugin::WorldFrame frame{plugin::UpAxis::Z};
  /// aircraft_settings: plugin::apply_aircraft_world_settings (dbvt velocity
  /// prediction 1, no continuous AABBs) here, and bodies without a motion state.
  explicit Bullet(bool aircraft_settings) {
    if (aircraft_settings) plugin::apply_aircraft_world_settings(world);
  }
};

// Puts a body (local frame P) at state x, velocities included.
void set_state(btRigidBody& b, const plugin::WorldFrame& f, const aero::RigidBodyState& x,
               const Eigen::Quaterniond& q_BP) {
  const btTransform T = f.world_transform(x.p_N_m, x.q_NB, q_BP);
  b.setWorldTransform(T);
  b.setInterpolationWorldTransform(T);
  if (b.getMotionState()) b.getMotionState()->setWorldTransform(T);
  const btVector3 v = f.body_to_world(x.v_B_m_s, x.q_NB);
  const btVector3 w = f.body_to_world(x.w_B_rad_s, x.q_NB);
  b.setLinearVelocity(v);
  b.setInterpolationLinearVelocity(v);
  b.setAngularVelocity(w);
  b.setInterpolationAngularVelocity(w);
}

void set_counters(benchmark::State& st, int n) {
  const double ticks = static_cast<double>(st.iterations());
  st.counters["bodies"] = n;
  st.counters["per_body_tick"] =
      benchmark::Counter(ticks * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["x_realtime"] = benchmark::Counter(ticks * kDt, benchmark::Counter::kIsRate);
}

// The timed loop shared by the Bullet cases. reset() restores the initial states.
template <class Reset>
void run_ticks(benchmark::State& st, btDiscreteDynamicsWorld& world, const btRigidBody& probe, Reset&& reset) {
  for (int i = 0; i < kWarmupTicks; ++i) world.stepSimulation(kDt, 1, kDt);
  reset();
  long k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(world.stepSimulation(kDt, 1, kDt));
    benchmark::DoNotOptimize(probe.getWorldTransform().getOrigin());
    benchmark::ClobberMemory();
    if (++k == kResetTicks) {
      st.PauseTiming();
      reset();
      k = 0;
      st.ResumeTiming();
    }
  }
}

// ---- (a) plain Bullet -------------------------------------------------------

void run_plain(benchmark::State& st, bool aircraft_settings) {
  const Navion& nav = navion();
  const int n = static_cast<int>(st.range(0));
  const std::vector<aero::RigidBodyState> x0 = grid_states(n);
  Bullet b(aircraft_settings);
  b.world.setGravity(b.frame.gravity_world(nav.params.g_m_s2));
  const btVector3 inertia = plugin::bullet_local_inertia(nav.axes);
  const btVector3 half = box_half_extents(nav.ac.mass.mass_kg, nav.axes.I_P_kg_m2);

  std::vector<std::unique_ptr<btBoxShape>> shapes;
  std::vector<std::unique_ptr<btDefaultMotionState>> motions;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  for (int i = 0; i < n; ++i) {
    shapes.push_back(std::make_unique<btBoxShape>(half));
    const btTransform T =
        b.frame.world_transform(x0[static_cast<size_t>(i)].p_N_m, x0[static_cast<size_t>(i)].q_NB, nav.axes.q_BP);
    if (!aircraft_settings) motions.push_back(std::make_unique<btDefaultMotionState>(T));
    btRigidBody::btRigidBodyConstructionInfo info(nav.ac.mass.mass_kg,
                                                  aircraft_settings ? nullptr : motions.back().get(),
                                                  shapes.back().get(), inertia);
    info.m_startWorldTransform = T;
    bodies.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody& body = *bodies.back();
    set_state(body, b.frame, x0[static_cast<size_t>(i)], nav.axes.q_BP);
    body.forceActivationState(DISABLE_DEACTIVATION);
    b.world.addRigidBody(&body);  // takes the world's gravity
  }
  auto reset = [&] {
    for (int i = 0; i < n; ++i) set_state(*bodies[static_cast<size_t>(i)], b.frame, x0[static_cast<size_t>(i)], nav.axes.q_BP);
  };
  run_ticks(st, b.world, *bodies.front(), reset);
  set_counters(st, n);
  for (auto& body : bodies) b.world.removeRigidBody(body.get());
}

void BM_BulletPlain(benchmark::State& st) { run_plain(st, false); }
void BM_BulletPlainAircraftSettings(benchmark::State& st) { run_plain(st, true); }

// ---- (b) Bullet + plugin ------------------------------------------------------

struct ZeroWrench final : plugin::WrenchProvider {
  plugin::Wrench wrench_B(double, double, const plugin::BodyState&) override { return {}; }
};

// ChainProvider without its step's start (command, actuators): the chain's
// wrench at its held deflections, by the same scalar and batched paths.
class HeldDeflections final : public plugin::WrenchProvider {
 public:
  explicit HeldDeflections(const control::AircraftChain& chain)
      : chain_(chain),
        model_(aero::wrench_batch_vectorized() ? dynamic_cast<const aero::CoefficientModel*>(&chain.model())
                                               : nullptr) {}
  plugin::Wrench wrench_B(double, double, const plugin::BodyState& s) override {
    const aero::SixDofWrench w = chain_.wrench(s.v_B_m_s, s.w_B_rad_s, s.altitude_m(), s.R_NB);
    return {w.F_B_N, w.M_B_N_m};
  }
  const void* batch_key() const override { return model_; }
  void begin_batched(double, double, const plugin::BodyState& s, aero::WrenchBatch& batch, int lane) override {
    aero::set_lane(batch, lane, s.v_B_m_s, s.w_B_rad_s, s.altitude_m(), s.R_NB, chain_.deflections(),
                   chain_.constants());
  }
  void evaluate_batch(aero::WrenchBatch& batch) const override { aero::coefficient_wrench_batch(*model_, batch); }
  plugin::Wrench finish_batched(const aero::WrenchBatch&, int, const plugin::BodyState& s) override {
    return wrench_B(0.0, 0.0, s);
  }

 private:
  const control::AircraftChain& chain_;
  const aero::CoefficientModel* model_;
};

enum class Provider { Zero, HeldDeflections, Chain };

void run_plugin(benchmark::State& st, Provider provider, bool aircraft_settings) {
  const bool with_aero = provider != Provider::Zero;
  const Navion& nav = navion();
  if (!nav.trim.converged) {
    st.SkipWithError(("Navion trim did not converge: " + nav.trim.message).c_str());
    return;
  }
  const int n = static_cast<int>(st.range(0));
  const std::vector<aero::RigidBodyState> x0 = grid_states(n);
  Bullet b(aircraft_settings);
  plugin::AeroWorld aw(b.world, b.frame.up_axis(), nav.params.g_m_s2);
  plugin::AircraftOptions options;
  options.motion_state = !aircraft_settings;
  std::vector<int> ids;
  std::vector<std::unique_ptr<control::AircraftChain>> chains;
  for (int i = 0; i < n; ++i) {
    std::shared_ptr<plugin::WrenchProvider> p;
    if (with_aero) {
      chains.push_back(std::make_unique<control::AircraftChain>(nav.make_chain()));
      if (provider == Provider::Chain) {
        p = std::make_shared<plugin::ChainProvider>(plugin::ChainProvider::unowned(*chains.back()));
      } else {
        p = std::make_shared<HeldDeflections>(*chains.back());
      }
    } else {
      p = std::make_shared<ZeroWrench>();
    }
    ids.push_back(aw.add_aircraft(nav.ac.mass, x0[static_cast<size_t>(i)], std::move(p), options));
  }
  auto reset = [&] {
    for (int i = 0; i < n; ++i)
      set_state(aw.body(ids[static_cast<size_t>(i)]), b.frame, x0[static_cast<size_t>(i)], nav.axes.q_BP);
  };
  run_ticks(st, b.world, aw.body(ids.front()), reset);
  set_counters(st, n);
  if (!aw.status().ok) {
    st.SkipWithError(("AeroWorld stopped: " + aw.status().reason).c_str());
    return;
  }
  if (with_aero) {  // the aircraft must still be flying the trim (within 10 s of it)
    const aero::RigidBodyState x = aw.state(ids.front());
    const double dV = std::abs(x.v_B_m_s.norm() - x0.front().v_B_m_s.norm());
    const double dh = std::abs(x.altitude_m() - x0.front().altitude_m());
    if (!(dV < 2.0 && dh < 20.0))
      st.SkipWithError(("aircraft 0 left the trim: |dV| = " + std::to_string(dV) + " m/s, |dh| = " +
                        std::to_string(dh) + " m")
                           .c_str());
  }
}

void BM_BulletPluginWrenchOnly(benchmark::State& st) { run_plugin(st, Provider::Zero, false); }
void BM_BulletPluginHeldDeflections(benchmark::State& st) { run_plugin(st, Provider::HeldDeflections, false); }
void BM_BulletWithPlugin(benchmark::State& st) { run_plugin(st, Provider::Chain, false); }
void BM_BulletPluginWrenchOnlyAircraftSettings(benchmark::State& st) { run_plugin(st, Provider::Zero, true); }
void BM_BulletWithPluginAircraftSettings(benchmark::State& st) { run_plugin(st, Provider::Chain, true); }

// Setting up a fleet: N aircraft added to an AeroWorld (bodies made from the
// mass properties), then the first tick, which builds the plugin's tables
// once (AeroWorld rebuilds them lazily: O(N log N) for N adds, not N rebuilds).
void BM_AeroWorldAddAircraftAndFirstTick(benchmark::State& st) {
  const Navion& nav = navion();
  const int n = static_cast<int>(st.range(0));
  const std::vector<aero::RigidBodyState> x0 = grid_states(n);
  for (auto _ : st) {
    Bullet b(false);
    plugin::AeroWorld aw(b.world, b.frame.up_axis(), nav.params.g_m_s2);
    for (int i = 0; i < n; ++i) aw.add_aircraft(nav.ac.mass, x0[static_cast<size_t>(i)], std::make_shared<ZeroWrench>());
    b.world.stepSimulation(kDt, 1, kDt);
    benchmark::DoNotOptimize(aw.status().ok);
  }
  st.counters["per_aircraft"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_AeroWorldAddAircraftAndFirstTick)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// Registered N by N (plain, glue only, held deflections, full) so that the cases a ratio
// compares run back to back.
[[maybe_unused]] const bool registered_bullet = [] {
  for (int n : {1, 10, 100, 1000}) {
    benchmark::RegisterBenchmark("BM_BulletPlain", BM_BulletPlain)
        ->Arg(n)->Unit(benchmark::kMicrosecond)->MinTime(kMinTime_s);
    benchmark::RegisterBenchmark("BM_BulletPluginWrenchOnly", BM_BulletPluginWrenchOnly)
        ->Arg(n)->Unit(benchmark::kMicrosecond)->MinTime(kMinTime_s);
    benchmark::RegisterBenchmark("BM_BulletPluginHeldDeflections", BM_BulletPluginHeldDeflections)
        ->Arg(n)->Unit(benchmark::kMicrosecond)->MinTime(kMinTime_s);
    benchmark::RegisterBenchmark("BM_BulletWithPlugin", BM_BulletWithPlugin)
        ->Arg(n)->Unit(benchmark::kMicrosecond)->MinTime(kMinTime_s);
  }
  for (int n : {100, 1000}) {  // the same three with plugin/world_settings.h on both sides
    benchmark::RegisterBenchmark("BM_BulletPlainAircraftSettings", BM_BulletPlainAircraftSettings)
        ->Arg(n)->Unit(benchmark::kMicrosecond)->MinTime(kMinTime_s);
    benchmark::RegisterBenchmark("BM_BulletPluginWrenchOnlyAircraftSettings", BM_BulletPluginWrenchOnlyAircraftSettings)
        ->Arg(n)->Unit(benchmark::kMicrosecond)->MinTime(kMinTime_s);
    benchmark::RegisterBenchmark("BM_BulletWithPluginAircraftSettings", BM_BulletWithPluginAircraftSettings)
        ->Arg(n)->Unit(benchmark::kMicrosecond)->MinTime(kMinTime_s);
  }
  return true;
}();

// The command + actuator part of BM_BulletWithPlugin alone: N chains (the
// argument) each starting a substep the way ChainProvider does for an
// open-loop chain (begin_step at Bullet's R_NB), in aircraft order, one
// substep per iteration. Counter per_chain = time / N. (The difference
// BM_BulletWithPlugin - BM_BulletPluginHeldDeflections is larger: it also
// holds Bullet's sine for rotating bodies, see HeldDeflections.)
void BM_ChainBeginStepOpenLoop(benchmark::State& st) {
  const Navion& nav = navion();
  const int n = static_cast<int>(st.range(0));
  std::vector<std::unique_ptr<control::AircraftChain>> chains;
  for (int i = 0; i < n; ++i) chains.push_back(std::make_unique<control::AircraftChain>(nav.make_chain()));
  const aero::RigidBodyState& x = nav.trim.point.state;
  const Eigen::Matrix3d R_NB = x.q_NB.toRotationMatrix();
  long k = 0;
  for (auto _ : st) {
    const double t = static_cast<double>(k) * kDt;
    for (auto& c : chains) c->begin_step(t, kDt, R_NB, x.v_B_m_s, x.altitude_m());
    benchmark::DoNotOptimize(chains.front()->deflections());
    if (++k == kResetTicks) k = 0;
  }
  st.counters["per_chain"] = benchmark::Counter(static_cast<double>(n) * static_cast<double>(st.iterations()),
                                                benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ChainBeginStepOpenLoop)->Arg(10)->MinTime(kMinTime_s);

// ---- native engine ------------------------------------------------------------

// One step of control::run_native with the RK4 integrator at 240 Hz, without
// its logging and state check: begin_step (command, actuators) at the step's
// start, an RK4 step of chain.derivative, quaternion renormalization.
void BM_NativeRk4Step240Hz(benchmark::State& st) {
  const Navion& nav = navion();
  if (!nav.trim.converged) {
    st.SkipWithError(("Navion trim did not converge: " + nav.trim.message).c_str());
    return;
  }
  control::AircraftChain chain = nav.make_chain();
  const aero::StateVector x0 = nav.trim.point.state.pack();
  aero::StateVector x = x0;
  auto f = [&chain](double, const aero::StateVector& y) -> aero::StateVector { return chain.derivative(y); };
  long k = 0;
  for (auto _ : st) {
    const double t = static_cast<double>(k) * kDt;
    chain.begin_step(t, kDt, aero::RigidBodyState::unpack(x));
    x = aero::rk4_step(f, t, x, kDt);
    aero::normalize_quaternion(x);
    benchmark::DoNotOptimize(x);
    if (++k == kResetTicks) {  // stay near the trim
      x = x0;
      k = 0;
    }
  }
  st.counters["x_realtime"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * kDt, benchmark::Counter::kIsRate);
  if (!x.allFinite()) st.SkipWithError("native state is not finite");
}
BENCHMARK(BM_NativeRk4Step240Hz)->MinTime(kMinTime_s);

}  // namespace
