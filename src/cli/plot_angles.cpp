// plot angles: the gait's angles and rates against time, impacts as dashed jumps.

#include <sstream>

#include "plot_kinds.hpp"
#include "plot_text.hpp"
#include "walk_table.hpp"

namespace gaitcycle::cli {
namespace {

// One panel: the chosen state components against time, and their jumps at the events.
std::string panel(const std::vector<int>& components, const ModelInfo& info, const std::string& ylabel) {
  const int n = info.state_dim();
  std::vector<std::string> clauses;
  for (std::size_t k = 0; k < components.size(); ++k) {
    const int i = components[k];
    const std::string lc = " lc rgb '" + colour(int(k)) + "'";
    clauses.push_back("datafile index 0 using 1:" + std::to_string(sample_column(i)) + " with lines lw 2" + lc +
                      " title " + gp_quote(symbol(info.state_names[std::size_t(i)])));
    clauses.push_back("datafile index 1 using 1:" + std::to_string(minus_column(i)) + ":(0):($" +
                      std::to_string(plus_column(i, n)) + "-$" + std::to_string(minus_column(i)) +
                      ") with vectors nohead dt 2 lw 1.5" + lc + " notitle");
  }
  clauses.push_back("keyentry with lines dt 2 lw 1.5 lc rgb '#000000' title 'impact (jump)'");
  return "set ylabel " + gp_quote(ylabel) + "\n" + plot_command(clauses);
}

}  // namespace

Picture angles_picture(const DrawnGait& gait, int steps, const PictureFiles& files) {
  const ModelInfo& info = gait.model->info();
  const auto pairs = angle_rate_pairs(info, "angles");
  const double step_period = gait.period / gait.cycle_steps;
  const WalkTrace trace = trace_walk(gait, steps, step_period / 200);

  PlotTable table;
  table.comment("gaitcycle plot angles: " + info.name + ", " + std::to_string(steps) +
                " steps from the fixed point; time in sqrt(l/g), angles in rad, rates in rad/sqrt(l/g)");
  write_walk_sets(table, info, trace);

  std::vector<int> angles, rates;
  for (const auto& [q, q_dot] : pairs) {
    angles.push_back(q);
    rates.push_back(q_dot);
  }
  std::ostringstream s;
  s << script_head(files, "gait angles and rates against time", 1000, 850)
    << "set key outside right top\n"
    << "set lmargin at screen 0.1\nset rmargin at screen 0.78  # the panels' axes line up\n"
    << "set autoscale xfix\n"
    << "set multiplot layout 2,1 title "
    << gp_title("gait over " + std::to_string(steps) + (steps == 1 ? " step: " : " steps: ") +
                gait.title + " (" + gait_summary(gait) + ")" + fall_note(trace, steps))
    << " font ',14'\n"
    << "set xlabel " << gp_quote(std::string("time t ") + kTimeUnit) << "\n"
    << panel(angles, info, std::string("angle ") + kAngleUnit)
    << panel(rates, info, std::string("angular velocity ") + kRateUnit) << "unset multiplot\n";
  return {table.str(), s.str()};
}

}  // namespace gaitcycle::cli
