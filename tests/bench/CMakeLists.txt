find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(bench_sources)
  add_executable(aerobullet_bench ${bench_sources})
  target_link_libraries(aerobullet_bench PRIVATE aerobullet_cli aerobullet_vision benchmark::benchmark
                        benchmark::benchmark_main)
  target_compile_definitions(aerobullet_bench PRIVATE AEROBULLET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
