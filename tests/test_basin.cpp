// Basins of attraction in the library: the grid and its start states, the classification
// against direct walks point by point, bit-identical results for any thread count and
// shard split, and a stop that leaves a prefix. (The command line: test_basin_cli.cpp.)

#include <atomic>
#include <cstring>
#include <thread>

#include "gaitcycle/basin.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/newton.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// The slice of the simplest walker's basin: theta_st in [0.15, 0.25],
// theta_st_dot in [-0.30, -0.10], on a grid of n1 x n2 points.
BasinSpec simplest_slice(int n1, int n2) {
  BasinSpec spec;
  spec.first = {0, 0.15, 0.25, n1};
  spec.second = {2, -0.30, -0.10, n2};
  return spec;
}

struct SimplestGait {
  std::shared_ptr<const HybridModel> model = builtin("simplest");
  Eigen::VectorXd p = vec({0.009});
  Eigen::VectorXd x;
  SimplestGait() {
    const FixedPointResult fp = find_fixed_point_newton(*model, vec({0.2, 0.4, -0.2, -0.015}), p,
                                                        NewtonOptions{}, IntegratorOptions{});
    EXPECT_TRUE(fp.converged()) << fp.message;
    x = fp.x;
  }
};

const SimplestGait& gait() {
  static const SimplestGait g;
  return g;
}

// The classification written out again from one simulate_walk of all K steps: the first
// step after which the state is within the tolerance, else how the walk ended.
BasinPoint classify_direct(const Eigen::VectorXd& x0, const BasinSpec& spec,
                           const IntegratorOptions& options) {
  const WalkResult walk =
      simulate_walk(*gait().model, x0, gait().p, spec.steps, options);
  BasinPoint point;
  point.distance = (x0 - gait().x).lpNorm<Eigen::Infinity>();
  for (int k = 0; k < walk.steps_completed; ++k) {
    point.distance = (walk.events[k].x_plus - gait().x).lpNorm<Eigen::Infinity>();  // one phase
    if (point.distance < spec.tolerance) return {BasinOutcome::kConverged, k + 1, point.distance};
  }
  point.steps = walk.steps_completed;
  switch (walk.status) {
    case StepStatus::kCompleted: point.outcome = BasinOutcome::kWalking; break;
    case StepStatus::kFellForward: point.outcome = BasinOutcome::kFellForward; break;
    case StepStatus::kFellBackward: point.outcome = BasinOutcome::kFellBackward; break;
    case StepStatus::kNoEvent: point.outcome = BasinOutcome::kNoHeelStrike; break;
    default: point.outcome = BasinOutcome::kIntegrationFailed; break;
  }
  return point;
}

// The start state of grid point (i, j), written out for the simplest walker: the fixed
// point with theta_st and theta_st_dot from the grid and phi = 2 theta_st.
Eigen::VectorXd simplest_start(const BasinSpec& spec, int i, int j) {
  Eigen::VectorXd x = gait().x;
  x[0] = spec.first.value(i);  // (the values themselves: AxisValuesRunFromLoToHiInclusive)
  x[2] = spec.second.value(j);
  x[1] = 2 * x[0];
  return x;
}

BasinRun run_slice(const BasinSpec& spec, int threads, BasinShard shard = {}) {
  BasinRunOptions options;
  options.threads = threads;
  options.shard = shard;
  return compute_basin(*gait().model, gait().p, gait().x, spec, IntegratorOptions{}, options);
}

bool same_bits(const BasinPoint& a, const BasinPoint& b) {
  return a.outcome == b.outcome && a.steps == b.steps &&
         std::memcmp(&a.distance, &b.distance, sizeof(double)) == 0;
}

TEST(Basin, AxisValuesRunFromLoToHiInclusive) {
  const BasinAxis axis{0, 0.15, 0.25, 11};
  EXPECT_EQ(axis.value(0), 0.15);
  EXPECT_EQ(axis.value(10), 0.25);  // exactly, not 0.15 + 10 * 0.01
  EXPECT_NEAR(axis.value(3), 0.18, 1e-16);
  EXPECT_EQ((BasinAxis{0, 0.15, 0.25, 1}.value(0)), 0.15);
}

TEST(Basin, StartStatesLieOnTheSectionFirstAxisFastest) {
  BasinSpec spec = simplest_slice(5, 4);
  Eigen::VectorXd x;
  ASSERT_TRUE(basin_start_state(*gait().model, gait().p, gait().x, spec, 5 + 3, x));  // (3, 1)
  EXPECT_EQ(x[0], spec.first.value(3));
  EXPECT_EQ(x[2], spec.second.value(1));
  EXPECT_EQ(x[1], 2 * x[0]);          // phi from the section
  EXPECT_EQ(x[3], gait().x[3]);       // phi_dot the gait's
  spec.fixed = {{3, -0.02}};
  ASSERT_TRUE(basin_start_state(*gait().model, gait().p, gait().x, spec, 0, x));
  EXPECT_EQ(x[3], -0.02);
  // theta_st <= 0 is no post-impact state of the simplest walker: off the section.
  spec.first = {0, -0.1, 0.1, 3};
  EXPECT_FALSE(basin_start_state(*gait().model, gait().p, gait().x, spec, 0, x));
  const BasinRun run = run_slice(spec, 1);
  EXPECT_EQ(run.points[0].outcome, BasinOutcome::kOffSection);
  EXPECT_EQ(run.points[0].steps, 0);
  EXPECT_TRUE(std::isnan(run.points[0].distance));
}

// The whole pipeline (grid, start states, early stops, threads) against walks written out
// directly, bit for bit: same outcome, same step, same distance.
TEST(Basin, SmallGridMatchesDirectWalksPointByPoint) {
  const BasinSpec spec = simplest_slice(12, 10);
  const BasinRun run = run_slice(spec, 2);
  ASSERT_EQ(run.points.size(), 120u);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 12; ++i) {
      const BasinPoint expected = classify_direct(simplest_start(spec, i, j), spec, IntegratorOptions{});
      const BasinPoint& got = run.points[j * 12 + i];
      EXPECT_TRUE(same_bits(got, expected))
          << "(" << i << ", " << j << "): " << to_string(got.outcome) << " " << got.steps << " "
          << got.distance << " vs " << to_string(expected.outcome) << " " << expected.steps
          << " " << expected.distance;
    }
  // The slice has every kind of walk the issue names but the time-out.
  const std::vector<long> counts = count_outcomes(run.points);
  EXPECT_GT(counts[static_cast<int>(BasinOutcome::kConverged)], 0);
  EXPECT_GT(counts[static_cast<int>(BasinOutcome::kFellForward)], 0);
  EXPECT_GT(counts[static_cast<int>(BasinOutcome::kFellBackward)], 0);
}

// Accuracy: the same grid against walks whose integrator steps are bounded (max_dt 0.005,
// tolerance 1e-12), so that no guard excursion can hide inside one step. The labels and
// the steps must agree at every point; the distances of converged points differ only by
// integration error (the converging step is the same, so both are below the tolerance).
TEST(Basin, SmallGridMatchesFineStepWalks) {
  const BasinSpec spec = simplest_slice(12, 10);
  const BasinRun run = run_slice(spec, 2);
  IntegratorOptions fine;
  fine.abs_tol = fine.rel_tol = 1e-12;
  fine.max_dt = 0.005;  // a twentieth of the steps' width at 1e-10 in late swing (~0.05)
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 12; ++i) {
      const BasinPoint expected = classify_direct(simplest_start(spec, i, j), spec, fine);
      const BasinPoint& got = run.points[j * 12 + i];
      EXPECT_EQ(got.outcome, expected.outcome) << "(" << i << ", " << j << ")";
      EXPECT_EQ(got.steps, expected.steps) << "(" << i << ", " << j << ")";
    }
}

TEST(Basin, OneAndTwoThreadsAgreeBitForBit) {
  const BasinSpec spec = simplest_slice(30, 20);
  const BasinRun one = run_slice(spec, 1), two = run_slice(spec, 2);
  ASSERT_EQ(one.points.size(), 600u);
  ASSERT_EQ(two.points.size(), 600u);
  EXPECT_FALSE(one.interrupted || two.interrupted);
  for (std::size_t k = 0; k < one.points.size(); ++k)
    EXPECT_TRUE(same_bits(one.points[k], two.points[k])) << k;
}

TEST(Basin, ShardsAreInterleavedPartsOfTheSameRun) {
  const BasinSpec spec = simplest_slice(13, 7);  // 91 points: the shards differ in size
  const BasinRun whole = run_slice(spec, 1);
  long total = 0;
  for (int s = 0; s < 4; ++s) {
    const BasinShard shard{s, 4};
    const BasinRun part = run_slice(spec, 2, shard);
    ASSERT_EQ(part.part_size, shard.size(91));
    ASSERT_EQ(static_cast<long>(part.points.size()), part.part_size);
    for (long k = 0; k < part.part_size; ++k)
      EXPECT_TRUE(same_bits(part.points[k], whole.points[shard.point(k)])) << s << " " << k;
    total += part.part_size;
  }
  EXPECT_EQ(total, 91);
  EXPECT_EQ((BasinShard{0, 4}.size(91)), 23);
  EXPECT_EQ((BasinShard{3, 4}.size(91)), 22);
  EXPECT_EQ((BasinShard{5, 8}.size(3)), 0);
}

TEST(Basin, StopKeepsTheFinishedPrefix) {
  // 10^4 points (about a second): the stopper thread runs long before the end, even on a
  // loaded machine.
  const BasinSpec spec = simplest_slice(100, 100);
  const BasinRun whole = run_slice(spec, 2);
  std::atomic<bool> stop{false};
  std::atomic<long> done{0};
  BasinRunOptions options;
  options.threads = 2;
  options.should_stop = [&stop] { return stop.load(); };
  options.points_done = &done;
  std::thread stopper([&] {
    while (done.load() < 300) std::this_thread::yield();
    stop = true;
  });
  const BasinRun run = compute_basin(*gait().model, gait().p, gait().x, spec, IntegratorOptions{},
                                     options);
  stopper.join();
  ASSERT_TRUE(run.interrupted);
  // The prefix ends at the first point no thread finished: while one thread walks a slow
  // point (30 steps), the other may finish many fast ones beyond it, which are dropped.
  EXPECT_GT(run.points.size(), 0u);
  EXPECT_LT(run.points.size(), 10000u);
  EXPECT_GE(done.load(), static_cast<long>(run.points.size()));
  for (std::size_t k = 0; k < run.points.size(); ++k)
    EXPECT_TRUE(same_bits(run.points[k], whole.points[k])) << k;
  // Stopped before it starts: nothing done, a valid (empty) prefix.
  const BasinRun none = compute_basin(*gait().model, gait().p, gait().x, spec, IntegratorOptions{},
                                      options);
  EXPECT_TRUE(none.interrupted);
  EXPECT_TRUE(none.points.empty());
}

TEST(Basin, StreamsBlocksInGridOrderWithTheSameBits) {
  const BasinSpec spec = simplest_slice(12, 10);
  const BasinRun whole = run_slice(spec, 1);
  BasinRunOptions options;
  options.threads = 2;
  options.block_points = 7;  // 120 points: 17 full blocks and one of 1
  std::vector<BasinPoint> streamed;
  long calls = 0;
  const BasinRun run = stream_basin(
      *gait().model, gait().p, gait().x, spec, IntegratorOptions{}, options,
      [&](long first, const BasinPoint* points, long count) {
        EXPECT_EQ(first, static_cast<long>(streamed.size()));  // each call goes on from the last
        EXPECT_GE(count, 1);
        EXPECT_LE(count, 7);
        streamed.insert(streamed.end(), points, points + count);
        ++calls;
      });
  EXPECT_FALSE(run.interrupted);
  EXPECT_TRUE(run.points.empty());
  EXPECT_EQ(run.computed, 120);
  EXPECT_EQ(run.points_held, 7);
  EXPECT_EQ(calls, 18);
  ASSERT_EQ(streamed.size(), whole.points.size());
  for (std::size_t k = 0; k < streamed.size(); ++k)
    EXPECT_TRUE(same_bits(streamed[k], whole.points[k])) << k;
  EXPECT_EQ(run.counts, count_outcomes(whole.points));
  EXPECT_EQ(whole.counts, count_outcomes(whole.points));
  EXPECT_EQ(whole.computed, 120);
}

// The largest grid (10^4 x 10^4 = 10^8 points) holds one block, and a stop ends it within
// the point in flight: the same path as `basin` answering SIGINT (BasinCli.*Largest*).
TEST(Basin, StopOnTheLargestGridEndsWithinThePointInFlight) {
  const BasinSpec spec = simplest_slice(BasinAxis::kMaxCount, BasinAxis::kMaxCount);
  constexpr long kStopAt = 100;
  for (const int threads : {1, 2}) {
    std::atomic<long> done{0};
    BasinRunOptions options;
    options.threads = threads;
    options.points_done = &done;
    options.should_stop = [&done] { return done.load() >= kStopAt; };
    std::vector<BasinPoint> streamed;
    const BasinRun run = stream_basin(*gait().model, gait().p, gait().x, spec, IntegratorOptions{},
                                      options, [&](long, const BasinPoint* points, long count) {
                                        streamed.insert(streamed.end(), points, points + count);
                                      });
    EXPECT_TRUE(run.interrupted);
    EXPECT_EQ(run.part_size, 100000000L);
    EXPECT_EQ(run.points_held, BasinRunOptions{}.block_points);  // not the grid's 10^8
    // Every worker starts a point only while done < kStopAt, so at most one point per
    // thread is in flight when the stop comes; one thread stops exactly there.
    EXPECT_LE(done.load(), kStopAt + threads - 1) << threads;
    EXPECT_LE(run.computed, done.load());
    if (threads == 1) EXPECT_EQ(run.computed, kStopAt);
    ASSERT_EQ(static_cast<long>(streamed.size()), run.computed);
    for (long k = 0; k < run.computed; k += 9) {  // the grid's first points, in order
      Eigen::VectorXd x0;
      ASSERT_TRUE(basin_start_state(*gait().model, gait().p, gait().x, spec, k, x0));
      const BasinPoint direct = classify_walk(*gait().model, x0, gait().p, gait().x, spec.steps,
                                              spec.tolerance, IntegratorOptions{});
      EXPECT_TRUE(same_bits(streamed[k], direct)) << k;
    }
  }
}

TEST(Basin, BlockSizeIsChecked) {
  BasinRunOptions options;
  options.block_points = 0;
  try {
    stream_basin(*gait().model, gait().p, gait().x, simplest_slice(3, 3), IntegratorOptions{},
                 options, [](long, const BasinPoint*, long) {});
    ADD_FAILURE() << "block_points 0 accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("basin block_points = 0: accepted: an integer >= 1"),
              std::string::npos)
        << e.what();
  }
}

TEST(Basin, SpecValidationNamesTheProblem) {
  const ModelInfo& info = gait().model->info();
  auto message = [&](const BasinSpec& spec) -> std::string {
    try {
      spec.validate(info);
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "";
  };
  BasinSpec spec = simplest_slice(3, 3);
  EXPECT_EQ(message(spec), "");
  spec.first.coordinate = 1;
  EXPECT_NE(message(spec).find("phi is fixed by the section"), std::string::npos) << message(spec);
  spec = simplest_slice(3, 3);
  spec.second.coordinate = 0;
  EXPECT_NE(message(spec).find("both axes are theta_st"), std::string::npos) << message(spec);
  spec = simplest_slice(3, 3);
  spec.first.hi = 0.1;
  EXPECT_NE(message(spec).find("accepted: finite LO < HI"), std::string::npos) << message(spec);
  spec = simplest_slice(3, 3);
  spec.fixed = {{2, 0.1}};
  EXPECT_NE(message(spec).find("theta_st_dot: it is a grid axis"), std::string::npos);
  spec = simplest_slice(3, 3);
  spec.tolerance = 0;
  EXPECT_NE(message(spec).find("tolerance"), std::string::npos);
}

}  // namespace
}  // namespace gaitcycle::testing
