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
# a file of its own (six_dof_wrench_batch_avx512.cpp, -mavx512f, called only
# after a CPU check) calling glibc's vector math library (libmvec's AVX-512
# atan and asin: glibc >= 2.35; exp and log), with no contraction into FMA so its lanes do
# the scalar path's operations. Without such a libmvec the kernel is left out
# and every lane takes the scalar path. Out of the unity batches: own flags.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LIBRARIES mvec)
set(CMAKE_REQUIRED_FLAGS -mavx512f)
check_cxx_source_compiles("
#include <immintrin.h>
extern \"C\" {
__m512d _ZGVeN8v_atan(__m512d x);
__m512d _ZGVeN8v_asin(__m512d x);
__m512d _ZGVeN8v_exp(__m512d x);
__m512d _ZGVeN8v_log(__m512d x);
}
int main() {
  __m512d (*volatile a)(__m512d) = _ZGVeN8v_atan;
  __m512d (*volatile b)(__m512d) = _ZGVeN8v_asin;
  __m512d (*volatile c)(__m512d) = _ZGVeN8v_exp;
  __m512d (*volatile d)(__m512d) = _ZGVeN8v_log;
  return (a && b && c && d) ? 0 : 1;
}" AEROBULLET_HAVE_LIBMVEC_AVX512)
unset(CMAKE_REQUIRED_LIBRARIES)
unset(CMAKE_REQUIRED_FLAGS)
set(WRENCH_KERNEL ${CMAKE_CURRENT_SOURCE_DIR}/six_dof_wrench_batch_avx512.cpp)
if(AEROBULLET_HAVE_LIBMVEC_AVX512)
  set_source_files_properties(${WRENCH_KERNEL} PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-ffp-contract=off" SKIP_UNITY_BUILD_INCLUSION ON)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/six_dof_wrench_batch.cpp PROPERTIES
    COMPILE_DEFINITIONS AEROBULLET_HAVE_LIBMVEC_AVX512 SKIP_UNITY_BUILD_INCLUSION ON)
  target_link_libraries(aerobullet_aero PRIVATE mvec)
else()
  set_source_files_properties(${WRENCH_KERNEL} PROPERTIES HEADER_FILE_ONLY ON)  # not compiled
endif()
install(TARGETS aerobullet_aero EXPORT aerobulletTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerobullet/aero
  FILES_MATCHING PATTERN "*.h")
