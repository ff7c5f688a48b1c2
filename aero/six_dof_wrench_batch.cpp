// The lane-parallel six_dof_wrench for the coefficient model: the lanes'
// inputs, the CPU check and the dispatch to the AVX-512 and AVX2 kernels
// (six_dof_wrench_batch_avx512.cpp, six_dof_wrench_batch_avx2.cpp); what it computes and how it may differ
// from the scalar path: six_dof_wrench_batch.h.
#include "aero/six_dof_wrench_batch.h"

namespace aero {

void set_lane(WrenchBatch& b, int i, const Eigen::Vector3d& v_B, const Eigen::Vector3d& w_B, double altitude,
              const Eigen::Matrix3d& R_NB, const Controls& u, const RigidBodyConstants& k) {
  const SixDofParams& p = k.params;
  const Eigen::Vector3d& wN = p.wind_N_m_s;
  Eigen::Vector3d wind_B = Eigen::Vector3d::Zero();
  if (wN.x() != 0.0 || wN.y() != 0.0 || wN.z() != 0.0) wind_B = R_NB.transpose() * wN;  // as six_dof_wrench_core
  for (int j = 0; j < 3; ++j) {
    b.v_B_m_s[j][i] = v_B(j);
    b.w_B_rad_s[j][i] = w_B(j);
    b.R_NB_row2[j][i] = R_NB(2, j);
    b.wind_B_m_s[j][i] = wind_B(j);
    b.gust_B_m_s[j][i] = p.gust_B_m_s(j);
  }
  b.altitude_m[i] = altitude;
  b.controls[0][i] = u.delta_e_rad;
  b.controls[1][i] = u.delta_a_rad;
  b.controls[2][i] = u.delta_r_rad;
  b.controls[3][i] = u.thrust_N;
  b.inv_mass_kg[i] = k.inv_mass_kg;
  b.g_m_s2[i] = p.g_m_s2;
}

// The kernels this build has (aero/CMakeLists.txt sets the macros with their
// files) that this CPU runs.
namespace {
struct Kernels {
  bool avx512 = false, avx2 = false;
};
const Kernels& kernels() {
  static const Kernels k = [] {
    Kernels r;
#if defined(AEROBULLET_HAVE_LIBMVEC_AVX512)
    r.avx512 = __builtin_cpu_supports("avx512f");
#endif
#if defined(AEROBULLET_HAVE_LIBMVEC_AVX2)
    r.avx2 = __builtin_cpu_supports("avx2");
#endif
    return r;
  }();
  return k;
}
}  // namespace

bool wrench_kernel_available(WrenchKernel kernel) {
  switch (kernel) {
    case WrenchKernel::Best:
      return kernels().avx512 || kernels().avx2;
    case WrenchKernel::Avx2:
      return kernels().avx2;
    case WrenchKernel::Avx512:
      return kernels().avx512;
  }
  return false;
}

bool wrench_batch_vectorized() { return wrench_kernel_available(WrenchKernel::Best); }

// Best: the AVX-512 kernel where the CPU runs it, else the AVX2 kernel (twice
// for more than four lanes). Chosen by the CPU alone, never by the batch's
// size: the two kernels' libmvec functions differ in the last bit for ~1 % of
// lanes, so a choice by size would make an aircraft's wrench depend on how
// many others share its batch.
void coefficient_wrench_batch(const CoefficientModel& model, WrenchBatch& batch, WrenchKernel kernel) {
  const Kernels& have = kernels();
  const int n = batch.n;
  const bool avx2 = have.avx2 && kernel != WrenchKernel::Avx512;
  const bool avx512 = have.avx512 && kernel != WrenchKernel::Avx2;
  if (n <= 0 || n > WrenchBatch::kLanes || !(avx2 || avx512)) {
    for (bool& v : batch.vector_ok) v = false;
    return;
  }
  [[maybe_unused]] const WrenchKernelConstants& c = model.kernel_constants();
  [[maybe_unused]] constexpr int kHalf = WrenchBatch::kLanes / 2;
#if defined(AEROBULLET_HAVE_LIBMVEC_AVX2)
  if (avx2 && !avx512) {
    detail::coefficient_wrench_kernel_avx2(c, batch, 0, n < kHalf ? n : kHalf);
    if (n > kHalf) detail::coefficient_wrench_kernel_avx2(c, batch, kHalf, n - kHalf);
    return;
  }
#endif
#if defined(AEROBULLET_HAVE_LIBMVEC_AVX512)
  detail::coefficient_wrench_kernel_avx512(c, batch);
#endif
}

}  // namespace aero
