// plot branch: what `continue` computed against the continued parameter, one panel per
// fixed-point component, the step periods and the largest |multiplier|; stable parts solid,
// unstable dashed (COCO's and BifurcationKit's convention), bifurcations marked and labelled.

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "plot_kinds.hpp"
#include "plot_table.hpp"
#include "plot_text.hpp"

namespace gaitcycle::cli {
namespace {

std::vector<std::string> bifurcation_types(const BranchFile& f) {
  std::set<std::string> seen;
  std::vector<std::string> types;
  for (const BranchFileBranch& b : f.branches)
    for (const BranchFileBifurcation& bif : b.bifurcations)
      if (seen.insert(bif.type).second) types.push_back(bif.type);
  return types;
}

std::string type_words(const std::string& type) {
  if (type == "period_doubling") return "period doubling";
  if (type == "neimark_sacker") return "Neimark-Sacker";
  return type;
}

// One panel: a column of data set `set` (its branch in column 1, stability in column
// `stable`) against the parameter (column 3), dashed everywhere and solid where stable.
struct Panel {
  int set;
  int column;
  int stable;
  int bifurcation_column;  ///< the same quantity in data set 2
  int label_column;        ///< the bifurcation's label in data set 2
  std::string ylabel;
  double lo = INFINITY, hi = -INFINITY;  ///< of the values drawn
  void include(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
};

// The panel's curves, as plot clauses. Without bifurcations their data set holds one row
// of NaN, which is not drawn (gnuplot 5.4 crashes drawing labels of it).
std::vector<std::string> panel_curves(const Panel& p, const BranchFile& f, bool bifurcations) {
  std::vector<std::string> clauses;
  const std::string set = "datafile index " + std::to_string(p.set);
  const std::string y = "$" + std::to_string(p.column);
  for (std::size_t b = 0; b < f.branches.size(); ++b) {
    const std::string lc = " lc rgb '" + colour(int(b)) + "' notitle";
    const std::string branch = "$1 == " + std::to_string(b);
    clauses.push_back(set + " using 3:(" + branch + " ? " + y + " : NaN) with lines lw 1.5 dt 2" + lc);
    clauses.push_back(set + " using 3:(" + branch + " && $" + std::to_string(p.stable) + " == 1 ? " + y +
                      " : NaN) with lines lw 2.5" + lc);
  }
  if (bifurcations) {
    const std::string at = "datafile index 2 using 3:" + std::to_string(p.bifurcation_column);
    clauses.push_back(at + " with points pt 6 ps 1.8 lw 2 lc rgb '#000000' notitle");
    clauses.push_back(at + ":(stringcolumn(" + std::to_string(p.label_column) +
                      ")) with labels offset char 0,char 1.1 font ',11' notitle");
  }
  return clauses;
}

// The legend's entries (drawn once, beside the panels), as plot clauses.
std::vector<std::string> legend_entries(const BranchFile& f) {
  std::vector<std::string> clauses;
  for (std::size_t b = 0; b < f.branches.size(); ++b)
    clauses.push_back("keyentry with lines lw 2.5 lc rgb '" + colour(int(b)) + "' title " +
                      gp_quote("period-" + std::to_string(f.branches[b].cycle_steps)));
  clauses.push_back("keyentry with lines lw 2.5 lc rgb '#000000' title 'stable'");
  clauses.push_back("keyentry with lines lw 1.5 dt 2 lc rgb '#000000' title 'unstable'");
  for (const std::string& type : bifurcation_types(f))
    clauses.push_back("keyentry with points pt 6 ps 1.8 lw 2 lc rgb '#000000' title " +
                      gp_quote(bifurcation_label(type) + ": " + type_words(type)));
  return clauses;
}

// A branch's points as drawn: its own, with each located bifurcation put between the two
// points it lies between, stable where either neighbour is, so that the solid curve of a
// stable part reaches the bifurcation instead of ending at the last stable point.
struct DrawnPoint {
  const BranchFilePoint* point;
  bool stable;
};

std::vector<DrawnPoint> drawn_points(const BranchFileBranch& branch) {
  std::vector<DrawnPoint> drawn;
  for (const BranchFilePoint& p : branch.points) drawn.push_back({&p, p.stable});
  for (const BranchFileBifurcation& bif : branch.bifurcations) {
    const BranchFilePoint& b = bif.point;
    // Between the pair whose parameters bracket it, preferring one whose stability
    // changes, then the one nearest in state.
    std::size_t best = drawn.size();
    double best_score = INFINITY;
    for (std::size_t i = 0; i + 1 < drawn.size(); ++i) {
      const BranchFilePoint &p = *drawn[i].point, &q = *drawn[i + 1].point;
      if (b.parameter < std::min(p.parameter, q.parameter) || b.parameter > std::max(p.parameter, q.parameter))
        continue;
      const double score = (p.x - b.x).norm() + (q.x - b.x).norm() + (drawn[i].stable != drawn[i + 1].stable ? 0 : 1e6);
      if (score < best_score) best_score = score, best = i;
    }
    if (best == drawn.size()) continue;
    drawn.insert(drawn.begin() + std::ptrdiff_t(best) + 1, {&b, drawn[best].stable || drawn[best + 1].stable});
  }
  return drawn;
}

}  // namespace

Picture branch_picture(const BranchFile& f, const PictureFiles& files) {
  const int n = int(f.state_names.size());
  PlotTable table;
  table.comment("gaitcycle plot branch: from " + f.source + " (" + f.model + ", continued in " +
                f.parameter + "); stable = 1 where every multiplier is inside the unit circle");
  std::vector<std::string> columns = {"branch", "cycle_steps", f.parameter};
  columns.insert(columns.end(), f.state_names.begin(), f.state_names.end());
  for (const char* c : {"period", "max_abs_multiplier", "stable"}) columns.push_back(c);
  table.begin_set("points (a curve per branch; the continue JSON's points in order, each "
                  "bifurcation between the two it lies between)", columns);
  std::vector<std::vector<DrawnPoint>> drawn;
  for (const BranchFileBranch& branch : f.branches) drawn.push_back(drawn_points(branch));
  for (std::size_t b = 0; b < f.branches.size(); ++b) {
    table.break_curve();
    for (const DrawnPoint& d : drawn[b]) {
      const BranchFilePoint& p = *d.point;
      std::vector<double> row = {double(b), double(f.branches[b].cycle_steps), p.parameter};
      row.insert(row.end(), p.x.data(), p.x.data() + n);
      row.insert(row.end(), {p.period, p.max_abs_multiplier, d.stable ? 1.0 : 0.0});
      table.row(row);
    }
  }
  table.begin_set("step periods (a curve per branch and step of its cycle)",
                  {"branch", "cycle_steps", f.parameter, "step", "step_period", "stable"});
  for (std::size_t b = 0; b < f.branches.size(); ++b)
    for (int k = 0; k < f.branches[b].cycle_steps; ++k) {
      table.break_curve();
      for (const DrawnPoint& d : drawn[b])
        if (k < int(d.point->step_periods.size()))
          table.row({double(b), double(f.branches[b].cycle_steps), d.point->parameter, double(k),
                     d.point->step_periods[std::size_t(k)], d.stable ? 1.0 : 0.0});
    }
  columns = {"branch", "cycle_steps", f.parameter};
  columns.insert(columns.end(), f.state_names.begin(), f.state_names.end());
  for (const char* c : {"period", "max_abs_multiplier", "step_period", "type", "label"}) columns.push_back(c);
  table.begin_set("bifurcations (step_period: the first step's; label left empty where it "
                  "would overlap the previous one)",
                  columns);
  double lo = INFINITY, hi = -INFINITY;
  for (const BranchFileBranch& b : f.branches)
    for (const BranchFilePoint& p : b.points) lo = std::min(lo, p.parameter), hi = std::max(hi, p.parameter);
  bool any_bifurcation = false;
  double last_labelled = -INFINITY;
  for (std::size_t b = 0; b < f.branches.size(); ++b)
    for (const BranchFileBifurcation& bif : f.branches[b].bifurcations) {
      const BranchFilePoint& p = bif.point;
      std::vector<double> row = {double(b), double(f.branches[b].cycle_steps), p.parameter};
      row.insert(row.end(), p.x.data(), p.x.data() + n);
      row.insert(row.end(), {p.period, p.max_abs_multiplier,
                             p.step_periods.empty() ? NAN : p.step_periods.front()});
      // In a cascade the doublings crowd together: label those 6% of the axis apart.
      const bool labelled = std::abs(p.parameter - last_labelled) > 0.06 * (hi - lo);
      if (labelled) last_labelled = p.parameter;
      table.row(row, {bif.type, labelled ? bifurcation_label(bif.type) : ""});
      any_bifurcation = true;
    }
  if (!any_bifurcation) {
    std::vector<double> none(std::size_t(3 + n + 3), NAN);
    table.row(none, {"none", "-"});
  }

  // Column numbers (gnuplot counts from 1) of the data sets above.
  std::vector<Panel> panels;
  for (int i = 0; i < n; ++i)
    panels.push_back({0, 4 + i, 6 + n, 4 + i, 8 + n,
                      symbol(f.state_names[std::size_t(i)]) + " " +
                          (is_rate(f.state_names[std::size_t(i)]) ? kRateUnit : kAngleUnit)});
  panels.push_back({1, 5, 6, 6 + n, 8 + n, std::string("step period ") + kTimeUnit});
  panels.push_back({0, 5 + n, 6 + n, 5 + n, 8 + n, "max |μ| [-]"});
  const auto values_of = [&](const BranchFilePoint& p) {
    for (int i = 0; i < n; ++i) panels[std::size_t(i)].include(p.x[i]);
    for (double t : p.step_periods) panels[std::size_t(n)].include(t);
    panels[std::size_t(n) + 1].include(p.max_abs_multiplier);
  };
  for (const BranchFileBranch& b : f.branches) {
    for (const BranchFilePoint& p : b.points) values_of(p);
    for (const BranchFileBifurcation& bif : b.bifurcations) values_of(bif.point);
  }
  const int rows = (int(panels.size()) + 1) / 2;

  std::ostringstream s;
  s << script_head(files, "branch diagram", 1300, 150 + 300 * rows)
    << "set xlabel " << gp_quote(branch_parameter_label(f)) << "\n"
    << tics_command("x", lo, hi, 5) << "set mxtics 2\nset autoscale xfix\n" << range_command("x", lo, hi)
    << "set key at screen 0.805,0.9 left top vertical Left reverse nobox\n"
    << "set multiplot layout " << rows << ",2 margins 0.08,0.79," << 0.25 / rows
    << "," << 1 - 0.25 / rows << " spacing 0.09,0.08 title "
    << gp_title("branches: " + branch_title(f) + " (stable solid, unstable dashed)", 140) << " font ',14'\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const bool multipliers = i + 1 == panels.size();
    if (multipliers)  // on a log scale, with the stability boundary |mu| = 1
      s << "set logscale y\nset arrow 1 from graph 0, first 1 to graph 1, first 1 nohead dt 3 lw 1.5 "
           "lc rgb '#000000'\nset label 1 '|μ| = 1' at graph 0.02, first 1 offset 0,char 0.7 font ',11'\n";
    std::vector<std::string> clauses = i == 0 ? legend_entries(f) : std::vector<std::string>{};
    for (const std::string& c : panel_curves(panels[i], f, any_bifurcation)) clauses.push_back(c);
    s << "set ylabel " << gp_quote(panels[i].ylabel) << "\n"
      << "set yrange [*:*]\n" << range_command("y", panels[i].lo, panels[i].hi, multipliers)
      << plot_command(clauses);
    if (i == 0) s << "set key off\n";
  }
  s << "unset multiplot\n";
  return {table.str(), s.str()};
}

}  // namespace gaitcycle::cli
