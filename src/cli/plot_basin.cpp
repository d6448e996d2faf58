// plot basin: the basin map, a colour per outcome over the grid, the fixed point marked.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "format.hpp"
#include "plot_kinds.hpp"
#include "plot_table.hpp"
#include "plot_text.hpp"

namespace gaitcycle::cli {
namespace {

// Outcome colours, in basin_outcomes() order: converged green, still walking sky blue,
// falls forward vermillion and backward orange, no heel strike purple, integration failed
// blue (Okabe-Ito), and off the section grey.
const char* const kOutcomeColours[] = {"#009E73", "#56B4E9", "#D55E00", "#E69F00",
                                       "#CC79A7", "#BBBBBB", "#0072B2"};

// The unit of a grid coordinate, guessed from its name: a rate, an angle, or none.
std::string axis_label(const std::string& name) {
  if (is_rate(name)) return symbol(name) + " " + kRateUnit;
  for (const char* angle : {"theta", "phi", "psi"})
    if (name.rfind(angle, 0) == 0) return symbol(name) + " " + kAngleUnit;
  return symbol(name);
}

// "fell_forward" -> "fell forward".
std::string outcome_words(std::string outcome) {
  for (char& c : outcome)
    if (c == '_') c = ' ';
  return outcome;
}

// "γ = 0.009, β = 0.5" of a checked `# params:` value "gamma = 0.0089999999999999993, ...":
// the numbers in the shortest form that reads back the same, as every other title has them.
std::string params_title(const std::string& params) {
  std::string title;
  std::stringstream in(params);
  for (std::string entry; std::getline(in, entry, ',');) {
    const std::size_t equals = entry.find('=');
    std::stringstream name(entry.substr(0, equals));
    std::string word;
    name >> word;
    title += (title.empty() ? "" : ", ") + symbol(word) + " = " +
             format_number(std::strtod(entry.c_str() + equals + 1, nullptr));
  }
  return title;
}

std::string range(const char* axis, const std::vector<double>& v) {
  const double half = 0.5 * std::abs(v[1] - v[0]);
  char text[96];
  std::snprintf(text, sizeof text, "set %srange [%.10g:%.10g]\n", axis,
                std::min(v.front(), v.back()) - half, std::max(v.front(), v.back()) + half);
  return text;
}

}  // namespace

Picture basin_picture(const BasinFile& basin, const PictureFiles& files) {
  const auto& outcomes = basin_outcomes();
  PlotTable table;
  table.comment("gaitcycle plot basin: from " + basin.source + (basin.interrupted ? " (interrupted)" : ""));
  std::string codes;
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    codes += (i ? ", " : "") + std::to_string(i) + " " + outcomes[i];
  table.comment("outcome codes: " + codes + ", NaN no cell");
  table.begin_set("cells (a curve per grid row)", {basin.x_name, basin.y_name, "outcome", "steps", "distance"});
  std::vector<bool> present(outcomes.size(), false);
  for (std::size_t r = 0; r < basin.ys.size(); ++r) {
    table.break_curve();
    for (std::size_t i = 0; i < basin.xs.size(); ++i) {
      const std::size_t c = r * basin.xs.size() + i;
      const int code = basin.outcome[c];
      if (code >= 0) present[std::size_t(code)] = true;
      table.row({basin.xs[i], basin.ys[r], code < 0 ? NAN : double(code), basin.steps[c], basin.distance[c]});
    }
  }
  table.begin_set("fixed point", {basin.x_name, basin.y_name});
  if (basin.fixed_point)
    table.row({basin.fixed_point->x(), basin.fixed_point->y()});
  else
    table.row({NAN, NAN});

  std::string about = basin.model.empty() ? enhanced_literal(basin.source) : enhanced_literal(basin.model);
  if (!basin.params.empty()) about += ", " + params_title(basin.params);
  if (basin.interrupted) about += " (interrupted)";
  std::ostringstream s;
  s << script_head(files, "basin map", 1000, 820) << "set title " << gp_title("basin of attraction: " + about)
    << "\n"
    << "set xlabel " << gp_quote(axis_label(basin.x_name)) << "\n"
    << "set ylabel " << gp_quote(axis_label(basin.y_name)) << "\n"
    << range("x", basin.xs) << range("y", basin.ys)
    << "set key outside right top\nunset grid\nunset colorbox\n"
    << "set palette maxcolors " << outcomes.size() << "\nset palette defined (";
  for (std::size_t i = 0; i < outcomes.size(); ++i) s << (i ? ", " : "") << i << " '" << kOutcomeColours[i] << "'";
  s << ")\nset cbrange [-0.5:" << outcomes.size() - 0.5 << "]\n";
  std::vector<std::string> clauses = {"datafile index 0 using 1:2:3 with image notitle"};
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    if (present[i])
      clauses.push_back(std::string("keyentry with boxes fs solid 1.0 fc rgb '") + kOutcomeColours[i] + "' title " +
                        gp_quote(outcome_words(outcomes[i])));
  clauses.push_back(std::string("datafile index 1 using 1:2 with points pt 3 ps 3.5 lw 3 lc rgb '#000000' ") +
                    (basin.fixed_point ? "title 'fixed point'" : "notitle"));
  s << plot_command(clauses);
  return {table.str(), s.str()};
}

}  // namespace gaitcycle::cli
