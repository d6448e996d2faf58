#include "basin_flags.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "cli_common.hpp"
#include "echo.hpp"
#include "gaitcycle/errors.hpp"
#include "schema.hpp"

namespace gaitcycle::cli {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string::size_type begin = 0;
  while (true) {
    const auto end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

std::string free_coordinates(const ModelInfo& info) {
  std::vector<std::string> names;
  for (int i = 0; i < info.state_dim(); ++i)
    if (std::find(info.section_dependent.begin(), info.section_dependent.end(), i) ==
        info.section_dependent.end())
      names.push_back(info.state_names[i]);
  return schema::choice_list(names);
}

int coordinate_named(const std::string& name, const ModelInfo& info, const std::string& flag,
                     const std::string& text) {
  const auto it = std::find(info.state_names.begin(), info.state_names.end(), name);
  if (it == info.state_names.end())
    throw InvalidInput(flag + " = " + echo_text(text) + ": NAME must be a free state coordinate of " +
                       info.name + ": " + free_coordinates(info));
  const int coordinate = static_cast<int>(it - info.state_names.begin());
  try {
    check_free_coordinate(info, coordinate);
  } catch (const InvalidInput& e) {
    throw InvalidInput(flag + " = " + echo_text(text) + ": " + e.what() + " (" + free_coordinates(info) + ")");
  }
  return coordinate;
}

}  // namespace

BasinAxis parse_grid_flag(const std::string& text, const ModelInfo& info) {
  const auto eq = text.find('=');
  const std::vector<std::string> range =
      eq == std::string::npos ? std::vector<std::string>{} : split(text.substr(eq + 1), ':');
  if (eq == std::string::npos || eq == 0 || range.size() != 3)
    schema::reject("--grid", echo_text(text), "NAME=LO:HI:N, e.g. --grid theta_st=0.15:0.25:500");
  BasinAxis axis;
  const std::string name = text.substr(0, eq);
  axis.coordinate = coordinate_named(name, info, "--grid", text);
  const std::string field = "--grid " + name;
  axis.lo = schema::flag_number(field + " LO", range[0], schema::RealRule{});
  axis.hi = schema::flag_number(field + " HI", range[1],
                                schema::above(axis.lo, "the grid runs from LO up to HI"));
  axis.count = static_cast<int>(schema::flag_integer(
      field + " N", range[2], schema::integers(1, BasinAxis::kMaxCount, "points along the axis")));
  check_basin_axis(info, axis);
  return axis;
}

std::pair<int, double> parse_fix_flag(const std::string& text, const ModelInfo& info) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    schema::reject("--fix", echo_text(text), "NAME=VALUE, e.g. --fix phi_dot=-0.02");
  const std::string name = text.substr(0, eq);
  const int coordinate = coordinate_named(name, info, "--fix", text);
  return {coordinate, schema::flag_number("--fix " + name, text.substr(eq + 1), schema::RealRule{})};
}

BasinShard parse_shard_flag(const std::string& text) {
  const std::vector<std::string> parts = split(text, '/');
  const std::string accepted = "I/N with integers 0 <= I < N, e.g. 0/4";
  if (parts.size() != 2) schema::reject("--shard", echo_text(text), accepted);
  BasinShard shard;
  shard.count = static_cast<int>(schema::flag_integer(
      "--shard N", parts[1], schema::integers(1, std::numeric_limits<int>::max(), "the parts")));
  shard.index = static_cast<int>(
      schema::flag_integer("--shard I", parts[0], schema::integers(0, shard.count - 1, "0 <= I < N")));
  return shard;
}

}  // namespace gaitcycle::cli
