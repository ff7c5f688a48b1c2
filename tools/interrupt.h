#pragma once
// SIGINT / SIGTERM for the aerobullet CLI: the first signal only sets a flag
// (async-signal-safe); every long loop polls it and stops at the next step, the
// command writes what it documents (simulate: the log up to the stop, whole,
// through AtomicFile) and exits with 128 + the signal number (130 for SIGINT,
// 143 for SIGTERM) and a one-line message. A second signal exits at once
// (_exit, 128 + signal) after unlinking the temporary file being written, if
// any: target files are only ever replaced by rename(2), so they are never
// half-written either way.
#include <stdexcept>
#include <string>

namespace tools {

/// Installs the handlers (sigaction, SA_RESTART) for SIGINT and SIGTERM. Idempotent.
void install_interrupt_handlers();

/// True once a SIGINT or SIGTERM arrived (or request_interrupt was called).
bool interrupt_requested() noexcept;

/// The signal that requested the stop (SIGINT, SIGTERM), 0 if none.
int interrupt_signal() noexcept;

/// What the handler does on the first signal: for in-process tests, and for a
/// caller that embeds the CLI and has its own reason to stop.
void request_interrupt(int signal_number) noexcept;

/// Forgets a request (in-process tests run several commands in one process).
void clear_interrupt() noexcept;

/// "SIGINT", "SIGTERM" or "signal N".
std::string signal_name(int signal_number);

/// Thrown by a command that stopped on a request; run_cli turns it into the
/// exit status 128 + signal and the message.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal_number, const std::string& what)
      : std::runtime_error("interrupted by " + signal_name(signal_number) + ": " + what), signal_(signal_number) {}
  int signal_number() const noexcept { return signal_; }

 private:
  int signal_;
};

/// Throws Interrupted(interrupt_signal(), what) if a stop was requested.
void throw_if_interrupted(const std::string& what);

/// The temporary file being written (AtomicFile registers it), unlinked by the
/// second signal's immediate exit. One at a time; nullptr clears it.
void set_pending_temporary(const char* path) noexcept;

}  // namespace tools
