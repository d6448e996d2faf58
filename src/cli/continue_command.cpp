#include <cmath>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "continuation_steps.hpp"
#include "echo.hpp"
#include "format.hpp"
#include "schema.hpp"
#include "gaitcycle/cascade.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/repeated_step_model.hpp"
#include "plot_sets.hpp"
#include "report.hpp"
#include "stop_signal.hpp"

namespace gaitcycle::cli {
namespace {

// One branch point; `model` is the branch's k-step map and `p` the run's parameters.
nlohmann::ordered_json point_json(const HybridModel& model, Eigen::VectorXd p, int index,
                                  const IntegratorOptions& integrator, const BranchPoint& b) {
  p[index] = b.parameter;
  return {{"parameter", b.parameter},
          {"fixed_point", std::vector<double>(b.x.data(), b.x.data() + b.x.size())},
          {"period", b.period},
          {"step_periods", b.step_periods},
          {"eigenvalues", complex_pairs_json(b.multipliers)},
          {"max_abs_eigenvalue", b.max_abs_multiplier},
          {"stable", b.stable},
          {"feasibility", feasibility_json(model, b.x, b.period, p, integrator)}};
}

std::string branches_csv(const Problem& problem, const std::vector<CascadeBranch>& branches,
                         const std::string& parameter) {
  std::ostringstream csv;
  csv.precision(17);
  const ModelInfo& info = problem.model->info();
  const int n = info.state_dim();
  csv << "branch,cycle_steps," << parameter;
  for (const auto& s : info.state_names) csv << "," << s;
  csv << ",period,max_abs_multiplier,stable";
  for (int i = 0; i < n - 1; ++i) csv << ",mu" << i << "_re,mu" << i << "_im";
  csv << "\n";
  for (std::size_t b = 0; b < branches.size(); ++b)
    for (const BranchPoint& pt : branches[b].result.points) {
      csv << b << "," << branches[b].cycle_steps << "," << pt.parameter;
      for (int i = 0; i < n; ++i) csv << "," << pt.x[i];
      csv << "," << pt.period << "," << pt.max_abs_multiplier << "," << (pt.stable ? 1 : 0);
      for (Eigen::Index i = 0; i < pt.multipliers.size(); ++i)
        csv << "," << pt.multipliers[i].real() << "," << pt.multipliers[i].imag();
      csv << "\n";
    }
  return csv.str();
}

// The --json object: every branch with its points and bifurcations.
nlohmann::ordered_json branches_json(const Problem& problem, const std::vector<CascadeBranch>& branches,
                                     const std::string& parameter) {
  const ModelInfo& info = problem.model->info();
  const int index = parameter_index(info.parameters, parameter, info.name);
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (const CascadeBranch& fb : branches) {
    const std::shared_ptr<const HybridModel> model =
        fb.cycle_steps > 1 ? std::make_shared<RepeatedStepModel>(problem.model, fb.cycle_steps)
                           : problem.model;
    auto point = [&](const BranchPoint& b) {
      return point_json(*model, problem.params, index, problem.integrator, b);
    };
    nlohmann::ordered_json points = nlohmann::ordered_json::array(), bifs = nlohmann::ordered_json::array();
    for (const BranchPoint& pt : fb.result.points) points.push_back(point(pt));
    for (const Bifurcation& b : fb.result.bifurcations) {
      auto j = point(b.point);
      j["type"] = to_string(b.type);
      bifs.push_back(j);
    }
    all.push_back({{"cycle_steps", fb.cycle_steps},
                   {"status", to_string(fb.result.status)},
                   {"message", fb.result.message},
                   {"seconds", fb.result.seconds},
                   {"bifurcations", bifs},
                   {"points", points}});
  }
  return {{"model", info.name},
          {"params", params_json(problem)},
          {"parameter", parameter},
          {"state_names", info.state_names},
          {"branches", all}};
}

}  // namespace

namespace {

// The label of a value for messages: a flag as typed, a file's field with its file.
GivenStep given(const std::optional<double>& flag, const char* flag_name,
                const std::optional<double>& file_value, const char* field, const std::string& file) {
  if (flag) return {flag, flag_name, "", true};
  return {file_value, std::string("continuation.") + field, file, false};
}

}  // namespace

int run_continue(const ContinueArgs& flags) {
  // Ctrl-C ends the continuation with the points finished, written whole and marked.
  StopOnSignal stop_on_signal;
  // Checked before any work; meaningful only with --out.
  const OutputFormat format = flags.out ? check_output_path(*flags.out) : OutputFormat::kJson;
  if (!flags.plot.empty()) prepare_plot_directory(flags.plot);
  Problem problem = load_problem_file(flags.problem, cli_registry(), parse_overrides(flags.sets));
  const ModelInfo& info = problem.model->info();
  const std::string file = echo_path(problem.source);
  // The file's "continuation" section, overridden by the flags given.
  ContinuationOptions options = problem.continuation.value_or(ContinuationOptions{});
  const Problem::ContinuationGiven& in_file = problem.continuation_given;
  if (!problem.continuation && !(flags.param && flags.from && flags.to))
    throw InvalidInput(file + ": give --param, --from and --to (or a \"continuation\" section in "
                       "the problem file)");
  if (problem.continuation && flags.param && *flags.param != options.parameter && !(flags.from && flags.to))
    throw InvalidInput("--param = " + echo_text(*flags.param) + ": give --from and --to with it (" +
                       file + "'s continuation.from and continuation.to are values of " +
                       options.parameter + ")");
  if (flags.param) {
    std::vector<std::string> names;
    for (const auto& spec : info.parameters) names.push_back(spec.name);
    options.parameter = schema::flag_choice("--param", *flags.param, names);
  }
  const int index = parameter_index(info.parameters, options.parameter, info.name);
  const ParameterSpec& spec = info.parameters[index];
  if (flags.from) validate_parameter(spec, options.from = *flags.from, info.name, "--from");
  if (flags.to) validate_parameter(spec, options.to = *flags.to, info.name, "--to");
  if (options.from == options.to)
    schema::reject(flags.to ? "--to" : file + ": continuation.to", format_number(options.to),
                   std::string("different from ") + (flags.from ? "--from" : "continuation.from") +
                       " (" + format_number(options.from) + ")");
  resolve_steps(given(flags.step, "--step", in_file.step, "step", problem.source),
                given(flags.min_step, "--min-step", in_file.min_step, "min_step", problem.source),
                given(flags.max_step, "--max-step", in_file.max_step, "max_step", problem.source),
                options);
  if (!flags.method.empty())
    options.method = flags.method == "natural" ? ContinuationMethod::kNatural : ContinuationMethod::kArclength;
  options.cycle_steps = flags.cycle_steps.value_or(in_file.cycle_steps.value_or(1));
  const int cascade = flags.cascade.value_or(in_file.cascade.value_or(options.cycle_steps));
  if (cascade < options.cycle_steps) {
    const std::string cycle = flags.cycle_steps ? "--cycle-steps" : "continuation.cycle_steps of " + file;
    if (flags.cascade || !flags.cycle_steps)
      schema::reject(flags.cascade ? "--cascade" : file + ": continuation.cascade", std::to_string(cascade),
                     ">= " + cycle + " (" + std::to_string(options.cycle_steps) +
                         "): the period the branches double up to");
    schema::reject("--cycle-steps", std::to_string(options.cycle_steps),
                   "<= continuation.cascade of " + file + " (" + std::to_string(cascade) + ")");
  }
  options.should_stop = StopOnSignal::stop_request();
  options.validate();
  problem.params[index] = options.from;

  // The start: a period-K gait near the guess at `from` (or the search's most stable).
  Eigen::VectorXd guess;
  if (flags.state || problem.guess_state) {
    guess = initial_state(problem, flags.state);
  } else {
    SearchOptions search = problem.search;
    search.should_stop = StopOnSignal::stop_request();
    const SearchResult s = find_all_gaits(*problem.model, problem.params, search,
                                          problem.shooting, problem.integrator);
    throw_if_interrupted();  // no branch was started: nothing to keep
    if (s.gaits.empty()) {
      std::cerr << "gaitcycle continue: no gait: " << file << ": at " << options.parameter
                << " = " << format_number(options.from) << ": " << s.message << "\n";
      return kExitNoGait;
    }
    guess = s.gaits.back().x;
    for (const Gait& g : s.gaits)
      if (g.stability.max_abs_multiplier < 1.0) guess = g.x;
  }
  if (options.cycle_steps > 1) {
    const FixedPointResult k = find_period_k_gait(problem.model, guess, problem.params,
                                                  options.cycle_steps, problem.newton, problem.integrator);
    if (!k.converged()) {
      std::cerr << "gaitcycle continue: no gait: " << file << ": " << k.message << "\n";
      return kExitNoGait;
    }
    guess = k.x;
  }

  // Follow period doublings onto the doubled branches, up to --cascade steps per cycle.
  const std::vector<CascadeBranch> branches =
      continue_cascade(problem.model, guess, problem.params, options, cascade, problem.integrator);
  if (branches.front().result.status == ContinuationStatus::kStartFailed) {
    std::cerr << "gaitcycle continue: no gait: " << file << ": " << branches.front().result.message << "\n";
    return kExitNoGait;
  }
  // Interrupted: the points finished are written whole, and marked.
  bool stopped = StopOnSignal::requested();
  for (const CascadeBranch& b : branches) stopped = stopped || b.result.status == ContinuationStatus::kInterrupted;
  nlohmann::ordered_json result = branches_json(problem, branches, options.parameter);
  if (stopped) result["interrupted"] = true;
  if (!flags.plot.empty()) write_branch_pictures(result, problem.source, flags.plot);
  if (flags.out) {
    std::string content = format == OutputFormat::kJson ? result.dump(2) + "\n"
                                                         : branches_csv(problem, branches, options.parameter);
    if (stopped && format == OutputFormat::kCsv)
      content += std::string("# interrupted (") + StopOnSignal::signal_name() +
                 "): the branches above end where it stopped\n";
    write_file_atomically(*flags.out, content);
  }
  const int code = stopped ? StopOnSignal::exit_code() : kExitOk;
  if (flags.json) {
    std::cout << result.dump(2) << "\n";
    return code;
  }
  for (const CascadeBranch& fb : branches) {
    const auto& r = fb.result;
    std::cout << "period-" << fb.cycle_steps << " branch: " << to_string(r.status) << ": "
              << r.message << ", " << format_number(r.seconds) << " s\n";
    if (!r.points.empty())
      std::cout << "  from " << options.parameter << " = " << format_number(r.points.front().parameter)
                << " (theta_st " << format_number(r.points.front().x[0]) << ") to "
                << format_number(r.points.back().parameter) << " (theta_st "
                << format_number(r.points.back().x[0]) << ")\n";
    for (const Bifurcation& b : r.bifurcations) {
      std::cout << "  " << to_string(b.type) << " at " << options.parameter << " = "
                << format_number(b.point.parameter) << ", multipliers:";
      for (Eigen::Index i = 0; i < b.point.multipliers.size(); ++i)
        std::cout << " " << format_number(b.point.multipliers[i].real())
                  << (b.point.multipliers[i].imag() != 0
                          ? (b.point.multipliers[i].imag() > 0 ? "+" : "") +
                                format_number(b.point.multipliers[i].imag()) + "i"
                          : "");
      std::cout << "\n";
    }
  }
  return code;
}

}  // namespace gaitcycle::cli
