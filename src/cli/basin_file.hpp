#pragma once
// A basin map CSV (issue 11's `basin` output) read back for `plot basin`: a header naming
// the two grid coordinates then `outcome`, `steps`, `distance`; one row per grid cell in
// grid order, the first coordinate varying fastest; comment lines start with '#'. Comments
// this reader understands: `# interrupted` (the grid stops early), `# fixed_point: X, Y`
// (the gait's fixed point in the two coordinates), `# model: ...` and `# params: ...`
// (shown in the title), `# points: M` (the cells the whole grid has) and `# shard: I/N`
// (a part, refused). Every name that reaches the picture is checked: the model one of the
// CLI's, the coordinates its states (plain identifiers without a model), the parameters
// its own with numbers, no control characters.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gaitcycle::cli {

/// The outcomes, in the order of their codes in the picture's data.
const std::vector<std::string>& basin_outcomes();

struct BasinFile {
  std::string source;
  std::string x_name, y_name;  ///< the grid coordinates, as the header names them
  std::vector<double> xs;      ///< the first coordinate's values (one grid row)
  std::vector<double> ys;      ///< the second's, one per grid row present
  /// Outcome code per cell (index into basin_outcomes()), row by row; -1 where an
  /// interrupted grid has no cell.
  std::vector<int> outcome;
  std::vector<double> steps, distance;  ///< per cell (NaN where none)
  bool interrupted = false;
  std::optional<Eigen::Vector2d> fixed_point;
  std::string model, params;  ///< from the comments, "" if none
};

/// Parses the CSV text; InvalidInput naming `source`, the line and what is accepted.
BasinFile parse_basin_csv(const std::string& text, const std::string& source);

/// Reads and parses the file.
BasinFile read_basin_csv(const std::string& path);

/// Parses "x,y" (two finite numbers) for `flag`.
Eigen::Vector2d parse_point(const std::string& text, const std::string& flag);

}  // namespace gaitcycle::cli
