#include "continue_outcome.hpp"

#include <memory>
#include <sstream>

#include "continuation_steps.hpp"
#include "echo.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/parameters.hpp"
#include "gaitcycle/repeated_step_model.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/stability.hpp"
#include "report.hpp"
#include "schema.hpp"

namespace gaitcycle::cli {
namespace {

// The label of a value for messages: a flag as typed, a file's field with its file.
GivenStep given(const std::optional<double>& flag, const char* flag_name,
                const std::optional<double>& file_value, const char* field, const std::string& file) {
  if (flag) return {flag, flag_name, "", true};
  return {file_value, std::string("continuation.") + field, file, false};
}

// One branch point; `model` is the branch's k-step map and `p` the run's parameters.
nlohmann::ordered_json point_json(const HybridModel& model, Eigen::VectorXd p, int index,
                                  const IntegratorOptions& integrator, const BranchPoint& b) {
  p[index] = b.parameter;
  nlohmann::ordered_json j = {
      {"parameter", b.parameter},
      {"fixed_point", std::vector<double>(b.x.data(), b.x.data() + b.x.size())},
      {"period", b.period}};
  j.update(b.measures ? measures_json(*b.measures) : measures_json(model, b.x, b.period, p, integrator));
  const Eigen::MatrixXcd& vectors = b.eigenvectors;
  j.update(nlohmann::ordered_json{
      {"step_periods", b.step_periods},
      {"eigenvalues", complex_pairs_json(b.multipliers)},
      {"eigenvectors", complex_columns_json(vectors)},
      {"max_abs_eigenvalue", b.max_abs_multiplier},
      {"stable", b.stable},
      {"feasibility", b.feasibility ? feasibility_json(*b.feasibility)
                                    : feasibility_json(model, b.x, b.period, p, integrator)}});
  return j;
}

}  // namespace

PreparedContinuation prepare_continuation(Problem& problem, const ContinueRequest& request) {
  const ModelInfo& info = problem.model->info();
  const std::string file = echo_path(problem.source);
  // The file's "continuation" section, overridden by the flags given.
  ContinuationOptions options = problem.continuation.value_or(ContinuationOptions{});
  const Problem::ContinuationGiven& in_file = problem.continuation_given;
  if (!problem.continuation && !(request.param && request.from && request.to))
    throw InvalidInput(file + ": give --param, --from and --to (or a \"continuation\" section in "
                       "the problem file)");
  if (problem.continuation && request.param && *request.param != options.parameter && !(request.from && request.to))
    throw InvalidInput("--param = " + echo_text(*request.param) + ": give --from and --to with it (" +
                       file + "'s continuation.from and continuation.to are values of " +
                       options.parameter + ")");
  if (request.param) {
    std::vector<std::string> names;
    for (const auto& spec : info.parameters) names.push_back(spec.name);
    options.parameter = schema::flag_choice("--param", *request.param, names);
  }
  const int index = parameter_index(info.parameters, options.parameter, info.name);
  const ParameterSpec& spec = info.parameters[index];
  if (request.from) validate_parameter(spec, options.from = *request.from, info.name, "--from");
  if (request.to) validate_parameter(spec, options.to = *request.to, info.name, "--to");
  if (options.from == options.to)
    schema::reject(request.to ? "--to" : file + ": continuation.to", format_number(options.to),
                   std::string("different from ") + (request.from ? "--from" : "continuation.from") +
                       " (" + format_number(options.from) + ")");
  resolve_steps(given(request.step, "--step", in_file.step, "step", problem.source),
                given(request.min_step, "--min-step", in_file.min_step, "min_step", problem.source),
                given(request.max_step, "--max-step", in_file.max_step, "max_step", problem.source),
                options);
  if (!request.method.empty())
    options.method = request.method == "natural" ? ContinuationMethod::kNatural : ContinuationMethod::kArclength;
  options.cycle_steps = request.cycle_steps.value_or(in_file.cycle_steps.value_or(1));
  const int cascade = request.cascade.value_or(in_file.cascade.value_or(options.cycle_steps));
  if (cascade < options.cycle_steps) {
    const std::string cycle = request.cycle_steps ? "--cycle-steps" : "continuation.cycle_steps of " + file;
    if (request.cascade || !request.cycle_steps)
      schema::reject(request.cascade ? "--cascade" : file + ": continuation.cascade", std::to_string(cascade),
                     ">= " + cycle + " (" + std::to_string(options.cycle_steps) +
                         "): the period the branches double up to");
    schema::reject("--cycle-steps", std::to_string(options.cycle_steps),
                   "<= continuation.cascade of " + file + " (" + std::to_string(cascade) + ")");
  }
  options.validate();
  problem.params[index] = options.from;
  return {options, cascade};

}

ContinueOutcome compute_continuation(const Problem& problem, const ContinueRequest& request,
                                     PreparedContinuation prepared, const StopRequest& should_stop) {
  ContinuationOptions& options = prepared.options;
  options.should_stop = should_stop;
  // Each point's feasibility is part of its output: assessed as the point is found, so
  // that a stop between points leaves nothing slow to do before writing.
  options.assess_feasibility = true;
  ContinueOutcome out;
  // The start: a period-K gait near the guess at `from` (or the search's most stable).
  Eigen::VectorXd guess;
  if (request.state) {
    guess = *request.state;
  } else if (problem.guess_state) {
    guess = *problem.guess_state;
  } else {
    SearchOptions search = problem.search;
    search.should_stop = should_stop;
    const SearchResult s = find_all_gaits(*problem.model, problem.params, search,
                                          problem.shooting, problem.integrator);
    if (s.interrupted) {  // no branch was started: nothing to keep
      out.interrupted = true;
      out.failure = s.message;
      return out;
    }
    if (s.gaits.empty()) {
      out.failure = "at " + options.parameter + " = " + format_number(options.from) + ": " + s.message;
      return out;
    }
    guess = s.gaits.back().x;
    for (const Gait& g : s.gaits)
      if (g.stability.max_abs_multiplier < 1.0) guess = g.x;
  }
  if (options.cycle_steps > 1) {
    const FixedPointResult k = find_period_k_gait(problem.model, guess, problem.params,
                                                  options.cycle_steps, problem.newton, problem.integrator);
    if (!k.converged()) {
      out.failure = k.message;
      return out;
    }
    guess = k.x;
  }
  // Follow period doublings onto the doubled branches, up to the cascade's steps per cycle.
  out.branches =
      continue_cascade(problem.model, guess, problem.params, options, prepared.cascade, problem.integrator);
  if (out.branches.front().result.status == ContinuationStatus::kStartFailed) {
    out.failure = out.branches.front().result.message;
    return out;
  }
  out.ok = true;
  for (const CascadeBranch& b : out.branches)
    out.interrupted = out.interrupted || b.result.status == ContinuationStatus::kInterrupted;
  return out;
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


}  // namespace gaitcycle::cli
