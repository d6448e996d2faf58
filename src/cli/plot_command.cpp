// gaitcycle plot KIND INPUT --out FILE, and the --plot DIR sets of find and continue.

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/feasibility.hpp"
#include "echo.hpp"
#include "gnuplot_runner.hpp"
#include "input_file.hpp"
#include "output_path.hpp"
#include "schema.hpp"
#include "plot_kinds.hpp"
#include "plot_sets.hpp"

namespace gaitcycle::cli {
namespace {

const std::vector<std::string> kKinds = {"angles", "phase", "multipliers", "branch", "walk", "basin"};

// The steps drawn when --steps is not given: three as in the paper's Fig. 8a, one closed
// cycle for the phase plane, four for the walker to get going down the slope.
// A `continue` JSON is ~1 kB a point: 256 MiB is far beyond the longest branch.
constexpr std::int64_t kMaxPlotInputBytes = std::int64_t{256} << 20;

int default_steps(const std::string& kind) {
  if (kind == "phase") return 1;
  if (kind == "walk") return 4;
  return 3;
}


// Flags that only some kinds and inputs take are refused elsewhere, never ignored.
void check_flags(const PlotArgs& args, bool problem_input) {
  const auto refuse = [&](const std::string& flag, const std::string& who) {
    throw InvalidInput(flag + ": not for plot " + args.kind + (problem_input ? "" : " of " + args.input) +
                       " (" + flag + " goes with " + who + ")");
  };
  const bool walks = args.kind == "angles" || args.kind == "phase" || args.kind == "walk";
  if (args.steps && !walks) refuse("--steps", "angles, phase and walk");
  if (!problem_input) {
    if (!args.sets.empty()) refuse("--set", "a problem file");
    if (args.state) refuse("--state", "a problem file");
    if (!args.solver.empty()) refuse("--solver", "a problem file");
  }
  if (!args.fixed_point.empty() && args.kind != "basin") refuse("--fixed-point", "plot basin");
}

// Folders that prepare_plot_directory made in this run: removed again (when empty) if their
// pictures could not all be drawn, so that a failed --plot leaves nothing behind.
std::vector<std::string>& made_plot_directories() {
  static std::vector<std::string> made;
  return made;
}

// Draws every picture of a --plot set into temporaries, then puts them all in place: a
// failure (gnuplot, a full disk) leaves neither new pictures nor a folder made for them.
void draw_picture_set(const std::string& dir,
                      const std::vector<std::pair<PictureFiles, std::function<Picture(const PictureFiles&)>>>& set) {
  try {
    const std::string gnuplot = find_gnuplot();
    std::vector<DrawnPicture> drawn;
    for (const auto& [files, make] : set) {
      check_picture_targets(files, "--plot");
      drawn.push_back(draw_picture(gnuplot, files, make(files), "--plot"));
    }
    for (DrawnPicture& picture : drawn) picture.commit();
  } catch (...) {
    const auto& made = made_plot_directories();
    if (std::find(made.begin(), made.end(), dir) != made.end()) ::rmdir(dir.c_str());
    throw;
  }
}

void say_written(const PictureFiles& files) {
  std::cout << "wrote " << files.path(files.image) << " (data " << files.path(files.data)
            << ", script " << files.path(files.script) << ")\n";
}

int plot_basin(const PlotArgs& args, const PictureFiles& files, const std::string& gnuplot) {
  check_flags(args, false);
  BasinFile basin = read_basin_csv(args.input);
  if (!args.fixed_point.empty()) basin.fixed_point = parse_point(args.fixed_point, "--fixed-point");
  render_picture(gnuplot, files, basin_picture(basin, files));
  say_written(files);
  return kExitOk;
}

int plot_branch_file(const PlotArgs& args, const nlohmann::ordered_json& json, const PictureFiles& files,
                     const std::string& gnuplot) {
  if (args.kind != "branch" && args.kind != "multipliers")
    throw InvalidInput("plot " + args.kind + ": " + args.input +
                       " is a `continue` result (it has \"branches\"); " + args.kind +
                       " draws the gait of a problem file");
  check_flags(args, false);
  const BranchFile branches = read_branch_json(json, args.input);
  render_picture(gnuplot, files,
                 args.kind == "branch" ? branch_picture(branches, files)
                                       : branch_multipliers_picture(branches, files));
  say_written(files);
  return kExitOk;
}

int plot_problem_file(const PlotArgs& args, const PictureFiles& files, const std::string& gnuplot) {
  if (args.kind == "branch")
    throw InvalidInput("plot branch: " + args.input + " is a problem file; branch draws a " +
                       "`continue` result: gaitcycle continue " + args.input +
                       " --out branch.json, then plot branch branch.json");
  check_flags(args, true);
  const Problem problem = load_problem_file(args.input, cli_registry(), parse_overrides(args.sets));
  const DrawnGaitAnswer answer = find_drawn_gait(problem, args.state, args.solver.empty() ? "ipopt" : args.solver);
  if (!answer.ok) {
    std::cerr << "gaitcycle plot: no gait: " << problem.source << ": " << answer.failure << "\n";
    return kExitNoGait;
  }
  const int steps = args.steps.value_or(default_steps(args.kind));
  Picture picture;
  if (args.kind == "angles") picture = angles_picture(answer.gait, steps, files);
  if (args.kind == "phase") picture = phase_picture(answer.gait, steps, files);
  if (args.kind == "multipliers") picture = gait_multipliers_picture(answer.gait, files);
  if (args.kind == "walk") picture = walk_picture(answer.gait, steps, files);
  render_picture(gnuplot, files, picture);
  say_written(files);
  return kExitOk;
}

}  // namespace

int run_plot(const PlotArgs& args) {
  if (std::find(kKinds.begin(), kKinds.end(), args.kind) == kKinds.end())
    schema::reject("plot KIND", echo_text(args.kind),
                   "one of " + schema::choice_list(kKinds));
  const PictureFiles files = picture_files(args.out, args.kind);
  struct stat st;
  if (::stat(files.directory.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw InvalidInput("--out = " + echo_text(args.out) + ": its folder " + echo_text(files.directory) +
                       " does not exist");
  check_picture_targets(files);
  const std::string gnuplot = find_gnuplot();
  if (args.kind == "basin") return plot_basin(args, files, gnuplot);
  // A `continue` result or a problem file: told apart by its "branches".
  const nlohmann::ordered_json json =
      nlohmann::ordered_json::parse(read_input_file(args.input, "plot input (a problem file, or a `continue` JSON)",
                                                    kMaxPlotInputBytes),
                                    nullptr, /*allow_exceptions=*/false);
  if (is_branch_json(json)) return plot_branch_file(args, json, files, gnuplot);
  return plot_problem_file(args, files, gnuplot);
}

void prepare_plot_directory(const std::string& dir) {
  find_gnuplot();
  struct stat st;
  if (::stat(dir.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw InvalidInput("--plot = " + echo_text(dir) + ": not a folder: must be a folder for the pictures");
    return;
  }
  if (::mkdir(dir.c_str(), 0777) != 0)
    throw InvalidInput("--plot = " + echo_text(dir) + ": cannot make this folder (its parent must exist)");
  made_plot_directories().push_back(dir);
}

void write_gait_pictures(const DrawnGait& gait, const std::string& dir) {
  const int k = gait.cycle_steps;
  std::vector<std::pair<PictureFiles, std::function<Picture(const PictureFiles&)>>> set;
  const auto add = [&](const std::string& kind, const std::string& name, std::function<Picture(const PictureFiles&)> make) {
    set.emplace_back(picture_files(dir + "/" + name, kind, "--plot"), std::move(make));
  };
  // A period-K gait: its whole cycle (twice for the angles).
  add("angles", "angles.png", [&](const PictureFiles& f) { return angles_picture(gait, k > 1 ? 2 * k : 3, f); });
  add("phase", "phase.png", [&](const PictureFiles& f) { return phase_picture(gait, k, f); });
  add("multipliers", "multipliers.png", [&](const PictureFiles& f) { return gait_multipliers_picture(gait, f); });
  if (describes_bodies(*gait.model, gait.x, gait.params))
    add("walk", "walk.gif", [&](const PictureFiles& f) { return walk_picture(gait, std::clamp(k, 4, 16), f); });
  draw_picture_set(dir, set);
}

void write_branch_pictures(const nlohmann::ordered_json& result, const std::string& source,
                           const std::string& dir) {
  const BranchFile branches = read_branch_json(result, source);
  draw_picture_set(dir, {{picture_files(dir + "/branch.png", "branch", "--plot"),
                          [&](const PictureFiles& f) { return branch_picture(branches, f); }},
                         {picture_files(dir + "/multipliers.png", "multipliers", "--plot"),
                          [&](const PictureFiles& f) { return branch_multipliers_picture(branches, f); }}});
}

}  // namespace gaitcycle::cli
