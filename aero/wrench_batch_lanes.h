#pragma once
// The plain data of the lane-parallel wrench (aero/six_dof_wrench_batch.h)
// and the entries of its kernels. Each kernel's translation unit
// (six_dof_wrench_batch_avx512.cpp, six_dof_wrench_batch_avx2.cpp) is
// compiled with its ISA's flags, so it must not emit any inline function
// another file could link to (that copy would hold AVX-512 or AVX2
// instructions): this header includes nothing and declares only plain structs.

namespace aero {

/// Inputs and outputs of up to kLanes aircraft, structure of arrays (one row
/// per component, one column per aircraft). Filled by aero::set_lane.
struct WrenchBatch {
  static constexpr int kLanes = 8;
  int n = 0;  ///< lanes in use, [0, kLanes]

  // Inputs (set_lane): state, attitude's last row, wind and gust in B, held
  // controls, 1/m and g of the aircraft in that lane.
  alignas(64) double v_B_m_s[3][kLanes] = {};
  alignas(64) double w_B_rad_s[3][kLanes] = {};
  alignas(64) double altitude_m[kLanes] = {};
  alignas(64) double R_NB_row2[3][kLanes] = {};   ///< R_NB(2, j): gravity in B is g (R_NB(2, 0..2))
  alignas(64) double wind_B_m_s[3][kLanes] = {};  ///< R_NB^T wind_N (zero when wind_N is zero)
  alignas(64) double gust_B_m_s[3][kLanes] = {};
  alignas(64) double controls[4][kLanes] = {};  ///< delta_e, delta_a, delta_r (rad), thrust (N)
  alignas(64) double inv_mass_kg[kLanes] = {};
  alignas(64) double g_m_s2[kLanes] = {};

  // Outputs (coefficient_wrench_batch).
  alignas(64) double F_B_N[3][kLanes] = {};
  alignas(64) double M_B_N_m[3][kLanes] = {};
  bool vector_ok[kLanes] = {};  ///< false: evaluate this lane with six_dof_wrench
};

/// The numbers the kernel takes from the coefficient model (AeroCoefficients,
/// ReferenceGeometry, ThrustModel) and from the atmosphere's layer 0.
struct WrenchKernelConstants {
  double CL0, CLa, CLq, CLadot, CLde, CD0, CDa, CDa2, CDde, Cm0, Cma, Cmq, Cmadot, Cmde;
  double CYb, CYp, CYr, CYda, CYdr, Clb, Clp, Clr, Clda, Cldr, Cnb, Cnp, Cnr, Cnda, Cndr;
  double S_m2, cbar_m, b_m, X_per_N, Z_per_N, M_m;
  double H_top_m, L_K_m, T_M_b_K, p_b_Pa, k, r0_m, min_altitude_m, R_air_J_kg_K;
};

namespace detail {
/// The AVX-512 kernel: lanes [0, b.n) of b (1 <= n <= kLanes; the vector's
/// other lanes computed on lane 0's inputs), their outputs and vector_ok.
/// Call only where __builtin_cpu_supports("avx512f").
void coefficient_wrench_kernel_avx512(const WrenchKernelConstants& c, WrenchBatch& b);
/// The AVX2 kernel: lanes [lane0, lane0 + n) of b (lane0 0 or 4, 1 <= n <= 4;
/// the vector's other lanes computed on lane lane0's inputs), their outputs
/// and vector_ok. Call only where __builtin_cpu_supports("avx2").
void coefficient_wrench_kernel_avx2(const WrenchKernelConstants& c, WrenchBatch& b, int lane0, int n);
}  // namespace detail

}  // namespace aero
