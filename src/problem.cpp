#include "gaitcycle/problem.hpp"

#include <nlohmann/json.hpp>

#include "continuation_steps.hpp"
#include "echo.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "input_file.hpp"
#include "limits.hpp"
#include "schema.hpp"

namespace gaitcycle {
namespace {

using nlohmann::json;
using schema::JsonObject;
using schema::RealRule;

// Problem files are a few kB (the shipped ones under 2 kB); this bounds the memory and
// time a mistaken path (a log, a data set) can cost before it is rejected.
constexpr std::int64_t kMaxProblemFileBytes = 16 << 20;

// The state's names, for "must be an array of 4 numbers (theta_st, phi, ...)".
std::string state_names(const ModelInfo& info) {
  std::string names;
  for (const std::string& s : info.state_names) names += (names.empty() ? "" : ", ") + s;
  return names;
}

Eigen::VectorXd state_vector(const JsonObject& f, const char* key, const ModelInfo& info) {
  const std::vector<double> v = f.numbers(key, info.state_dim(), RealRule{}, state_names(info));
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

int read_int(const JsonObject& f, const char* key, const schema::IntRule& rule, int fallback) {
  return f.has(key) ? static_cast<int>(f.integer(key, rule)) : fallback;
}

double read_number(const JsonObject& f, const char* key, const RealRule& rule, double fallback) {
  return f.has(key) ? f.number(key, rule) : fallback;
}

void read_model(const JsonObject& top, const ModelRegistry& registry, Problem& problem) {
  if (!top.has("model"))
    throw InvalidInput("model: missing (accepted: one of " + schema::choice_list(registry.names()) + ")");
  problem.model = registry.create(top.choice("model", registry.names()));
}

void read_params(const JsonObject& top, Problem& problem) {
  const ModelInfo& info = problem.model->info();
  problem.file_params = Eigen::VectorXd(info.parameter_count());
  for (int i = 0; i < info.parameter_count(); ++i) problem.file_params[i] = info.parameters[i].default_value;
  if (!top.has("params")) return;
  const JsonObject params = top.child("params");
  std::string names;
  for (const auto& spec : info.parameters) names += (names.empty() ? "" : ", ") + spec.name;
  for (const auto& item : params.object().items()) {
    const std::string field = "params." + schema::key_name(item.key());
    int index = -1;
    for (int i = 0; i < info.parameter_count(); ++i)
      if (info.parameters[i].name == item.key()) index = i;
    if (index < 0)
      schema::reject(field, echo_json(item.value()),
                     "a parameter of model " + info.name + " (accepted: " + names + ")");
    const double value = JsonObject::number_value(item.value(), field, RealRule{});
    validate_parameter(info.parameters[index], value, info.name, field);
    problem.file_params[index] = value;
  }
}

void read_guess(const JsonObject& top, Problem& problem) {
  if (!top.has("guess")) return;
  const JsonObject f = top.child("guess");
  f.only({"state", "period"});
  if (f.has("state")) problem.guess_state = state_vector(f, "state", problem.model->info());
  if (f.has("period")) problem.guess_period = f.number("period", limits::kPeriodFlag);
}

void read_integrator(const JsonObject& top, IntegratorOptions& o) {
  if (top.has("integrator")) {
    const JsonObject f = top.child("integrator");
    f.only({"abs_tol", "rel_tol", "max_phase_time", "initial_dt", "max_dt", "output_dt", "max_steps"});
    o.abs_tol = read_number(f, "abs_tol", limits::kAbsTol, o.abs_tol);
    o.rel_tol = read_number(f, "rel_tol", limits::kRelTol, o.rel_tol);
    o.max_phase_time = read_number(f, "max_phase_time", limits::kMaxPhaseTime, o.max_phase_time);
    o.initial_dt = read_number(f, "initial_dt", limits::kInitialDt, o.initial_dt);
    o.max_dt = read_number(f, "max_dt", limits::kMaxDt, o.max_dt);
    o.output_dt = read_number(f, "output_dt", limits::kOutputDt, o.output_dt);
    o.max_steps = read_int(f, "max_steps", limits::kMaxSteps, o.max_steps);
  }
  o.validate();
}

void read_newton(const JsonObject& top, NewtonOptions& o) {
  if (top.has("newton")) {
    const JsonObject f = top.child("newton");
    f.only({"max_iterations", "tolerance", "max_halvings"});
    o.max_iterations = read_int(f, "max_iterations", limits::kNewtonIterations, o.max_iterations);
    o.tolerance = read_number(f, "tolerance", limits::kNewtonTolerance, o.tolerance);
    o.max_halvings = read_int(f, "max_halvings", limits::kNewtonHalvings, o.max_halvings);
  }
  o.validate();
}

// One pass-through Ipopt option: integers range-checked before narrowing to Ipopt's int.
IpoptOptionValue ipopt_value(const JsonObject& f, const std::string& key) {
  const json& v = f.object().at(key);
  const std::string field = "ipopt." + schema::key_name(key);
  if (v.is_number_integer())
    return static_cast<int>(JsonObject::integer_value(v, field, limits::kIpoptInteger));
  if (v.is_number()) return JsonObject::number_value(v, field, RealRule{});
  if (v.is_string()) return v.get<std::string>();
  schema::reject(field, echo_json(v), "an integer, a number or a string (an Ipopt option's value)");
}

void read_shooting(const JsonObject& top, const Problem& problem, ShootingOptions& o) {
  if (top.has("shooting")) {
    const JsonObject f = top.child("shooting");
    f.only({"segments", "min_phase_duration", "max_phase_duration", "verify_tolerance",
            "reference", "anchor_to_guess"});
    o.segments = read_int(f, "segments", limits::kSegments, o.segments);
    o.min_phase_duration = read_number(f, "min_phase_duration", limits::kMinPhaseDuration, o.min_phase_duration);
    o.max_phase_duration = read_number(f, "max_phase_duration", limits::kMaxPhaseDuration, o.max_phase_duration);
    o.verify_tolerance = read_number(f, "verify_tolerance", limits::kVerifyTolerance, o.verify_tolerance);
    if (f.has("anchor_to_guess")) o.anchor_to_guess = f.boolean("anchor_to_guess");
    if (f.has("reference")) {
      const JsonObject r = f.child("reference");
      r.only({"state", "period", "weight"});
      if (r.has("state")) o.reference.state = state_vector(r, "state", problem.model->info());
      if (r.has("period")) o.reference.period = r.number("period", limits::kReferencePeriod);
      o.reference.weight = read_number(r, "weight", limits::kReferenceWeight, o.reference.weight);
    }
  }
  if (top.has("ipopt")) {
    const JsonObject f = top.child("ipopt");
    for (const auto& item : f.object().items()) o.ipopt.emplace_back(item.key(), ipopt_value(f, item.key()));
  }
  o.validate();
  if (o.max_phase_duration == 0.0 && o.min_phase_duration >= problem.integrator.max_phase_time)
    schema::reject("shooting.min_phase_duration", format_number(o.min_phase_duration),
                   "< integrator.max_phase_time (" + format_number(problem.integrator.max_phase_time) +
                       "), the upper bound when shooting.max_phase_duration is 0");
  check_ipopt_options(o.ipopt);  // Ipopt itself judges names, types and values
}

void read_search(const JsonObject& top, const ModelInfo& info, SearchOptions& o) {
  if (top.has("search")) {
    const JsonObject f = top.child("search");
    f.only({"lower", "upper", "algorithm", "starts", "local_evaluations", "global_evaluations",
            "seed", "candidate_defect", "duplicate_tolerance", "max_seconds"});
    if (f.has("lower") != f.has("upper"))
      throw InvalidInput(f.field(f.has("lower") ? "upper" : "lower") +
                         ": missing (give search.lower and search.upper, or neither)");
    if (f.has("lower")) {
      o.lower = f.numbers("lower", info.state_dim(), RealRule{}, state_names(info));
      o.upper = f.numbers("upper", info.state_dim(), RealRule{}, state_names(info));
    }
    if (f.has("algorithm"))
      o.algorithm = parse_search_algorithm(
          f.choice("algorithm", {"multistart-bobyqa", "multistart-neldermead", "mlsl", "crs2"}));
    o.starts = read_int(f, "starts", limits::kSearchStarts, o.starts);
    o.local_evaluations = read_int(f, "local_evaluations", limits::kLocalEvaluations, o.local_evaluations);
    o.global_evaluations = read_int(f, "global_evaluations", limits::kGlobalEvaluations, o.global_evaluations);
    if (f.has("seed")) o.seed = static_cast<unsigned>(f.integer("seed", limits::kSeed));
    o.candidate_defect = read_number(f, "candidate_defect", limits::kCandidateDefect, o.candidate_defect);
    o.duplicate_tolerance = read_number(f, "duplicate_tolerance", limits::kDuplicateTolerance, o.duplicate_tolerance);
    o.max_seconds = read_number(f, "max_seconds", limits::kMaxSeconds, o.max_seconds);
  }
  o.validate(info.state_dim());
}

void read_ivp(const JsonObject& top, const ModelInfo& info, IvpOptions& o) {
  if (top.has("ivp")) {
    const JsonObject f = top.child("ivp");
    f.only({"start", "events", "period"});
    if (f.has("start")) o.start = f.numbers("start", info.state_dim(), RealRule{}, state_names(info));
    o.events = read_int(f, "events", limits::kIvpEvents, o.events);
    o.period = read_number(f, "period", limits::kIvpPeriod, o.period);
  }
  o.validate();
}

void read_continuation(const JsonObject& top, Problem& problem) {
  if (!top.has("continuation")) return;
  const ModelInfo& info = problem.model->info();
  const JsonObject f = top.child("continuation");
  f.only({"param", "from", "to", "step", "min_step", "max_step", "method", "cycle_steps",
          "cascade", "max_points", "max_seconds"});
  for (const char* key : {"param", "from", "to"})
    if (!f.has(key)) throw InvalidInput(f.field(key) + ": missing (param, from and to go together)");
  std::vector<std::string> names;
  for (const auto& spec : info.parameters) names.push_back(spec.name);
  ContinuationOptions o;
  o.parameter = f.choice("param", names);
  const ParameterSpec& spec = info.parameters[parameter_index(info.parameters, o.parameter, info.name)];
  o.from = f.number("from", RealRule{});
  validate_parameter(spec, o.from, info.name, "continuation.from");
  o.to = f.number("to", RealRule{});
  validate_parameter(spec, o.to, info.name, "continuation.to");
  Problem::ContinuationGiven& given = problem.continuation_given;
  auto step = [&](const char* key, std::optional<double>& out) {
    if (f.has(key)) out = f.number(key, limits::kContinuationStep);
    return GivenStep{out, f.field(key), "", false};
  };
  resolve_steps(step("step", given.step), step("min_step", given.min_step),
                step("max_step", given.max_step), o);
  if (f.has("method"))
    o.method = f.choice("method", {"arclength", "natural"}) == "natural" ? ContinuationMethod::kNatural
                                                                          : ContinuationMethod::kArclength;
  if (f.has("cycle_steps")) given.cycle_steps = static_cast<int>(f.integer("cycle_steps", limits::kCycleSteps));
  o.cycle_steps = given.cycle_steps.value_or(1);
  if (f.has("cascade")) {
    given.cascade = static_cast<int>(f.integer("cascade", limits::kCycleSteps));
    if (*given.cascade < o.cycle_steps)
      schema::reject("continuation.cascade", std::to_string(*given.cascade),
                     ">= continuation.cycle_steps (" + std::to_string(o.cycle_steps) +
                         "): the period the branches double up to");
  }
  o.max_points = read_int(f, "max_points", limits::kMaxPoints, o.max_points);
  o.max_seconds = read_number(f, "max_seconds", limits::kMaxSeconds, o.max_seconds);
  o.validate();
  problem.continuation = o;
}

// Everything the file says; errors name its fields (the caller puts the file in front).
void read_file(const std::string& text, const ModelRegistry& registry, Problem& problem) {
  const json doc = schema::parse_json(text);
  const JsonObject top(doc, "");
  top.only({"description", "model", "params", "guess", "integrator", "newton", "shooting",
            "ipopt", "search", "ivp", "continuation"});
  if (top.has("description")) problem.description = top.text("description");
  read_model(top, registry, problem);
  read_params(top, problem);
  read_guess(top, problem);
  read_integrator(top, problem.integrator);
  read_newton(top, problem.newton);
  read_shooting(top, problem, problem.shooting);
  read_search(top, problem.model->info(), problem.search);
  read_ivp(top, problem.model->info(), problem.ivp);
  read_continuation(top, problem);
}

}  // namespace

Problem parse_problem(const std::string& json_text, const std::string& source,
                      const ModelRegistry& registry, const ParameterOverrides& overrides) {
  Problem problem;
  problem.source = source;
  try {
    read_file(json_text, registry, problem);
  } catch (const InvalidInput& e) {
    throw InvalidInput(echo_path(source) + ": " + e.what());
  }
  // Overrides are flags: named as such, with the model whose range they must fit.
  const ModelInfo& info = problem.model->info();
  problem.params = problem.file_params;
  for (const auto& [name, value] : overrides) {
    const std::string field = "--set " + schema::key_name(name);
    int index = -1;
    for (int i = 0; i < info.parameter_count(); ++i)
      if (info.parameters[i].name == name) index = i;
    if (index < 0) {
      std::string names;
      for (const auto& spec : info.parameters) names += (names.empty() ? "" : ", ") + spec.name;
      schema::reject(field, format_number(value),
                     "a parameter of model " + info.name + " of " + echo_path(source) +
                         " (accepted: " + names + ")");
    }
    validate_parameter(info.parameters[index], value, info.name, field);
    problem.params[index] = value;
  }
  return problem;
}

Problem load_problem_file(const std::string& path, const ModelRegistry& registry,
                          const ParameterOverrides& overrides) {
  // Problem files are a few kB (the shipped ones under 2 kB): 16 MiB bounds a mistake.
  const std::string text = read_input_file(path, "problem file", kMaxProblemFileBytes);
  return parse_problem(text, path, registry, overrides);
}

}  // namespace gaitcycle
