// aero/six_dof_wrench_batch.h against the scalar six_dof_wrench it vectorizes
// (the independent reference: the same equations through libm, one aircraft
// at a time). The header promises agreement to a few ulp of alpha, beta and
// rho; a lane that does not depend on its neighbours or its position; and
// every lane outside the kernel's domain left to the scalar path.
#include "aero/six_dof_wrench_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "aero/aircraft_loader.h"
#include "aero/coefficient_model.h"
#include "aero/rotation.h"
#include "aero/six_dof_wrench.h"
#include "test_paths.h"

namespace {

struct Lane {
  Eigen::Vector3d v_B, w_B;
  double altitude_m = 0.0;
  Eigen::Matrix3d R_NB;
  aero::Controls u;
  aero::SixDofParams params;
};

class WrenchBatchTest : public ::testing::Test {
 protected:
  aero::Aircraft ac = aero::load_aircraft(source_path("worlds/aircraft/navion.yaml"));
  aero::CoefficientModel model{ac};
  std::mt19937_64 rng{7};
  std::uniform_real_distribution<double> unit{-1.0, 1.0};

  // A random flight state in the kernel's domain: alpha, beta within 0.35 rad,
  // rates, altitude -4 km .. 10.9 km (troposphere), half the lanes with wind,
  // a third with a gust, random surfaces and thrust, mass +-20 %.
  Lane random_lane(int i) {
    Lane l;
    l.params.mass = ac.mass;
    l.params.mass.mass_kg *= 1.0 + 0.2 * unit(rng);
    if (i % 2) l.params.wind_N_m_s = {8.0 * unit(rng), 8.0 * unit(rng), unit(rng)};
    if (i % 3 == 0) l.params.gust_B_m_s = {2.0 * unit(rng), 2.0 * unit(rng), 2.0 * unit(rng)};
    l.R_NB = aero::quaternion_from_euler({0.8 * unit(rng), 0.3 * unit(rng), 3.0 * unit(rng)}).toRotationMatrix();
    l.v_B = aero::velocity_from_air_data(ac.reference.V_m_s * (1.0 + 0.3 * unit(rng)), 0.35 * unit(rng),
                                         0.35 * unit(rng));
    l.w_B = {0.5 * unit(rng), 0.3 * unit(rng), 0.2 * unit(rng)};
    l.altitude_m = 3450.0 + 7450.0 * unit(rng);
    l.u = {0.1 * unit(rng), 0.1 * unit(rng), 0.1 * unit(rng), 4000.0 * (1.0 + unit(rng))};
    return l;
  }

  static void put(aero::WrenchBatch& b, int i, const Lane& l) {
    aero::set_lane(b, i, l.v_B, l.w_B, l.altitude_m, l.R_NB, l.u, aero::RigidBodyConstants(l.params));
  }
  aero::SixDofWrench scalar(const Lane& l) const {
    return aero::six_dof_wrench(l.v_B, l.w_B, l.altitude_m, l.R_NB, l.u, model, aero::RigidBodyConstants(l.params));
  }
};

TEST_F(WrenchBatchTest, LanesAgreeWithTheScalarWrenchToAFewUlp) {
  if (!aero::wrench_batch_vectorized()) GTEST_SKIP() << "no AVX-512F: every lane takes the scalar path";
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    aero::WrenchBatch b;
    b.n = 1 + trial % aero::WrenchBatch::kLanes;
    std::vector<Lane> lanes;
    for (int i = 0; i < b.n; ++i) {
      lanes.push_back(random_lane(trial + i));
      put(b, i, lanes.back());
    }
    aero::coefficient_wrench_batch(model, b);
    for (int i = 0; i < b.n; ++i) {
      ASSERT_TRUE(b.vector_ok[i]) << "trial " << trial << " lane " << i;
      const aero::SixDofWrench w = scalar(lanes[static_cast<size_t>(i)]);
      // Scale: the largest component of force (N) and of moment (N m); alpha,
      // beta and rho differ by <= 4 ulp, so the wrench by ~1e-15 of its size.
      const double F = w.F_B_N.cwiseAbs().maxCoeff(), M = w.M_B_N_m.cwiseAbs().maxCoeff();
      for (int j = 0; j < 3; ++j) {
        const double eF = std::abs(b.F_B_N[j][i] - w.F_B_N(j)) / F, eM = std::abs(b.M_B_N_m[j][i] - w.M_B_N_m(j)) / M;
        EXPECT_LE(eF, 1e-13) << "trial " << trial << " lane " << i << " F_B[" << j << "]";
        EXPECT_LE(eM, 1e-13) << "trial " << trial << " lane " << i << " M_B[" << j << "]";
        worst = std::max({worst, eF, eM});
      }
    }
  }
  RecordProperty("worst_relative_difference", std::to_string(worst));
}

// Truth: the same lanes in a batch whose unused lanes are zero. Lanes >= n
// are never read (the kernel computes them on lane 0's inputs), so NaN there
// changes no bit of lanes [0, n).
TEST_F(WrenchBatchTest, UnusedLanesAreNeverRead) {
  if (!aero::wrench_batch_vectorized()) GTEST_SKIP() << "no AVX-512F: every lane takes the scalar path";
  aero::WrenchBatch clean, dirty;
  clean.n = dirty.n = 3;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double* row : {dirty.v_B_m_s[0], dirty.v_B_m_s[1], dirty.v_B_m_s[2], dirty.w_B_rad_s[0], dirty.w_B_rad_s[1],
                      dirty.w_B_rad_s[2], dirty.altitude_m, dirty.R_NB_row2[0], dirty.R_NB_row2[1], dirty.R_NB_row2[2],
                      dirty.wind_B_m_s[0], dirty.wind_B_m_s[1], dirty.wind_B_m_s[2], dirty.gust_B_m_s[0],
                      dirty.gust_B_m_s[1], dirty.gust_B_m_s[2], dirty.controls[0], dirty.controls[1],
                      dirty.controls[2], dirty.controls[3], dirty.inv_mass_kg, dirty.g_m_s2})
    for (int i = 0; i < aero::WrenchBatch::kLanes; ++i) row[i] = nan;
  for (int i = 0; i < clean.n; ++i) {
    const Lane l = random_lane(10 + i);
    put(clean, i, l);
    put(dirty, i, l);
  }
  aero::coefficient_wrench_batch(model, clean);
  aero::coefficient_wrench_batch(model, dirty);
  for (int i = 0; i < clean.n; ++i) {
    ASSERT_TRUE(clean.vector_ok[i]);
    EXPECT_TRUE(dirty.vector_ok[i]) << "lane " << i;
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(dirty.F_B_N[j][i], clean.F_B_N[j][i]) << "lane " << i;
      EXPECT_EQ(dirty.M_B_N_m[j][i], clean.M_B_N_m[j][i]) << "lane " << i;
    }
  }
}

TEST_F(WrenchBatchTest, ALaneDoesNotDependOnItsPositionOrItsNeighbours) {
  if (!aero::wrench_batch_vectorized()) GTEST_SKIP() << "no AVX-512F: every lane takes the scalar path";
  const Lane probe = random_lane(1);
  double F0[3] = {}, M0[3] = {};
  for (int pos = 0; pos < aero::WrenchBatch::kLanes; ++pos) {
    aero::WrenchBatch b;
    b.n = aero::WrenchBatch::kLanes;
    for (int i = 0; i < b.n; ++i) put(b, i, i == pos ? probe : random_lane(i));
    aero::coefficient_wrench_batch(model, b);
    ASSERT_TRUE(b.vector_ok[pos]);
    for (int j = 0; j < 3; ++j) {
      if (pos == 0) {
        F0[j] = b.F_B_N[j][pos];
        M0[j] = b.M_B_N_m[j][pos];
      }
      EXPECT_EQ(b.F_B_N[j][pos], F0[j]) << "position " << pos;
      EXPECT_EQ(b.M_B_N_m[j][pos], M0[j]) << "position " << pos;
    }
  }
}

TEST_F(WrenchBatchTest, LanesOutsideTheKernelsDomainAreLeftToTheScalarPath) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Lane> lanes(8, random_lane(2));
  lanes[1].v_B = Eigen::Vector3d::Zero();      // no airspeed: the scalar path throws
  lanes[2].v_B.x() = -std::abs(lanes[2].v_B.x());  // u_rel < 0: alpha needs atan2
  lanes[3].altitude_m = 12000.0;               // layer 1 (isothermal): exp, not pow
  lanes[4].altitude_m = -6000.0;               // below the standard's tables: the scalar path throws
  lanes[5].altitude_m = nan;
  lanes[6].w_B.y() = std::numeric_limits<double>::infinity();
  aero::WrenchBatch b;
  b.n = 8;
  for (int i = 0; i < 8; ++i) put(b, i, lanes[static_cast<size_t>(i)]);
  aero::coefficient_wrench_batch(model, b);
  const bool vec = aero::wrench_batch_vectorized();
  EXPECT_EQ(b.vector_ok[0], vec);
  EXPECT_EQ(b.vector_ok[7], vec);
  for (int i = 1; i <= 6; ++i) EXPECT_FALSE(b.vector_ok[i]) << "lane " << i;
  // The flagged lanes, where they have a value, get it from the scalar path.
  EXPECT_TRUE(scalar(lanes[2]).F_B_N.allFinite());
  EXPECT_TRUE(scalar(lanes[3]).F_B_N.allFinite());
  EXPECT_THROW(scalar(lanes[1]), std::domain_error);
  EXPECT_THROW(scalar(lanes[4]), std::out_of_range);
}

TEST_F(WrenchBatchTest, ANonPhysicalRateTermIsLeftToTheScalarPathWhichNamesIt) {
  // 1 - c . dF/ds / m <= 0 for a large negative CL_alphadot (six_dof.h).
  aero::Aircraft bad = ac;
  bad.coefficients->CLadot = -1e6;
  const aero::CoefficientModel bad_model(bad);
  const Lane l = random_lane(4);
  aero::WrenchBatch b;
  b.n = 1;
  put(b, 0, l);
  aero::coefficient_wrench_batch(bad_model, b);
  EXPECT_FALSE(b.vector_ok[0]);
  EXPECT_THROW(aero::six_dof_wrench(l.v_B, l.w_B, l.altitude_m, l.R_NB, l.u, bad_model,
                                    aero::RigidBodyConstants(l.params)),
               std::domain_error);
}

TEST_F(WrenchBatchTest, AnEmptyBatchMarksNothingValid) {
  aero::WrenchBatch b;
  aero::coefficient_wrench_batch(model, b);
  for (bool ok : b.vector_ok) EXPECT_FALSE(ok);
}

}  // namespace
