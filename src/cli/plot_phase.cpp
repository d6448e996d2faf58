// plot phase: each coordinate's limit cycle in its (angle, rate) plane, impacts as jumps.

#include <sstream>

#include "plot_kinds.hpp"
#include "plot_text.hpp"
#include "walk_table.hpp"

namespace gaitcycle::cli {

Picture phase_picture(const DrawnGait& gait, int steps, const PictureFiles& files) {
  const ModelInfo& info = gait.model->info();
  const int n = info.state_dim();
  const auto pairs = angle_rate_pairs(info, "phase");
  const double step_period = gait.period / gait.cycle_steps;
  const WalkTrace trace = trace_walk(gait, steps, step_period / 400);

  PlotTable table;
  table.comment("gaitcycle plot phase: " + info.name + ", " + std::to_string(steps) +
                " steps from the fixed point; angles in rad, rates in rad/sqrt(l/g)");
  write_walk_sets(table, info, trace);

  std::ostringstream s;
  s << script_head(files, "limit cycles in the phase plane", 1000, 750)
    << "set title "
    << gp_title("limit cycle in the phase plane: " + gait.title + " (" + gait_summary(gait) + ", " +
                std::to_string(steps) + (steps == 1 ? " step)" : " steps)") + fall_note(trace, steps))
    << "\n"
    << "set xlabel " << gp_quote(std::string("angle ") + kAngleUnit) << "\n"
    << "set ylabel " << gp_quote(std::string("angular velocity ") + kRateUnit) << "\n"
    << "set key outside right top\n";
  std::vector<std::string> clauses;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [q, q_dot] = pairs[k];
    const std::string lc = " lc rgb '" + colour(int(k)) + "'";
    const std::string at = std::to_string(sample_column(q)) + ":" + std::to_string(sample_column(q_dot));
    const auto minus = [](int i) { return "$" + std::to_string(minus_column(i)); };
    const auto plus = [n](int i) { return "$" + std::to_string(plus_column(i, n)); };
    clauses.push_back("datafile index 0 using " + at + " with lines lw 2" + lc + " title " +
                      gp_quote(symbol(info.state_names[std::size_t(q)])));
    clauses.push_back("datafile index 1 using " + std::to_string(minus_column(q)) + ":" +
                      std::to_string(minus_column(q_dot)) + ":(" + plus(q) + "-" + minus(q) + "):(" + plus(q_dot) +
                      "-" + minus(q_dot) + ") with vectors nohead dt 2 lw 1.5" + lc + " notitle");
    // The first sample is the fixed point.
    clauses.push_back("datafile index 0 every ::0:0:0:0 using " + at + " with points pt 5 ps 1.6" + lc + " notitle");
  }
  clauses.push_back("keyentry with lines dt 2 lw 1.5 lc rgb '#000000' title 'impact (jump)'");
  clauses.push_back("keyentry with points pt 5 ps 1.6 lc rgb '#000000' title 'fixed point'");
  s << plot_command(clauses);
  return {table.str(), s.str()};
}

}  // namespace gaitcycle::cli
