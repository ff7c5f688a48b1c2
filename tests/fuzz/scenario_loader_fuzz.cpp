// libFuzzer target: aero::load_scenario_from_string on arbitrary bytes, with
// aircraft files resolved against the source tree's worlds/ (so the seeds'
// 'file: aircraft/f4c.yaml' entries load). Contract under test
// (aero/scenario_loader.h): any input loads or throws aero::LoadError;
// nothing else escapes, nothing crashes, no UB. Seeds: worlds/*.yaml.
#include <cstddef>
#include <cstdint>
#include <string>

#include "aero/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)aero::load_scenario_from_string(text, "fuzz.yaml", AEROBULLET_SOURCE_DIR "/worlds");
  } catch (const aero::LoadError&) {
    // the documented outcome of a bad file
  }
  return 0;
}
