#pragma once
// The aerobullet command line, callable in-process (tests) and from main().
#include <ostream>

namespace tools {

/// Runs `aerobullet SUBCOMMAND ...`. Returns the exit status: 0 on success,
/// non-zero with a one-line reason on `err` for every failure; 128 + N after
/// signal N asked it to stop (tools/interrupt.h: 130 for SIGINT, 143 for SIGTERM).
int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace tools
