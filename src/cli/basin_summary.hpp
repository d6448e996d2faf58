#pragma once
// What `basin` checks and reports around compute_basin, shared with the Python bindings
// (python/src/basin_binding.cpp): the default thread count, the tolerance's floor for the
// gait, and the --json summary.

#include <nlohmann/json.hpp>
#include <string>

#include "found_gait.hpp"
#include "gaitcycle/basin.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/stability.hpp"

namespace gaitcycle::cli {

/// Every core this process may run on: its affinity mask (a Slurm job's allocation), not
/// the whole machine.
int available_cores();

/// Iterates near the fixed point obey d' <= |mu| d + r (r: the map's residual there), so a
/// walk gets no closer than about r / (1 - |mu|): a tolerance within 10x of that floor
/// would be decided by the solver's residual, not by the dynamics. Throws InvalidInput
/// naming `name` (the flag or keyword) for such a tolerance of a stable gait.
void check_tolerance_floor(const std::string& name, double tolerance, const FoundGait& gait,
                           const Stability& stability);

/// `basin --json`'s summary of a run; `out` is the CSV file written (null: none).
nlohmann::ordered_json basin_summary_json(const Problem& problem, const BasinSpec& spec,
                                          const BasinShard& shard, int threads,
                                          const FoundGait& gait, const Stability& stability,
                                          const BasinRun& run, const nlohmann::ordered_json& out);

}  // namespace gaitcycle::cli
