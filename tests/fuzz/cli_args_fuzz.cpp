// libFuzzer target: tools::parse_cli (parse only, nothing is run or written)
// on an argv made from the input: arguments are separated by newlines (the
// seeds in cli_seeds/ are one argument per line). Contract under test
// (tools/cli.h): parse_cli never throws; a usage error gives a non-zero
// status and a message; a parse that ends the program with status 0 printed help.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "tools/cli.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args = {"aerobullet"};
  std::string cur;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') {
      args.push_back(cur);
      cur.clear();
    } else if (c != '\0') {  // a real argv element cannot hold a NUL
      cur.push_back(c);
    }
  }
  if (!cur.empty()) args.push_back(cur);
  if (args.size() > 64) return 0;  // beyond any real command line; keeps each run fast
  std::vector<const char*> argv;
  argv.reserve(args.size());
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const tools::CliParse p = tools::parse_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  if (!p.run) {
    // Parsing ended the program: help (status 0, text on out) or a usage error (status != 0, text on err).
    if (p.status == 0 && out.str().empty()) std::abort();
    if (p.status != 0 && err.str().empty()) std::abort();
  }
  return 0;
}
