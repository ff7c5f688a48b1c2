#pragma once
// six_dof_wrench (aero/six_dof_wrench.h) for up to eight aircraft at once that
// share one CoefficientModel (a fleet of the same type), evaluated in the
// double lanes of vector registers: the same equations (air data, coefficient
// model, implicit alpha_dot term), written once per lane instead of once per
// aircraft. Two kernels (aero/wrench_kernel_body.h, one source): AVX-512,
// eight lanes per call, and AVX2, four. WrenchKernel::Best (the default) takes
// AVX-512 where the CPU has it and AVX2 (twice for more than four lanes)
// elsewhere, as most desktop and laptop CPUs lack AVX-512F; by the CPU alone,
// so a lane's result never depends on the batch's size. (On this project's
// machine one call costs the same ~63 ns at either width, its retired
// instructions set the time: BM_SixDofWrenchBatch / BM_WrenchKernel*.)
//
// The lanes differ from the scalar six_dof_wrench only where the scalar path
// calls libm: atan(w/u), asin(v/V) and the troposphere's power (T_b/T)^k
// come from glibc's vector math library libmvec (_ZGVeN8v_atan / _ZGVdN4v_atan,
// asin alike, and the power as exp(k log(T_b/T)): each documented to <= 4
// ulp, the power to ~3e-15 relative; the AVX2 and AVX-512 functions differ in
// the last bit for ~1 % of lanes); every other operation is the scalar path's,
// in its order, without contraction into FMA. So a lane agrees with six_dof_wrench to
// a few ulp of alpha, beta and rho (relative 1e-14 of the wrench, tested in
// tests/aero/six_dof_wrench_batch_test.cpp), and a lane's result does not
// depend on the other lanes or on its position.
//
// A lane the vector kernel does not cover is marked (vector_ok[i] == false)
// for the caller to evaluate with the scalar six_dof_wrench, which gives the
// value or throws its exact error: an airspeed <= 1e-6 m/s, u_rel <= 0 (alpha
// needs atan2), an altitude outside the troposphere (-5000 m <= Z, H < 11000
// m': other layers, and the out-of-range error), a non-physical implicit term,
// or a non-finite result. Every lane is so marked when the CPU has neither
// AVX2 nor AVX-512F (wrench_batch_vectorized() == false): the caller then runs
// the scalar path throughout, as without batching.
#include <Eigen/Core>

#include "aero/coefficient_model.h"
#include "aero/controls.h"
#include "aero/six_dof.h"
#include "aero/wrench_batch_lanes.h"

namespace aero {

/// Lane i (< WrenchBatch::kLanes) of b as six_dof_wrench(v_B, w_B, altitude, R_NB, u, model, k) takes it.
void set_lane(WrenchBatch& b, int i, const Eigen::Vector3d& v_B, const Eigen::Vector3d& w_B, double altitude,
              const Eigen::Matrix3d& R_NB, const Controls& u, const RigidBodyConstants& k);

/// The vector kernels: Best picks by the CPU (AVX-512, else AVX2); Avx2 /
/// Avx512 force one (for tests and benchmarks: a batch given to a kernel the
/// CPU or the build lacks has every lane left to the scalar path).
enum class WrenchKernel { Best, Avx2, Avx512 };

/// True when this build has the kernel and this CPU runs it (Best: either).
bool wrench_kernel_available(WrenchKernel kernel);
/// wrench_kernel_available(WrenchKernel::Best); false: every lane is left to the scalar path.
bool wrench_batch_vectorized();

/// Evaluates lanes [0, batch.n) of `model`: F_B_N, M_B_N_m and vector_ok (see
/// the header comment). The outputs and vector_ok of lanes >= n are
/// unspecified (the kernels compute them on copies of used lanes). Never throws.
void coefficient_wrench_batch(const CoefficientModel& model, WrenchBatch& batch,
                              WrenchKernel kernel = WrenchKernel::Best);

}  // namespace aero
