#pragma once
/// @file
/// Stopping a long computation early. The library installs no signal handlers; a caller
/// that wants Ctrl-C to end a search, a continuation, a walk or a basin cleanly (as the
/// gaitcycle tool does on SIGINT and SIGTERM) sets a flag in its handler and passes a
/// StopRequest that reads it. The computation then returns the work it finished, marked
/// interrupted (SearchResult::interrupted, ContinuationStatus::kInterrupted,
/// WalkResult::interrupted, BasinRun::interrupted).

#include <functional>

namespace gaitcycle {

/// Polled between units of work: each start and each polish of a search
/// (find_all_gaits), each point of a continuation (continue_gait, continue_cascade), each
/// step of a walk (simulate_walk), each grid point of a basin (compute_basin, from every
/// worker thread). Returning true stops the computation at that point, so a stop takes
/// effect within one unit (milliseconds for the built-in walkers). Empty: never stops.
/// Called often: it must be cheap and, where several threads share it, thread-safe (e.g.
/// reading a `std::atomic<bool>`, which a signal handler may set).
using StopRequest = std::function<bool()>;

}  // namespace gaitcycle
