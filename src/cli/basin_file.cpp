#include "basin_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "cli_common.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "echo.hpp"
#include "input_file.hpp"
#include "schema.hpp"

namespace gaitcycle::cli {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  const auto b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(trim(f));
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

// "key: value" of a comment line, if it has that key.
bool comment_value(const std::string& comment, const std::string& key, std::string& value) {
  if (comment.compare(0, key.size() + 1, key + ":") != 0) return false;
  value = trim(comment.substr(key.size() + 1));
  return true;
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)}); }

}  // namespace

const std::vector<std::string>& basin_outcomes() {
  static const std::vector<std::string> outcomes = {"converged", "walking", "fell_forward",
                                                    "fell_backward", "no_heel_strike"};
  return outcomes;
}

Eigen::Vector2d parse_point(const std::string& text, const std::string& flag) {
  std::string spaced = text;
  std::replace(spaced.begin(), spaced.end(), ',', ' ');
  std::stringstream in(spaced);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  if (tokens.size() != 2)
    throw InvalidInput(flag + " = " + echo_text(text) + ": must be two numbers x,y (the fixed point in the "
                       "basin's two coordinates)");
  return {schema::flag_number(flag + " x", tokens[0], schema::RealRule{}),
          schema::flag_number(flag + " y", tokens[1], schema::RealRule{})};
}

BasinFile parse_basin_csv(const std::string& text, const std::string& source) {
  BasinFile f;
  f.source = source;
  std::stringstream in(text);
  std::vector<std::string> header;
  int outcome_col = -1, steps_col = -1, distance_col = -1;
  std::vector<double> cell_x, cell_y;
  int line_no = 0;
  const auto fail = [&](const std::string& what) -> InvalidInput {
    return InvalidInput(echo_path(source) + ":" + std::to_string(line_no) + ": " + what);
  };
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      const std::string comment = trim(t.substr(1));
      std::string value;
      if (comment == "interrupted" || comment.rfind("interrupted", 0) == 0) f.interrupted = true;
      if (comment_value(comment, "fixed_point", value)) f.fixed_point = parse_point(value, "# fixed_point:");
      if (comment_value(comment, "model", value)) f.model = value;
      if (comment_value(comment, "params", value)) f.params = value;
      continue;
    }
    const std::vector<std::string> fields = split(t);
    if (header.empty()) {
      header = fields;
      for (std::size_t c = 0; c < header.size(); ++c) {
        if (header[c] == "outcome") outcome_col = int(c);
        if (header[c] == "steps") steps_col = int(c);
        if (header[c] == "distance") distance_col = int(c);
      }
      if (header.size() < 3 || outcome_col < 2)
        throw fail("header = " + echo_text(t) + ": must be the two grid coordinates, then outcome, steps, "
                   "distance (e.g. theta_st,theta_st_dot,outcome,steps,distance)");
      f.x_name = header[0];
      f.y_name = header[1];
      continue;
    }
    if (fields.size() != header.size())
      throw fail(std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    cell_x.push_back(schema::flag_number(source + ":" + std::to_string(line_no) + ": " + f.x_name, fields[0], schema::RealRule{}));
    cell_y.push_back(schema::flag_number(source + ":" + std::to_string(line_no) + ": " + f.y_name, fields[1], schema::RealRule{}));
    const auto& names = basin_outcomes();
    const auto it = std::find(names.begin(), names.end(), fields[std::size_t(outcome_col)]);
    if (it == names.end())
      throw fail("outcome = " + echo_text(fields[std::size_t(outcome_col)]) +
                 ": must be one of " + schema::choice_list(names));
    f.outcome.push_back(int(it - names.begin()));
    const auto optional_number = [&](int col) {
      return col < 0 ? NAN : schema::flag_number(source + ":" + std::to_string(line_no) + ": " + header[std::size_t(col)], fields[std::size_t(col)], schema::RealRule{});
    };
    f.steps.push_back(optional_number(steps_col));
    f.distance.push_back(optional_number(distance_col));
  }
  if (header.empty()) throw InvalidInput(source + ": no header line (a basin CSV starts with its column names)");
  if (cell_x.empty()) throw InvalidInput(source + ": no grid cells after the header");

  // The grid: the first coordinate varies fastest.
  std::size_t nx = 0;
  while (nx < cell_x.size() && cell_y[nx] == cell_y[0]) f.xs.push_back(cell_x[nx++]);
  const std::size_t rows = (cell_x.size() + nx - 1) / nx;
  for (std::size_t r = 0; r < rows; ++r) {
    f.ys.push_back(cell_y[r * nx]);
    for (std::size_t i = 0; i < nx && r * nx + i < cell_x.size(); ++i) {
      const std::size_t c = r * nx + i;
      if (!same(cell_x[c], f.xs[i]) || !same(cell_y[c], f.ys[r]))
        throw InvalidInput(source + ": cell " + std::to_string(c + 1) + " (" + f.x_name + " " +
                           format_number(cell_x[c]) + ", " + f.y_name + " " + format_number(cell_y[c]) +
                           ") is not on the grid of the first row (" + std::to_string(nx) +
                           " cells with " + f.x_name + " varying fastest)");
    }
  }
  if (cell_x.size() % nx != 0) {
    if (!f.interrupted)
      throw InvalidInput(source + ": the last grid row has " + std::to_string(cell_x.size() % nx) +
                         " of " + std::to_string(nx) + " cells and the file is not marked '# interrupted'");
    const std::size_t missing = nx - cell_x.size() % nx;
    f.outcome.insert(f.outcome.end(), missing, -1);
    f.steps.insert(f.steps.end(), missing, NAN);
    f.distance.insert(f.distance.end(), missing, NAN);
  }
  if (f.xs.size() < 2 || f.ys.size() < 2)
    throw InvalidInput(source + ": a grid of " + std::to_string(f.xs.size()) + " x " +
                       std::to_string(f.ys.size()) + " cells; a basin picture needs at least 2 x 2");
  return f;
}

BasinFile read_basin_csv(const std::string& path) {
  // A basin CSV is ~60 bytes a point: 4 GiB is a grid of 7e7 points, beyond any picture.
  return parse_basin_csv(read_input_file(path, "basin CSV", std::int64_t{4} << 30), path);
}

}  // namespace gaitcycle::cli
