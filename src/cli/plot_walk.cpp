// plot walk: the walker going down the slope, as an animated GIF or as one picture of
// poses coloured by time (a chronophotograph, as Marey's).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "format.hpp"
#include "plot_kinds.hpp"
#include "plot_table.hpp"
#include "plot_text.hpp"
#include "walker_poses.hpp"

namespace gaitcycle::cli {
namespace {

// The animation plays in real time for a walker with 1 m legs (the time unit sqrt(l/g) is
// then 0.319 s), at the gif terminal's 4/100 s a frame.
constexpr double kSecondsPerTimeUnit = 0.31928;  // sqrt(1 m / 9.81 m/s^2)
constexpr double kSecondsPerFrame = 0.04;
constexpr int kPosesPerStep = 3;  // in the strip: start, a third and two thirds of each step
// gnuplot draws a GIF frame in 20-35 ms: longer walks are played faster than real time, so
// that any --steps makes about this many frames (16 s of animation).
constexpr int kMaxGifFrames = 400;

struct Bounds {
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  void add(const Eigen::Vector2d& p) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
};

std::string range(const char* axis, double a, double b) {
  char text[96];
  std::snprintf(text, sizeof text, "set %srange [%.6g:%.6g]\n", axis, a, b);
  return text;
}

// gnuplot's sprintf reads % as a format.
std::string percent_escaped(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '%' ? std::string("%%") : std::string(1, c);
  return out;
}

}  // namespace

Picture walk_picture(const DrawnGait& gait, int steps, const PictureFiles& files) {
  const bool animation = files.format == ImageFormat::kGif;
  const double step_period = gait.period / gait.cycle_steps;
  const double real_time = kSecondsPerFrame / kSecondsPerTimeUnit;  // time units a frame
  const double spacing = animation ? std::max(real_time, steps * step_period / kMaxGifFrames)
                                   : step_period / kPosesPerStep;
  const double speed = spacing / real_time;
  const WalkTrace trace = trace_walk(gait, steps, spacing);
  const WalkerPoses walker = walker_poses(gait, trace, 0.5 * spacing);

  Bounds box;
  for (const Pose& pose : walker.poses)
    for (const auto& line : pose.lines)
      for (const Eigen::Vector2d& p : line) box.add(p);
  // The slope through the first stance contact (the origin), a little past the walker.
  const Eigen::Vector2d down(std::cos(walker.slope_angle), -std::sin(walker.slope_angle));
  const double margin = 0.25;
  const double s0 = (box.x0 - margin) / down.x(), s1 = (box.x1 + margin) / down.x();
  box.add(s0 * down);
  box.add(s1 * down);
  const double ground = box.y0 - 0.15;  // the bottom of the drawing: the ground below the slope

  PlotTable table;
  table.comment("gaitcycle plot walk: " + gait.model->info().name + ", " + std::to_string(steps) +
                " steps from the fixed point; world frame (gravity down), lengths in leg lengths");
  table.begin_set("slope", {"x", "y"});
  table.row({s0 * down.x(), s0 * down.y()});
  table.row({s1 * down.x(), s1 * down.y()});
  for (std::size_t f = 0; f < walker.poses.size(); ++f) {
    const Pose& pose = walker.poses[f];
    table.begin_set("pose " + std::to_string(f) + " at time " + format_number(pose.time) +
                        " (a curve per outline; leg 0 and 1 are the two legs)",
                    {"x", "y", "leg", "time"});
    for (std::size_t i = 0; i < pose.lines.size(); ++i) {
      table.break_curve();
      for (const Eigen::Vector2d& p : pose.lines[i]) table.row({p.x(), p.y(), double(pose.leg[i]), pose.time});
    }
  }

  const double x_span = box.x1 - box.x0 + 2 * 0.1, y_span = box.y1 - ground + 0.1;
  const int width = animation ? 1000 : 1200;
  // The drawing keeps its proportions: the canvas is the plot's width (less the margins and
  // the strip's colour box) scaled by the aspect ratio, plus title, axis label and legend.
  const int plot_width = width - (animation ? 130 : 250);
  const int height = std::clamp(int(plot_width * y_span / x_span) + 220, 320, 900);
  const int poses = int(walker.poses.size());
  bool extra_outlines = false;  // beyond the two legs'
  for (const Pose& pose : walker.poses)
    for (int leg : pose.leg) extra_outlines = extra_outlines || leg == 2;
  char speed_text[48] = "";
  if (animation && speed > 1.005) std::snprintf(speed_text, sizeof speed_text, ", played %.3gx real time", speed);
  const std::string title = "walking down the slope: " + gait.title + " (" + gait_summary(gait) + ")" +
                            fall_note(trace, steps) + speed_text;
  std::ostringstream s;
  s << script_head(files, animation ? "the walker, animated" : "poses of the walker", width, height)
    << "set size ratio -1\n"
    << range("x", box.x0 - 0.1, box.x1 + 0.1) << range("y", ground, box.y1 + 0.1)
    << "set xlabel 'x, horizontal [l]'\nset ylabel 'y, vertical [l]'\n"
    << "set key outside bottom center horizontal\n"
    << "ground = " << ground << "\n"
    << "poses = " << poses << "  # data sets 1..poses\n";
  char slope_text[32];
  std::snprintf(slope_text, sizeof slope_text, "%.4g", walker.slope_angle);
  std::vector<std::string> clauses = {
      "datafile index 0 using 1:2 with filledcurves y=ground fc rgb '#e6e6e6' notitle",
      "datafile index 0 using 1:2 with lines lw 2 lc rgb '#606060' title " +
          gp_quote("slope " + symbol("gamma") + " = " + slope_text + " rad")};
  if (animation) {
    // Each leg in its colour (leg 0 and 1 swap outlines at every heel strike).
    for (int leg = 0; leg < (extra_outlines ? 3 : 2); ++leg)
      clauses.push_back("datafile index i using 1:($3 == " + std::to_string(leg) + " ? $2 : NaN) with lines lw " +
                        (leg < 2 ? "4 lc rgb '" + colour(leg) + "' title 'leg " + std::to_string(leg + 1) + "'"
                                 : std::string("3 lc rgb '#404040' notitle")));
    clauses.push_back("datafile index i every ::0::0 using 1:2 with points pt 7 ps 2.5 lc rgb '#000000' title 'hip'");
    s << "do for [i = 1:poses] {\n"
      // The pose's time; stats would skip values outside the plot's ranges without [*:*].
      << "stats [*:*][*:*] datafile index i using 4 nooutput\n"
      << "set title sprintf(" << gp_title(percent_escaped(title) + ", t = %.2f") << ", STATS_min)\n"
      << plot_command(clauses) << "}\n";
  } else {
    clauses.push_back("for [i = 1:poses] datafile index i using 1:2:4 with lines lw 2.5 lc palette notitle");
    clauses.push_back("for [i = 1:poses] datafile index i every ::0::0 using 1:2:4 with points pt 7 ps 1.6 "
                      "lc palette notitle");
    clauses.push_back("keyentry with lines lw 2.5 lc rgb '#08306b' title 'legs and feet'");
    clauses.push_back("keyentry with points pt 7 ps 1.6 lc rgb '#08306b' title 'hip'");
    s << "set title " << gp_title(title) << "\n"
      << "set palette defined (0 '#9ecae1', 1 '#08306b')\n"
      << "set cblabel " << gp_quote(std::string("time t ") + kTimeUnit) << "\n"
      << plot_command(clauses);
  }
  return {table.str(), s.str()};
}

}  // namespace gaitcycle::cli
