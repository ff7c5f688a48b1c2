#pragma once
// Global coefficient aerodynamic model (US texts: Nelson ch. 2-3, Roskam;
// the paper's (1/2) rho(h) V_a^2 S D_SP(alpha, beta) c form):
//
//   qbar = 1/2 rho V^2,  p^ = p b/2V,  q^ = q cbar/2V,  r^ = r b/2V,  a^ = alpha_dot cbar/2V
//   C_L = CL0 + CLa a + CLq q^ + CLadot a^ + CLde de
//   C_D = CD0 + CDa a + CDa2 a^2 + CDde de
//   C_Y = CYb b + CYp p^ + CYr r^ + CYda da + CYdr dr
//   C_l = Clb b + Clp p^ + Clr r^ + Clda da + Cldr dr
//   C_m = Cm0 + Cma a + Cmq q^ + Cmadot a^ + Cmde de
//   C_n = Cnb b + Cnp p^ + Cnr r^ + Cnda da + Cndr dr
//   F_B = R_BW(alpha, beta) qbar S (-C_D, C_Y, -C_L)  + T (X_per_N, 0, Z_per_N)    (thesis 2.16)
//   M_B = qbar S (b C_l, cbar C_m, b C_n)             + (0, T M_m, 0)
//
// with alpha, beta, V of the air-relative velocity, so the model holds as
// altitude, speed and wind change. The rate variable is s = alpha_dot,
// ds/dv_rel = grad alpha (air_data.h).
#include "aero/aero_model.h"
#include "aero/aircraft.h"
#include "aero/wrench_batch_lanes.h"

namespace aero {

class CoefficientModel final : public AeroModel {
 public:
  /// Throws std::invalid_argument if the aircraft has no coefficient set.
  explicit CoefficientModel(const Aircraft& aircraft);
  AeroWrench evaluate(const AeroInputs& in) const override;
  double alpha_min_rad() const override { return c_.alpha_min_rad; }
  double alpha_max_rad() const override { return c_.alpha_max_rad; }
  /// The data evaluate() uses (for the lane-parallel kernel, aero/six_dof_wrench_batch.h).
  const AeroCoefficients& coefficients() const { return c_; }
  const ReferenceGeometry& geometry() const { return g_; }
  const ThrustModel& thrust() const { return t_; }
  /// The same data with the atmosphere's layer 0, as the kernel takes it (built once).
  const WrenchKernelConstants& kernel_constants() const { return kernel_; }

 private:
  AeroCoefficients c_;
  ReferenceGeometry g_;
  ThrustModel t_;
  WrenchKernelConstants kernel_{};
};

}  // namespace aero
