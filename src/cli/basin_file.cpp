#include "basin_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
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

// Names reach gnuplot scripts as titles and labels: none may hold a control character.
bool has_control(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return byte < 0x20 || byte == 0x7F;
  });
}

// A name as models give them: at most 64 characters (every message that names it stays
// bounded), a letter or underscore first, then letters, digits and underscores.
constexpr std::size_t kMaxNameLength = 64;
bool is_identifier(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || std::isdigit(static_cast<unsigned char>(name[0])))
    return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// A comment line's place and raw text, for checks once the whole file is read.
struct Located {
  int line = 0;
  std::string text;
};

// The whole of `text` as a finite double.
bool finite_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

// "part I/N" of `# shard: I/N`, N > 1; "" for a whole run (N = 1) or another text.
bool is_part(const std::string& value) {
  const std::size_t slash = value.find('/');
  double count = 0;
  return slash != std::string::npos && finite_number(trim(value.substr(slash + 1)), count) &&
         count > 1;
}

// Checks the names a basin file gives gnuplot (basin_csv.cpp writes them): a model of
// the CLI's registry, the grid coordinates its state names (plain identifiers without a
// model line), `# params:` its parameters with numbers; throws naming file, line, field.
void check_names(const std::string& source, const Located& model_line, const Located& params_line,
                 const Located& header_line, const std::string& model,
                 const std::vector<std::string>& coordinates, const std::string& params) {
  const auto fail = [&](int line, const std::string& what) {
    return InvalidInput(echo_path(source) + ":" + std::to_string(line) + ": " + what);
  };
  for (const Located* located : {&model_line, &params_line, &header_line})
    if (located->line > 0 && has_control(located->text))
      throw fail(located->line, echo_text(located->text) +
                                    " holds a control character; accepted: printable text");
  std::vector<std::string> state_names, parameter_names;
  if (model_line.line > 0) {
    const std::vector<std::string> models = cli_registry().names();
    if (std::find(models.begin(), models.end(), model) == models.end())
      throw fail(model_line.line, "# model: " + echo_text(model) + ": must be one of " +
                                      schema::choice_list(models));
    const auto made = cli_registry().create(model);
    const ModelInfo& info = made->info();
    state_names = info.state_names;
    for (const auto& parameter : info.parameters) parameter_names.push_back(parameter.name);
  }
  for (std::size_t c = 0; c < coordinates.size(); ++c) {
    const std::string field = std::string("header coordinate ") + (c ? "2" : "1") + " = " +
                              echo_text(coordinates[c]);
    if (model_line.line > 0 &&
        std::find(state_names.begin(), state_names.end(), coordinates[c]) == state_names.end())
      throw fail(header_line.line, field + ": must be a state of " + model + ": " +
                                       schema::choice_list(state_names));
    if (model_line.line == 0 && !is_identifier(coordinates[c]))
      throw fail(header_line.line, field + ": must be a name [A-Za-z_][A-Za-z0-9_]* of at most " +
                                       std::to_string(kMaxNameLength) + " characters");
  }
  if (params_line.line == 0) return;
  std::stringstream in(params);
  for (std::string entry; std::getline(in, entry, ',');) {
    const std::size_t equals = entry.find('=');
    const std::string name = trim(entry.substr(0, equals));
    double value = 0;
    if (model_line.line > 0 &&
        std::find(parameter_names.begin(), parameter_names.end(), name) == parameter_names.end())
      throw fail(params_line.line, "# params: name " + echo_text(name) + ": must be a parameter of " +
                                       model + ": " + schema::choice_list(parameter_names));
    if (model_line.line == 0 && !is_identifier(name))
      throw fail(params_line.line, "# params: name " + echo_text(name) +
                                       ": must be a name [A-Za-z_][A-Za-z0-9_]*");
    const std::string number = equals == std::string::npos ? "" : trim(entry.substr(equals + 1));
    if (!finite_number(number, value))
      throw fail(params_line.line, "# params: " + name + " = " + echo_text(number) +
                                       ": must be a finite number (NAME = VALUE, ...)");
  }
}

}  // namespace

const std::vector<std::string>& basin_outcomes() {
  // Every outcome `basin` writes (to_string(BasinOutcome)).
  static const std::vector<std::string> outcomes = {"converged",      "walking",     "fell_forward",
                                                    "fell_backward",  "no_heel_strike", "off_section",
                                                    "integration_failed"};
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
  std::vector<int> cell_line;
  Located model_line, params_line, header_line, points_line;
  long points = -1;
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
      if (comment_value(comment, "model", value)) {
        f.model = value;
        model_line = {line_no, line};
      }
      if (comment_value(comment, "params", value)) {
        f.params = value;
        params_line = {line_no, line};
      }
      if (comment_value(comment, "shard", value) && is_part(value))
        throw fail("# shard: " + echo_text(value) + ": one part of a sharded basin; accepted: a "
                   "whole run (join all the parts with gaitcycle basin-merge)");
      if (comment_value(comment, "points", value)) {
        double m = 0;
        if (!finite_number(value, m) || m < 1 || m != std::floor(m))
          throw fail("# points: " + echo_text(value) + ": must be an integer >= 1");
        points = static_cast<long>(m);
        points_line = {line_no, line};
      }
      continue;
    }
    const std::vector<std::string> fields = split(t);
    if (header.empty()) {
      if (has_control(line))  // before its names go into any message
        throw fail(echo_text(line) + " holds a control character; accepted: printable text");
      header = fields;
      for (std::size_t c = 0; c < header.size(); ++c) {
        if (header[c] == "outcome") outcome_col = int(c);
        if (header[c] == "steps") steps_col = int(c);
        if (header[c] == "distance") distance_col = int(c);
      }
      if (header.size() < 3 || outcome_col < 2)
        throw fail("header = " + echo_text(t) + ": must be the two grid coordinates, then outcome, steps, "
                   "distance (e.g. theta_st,theta_st_dot,outcome,steps,distance)");
      // The coordinates' names go into every later message: checked before any row.
      for (std::size_t c = 0; c < 2; ++c)
        if (!is_identifier(header[c]))
          throw fail(std::string("header coordinate ") + (c ? "2" : "1") + " = " + echo_text(header[c]) +
                     ": must be a name [A-Za-z_][A-Za-z0-9_]* of at most " + std::to_string(kMaxNameLength) +
                     " characters");
      f.x_name = header[0];
      f.y_name = header[1];
      header_line = {line_no, line};
      continue;
    }
    if (fields.size() != header.size())
      throw fail(std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    cell_line.push_back(line_no);
    cell_x.push_back(schema::flag_number(echo_path(source) + ":" + std::to_string(line_no) + ": " + f.x_name, fields[0], schema::RealRule{}));
    cell_y.push_back(schema::flag_number(echo_path(source) + ":" + std::to_string(line_no) + ": " + f.y_name, fields[1], schema::RealRule{}));
    const auto& names = basin_outcomes();
    const auto it = std::find(names.begin(), names.end(), fields[std::size_t(outcome_col)]);
    if (it == names.end())
      throw fail("outcome = " + echo_text(fields[std::size_t(outcome_col)]) +
                 ": must be one of " + schema::choice_list(names));
    f.outcome.push_back(int(it - names.begin()));
    const auto optional_number = [&](int col) {
      return col < 0 ? NAN : schema::flag_number(echo_path(source) + ":" + std::to_string(line_no) + ": " + header[std::size_t(col)], fields[std::size_t(col)], schema::RealRule{});
    };
    f.steps.push_back(optional_number(steps_col));
    // A start off the section has no distance to the gait (basin writes nan).
    const bool off_section = names[std::size_t(f.outcome.back())] == "off_section";
    f.distance.push_back(off_section && distance_col >= 0 && fields[std::size_t(distance_col)] == "nan"
                             ? NAN
                             : optional_number(distance_col));
  }
  if (header.empty()) throw InvalidInput(echo_path(source) + ": no header line (a basin CSV starts with its column names)");
  check_names(source, model_line, params_line, header_line, f.model, {f.x_name, f.y_name}, f.params);
  if (cell_x.empty()) throw InvalidInput(echo_path(source) + ": no grid cells after the header");
  const long cells = static_cast<long>(cell_x.size());
  if (points > 0 && (cells > points || (cells < points && !f.interrupted)))
    throw InvalidInput(echo_path(source) + ":" + std::to_string(points_line.line) + ": '# points: " +
                       std::to_string(points) + "' but the file has " + std::to_string(cells) +
                       " cells" + (cells > points ? " (rows repeat)" : " and is not marked '# interrupted'"));

  // The grid: the first coordinate varies fastest.
  std::size_t nx = 0;
  while (nx < cell_x.size() && cell_y[nx] == cell_y[0]) f.xs.push_back(cell_x[nx++]);
  const std::size_t rows = (cell_x.size() + nx - 1) / nx;
  for (std::size_t r = 0; r < rows; ++r) {
    f.ys.push_back(cell_y[r * nx]);
    for (std::size_t i = 0; i < nx && r * nx + i < cell_x.size(); ++i) {
      const std::size_t c = r * nx + i;
      if (!same(cell_x[c], f.xs[i]) || !same(cell_y[c], f.ys[r]))
        throw InvalidInput(echo_path(source) + ":" + std::to_string(cell_line[c]) + ": cell " + std::to_string(c + 1) + " (" + f.x_name + " " +
                           format_number(cell_x[c]) + ", " + f.y_name + " " + format_number(cell_y[c]) +
                           ") is not on the grid of the first row (" + std::to_string(nx) +
                           " cells with " + f.x_name + " varying fastest)");
    }
  }
  // A grid's values are distinct and in order: a value met again is a repeated row.
  const auto check_monotonic = [&](const std::vector<double>& v, const std::string& name,
                                   std::size_t stride) {
    for (std::size_t k = 1; k < v.size(); ++k)
      if ((v[k] - v[k - 1]) * (v[1] - v[0]) <= 0)
        throw InvalidInput(echo_path(source) + ":" + std::to_string(cell_line[k * stride]) + ": " +
                           name + " " + format_number(v[k]) + " after " + format_number(v[k - 1]) +
                           ": the grid's values repeat or turn back (rows repeat?); accepted: "
                           "values in order, " + f.x_name + " varying fastest");
  };
  check_monotonic(f.xs, f.x_name, 1);
  check_monotonic(f.ys, f.y_name, nx);
  if (cell_x.size() % nx != 0) {
    if (!f.interrupted)
      throw InvalidInput(echo_path(source) + ": the last grid row has " + std::to_string(cell_x.size() % nx) +
                         " of " + std::to_string(nx) + " cells and the file is not marked '# interrupted'");
    const std::size_t missing = nx - cell_x.size() % nx;
    f.outcome.insert(f.outcome.end(), missing, -1);
    f.steps.insert(f.steps.end(), missing, NAN);
    f.distance.insert(f.distance.end(), missing, NAN);
  }
  if (f.xs.size() < 2 || f.ys.size() < 2)
    throw InvalidInput(echo_path(source) + ": a grid of " + std::to_string(f.xs.size()) + " x " +
                       std::to_string(f.ys.size()) + " cells; a basin picture needs at least 2 x 2");
  return f;
}

BasinFile read_basin_csv(const std::string& path) {
  // A basin CSV is ~60 bytes a point: 4 GiB is a grid of 7e7 points, beyond any picture.
  return parse_basin_csv(read_input_file(path, "basin CSV", std::int64_t{4} << 30), path);
}

}  // namespace gaitcycle::cli
