#pragma once
/// @file
/// Basins of attraction: which start states on the section walk into a gait.
///
/// A basin grid samples two free section coordinates (ModelInfo::state_names, not
/// ModelInfo::section_dependent); every other coordinate is the gait's fixed point unless
/// the spec fixes it, and each start state is completed onto the section
/// (HybridModel::complete_section_state). Each start is walked step by step with
/// simulate_step and stops as soon as it is decided: converged (within the tolerance of the
/// fixed point), fallen, or out of steps. Points are independent and each one's result
/// depends only on its own start, so a run gives the same bits for any thread count and
/// any shard split.

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/stop.hpp"

namespace gaitcycle {

/// One axis of a basin grid: a state coordinate sampled at `count` evenly spaced values
/// from `lo` to `hi`, both included (count 1: `lo` alone), like numpy.linspace.
struct BasinAxis {
  int coordinate = 0;  ///< index into the state
  double lo = 0.0;     ///< first value
  double hi = 1.0;     ///< last value (exactly, for count > 1)
  int count = 1;       ///< number of values, in [1, kMaxCount]
  /// Most values per axis: a 10^4 x 10^4 grid is 10^8 points, streamed a block at a time
  /// (stream_basin), so its size bounds the run's time, not its memory.
  static constexpr int kMaxCount = 10000;
  /// The i-th value, i in [0, count).
  double value(int i) const;
};

/// What a basin computes.
struct BasinSpec {
  BasinAxis first;   ///< varies fastest in point order
  BasinAxis second;  ///< varies slowest
  /// Coordinates set to a value instead of the gait's (index, value); free coordinates only.
  std::vector<std::pair<int, double>> fixed;
  int steps = 30;  ///< K, the most steps walked from each start, in [1, kMaxSteps]
  /// Most steps: a typo guard. Even a gait with multipliers of modulus 0.999 comes 10^6
  /// times closer in 1.4 10^4 steps.
  static constexpr int kMaxSteps = 100000;
  /// Converged: the max-norm distance to the fixed point below this after some step k <= K.
  double tolerance = 1e-6;
  /// Number of grid points, first.count * second.count.
  long point_count() const { return static_cast<long>(first.count) * second.count; }
  /// Throws InvalidInput naming the field, the coordinate (by its state name) and the
  /// value: an axis or fixed coordinate that is not a free state coordinate (check_basin_axis;
  /// "phi is fixed by the section"), the same coordinate twice, a step count out of range,
  /// a tolerance that is not a finite number > 0.
  void validate(const ModelInfo& info) const;
};

/// Throws InvalidInput (the reason alone, e.g. "phi is fixed by the section ...") unless
/// `coordinate` is a state coordinate that the section leaves free.
void check_free_coordinate(const ModelInfo& info, int coordinate);
/// Throws InvalidInput (the reason alone) unless the axis is a free coordinate with finite
/// lo < hi and count in [1, BasinAxis::kMaxCount].
void check_basin_axis(const ModelInfo& info, const BasinAxis& axis);

/// How a walk from one grid point ended.
enum class BasinOutcome : std::uint8_t {
  kConverged,          ///< within the tolerance of the fixed point after some step k <= K
  kFellForward,        ///< the model's forward fall
  kFellBackward,       ///< the model's backward fall
  kNoHeelStrike,       ///< no event within IntegratorOptions::max_phase_time
  kWalking,            ///< K steps completed without converging
  kOffSection,         ///< no state of the section has these coordinates
  kIntegrationFailed,  ///< the integrator could not go on, or the state became non-finite
};
/// Number of BasinOutcome values.
constexpr int kBasinOutcomeCount = 7;
/// "converged", "fell_forward", "fell_backward", "no_heel_strike", "walking",
/// "off_section", "integration_failed".
const char* to_string(BasinOutcome outcome);

/// The result at one grid point.
struct BasinPoint {
  BasinOutcome outcome = BasinOutcome::kOffSection;  ///< how the walk ended
  /// The converging step (converged), K (walking), the steps completed before the failing
  /// one (falls, no heel strike, failures), 0 (off the section).
  int steps = 0;
  /// Max-norm distance to the fixed point after the last completed step (of the start
  /// state if none was completed); NaN off the section.
  double distance = 0.0;
};

/// The start state of grid point `index` (first axis fastest): the fixed point, then
/// spec.fixed, then the two grid values, completed onto the section. Returns false when
/// the model has no section state there (x is then unspecified).
bool basin_start_state(const HybridModel& model, const Eigen::VectorXd& p,
                       const Eigen::VectorXd& fixed_point, const BasinSpec& spec, long index,
                       Eigen::VectorXd& x);

/// Walks from x0 step by step (simulate_step, no sensitivities) and classifies the walk;
/// stops at the first step after which the distance to the fixed point is below
/// `tolerance`, at a failure, or after `steps` steps.
BasinPoint classify_walk(const HybridModel& model, const Eigen::VectorXd& x0,
                         const Eigen::VectorXd& p, const Eigen::VectorXd& fixed_point,
                         int steps, double tolerance, const IntegratorOptions& options);

/// A deterministic part of a grid for one process of many: the points i with
/// i mod count = index (interleaved, so that every part gets its share of the costly
/// points near the gait).
struct BasinShard {
  int index = 0;  ///< I, in [0, count)
  int count = 1;  ///< N >= 1
  /// Points of the part in a grid of `points`.
  long size(long points) const { return points > index ? (points - index - 1) / count + 1 : 0; }
  /// Grid index of the part's k-th point.
  long point(long k) const { return index + k * static_cast<long>(count); }
  /// Throws InvalidInput unless 0 <= index < count.
  void validate() const;
};

/// How compute_basin and stream_basin run.
struct BasinRunOptions {
  int threads = 1;    ///< worker threads (the calling thread is one of them), >= 1
  BasinShard shard;   ///< which part of the grid
  /// Points computed between two hand-overs to the sink, >= 1: the results held in memory
  /// at once. 2^14 points (256 KiB) keep 1024 threads busy with 16 points each, and the
  /// idle tail of a block (the last chunk in flight) below 1% of its time.
  long block_points = 1 << 14;
  /// Polled by every worker before each point; once it returns true no worker starts
  /// another point (BasinRun::interrupted). Called from several threads at once: it must
  /// be thread-safe, e.g. reading a `std::atomic<bool>` a signal handler sets (stop.hpp).
  StopRequest should_stop;
  /// Incremented once per finished point, for progress reports from another thread.
  std::atomic<long>* points_done = nullptr;
};

/// The result of compute_basin and stream_basin.
struct BasinRun {
  /// compute_basin: the part's points in grid order, all of them or after a stop the
  /// contiguous prefix of finished ones (later finished points are dropped, so a file is
  /// always a prefix). stream_basin: empty (the points went to the sink).
  std::vector<BasinPoint> points;
  long computed = 0;         ///< points in the prefix (handed to the sink)
  std::vector<long> counts;  ///< of those, per outcome (indexed by BasinOutcome)
  long part_size = 0;        ///< points in the part (BasinShard::size of the grid)
  /// Most results held in memory at once: min(block_points, part_size), whatever the grid.
  long points_held = 0;
  bool interrupted = false;  ///< stopped before every point was finished
  double seconds = 0.0;      ///< wall time of the grid
};

/// Receives `count` finished points of the part, in grid order: part indices
/// [first, first + count), each call starting where the previous one ended.
using BasinSink = std::function<void(long first, const BasinPoint* points, long count)>;

/// Classifies every point of the part on `options.threads` threads sharing one model, a
/// block of BasinRunOptions::block_points at a time, and hands each block's finished
/// prefix to `sink` (on the calling thread) before starting the next: memory is O(block),
/// not O(grid). After a stop the sink has received the contiguous prefix of finished
/// points. Throws InvalidInput for an invalid spec, shard, thread count, block size or
/// integrator options; an exception from `sink` ends the run and propagates.
BasinRun stream_basin(const HybridModel& model, const Eigen::VectorXd& p,
                      const Eigen::VectorXd& fixed_point, const BasinSpec& spec,
                      const IntegratorOptions& integrator, const BasinRunOptions& options,
                      const BasinSink& sink);

/// stream_basin collecting the points into BasinRun::points (O(grid) memory).
BasinRun compute_basin(const HybridModel& model, const Eigen::VectorXd& p,
                       const Eigen::VectorXd& fixed_point, const BasinSpec& spec,
                       const IntegratorOptions& integrator, const BasinRunOptions& options);

/// Number of points per outcome, indexed by BasinOutcome.
std::vector<long> count_outcomes(const std::vector<BasinPoint>& points);

}  // namespace gaitcycle
