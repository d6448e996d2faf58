#pragma once
// Strict parsing of the basin's flags. Each error is one InvalidInput line naming the
// flag, the value as given and what is accepted.

#include <string>
#include <utility>

#include "gaitcycle/basin.hpp"
#include "gaitcycle/hybrid_model.hpp"

namespace gaitcycle::cli {

/// `--grid NAME=LO:HI:N`: NAME a free state coordinate, LO < HI finite, N in [1, 10000].
BasinAxis parse_grid_flag(const std::string& text, const ModelInfo& info);

/// `--fix NAME=VALUE`: NAME a free state coordinate, VALUE finite.
std::pair<int, double> parse_fix_flag(const std::string& text, const ModelInfo& info);

/// `--shard I/N`: integers with 0 <= I < N.
BasinShard parse_shard_flag(const std::string& text);

}  // namespace gaitcycle::cli
