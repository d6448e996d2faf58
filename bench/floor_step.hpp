#pragma once
// The floor under bench_step's simplest-walker cases: one step of Garcia's simplest walker
// at its long gait (slope 0.009, tolerances 1e-10), hand-written, with a fixed-size
// std::array state and no model interface, no AutoDiff, no heap: odeint's dense-output
// Dormand-Prince 5 (the integrator gaitcycle uses) and the DOP853 stepper of
// src/dop853_stepper.hpp, each without and with the 4x4 variational equations Phi' = A Phi
// (then the step's dP/dx too: saltation and the impact's Jacobian). The event is the
// heel strike: g = 2 theta - phi crossing zero downward with phi < 0, bracketed by a sign
// change between step ends (the start-on-guard zero is skipped) and refined with TOMS 748
// on the dense output, as src/phase_integrator.cpp does. The set-up checks, outside the
// timed loop, that the step ends at T = 3.8824637525 and returns to the fixed point
// (within 1e-8), and counts right-hand-side evaluations (counters: evals, steps; T_err and
// x_err are the event time's and pre-impact state's distance from a DOP853 run at 1e-13).
//
// Included by bench_floor.cpp (the floor alone) and by bench_step.cpp, so that the library's
// step is measured against the floor in the same run. Registers its four benchmarks.

#include <benchmark/benchmark.h>

#include <array>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

#include "../src/dop853_stepper.hpp"

namespace floor_step {
namespace {

namespace odeint = boost::numeric::odeint;
using S4 = std::array<double, 4>;
using S20 = std::array<double, 20>;

constexpr double kGamma = 0.009;
constexpr double kTol = 1e-10;
constexpr double kDt0 = 1e-3;  // gaitcycle's default initial_dt
constexpr double kPeriod = 3.8824637525;
constexpr S4 kX0 = {0.20031090055, 0.40062180110, -0.19983247301, -0.01582299995};

// Garcia et al. (1998): theta'' = sin(theta - gamma),
// phi'' = theta'' + theta'^2 sin(phi) - cos(theta - gamma) sin(phi).
template <class S>
inline void flow(const S& x, S& dx) {
  const double s = std::sin(x[0] - kGamma), c = std::cos(x[0] - kGamma);
  const double sp = std::sin(x[1]);
  dx[0] = x[2];
  dx[1] = x[3];
  dx[2] = s;
  dx[3] = s + x[2] * x[2] * sp - c * sp;
}

struct Simplest {
  void operator()(const S4& x, S4& dx, double) const { flow(x, dx); }
};

// [x (4) | Phi (16, column-major)], Phi' = A Phi with A = df/dx written out: rows 0 and 1
// are unit rows (x2, x3), row 2 has only df2/dx0, row 3 has df3/dx0, dx1, dx2.
struct SimplestPhi {
  void operator()(const S20& z, S20& dz, double) const {
    const double s = std::sin(z[0] - kGamma), c = std::cos(z[0] - kGamma);
    const double sp = std::sin(z[1]), cp = std::cos(z[1]);
    dz[0] = z[2];
    dz[1] = z[3];
    dz[2] = s;
    dz[3] = s + z[2] * z[2] * sp - c * sp;
    const double a20 = c;
    const double a30 = c + s * sp;
    const double a31 = (z[2] * z[2] - c) * cp;
    const double a32 = 2.0 * z[2] * sp;
    for (int j = 0; j < 4; ++j) {
      const double* p = &z[4 + 4 * j];
      double* d = &dz[4 + 4 * j];
      d[0] = p[2];
      d[1] = p[3];
      d[2] = a20 * p[0];
      d[3] = a30 * p[0] + a31 * p[1] + a32 * p[2];
    }
  }
};

// Counts evaluations (set-up only; the timed loop calls the bare system).
template <class Sys>
struct Counted {
  Sys sys;
  long calls = 0;
  template <class S>
  void operator()(const S& x, S& dx, double t) {
    ++calls;
    sys(x, dx, t);
  }
};

template <class S>
double guard(const S& x) {
  return 2.0 * x[0] - x[1];
}

template <class S>
struct StepEnd {
  bool ok = false;
  double T = 0.0;
  S z{};        // state (and Phi) just before heel strike
  long steps = 0;
};

// Integrates from z0 until the first admissible heel strike (or t > 30: no event).
template <class S, class Dense, class System>
StepEnd<S> to_heel_strike(Dense& dense, System& system, const S& z0) {
  StepEnd<S> end;
  dense.initialize(z0, 0.0, kDt0);
  double g_prev = guard(z0);
  if (std::abs(g_prev) <= 1e-12) g_prev = 0.0;  // starts on the guard: the zero being left
  S zs;
  auto g_at = [&](double t) {
    dense.calc_state(t, zs);
    return guard(zs);
  };
  while (dense.current_time() < 30.0) {
    dense.do_step(std::ref(system));
    ++end.steps;
    const double g1 = guard(dense.current_state());
    if (g_prev > 0.0 && g1 <= 0.0) {
      double te = dense.current_time();
      if (g1 < 0.0) {
        std::uintmax_t iterations = 100;
        const auto root = boost::math::tools::toms748_solve(
            g_at, dense.previous_time(), dense.current_time(), g_prev, g1,
            boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 3),
            iterations);
        te = root.second;  // the end past the crossing, as phase_integrator.cpp
      }
      dense.calc_state(te, zs);
      if (zs[1] < 0.0) {
        end.ok = true;
        end.T = te;
        end.z = zs;
        return end;
      }
    }
    g_prev = g1;
  }
  return end;
}

// Garcia's heel strike: theta+ = -theta-, phi+ = -2 theta-, theta'+ = cos(2 theta-) theta'-,
// phi'+ = cos(2 theta-) (1 - cos(2 theta-)) theta'-.
S4 reset(const double* x) {
  const double c = std::cos(2.0 * x[0]);
  return {-x[0], -2.0 * x[0], c * x[2], c * (1.0 - c) * x[2]};
}

// dP/dx of the step from the pre-impact [x | Phi]: saltation onto the guard, then the
// impact's Jacobian. Column-major 4x4.
std::array<double, 16> step_jacobian(const S20& z) {
  S4 x = {z[0], z[1], z[2], z[3]}, f;
  flow(x, f);
  const double gf = 2.0 * f[0] - f[1];  // g_x f, g_x = [2, -1, 0, 0]
  std::array<double, 16> M;              // dx-/dx0 = Phi - f (g_x Phi) / (g_x f)
  for (int j = 0; j < 4; ++j) {
    const double* p = &z[4 + 4 * j];
    const double dtau = -(2.0 * p[0] - p[1]) / gf;
    for (int i = 0; i < 4; ++i) M[4 * j + i] = p[i] + f[i] * dtau;
  }
  const double c = std::cos(2.0 * x[0]), dc = -2.0 * std::sin(2.0 * x[0]);
  // Rows of the impact's Jacobian: [-1 0 0 0], [-2 0 0 0], [dc x2, 0, 0, c],
  // [dc (1 - 2c) x2, 0, 0, c (1 - c)].
  std::array<double, 16> J;
  for (int j = 0; j < 4; ++j) {
    const double* m = &M[4 * j];
    J[4 * j + 0] = -m[0];
    J[4 * j + 1] = -2.0 * m[0];
    J[4 * j + 2] = dc * x[2] * m[0] + c * m[2];
    J[4 * j + 3] = dc * (1.0 - 2.0 * c) * x[2] * m[0] + c * (1.0 - c) * m[2];
  }
  return J;
}

template <class S>
S initial_state() {
  S z{};
  for (int i = 0; i < 4; ++i) z[i] = kX0[i];
  if constexpr (std::tuple_size<S>::value == 20)
    for (int i = 0; i < 4; ++i) z[4 + 4 * i + i] = 1.0;
  return z;
}

// One step, checked once: period, return to x0 and (with Phi) the trace of dP/dx, which is
// the sum of the multipliers -0.1900998404 +- 0.5575987772i and two zeros (README).
template <class S, class Dense, class System>
bool check_step(benchmark::State& state, Dense& dense, System& system) {
  const StepEnd<S> end = to_heel_strike(dense, system, initial_state<S>());
  char msg[200];
  if (!end.ok) {
    state.SkipWithError("no heel strike");
    return false;
  }
  const S4 xp = reset(end.z.data());
  double dx = 0.0;
  for (int i = 0; i < 4; ++i) dx = std::max(dx, std::abs(xp[i] - kX0[i]));
  if (std::abs(end.T - kPeriod) > 1e-8 || dx > 1e-8) {
    std::snprintf(msg, sizeof msg, "step ends at T = %.12f, |P(x0) - x0| = %.3e", end.T, dx);
    state.SkipWithError(msg);
    return false;
  }
  if constexpr (std::tuple_size<S>::value == 20) {
    const auto J = step_jacobian(end.z);
    const double trace = J[0] + J[5] + J[10] + J[15];
    if (std::abs(trace - 2.0 * -0.1900998404) > 1e-7) {
      std::snprintf(msg, sizeof msg, "trace of dP/dx = %.10f, expected %.10f", trace,
                    2.0 * -0.1900998404);
      state.SkipWithError(msg);
      return false;
    }
  }
  // Accuracy bought at 1e-10, against a DOP853 run at 1e-13 (counters T_err, x_err).
  static const StepEnd<S4> reference = [] {
    gaitcycle::detail::Dop853DenseOutput<S4> tight(1e-13, 1e-13);
    Simplest sys;
    return to_heel_strike(tight, sys, kX0);
  }();
  double ex = 0.0;
  for (int i = 0; i < 4; ++i) ex = std::max(ex, std::abs(end.z[i] - reference.z[i]));
  state.counters["T_err"] = std::abs(end.T - reference.T);
  state.counters["x_err"] = ex;
  state.counters["steps"] = static_cast<double>(end.steps);
  return true;
}

template <class S>
using Dopri5Dense = decltype(odeint::make_dense_output(kTol, kTol, odeint::runge_kutta_dopri5<S>()));

template <class S>
Dopri5Dense<S> make_dopri5() {
  return odeint::make_dense_output(kTol, kTol, odeint::runge_kutta_dopri5<S>());
}

template <class S>
gaitcycle::detail::Dop853DenseOutput<S> make_dop853() {
  return gaitcycle::detail::Dop853DenseOutput<S>(kTol, kTol);
}

// kind 0: dopri5, 1: dop853.
template <class S, class System, int kKind>
void BM_FloorStep(benchmark::State& state) {
  auto make = [] {
    if constexpr (kKind == 0)
      return make_dopri5<S>();
    else
      return make_dop853<S>();
  };
  {
    Counted<System> counted{System{}};
    auto dense = make();
    if (!check_step<S>(state, dense, counted)) return;
    state.counters["evals"] = static_cast<double>(counted.calls);
    if constexpr (kKind == 1)
      state.counters["rejected"] = static_cast<double>(dense.rejected_steps());
  }
  System system;
  const S z0 = initial_state<S>();
  for (auto _ : state) {
    auto dense = make();
    StepEnd<S> end = to_heel_strike(dense, system, z0);
    if constexpr (std::tuple_size<S>::value == 20) {
      auto J = step_jacobian(end.z);
      benchmark::DoNotOptimize(J.data());
    }
    benchmark::DoNotOptimize(end.z.data());
    benchmark::DoNotOptimize(end.T);
  }
}

BENCHMARK_TEMPLATE(BM_FloorStep, S4, Simplest, 0)
    ->Name("floor/dopri5_step/simplest")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_FloorStep, S20, SimplestPhi, 0)
    ->Name("floor/dopri5_step_dPdx/simplest")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_FloorStep, S4, Simplest, 1)
    ->Name("floor/dop853_step/simplest")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_FloorStep, S20, SimplestPhi, 1)
    ->Name("floor/dop853_step_dPdx/simplest")
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace floor_step
