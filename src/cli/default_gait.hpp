#pragma once
// The gait `gaitcycle find PROBLEM.json` reports with its defaults: Ipopt multiple
// shooting from the problem's guess if it has one, else the global search's most stable
// gait. For commands that start from a gait (basin).

#include <optional>
#include <string>

#include "found_gait.hpp"
#include "gaitcycle/problem.hpp"

namespace gaitcycle::cli {

/// The gait and how it was found ("guess" or "search"); nullopt with `failure` saying why
/// when there is none.
std::optional<FoundGait> default_gait(const Problem& problem, std::string& warm_start,
                                      std::string& failure);

}  // namespace gaitcycle::cli
