#include "stop_signal.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <csignal>

#include "atomic_file_writer.hpp"

namespace gaitcycle::cli {
namespace {

static_assert(std::atomic<bool>::is_always_lock_free, "the handler may only set a lock-free flag");
std::atomic<bool> g_requested{false};
volatile std::sig_atomic_t g_signal = 0;
std::atomic<pid_t> g_child{0};
static_assert(std::atomic<pid_t>::is_always_lock_free, "read by the signal handler");

// Removes the temporaries (unlink only), then lets the signal's default action end the
// process: the signal is blocked in its handler, and delivered again once this returns.
void end_now(int signal) {
  if (const pid_t child = g_child.load(); child > 0) {  // kill, waitpid: async-signal-safe
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
  }
  AtomicFileWriter::discard_all_in_signal_handler();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

extern "C" void on_end_signal(int signal) { end_now(signal); }

extern "C" void on_stop_signal(int signal) {
  if (g_requested.load()) {  // the second signal: the user insists
    end_now(signal);
    return;
  }
  g_signal = signal;
  g_requested.store(true);
}

// Installs `action` for `signal`, keeping the previous one in `previous`, except where the
// signal was ignored (nohup, a background job of a script): that stays ignored, as the
// caller asked.
void install(int signal, const struct sigaction& action, struct sigaction* previous) {
  sigaction(signal, &action, previous);
  if (previous->sa_handler == SIG_IGN) sigaction(signal, previous, nullptr);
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
  install(SIGINT, action, &previous_int_);
  install(SIGTERM, action, &previous_term_);
}

StopOnSignal::~StopOnSignal() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

const std::atomic<bool>& StopOnSignal::requested() { return g_requested; }

StopRequest StopOnSignal::stop_request() {
  return [] { return g_requested.load(std::memory_order_relaxed); };
}

StopRequest StopOnSignal::stop_request_for_writing() {
  return g_requested.load() ? StopRequest() : stop_request();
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

EndOnSignal::EndOnSignal() {
  struct sigaction action {};
  action.sa_handler = on_end_signal;
  sigemptyset(&action.sa_mask);
  for (int blocked : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, blocked);
  action.sa_flags = SA_RESTART;
  install(SIGINT, action, &previous_int_);
  install(SIGTERM, action, &previous_term_);
  install(SIGHUP, action, &previous_hup_);
}

EndOnSignal::~EndOnSignal() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
  sigaction(SIGHUP, &previous_hup_, nullptr);
}

void set_running_child(pid_t pid) noexcept { g_child.store(pid); }

void throw_if_interrupted() {
  if (g_requested.load()) throw Interrupted();
}

}  // namespace gaitcycle::cli
