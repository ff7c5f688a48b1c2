// AeroWorld's batched wrench path (plugin/wrench_provider.h "Batched
// evaluation", plugin/chain_provider.h) against its unbatched path: the same
// fleet flown twice in Bullet, once with ChainProvider (wrenches of aircraft
// sharing a coefficient model evaluated eight at a time) and once with the
// same chains behind a provider that has no batch key (each wrench through
// chain.wrench, the scalar six_dof_wrench). The reference is the unbatched run;
// the two may differ only by the few ulp of libmvec's atan/asin/exp/log
// (aero/six_dof_wrench_batch.h), so the trajectories must agree to rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "aero/aircraft_loader.h"
#include "aero/coefficient_model.h"
#include "aero/input_signal.h"
#include "aero/trim.h"
#include "tests/plugin/bullet_test_world.h"
#include "control/aircraft_chain.h"
#include "plugin/aero_world.h"
#include "plugin/chain_provider.h"
#include "tests/test_constants.h"

namespace {

constexpr double kDt = 1.0 / 240.0;

// The chain behind a provider without a batch key: the unbatched path.
class Unbatched final : public plugin::WrenchProvider {
 public:
  explicit Unbatched(control::AircraftChain& chain) : inner_(plugin::ChainProvider::unowned(chain)) {}
  plugin::Wrench wrench_B(double t, double dt, const plugin::BodyState& x) override { return inner_.wrench_B(t, dt, x); }

 private:
  plugin::ChainProvider inner_;
};

struct Fleet {
  aero::Aircraft ac = aero::load_aircraft(kWorlds + "/aircraft/navion.yaml");
  std::shared_ptr<const aero::AeroModel> model = std::make_shared<aero::CoefficientModel>(ac);
  // A second type: the Navion with a 10 % stronger elevator (its own batch).
  std::shared_ptr<const aero::AeroModel> model_b = [this] {
    aero::Aircraft b = ac;
    b.coefficients->Cmde *= 1.1;
    return std::make_shared<aero::CoefficientModel>(b);
  }();
  aero::SixDofParams params = [this] {
    aero::SixDofParams p;
    p.mass = ac.mass;
    return p;
  }();
  aero::TrimResult trim = aero::trim(ac, *model, params, aero::reference_trim_request(ac));
};

const Fleet& fleet() {
  static const Fleet f;
  return f;
}

struct FleetRun {
  std::vector<aero::RigidBodyState> final_states;
  plugin::RunStatus status;
};

// n aircraft 60 m apart (aircraft i of type B when i % 3 == 2), each with its
// own elevator doublet (amplitude growing with i) through lagged actuators,
// flown for `steps` ticks. `spoil`: aircraft whose initial speed is 0 (their
// wrench cannot be evaluated).
FleetRun fly(int n, bool batched, long steps, const std::vector<int>& spoil = {}) {
  const Fleet& f = fleet();
  test_bullet::Bullet b;
  plugin::AeroWorld aw(b.world, plugin::UpAxis::Z, f.params.g_m_s2);
  std::vector<std::unique_ptr<control::AircraftChain>> chains;
  std::vector<int> ids;
  for (int i = 0; i < n; ++i) {
    const aero::Controls u0 = f.trim.controls;
    const double amp = 0.01 * (1 + i);
    control::OpenLoopCommand cmd = [u0, amp](double t) {
      aero::Controls u = u0;
      u.delta_e_rad += t < 0.5 ? 0.0 : t < 1.0 ? amp : t < 1.5 ? -amp : 0.0;
      return u;
    };
    chains.push_back(std::make_unique<control::AircraftChain>(i % 3 == 2 ? f.model_b : f.model, f.params,
                                                              aero::ActuatorSet(f.ac, {0.05, 0.05, 0.05, 0.5}, u0),
                                                              std::move(cmd)));
    aero::RigidBodyState x = f.trim.point.state;
    x.p_N_m += Eigen::Vector3d(60.0 * i, 0.0, 0.0);
    if (std::find(spoil.begin(), spoil.end(), i) != spoil.end()) x.v_B_m_s.setZero();
    std::shared_ptr<plugin::WrenchProvider> p;
    if (batched) {
      p = std::make_shared<plugin::ChainProvider>(plugin::ChainProvider::unowned(*chains.back()));
    } else {
      p = std::make_shared<Unbatched>(*chains.back());
    }
    ids.push_back(aw.add_aircraft(f.ac.mass, x, std::move(p)));
  }
  for (long k = 0; k < steps && aw.status().ok; ++k) b.world.stepSimulation(kDt, 1, kDt);
  FleetRun r;
  for (int id : ids) r.final_states.push_back(aw.state(id));
  r.status = aw.status();
  return r;
}

// A provider that plays the batch protocol with known forces: evaluate_batch
// marks even lanes evaluated (force 1000 (lane + 1) N along x_B), the odd
// lanes are left to finish_batched (force -500 N), which records its calls.
class ProtocolProbe final : public plugin::WrenchProvider {
 public:
  static constexpr double kFinishForce_N = -500.0;
  static double lane_force_N(int lane) { return 1000.0 * (lane + 1); }
  ProtocolProbe() = default;
  explicit ProtocolProbe(const void* key) : key_(key) {}
  plugin::Wrench wrench_B(double, double, const plugin::BodyState&) override { return {}; }
  const void* batch_key() const override { return key_; }
  void begin_batched(double, double, const plugin::BodyState&, aero::WrenchBatch&, int lane) override {
    lane_ = lane;
  }
  void evaluate_batch(aero::WrenchBatch& batch) const override {
    ++evaluations;
    for (int i = 0; i < aero::WrenchBatch::kLanes; ++i) {
      batch.vector_ok[i] = i % 2 == 0;
      for (int j = 0; j < 3; ++j) batch.F_B_N[j][i] = batch.M_B_N_m[j][i] = 0.0;
      batch.F_B_N[0][i] = i == nan_lane ? std::numeric_limits<double>::quiet_NaN() : lane_force_N(i);
    }
  }
  plugin::Wrench finish_batched(const aero::WrenchBatch& batch, int lane, const plugin::BodyState&) override {
    EXPECT_FALSE(batch.vector_ok[lane]) << "finish_batched called for an evaluated lane " << lane;
    ++finishes;
    plugin::Wrench w;
    w.F_B_N.x() = kFinishForce_N;
    return w;
  }
  int lane_ = -1;
  int finishes = 0;
  static inline int evaluations = 0;
  static inline int nan_lane = -1;  // a lane marked evaluated with a NaN force (a provider breaking its promise)

 private:
  static inline const int kKey = 0;
  const void* key_ = &kKey;
};

// Probe aircraft 60 m apart at 1000 m altitude, at rest, one per key (nullptr:
// the probes' common default key), added to aw in order.
struct Probes {
  std::vector<std::shared_ptr<ProtocolProbe>> probes;
  std::vector<int> ids;
};
Probes add_probes(plugin::AeroWorld& aw, const std::vector<const void*>& keys) {
  Probes out;
  for (size_t i = 0; i < keys.size(); ++i) {
    aero::RigidBodyState x;
    x.p_N_m = Eigen::Vector3d(60.0 * static_cast<double>(i), 0.0, -1000.0);
    out.probes.push_back(keys[i] ? std::make_shared<ProtocolProbe>(keys[i]) : std::make_shared<ProtocolProbe>());
    out.ids.push_back(aw.add_aircraft(fleet().ac.mass, x, out.probes.back()));
  }
  return out;
}

// Truth: Bullet's velocity step v += F (dt / m) (semi-implicit Euler), with
// F_U = F_B here (level attitude, Z-up world: x_U = x_B = north).
TEST(BatchedWrench, EvaluatedLanesAreAppliedAsIsAndOnlyTheOthersAreFinishedByTheProvider) {
  const Fleet& f = fleet();
  test_bullet::Bullet b;
  plugin::AeroWorld aw(b.world, plugin::UpAxis::Z, f.params.g_m_s2);
  const auto [probes, ids] = add_probes(aw, std::vector<const void*>(9));  // a batch of eight, then one of one
  ProtocolProbe::evaluations = 0;
  b.world.stepSimulation(kDt, 1, kDt);
  ASSERT_TRUE(aw.status().ok) << aw.status().reason;
  EXPECT_EQ(ProtocolProbe::evaluations, 1);
  const double inv_m = 1.0 / f.ac.mass.mass_kg;
  for (size_t i = 0; i < ids.size(); ++i) {
    const int lane = probes[i]->lane_;
    EXPECT_EQ(lane, static_cast<int>(i % 8));
    const bool evaluated = i < 8 && lane % 2 == 0;
    EXPECT_EQ(probes[i]->finishes, evaluated ? 0 : 1) << "aircraft " << i;
    const double F = evaluated ? ProtocolProbe::lane_force_N(lane) : ProtocolProbe::kFinishForce_N;
    const double v_x = aw.body(ids[i]).getLinearVelocity().x();
    EXPECT_NEAR(v_x, F * (inv_m * kDt), 1e-12 * std::abs(F * inv_m * kDt)) << "aircraft " << i;
  }
}

// A batch key no other aircraft shares: the provider is stepped through
// wrench_B (zero wrench here) and never begins a batch; with a second
// aircraft of the same key both are batched (wrench_provider.h).
TEST(BatchedWrench, AKeyOfOneAircraftTakesWrenchBAndTwoShareABatch) {
  const Fleet& f = fleet();
  for (int n : {1, 2}) {
    test_bullet::Bullet b;
    plugin::AeroWorld aw(b.world, plugin::UpAxis::Z, f.params.g_m_s2);
    const auto [probes, ids] = add_probes(aw, std::vector<const void*>(static_cast<size_t>(n)));
    ProtocolProbe::evaluations = 0;
    b.world.stepSimulation(kDt, 1, kDt);
    ASSERT_TRUE(aw.status().ok) << aw.status().reason;
    EXPECT_EQ(ProtocolProbe::evaluations, n == 1 ? 0 : 1) << n << " aircraft";
    for (int i = 0; i < n; ++i) {
      const ProtocolProbe& p = *probes[static_cast<size_t>(i)];
      EXPECT_EQ(p.lane_, n == 1 ? -1 : i) << n << " aircraft, aircraft " << i;
      // wrench_B: zero force; lane 0 evaluated: 1000 N; lane 1 finished: -500 N.
      const double F = n == 1 ? 0.0 : (i == 0 ? ProtocolProbe::lane_force_N(0) : ProtocolProbe::kFinishForce_N);
      const double v_x = aw.body(ids[static_cast<size_t>(i)]).getLinearVelocity().x();
      EXPECT_NEAR(v_x, F * (kDt / f.ac.mass.mass_kg), 1e-12) << n << " aircraft, aircraft " << i;
    }
  }
}

// Keys A, B, A, C (B and C held once): the two A aircraft share a batch
// (lanes 0 and 1), B and C take wrench_B; after the second A is removed, A is
// held once too and nothing is batched (the groups renumbered, none left).
TEST(BatchedWrench, OnlyKeysHeldByTwoOrMoreAircraftAreBatchedAsAircraftComeAndGo) {
  const Fleet& f = fleet();
  test_bullet::Bullet b;
  plugin::AeroWorld aw(b.world, plugin::UpAxis::Z, f.params.g_m_s2);
  const int key_a = 0, key_b = 0, key_c = 0;
  const auto [probes, ids] = add_probes(aw, {&key_a, &key_b, &key_a, &key_c});
  ProtocolProbe::evaluations = 0;
  b.world.stepSimulation(kDt, 1, kDt);
  ASSERT_TRUE(aw.status().ok) << aw.status().reason;
  EXPECT_EQ(ProtocolProbe::evaluations, 1);
  const int lanes[4] = {0, -1, 1, -1};
  for (size_t i = 0; i < 4; ++i) EXPECT_EQ(probes[i]->lane_, lanes[i]) << "aircraft " << i;

  aw.remove_aircraft(ids[2]);
  for (auto& p : probes) p->lane_ = -1;
  ProtocolProbe::evaluations = 0;
  b.world.stepSimulation(kDt, 1, kDt);
  ASSERT_TRUE(aw.status().ok) << aw.status().reason;
  EXPECT_EQ(ProtocolProbe::evaluations, 0);
  for (const size_t i : {size_t{0}, size_t{1}, size_t{3}}) EXPECT_EQ(probes[i]->lane_, -1) << "aircraft " << i;
}

TEST(BatchedWrench, ANonFiniteLaneMarkedEvaluatedStopsTheRunBeforeBulletSeesIt) {
  const Fleet& f = fleet();
  test_bullet::Bullet b;
  plugin::AeroWorld aw(b.world, plugin::UpAxis::Z, f.params.g_m_s2);
  std::vector<int> ids;
  for (int i = 0; i < 8; ++i) {
    aero::RigidBodyState x;
    x.p_N_m = Eigen::Vector3d(60.0 * i, 0.0, -1000.0);
    ids.push_back(aw.add_aircraft(f.ac.mass, x, std::make_shared<ProtocolProbe>()));
  }
  ProtocolProbe::nan_lane = 2;
  b.world.stepSimulation(kDt, 1, kDt);
  ProtocolProbe::nan_lane = -1;
  ASSERT_FALSE(aw.status().ok);
  EXPECT_EQ(aw.status().aircraft_id, ids[2]);
  EXPECT_NE(aw.status().reason.find("non-finite wrench"), std::string::npos) << aw.status().reason;
  for (int id : ids) {  // every aircraft got gravity only: no NaN, no lane force reached Bullet
    const btVector3 v = aw.body(id).getLinearVelocity();
    EXPECT_EQ(v.x(), 0.0) << "aircraft " << id;
    EXPECT_EQ(v.y(), 0.0) << "aircraft " << id;
  }
}

TEST(BatchedWrench, ChainProvidersShareABatchKeyPerCoefficientModel) {
  const Fleet& f = fleet();
  control::AircraftChain a(f.model, f.params, aero::ActuatorSet(f.ac, {}, f.trim.controls),
                           control::OpenLoopCommand([](double) { return aero::Controls{}; }));
  control::AircraftChain c(f.model_b, f.params, aero::ActuatorSet(f.ac, {}, f.trim.controls),
                           control::OpenLoopCommand([](double) { return aero::Controls{}; }));
  using plugin::ChainProvider;
  const ChainProvider pa(ChainProvider::unowned(a)), pa2(ChainProvider::unowned(a)), pc(ChainProvider::unowned(c));
  if (!aero::wrench_batch_vectorized()) {
    EXPECT_EQ(pa.batch_key(), nullptr);  // no vector kernel: never batched
    return;
  }
  EXPECT_EQ(pa.batch_key(), f.model.get());
  EXPECT_EQ(pa.batch_key(), pa2.batch_key());
  EXPECT_NE(pa.batch_key(), pc.batch_key());
}

TEST(BatchedWrench, AFleetFliesTheSameBatchedAsOneByOne) {
  if (!aero::wrench_batch_vectorized()) GTEST_SKIP() << "no AVX2 or AVX-512F: ChainProvider never batches";
  // 19 aircraft: type A 13 (a full batch of 8 and one of 5), type B 6 (one of 6).
  const long steps = 480;  // 2 s: the doublet and its response
  const FleetRun ref = fly(19, false, steps), run = fly(19, true, steps);
  ASSERT_TRUE(ref.status.ok) << ref.status.reason;
  ASSERT_TRUE(run.status.ok) << run.status.reason;
  double worst_v = 0.0, worst_w = 0.0;
  for (size_t i = 0; i < ref.final_states.size(); ++i) {
    const aero::RigidBodyState &x = run.final_states[i], &y = ref.final_states[i];
    worst_v = std::max(worst_v, (x.v_B_m_s - y.v_B_m_s).norm());
    worst_w = std::max(worst_w, (x.w_B_rad_s - y.w_B_rad_s).norm());
    EXPECT_LT((x.p_N_m - y.p_N_m).norm(), 1e-10) << "aircraft " << i;
    // The doublet moved the aircraft: the comparison is not of two trims.
    EXPECT_GT((y.w_B_rad_s - fleet().trim.point.state.w_B_rad_s).norm(), 1e-4) << "aircraft " << i;
  }
  std::printf("worst |dv| %.3g m/s, |dw| %.3g rad/s (batched vs one by one)\n", worst_v, worst_w);
  EXPECT_LT(worst_v, 1e-12);  // measured 9e-16
  EXPECT_LT(worst_w, 1e-13);  // measured 3e-17
}

TEST(BatchedWrench, AnAircraftTheKernelCannotEvaluateFailsWithTheScalarPathsMessage) {
  // Aircraft 5 (in the first batch of type A) starts with no airspeed: the
  // kernel leaves its lane, chain.wrench throws, and the run stops with the
  // same status as the unbatched run.
  const FleetRun ref = fly(12, false, 3, {5}), run = fly(12, true, 3, {5});
  ASSERT_FALSE(ref.status.ok);
  EXPECT_EQ(run.status.reason, ref.status.reason);
  EXPECT_EQ(run.status.aircraft_id, 5);
  EXPECT_EQ(run.status.t_s, ref.status.t_s);
  EXPECT_NE(run.status.reason.find("airspeed"), std::string::npos) << run.status.reason;
  // Every aircraft got gravity only in the failing substep, batched or not.
  for (size_t i = 0; i < ref.final_states.size(); ++i)
    EXPECT_LT((run.final_states[i].v_B_m_s - ref.final_states[i].v_B_m_s).norm(), 1e-12) << "aircraft " << i;
}

TEST(BatchedWrench, OfTwoFailuresInASubstepTheLowerAircraftIsReportedAsWithoutBatching) {
  // Aircraft 7 (type A, whose batch of eight is evaluated first, at aircraft
  // 10) and aircraft 5 (type B, evaluated at the end of the pass) both fail:
  // the report names aircraft 5, as the unbatched pass does.
  const FleetRun ref = fly(12, false, 3, {5, 7}), run = fly(12, true, 3, {5, 7});
  ASSERT_FALSE(ref.status.ok);
  EXPECT_EQ(ref.status.aircraft_id, 5);
  EXPECT_EQ(run.status.aircraft_id, 5);
  EXPECT_EQ(run.status.reason, ref.status.reason);
}

}  // namespace
