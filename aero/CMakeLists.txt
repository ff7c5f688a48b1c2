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
# functions marked target("avx512f") (chosen at run time), glibc's vector math
# library, and no contraction into FMA, so its lanes do the scalar path's
# operations. Compiled on its own, out of the unity batches, for that flag.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/six_dof_wrench_batch.cpp PROPERTIES
    COMPILE_OPTIONS "-ffp-contract=off" SKIP_UNITY_BUILD_INCLUSION ON)
  target_link_libraries(aerobullet_aero PRIVATE mvec)
endif()
install(TARGETS aerobullet_aero EXPORT aerobulletTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerobullet/aero
  FILES_MATCHING PATTERN "*.h")
