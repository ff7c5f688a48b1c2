// Tests for plugin/aero_world.h: forces per Bullet substep, gravity, the B <-> P
// handling for Ixz != 0, aircraft lifetime, failure status and ground contact.
// Each test names its independent truth (closed-form discrete sums of
// semi-implicit Euler, conservation laws, an RK4 reference integration of
// Euler's equations, counting).
#include "bullet_test_world.h"
#include "plugin/aero_world.h"

#include "aero/aircraft.h"
#include "aero/rotation.h"
#include "plugin/principal_axes.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

namespace {

using plugin::AeroWorld;
using plugin::AircraftOptions;
using plugin::ContactPolicy;
using plugin::GyroscopicMode;
using plugin::UpAxis;
using plugin::Wrench;
using plugin::WrenchProvider;

constexpr double kG = 9.80665;

using test_bullet::Bullet;

// F-4C inertia (thesis data, as in world_frame_test.cpp), kg m^2.
aero::MassProperties f4c_mass() {
  aero::MassProperties m;
  m.mass_kg = 17000.0;
  m.Ixx_kg_m2 = 33898.0;
  m.Iyy_kg_m2 = 165669.0;
  m.Izz_kg_m2 = 189496.0;
  m.Ixz_kg_m2 = 2952.0;
  return m;
}

aero::MassProperties point_mass(double m_kg) {
  aero::MassProperties m;
  m.mass_kg = m_kg;
  m.Ixx_kg_m2 = m.Iyy_kg_m2 = m.Izz_kg_m2 = m_kg;
  return m;
}

aero::RigidBodyState at(const Eigen::Vector3d& p_N, const aero::EulerAngles& e = {}) {
  aero::RigidBodyState x;
  x.p_N_m = p_N;
  x.q_NB = aero::quaternion_from_euler(e);
  return x;
}

struct Zero : WrenchProvider {
  Wrench wrench_B(double, double, const plugin::BodyState&) override { return {}; }
};

struct Constant : WrenchProvider {
  Wrench w;
  explicit Constant(const Eigen::Vector3d& F_B) { w.F_B_N = F_B; }
  Wrench wrench_B(double, double, const plugin::BodyState&) override { return w; }
};

// F_N = -k p_N, handed over in B: depends on the state read in each substep.
struct Spring : WrenchProvider {
  double k;
  explicit Spring(double k_N_m) : k(k_N_m) {}
  Wrench wrench_B(double, double, const plugin::BodyState& x) override {
    Wrench w;
    w.F_B_N = x.R_NB.transpose() * (-k * x.p_N_m);
    return w;
  }
};

struct Recorder : WrenchProvider {
  struct Call { double t, dt; aero::RigidBodyState x; };
  std::vector<Call> calls;
  Wrench wrench_B(double t, double dt, const plugin::BodyState& x) override {
    calls.push_back({t, dt, x.rigid_body_state()});
    return {};
  }
};

struct ThrowsAfter : WrenchProvider {
  double t_throw;
  int calls = 0;
  explicit ThrowsAfter(double t) : t_throw(t) {}
  Wrench wrench_B(double t, double, const plugin::BodyState&) override {
    ++calls;
    if (t >= t_throw) throw std::runtime_error("stall below the model's validity");
    Wrench w;
    w.F_B_N = Eigen::Vector3d(0, 0, -1000.0);
    return w;
  }
};

// Steps with one pattern (timeStep, maxSubSteps) at a fixed substep h and
// records the state of aircraft `id` after every call.
std::vector<aero::RigidBodyState> run(Bullet& b, AeroWorld& aw, int id, int calls, double timeStep, int maxSub,
                                      double h) {
  std::vector<aero::RigidBodyState> out;
  for (int i = 0; i < calls; ++i) {
    b.world.stepSimulation(timeStep, maxSub, h);
    out.push_back(aw.state(id));
  }
  return out;
}

double max_diff(const std::vector<aero::RigidBodyState>& a, const std::vector<aero::RigidBodyState>& b,
                int stride_a, int stride_b) {
  double d = 0.0;
  for (size_t i = 0; (i + 1) * stride_a <= a.size() && (i + 1) * stride_b <= b.size(); ++i) {
    const auto& x = a[(i + 1) * stride_a - 1];
    const auto& y = b[(i + 1) * stride_b - 1];
    d = std::max({d, (x.p_N_m - y.p_N_m).cwiseAbs().maxCoeff(), (x.v_B_m_s - y.v_B_m_s).cwiseAbs().maxCoeff()});
  }
  return d;
}

// ---------------------------------------------------------------------------
// Substeps. Truth: semi-implicit Euler (Bullet's integrator) with a constant
// acceleration a over n substeps of h:  v_n = v_0 + n h a,
// p_n = p_0 + n h v_0 + h^2 a n (n + 1) / 2.
// ---------------------------------------------------------------------------
TEST(AeroWorld, SubstepsConstantForceSameForAnySteppingPattern) {
  const double m = 1000.0, h = 1.0 / 240;
  const Eigen::Vector3d F_B(300.0, 50.0, -0.6 * m * kG);  // thrust, side force, 60 % of the weight as lift
  const aero::EulerAngles e{0.1, 0.05, 0.3};
  const Eigen::Vector3d p0(0, 0, -1000.0);
  struct Pattern { double timeStep; int maxSub, calls, substeps_per_call; };
  const Pattern patterns[] = {{1.0 / 240, 1, 480, 1}, {1.0 / 120, 2, 240, 2}, {1.0 / 60, 4, 120, 4}};
  std::vector<std::vector<aero::RigidBodyState>> traj;
  for (const Pattern& pat : patterns) {
    Bullet b;
    AeroWorld aw(b.world, UpAxis::Z, kG);
    const int id = aw.add_aircraft(point_mass(m), at(p0, e), std::make_shared<Constant>(F_B));
    traj.push_back(run(b, aw, id, pat.calls, pat.timeStep, pat.maxSub, h));
    EXPECT_EQ(aw.substeps(), 480);
    EXPECT_NEAR(aw.time_s(), 2.0, 1e-12);
  }
  // Identical trajectories at the common times (every 4 substeps): bitwise.
  EXPECT_EQ(max_diff(traj[0], traj[2], 4, 1), 0.0);
  EXPECT_EQ(max_diff(traj[1], traj[2], 2, 1), 0.0);
  // Closed form.
  const Eigen::Quaterniond q = aero::quaternion_from_euler(e);
  const Eigen::Vector3d a_N = q * F_B / m + Eigen::Vector3d(0, 0, kG);
  for (int i = 0; i < 120; ++i) {
    const double n = 4.0 * (i + 1);
    const Eigen::Vector3d v = n * h * a_N, p = p0 + h * h * a_N * n * (n + 1) / 2;
    const auto& x = traj[2][i];
    ASSERT_LT((x.q_NB * x.v_B_m_s - v).norm(), 1e-12 * (1 + v.norm())) << "n = " << n;
    ASSERT_LT((x.p_N_m - p).norm(), 1e-12 * p.norm()) << "n = " << n;
  }
}

// The trap itself, without AeroWorld: a force applied in a raw pre-tick
// callback accumulates, substep k of a call sees k F (Bullet 3.24
// btDiscreteDynamicsWorld::stepSimulation clears forces once per call).
// Truth: that prediction, and a clear difference from the 1-substep pattern.
struct RawForce {
  btRigidBody* body = nullptr;
  btVector3 F_U;
};
void raw_pre_tick(btDynamicsWorld* w, btScalar) {
  auto* r = static_cast<RawForce*>(w->getWorldUserInfo());
  r->body->applyCentralForce(r->F_U);
}

TEST(AeroWorld, SubstepsTrapExistsWithoutClearing) {
  const double m = 1000.0, h = 1.0 / 240, Fz = 4000.0;  // upward force, Z-up world
  auto velocity_after = [&](double timeStep, int maxSub, int calls) {
    Bullet b;
    b.world.setGravity(btVector3(0, 0, -kG));
    btSphereShape shape(1.0);
    btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(m, nullptr, &shape, btVector3(m, m, m)));
    body.setActivationState(DISABLE_DEACTIVATION);
    b.world.addRigidBody(&body);
    RawForce r{&body, btVector3(0, 0, Fz)};
    b.world.setInternalTickCallback(&raw_pre_tick, &r, true);
    for (int i = 0; i < calls; ++i) b.world.stepSimulation(timeStep, maxSub, h);
    const double vz = body.getLinearVelocity().z();
    b.world.removeRigidBody(&body);
    return vz;
  };
  const double one = velocity_after(1.0 / 240, 1, 240);
  const double four = velocity_after(1.0 / 60, 4, 60);
  EXPECT_NEAR(one, 240 * h * (Fz / m - kG), 1e-10);                      // correct: F once per substep
  EXPECT_NEAR(four, 60 * h * (4 * -kG + (1 + 2 + 3 + 4) * Fz / m), 1e-10);  // accumulated: 1, 2, 3, 4 F
  EXPECT_GT(std::abs(four - one), 5.0);                                  // 6 m/s apart after 1 s
}

// A state-dependent force (spring F_N = -k p_N, from the state read in each
// substep) is also pattern-independent. Truth: the same semi-implicit Euler
// written out: v += h (-k/m p + g), p += h v.
TEST(AeroWorld, SubstepsSpringSameForAnySteppingPatternAndMatchesEuler) {
  const double m = 500.0, k = 2000.0, h = 1.0 / 240;
  const Eigen::Vector3d p0(3.0, -2.0, -10.0);
  std::vector<std::vector<aero::RigidBodyState>> traj;
  for (int sub : {1, 4}) {
    Bullet b;
    AeroWorld aw(b.world, UpAxis::Y, kG);
    const int id = aw.add_aircraft(point_mass(m), at(p0, {0.3, -0.2, 1.0}), std::make_shared<Spring>(k));
    traj.push_back(run(b, aw, id, 960 / sub, sub * h, sub, h));
  }
  EXPECT_LE(max_diff(traj[0], traj[1], 4, 1), 1e-12);
  Eigen::Vector3d p = p0, v = Eigen::Vector3d::Zero();
  double worst = 0.0;
  for (int n = 1; n <= 960; ++n) {
    v += h * (-k / m * p + Eigen::Vector3d(0, 0, kG));
    p += h * v;
    const auto& x = traj[0][n - 1];
    worst = std::max({worst, (x.p_N_m - p).norm(), (x.q_NB * x.v_B_m_s - v).norm()});
  }
  EXPECT_LT(worst, 1e-11);
}

// ---------------------------------------------------------------------------
// Gravity, both up axes, first substep included. Truth: v_n = n h g,
// p_n = p_0 + h^2 g n (n + 1) / 2 along +z_N.
// ---------------------------------------------------------------------------
TEST(AeroWorld, GravityFreeFallBothUpAxesFirstSubstepIncluded) {
  const double h = 1.0 / 240;
  for (UpAxis up : {UpAxis::Y, UpAxis::Z}) {
    Bullet b;
    b.world.setGravity(btVector3(0, -10, 0));  // Bullet's default; AeroWorld's own g must win for aircraft
    AeroWorld aw(b.world, up, kG, /*set_world_gravity=*/false);
    const Eigen::Vector3d p0(5, 6, -100);
    const int id = aw.add_aircraft(point_mass(800.0), at(p0, {0.2, 0.1, -0.5}), std::make_shared<Zero>());
    // First substep, inside a 4-substep call: exactly one g h (not 0, not 2).
    b.world.stepSimulation(h, 4, h);
    aero::RigidBodyState x = aw.state(id);
    EXPECT_NEAR((x.q_NB * x.v_B_m_s - Eigen::Vector3d(0, 0, kG * h)).norm(), 0.0, 1e-15) << to_string(up);
    EXPECT_NEAR((x.p_N_m - p0 - Eigen::Vector3d(0, 0, kG * h * h)).norm(), 0.0, 1e-13);
    for (int i = 0; i < 60; ++i) b.world.stepSimulation(1.0 / 60, 4, h);
    const double n = 241;
    x = aw.state(id);
    EXPECT_NEAR((x.q_NB * x.v_B_m_s - Eigen::Vector3d(0, 0, n * h * kG)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((x.p_N_m - p0 - Eigen::Vector3d(0, 0, h * h * kG * n * (n + 1) / 2)).norm(), 0.0, 1e-11);
    EXPECT_NEAR(aw.time_s(), n * h, 1e-12);
  }
}

// ---------------------------------------------------------------------------
// Torque-free F-4C (Ixz != 0). Truths: angular momentum L_N = R_NB I_B w_B and
// energy T = w_B . I_B w_B / 2 are constant; w_B(t) from RK4 (h = 1e-4) of
// I_B w' = -w x I_B w with the full tensor including Ixz.
// ---------------------------------------------------------------------------
struct TorqueFreeErrors {
  double L_rel = 0, T_rel = 0, w_abs = 0;  // max over 20 s
};

enum class Build { AddAircraft, AttachCorrect, AttachIdentityQbp };

TorqueFreeErrors torque_free(double hz, GyroscopicMode mode, Build build = Build::AddAircraft,
                             double max_gyro = -1.0) {
  const aero::MassProperties mass = f4c_mass();
  const Eigen::Matrix3d I = mass.inertia_B(), I_inv = I.inverse();
  const Eigen::Vector3d w0(0.5, 0.2, -0.3);
  aero::RigidBodyState x0 = at(Eigen::Vector3d(0, 0, -3000), {0.1, 0.2, 0.3});
  x0.w_B_rad_s = w0;

  Bullet b;
  if (max_gyro > 0) b.world.getSolverInfo().m_maxGyroscopicForce = max_gyro;
  AeroWorld aw(b.world, UpAxis::Z, 0.0);
  AircraftOptions opt;
  opt.gyroscopic = mode;
  btSphereShape sphere(1.0);
  std::unique_ptr<btRigidBody> user_body;
  int id = -1;
  if (build == Build::AddAircraft) {
    id = aw.add_aircraft(mass, x0, std::make_shared<Zero>(), opt);
  } else {
    // The user's own body with the principal moments. Correct: oriented as P
    // (q_UP = q_UN q_NB q_BP), q_BP handed over. Wrong: oriented as B (as if
    // B were principal), q_BP = identity handed over.
    const plugin::PrincipalAxes ax = plugin::principal_axes(mass);
    const Eigen::Quaterniond q_BP = build == Build::AttachCorrect ? ax.q_BP : Eigen::Quaterniond::Identity();
    user_body = std::make_unique<btRigidBody>(
        btRigidBody::btRigidBodyConstructionInfo(mass.mass_kg, nullptr, &sphere, plugin::bullet_local_inertia(ax)));
    user_body->setWorldTransform(aw.frame().world_transform(x0.p_N_m, x0.q_NB, q_BP));
    user_body->setAngularVelocity(aw.frame().body_to_world(w0, x0.q_NB));
    b.world.addRigidBody(user_body.get());
    id = aw.attach_aircraft(*user_body, q_BP, std::make_shared<Zero>(), opt);
  }

  auto L_N = [&](const aero::RigidBodyState& x) { return Eigen::Vector3d(x.q_NB * (I * x.w_B_rad_s)); };
  auto energy = [&](const Eigen::Vector3d& w) { return 0.5 * w.dot(I * w); };
  const Eigen::Vector3d L0 = L_N(x0);
  const double T0 = energy(w0);
  auto f = [&](const Eigen::Vector3d& w) -> Eigen::Vector3d { return I_inv * (-w.cross(I * w)); };

  // Compare every 0.025 s: a whole number of steps of 1/240, 1/480, 1/1000, 1/2000 and 1e-4.
  const int bullet_steps = static_cast<int>(std::lround(hz * 0.025)), ref_steps = 250;
  const double dt = 1.0 / hz, hr = 0.025 / ref_steps;
  Eigen::Vector3d w_ref = w0;
  TorqueFreeErrors err;
  for (int sample = 0; sample < 800; ++sample) {
    for (int i = 0; i < bullet_steps; ++i) b.world.stepSimulation(dt, 1, dt);
    for (int i = 0; i < ref_steps; ++i) {
      const Eigen::Vector3d k1 = f(w_ref), k2 = f(w_ref + hr / 2 * k1), k3 = f(w_ref + hr / 2 * k2),
                            k4 = f(w_ref + hr * k3);
      w_ref += hr / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    const aero::RigidBodyState x = aw.state(id);
    err.L_rel = std::max(err.L_rel, (L_N(x) - L0).norm() / L0.norm());
    err.T_rel = std::max(err.T_rel, std::abs(energy(x.w_B_rad_s) - T0) / T0);
    err.w_abs = std::max(err.w_abs, (x.w_B_rad_s - w_ref).norm());
  }
  if (user_body) {
    aw.remove_aircraft(id);
    b.world.removeRigidBody(user_body.get());
  }
  return err;
}

void print(const char* what, double hz, const TorqueFreeErrors& e) {
  std::printf("  [%s %6.0f Hz] max |dL_N|/|L| = %.3e, max |dT|/T = %.3e, max |w_B - w_ref| = %.3e rad/s\n", what, hz,
              e.L_rel, e.T_rel, e.w_abs);
}

TEST(AeroWorld, TorqueFreeImplicitBodyConservesAndConvergesFirstOrder) {
  const TorqueFreeErrors e240 = torque_free(240, GyroscopicMode::ImplicitBody);
  const TorqueFreeErrors e1000 = torque_free(1000, GyroscopicMode::ImplicitBody);
  print("implicit body", 240, e240);
  print("implicit body", 1000, e1000);
  // Measured (Bullet 3.24 double, 20 s): 240 Hz |dL|/L 5.7e-3, |dT|/T 9.3e-3, |dw| 2.4e-3 rad/s;
  // 1000 Hz 1.37e-3, 2.25e-3, 5.7e-4 rad/s (|w| = 0.62 rad/s). Tolerances: measured + ~20 %.
  EXPECT_LT(e240.L_rel, 7e-3);
  EXPECT_LT(e240.T_rel, 1.1e-2);
  EXPECT_LT(e240.w_abs, 3e-3);
  EXPECT_LT(e1000.L_rel, 1.7e-3);
  EXPECT_LT(e1000.T_rel, 2.7e-3);
  EXPECT_LT(e1000.w_abs, 7e-4);
  // First order: the error falls as the step, 1000/240 = 4.17 (measured 4.15 for all three).
  for (double ratio : {e240.L_rel / e1000.L_rel, e240.T_rel / e1000.T_rel, e240.w_abs / e1000.w_abs}) {
    EXPECT_GT(ratio, 3.7);
    EXPECT_LT(ratio, 4.6);
  }
}

TEST(AeroWorld, TorqueFreeOtherGyroscopicModes) {
  const TorqueFreeErrors body = torque_free(240, GyroscopicMode::ImplicitBody);
  const TorqueFreeErrors world = torque_free(240, GyroscopicMode::ImplicitWorld);
  const TorqueFreeErrors expl = torque_free(240, GyroscopicMode::Explicit);  // clamp 100 N m (Bullet default)
  const TorqueFreeErrors expl_free = torque_free(240, GyroscopicMode::Explicit, Build::AddAircraft, 1e30);
  const TorqueFreeErrors none = torque_free(240, GyroscopicMode::None);
  print("implicit world", 240, world);
  print("explicit, clamp 100", 240, expl);
  print("explicit, no clamp", 240, expl_free);
  print("none", 240, none);
  EXPECT_LT(world.w_abs, 3 * body.w_abs);
  EXPECT_GT(expl.w_abs, 10 * body.w_abs);  // the clamp removes most of w x I w for an aircraft
  EXPECT_GT(none.w_abs, 10 * body.w_abs);
}

TEST(AeroWorld, TorqueFreePrincipalAxesHandling) {
  // The user's own body, built right, is the same as add_aircraft's.
  const TorqueFreeErrors added = torque_free(1000, GyroscopicMode::ImplicitBody);
  const TorqueFreeErrors attached = torque_free(1000, GyroscopicMode::ImplicitBody, Build::AttachCorrect);
  const TorqueFreeErrors wrong = torque_free(1000, GyroscopicMode::ImplicitBody, Build::AttachIdentityQbp);
  print("attach, q_BP right", 1000, attached);
  print("attach, q_BP = 1 (wrong)", 1000, wrong);
  EXPECT_NEAR(attached.w_abs, added.w_abs, 1e-9);
  EXPECT_GT(wrong.w_abs, 10 * added.w_abs);
}

// Truth: Bullet 3.24's scheme written out (btSequentialImpulseConstraintSolver::
// convertBodies + btRigidBody::computeGyroscopicImpulseImplicit_Body + writeBackBodies
// + btTransformUtil::integrateTransform), in N and P with Eigen, per step h:
//   w_P = R_NP^T w_N;  w_P -= J^-1 h w_P x I_P w_P,  J = I_P + h ([w_P]x I_P - [I_P w_P]x)
//   w_N = R_NP w_P;    q_NP <- exp(w_N h / 2) q_NP  (normalized)
// AeroWorld's w_B must equal q_BP w_P: the whole error above is Bullet's
// integrator, none comes from the frame handling.
TEST(AeroWorld, TorqueFreeEqualsBulletsSchemeWrittenOut) {
  const aero::MassProperties mass = f4c_mass();
  const plugin::PrincipalAxes ax = plugin::principal_axes(mass);
  const Eigen::Matrix3d I_P = ax.I_P_kg_m2.asDiagonal();
  aero::RigidBodyState x0 = at(Eigen::Vector3d(0, 0, -3000), {0.1, 0.2, 0.3});
  x0.w_B_rad_s = Eigen::Vector3d(0.5, 0.2, -0.3);
  const double h = 1.0 / 240;
  Bullet b;
  AeroWorld aw(b.world, UpAxis::Y, 0.0);
  const int id = aw.add_aircraft(mass, x0, std::make_shared<Zero>());
  Eigen::Quaterniond q_NP = x0.q_NB * ax.q_BP;
  Eigen::Vector3d w_N = x0.q_NB * x0.w_B_rad_s;
  double worst = 0.0;
  for (int n = 0; n < 4800; ++n) {
    b.world.stepSimulation(h, 1, h);
    Eigen::Vector3d w_P = q_NP.conjugate() * w_N;
    const Eigen::Matrix3d J = I_P + h * (aero::skew(w_P) * I_P - aero::skew(I_P * w_P));
    w_P -= J.lu().solve(h * w_P.cross(I_P * w_P));
    w_N = q_NP * w_P;
    const double angle = w_N.norm() * h;
    q_NP = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, w_N.normalized())) * q_NP).normalized();
    const Eigen::Vector3d w_B = ax.q_BP * w_P;
    worst = std::max(worst, (aw.state(id).w_B_rad_s - w_B).norm());
  }
  std::printf("  [Bullet scheme written out] max |w_B(AeroWorld) - w_B(scheme)| = %.2e rad/s over 20 s\n", worst);
  EXPECT_LT(worst, 1e-10);
}

// ---------------------------------------------------------------------------
// Lifetime, sleeping, failures, contact, calls.
// ---------------------------------------------------------------------------
TEST(AeroWorld, AddAndRemoveDuringRun) {
  Bullet b;
  AeroWorld aw(b.world, UpAxis::Z, kG);
  auto r0 = std::make_shared<Recorder>(), r1 = std::make_shared<Recorder>();
  const int a = aw.add_aircraft(point_mass(100), at({0, 0, -100}), r0);
  for (int i = 0; i < 10; ++i) b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240);
  const int c = aw.add_aircraft(point_mass(100), at({50, 0, -100}), r1);
  EXPECT_NE(a, c);
  EXPECT_EQ(b.world.getNumCollisionObjects(), 2);
  for (int i = 0; i < 10; ++i) b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240);
  aw.remove_aircraft(a);
  EXPECT_EQ(b.world.getNumCollisionObjects(), 1);
  EXPECT_FALSE(aw.has_aircraft(a));
  EXPECT_THROW(aw.remove_aircraft(a), std::out_of_range);
  for (int i = 0; i < 10; ++i) b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240);
  EXPECT_EQ(r0->calls.size(), 80u);
  EXPECT_EQ(r1->calls.size(), 80u);
  EXPECT_NEAR(r1->calls.front().t, 40.0 / 240, 1e-12);
  // The second aircraft fell freely from its add time: 80 substeps (truth: the discrete sum).
  const double n = 80, h = 1.0 / 240;
  EXPECT_NEAR(aw.state(c).p_N_m.z(), -100 + h * h * kG * n * (n + 1) / 2, 1e-10);
  // The user takes the body out of the world: no more calls, removal is still safe.
  b.world.removeRigidBody(&aw.body(c));
  b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240);
  EXPECT_EQ(r1->calls.size(), 80u);
  EXPECT_NO_THROW(aw.remove_aircraft(c));
  EXPECT_EQ(b.world.getNumCollisionObjects(), 0);
  EXPECT_TRUE(aw.status().ok);
}

TEST(AeroWorld, BodiesNeverDeactivate) {
  Bullet b;
  AeroWorld aw(b.world, UpAxis::Z, 0.0);  // no gravity: both bodies rest, nothing touches
  const int id = aw.add_aircraft(point_mass(100), at({0, 0, -10}), std::make_shared<Zero>());
  btSphereShape shape(0.5);
  btRigidBody plain(btRigidBody::btRigidBodyConstructionInfo(1.0, nullptr, &shape, btVector3(1, 1, 1)));
  plain.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(100, 0, 10)));
  b.world.addRigidBody(&plain);
  for (int i = 0; i < 600; ++i) b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240);
  EXPECT_EQ(plain.getActivationState(), ISLAND_SLEEPING);  // the control: Bullet does put bodies to sleep
  EXPECT_EQ(aw.body(id).getActivationState(), DISABLE_DEACTIVATION);
  EXPECT_TRUE(aw.body(id).isActive());
  b.world.removeRigidBody(&plain);
}

TEST(AeroWorld, ProviderThrowingSetsStatusAndBulletKeepsRunning) {
  Bullet b;
  AeroWorld aw(b.world, UpAxis::Y, kG);
  auto p = std::make_shared<ThrowsAfter>(0.5);
  const int id = aw.add_aircraft(point_mass(100), at({0, 0, -100}), p);
  for (int i = 0; i < 60; ++i) EXPECT_NO_THROW(b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240));
  ASSERT_FALSE(aw.status().ok);
  EXPECT_EQ(aw.status().aircraft_id, id);
  EXPECT_NEAR(aw.status().t_s, 0.5, 1e-9);
  EXPECT_NE(aw.status().reason.find("stall below the model's validity"), std::string::npos) << aw.status().reason;
  EXPECT_EQ(p->calls, 121);  // substeps 0..120; none after the failure
  // After the failure: gravity only (truth: one substep changes v by g h).
  const double vz = aw.state(id).v_B_m_s.z();
  b.world.stepSimulation(1.0 / 240, 1, 1.0 / 240);
  EXPECT_NEAR(aw.state(id).v_B_m_s.z() - vz, kG / 240, 1e-12);
}

TEST(AeroWorld, NonFiniteWrenchAndStateSetStatus) {
  struct NaNWrench : WrenchProvider {
    Wrench wrench_B(double, double, const plugin::BodyState&) override {
      Wrench w;
      w.M_B_N_m.y() = std::numeric_limits<double>::quiet_NaN();
      return w;
    }
  };
  {
    Bullet b;
    AeroWorld aw(b.world, UpAxis::Z, kG);
    aw.add_aircraft(point_mass(100), at({0, 0, -100}), std::make_shared<Zero>());
    const int id = aw.add_aircraft(point_mass(100), at({10, 0, -100}), std::make_shared<NaNWrench>());
    EXPECT_NO_THROW(b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240));
    ASSERT_FALSE(aw.status().ok);
    EXPECT_EQ(aw.status().aircraft_id, id);
    EXPECT_NE(aw.status().reason.find("non-finite wrench"), std::string::npos) << aw.status().reason;
    EXPECT_TRUE(aw.body(id).getAngularVelocity().isZero());  // the NaN never reached Bullet
  }
  {
    Bullet b;
    AeroWorld aw(b.world, UpAxis::Z, kG);
    const int id = aw.add_aircraft(point_mass(100), at({0, 0, -100}), std::make_shared<Zero>());
    aw.body(id).setLinearVelocity(btVector3(std::numeric_limits<double>::infinity(), 0, 0));
    EXPECT_NO_THROW(b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240));
    ASSERT_FALSE(aw.status().ok);
    EXPECT_NE(aw.status().reason.find("non-finite state"), std::string::npos) << aw.status().reason;
    EXPECT_EQ(aw.status().t_s, 0.0);
  }
}

// Truth: free fall of the box's bottom face onto the plane z_U = 0:
// t = sqrt(2 (h0 - c) / g), detected within a few substeps.
TEST(AeroWorld, GroundContactStopsRunWithTimeAndId) {
  for (ContactPolicy policy : {ContactPolicy::StopRun, ContactPolicy::Physical}) {
    Bullet b;
    AeroWorld aw(b.world, UpAxis::Z, kG);
    btStaticPlaneShape plane(btVector3(0, 0, 1), 0.0);
    btRigidBody ground(btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, &plane));
    b.world.addRigidBody(&ground);
    AircraftOptions opt;
    opt.contact = policy;
    opt.box_half_extents_P_m = Eigen::Vector3d(2.0, 1.5, 0.5);
    // Id 0 is added and removed before any step (ids are never reused): the faller is aircraft 1.
    aw.add_aircraft(point_mass(1000), at({0, 0, -0.5}), std::make_shared<Zero>());
    aw.remove_aircraft(0);
    const int id = aw.add_aircraft(point_mass(1000), at({0, 0, -5.5}), std::make_shared<Zero>(), opt);
    for (int i = 0; i < 120 && aw.status().ok; ++i) EXPECT_NO_THROW(b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240));
    aw.check_contacts();
    if (policy == ContactPolicy::StopRun) {
      ASSERT_FALSE(aw.status().ok);
      const double t_touch = std::sqrt(2 * 5.0 / kG);
      EXPECT_EQ(aw.status().aircraft_id, id);
      EXPECT_EQ(aw.status().other_body, ground.getWorldArrayIndex());
      EXPECT_GE(aw.status().t_s, t_touch - 2.0 / 240);
      EXPECT_LE(aw.status().t_s, t_touch + 3.0 / 240);
      EXPECT_NE(aw.status().reason.find("aircraft 1 touched body 0 (static) at t = "), std::string::npos)
          << aw.status().reason;
      std::printf("  [contact] %s (free-fall truth t = %.4f s)\n", aw.status().reason.c_str(), t_touch);
    } else {
      EXPECT_TRUE(aw.status().ok);
      EXPECT_NEAR(aw.state(id).altitude_m(), 0.5, 0.05);  // resting on the plane
    }
    aw.remove_aircraft(id);
    b.world.removeRigidBody(&ground);
  }
}

// Truth: kinematics. Both boxes fall alike, so only the closing speed counts:
// the 6 m gap between the faces (centres 10 m apart, half lengths 2 m) closes
// at 20 m/s in 0.3 s. Of two aircraft in one contact the lower id stopping
// on contact is reported, and the message names the other aircraft.
TEST(AeroWorld, AircraftTouchingAircraftReportsTheLowerStoppingIdAndNamesTheOther) {
  for (ContactPolicy first : {ContactPolicy::StopRun, ContactPolicy::Physical}) {
    Bullet b;
    AeroWorld aw(b.world, UpAxis::Z, kG);
    AircraftOptions opt;
    opt.box_half_extents_P_m = Eigen::Vector3d(2.0, 1.5, 0.5);
    AircraftOptions opt0 = opt;
    opt0.contact = first;
    const int a0 = aw.add_aircraft(point_mass(1000), at({0, 0, -100}), std::make_shared<Zero>(), opt0);
    const int a1 = aw.add_aircraft(point_mass(1000), at({10, 0, -100}), std::make_shared<Zero>(), opt);
    aw.body(a0).setLinearVelocity(btVector3(20, 0, 0));  // +x_U = north
    for (int i = 0; i < 60 && aw.status().ok; ++i) b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240);
    ASSERT_FALSE(aw.status().ok);
    const int stopped = first == ContactPolicy::StopRun ? a0 : a1, other = stopped == a0 ? a1 : a0;
    EXPECT_EQ(aw.status().aircraft_id, stopped);
    EXPECT_EQ(aw.status().other_body, aw.body(other).getWorldArrayIndex());
    EXPECT_NEAR(aw.status().t_s, 0.3, 3.0 / 240);
    const std::string expected = "aircraft " + std::to_string(stopped) + " touched aircraft " + std::to_string(other) +
                                 " (body " + std::to_string(aw.body(other).getWorldArrayIndex()) + ") at t = ";
    EXPECT_NE(aw.status().reason.find(expected), std::string::npos) << aw.status().reason;
  }
}

// Truth: counting. Bullet's substep count per call is int(localTime / h)
// clamped to maxSubSteps (stepSimulation returns the unclamped count).
TEST(AeroWorld, ProviderCalledOncePerSubstepWithItsTimeAndStep) {
  Bullet b;
  AeroWorld aw(b.world, UpAxis::Z, kG);
  auto r = std::make_shared<Recorder>();
  aw.add_aircraft(point_mass(100), at({0, 0, -1000}), r);
  const double h = 1.0 / 240;
  int expected = 0;
  for (int i = 0; i < 30; ++i) expected += std::min(4, b.world.stepSimulation(1.0 / 60, 4, h));
  for (int i = 0; i < 30; ++i) expected += std::min(10, b.world.stepSimulation(1.0 / 100, 10, h));  // remainders
  EXPECT_EQ(b.world.stepSimulation(0.5, 2, h), 120);  // clamped: 2 substeps run, 120 claimed
  expected += 2;
  const size_t fixed = r->calls.size();
  b.world.stepSimulation(0.013, 0);  // variable step: one substep of 0.013 s
  expected += 1;
  ASSERT_EQ(static_cast<int>(r->calls.size()), expected);
  ASSERT_EQ(aw.substeps(), expected);
  double t = 0;
  for (size_t i = 0; i < r->calls.size(); ++i) {
    const double dt = i == fixed ? 0.013 : h;
    EXPECT_EQ(r->calls[i].dt, dt);
    EXPECT_NEAR(r->calls[i].t, t, 1e-12);
    t += dt;
  }
  EXPECT_NEAR(aw.time_s(), t, 1e-12);
  // The state handed over is the state at t, after n substeps: z_N = z0 + h^2 g n (n + 1) / 2.
  const double n = 50;
  EXPECT_NEAR(r->calls[50].x.p_N_m.z(), -1000 + h * h * kG * n * (n + 1) / 2, 1e-9);
}

// A user pre-tick callback installed before AeroWorld keeps running, after
// AeroWorld's work, with the user's world pointer; it is restored afterwards.
struct UserTick {
  int calls = 0;
};
void user_pre_tick(btDynamicsWorld* w, btScalar) { ++static_cast<UserTick*>(w->getWorldUserInfo())->calls; }

TEST(AeroWorld, ChainsPreviousPreTickCallbackAndRestoresIt) {
  Bullet b;
  UserTick u;
  b.world.setInternalTickCallback(&user_pre_tick, &u, true);
  {
    AeroWorld aw(b.world, UpAxis::Z, kG);
    EXPECT_TRUE(aw.callback_installed());
    EXPECT_EQ(aw.chained_pre_tick(), &user_pre_tick);
    EXPECT_EQ(b.world.getWorldUserInfo(), &u);
    EXPECT_THROW(AeroWorld(b.world, UpAxis::Z, kG), std::logic_error);  // one per world
    b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240);
    EXPECT_EQ(u.calls, 4);
    EXPECT_EQ(aw.substeps(), 4);
  }
  b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240);  // AeroWorld gone: the user's callback is back
  EXPECT_EQ(u.calls, 8);
}

}  // namespace
