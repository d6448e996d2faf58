#include "basin_rows.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "basin_csv.hpp"
#include "echo.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle::cli {
namespace {

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

// The whole of `text` as a double (strtod's forms), or false.
bool whole_number(const std::string& text, double& value) {
  if (text.empty() || text.front() == ' ') return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

// "NAME LO:HI:N" as axis_text writes it (shortest round-trip numbers, so exact).
bool read_axis(const std::string& text, std::string& name, BasinAxis& axis) {
  const std::size_t space = text.find(' ');
  if (space == std::string::npos) return false;
  name = text.substr(0, space);
  std::vector<std::string> parts;
  std::stringstream in(text.substr(space + 1));
  for (std::string part; std::getline(in, part, ':');) parts.push_back(part);
  double count = 0;
  if (parts.size() != 3 || !whole_number(parts[0], axis.lo) || !whole_number(parts[1], axis.hi) ||
      !whole_number(parts[2], count) || count < 1 || count > BasinAxis::kMaxCount ||
      count != std::floor(count) || !(axis.lo < axis.hi))
    return false;
  axis.count = static_cast<int>(count);
  return !name.empty();
}

bool is_outcome(const std::string& name, BasinOutcome& outcome) {
  for (int o = 0; o < kBasinOutcomeCount; ++o)
    if (name == to_string(static_cast<BasinOutcome>(o))) {
      outcome = static_cast<BasinOutcome>(o);
      return true;
    }
  return false;
}

std::string outcome_names() {
  std::string names;
  for (int o = 0; o < kBasinOutcomeCount; ++o)
    names += (o ? ", " : "") + std::string(to_string(static_cast<BasinOutcome>(o)));
  return names;
}

// The steps a row of this outcome can hold (basin.hpp, BasinPoint::steps), as text.
std::string steps_allowed(BasinOutcome outcome, int k, int& lo, int& hi) {
  switch (outcome) {
    case BasinOutcome::kConverged: lo = 1, hi = k; break;
    case BasinOutcome::kWalking: lo = hi = k; break;
    case BasinOutcome::kOffSection: lo = hi = 0; break;
    default: lo = 0, hi = k - 1; break;  // steps completed before the failing one
  }
  return lo == hi ? std::to_string(lo)
                  : "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

}  // namespace

BasinLayout read_basin_layout(const std::string& description) {
  BasinLayout layout;
  bool grid = false, walks = false, points = false;
  std::stringstream in(description);
  for (std::string line; std::getline(in, line);) {
    if (starts_with(line, "# grid: ")) {
      // "# grid: NAME LO:HI:N (varies fastest), NAME LO:HI:N; ..."
      const std::string text = line.substr(8, line.find(';') - 8);
      const std::string fastest = " (varies fastest), ";
      const std::size_t split = text.find(fastest);
      if (split == std::string::npos ||
          !read_axis(text.substr(0, split), layout.first_name, layout.first) ||
          !read_axis(text.substr(split + fastest.size()), layout.second_name, layout.second))
        throw InvalidInput("unreadable line " + echo_text(line) +
                           "; accepted: '# grid: NAME LO:HI:N (varies fastest), NAME LO:HI:N; ...'");
      grid = true;
    } else if (starts_with(line, "# walks: at most ")) {
      double steps = 0;
      const std::string text = line.substr(17, line.find(" steps") - 17);
      if (!whole_number(text, steps) || steps < 1 || steps > BasinSpec::kMaxSteps ||
          steps != std::floor(steps))
        throw InvalidInput("unreadable line " + echo_text(line) +
                           "; accepted: '# walks: at most K steps; ...'");
      layout.steps = static_cast<int>(steps);
      walks = true;
    } else if (starts_with(line, kPointsPrefix)) {
      double m = 0;
      if (!whole_number(line.substr(std::string(kPointsPrefix).size()), m) || m < 0 ||
          m != std::floor(m))
        throw InvalidInput("unreadable line " + echo_text(line) + "; accepted: '# points: M'");
      layout.points = static_cast<long>(m);
      points = true;
    }
  }
  if (!grid || !walks || !points)
    throw InvalidInput(std::string("no '") + (!grid ? "# grid:" : !walks ? "# walks:" : "# points:") +
                       "' line: not a gaitcycle basin file");
  const long product = static_cast<long>(layout.first.count) * layout.second.count;
  if (layout.points != product)
    throw InvalidInput("'# points: " + std::to_string(layout.points) + "' but the grid has " +
                       std::to_string(layout.first.count) + " x " +
                       std::to_string(layout.second.count) + " = " + std::to_string(product));
  return layout;
}

std::string layout_columns(const BasinLayout& layout) {
  return layout.first_name + "," + layout.second_name + ",outcome,steps,distance";
}

std::string basin_row_problem(const BasinLayout& layout, long index, const std::string& row) {
  const std::string what = "row " + echo_text(row) + ": ";
  std::vector<std::string> fields;
  std::size_t begin = 0;
  for (std::size_t comma; (comma = row.find(',', begin)) != std::string::npos; begin = comma + 1)
    fields.push_back(row.substr(begin, comma - begin));
  fields.push_back(row.substr(begin));
  if (fields.size() != 5)
    return what + std::to_string(fields.size()) + " field(s); accepted: 5 (" +
           layout_columns(layout) + ")";

  const double x = layout.first.value(static_cast<int>(index % layout.first.count));
  const double y = layout.second.value(static_cast<int>(index / layout.first.count));
  if (fields[0] != exact_number(x) || fields[1] != exact_number(y))
    return what + "not grid point " + std::to_string(index) + ": accepted: " + layout.first_name +
           " " + exact_number(x) + ", " + layout.second_name + " " + exact_number(y);

  BasinOutcome outcome{};
  if (!is_outcome(fields[2], outcome))
    return what + "outcome " + echo_text(fields[2]) + "; accepted: " + outcome_names();

  int lo = 0, hi = 0;
  const std::string allowed = steps_allowed(outcome, layout.steps, lo, hi);
  const std::string& steps = fields[3];
  const bool digits = !steps.empty() && steps.size() <= 6 &&
                      steps.find_first_not_of("0123456789") == std::string::npos &&
                      (steps == "0" || steps[0] != '0');
  const long n = digits ? std::stol(steps) : -1;
  if (n < lo || n > hi)
    return what + "steps " + echo_text(steps) + " for " + fields[2] + "; accepted: " + allowed;

  const std::string& distance = fields[4];
  double d = 0;
  if (outcome == BasinOutcome::kOffSection) {
    if (distance != "nan")
      return what + "distance " + echo_text(distance) + " off the section; accepted: nan";
  } else if (!whole_number(distance, d) || !std::isfinite(d) || d < 0 ||
             exact_number(d) != distance) {
    return what + "distance " + echo_text(distance) + " for " + fields[2] +
           "; accepted: a finite number >= 0 in %.17g form";
  }
  return "";
}

}  // namespace gaitcycle::cli
