// Regression tests for inputs the fuzz targets (tests/fuzz/) found. Each case
// is the minimized input, the loader it broke, and the error it must give now.
//
// 1. scenario_loader_fuzz, timeout: a document that starts with ',' (the text
//    "," alone) made yaml-cpp 0.7's YAML::LoadAll loop forever, allocating one
//    empty document per turn (Debian bookworm's libyaml-cpp 0.7.0; reproduced
//    with a plain 6-line yaml-cpp program). Both loaders parse through
//    yaml_fields::parse_document, which must now give a LoadError at line 1.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <string>
#include <vector>

#include "aero/aircraft_loader.h"
#include "aero/scenario_loader.h"
#include "test_paths.h"

namespace aero {
namespace {

// Runs `load` and returns its LoadError. A hang (the bug) must fail the test
// quickly, not eat memory until ctest's timeout: after 20 s the process exits.
LoadError load_error_within_20_s(const std::function<void()>& load) {
  auto result = std::async(std::launch::async, [load]() -> std::string {
    try {
      load();
    } catch (const LoadError& e) {
      return e.what();
    }
    return "";
  });
  if (result.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
    ADD_FAILURE() << "the loader did not return within 20 s (the yaml-cpp LoadAll stall is back)";
    std::quick_exit(1);
  }
  const std::string what = result.get();
  EXPECT_FALSE(what.empty()) << "no LoadError";
  // Re-run for the structured fields (now known to return).
  try {
    load();
  } catch (const LoadError& e) {
    return e;
  }
  return LoadError("", 0, "", "no LoadError", "");
}

struct StallCase {
  std::string text;
  int line;            ///< expected line of the error
  std::string reason;  ///< expected part of the reason
};

// "," alone, after blank lines (the ',' opens the document, the line is its line),
// and the stall in a second document (reported as the second document, at its node).
const std::vector<StallCase> kStallCases = {
    {",", 1, "malformed YAML: a ',' outside any [...] or {...}"},
    {", name: x\n", 1, "malformed YAML: a ',' outside any [...] or {...}"},
    {"\n\n,\n", 3, "malformed YAML: a ',' outside any [...] or {...}"},
    {"name: x\n---\n,\n", 3, "more than one YAML document"},
};

TEST(FuzzRegressions, LeadingCommaIsALoadErrorInTheAircraftLoader) {
  for (const auto& c : kStallCases) {
    const LoadError e = load_error_within_20_s([&] { (void)load_aircraft_from_string(c.text, "comma.yaml"); });
    EXPECT_EQ(e.file(), "comma.yaml") << c.text;
    EXPECT_EQ(e.line(), c.line) << c.text << " -> " << e.what();
    EXPECT_NE(e.reason().find(c.reason), std::string::npos) << c.text << " -> " << e.what();
  }
}

TEST(FuzzRegressions, LeadingCommaIsALoadErrorInTheScenarioLoaderFromAFile) {
  // Through the file entry as a user would meet it (load_scenario reads the file).
  const std::string path = (std::filesystem::temp_directory_path() / "aerobullet_fuzz_comma.yaml").string();
  for (const auto& c : kStallCases) {
    {
      std::ofstream f(path, std::ios::binary);
      f << c.text;
    }
    const LoadError e = load_error_within_20_s([&] { (void)load_scenario(path); });
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), c.line) << c.text << " -> " << e.what();
    EXPECT_NE(e.reason().find(c.reason), std::string::npos) << c.text << " -> " << e.what();
  }
  std::filesystem::remove(path);
}

TEST(FuzzRegressions, OneAndTwoDocumentsStillLoadAndFailAsBefore) {
  // The replacement of LoadAll keeps the old outcomes (second path: the shipped
  // file loads to the same name; appended documents fail at the second one's node).
  const Aircraft ref = load_aircraft(source_path("worlds/aircraft/f4c.yaml"));
  std::ifstream in(source_path("worlds/aircraft/f4c.yaml"), std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(load_aircraft_from_string(text, "f4c.yaml").name, ref.name);
  EXPECT_EQ(load_aircraft_from_string("---\n" + text + "...\n", "f4c.yaml").name, ref.name);  // explicit markers
  int lines = 0;
  for (char ch : text) lines += ch == '\n';
  const LoadError e = load_error_within_20_s([&] { (void)load_aircraft_from_string(text + "---\nname: b\n", "two.yaml"); });
  EXPECT_EQ(e.line(), lines + 2);  // the 'name: b' line after the '---'
  EXPECT_NE(e.reason().find("more than one YAML document"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace aero
