// Ipopt's clocks, replaced (GAITCYCLE_IPOPT_WALL_CLOCK, on by default).
//
// Debian's Ipopt 3.11 times every function evaluation, linear solve and iteration with
// Ipopt::CpuTime() and Ipopt::SysTime(), each a getrusage system call, whether or not
// timing statistics are asked for (Ipopt 3.12 made them optional): about 450 calls a
// solve of the 4-segment shooting NLP, at 3 to 8 us each on the 2-core development VM
// under load, i.e. 1.5 to 3.6 ms a solve, more than the rest of the solve. Here CpuTime is
// the steady clock (read through the vDSO, no system call) and SysTime zero. What that
// changes: Ipopt's max_cpu_time limit counts wall-clock time, and its timing statistics
// (print_timing_statistics) show wall-clock time as CPU time and no system time, in every
// Ipopt solve of the process. Nothing in gaitcycle reads either.
//
// How they take Ipopt's place:
//  - Ipopt as a shared library (libipopt.so, the library's usual link): it calls both
//    through its procedure linkage table, so the process's first definition wins. The two
//    below are weak, so that a static link with libipopt.a (whose IpUtils.o defines them
//    too) keeps Ipopt's without a conflict...
//  - ...where the __wrap_ versions serve instead: the gaitcycle tool linked with the
//    numerical libraries static (GAITCYCLE_STATIC_CLI) passes -Wl,--wrap for both symbols,
//    which sends every reference from Ipopt's other objects to them.
// Configure with -DGAITCYCLE_IPOPT_WALL_CLOCK=OFF to keep Ipopt's clocks.

#include "ipopt_clock.hpp"

#ifdef GAITCYCLE_IPOPT_WALL_CLOCK
#include <IpUtils.hpp>

#include <chrono>

namespace {

Ipopt::Number steady_seconds() {
  return std::chrono::duration<Ipopt::Number>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

namespace Ipopt {

__attribute__((weak)) Number CpuTime() { return steady_seconds(); }
__attribute__((weak)) Number SysTime() { return 0.0; }

}  // namespace Ipopt

// The mangled names of Ipopt::CpuTime() and Ipopt::SysTime(), for -Wl,--wrap.
extern "C" Ipopt::Number __wrap__ZN5Ipopt7CpuTimeEv() { return steady_seconds(); }
extern "C" Ipopt::Number __wrap__ZN5Ipopt7SysTimeEv() { return 0.0; }
#endif

namespace gaitcycle::detail {

bool ipopt_clock_replaced() {
#ifdef GAITCYCLE_IPOPT_WALL_CLOCK
  return true;
#else
  return false;
#endif
}

}  // namespace gaitcycle::detail
