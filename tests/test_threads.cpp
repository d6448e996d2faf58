// The thread-safety contract: one immutable model shared by every thread, every solver
// called concurrently on separate problems, each result bit-identical to the same call made
// serially. Newton (no lock), Ipopt multiple shooting (serialised inside gaitcycle: Debian's
// sequential MUMPS is not reentrant) and the global search (its MLSL/CRS2 seed NLopt's
// generator under a lock) are mixed across 4 threads. scripts/tsan-check runs this file
// under ThreadSanitizer.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/walkers/builtin_models.hpp"

namespace gaitcycle::testing {
namespace {

constexpr int kThreads = 4;
constexpr int kSolvesPerThread = 100;

// Exact equality of the stored bits (0.0 == -0.0 and NaN != NaN would hide a difference).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <class Derived>
bool same_bits(const Eigen::DenseBase<Derived>& a, const Eigen::DenseBase<Derived>& b) {
  using Scalar = typename Derived::Scalar;
  // An empty matrix has no data (nullptr), which memcmp may not be given even for 0 bytes.
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 ||
          std::memcmp(a.derived().data(), b.derived().data(), sizeof(Scalar) * a.size()) == 0);
}
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}

// A result reduced to what must not depend on threads (everything but the timings).
struct Outcome {
  bool converged = false;
  bool must_converge = true;  ///< false where finding nothing is a legitimate answer
  std::string status;
  Eigen::VectorXd x;
  double period = 0.0;
  Eigen::MatrixXd dP_dx;
  std::vector<double> extra;  ///< residual history, phase durations, search statistics...
};

bool same_bits(const Outcome& a, const Outcome& b) {
  return a.converged == b.converged && a.status == b.status && same_bits(a.x, b.x) &&
         same_bits(a.period, b.period) && same_bits(a.dP_dx, b.dP_dx) && same_bits(a.extra, b.extra);
}

// The simplest walker's long gait at slope gamma: the one at 0.009 scaled by
// (gamma / 0.009)^(1/3), its small-slope law (phi_dot does not matter: the massless swing
// leg's rate is forgotten at heel strike).
Eigen::VectorXd guess_at(double gamma) {
  Eigen::VectorXd x(4);
  x << 0.2003, 0.4006, -0.1998, -0.0158;
  return x * std::cbrt(gamma / 0.009);
}

Outcome newton(const HybridModel& model, double gamma) {
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, gamma);
  const FixedPointResult r = find_fixed_point_newton(model, guess_at(gamma), p, {}, {});
  std::vector<double> extra = r.residual_history;
  extra.push_back(r.residual);
  extra.push_back(r.iterations);
  Outcome out;
  out.converged = r.converged();
  out.status = to_string(r.status);
  out.x = r.x;
  out.period = r.period;
  out.dP_dx = r.dP_dx;
  out.extra = extra;
  return out;
}

Outcome ipopt(const HybridModel& model, double gamma) {
  const Eigen::VectorXd p = Eigen::VectorXd::Constant(1, gamma);
  const ShootingResult r = solve_gait_multiple_shooting(model, guess_at(gamma), 3.9, p, {}, {});
  std::vector<double> extra = r.phase_durations;
  for (const Eigen::VectorXd& s : r.segment_states) extra.insert(extra.end(), s.data(), s.data() + s.size());
  extra.push_back(r.residual);
  extra.push_back(r.constraint_violation);
  extra.push_back(r.iterations);
  Outcome out;
  out.converged = r.converged();
  out.status = to_string(r.status) + std::string(" ") + r.ipopt_status;
  out.x = r.x;
  out.period = r.period;
  out.dP_dx = r.dP_dx;
  out.extra = extra;
  return out;
}

// Every gait found (fixed points, periods, Jacobians stacked) and the search's statistics.
Outcome search(const HybridModel& model, double gamma, SearchAlgorithm algorithm, unsigned seed) {
  SearchOptions options;
  options.algorithm = algorithm;
  options.seed = seed;
  options.starts = 8;
  options.global_evaluations = 600;
  const SearchResult r =
      find_all_gaits(model, Eigen::VectorXd::Constant(1, gamma), options, {}, {});
  Outcome out;
  out.converged = !r.gaits.empty();
  // With these small budgets the NLopt global algorithms find no gait at some slopes in the
  // walkers' wide search region (they do at others); the multistart always does.
  out.must_converge = algorithm == SearchAlgorithm::kMultistartBobyqa;
  out.status = r.message;
  for (const Gait& g : r.gaits) {
    out.extra.insert(out.extra.end(), g.x.data(), g.x.data() + g.x.size());
    out.extra.insert(out.extra.end(), g.dP_dx.data(), g.dP_dx.data() + g.dP_dx.size());
    out.extra.push_back(g.period);
    out.extra.push_back(g.residual);
    for (const auto& mu : g.stability.multipliers) {
      out.extra.push_back(mu.real());
      out.extra.push_back(mu.imag());
    }
  }
  for (int n : {r.local_searches, r.map_evaluations, r.falls, r.candidates, r.polished,
                r.polish_failures, r.duplicates})
    out.extra.push_back(n);
  return out;
}

using Task = std::function<Outcome()>;

// Runs tasks[t] (one list per thread) serially, then on kThreads threads started together,
// and reports every outcome that differs.
void expect_parallel_equals_serial(const std::vector<std::vector<Task>>& tasks) {
  std::vector<std::vector<Outcome>> serial(tasks.size()), parallel(tasks.size());
  for (std::size_t t = 0; t < tasks.size(); ++t)
    for (const Task& task : tasks[t]) serial[t].push_back(task());

  std::atomic<int> waiting{static_cast<int>(tasks.size())};
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < tasks.size(); ++t)
    threads.emplace_back([&, t] {
      --waiting;
      while (waiting.load() > 0) std::this_thread::yield();  // start together
      for (const Task& task : tasks[t]) parallel[t].push_back(task());
    });
  for (std::thread& thread : threads) thread.join();

  int differing = 0, failed = 0, total = 0;
  for (std::size_t t = 0; t < tasks.size(); ++t)
    for (std::size_t i = 0; i < tasks[t].size(); ++i) {
      ++total;
      failed += serial[t][i].must_converge && !serial[t][i].converged;
      if (!same_bits(serial[t][i], parallel[t][i])) {
        ++differing;
        ADD_FAILURE() << "thread " << t << ", task " << i << ": serial '" << serial[t][i].status
                      << "' vs parallel '" << parallel[t][i].status << "' differ";
      }
    }
  EXPECT_EQ(differing, 0) << "of " << total;
  EXPECT_EQ(failed, 0) << "of " << total << " serial calls found no gait";
}

std::shared_ptr<const HybridModel> simplest() {
  return walkers::builtin_registry().create("simplest");
}

TEST(Threads, NewtonAndIpoptSolvesFromFourThreadsMatchTheSerialOnesBitForBit) {
  const auto model = simplest();  // shared, immutable
  // 400 slopes in [0.004, 0.014] (the long gait is stable there); each thread alternates
  // Newton and Ipopt over its own 100.
  std::vector<std::vector<Task>> tasks(kThreads);
  for (int t = 0; t < kThreads; ++t)
    for (int i = 0; i < kSolvesPerThread; ++i) {
      const int k = i * kThreads + t;
      const double gamma = 0.004 + 0.01 * k / (kThreads * kSolvesPerThread - 1);
      if (i % 2 == 0)
        tasks[t].push_back([&model, gamma] { return newton(*model, gamma); });
      else
        tasks[t].push_back([&model, gamma] { return ipopt(*model, gamma); });
    }
  expect_parallel_equals_serial(tasks);
}

TEST(Threads, GaitSearchesFromFourThreadsMatchTheSerialOnesBitForBit) {
  const auto model = simplest();
  // Every thread runs the three kinds of search (multistart, and MLSL and CRS2, which seed
  // NLopt's generator), each thread with its own slope and seed.
  std::vector<std::vector<Task>> tasks(kThreads);
  for (int t = 0; t < kThreads; ++t) {
    const double gamma = 0.006 + 0.002 * t;
    const unsigned seed = 1 + t;
    for (SearchAlgorithm algorithm :
         {SearchAlgorithm::kMultistartBobyqa, SearchAlgorithm::kMlsl, SearchAlgorithm::kCrs2})
      tasks[t].push_back(
          [&model, gamma, algorithm, seed] { return search(*model, gamma, algorithm, seed); });
  }
  expect_parallel_equals_serial(tasks);
}

}  // namespace
}  // namespace gaitcycle::testing
