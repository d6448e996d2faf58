#include "stop_signal.hpp"

#include <csignal>

#include "atomic_file_writer.hpp"

namespace gaitcycle::cli {
namespace {

static_assert(std::atomic<bool>::is_always_lock_free, "the handler may only set a lock-free flag");
std::atomic<bool> g_requested{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int signal) {
  if (g_requested.load()) {
    // The second signal: the user insists. Remove the temporaries (unlink only), then let
    // the signal's default action end the process; it is delivered once this returns.
    AtomicFileWriter::discard_all_in_signal_handler();
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_signal = signal;
  g_requested.store(true);
}

}  // namespace

StopOnSignal::StopOnSignal() {
  g_requested = false;
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);  // one handler at a time, whichever signal came
  sigaddset(&action.sa_mask, SIGTERM);
  action.sa_flags = SA_RESTART;  // system calls the signal interrupted resume
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopOnSignal::~StopOnSignal() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

const std::atomic<bool>& StopOnSignal::requested() { return g_requested; }

StopRequest StopOnSignal::stop_request() {
  return [] { return g_requested.load(std::memory_order_relaxed); };
}

int StopOnSignal::signal_number() { return g_signal; }

const char* StopOnSignal::signal_name() {
  switch (g_signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "";
  }
}

int StopOnSignal::exit_code() { return 128 + g_signal; }

void throw_if_interrupted() {
  if (g_requested.load()) throw Interrupted();
}

}  // namespace gaitcycle::cli
