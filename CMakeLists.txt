cmake_minimum_required(VERSION 3.25)
project(aerobullet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AEROBULLET_BUILD_TESTS "Build the unit tests" ON)
option(AEROBULLET_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(AEROBULLET_WERROR "Treat warnings in the project's own code as errors" OFF)
# Unity build: each target compiles its sources in batches of up to 8 files per
# translation unit, so the Eigen decompositions (EigenSolver, JacobiSVD,
# ComplexSchur, ...) that several files of a target instantiate are compiled
# once per batch instead of once per file: the whole build takes about half
# the CPU time (issue 7: the CI's gated run on 2 cores). OFF builds file by
# file (the clang-tidy stage's compile database is configured that way).
option(AEROBULLET_UNITY_BUILD "Compile each target in batches of source files (faster full builds)" ON)
if(AEROBULLET_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
# AEROBULLET_SANITIZE (ASan + UBSan everywhere) and AEROBULLET_FUZZ (libFuzzer targets, clang).
include(cmake/aerobulletSanitizers.cmake)

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# Warnings for the project's own targets only (never for Debian headers).
add_library(aerobullet_warnings INTERFACE)
target_compile_options(aerobullet_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(AEROBULLET_WERROR)
  target_compile_options(aerobullet_warnings INTERFACE -Werror)
endif()

# Dependencies point one way: tools -> plugin -> control -> aero.
add_subdirectory(aero)
add_subdirectory(control)
add_subdirectory(plugin)
add_subdirectory(tools)

if(AEROBULLET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AEROBULLET_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---- install and exported package: find_package(aerobullet) -> aerobullet::aero ...
include(CMakePackageConfigHelpers)
install(TARGETS aerobullet_warnings EXPORT aerobulletTargets)
install(EXPORT aerobulletTargets NAMESPACE aerobullet:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aerobullet)
configure_package_config_file(cmake/aerobulletConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/aerobulletConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aerobullet)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/aerobulletConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/aerobulletConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/aerobulletConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aerobullet)
install(DIRECTORY worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aerobullet/worlds)
