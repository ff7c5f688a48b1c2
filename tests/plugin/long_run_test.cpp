// Long runs (issue 7): one hour of simulated flight of the trimmed F-4C with
// the thesis's pitch-attitude SAS (worlds/f4c_one_hour_sas.yaml: the 2-s, 1-deg
// elevator pulse, then hands off) on each engine: no NaN, the state back at
// the trim within the decay the linear closed loop predicts, no drift between
// 10 and 60 minutes, and no memory growth beyond the log's own samples.
//
// The bound, and where it comes from: after the pulse (t0 = 4 s) the loop is
// unforced. Its linearization at the trim, x' = A_cl x with A_cl = A + 0.1
// B_de e_theta^T (longitudinal [u w q theta], delta_e = xi + 0.1 (theta -
// theta_trim)), is stable; with A_cl = V diag(lambda) V^-1,
//   |x(t)|_2 <= cond(V) exp(-sigma (t - t0)) |x(t0)|_2,  sigma = min_i -Re lambda_i,
// (the phugoid: sigma = 0.0341 1/s, `aerobullet modes --feedback
// theta:delta_e:-0.1`). A nonlinear engine near its trim follows the same
// linear dynamics to first order in the 1.5 m/s excursion, so the test allows
// a factor 2 on that envelope, plus a floor of 1e-8 for the trim's residual
// and round-off (measured: 2.5e-11 m/s on Bullet at 60 min).
// The altitude is not fed back (an integrator of the climb angle): it settles
// at an offset, and between 10 and 60 minutes it may only move by what the
// envelope of theta - alpha allows, V * integral |gamma| dt < 1e-3 m.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <fstream>
#include <string>

#include "aero/linearize.h"
#include "aero/rotation.h"
#include "aero/scenario_loader.h"
#include "plugin/scenario_runner.h"
#include "tests/sanitizer.h"

namespace {

const std::string kOneHour = AEROBULLET_SOURCE_DIR "/worlds/f4c_one_hour_sas.yaml";

// Resident set size of this process [kB], from /proc/self/status (VmRSS).
long vm_rss_kB() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

struct LongRun {
  control::FlightLog log;
  aero::RigidBodyState trim;
  double sigma_1_s = 0.0, cond_V = 0.0;  // slowest decay rate and eigenvector condition of A_cl
  long rss_10_min_kB = -1, rss_60_min_kB = -1;
  double wall_s = 0.0;
};

LongRun fly_one_hour(aero::EngineKind engine) {
  LongRun r;
  plugin::RunOverrides o;
  o.engine = engine;
  plugin::PreparedRun run = plugin::prepare_run(aero::load_scenario(kOneHour), o);
  const plugin::PreparedBody& body = run.bodies.at(0);
  r.trim = body.trim.state;

  // The linear closed loop (the second method giving the bound).
  const aero::LinearModel lon =
      aero::longitudinal(aero::linearize(body.chain->model(), body.chain->constants(), body.trim));
  const auto index = [](const std::vector<std::string>& names, const std::string& n) {
    return static_cast<int>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  Eigen::MatrixXd A_cl = lon.A;
  A_cl.col(index(lon.states, "theta")) += 0.1 * lon.B.col(index(lon.inputs, "delta_e"));
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A_cl);
  r.sigma_1_s = -es.eigenvalues().real().maxCoeff();
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(es.eigenvectors());
  r.cond_V = svd.singularValues()(0) / svd.singularValues().tail(1)(0);

  // VmRSS at 10 and 60 minutes of simulated time (progress runs every 10000 steps = 100 s).
  run.progress = [&r](double t) {
    if (std::abs(t - 600.0) < 1e-6) r.rss_10_min_kB = vm_rss_kB();
    if (std::abs(t - 3600.0) < 1e-6) r.rss_60_min_kB = vm_rss_kB();
  };
  const auto start = std::chrono::steady_clock::now();
  r.log = plugin::run_prepared(run).at(0);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

// Longitudinal deviation from the trim, [du dw dq dtheta] (SI, rad).
Eigen::Vector4d deviation(const control::FlightSample& s, const aero::RigidBodyState& trim) {
  const double theta = aero::euler_from_quaternion(s.state.q_NB).theta_rad;
  const double theta0 = aero::euler_from_quaternion(trim.q_NB).theta_rad;
  return {s.state.v_B_m_s.x() - trim.v_B_m_s.x(), s.state.v_B_m_s.z() - trim.v_B_m_s.z(),
          s.state.w_B_rad_s.y() - trim.w_B_rad_s.y(), theta - theta0};
}

class LongRunTest : public ::testing::TestWithParam<aero::EngineKind> {};

TEST_P(LongRunTest, OneHourWithThePitchSasStaysFiniteAtTheTrimWithoutMemoryGrowth) {
  const LongRun r = fly_one_hour(GetParam());
  const control::FlightLog& log = r.log;
  SCOPED_TRACE(log.engine);
  ASSERT_TRUE(log.status.ok) << log.status.reason << " at t = " << log.status.t_s;
  // 3600 s logged every second (log_every 100 at dt 0.01): 3601 samples, the last at 3600 s
  ASSERT_EQ(log.samples.size(), 3601u);
  EXPECT_NEAR(log.samples.back().t_s, 3600.0, 1e-9);

  // The linear closed loop is stable, its slowest mode the phugoid.
  EXPECT_NEAR(r.sigma_1_s, 0.0341, 0.0005);  // modes --feedback theta:delta_e:-0.1: -0.03408 +- 0.06068i

  const control::FlightSample* at_4 = nullptr;
  const control::FlightSample* at_600 = nullptr;
  double excursion_u = 0.0;
  for (const control::FlightSample& s : log.samples) {
    ASSERT_TRUE(s.state.pack().allFinite()) << "t = " << s.t_s;
    ASSERT_TRUE(std::isfinite(s.air.V_m_s) && std::isfinite(s.air.alpha_rad)) << "t = " << s.t_s;
    ASSERT_TRUE(s.deflections.as_vector().allFinite()) << "t = " << s.t_s;
    const Eigen::Vector4d dx = deviation(s, r.trim);
    excursion_u = std::max(excursion_u, std::abs(dx(0)));
    if (std::abs(s.t_s - 4.0) < 1e-9) at_4 = &s;
    if (std::abs(s.t_s - 600.0) < 1e-9) at_600 = &s;
    // Symmetric flight: no lateral motion appears (all lateral modes stable, nothing excites them).
    EXPECT_LT(std::abs(s.state.v_B_m_s.y()) + std::abs(s.state.w_B_rad_s.x()) + std::abs(s.state.w_B_rad_s.z()),
              1e-9)
        << "t = " << s.t_s;
  }
  ASSERT_NE(at_4, nullptr);
  ASSERT_NE(at_600, nullptr);
  // The pulse did move the aircraft (the bound below is not of a flight that never left the trim).
  EXPECT_GT(excursion_u, 1.0);

  // Decay within the linear envelope, from the state at the end of the pulse.
  const double x4 = deviation(*at_4, r.trim).norm();
  double worst_ratio_after_10_min = 0.0, peak_100_200 = 0.0, peak_400_500 = 0.0;
  for (const control::FlightSample& s : log.samples) {
    if (s.t_s < 4.0) continue;
    const double bound = 2.0 * r.cond_V * std::exp(-r.sigma_1_s * (s.t_s - 4.0)) * x4 + 1e-8;
    const double dx = deviation(s, r.trim).norm();
    if (s.t_s >= 600.0) worst_ratio_after_10_min = std::max(worst_ratio_after_10_min, dx / bound);
    EXPECT_LE(dx, bound) << "t = " << s.t_s;
    if (s.t_s >= 100.0 && s.t_s <= 200.0) peak_100_200 = std::max(peak_100_200, dx);
    if (s.t_s >= 400.0 && s.t_s <= 500.0) peak_400_500 = std::max(peak_400_500, dx);
  }
  // ... and at the linear loop's rate: the envelope (peaks over one phugoid
  // period, 103.5 s) falls by exp(-sigma 300 s) from [100, 200] s to [400, 500] s.
  // Measured: 0.03380 (Bullet), 0.03380 (native), 0.03339 (linear) against 0.03408.
  const double decay_rate = std::log(peak_100_200 / peak_400_500) / 300.0;
  EXPECT_NEAR(decay_rate, r.sigma_1_s, 0.05 * r.sigma_1_s);
  // No drift in the last 50 minutes: the altitude offset stays put.
  const double dh_drift = log.samples.back().state.altitude_m() - at_600->state.altitude_m();
  EXPECT_LT(std::abs(dh_drift), 1e-3);
  const double dh_final = log.samples.back().state.altitude_m() - r.trim.altitude_m();

  // Memory: VmRSS at 60 min against 10 min. Allowed: the 3000 samples logged in
  // between (every engine reserves the log: its pages are touched as it fills)
  // and 512 kB of page and allocator slack. A leak of 2 bytes per step (600 kB
  // over the 300000 steps) would exceed it. Measured: +608 kB on every engine.
  ASSERT_GT(r.rss_10_min_kB, 0);
  ASSERT_GT(r.rss_60_min_kB, 0);
  const long log_kB = static_cast<long>(3000 * sizeof(control::FlightSample) / 1024);
  // Under AddressSanitizer freed blocks sit in its quarantine (up to 256 MB)
  // instead of being reused, so VmRSS grows with every allocation and says
  // nothing about leaks; there LeakSanitizer (detect_leaks=1 in .ci/run) fails
  // the run at exit on any block still unreachable instead.
  if (!test_build::kAddressSanitizer) {
    EXPECT_LE(r.rss_60_min_kB - r.rss_10_min_kB, log_kB + 512);
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);

  std::cout << "[ long run ] " << log.engine << ": 3600 s in " << r.wall_s << " s wall; VmRSS " << r.rss_10_min_kB
            << " kB at 10 min, " << r.rss_60_min_kB << " kB at 60 min (+" << r.rss_60_min_kB - r.rss_10_min_kB
            << " kB); peak RSS " << ru.ru_maxrss << " kB; |dx(60 min)| " << deviation(log.samples.back(), r.trim).norm()
            << "; worst |dx| / bound after 10 min " << worst_ratio_after_10_min << "; envelope decay "
            << decay_rate << " 1/s" << "; altitude offset " << dh_final << " m, drift 10-60 min "
            << dh_drift << " m; sigma " << r.sigma_1_s << " 1/s, cond(V) " << r.cond_V << "\n";
}

INSTANTIATE_TEST_SUITE_P(EveryEngine, LongRunTest,
                         ::testing::Values(aero::EngineKind::Bullet, aero::EngineKind::Native,
                                           aero::EngineKind::Linear),
                         [](const ::testing::TestParamInfo<aero::EngineKind>& i) {
                           return std::string(aero::to_string(i.param));
                         });

// The same flight on Bullet and the native engine (two integrators of the same
// physics: Bullet first order at 0.005 s, RK4) ends at the same altitude offset.
// Measured: -21.92 m and -21.93 m.
TEST(LongRunCrossEngine, BulletAndNativeSettleAtTheSameAltitudeOffset) {
  const LongRun b = fly_one_hour(aero::EngineKind::Bullet);
  const LongRun n = fly_one_hour(aero::EngineKind::Native);
  ASSERT_TRUE(b.log.status.ok && n.log.status.ok);
  const double dh_b = b.log.samples.back().state.altitude_m() - b.trim.altitude_m();
  const double dh_n = n.log.samples.back().state.altitude_m() - n.trim.altitude_m();
  EXPECT_GT(std::abs(dh_n), 1.0);  // the pulse leaves a real offset
  EXPECT_NEAR(dh_b, dh_n, 0.1);
}

}  // namespace
