#pragma once
// Constants several test files use, defined once: the unity build (top-level
// CMakeLists.txt) compiles up to 8 test files in one translation unit, where
// a second definition of the same name would not compile.
#include <numbers>
#include <string>

inline constexpr double kDeg = std::numbers::pi / 180.0;  // rad per degree

#ifdef AEROBULLET_SOURCE_DIR
inline const std::string kWorlds = AEROBULLET_SOURCE_DIR "/worlds";                  // the shipped scenarios
inline const std::string kF4c = AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml";  // the thesis's F-4C
#endif
