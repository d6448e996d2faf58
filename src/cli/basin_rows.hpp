#pragma once
// The rows `basin` writes, read back one by one (basin-merge checks every row of every
// part): the grid and the step limit from a file's comment lines, and a row checked
// against the grid point it must hold, in the exact form append_row writes it.

#include <string>

#include "gaitcycle/basin.hpp"

namespace gaitcycle::cli {

/// What a basin file's `# grid:`, `# walks:` and `# points:` lines say its rows are.
struct BasinLayout {
  std::string first_name, second_name;  ///< the grid coordinates (the column line's first two)
  BasinAxis first, second;              ///< their values (coordinate unused)
  int steps = 0;                        ///< K
  long points = 0;                      ///< M = first.count * second.count
};

/// Reads the layout from a file's comment lines (the text before its column line);
/// throws InvalidInput (the reason alone) naming the line that is missing or unreadable.
BasinLayout read_basin_layout(const std::string& description);

/// `NAME1,NAME2,outcome,steps,distance`, the column line of the layout (no line end).
std::string layout_columns(const BasinLayout& layout);

/// "" if `row` (no line end) is the row of grid point `index` as `basin` writes it: five
/// fields, the point's two grid values, an outcome name, its step count in [0, K] as the
/// outcome allows, and its distance (`nan` exactly off the section, else a finite number
/// >= 0), every number in %.17g form. Otherwise what is wrong with it, one line.
std::string basin_row_problem(const BasinLayout& layout, long index, const std::string& row);

}  // namespace gaitcycle::cli
