# aero: flight-dynamics math. Eigen, the standard library and yaml-cpp only (no Bullet, no OpenCV).
file(GLOB AERO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(aerobullet_aero ${AERO_SOURCES})
add_library(aerobullet::aero ALIAS aerobullet_aero)
set_target_properties(aerobullet_aero PROPERTIES EXPORT_NAME aero OUTPUT_NAME aerobullet_aero)
target_include_directories(aerobullet_aero PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aerobullet>)
target_link_libraries(aerobullet_aero PUBLIC Eigen3::Eigen PRIVATE yaml-cpp $<BUILD_INTERFACE:aerobullet_warnings>)
# The lane-parallel wrench kernel (six_dof_wrench_batch.h): AVX-512 code in
# functions marked target("avx512f") (chosen at run time) calling glibc's
# vector math library (libmvec's AVX-512 atan and asin: glibc >= 2.35), with
# no contraction into FMA so its lanes do the scalar path's operations.
# Without such a libmvec the file compiles its scalar fallback (every lane to
# the scalar path). Compiled on its own, out of the unity batches, for its flag.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LIBRARIES mvec)
check_cxx_source_compiles("
#include <immintrin.h>
extern \"C\" {
__attribute__((target(\"avx512f\"))) __m512d _ZGVeN8v_atan(__m512d x);
__attribute__((target(\"avx512f\"))) __m512d _ZGVeN8v_asin(__m512d x);
__attribute__((target(\"avx512f\"))) __m512d _ZGVeN8vv_pow(__m512d x, __m512d y);
}
int main() {
  __m512d (*volatile a)(__m512d) = _ZGVeN8v_atan;
  __m512d (*volatile b)(__m512d) = _ZGVeN8v_asin;
  __m512d (*volatile c)(__m512d, __m512d) = _ZGVeN8vv_pow;
  return (a && b && c) ? 0 : 1;
}" AEROBULLET_HAVE_LIBMVEC_AVX512)
unset(CMAKE_REQUIRED_LIBRARIES)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/six_dof_wrench_batch.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
if(AEROBULLET_HAVE_LIBMVEC_AVX512)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/six_dof_wrench_batch.cpp PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off" COMPILE_DEFINITIONS AEROBULLET_HAVE_LIBMVEC_AVX512)
  target_link_libraries(aerobullet_aero PRIVATE mvec)
endif()
install(TARGETS aerobullet_aero EXPORT aerobulletTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerobullet/aero
  FILES_MATCHING PATTERN "*.h")
