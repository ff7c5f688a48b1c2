# aero: flight-dynamics math. Eigen, the standard library and yaml-cpp only (no Bullet, no OpenCV).
file(GLOB AERO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(aerobullet_aero ${AERO_SOURCES})
add_library(aerobullet::aero ALIAS aerobullet_aero)
set_target_properties(aerobullet_aero PROPERTIES EXPORT_NAME aero OUTPUT_NAME aerobullet_aero)
target_include_directories(aerobullet_aero PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/aerobullet>)
target_link_libraries(aerobullet_aero PUBLIC Eigen3::Eigen PRIVATE yaml-cpp $<BUILD_INTERFACE:aerobullet_warnings>)
# The lane-parallel wrench kernels (six_dof_wrench_batch.h): AVX-512 (8 lanes)
# and AVX2 (4 lanes) code in files of their own (six_dof_wrench_batch_avx512.cpp
# with -mavx512f, six_dof_wrench_batch_avx2.cpp with -mavx2; called only after
# a CPU check) calling glibc's vector math library (libmvec's atan and asin:
# glibc >= 2.35; exp and log), with no contraction into FMA so their lanes do
# the scalar path's operations. A kernel whose libmvec functions are missing
# is left out; with neither, every lane takes the scalar path. Out of the
# unity batches: own flags.
include(CheckCXXSourceCompiles)
set(WRENCH_KERNEL_DEFINITIONS "")
# aerobullet_wrench_kernel(ISA FILE FLAG VECTOR PREFIX): FILE compiled with
# FLAG when libmvec has PREFIX{atan,asin,exp,log} on VECTOR, and
# AEROBULLET_HAVE_LIBMVEC_<ISA> added to WRENCH_KERNEL_DEFINITIONS.
function(aerobullet_wrench_kernel isa file flag vec prefix)
  set(CMAKE_REQUIRED_LIBRARIES mvec)
  set(CMAKE_REQUIRED_FLAGS ${flag})
  check_cxx_source_compiles("
#include <immintrin.h>
extern \"C\" {
${vec} ${prefix}atan(${vec} x);
${vec} ${prefix}asin(${vec} x);
${vec} ${prefix}exp(${vec} x);
${vec} ${prefix}log(${vec} x);
}
int main() {
  ${vec} (*volatile a)(${vec}) = ${prefix}atan;
  ${vec} (*volatile b)(${vec}) = ${prefix}asin;
  ${vec} (*volatile c)(${vec}) = ${prefix}exp;
  ${vec} (*volatile d)(${vec}) = ${prefix}log;
  return (a && b && c && d) ? 0 : 1;
}" AEROBULLET_HAVE_LIBMVEC_${isa})
  set(kernel ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  if(AEROBULLET_HAVE_LIBMVEC_${isa})
    set_source_files_properties(${kernel} PROPERTIES
      COMPILE_OPTIONS "${flag};-ffp-contract=off" SKIP_UNITY_BUILD_INCLUSION ON)
    set(WRENCH_KERNEL_DEFINITIONS ${WRENCH_KERNEL_DEFINITIONS} AEROBULLET_HAVE_LIBMVEC_${isa} PARENT_SCOPE)
  else()
    set_source_files_properties(${kernel} PROPERTIES HEADER_FILE_ONLY ON)  # not compiled
  endif()
endfunction()
aerobullet_wrench_kernel(AVX512 six_dof_wrench_batch_avx512.cpp -mavx512f __m512d _ZGVeN8v_)
aerobullet_wrench_kernel(AVX2 six_dof_wrench_batch_avx2.cpp -mavx2 __m256d _ZGVdN4v_)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/six_dof_wrench_batch.cpp PROPERTIES
  COMPILE_DEFINITIONS "${WRENCH_KERNEL_DEFINITIONS}" SKIP_UNITY_BUILD_INCLUSION ON)
if(WRENCH_KERNEL_DEFINITIONS)
  target_link_libraries(aerobullet_aero PRIVATE mvec)
endif()
install(TARGETS aerobullet_aero EXPORT aerobulletTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerobullet/aero
  FILES_MATCHING PATTERN "*.h")
