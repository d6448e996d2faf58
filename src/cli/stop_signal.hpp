#pragma once
// SIGINT and SIGTERM as a request to stop: while a StopOnSignal lives, either signal sets a
// flag that long computations poll through the library's StopRequest (gaitcycle/stop.hpp),
// instead of killing the process, so that they can write what they finished, marked
// interrupted, and exit 130 (SIGINT) or 143 (SIGTERM), the shells' 128 + signal. A second
// signal removes the temporary of every output file being written (atomic_file_writer.hpp)
// and then kills the process as the signal's default action does. The library itself
// installs no handlers (gaitcycle/stop.hpp); the commands that keep their finished work
// (basin, continue, find's search, simulate) each live inside one StopOnSignal.

#include <atomic>
#include <sys/types.h>

#include <csignal>
#include <stdexcept>

#include "gaitcycle/stop.hpp"

namespace gaitcycle::cli {

class StopOnSignal {
 public:
  StopOnSignal();   ///< installs the handlers (clears any earlier request)
  ~StopOnSignal();  ///< restores the handlers it replaced (the flag keeps its value)
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  /// Set from the signal handler; lock-free, so setting it there is async-signal-safe.
  static const std::atomic<bool>& requested();
  /// The library's hook reading requested(): cheap and thread-safe.
  static StopRequest stop_request();
  /// For writing a result (AtomicFileWriter): a signal from now on stops it, unless one
  /// came already (the result is then the interrupted one, written whole; a second signal
  /// ends the process).
  static StopRequest stop_request_for_writing();
  /// The signal that asked (SIGINT or SIGTERM), 0 if none.
  static int signal_number();
  /// "SIGINT" or "SIGTERM" ("" if none asked).
  static const char* signal_name();
  /// The shell's exit code for it: 128 + the signal (130 for SIGINT, 143 for SIGTERM).
  static int exit_code();

 private:
  struct sigaction previous_int_ {}, previous_term_ {};  // the handlers replaced
};

/// For the work that is all or nothing (a single `find`, `plot`): while an EndOnSignal
/// lives (and no StopOnSignal inside it), SIGINT, SIGTERM and SIGHUP remove the temporary
/// of every output file being written and then end the process as the signal's default
/// action does, so that even a run killed while writing leaves no temporary behind.
class EndOnSignal {
 public:
  EndOnSignal();   ///< installs the handlers
  ~EndOnSignal();  ///< restores the handlers it replaced
  EndOnSignal(const EndOnSignal&) = delete;
  EndOnSignal& operator=(const EndOnSignal&) = delete;

 private:
  struct sigaction previous_int_ {}, previous_term_ {}, previous_hup_ {};  // the handlers replaced
};

/// The child process the command is waiting for (gnuplot drawing into a temporary), 0 for
/// none. A signal that ends the process kills and reaps it first, so that it cannot
/// create a temporary again after the handler removed it.
void set_running_child(pid_t pid) noexcept;

/// Thrown by a command that was interrupted with nothing finished worth writing; main
/// reports it and exits with StopOnSignal::exit_code().
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

/// Throws Interrupted if a signal asked to stop: for work that is all or nothing.
void throw_if_interrupted();

}  // namespace gaitcycle::cli
