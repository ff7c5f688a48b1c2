#pragma once
// Shared by the scenario loader tests: temporary files, the shipped F-4C
// placeholder, and the bad-scenario harness (each case must fail with the
// file, the marked line, the field and the reason).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "aero/scenario_loader.h"
#include "tests/test_constants.h"
#include "test_paths.h"

namespace aero {
namespace scenario_test {

namespace fs = std::filesystem;

constexpr double kKt = 1852.0 / 3600.0;
constexpr double kFt = 0.3048;
constexpr double kLbf = 4.4482216152605;

inline std::string f4c_path() { return source_path("worlds/aircraft/f4c.yaml"); }

/// A fresh temporary directory per test.
inline fs::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() / "aerobullet_scenario_test" /
                     (std::string(info->test_suite_name()) + "_" + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::string write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  return p.string();
}

/// Replaces every "@AC" placeholder with the absolute path of the shipped F-4C.
inline std::string with_aircraft(std::string text) {
  const std::string ac = f4c_path();
  for (std::size_t at = text.find("@AC"); at != std::string::npos; at = text.find("@AC", at + ac.size())) {
    text.replace(at, 3, ac);
  }
  return text;
}

inline Scenario load_text(const std::string& text) {
  return load_scenario_from_string(with_aircraft(text), "test.yaml", source_path("worlds"));
}

struct BadCase {
  const char* label;
  std::string yaml;    ///< "@AC" = the shipped F-4C; the line marked "#<-" is where the error must point
  std::string field;   ///< expected LoadError::field()
  std::string reason;  ///< a substring of LoadError::reason()
  std::string fix = {};  ///< a substring of LoadError::fix() (optional)
};

inline int marked_line(const std::string& yaml) {
  std::istringstream in(yaml);
  std::string l;
  for (int n = 1; std::getline(in, l); ++n) {
    if (l.find("#<-") != std::string::npos) return n;
  }
  return 0;
}

/// Writes each case to a file and checks the LoadError: file, line, field, reason, fix, what().
inline void expect_load_errors(const std::vector<BadCase>& cases) {
  const fs::path d = temp_dir();
  int i = 0;
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.label);
    std::string yaml = with_aircraft(c.yaml);
    const int line = marked_line(yaml);
    const std::string path = write_file(d / ("bad_" + std::to_string(i++) + ".yaml"), yaml);
    try {
      load_scenario(path);
      ADD_FAILURE() << "loaded without error:\n" << yaml;
    } catch (const LoadError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.field(), c.field) << e.what();
      EXPECT_NE(e.reason().find(c.reason), std::string::npos) << e.what();
      if (!c.fix.empty()) {
        EXPECT_NE(e.fix().find(c.fix), std::string::npos) << e.what();
      }
      // what() is FILE:LINE: field 'F': REASON; fix: ...
      std::string head = path;  // built step by step: GCC 12 warns (-Wrestrict) on the one-expression form
      if (line > 0) head.append(":").append(std::to_string(line));
      head.append(": ");
      if (!c.field.empty()) head.append("field '").append(c.field).append("': ");
      EXPECT_EQ(std::string(e.what()).rfind(head, 0), 0u) << e.what();
    }
  }
}


}  // namespace scenario_test
}  // namespace aero
