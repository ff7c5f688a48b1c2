#pragma once
// The equations of the lane-parallel wrench (aero/six_dof_wrench_batch.h),
// written once over a vector type: included only by the kernels' own
// translation units (six_dof_wrench_batch_avx512.cpp: 8 lanes,
// six_dof_wrench_batch_avx2.cpp: 4 lanes), each compiled with its ISA's flags
// and -ffp-contract=off, each with its `Ops` in an anonymous namespace (so
// every instantiation has internal linkage: no copy built for one ISA can be
// linked into a caller of the other).
//
// The equations and their order are those of six_dof.cpp (fill_aero_inputs,
// six_dof_wrench_core), coefficient_model.cpp (evaluate) and atmosphere.cpp
// (layer 0); a change there must be made here too
// (tests/aero/six_dof_wrench_batch_test.cpp compares them, for every kernel).
//
// Ops (one ISA's vector of W doubles): static constexpr int kWidth = W; type V;
//   load(row, active, fill): row[0..W) where bit i of `active` is set, `fill` elsewhere;
//   k(x): broadcast; sqrt, min, max; atan, asin, exp, log (libmvec);
//   gt, ge, lt, finite (x - x == 0): the lanes where it holds, as bits;
//   store(row, x): row[0..W) = x (row aligned to the vector).
#include "aero/wrench_batch_lanes.h"

namespace aero::detail {

// No contraction of a * b + c into FMA, here as well as by the build's
// -ffp-contract=off: the lanes do the scalar path's roundings (the scalar
// path is built for baseline x86-64, without FMA).
#if defined(__clang__)
#pragma float_control(push)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC push_options
#pragma GCC optimize("fp-contract=off")
#endif

/// Lanes [lane0, lane0 + n) of b (1 <= n <= Ops::kWidth, lane0 + kWidth <=
/// WrenchBatch::kLanes, lane0 a multiple of kWidth): their outputs and
/// vector_ok. The vector's lanes >= n compute on lane lane0's inputs (no NaN
/// from unused lanes, which would also send libmvec to its slow special-case
/// path) and are not stored to vector_ok.
template <class Ops>
void coefficient_wrench_lanes(const WrenchKernelConstants& c, WrenchBatch& b, int lane0, int n) {
  using V = typename Ops::V;
  static_assert(WrenchBatch::kLanes % Ops::kWidth == 0, "a batch's rows hold whole vectors");
  const unsigned active = (1U << n) - 1U;
  const auto ld = [active, lane0](const double* row) { return Ops::load(row + lane0, active, row[lane0]); };
  const auto k = [](double x) { return Ops::k(x); };
  // Each input is loaded where it is first used: every vector register is
  // caller-saved, so a value loaded before a libmvec call is spilled to the
  // stack around it (the compiler may not move a load across an external
  // call); the calls come first, with only the values they need.
  const V Z_m = ld(b.altitude_m);

  // isa1976_density_kg_m3 in layer 0 (-5000 m <= Z, H < H_top). First: its
  // log -> exp chain is the kernel's longest, and libmvec's calls run in
  // program order, so atan and asin (below) fill its latency (AVX-512, per
  // batch of eight 72.5 -> 68.7 ns, BM_SixDofWrenchBatch/8).
  const V H = k(c.r0_m) * Z_m / (k(c.r0_m) + Z_m);
  unsigned ok = Ops::ge(Z_m, k(c.min_altitude_m)) & Ops::lt(H, k(c.H_top_m));
  const V T_M = k(c.T_M_b_K) + k(c.L_K_m) * H;
  // (T_b / T)^k as exp(k log(T_b / T)), as the scalar atmosphere computes it
  // with libm: the AVX-512 kernel 8 % faster than with libmvec's pow (81.7 ->
  // 75.5 ns per batch of eight). In the layer (-5 km..11 km) T_b / T lies in
  // 0.9..1.33, |log| < 0.29, so log's 4 ulp make an absolute error of the
  // exponent below k 0.29 4 2^-52 = 1.4e-15 (|k| = 5.256), and with exp's own
  // 4 ulp the power is within ~2.5e-15 relative of libm's (the test's bound
  // is 1e-13).
  const V p_Pa = k(c.p_b_Pa) * Ops::exp(k(c.k) * Ops::log(k(c.T_M_b_K) / T_M));
  const V rho = p_Pa / (k(c.R_air_J_kg_K) * T_M);

  // fill_aero_inputs: v_rel = v - wind_B - gust, V, alpha = atan(w/u) (u > 0), beta.
  const V vx = ld(b.v_B_m_s[0]), vy = ld(b.v_B_m_s[1]), vz = ld(b.v_B_m_s[2]);
  const V wbx = ld(b.wind_B_m_s[0]), wby = ld(b.wind_B_m_s[1]), wbz = ld(b.wind_B_m_s[2]);
  const V ur = vx - wbx - ld(b.gust_B_m_s[0]);
  const V vr = vy - wby - ld(b.gust_B_m_s[1]);
  const V wr = vz - wbz - ld(b.gust_B_m_s[2]);
  const V V_air = Ops::sqrt(ur * ur + vr * vr + wr * wr);
  ok &= Ops::gt(V_air, k(1e-6)) & Ops::gt(ur, k(0.0));
  const V a = Ops::atan(wr / ur);
  const V bt = Ops::asin(Ops::min(Ops::max(vr / V_air, k(-1.0)), k(1.0)));

  // CoefficientModel::evaluate.
  const V p = ld(b.w_B_rad_s[0]), q = ld(b.w_B_rad_s[1]), r = ld(b.w_B_rad_s[2]);
  const V de = ld(b.controls[0]), da = ld(b.controls[1]), dr = ld(b.controls[2]), T = ld(b.controls[3]);
  const V inv_m = ld(b.inv_mass_kg), g = ld(b.g_m_s2);
  const V qbarS = k(0.5) * rho * V_air * V_air * k(c.S_m2);
  const V half_inv_V = k(0.5) / V_air;
  const V k_lon = k(c.cbar_m) * half_inv_V, k_lat = k(c.b_m) * half_inv_V;
  const V ph = p * k_lat, qh = q * k_lon, rh = r * k_lat;
  const V CL = k(c.CL0) + k(c.CLa) * a + k(c.CLq) * qh + k(c.CLde) * de;
  const V CD = k(c.CD0) + k(c.CDa) * a + k(c.CDa2) * a * a + k(c.CDde) * de;
  const V CY = k(c.CYb) * bt + k(c.CYp) * ph + k(c.CYr) * rh + k(c.CYda) * da + k(c.CYdr) * dr;
  const V Cl = k(c.Clb) * bt + k(c.Clp) * ph + k(c.Clr) * rh + k(c.Clda) * da + k(c.Cldr) * dr;
  const V Cm = k(c.Cm0) + k(c.Cma) * a + k(c.Cmq) * qh + k(c.Cmde) * de;
  const V Cn = k(c.Cnb) * bt + k(c.Cnp) * ph + k(c.Cnr) * rh + k(c.Cnda) * da + k(c.Cndr) * dr;
  const V uw2 = ur * ur + wr * wr;
  const V uw = Ops::sqrt(uw2), inv_Vr = k(1.0) / Ops::sqrt(uw2 + vr * vr);
  const V inv_uw = k(1.0) / uw;  // uw > 0: u_rel > 0 in every vector lane
  const V ca = ur * inv_uw, sa = wr * inv_uw;
  const V cb = uw * inv_Vr, sb = vr * inv_Vr;
  const V X = -CD * qbarS, Y = CY * qbarS, Zw = -CL * qbarS;
  const V h = cb * X - sb * Y;
  const V F0x = ca * h - sa * Zw + T * k(c.X_per_N), F0y = sb * X + cb * Y, F0z = sa * h + ca * Zw + T * k(c.Z_per_N);
  const V M0x = qbarS * (k(c.b_m) * Cl), M0y = qbarS * (k(c.cbar_m) * Cm) + T * k(c.M_m),
          M0z = qbarS * (k(c.b_m) * Cn);
  const V dZ = k(-c.CLadot) * k_lon * qbarS;
  const V dFx = -sa * dZ, dFy = k(0.0), dFz = ca * dZ;
  const V dMy = qbarS * k(c.cbar_m) * k(c.Cmadot) * k_lon;
  const V inv_uw2 = k(1.0) / uw2;
  const V cx = -wr * inv_uw2, cy = k(0.0), cz = ur * inv_uw2;

  // six_dof_wrench_core: a0 (2.20), the implicit rate s, the total wrench.
  const V a0x = F0x * inv_m + g * ld(b.R_NB_row2[0]) - (q * vz - r * vy);
  const V a0y = F0y * inv_m + g * ld(b.R_NB_row2[1]) - (r * vx - p * vz);
  const V a0z = F0z * inv_m + g * ld(b.R_NB_row2[2]) - (p * vy - q * vx);
  const V denom = k(1.0) - (cx * dFx + cy * dFy + cz * dFz) * inv_m;
  ok &= Ops::gt(denom, k(1e-9));
  const V cwx = cx * (q * wbz - r * wby) + cy * (r * wbx - p * wbz) + cz * (p * wby - q * wbx);
  const V s = (cx * a0x + cy * a0y + cz * a0z + cwx) / denom;
  const V out[6] = {F0x + dFx * s, F0y + dFy * s, F0z + dFz * s, M0x + k(0.0) * s, M0y + dMy * s, M0z + k(0.0) * s};
  double* dst[6] = {b.F_B_N[0], b.F_B_N[1], b.F_B_N[2], b.M_B_N_m[0], b.M_B_N_m[1], b.M_B_N_m[2]};
  for (int j = 0; j < 6; ++j) {
    ok &= Ops::finite(out[j]);  // a lane with a non-finite output is left to the scalar path
    Ops::store(dst[j] + lane0, out[j]);
  }
  for (int i = 0; i < n; ++i) b.vector_ok[lane0 + i] = ((ok >> i) & 1U) != 0;
}

#if defined(__clang__)
#pragma float_control(pop)
#elif defined(__GNUC__)
#pragma GCC pop_options
#endif

}  // namespace aero::detail
