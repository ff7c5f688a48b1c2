# Build-wide instrumentation options (top-level CMakeLists.txt includes this).
#
# AEROBULLET_SANITIZE=ON: every target (libraries, tools, tests) is compiled and
#   linked with AddressSanitizer + UndefinedBehaviorSanitizer, frame pointers
#   kept, and any UB report fatal (-fno-sanitize-recover=undefined) so ctest
#   fails on it. -O1 -gline-tables-only is appended (after the build type's flags, so it wins):
#   fast enough to run the whole suite, stack traces with lines, and cheap to compile.
# AEROBULLET_FUZZ=ON (clang only): every target also gets libFuzzer's coverage
#   instrumentation (-fsanitize=fuzzer-no-link) and tests/fuzz/ is built; the
#   fuzz executables link -fsanitize=fuzzer. Implies AEROBULLET_SANITIZE.
option(AEROBULLET_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AEROBULLET_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; implies AEROBULLET_SANITIZE)" OFF)

if(AEROBULLET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AEROBULLET_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(AEROBULLET_SANITIZE ON CACHE BOOL "" FORCE)
endif()

if(AEROBULLET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()
if(AEROBULLET_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
