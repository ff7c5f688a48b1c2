// The 4-lane AVX2 kernel of aero/six_dof_wrench_batch.h (the equations:
// aero/wrench_kernel_body.h), in a translation unit of its own compiled with
// -mavx2 and -ffp-contract=off (aero/CMakeLists.txt; AVX2 without FMA: the
// lanes do the scalar path's roundings). Nothing here may be reached on a CPU
// without AVX2: it includes only the intrinsics and the plain lanes headers,
// and defines one external function (the dispatcher in
// six_dof_wrench_batch.cpp checks the CPU first).
#include "aero/wrench_kernel_body.h"

#include <immintrin.h>

// glibc's vector math library (libmvec, x86_64 vector function ABI: 'd' =
// AVX2, 'N4' = 4 lanes unmasked, 'v' = one vector argument). These are its
// exported names, reserved identifiers by necessity (hence the NOLINTs).
extern "C" {
__m256d _ZGVdN4v_atan(__m256d x);              // NOLINT(bugprone-reserved-identifier)
__m256d _ZGVdN4v_asin(__m256d x);              // NOLINT(bugprone-reserved-identifier)
__m256d _ZGVdN4v_exp(__m256d x);               // NOLINT(bugprone-reserved-identifier)
__m256d _ZGVdN4v_log(__m256d x);               // NOLINT(bugprone-reserved-identifier)
}

namespace aero::detail {

namespace {

struct Avx2 {
  static constexpr int kWidth = 4;
  using V = __m256d;
  // row[0..4) is always inside its row of eight (lane0 is 0 or 4): a full
  // load, then `fill` blended into the lanes not active.
  static V load(const double* row, unsigned active, double fill) {
    const __m256i lane = _mm256_set_epi64x(8, 4, 2, 1);
    const __m256i on = _mm256_cmpeq_epi64(_mm256_and_si256(_mm256_set1_epi64x(active), lane), lane);
    return _mm256_blendv_pd(_mm256_set1_pd(fill), _mm256_load_pd(row), _mm256_castsi256_pd(on));
  }
  static V k(double x) { return _mm256_set1_pd(x); }
  static V sqrt(V x) { return _mm256_sqrt_pd(x); }
  static V min(V x, V y) { return _mm256_min_pd(x, y); }
  static V max(V x, V y) { return _mm256_max_pd(x, y); }
  static V atan(V x) { return _ZGVdN4v_atan(x); }
  static V asin(V x) { return _ZGVdN4v_asin(x); }
  static V exp(V x) { return _ZGVdN4v_exp(x); }
  static V log(V x) { return _ZGVdN4v_log(x); }
  static unsigned bits(V m) { return static_cast<unsigned>(_mm256_movemask_pd(m)); }
  static unsigned gt(V x, V y) { return bits(_mm256_cmp_pd(x, y, _CMP_GT_OQ)); }
  static unsigned ge(V x, V y) { return bits(_mm256_cmp_pd(x, y, _CMP_GE_OQ)); }
  static unsigned lt(V x, V y) { return bits(_mm256_cmp_pd(x, y, _CMP_LT_OQ)); }
  static unsigned finite(V x) { return bits(_mm256_cmp_pd(x - x, _mm256_setzero_pd(), _CMP_EQ_OQ)); }
  static void store(double* row, V x) { _mm256_store_pd(row, x); }
};

}  // namespace

void coefficient_wrench_kernel_avx2(const WrenchKernelConstants& c, WrenchBatch& b, int lane0, int n) {
  coefficient_wrench_lanes<Avx2>(c, b, lane0, n);
}

}  // namespace aero::detail
