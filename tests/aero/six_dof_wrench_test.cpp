// aero/six_dof_wrench.h against the full evaluation it was cut from
// (evaluate_six_dof): the header promises the same operations in the same
// order, so the wrench must agree bit for bit when R_NB is Eigen's matrix of
// the normalized quaternion, and at rounding level for another matrix of the
// same attitude.
#include "aero/six_dof_wrench.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "aero/aero_model_factory.h"
#include "aero/aircraft_loader.h"
#include "aero/rotation.h"
#include "test_paths.h"

namespace {

void expect_same_wrench_on_random_states(const std::string& aircraft_file, aero::AeroModelKind kind) {
  const aero::Aircraft ac = aero::load_aircraft(source_path(aircraft_file));
  const auto model = aero::make_aero_model(ac, kind, 9.80665);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    aero::SixDofParams p;
    p.mass = ac.mass;
    if (i % 2) p.wind_N_m_s = {5.0 * unit(rng), 5.0 * unit(rng), unit(rng)};
    if (i % 3 == 0) p.gust_B_m_s = {2.0 * unit(rng), 2.0 * unit(rng), 2.0 * unit(rng)};
    const aero::RigidBodyConstants k(p);
    aero::RigidBodyState s;
    s.p_N_m = {100.0 * unit(rng), 100.0 * unit(rng), -ac.reference.altitude_m - 200.0 * unit(rng)};
    // a quaternion that is not quite unit (as after an integrator step)
    s.q_NB = aero::quaternion_from_euler({0.5 * unit(rng), 0.2 * unit(rng), 3.0 * unit(rng)});
    s.q_NB.coeffs() *= 1.0 + 1e-7 * unit(rng);
    s.v_B_m_s = aero::velocity_from_air_data(ac.reference.V_m_s * (1.0 + 0.1 * unit(rng)), 0.1 * unit(rng),
                                             0.05 * unit(rng));
    s.w_B_rad_s = {0.2 * unit(rng), 0.1 * unit(rng), 0.05 * unit(rng)};
    aero::Controls u;
    u.delta_e_rad = 0.05 * unit(rng);
    u.delta_a_rad = 0.05 * unit(rng);
    u.delta_r_rad = 0.05 * unit(rng);
    u.thrust_N = 2e4 * (1.0 + unit(rng));

    const aero::SixDofEvaluation full = aero::evaluate_six_dof(s, u, *model, k);
    // six_dof.cpp normalizes by the product with 1 / sqrt(|q|^2) (not Eigen's
    // normalized(), which divides): the same operations give the same bits.
    const double inv_n = 1.0 / std::sqrt(s.q_NB.squaredNorm());
    const Eigen::Quaterniond q_unit(s.q_NB.w() * inv_n, s.q_NB.x() * inv_n, s.q_NB.y() * inv_n, s.q_NB.z() * inv_n);
    const Eigen::Matrix3d R_NB = q_unit.toRotationMatrix();
    const aero::SixDofWrench w = aero::six_dof_wrench(s.v_B_m_s, s.w_B_rad_s, -s.p_N_m.z(), R_NB, u, *model, k);
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(w.F_B_N[j], full.F_B_N[j]) << aircraft_file << " case " << i;
      EXPECT_EQ(w.M_B_N_m[j], full.M_B_N_m[j]) << aircraft_file << " case " << i;
    }
    // Another orthonormal matrix of the same attitude (through angle-axis):
    // rounding level, relative to the wrench's size.
    const Eigen::Matrix3d R_other = Eigen::AngleAxisd(s.q_NB.normalized()).toRotationMatrix();
    const aero::SixDofWrench w2 = aero::six_dof_wrench(s.v_B_m_s, s.w_B_rad_s, -s.p_N_m.z(), R_other, u, *model, k);
    EXPECT_LE((w2.F_B_N - full.F_B_N).norm(), 1e-9 * (1.0 + full.F_B_N.norm()));
    EXPECT_LE((w2.M_B_N_m - full.M_B_N_m).norm(), 1e-9 * (1.0 + full.M_B_N_m.norm()));
  }
}

TEST(SixDofWrench, BitForBitTheFullEvaluationPerturbationModel) {
  expect_same_wrench_on_random_states("worlds/aircraft/f4c.yaml", aero::AeroModelKind::Perturbation);
}

TEST(SixDofWrench, BitForBitTheFullEvaluationCoefficientModel) {
  expect_same_wrench_on_random_states("worlds/aircraft/navion.yaml", aero::AeroModelKind::Coefficient);
}

TEST(SixDofWrench, ThrowsLikeTheFullEvaluationAtZeroAirspeed) {
  const aero::Aircraft ac = aero::load_aircraft(source_path("worlds/aircraft/f4c.yaml"));
  const auto model = aero::make_aero_model(ac, aero::AeroModelKind::Perturbation, 9.80665);
  aero::SixDofParams p;
  p.mass = ac.mass;
  const aero::RigidBodyConstants k(p);
  EXPECT_THROW(aero::six_dof_wrench(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1000.0,
                                    Eigen::Matrix3d::Identity(), {}, *model, k),
               std::domain_error);
}

}  // namespace
