# libFuzzer targets (AEROBULLET_FUZZ=ON, clang): the file loaders and the CLI
# argument parser. Run (seed corpora from worlds/, see README "Fuzzing"):
#   build-asan/tests/fuzz/aircraft_loader_fuzz -max_total_time=60 CORPUS_DIR worlds/aircraft
function(aerobullet_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} aerobullet_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE AEROBULLET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

aerobullet_fuzz_target(aircraft_loader_fuzz aerobullet_aero)
aerobullet_fuzz_target(scenario_loader_fuzz aerobullet_aero)
aerobullet_fuzz_target(cli_args_fuzz aerobullet_cli)
