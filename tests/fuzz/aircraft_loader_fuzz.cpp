// libFuzzer target: aero::load_aircraft_from_string on arbitrary bytes.
// Contract under test (aero/aircraft_loader.h): any input either loads or
// throws aero::LoadError; nothing else escapes, nothing crashes, no UB (the
// build has ASan + UBSan). Seeds: worlds/aircraft/*.yaml.
#include <cstddef>
#include <cstdint>
#include <string>

#include "aero/aircraft_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)aero::load_aircraft_from_string(text, "fuzz.yaml");
  } catch (const aero::LoadError&) {
    // the documented outcome of a bad file
  }
  return 0;
}
