// The hand-written floor of one step of the simplest walker (floor_step.hpp), alone.

#include <benchmark/benchmark.h>

#include "floor_step.hpp"

BENCHMARK_MAIN();
