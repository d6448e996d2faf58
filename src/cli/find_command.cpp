// `gaitcycle find`: the computation is find_outcome.cpp's (shared with the Python
// bindings); this prints it, and handles the signal and the pictures.

#include <iostream>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "drawn_gait.hpp"
#include "echo.hpp"
#include "find_outcome.hpp"
#include "gaitcycle/errors.hpp"
#include "plot_sets.hpp"
#include "report.hpp"
#include "stop_signal.hpp"

namespace gaitcycle::cli {
namespace {

int no_gait(const Problem& problem, const std::string& what) {
  throw_if_interrupted();  // a solve cut short by the signal is not an answer
  std::cerr << "gaitcycle find: no gait: " << echo_path(problem.source) << ": " << what << "\n";
  return kExitNoGait;
}

// One gait, printed as asked.
int report_gait(const Problem& problem, const FindOutcome& out, const FindArgs& args) {
  throw_if_interrupted();  // all or nothing: a single gait is not written half-way
  const Problem shown = shown_problem(problem, out);
  const FoundGait& gait = *out.gait;
  // Pictures first: a failure then prints nothing.
  if (args.plot) write_gait_pictures(drawn_gait(shown, gait, out.stability), *args.plot);
  if (args.json) {
    auto j = gait_json(shown, gait, out.stability);
    j.update(out.extra);
    if (!out.note.empty()) j["note"] = out.note;
    std::cout << j.dump(2) << "\n";
  } else {
    print_gait(std::cout, shown, gait, out.stability);
    if (!out.trailer.empty()) std::cout << out.trailer << "\n";
    if (!out.note.empty()) {  // a note's lines, the later ones indented under the first
      std::string note = out.note;
      for (std::size_t i = 0; (i = note.find('\n', i)) != std::string::npos; i += 3)
        note.replace(i, 1, "\n  ");
      std::cout << "note: " << note << "\n";
    }
  }
  return kExitOk;
}

int report_gaits(const Problem& problem, const FindOutcome& out, const FindArgs& args) {
  if (args.json)
    std::cout << gaits_json(problem, *out.search, out.search_warm).dump(2) << "\n";
  else
    print_gaits(std::cout, problem, *out.search);
  return kExitOk;
}

FindRequest request_of(const FindArgs& args, const Problem& problem) {
  FindRequest r;
  r.solver = args.solver;
  if (args.state) r.state = parse_state(*args.state, problem.model->info().state_dim(), "--state");
  r.period = args.period;
  r.segments = args.segments;
  r.warm_start = args.warm_start;
  r.all = args.all;
  r.seed = args.seed;
  r.cycle_steps = args.cycle_steps;
  return r;
}

}  // namespace

int run_find(const FindArgs& args) {
  Problem problem = load_problem_file(args.problem, cli_registry(), parse_overrides(args.sets));
  const FindRequest request = request_of(args, problem);
  const std::string warm_start = prepare_find(problem, request);
  if (args.all && args.state)
    throw InvalidInput("--state = " + echo_text(*args.state) +
                       ": --all searches the problem's region and starts from no state (drop one of them)");
  if (args.plot) {
    if (args.all) throw InvalidInput("--plot draws one gait; --all lists several (drop one of them)");
    require_plot_folder(*args.plot);
    prepare_plot_directory(*args.plot);
  }
  // Ctrl-C ends a search with the gaits verified so far: --all lists them, marked.
  std::optional<StopOnSignal> stop_on_signal;
  const bool searching = warm_start == "search" && request.cycle_steps == 1;
  if (searching) stop_on_signal.emplace();
  const FindOutcome out = compute_find(problem, request, warm_start,
                                       searching ? StopOnSignal::stop_request() : nullptr);
  if (out.search && out.search->interrupted) {
    // --all: the gaits verified before the signal, marked (the search did not finish);
    // one gait: the most stable of an unfinished search is no answer.
    if (!args.all) throw Interrupted();
    report_gaits(problem, out, args);
    return StopOnSignal::exit_code();
  }
  if (!out.ok) return no_gait(problem, out.failure);
  if (args.all) return report_gaits(problem, out, args);
  return report_gait(problem, out, args);
}

}  // namespace gaitcycle::cli
