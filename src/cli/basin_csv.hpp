#pragma once
// The basin's CSV file. Comment lines (#) describe the run: everything its rows depend on
// (model, parameters, fixed point, grid, fixed coordinates, steps, tolerance, integrator),
// then `# points: M`, for a part `# shard: I/N`, then the column line, one row per point
// in grid order (first axis fastest), and after an interrupted run
// `# interrupted: N of M points`. Doubles are written with %.17g (they round-trip).
// `# fixed_point:` holds the gait's two grid coordinates, `# gait:` its whole state.
//
//   # gaitcycle basin
//   # model: simplest
//   # params: gamma = 0.0089999999999999993
//   # fixed_point: 0.20031090054706141, -0.19983247300881807
//   ...
//   # points: 250000
//   theta_st,theta_st_dot,outcome,steps,distance
//   0.14999999999999999,-0.29999999999999999,fell_backward,0,0.10062...

#include <Eigen/Core>
#include <string>

#include "gaitcycle/basin.hpp"
#include "gaitcycle/problem.hpp"

namespace gaitcycle::cli {

/// The comment lines common to a whole run and all its parts (no shard line), ending
/// with `# points: M\n`.
std::string basin_description(const Problem& problem, const BasinSpec& spec,
                              const Eigen::VectorXd& fixed_point);

/// `# points: ` prefix of the description's last line (basin-merge reads M from it).
inline constexpr const char* kPointsPrefix = "# points: ";
/// `# shard: ` prefix of a part's shard line.
inline constexpr const char* kShardPrefix = "# shard: ";
/// `# interrupted: ` prefix of an interrupted run's last line.
inline constexpr const char* kInterruptedPrefix = "# interrupted: ";

/// `value` as the file writes every double: %.17g (it reads back exactly).
std::string exact_number(double value);

/// `# shard: I/N\n`.
std::string shard_line(const BasinShard& shard);

/// `NAME1,NAME2,outcome,steps,distance\n`.
std::string column_line(const ModelInfo& info, const BasinSpec& spec);

/// Appends the row of grid point `index`.
void append_row(std::string& out, const BasinSpec& spec, long index, const BasinPoint& point);

/// `# interrupted: N of M points\n`.
std::string interrupted_line(long written, long total);

}  // namespace gaitcycle::cli
