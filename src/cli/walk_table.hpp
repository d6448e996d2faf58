#pragma once
// The data of the angles and phase pictures: a walk's samples and its events.

#include <string>
#include <utility>
#include <vector>

#include "drawn_gait.hpp"
#include "plot_table.hpp"

namespace gaitcycle::cli {

/// Index pairs (angle, its rate) of the state, by name: q and q_dot. InvalidInput naming
/// the model and `kind` if some coordinate has no rate or the names do not pair up.
std::vector<std::pair<int, int>> angle_rate_pairs(const ModelInfo& info, const std::string& kind);

/// Data set 0, "walk": time step phase <state> (columns 1, 2, 3, then 4.. for the state),
/// a curve per phase; its first row is time 0 at the fixed point. Data set 1, "events":
/// time step phase <state>_minus <state>_plus (the states just before and after each reset).
void write_walk_sets(PlotTable& table, const ModelInfo& info, const WalkTrace& trace);

/// gnuplot column of state component i in data set 0, and of its pre-/post-event values
/// in data set 1.
inline int sample_column(int i) { return 4 + i; }
inline int minus_column(int i) { return 4 + i; }
inline int plus_column(int i, int n) { return 4 + n + i; }

}  // namespace gaitcycle::cli
