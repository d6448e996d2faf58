#include "branch_file.hpp"

#include <algorithm>

#include "cli_common.hpp"
#include "echo.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "plot_text.hpp"
#include "schema.hpp"

namespace gaitcycle::cli {
namespace {

using Json = nlohmann::ordered_json;

struct Reader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InvalidInput(echo_path(source) + ": " + echo_path(field) + ": " + what +
                       " (a `gaitcycle continue` JSON: its --json output or --out FILE.json)");
  }
  const Json& member(const Json& j, const std::string& field, const std::string& key) const {
    if (!j.is_object() || !j.contains(key)) fail(field + key, "missing");
    return j[key];
  }
  double number(const Json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "expected a number");
    return j.get<double>();
  }
  std::vector<double> numbers(const Json& j, const std::string& field) const {
    if (!j.is_array()) fail(field, "expected an array of numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < j.size(); ++i) v.push_back(number(j[i], field + "[" + std::to_string(i) + "]"));
    return v;
  }
  std::string text(const Json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "expected a string");
    return j.get<std::string>();
  }
  // A name that must be one of `accepted` (names reach the pictures' scripts: only the
  // model's own are drawn).
  std::string one_of(const Json& j, const std::string& field, const std::vector<std::string>& accepted,
                     const std::string& whose) const {
    const std::string name = text(j, field);
    if (std::find(accepted.begin(), accepted.end(), name) == accepted.end())
      fail(field, echo_text(name) + " is not " + whose + " (one of " + schema::choice_list(accepted) + ")");
    return name;
  }

  BranchFilePoint point(const Json& j, const std::string& at, std::size_t n) const {
    BranchFilePoint p;
    p.parameter = number(member(j, at, "parameter"), at + "parameter");
    const std::vector<double> x = numbers(member(j, at, "fixed_point"), at + "fixed_point");
    if (x.size() != n) fail(at + "fixed_point", "expected " + std::to_string(n) + " numbers (state_names)");
    p.x = Eigen::Map<const Eigen::VectorXd>(x.data(), Eigen::Index(n));
    p.period = number(member(j, at, "period"), at + "period");
    p.step_periods = numbers(member(j, at, "step_periods"), at + "step_periods");
    const Json& eig = member(j, at, "eigenvalues");
    if (!eig.is_array()) fail(at + "eigenvalues", "expected [re, im] pairs");
    p.multipliers.resize(Eigen::Index(eig.size()));
    for (std::size_t i = 0; i < eig.size(); ++i) {
      const std::vector<double> z = numbers(eig[i], at + "eigenvalues[" + std::to_string(i) + "]");
      if (z.size() != 2) fail(at + "eigenvalues[" + std::to_string(i) + "]", "expected [re, im]");
      p.multipliers[Eigen::Index(i)] = {z[0], z[1]};
    }
    p.max_abs_multiplier = number(member(j, at, "max_abs_eigenvalue"), at + "max_abs_eigenvalue");
    const Json& stable = member(j, at, "stable");
    if (!stable.is_boolean()) fail(at + "stable", "expected true or false");
    p.stable = stable.get<bool>();
    return p;
  }
};

}  // namespace

bool is_branch_json(const nlohmann::ordered_json& j) { return j.is_object() && j.contains("branches"); }

BranchFile read_branch_json(const nlohmann::ordered_json& j, const std::string& source) {
  const Reader r{source};
  BranchFile f;
  f.source = source;
  f.model = r.one_of(r.member(j, "", "model"), "model", cli_registry().names(), "a model gaitcycle knows");
  const auto model = cli_registry().create(f.model);
  std::vector<std::string> parameters;
  for (const ParameterSpec& spec : model->info().parameters) parameters.push_back(spec.name);
  const std::string whose = "a parameter of " + f.model;
  f.parameter = r.one_of(r.member(j, "", "parameter"), "parameter", parameters, whose);
  for (const ParameterSpec& spec : model->info().parameters)
    if (spec.name == f.parameter) f.parameter_spec = spec;
  const Json& params = r.member(j, "", "params");
  if (!params.is_object()) r.fail("params", "expected an object of numbers");
  f.params.resize(Eigen::Index(params.size()));
  for (const auto& [name, value] : params.items()) {
    r.one_of(Json(name), "params." + name, parameters, whose);
    f.params[Eigen::Index(f.parameter_names.size())] = r.number(value, "params." + name);
    f.parameter_names.push_back(name);
  }
  const std::vector<std::string>& states = model->info().state_names;
  const Json& names = r.member(j, "", "state_names");
  if (!names.is_array() || names.size() != states.size())
    r.fail("state_names", "expected the " + std::to_string(states.size()) + " state names of " + f.model +
                              " (" + schema::choice_list(states) + ")");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string at = "state_names[" + std::to_string(i) + "]";
    const std::string name = r.text(names[i], at);
    if (name != states[i]) r.fail(at, echo_text(name) + " is not " + f.model + "'s state " + echo_text(states[i]));
    f.state_names.push_back(name);
  }
  const std::vector<std::string> types = {"fold", "period_doubling", "neimark_sacker"};
  const Json& branches = r.member(j, "", "branches");
  if (!branches.is_array() || branches.empty()) r.fail("branches", "expected a non-empty array");
  std::size_t drawn = 0;
  for (std::size_t b = 0; b < branches.size(); ++b) {
    const std::string at = "branches[" + std::to_string(b) + "].";
    BranchFileBranch branch;
    const double k = r.number(r.member(branches[b], at, "cycle_steps"), at + "cycle_steps");
    if (!(k >= 1 && k <= 64 && k == double(int(k)))) r.fail(at + "cycle_steps", "expected an integer in [1, 64]");
    branch.cycle_steps = int(k);
    branch.status = r.text(r.member(branches[b], at, "status"), at + "status");
    const Json& points = r.member(branches[b], at, "points");
    if (!points.is_array()) r.fail(at + "points", "expected an array");
    for (std::size_t i = 0; i < points.size(); ++i)
      branch.points.push_back(r.point(points[i], at + "points[" + std::to_string(i) + "].", names.size()));
    drawn += branch.points.size();
    const Json& bifs = r.member(branches[b], at, "bifurcations");
    if (!bifs.is_array()) r.fail(at + "bifurcations", "expected an array");
    for (std::size_t i = 0; i < bifs.size(); ++i) {
      const std::string bat = at + "bifurcations[" + std::to_string(i) + "].";
      branch.bifurcations.push_back({r.one_of(r.member(bifs[i], bat, "type"), bat + "type", types, "a bifurcation type"),
                                     r.point(bifs[i], bat, names.size())});
    }
    f.branches.push_back(std::move(branch));
  }
  if (drawn == 0)
    r.fail("branches", "no points to draw: every branch is empty (its status: " +
                           echo_text(f.branches.front().status) + ")");
  return f;
}

std::string branch_title(const BranchFile& f) {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (const BranchFileBranch& b : f.branches)
    for (const BranchFilePoint& p : b.points) {
      lo = any ? std::min(lo, p.parameter) : p.parameter;
      hi = any ? std::max(hi, p.parameter) : p.parameter;
      any = true;
    }
  std::string title = enhanced_literal(f.model);
  for (std::size_t i = 0; i < f.parameter_names.size(); ++i) {
    const std::string& name = f.parameter_names[i];
    title += ", " + symbol(name);
    title += name == f.parameter && any ? " from " + format_number(lo) + " to " + format_number(hi)
                                        : " = " + format_number(f.params[Eigen::Index(i)]);
  }
  return title;
}

std::string branch_parameter_label(const BranchFile& f) {
  return f.parameter_spec ? parameter_axis_label(*f.parameter_spec) : symbol(f.parameter);
}

std::string bifurcation_label(const std::string& type) {
  if (type == "period_doubling") return "PD";
  if (type == "fold") return "LP";
  if (type == "neimark_sacker") return "NS";
  return type;
}

}  // namespace gaitcycle::cli
