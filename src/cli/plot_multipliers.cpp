// plot multipliers: Floquet multipliers in the complex plane with the unit circle, of one
// gait or of every point along continued branches (coloured by the parameter).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "plot_kinds.hpp"
#include "plot_table.hpp"
#include "plot_text.hpp"

namespace gaitcycle::cli {
namespace {

// Square axes holding the unit circle and multipliers up to `radius`, with room for labels.
std::string square_axes(double radius) {
  const double r = std::max(1.25, 1.08 * radius);
  char text[160];
  std::snprintf(text, sizeof text, "set size ratio -1\nset xrange [%.6g:%.6g]\nset yrange [%.6g:%.6g]\n",
                -r, r, -r, r);
  return text;
}

std::string complex_axes() {
  return "set xlabel 'Re μ [-]'\nset ylabel 'Im μ [-]'\n"
         "set key outside bottom center horizontal\nset bmargin 8  # the legend below the x label\n"
         "set xzeroaxis lt -1 lw 0.5\nset yzeroaxis lt -1 lw 0.5\n";
}

const char* kUnitCircle =
    "sample [t=0:2*pi] '+' using (cos(t)):(sin(t)) with lines lw 1.5 lc rgb '#000000' "
    "title 'unit circle |μ| = 1'";

}  // namespace

Picture gait_multipliers_picture(const DrawnGait& gait, const PictureFiles& files) {
  PlotTable table;
  table.comment("gaitcycle plot multipliers: the gait's multipliers of the " +
                std::string(gait.cycle_steps > 1 ? std::to_string(gait.cycle_steps) + "-step" : "step") +
                " map on the section (the structural zero along the flow removed)");
  table.begin_set("multipliers", {"re", "im", "abs"});
  double max_abs = 0.0;
  for (const std::complex<double>& mu : gait.multipliers) {
    table.row({mu.real(), mu.imag(), std::abs(mu)});
    max_abs = std::max(max_abs, std::abs(mu));
  }
  char summary[96];
  std::snprintf(summary, sizeof summary, "%s, max |μ| = %.4g", gait.stable ? "stable" : "unstable", max_abs);
  std::ostringstream s;
  s << script_head(files, "multipliers in the complex plane", 900, 920)
    << "set title " << gp_title("multipliers on the section: " + gait.title + " (" + summary + ")")
    << "\n"
    << complex_axes() << square_axes(max_abs)
    << plot_command({kUnitCircle,
                     "datafile index 0 using 1:2 with points pt 7 ps 2.2 lc rgb '" + colour(0) +
                         "' title 'multipliers μ'",
                     "datafile index 0 using 1:2:(sprintf('%.4f %+.4fi', $1, $2)) with labels left "
                     "offset char 1.2,char 0.8 font ',11' notitle"});
  return {table.str(), s.str()};
}

Picture branch_multipliers_picture(const BranchFile& f, const PictureFiles& files) {
  PlotTable table;
  table.comment("gaitcycle plot multipliers: every branch point's multipliers on the section, from " +
                f.source);
  table.begin_set("multipliers", {"branch", "cycle_steps", f.parameter, "re", "im"});
  double max_abs = 0.0, lo = INFINITY, hi = -INFINITY;
  for (std::size_t b = 0; b < f.branches.size(); ++b) {
    for (const BranchFilePoint& p : f.branches[b].points)
      for (const std::complex<double>& mu : p.multipliers) {
        lo = std::min(lo, p.parameter), hi = std::max(hi, p.parameter);
        table.row({double(b), double(f.branches[b].cycle_steps), p.parameter, mu.real(), mu.imag()});
        max_abs = std::max(max_abs, std::abs(mu));
      }
  }
  // At a bifurcation, the multiplier on the unit circle.
  table.begin_set("bifurcations (the multiplier nearest the unit circle)",
                  {"branch", "cycle_steps", f.parameter, "re", "im", "type", "label"});
  bool any_bifurcation = false;
  for (std::size_t b = 0; b < f.branches.size(); ++b)
    for (const BranchFileBifurcation& bif : f.branches[b].bifurcations) {
      const Eigen::VectorXcd& mus = bif.point.multipliers;
      if (mus.size() == 0) continue;
      Eigen::Index nearest = 0;
      for (Eigen::Index i = 1; i < mus.size(); ++i)
        if (std::abs(std::abs(mus[i]) - 1.0) < std::abs(std::abs(mus[nearest]) - 1.0)) nearest = i;
      table.row({double(b), double(f.branches[b].cycle_steps), bif.point.parameter, mus[nearest].real(),
                 mus[nearest].imag()},
                {bif.type, bifurcation_label(bif.type)});
      any_bifurcation = true;
    }
  if (!any_bifurcation) table.row({NAN, NAN, NAN, NAN, NAN}, {"none", "none"});

  // Far from the circle a branch's multipliers tell nothing more: the frame stops at 2.5
  // (a period-16 branch past its doubling reaches |μ| = 93) and the title says so.
  constexpr double kFrame = 2.5;
  std::string beyond;
  if (max_abs > kFrame) {
    char text[96];
    std::snprintf(text, sizeof text, " (|μ| up to %.3g, beyond the frame)", max_abs);
    beyond = text;
  }
  std::ostringstream s;
  s << script_head(files, "multipliers along the branches", 1000, 920)
    << "set title " << gp_title("multipliers along the branches: " + branch_title(f) + beyond) << "\n"
    << complex_axes() << square_axes(std::min(max_abs, kFrame))
    << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
    << "set autoscale cbfix\n" << range_command("cb", lo, hi)
    << "set cblabel " << gp_quote(branch_parameter_label(f)) << "\n";
  std::vector<std::string> clauses = {kUnitCircle};
  static const int kPointTypes[] = {7, 5, 9, 11, 13, 15};
  for (std::size_t b = 0; b < f.branches.size(); ++b) {
    const std::string pt = " pt " + std::to_string(kPointTypes[b % 6]);
    clauses.push_back("datafile index 0 using ($1 == " + std::to_string(b) + " ? $4 : NaN):5:3 with points" + pt +
                      " ps 0.8 lc palette notitle");
    clauses.push_back("keyentry with points" + pt + " ps 1.2 lc rgb '#404040' title " +
                      gp_quote("period-" + std::to_string(f.branches[b].cycle_steps) + " branch"));
  }
  if (any_bifurcation)
    clauses.push_back("datafile index 1 using 4:5 with points pt 6 ps 2.5 lw 2 lc rgb '#000000' title 'bifurcations'");
  s << plot_command(clauses);
  return {table.str(), s.str()};
}

}  // namespace gaitcycle::cli
