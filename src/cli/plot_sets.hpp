#pragma once
// `find --plot DIR` and `continue --plot DIR`: the pictures that go with their answer,
// written in one go (each as `gaitcycle plot` would write it).

#include <nlohmann/json.hpp>
#include <string>

#include "drawn_gait.hpp"

namespace gaitcycle::cli {

/// Checks `--plot DIR` before any work: gnuplot is on PATH and DIR is a folder (made if it
/// does not exist). InvalidInput otherwise.
void prepare_plot_directory(const std::string& dir);

/// angles.png, phase.png, multipliers.png and, for a model that describes its body,
/// walk.gif (each with its .dat and .gp) in DIR.
void write_gait_pictures(const DrawnGait& gait, const std::string& dir);

/// branch.png and multipliers.png of a `continue` result (its --json object) in DIR.
void write_branch_pictures(const nlohmann::ordered_json& result, const std::string& source,
                           const std::string& dir);

}  // namespace gaitcycle::cli
