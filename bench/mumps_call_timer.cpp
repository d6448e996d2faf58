// Not a benchmark: what Debian's MUMPS costs per call. Preloaded into any program that
// runs Ipopt, it wraps dmumps_c, counts and times each call by its job (-1 init, 1
// analysis, 2 factorisation, 3 solve, -2 end) and prints the totals at exit:
//   LD_PRELOAD=build/bench/libmumps_call_timer.so build/bench/bench_fixed_point \
//     --benchmark_filter='BM_IpoptShooting/N:4/exact_hessian:1'
// (the statically linked tool cannot be preloaded into; the benchmarks link MUMPS
// dynamically). README, Benchmarks, has its figures.

#include <dlfcn.h>
#include <dmumps_c.h>

#include <array>
#include <chrono>
#include <cstdio>

namespace {

struct Totals {
  std::array<double, 8> seconds{};
  std::array<long, 8> calls{};
  ~Totals() {
    for (std::size_t j = 0; j < calls.size(); ++j)
      if (calls[j] > 0)
        std::fprintf(stderr, "mumps job %d: %ld calls, %.3f ms, %.1f us a call\n", int(j) - 2,
                     calls[j], seconds[j] * 1e3, seconds[j] * 1e6 / calls[j]);
  }
};

Totals totals;

}  // namespace

extern "C" void dmumps_c(DMUMPS_STRUC_C* id) {
  using Real = void (*)(DMUMPS_STRUC_C*);
  static const Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "dmumps_c"));
  const int job = id->job;
  const std::size_t slot = job >= -2 && job <= 5 ? static_cast<std::size_t>(job + 2) : 7;
  const auto start = std::chrono::steady_clock::now();
  real(id);
  totals.seconds[slot] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++totals.calls[slot];
}
