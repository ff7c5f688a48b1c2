// Tests of aero/coefficient_model.h against closed forms.
#include "aero/coefficient_model.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "aero/aircraft_loader.h"
#include "aero/rotation.h"
#include "test_paths.h"

namespace {

aero::AeroInputs inputs(const Eigen::Vector3d& v_B, double rho) {
  aero::AeroInputs in;
  in.v_rel_B_m_s = v_B;
  in.air = aero::air_data_from_velocity(v_B);
  in.rho_kg_m3 = rho;
  return in;
}

// At alpha = beta = 0, no rates and no deflection, wind and body axes coincide:
// F_B = qbar S (-CD0, 0, -CL0) + T x_B and M_B = qbar S (0, cbar Cm0, 0) (model definition).
TEST(CoefficientModel, ZeroIncidenceGivesTheZeroCoefficients) {
  const aero::Aircraft ac = aero::load_aircraft(source_path("worlds/aircraft/navion.yaml"));
  const aero::CoefficientModel m(ac);
  aero::AeroInputs in = inputs({50, 0, 0}, 1.2);
  in.controls.thrust_N = 800;
  const aero::AeroWrench w = m.evaluate(in);
  const double qS = 0.5 * 1.2 * 2500 * ac.geometry.S_m2;
  const auto& c = *ac.coefficients;
  EXPECT_NEAR(w.F_B_N.x(), -qS * c.CD0 + 800 * ac.thrust.X_per_N, 1e-9);
  EXPECT_NEAR(w.F_B_N.y(), 0, 1e-9);
  EXPECT_NEAR(w.F_B_N.z(), -qS * c.CL0 + 800 * ac.thrust.Z_per_N, 1e-9);
  EXPECT_NEAR(w.M_B_N_m.y(), qS * ac.geometry.cbar_m * c.Cm0 + 800 * ac.thrust.M_m, 1e-9);
}

// Lift is perpendicular and drag antiparallel to the air-relative velocity (thesis 2.16):
// with thrust 0, F . v_rel = -D V and |F x v_rel| = |(L, C)| V.
TEST(CoefficientModel, WindAxisForcesAreOrientedByAlphaAndBeta) {
  const aero::Aircraft ac = aero::load_aircraft(source_path("worlds/aircraft/navion.yaml"));
  const aero::CoefficientModel m(ac);
  const Eigen::Vector3d v = aero::velocity_from_air_data(60, 0.1, 0.05);
  const aero::AeroWrench w = m.evaluate(inputs(v, 1.0));
  const auto& c = *ac.coefficients;
  const double qS = 0.5 * 1.0 * 3600 * ac.geometry.S_m2;
  const double D = qS * (c.CD0 + c.CDa * 0.1 + c.CDa2 * 0.01);
  const double L = qS * (c.CL0 + c.CLa * 0.1), C = qS * c.CYb * 0.05;
  EXPECT_NEAR(w.F_B_N.dot(v) / 60, -D, 1e-8 * qS);
  EXPECT_NEAR(w.F_B_N.cross(v).norm() / 60, std::hypot(L, C), 1e-8 * qS);
}

TEST(CoefficientModel, DerivativeOnlyAircraftIsRejected) {
  const aero::Aircraft ac = aero::load_aircraft(source_path("worlds/aircraft/f4c.yaml"));
  EXPECT_THROW(aero::CoefficientModel{ac}, std::invalid_argument);
}

}  // namespace

namespace {

// The trigonometry-free R_BW equals thesis (2.16) evaluated at alpha, beta of the same velocity.
TEST(AirData, RotationFromVelocityEqualsTheEulerForm) {
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(50, 3, 7), Eigen::Vector3d(-20, -5, 30), Eigen::Vector3d(1, 40, -2)}) {
    const aero::AirData a = aero::air_data_from_velocity(v);
    const Eigen::Matrix3d R = aero::rotation_body_from_wind(a.alpha_rad, a.beta_rad);
    EXPECT_LT((aero::rotation_body_from_wind_of(v) - R).norm(), 1e-14);
    EXPECT_LT((R * Eigen::Vector3d(a.V_m_s, 0, 0) - v).norm(), 1e-12);  // x_W is along v_rel
  }
}

}  // namespace
