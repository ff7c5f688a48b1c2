#include "tools/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace tools {
namespace {

// Lock-free atomics are async-signal-safe (C++17 [support.signal]).
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

// The pending temporary's path, copied into a fixed buffer so the handler
// reads no heap memory; g_pending_valid says the buffer is complete.
char g_pending[4096];
std::atomic<bool> g_pending_valid{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_signal(int sig) {
  int none = 0;
  if (g_signal.compare_exchange_strong(none, sig)) return;  // first signal: stop at the next step
  if (g_pending_valid.load()) ::unlink(g_pending);            // second: leave nothing behind, exit now
  ::_exit(128 + sig);
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  // A FIFO (or pipe) output whose reader goes away: the write fails with
  // EPIPE and the writer reports it in one line, instead of a silent death.
  signal(SIGPIPE, SIG_IGN);
}

bool interrupt_requested() noexcept { return g_signal.load(std::memory_order_relaxed) != 0; }

int interrupt_signal() noexcept { return g_signal.load(); }

void request_interrupt(int signal_number) noexcept {
  int none = 0;
  g_signal.compare_exchange_strong(none, signal_number);
}

void clear_interrupt() noexcept { g_signal.store(0); }

std::string signal_name(int signal_number) {
  if (signal_number == SIGINT) return "SIGINT";
  if (signal_number == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal_number);
}

void throw_if_interrupted(const std::string& what) {
  if (interrupt_requested()) throw Interrupted(interrupt_signal(), what);
}

void set_pending_temporary(const char* path) noexcept {
  g_pending_valid.store(false);
  if (path == nullptr || std::strlen(path) >= sizeof g_pending) return;
  std::strcpy(g_pending, path);
  g_pending_valid.store(true);
}

}  // namespace tools
