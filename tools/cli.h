#pragma once
// The aerobullet command line, callable in-process (tests, fuzzing) and from main().
#include <ostream>
#include <string>

#include "tools/commands.h"

namespace tools {

/// The outcome of parsing `aerobullet SUBCOMMAND ...` without running it.
struct CliParse {
  /// Exit status when parsing already decided it (help printed: 0; a usage
  /// error: non-zero with a one-line reason on `err`); meaningless when `run` is set.
  int status = 0;
  std::string subcommand;  ///< the chosen subcommand ("" when none)
  Command run;             ///< the chosen subcommand's action; empty when parsing ended the program
};

/// Parses argv (argv[0] is the program name) against every subcommand's
/// options and validators, and returns the action without calling it: no
/// file is read or written. Help goes to `out`, usage errors to `err`.
/// Never throws for any argv; argc >= 1 and argv[0..argc-1] non-null.
CliParse parse_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

/// Runs `aerobullet SUBCOMMAND ...` (parse_cli, then the action). Returns the
/// exit status: 0 on success, non-zero with a one-line reason on `err` for every failure; 128 + N after
/// signal N asked it to stop (tools/interrupt.h: 130 for SIGINT, 143 for SIGTERM).
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace tools
