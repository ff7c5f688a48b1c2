// Tests for plugin/world_frame.h: the fixed rotation between NED (N) and the
// Bullet world (U), checked with definitions, with gravity inside a real
// btDiscreteDynamicsWorld, and with a known attitude.
#include "plugin/world_frame.h"
#include "tests/test_constants.h"

#include "aero/aircraft.h"
#include "aero/rotation.h"
#include "plugin/principal_axes.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

namespace {

using plugin::UpAxis;
using plugin::WorldFrame;


Eigen::Vector3d E(const btVector3& v) { return plugin::as_eigen(v); }

// F-4C inertia (thesis data, as given for aerobullet): kg m^2.
aero::MassProperties frame_f4c_mass() {
  aero::MassProperties m;
  m.mass_kg = 17000.0;  // not used by these tests beyond being positive
  m.Ixx_kg_m2 = 33898.0;
  m.Iyy_kg_m2 = 165669.0;
  m.Izz_kg_m2 = 189496.0;
  m.Ixz_kg_m2 = 2952.0;
  return m;
}

// A Bullet world with one dynamic body and nothing else to collide with.
struct OneBodyWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btSphereShape shape{0.5};
  std::unique_ptr<btRigidBody> body;

  OneBodyWorld(double mass_kg, const btVector3& local_inertia, const btTransform& start) {
    btRigidBody::btRigidBodyConstructionInfo info(mass_kg, nullptr, &shape, local_inertia);
    body = std::make_unique<btRigidBody>(info);
    body->setWorldTransform(start);
    body->setActivationState(DISABLE_DEACTIVATION);  // design.md: aircraft bodies never sleep
    body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
    world.addRigidBody(body.get());
  }
  ~OneBodyWorld() { world.removeRigidBody(body.get()); }

  // n fixed steps of dt, one Bullet substep per call (m_localTime stays exact:
  // dt / dt = 1 substep, remainder 0).
  int step(int n, double dt) {
    int substeps = 0;
    for (int i = 0; i < n; ++i) substeps += world.stepSimulation(dt, 1, dt);
    return substeps;
  }
};

class WorldFrameBothAxes : public ::testing::TestWithParam<UpAxis> {};

// ---- Library precision -------------------------------------------------------

TEST(BulletPrecision, LibraryAndHeadersAgreeOnDouble) {
  // GIVEN the compile flag -DBT_USE_DOUBLE_PRECISION (static_assert in world_frame.h)
  EXPECT_EQ(sizeof(btScalar), sizeof(double));
  EXPECT_EQ(btIsDoublePrecision(), 1);
  // WHEN a double is stored and read back through code compiled into the
  // library (btDiscreteDynamicsWorld::setGravity/getGravity live in
  // libBulletDynamics, not in headers)
  OneBodyWorld w(1.0, btVector3(0.1, 0.1, 0.1), btTransform::getIdentity());
  const btVector3 g(0.1, 0.2, 1.0 / 3.0);
  w.world.setGravity(g);
  // THEN it comes back bit for bit (a float library would round or misread it).
  EXPECT_EQ(w.world.getGravity().x(), 0.1);
  EXPECT_EQ(w.world.getGravity().y(), 0.2);
  EXPECT_EQ(w.world.getGravity().z(), 1.0 / 3.0);
}

TEST(BulletPrecision, DefaultGravityIsYDown) {
  // Bullet's btDiscreteDynamicsWorld constructor sets gravity (0, -10, 0): its
  // default world is Y-up, which UpAxis::Y matches.
  OneBodyWorld w(1.0, btVector3(0.1, 0.1, 0.1), btTransform::getIdentity());
  EXPECT_EQ(w.world.getGravity(), btVector3(0, -10, 0));
  const Eigen::Vector3d g_N = WorldFrame(UpAxis::Y).to_ned(w.world.getGravity());
  EXPECT_EQ(g_N, Eigen::Vector3d(0, 0, 10));
}

// ---- Definitions (README "Bullet world axes") ------------------------------------

TEST(WorldFrame, ZUpIsNorthWestUp) {
  const WorldFrame f(UpAxis::Z);
  EXPECT_EQ(E(f.to_world({1, 0, 0})), Eigen::Vector3d(1, 0, 0));   // north -> +x_U
  EXPECT_EQ(E(f.to_world({0, 1, 0})), Eigen::Vector3d(0, -1, 0));  // east  -> -y_U (y_U = west)
  EXPECT_EQ(E(f.to_world({0, 0, 1})), Eigen::Vector3d(0, 0, -1));  // down  -> -z_U (z_U = up)
  EXPECT_EQ(E(f.gravity_world(9.81)), Eigen::Vector3d(0, 0, -9.81));
}

TEST(WorldFrame, YUpIsNorthUpEast) {
  const WorldFrame f(UpAxis::Y);
  EXPECT_EQ(E(f.to_world({1, 0, 0})), Eigen::Vector3d(1, 0, 0));   // north -> +x_U
  EXPECT_EQ(E(f.to_world({0, 1, 0})), Eigen::Vector3d(0, 0, 1));   // east  -> +z_U
  EXPECT_EQ(E(f.to_world({0, 0, 1})), Eigen::Vector3d(0, -1, 0));  // down  -> -y_U (y_U = up)
  EXPECT_EQ(E(f.gravity_world(9.81)), Eigen::Vector3d(0, -9.81, 0));
}

TEST_P(WorldFrameBothAxes, RotationIsProperAndMatchesItsQuaternion) {
  const WorldFrame f(GetParam());
  const Eigen::Matrix3d& R = f.R_UN();
  EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(R.determinant(), 1.0);  // right-handed U: pseudovectors need no sign flip
  EXPECT_NEAR((f.q_UN().toRotationMatrix() - R).norm(), 0.0, 1e-15);
  EXPECT_NEAR(f.q_UN().norm(), 1.0, 1e-15);
  // The component-wise to_world is the matrix R_UN.
  const Eigen::Vector3d v(1.5, -2.25, 3.125);
  EXPECT_EQ(E(f.to_world(v)), R * v);
  EXPECT_EQ(f.to_ned(f.to_world(v)), R.transpose() * (R * v));
  // Same x axis (north) for both choices.
  EXPECT_EQ(R.row(0), Eigen::RowVector3d(1, 0, 0));
}

TEST_P(WorldFrameBothAxes, RoundTripsAreExact) {
  const WorldFrame f(GetParam());
  const std::vector<Eigen::Vector3d> vs = {
      {0, 0, 0}, {1, 2, 3}, {-4.5, 0.25, 1e-300}, {1e12, -3e-7, 123.456}, {-0.1, -0.2, -0.3}};
  for (const auto& v_N : vs) {
    EXPECT_EQ(f.to_ned(f.to_world(v_N)), v_N);
    EXPECT_EQ(f.position_to_ned(f.position_to_world(v_N)), v_N);
    const btVector3 v_U = plugin::as_bt(v_N);  // any U vector
    EXPECT_EQ(f.to_world(f.to_ned(v_U)), v_U);
  }
}

TEST_P(WorldFrameBothAxes, OrientationRoundTrips) {
  const WorldFrame f(GetParam());
  const Eigen::Quaterniond q_BP = plugin::principal_axes(frame_f4c_mass()).q_BP;
  for (double phi : {-170.0, -30.0, 0.0, 45.0}) {
    for (double theta : {-89.0, -10.0, 0.0, 30.0, 80.0}) {
      for (double psi : {-179.0, 0.0, 90.0, 135.0}) {
        const Eigen::Quaterniond q_NB = aero::quaternion_from_euler({phi * kDeg, theta * kDeg, psi * kDeg});
        for (const auto& qbp : {Eigen::Quaterniond::Identity(), q_BP}) {
          const btQuaternion q_UP = f.world_orientation(q_NB, qbp);
          EXPECT_NEAR(q_UP.length(), 1.0, 1e-15);
          const Eigen::Quaterniond back = f.ned_orientation(q_UP, qbp);
          EXPECT_LT(back.angularDistance(q_NB), 1e-14) << phi << " " << theta << " " << psi;
          // U -> N -> U as well.
          EXPECT_LT(plugin::as_eigen(f.world_orientation(back, qbp)).angularDistance(plugin::as_eigen(q_UP)), 1e-14);
        }
      }
    }
  }
}

TEST_P(WorldFrameBothAxes, BodyVectorsRoundTrip) {
  const WorldFrame f(GetParam());
  const Eigen::Quaterniond q_NB = aero::quaternion_from_euler({20 * kDeg, -15 * kDeg, 200 * kDeg});
  const Eigen::Vector3d v_B(3, -1, 0.5);
  EXPECT_NEAR((f.world_to_body(f.body_to_world(v_B, q_NB), q_NB) - v_B).norm(), 0.0, 1e-14);
  EXPECT_NEAR((f.to_ned(f.body_to_world(v_B, q_NB)) - q_NB * v_B).norm(), 0.0, 1e-14);
}

// ---- Gravity in a real Bullet world ----------------------------------------------

TEST_P(WorldFrameBothAxes, FreeFallGoesDownInNed) {
  // GIVEN one free body (mass 1 kg) in a Bullet world with gravity_world(9.81),
  // starting at the origin with v_N = (10, 5, 0) m/s
  const WorldFrame f(GetParam());
  const double g = 9.81, dt = 1.0 / 240.0;
  const int n = 240;  // t = 1 s
  OneBodyWorld w(1.0, btVector3(0.1, 0.1, 0.1), btTransform::getIdentity());
  w.world.setGravity(f.gravity_world(g));
  const Eigen::Vector3d v0_N(10.0, 5.0, 0.0);
  w.body->setLinearVelocity(f.to_world(v0_N));

  // WHEN stepped for 1 s in fixed 1/240 s steps
  ASSERT_EQ(w.step(n, dt), n);

  // THEN, converted back to N, it moved north and east at v0 and fell "down".
  // Bullet integrates semi-implicitly (solver: v += F/m dt, then
  // integrateTransforms: x += v_new dt), so the exact discrete result is
  //   v_n = n g dt,   x_n = sum_{k=1..n} k g dt^2 = g dt^2 n (n+1) / 2,
  // which exceeds the closed form 1/2 g t^2 = 4.905 m by g t dt / 2 (first order in dt).
  double v = 0.0, x = 0.0;
  for (int k = 0; k < n; ++k) {
    v += g * dt;
    x += v * dt;
  }
  EXPECT_NEAR(x, g * dt * dt * n * (n + 1) / 2.0, 1e-12);

  const Eigen::Vector3d p_N = f.position_to_ned(w.body->getCenterOfMassPosition());
  const Eigen::Vector3d v_N = f.to_ned(w.body->getLinearVelocity());
  const double t = n * dt;
  EXPECT_NEAR(p_N.z(), x, 1e-12);                 // tight: the discrete sum
  EXPECT_NEAR(p_N.z(), 0.5 * g * t * t, g * t * dt);  // loose: the closed form 4.905 m
  EXPECT_NEAR(p_N.z() - 0.5 * g * t * t, g * t * dt / 2.0, 1e-12);  // the first-order error itself
  EXPECT_NEAR(p_N.x(), v0_N.x() * t, 1e-12);
  EXPECT_NEAR(p_N.y(), v0_N.y() * t, 1e-12);
  EXPECT_NEAR(v_N.z(), g * t, 1e-12);
  EXPECT_NEAR(v_N.x(), v0_N.x(), 1e-12);
  EXPECT_NEAR(v_N.y(), v0_N.y(), 1e-12);
}

// ---- A known attitude through Bullet -----------------------------------------------

TEST_P(WorldFrameBothAxes, KnownAttitudeBodyAxesInNed) {
  // GIVEN theta = 30 deg nose up, psi = 90 deg (heading east), wings level.
  // By hand: the nose points east and up: x_B = (0, cos30, -sin30) in N; the
  // right wing points south: y_B = (-1, 0, 0); z_B = x_B cross y_B = (0, sin30, cos30).
  const WorldFrame f(GetParam());
  const Eigen::Quaterniond q_NB = aero::quaternion_from_euler({0.0, 30 * kDeg, 90 * kDeg});
  const double c = std::cos(30 * kDeg), s = std::sin(30 * kDeg);
  const Eigen::Vector3d x_B_N(0, c, -s), y_B_N(-1, 0, 0), z_B_N(0, s, c);

  for (bool principal : {false, true}) {
    // Once with P = B, once with the F-4C principal axes (P != B).
    const Eigen::Quaterniond q_BP =
        principal ? plugin::principal_axes(frame_f4c_mass()).q_BP : Eigen::Quaterniond::Identity();
    OneBodyWorld w(1.0, btVector3(0.1, 0.1, 0.1), f.world_transform(Eigen::Vector3d(1, 2, -3), q_NB, q_BP));
    // WHEN Bullet holds the body: its basis columns are the P axes in U.
    const btMatrix3x3& R_UP = w.body->getWorldTransform().getBasis();
    const Eigen::Matrix3d R_PB = q_BP.conjugate().toRotationMatrix();
    auto body_axis_in_N = [&](int i) { return f.to_ned(R_UP * plugin::as_bt(R_PB.col(i))); };
    // THEN the body axes, expressed back in N, are the hand-derived ones.
    EXPECT_NEAR((body_axis_in_N(0) - x_B_N).norm(), 0.0, 1e-15) << "principal=" << principal;
    EXPECT_NEAR((body_axis_in_N(1) - y_B_N).norm(), 0.0, 1e-15) << "principal=" << principal;
    EXPECT_NEAR((body_axis_in_N(2) - z_B_N).norm(), 0.0, 1e-15) << "principal=" << principal;
    EXPECT_EQ(f.position_to_ned(w.body->getCenterOfMassPosition()), Eigen::Vector3d(1, 2, -3));  // exact
    // And the attitude read back from Bullet is the one given.
    EXPECT_LT(f.ned_orientation(w.body->getOrientation(), q_BP).angularDistance(q_NB), 1e-15);
    // body_to_world agrees with Bullet's basis.
    EXPECT_NEAR((f.to_ned(f.body_to_world(Eigen::Vector3d::UnitX(), q_NB)) - x_B_N).norm(), 0.0, 1e-15);
  }
}

TEST_P(WorldFrameBothAxes, BodyRatesKeepTheirSenseThroughBullet) {
  // GIVEN the F-4C body in its principal axes, attitude (phi, theta, psi) =
  // (10, 30, 90) deg, spinning at 0.5 rad/s about x_P (a principal axis, so
  // Euler's equations give zero angular acceleration: torque-free steady spin),
  // no gravity.
  const WorldFrame f(GetParam());
  const plugin::PrincipalAxes pa = plugin::principal_axes(frame_f4c_mass());
  const Eigen::Quaterniond q_NB0 = aero::quaternion_from_euler({10 * kDeg, 30 * kDeg, 90 * kDeg});
  const double rate = 0.5, dt = 1.0 / 240.0;
  const int n = 240;
  const Eigen::Vector3d axis_B = plugin::principal_to_body(pa, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d w_B = rate * axis_B;
  OneBodyWorld w(frame_f4c_mass().mass_kg, plugin::bullet_local_inertia(pa), f.world_transform({0, 0, 0}, q_NB0, pa.q_BP));
  w.world.setGravity(btVector3(0, 0, 0));
  w.body->setAngularVelocity(f.body_to_world(w_B, q_NB0));

  // WHEN stepped 1 s
  ASSERT_EQ(w.step(n, dt), n);

  // THEN w_B is unchanged and the attitude is q_NB0 turned about the body-fixed
  // axis by rate * t (q_dot = 1/2 q_NB w_B with constant w_B: q = q0 exp(w_B t / 2)).
  // A sign error in the pseudovector conversion would turn the other way.
  const Eigen::Quaterniond q_NB = f.ned_orientation(w.body->getOrientation(), pa.q_BP);
  const Eigen::Quaterniond expected = q_NB0 * Eigen::Quaterniond(Eigen::AngleAxisd(rate * n * dt, axis_B));
  EXPECT_LT(q_NB.angularDistance(expected), 1e-9);
  EXPECT_NEAR((f.world_to_body(w.body->getAngularVelocity(), q_NB) - w_B).norm(), 0.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(UpAxes, WorldFrameBothAxes, ::testing::Values(UpAxis::Y, UpAxis::Z),
                         [](const auto& param_info) { return std::string(plugin::to_string(param_info.param)) + "_up"; });

TEST(UpAxisText, RoundTrips) {
  EXPECT_EQ(plugin::parse_up_axis("y"), UpAxis::Y);
  EXPECT_EQ(plugin::parse_up_axis("Z"), UpAxis::Z);
  EXPECT_EQ(plugin::parse_up_axis(plugin::to_string(UpAxis::Z)), UpAxis::Z);
  EXPECT_EQ(plugin::parse_up_axis("x"), std::nullopt);
  EXPECT_EQ(plugin::parse_up_axis(""), std::nullopt);
}

}  // namespace
