// Ipopt's clocks, replaced (GAITCYCLE_IPOPT_WALL_CLOCK, on by default).
//
// Debian's Ipopt 3.11 times every function evaluation, linear solve and iteration with
// Ipopt::CpuTime() and Ipopt::SysTime(), each a getrusage system call, whether or not
// timing statistics are asked for (Ipopt 3.12 made them optional): about 450 calls a
// solve of the 4-segment shooting NLP, at 3 to 8 us each on the 2-core development VM
// under load, i.e. 1.5 to 3.6 ms a solve, more than the rest of the solve. libipopt.so
// calls both through its procedure linkage table, so the process's first definition
// wins: the ones below, whenever gaitcycle is linked in. CpuTime is then the steady
// clock (read through the vDSO, no system call) and SysTime zero. What that changes:
// Ipopt's max_cpu_time limit counts wall-clock time, and its timing statistics
// (print_timing_statistics) show wall-clock time as CPU time and no system time, in
// every Ipopt solve of the process. Nothing in gaitcycle reads either. Configure with
// -DGAITCYCLE_IPOPT_WALL_CLOCK=OFF to keep Ipopt's own.

#include "ipopt_clock.hpp"

#ifdef GAITCYCLE_IPOPT_WALL_CLOCK
#include <IpUtils.hpp>

#include <chrono>

namespace Ipopt {

Number CpuTime() {
  return std::chrono::duration<Number>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Number SysTime() { return 0.0; }

}  // namespace Ipopt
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
