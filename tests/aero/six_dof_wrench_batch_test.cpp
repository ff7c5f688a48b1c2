// aero/six_dof_wrench_batch.h against the scalar six_dof_wrench it vectorizes
// (the independent reference: the same equations through libm, one aircraft
// at a time). The header promises agreement to a few ulp of alpha, beta and
// rho; a lane that does not depend on its neighbours or its position; and
// every lane outside the kernel's domain left to the scalar path. Each test
// runs every kernel this CPU has (AVX-512, AVX2, and Best, which picks one
// per batch); one that lacks a kernel skips it.
#include "aero/six_dof_wrench_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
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
  void unused_lanes_are_never_read(aero::WrenchKernel kernel, int n);
  void a_lane_does_not_depend_on_its_position(aero::WrenchKernel kernel);
  aero::SixDofWrench scalar(const Lane& l) const {
    return aero::six_dof_wrench(l.v_B, l.w_B, l.altitude_m, l.R_NB, l.u, model, aero::RigidBodyConstants(l.params));
  }
};

const char* name(aero::WrenchKernel k) {
  return k == aero::WrenchKernel::Avx2 ? "AVX2" : k == aero::WrenchKernel::Avx512 ? "AVX-512" : "Best";
}

// The kernels this CPU runs (empty without AVX2 and AVX-512F: the test skips).
std::vector<aero::WrenchKernel> kernels() {
  std::vector<aero::WrenchKernel> out;
  for (aero::WrenchKernel k : {aero::WrenchKernel::Best, aero::WrenchKernel::Avx2, aero::WrenchKernel::Avx512})
    if (aero::wrench_kernel_available(k)) out.push_back(k);
  return out;
}

TEST_F(WrenchBatchTest, LanesAgreeWithTheScalarWrenchToAFewUlp) {
  if (kernels().empty()) GTEST_SKIP() << "no AVX2 or AVX-512F: every lane takes the scalar path";
  double worst = 0.0;
  for (int trial = 0; trial < 600; ++trial) {
    const aero::WrenchKernel kernel = kernels()[static_cast<size_t>(trial / 8) % kernels().size()];
    SCOPED_TRACE(name(kernel));
    aero::WrenchBatch b;
    b.n = 1 + trial % aero::WrenchBatch::kLanes;
    std::vector<Lane> lanes;
    for (int i = 0; i < b.n; ++i) {
      lanes.push_back(random_lane(trial + i));
      put(b, i, lanes.back());
    }
    aero::coefficient_wrench_batch(model, b, kernel);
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
// never affect the others (the kernels compute them on copies of a used
// lane's inputs), so NaN there changes no bit of lanes [0, n).
TEST_F(WrenchBatchTest, UnusedLanesAreNeverRead) {
  if (kernels().empty()) GTEST_SKIP() << "no AVX2 or AVX-512F: every lane takes the scalar path";
  for (aero::WrenchKernel kernel : kernels()) {
    for (int n : {3, 6}) {  // AVX2: n = 6 in two calls, the second of lanes 4..5
      SCOPED_TRACE(std::string(name(kernel)) + ", n = " + std::to_string(n));
      unused_lanes_are_never_read(kernel, n);
    }
  }
}

void WrenchBatchTest::unused_lanes_are_never_read(aero::WrenchKernel kernel, int n) {
  aero::WrenchBatch clean, dirty;
  clean.n = dirty.n = n;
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
  aero::coefficient_wrench_batch(model, clean, kernel);
  aero::coefficient_wrench_batch(model, dirty, kernel);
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
  if (kernels().empty()) GTEST_SKIP() << "no AVX2 or AVX-512F: every lane takes the scalar path";
  for (aero::WrenchKernel kernel : kernels()) {
    SCOPED_TRACE(name(kernel));
    a_lane_does_not_depend_on_its_position(kernel);
  }
}

void WrenchBatchTest::a_lane_does_not_depend_on_its_position(aero::WrenchKernel kernel) {
  const Lane probe = random_lane(1);
  double F0[3] = {}, M0[3] = {};
  for (int pos = 0; pos < aero::WrenchBatch::kLanes; ++pos) {
    aero::WrenchBatch b;
    b.n = aero::WrenchBatch::kLanes;
    for (int i = 0; i < b.n; ++i) put(b, i, i == pos ? probe : random_lane(i));
    aero::coefficient_wrench_batch(model, b, kernel);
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

// Every kernel, available or not: one the CPU lacks leaves every lane to the scalar path.
TEST_F(WrenchBatchTest, LanesOutsideTheKernelsDomainAreLeftToTheScalarPath) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Lane> lanes(8, random_lane(2));
  lanes[1].v_B = Eigen::Vector3d::Zero();      // no airspeed: the scalar path throws
  lanes[2].v_B.x() = -std::abs(lanes[2].v_B.x());  // u_rel < 0: alpha needs atan2
  lanes[3].altitude_m = 12000.0;               // layer 1 (isothermal): exp, not pow
  lanes[4].altitude_m = -6000.0;               // below the standard's tables: the scalar path throws
  lanes[5].altitude_m = nan;
  lanes[6].w_B.y() = std::numeric_limits<double>::infinity();
  for (aero::WrenchKernel kernel : {aero::WrenchKernel::Best, aero::WrenchKernel::Avx2, aero::WrenchKernel::Avx512}) {
    SCOPED_TRACE(name(kernel));
    aero::WrenchBatch b;
    b.n = 8;
    for (int i = 0; i < 8; ++i) put(b, i, lanes[static_cast<size_t>(i)]);
    aero::coefficient_wrench_batch(model, b, kernel);
    const bool vec = aero::wrench_kernel_available(kernel);
    EXPECT_EQ(b.vector_ok[0], vec);
    EXPECT_EQ(b.vector_ok[7], vec);
    for (int i = 1; i <= 6; ++i) EXPECT_FALSE(b.vector_ok[i]) << "lane " << i;
  }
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
  for (aero::WrenchKernel kernel : {aero::WrenchKernel::Best, aero::WrenchKernel::Avx2, aero::WrenchKernel::Avx512}) {
    aero::WrenchBatch b;
    b.n = 1;
    put(b, 0, l);
    aero::coefficient_wrench_batch(bad_model, b, kernel);
    EXPECT_FALSE(b.vector_ok[0]) << name(kernel);
  }
  EXPECT_THROW(aero::six_dof_wrench(l.v_B, l.w_B, l.altitude_m, l.R_NB, l.u, bad_model,
                                    aero::RigidBodyConstants(l.params)),
               std::domain_error);
}

// The dispatch the header documents: Best gives, bit for bit, the AVX-512
// kernel's lanes whatever the batch's size where the CPU has AVX-512F, else
// the AVX2 kernel's (two calls above four lanes). The two kernels' libmvec
// functions differ in the last bit for ~1 % of these lanes (glibc 2.36), so
// the test also counts where Best differs from the kernel it must not take;
// if they agree everywhere (another glibc), it cannot see the dispatch and skips.
TEST_F(WrenchBatchTest, BestTakesTheAvx512KernelWhereTheCpuHasItElseAvx2) {
  if (!aero::wrench_kernel_available(aero::WrenchKernel::Avx2)) GTEST_SKIP() << "no AVX2";
  const bool avx512 = aero::wrench_kernel_available(aero::WrenchKernel::Avx512);
  const aero::WrenchKernel expected = avx512 ? aero::WrenchKernel::Avx512 : aero::WrenchKernel::Avx2;
  int differs_from_avx2 = 0;
  for (int trial = 0; trial < 1600; ++trial) {
    const int n = 1 + trial % aero::WrenchBatch::kLanes;
    aero::WrenchBatch best, forced, avx2;
    best.n = forced.n = avx2.n = n;
    for (int i = 0; i < n; ++i) {
      const Lane l = random_lane(trial + i);
      put(best, i, l);
      put(forced, i, l);
      put(avx2, i, l);
    }
    aero::coefficient_wrench_batch(model, best);
    aero::coefficient_wrench_batch(model, forced, expected);
    aero::coefficient_wrench_batch(model, avx2, aero::WrenchKernel::Avx2);
    for (int i = 0; i < n; ++i) {
      ASSERT_TRUE(best.vector_ok[i]) << "n = " << n << " lane " << i;
      for (int j = 0; j < 3; ++j) {
        EXPECT_EQ(best.F_B_N[j][i], forced.F_B_N[j][i]) << "n = " << n << ", " << name(expected) << " lane " << i;
        EXPECT_EQ(best.M_B_N_m[j][i], forced.M_B_N_m[j][i]) << "n = " << n << ", " << name(expected) << " lane " << i;
        differs_from_avx2 += (best.F_B_N[j][i] != avx2.F_B_N[j][i]) + (best.M_B_N_m[j][i] != avx2.M_B_N_m[j][i]);
      }
    }
  }
  RecordProperty("lane_outputs_differing_from_avx2", std::to_string(differs_from_avx2));
  if (avx512 && differs_from_avx2 == 0) GTEST_SKIP() << "the kernels agree bit for bit here: the dispatch is unseen";
}

// The same aircraft in lane 0 of batches of 1..8 lanes (the others random):
// the same bits under Best, so an aircraft's wrench does not change when
// others of its type join or leave its batch.
TEST_F(WrenchBatchTest, ALanesResultDoesNotDependOnTheBatchSize) {
  if (kernels().empty()) GTEST_SKIP() << "no AVX2 or AVX-512F: every lane takes the scalar path";
  for (int probe_seed = 0; probe_seed < 200; ++probe_seed) {
    const Lane probe = random_lane(probe_seed);
    double F0[3] = {}, M0[3] = {};
    for (int n = 1; n <= aero::WrenchBatch::kLanes; ++n) {
      aero::WrenchBatch b;
      b.n = n;
      put(b, 0, probe);
      for (int i = 1; i < n; ++i) put(b, i, random_lane(i));
      aero::coefficient_wrench_batch(model, b);
      ASSERT_TRUE(b.vector_ok[0]);
      for (int j = 0; j < 3; ++j) {
        if (n == 1) {
          F0[j] = b.F_B_N[j][0];
          M0[j] = b.M_B_N_m[j][0];
        }
        ASSERT_EQ(b.F_B_N[j][0], F0[j]) << "probe " << probe_seed << ", n = " << n;
        ASSERT_EQ(b.M_B_N_m[j][0], M0[j]) << "probe " << probe_seed << ", n = " << n;
      }
    }
  }
}

TEST_F(WrenchBatchTest, AnEmptyBatchMarksNothingValid) {
  for (aero::WrenchKernel kernel : {aero::WrenchKernel::Best, aero::WrenchKernel::Avx2, aero::WrenchKernel::Avx512}) {
    aero::WrenchBatch b;
    aero::coefficient_wrench_batch(model, b, kernel);
    for (bool ok : b.vector_ok) EXPECT_FALSE(ok) << name(kernel);
  }
}

}  // namespace
