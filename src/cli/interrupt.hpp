#pragma once
// SIGINT and SIGTERM for the gaitcycle commands. The handler only records the signal (an
// async-signal-safe store); long loops poll it through the library's StopRequest and end
// with what they finished, which the command writes marked incomplete before it exits 130
// (SIGINT) or 143 (SIGTERM), the shells' 128 + signal. A second signal ends the process at
// once, removing a temporary output file being written (remove_temporary_output).

#include <stdexcept>

#include "gaitcycle/stop.hpp"

namespace gaitcycle::cli {

/// Installs the handlers (SA_RESTART: interrupted system calls resume).
void install_interrupt_handlers();

/// Whether SIGINT or SIGTERM has arrived.
bool interrupted();

/// 130 after SIGINT, 143 after SIGTERM (0 if neither arrived).
int interrupt_exit_code();

/// "SIGINT" or "SIGTERM" (or "" if neither arrived).
const char* interrupt_name();

/// A StopRequest that reads the flag, for the library's long loops.
StopRequest stop_request();

/// Thrown by a command that was interrupted with nothing finished worth writing; main
/// reports it and exits with interrupt_exit_code().
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

/// Throws Interrupted if a signal arrived: for commands whose work is all or nothing.
void throw_if_interrupted();

}  // namespace gaitcycle::cli
