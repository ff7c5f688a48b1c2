find_package(GTest REQUIRED)
include(GoogleTest)

# Per-test timeout: 300 s; under AddressSanitizer (the asan-tests gate) 900 s:
# the slowest test there, HorizonEstimator.GridWithGaussianNoise, took 265 s
# on the loaded 2-core machine (16 s in Release), too close to 300 s.
if(AEROBULLET_SANITIZE)
  set(aerobullet_test_timeout_s 900)
else()
  set(aerobullet_test_timeout_s 300)
endif()

# One test executable per source folder; files mirror the sources
# (tests/aero/trim_test.cpp tests aero/trim.h).
function(aerobullet_test_suite name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main aerobullet_warnings)
  target_compile_definitions(${name} PRIVATE AEROBULLET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_MODE PRE_TEST
                       PROPERTIES TIMEOUT ${aerobullet_test_timeout_s})
endfunction()

aerobullet_test_suite(aero_tests aero aerobullet_aero yaml-cpp)
aerobullet_test_suite(control_tests control aerobullet_control)
aerobullet_test_suite(vision_tests vision aerobullet_vision)
aerobullet_test_suite(plugin_tests plugin aerobullet_plugin)
aerobullet_test_suite(tools_tests tools aerobullet_cli yaml-cpp)
target_compile_definitions(tools_tests PRIVATE AEROBULLET_BINARY="$<TARGET_FILE:aerobullet>")
add_dependencies(tools_tests aerobullet)

if(AEROBULLET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The exported CMake package works for a downstream project (install + find_package).
add_test(NAME PackageConsumer.FindPackageAndLinkAero
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(PackageConsumer.FindPackageAndLinkAero PROPERTIES TIMEOUT ${aerobullet_test_timeout_s})
if(AEROBULLET_SANITIZE)
  # The installed libraries are instrumented: the consumer compiles and links with the same runtime.
  set_tests_properties(PackageConsumer.FindPackageAndLinkAero PROPERTIES ENVIRONMENT
    "CXX=${CMAKE_CXX_COMPILER};CXXFLAGS=-fsanitize=address,undefined;LDFLAGS=-fsanitize=address,undefined")
endif()

# The README's quick start compiles and flies.
add_test(NAME Example.EmbedAnAircraftInYourBulletWorld
         COMMAND aerobullet_example_embed ${PROJECT_SOURCE_DIR}/worlds/aircraft/navion.yaml)
