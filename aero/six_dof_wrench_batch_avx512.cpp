// The 8-lane AVX-512 kernel of aero/six_dof_wrench_batch.h (the equations:
// aero/wrench_kernel_body.h), in a translation unit of its own compiled with
// -mavx512f and -ffp-contract=off (aero/CMakeLists.txt): with AVX-512 enabled
// for the whole file both GCC and clang pass the 512-bit vectors to libmvec
// in registers as its ABI says (clang gets a two-argument call wrong when only
// the function carries target("avx512f")). Nothing here may be reached on a
// CPU without AVX-512F: it includes only the intrinsics and the plain lanes
// headers, and defines one external function (the dispatcher in
// six_dof_wrench_batch.cpp checks the CPU first).
#include "aero/wrench_kernel_body.h"

// GCC 12 warns -Wuninitialized inside the AVX-512 intrinsics it inlines
// (_mm512_undefined_pd, GCC bug 105593, fixed in GCC 13): silenced for the header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop

// glibc's vector math library (libmvec, x86_64 vector function ABI: 'e' =
// AVX-512, 'N8' = 8 lanes unmasked, 'v' = one vector argument). These are its
// exported names, reserved identifiers by necessity (hence the NOLINTs).
extern "C" {
__m512d _ZGVeN8v_atan(__m512d x);              // NOLINT(bugprone-reserved-identifier)
__m512d _ZGVeN8v_asin(__m512d x);              // NOLINT(bugprone-reserved-identifier)
__m512d _ZGVeN8v_exp(__m512d x);               // NOLINT(bugprone-reserved-identifier)
__m512d _ZGVeN8v_log(__m512d x);               // NOLINT(bugprone-reserved-identifier)
}

namespace aero::detail {

namespace {

struct Avx512 {
  static constexpr int kWidth = 8;
  using V = __m512d;
  static V load(const double* row, unsigned active, double fill) {
    return _mm512_mask_load_pd(_mm512_set1_pd(fill), static_cast<__mmask8>(active), row);
  }
  static V k(double x) { return _mm512_set1_pd(x); }
  static V sqrt(V x) { return _mm512_sqrt_pd(x); }
  static V min(V x, V y) { return _mm512_min_pd(x, y); }
  static V max(V x, V y) { return _mm512_max_pd(x, y); }
  static V atan(V x) { return _ZGVeN8v_atan(x); }
  static V asin(V x) { return _ZGVeN8v_asin(x); }
  static V exp(V x) { return _ZGVeN8v_exp(x); }
  static V log(V x) { return _ZGVeN8v_log(x); }
  static unsigned gt(V x, V y) { return _mm512_cmp_pd_mask(x, y, _CMP_GT_OQ); }
  static unsigned ge(V x, V y) { return _mm512_cmp_pd_mask(x, y, _CMP_GE_OQ); }
  static unsigned lt(V x, V y) { return _mm512_cmp_pd_mask(x, y, _CMP_LT_OQ); }
  static unsigned finite(V x) { return _mm512_cmp_pd_mask(x - x, _mm512_setzero_pd(), _CMP_EQ_OQ); }
  static void store(double* row, V x) { _mm512_store_pd(row, x); }
};

}  // namespace

void coefficient_wrench_kernel_avx512(const WrenchKernelConstants& c, WrenchBatch& b) {
  coefficient_wrench_lanes<Avx512>(c, b, 0, b.n);
}

}  // namespace aero::detail
