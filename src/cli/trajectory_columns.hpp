#pragma once
// The columns of a recorded walk, shared by `simulate --out` and Python's simulate():
// every state name of every phase, the section's first, so that phases of their own sizes
// (a locked knee has no shank coordinate) fill one table; a phase without a coordinate
// leaves its cell empty.

#include <algorithm>
#include <string>
#include <vector>

#include "gaitcycle/hybrid_model.hpp"

namespace gaitcycle::cli {

struct TrajectoryColumns {
  std::vector<std::string> names;           ///< the leading columns, then the coordinates
  std::vector<std::vector<int>> of_phase;   ///< of_phase[k][i]: the column of phase k's x[i]
};

/// The columns after `leading` (e.g. time, step, phase) for `info`'s phases.
inline TrajectoryColumns trajectory_columns(const ModelInfo& info,
                                            std::vector<std::string> leading = {}) {
  TrajectoryColumns c;
  c.names = std::move(leading);
  auto column_of = [&c](const std::string& name) {
    const auto it = std::find(c.names.begin(), c.names.end(), name);
    if (it != c.names.end()) return static_cast<int>(it - c.names.begin());
    c.names.push_back(name);
    return static_cast<int>(c.names.size()) - 1;
  };
  for (const auto& name : info.state_names) column_of(name);
  for (int k = 0; k < info.phase_count(); ++k) {
    c.of_phase.emplace_back();
    for (const auto& name : info.phase_names_of_state(k)) c.of_phase.back().push_back(column_of(name));
  }
  return c;
}

}  // namespace gaitcycle::cli
