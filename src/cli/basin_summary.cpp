#include "basin_summary.hpp"

#include <sched.h>

#include <algorithm>
#include <cstdio>
#include <thread>
#include <vector>

#include "format.hpp"
#include "report.hpp"
#include "schema.hpp"

namespace gaitcycle::cli {
namespace {

std::string two_digits(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", value);
  return text;
}

}  // namespace

int available_cores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void check_tolerance_floor(const std::string& name, double tolerance, const FoundGait& gait,
                           const Stability& stability) {
  if (!stability.stable) return;
  const double floor = gait.residual / (1.0 - stability.max_abs_multiplier);
  if (tolerance <= 10.0 * floor)
    schema::reject(name, format_number(tolerance),
                   "above " + two_digits(10.0 * floor) + ": walks cannot settle closer to this gait than about " +
                       two_digits(floor) + " (its residual / (1 - max |multiplier|))");
}

nlohmann::ordered_json basin_summary_json(const Problem& problem, const BasinSpec& spec,
                                          const BasinShard& shard, int threads,
                                          const FoundGait& gait, const Stability& stability,
                                          const BasinRun& run, const nlohmann::ordered_json& out) {
  using Json = nlohmann::ordered_json;
  const ModelInfo& info = problem.model->info();
  const std::vector<long>& counts = run.counts;
  Json counts_json = Json::object();
  for (int o = 0; o < kBasinOutcomeCount; ++o)
    counts_json[to_string(static_cast<BasinOutcome>(o))] = counts[o];
  auto axis_json = [&](const BasinAxis& axis) {
    return Json{{"name", info.state_names[axis.coordinate]},
                {"lo", axis.lo}, {"hi", axis.hi}, {"count", axis.count}};
  };
  Json fixed = Json::object();
  for (const auto& entry : spec.fixed) fixed[info.state_names[entry.first]] = entry.second;
  const long computed = run.computed;
  const double rate = run.seconds > 0.0 ? computed / run.seconds : 0.0;
  return {{"model", info.name},
          {"params", params_json(problem)},
          {"state_names", info.state_names},
          {"fixed_point", std::vector<double>(gait.x.data(), gait.x.data() + gait.x.size())},
          {"period", gait.period},
          {"stable", stability.stable},
          {"max_abs_multiplier", stability.max_abs_multiplier},
          {"grid", {axis_json(spec.first), axis_json(spec.second)}},
          {"fixed", fixed},
          {"steps", spec.steps},
          {"tolerance", spec.tolerance},
          {"points", spec.point_count()},
          {"shard", {{"index", shard.index}, {"count", shard.count}}},
          {"part_points", run.part_size},
          {"computed", computed},
          {"interrupted", run.interrupted},
          {"counts", counts_json},
          {"converged_fraction", computed > 0 ? static_cast<double>(counts[0]) / computed : 0.0},
          {"threads", threads},
          {"seconds", run.seconds},
          {"points_per_second", rate},
          {"points_per_second_per_thread", rate / threads},
          {"out", out}};
}

}  // namespace gaitcycle::cli
