#include "interrupt.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>

#include "output_file.hpp"

namespace gaitcycle::cli {
namespace {

// Lock-free, so setting it is async-signal-safe; 0 or the signal number.
std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal flag must be lock-free");

extern "C" void on_signal(int signal) {
  int expected = 0;
  if (!received.compare_exchange_strong(expected, signal)) {
    // The second signal: the user insists. unlink and _exit are async-signal-safe.
    remove_temporary_output();
    _exit(128 + expected);
  }
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupted() { return received.load(std::memory_order_relaxed) != 0; }

int interrupt_exit_code() {
  const int signal = received.load();
  return signal == 0 ? 0 : 128 + signal;
}

const char* interrupt_name() {
  switch (received.load()) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "";
  }
}

StopRequest stop_request() {
  return [] { return interrupted(); };
}

void throw_if_interrupted() {
  if (interrupted()) throw Interrupted();
}

}  // namespace gaitcycle::cli
