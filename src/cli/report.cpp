#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "format.hpp"
#include "gaitcycle/gait_measures.hpp"
#include "gaitcycle/repeated_step_model.hpp"

namespace gaitcycle::cli {
namespace {

std::string fixed(double v, int digits = 12) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "% .*f", digits, v);
  return buffer;
}

std::string sci(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2e", v);
  return buffer;
}

std::string complex_text(const std::complex<double>& z) {
  char buffer[96];
  if (z.imag() == 0.0)
    std::snprintf(buffer, sizeof buffer, "% .10f", z.real());
  else
    std::snprintf(buffer, sizeof buffer, "% .10f %c %.10fi", z.real(), z.imag() < 0 ? '-' : '+',
                  std::abs(z.imag()));
  return buffer;
}

nlohmann::ordered_json vector_json(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

std::string params_text(const Problem& problem) {
  const auto& specs = problem.model->info().parameters;
  std::string text;
  for (std::size_t i = 0; i < specs.size(); ++i)
    text += (i ? ", " : "") + specs[i].name + " = " + format_number(problem.params[i]);
  return text;
}

void print_state(std::ostream& out, const Problem& problem, const Eigen::VectorXd& x) {
  const auto& names = problem.model->info().state_names;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    out << "  " << names[i] << std::string(14 - std::min<std::size_t>(13, names[i].size()), ' ')
        << fixed(x[i]) << "\n";
  }
}

}  // namespace

nlohmann::ordered_json params_json(const Problem& problem) {
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  const auto& specs = problem.model->info().parameters;
  for (std::size_t i = 0; i < specs.size(); ++i) params[specs[i].name] = problem.params[i];
  return params;
}

namespace {

// JSON has no infinity: an unbounded ratio (normal force <= 0) is null.
nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

nlohmann::ordered_json to_json(const Feasibility& f) {
  if (!f.available) return nullptr;
  return {{"min_normal_force", finite_or_null(f.min_normal_force)},
          {"max_friction_ratio", finite_or_null(f.max_friction_ratio)},
          {"heel_strike_impulse_ratio", finite_or_null(f.heel_strike_impulse_ratio)},
          {"heel_strike_impulse_normal", finite_or_null(f.heel_strike_impulse_normal)},
          {"trailing_foot_normal_velocity", finite_or_null(f.trailing_foot_normal_velocity)},
          {"min_swing_foot_height", f.min_swing_foot_height},
          {"scuff_duration", f.scuff_duration},
          {"valid", f.valid},
          {"message", f.message}};
}

std::string feasibility_line(const Feasibility& f) {
  if (!f.available) return "";
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "min normal force %.4g weights, friction needed %.4g, heel-strike impulse ratio "
                "%.4g (normal %.4g), trailing foot lifts at %.4g, swing foot lowest %.4g (below "
                "the slope for %.4g)",
                f.min_normal_force, f.max_friction_ratio, f.heel_strike_impulse_ratio,
                f.heel_strike_impulse_normal, f.trailing_foot_normal_velocity,
                f.min_swing_foot_height, f.scuff_duration);
  return std::string(f.valid ? "physically valid: " : "NOT physically valid (" + f.message + "): ") +
         buffer;
}

// Per cycle for a period-K gait, as the period line says.
std::string measures_line(const GaitMeasures& m, int steps) {
  if (!m.available) return "";
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "step length %.4g%s, speed %.4g (Froude %.4g), cost of transport %.4g (gravity "
                "supplies %.4g)",
                m.step_length, steps > 1 ? (" (all " + std::to_string(steps) + " steps)").c_str() : "",
                m.speed, m.froude_number, m.cost_of_transport, m.gravity_cost_of_transport);
  return buffer;
}

}  // namespace

nlohmann::ordered_json feasibility_json(const HybridModel& model, const Eigen::VectorXd& x,
                                        double period, const Eigen::VectorXd& p,
                                        const IntegratorOptions& integrator) {
  return to_json(assess_feasibility(model, x, p, period, integrator));
}

nlohmann::ordered_json feasibility_json(const Feasibility& feasibility) { return to_json(feasibility); }

nlohmann::ordered_json complex_pairs_json(const Eigen::VectorXcd& values) {
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < values.size(); ++i)
    pairs.push_back({values[i].real(), values[i].imag()});
  return pairs;
}

nlohmann::ordered_json complex_columns_json(const Eigen::MatrixXcd& vectors) {
  nlohmann::ordered_json columns = nlohmann::ordered_json::array();
  for (Eigen::Index c = 0; c < vectors.cols(); ++c) columns.push_back(complex_pairs_json(vectors.col(c)));
  return columns;
}

nlohmann::ordered_json measures_json(const HybridModel& model, const Eigen::VectorXd& x,
                                     double period, const Eigen::VectorXd& p,
                                     const IntegratorOptions& integrator) {
  return measures_json(measure_gait(model, x, p, period, integrator));
}

nlohmann::ordered_json measures_json(const GaitMeasures& m) {
  return {{"step_length", finite_or_null(m.step_length)},
          {"speed", finite_or_null(m.speed)},
          {"froude_number", finite_or_null(m.froude_number)},
          {"cost_of_transport", finite_or_null(m.cost_of_transport)},
          {"gravity_cost_of_transport", finite_or_null(m.gravity_cost_of_transport)}};
}

nlohmann::ordered_json gait_json(const Problem& problem, const FoundGait& fp,
                                 const Stability& stability) {
  const ModelInfo& info = problem.model->info();
  nlohmann::ordered_json solver = {{"name", fp.solver},
                                   {"status", fp.status},
                                   {"message", fp.message},
                                   {"iterations", fp.iterations},
                                   {"seconds", fp.seconds}};
  solver.update(fp.solver_details);
  nlohmann::ordered_json j = {
      {"model", info.name},
      {"params", params_json(problem)},
      {"state_names", info.state_names},
      {"fixed_point", vector_json(fp.x)},
      {"period", fp.period},
  };
  j.update(measures_json(*problem.model, fp.x, fp.period, problem.params, problem.integrator));
  j.update(nlohmann::ordered_json{
      {"eigenvalues", complex_pairs_json(stability.multipliers)},
      {"eigenvectors", complex_columns_json(stability.eigenvectors)},
      {"section_eigenvalues", complex_pairs_json(stability.section_multipliers)},
      {"max_abs_eigenvalue", stability.max_abs_multiplier},
      {"stable", stability.stable},
      {"residual", fp.residual},
      {"feasibility", feasibility_json(*problem.model, fp.x, fp.period, problem.params,
                                        problem.integrator)},
      {"solver", solver},
      {"integrator",
       {{"abs_tol", problem.integrator.abs_tol}, {"rel_tol", problem.integrator.rel_tol}}},
  });
  if (!fp.phase_durations.empty()) j["phase_durations"] = fp.phase_durations;
  return j;
}

void print_gait(std::ostream& out, const Problem& problem, const FoundGait& fp,
                const Stability& stability) {
  const auto* cycle = dynamic_cast<const RepeatedStepModel*>(problem.model.get());
  const int steps = cycle ? cycle->steps() : 1;
  out << (cycle ? cycle->base().info().name : problem.model->info().name) << " ("
      << params_text(problem) << ")\n";
  out << (stability.stable ? "stable" : "unstable") << " period-"
      << (steps == 1 ? std::string("one") : std::to_string(steps)) << " gait, period "
      << fixed(fp.period, 10) << (steps > 1 ? " (all " + std::to_string(steps) + " steps)" : "")
      << "\n";
  out << "fixed point (just after heel strike):\n";
  print_state(out, problem, fp.x);
  out << "multipliers of the step map (by modulus):\n";
  for (Eigen::Index i = 0; i < stability.multipliers.size(); ++i) {
    const std::complex<double> z = stability.multipliers[i];
    // Structural zeros come out at rounding level (|z| ~ 1e-15); show them as zeros.
    out << "  " << (std::abs(z) < 1e-9 ? std::string(" 0") : complex_text(z))
        << "   |.| = " << fixed(std::abs(z), 6) << "\n";
  }
  out << "max |multiplier| on the section: " << fixed(stability.max_abs_multiplier, 6) << "\n";
  const std::string physics = feasibility_line(
      assess_feasibility(*problem.model, fp.x, problem.params, fp.period, problem.integrator));
  if (!physics.empty()) out << physics << "\n";
  const std::string measures = measures_line(
      measure_gait(*problem.model, fp.x, problem.params, fp.period, problem.integrator), steps);
  if (!measures.empty()) out << measures << "\n";
  out << fp.solver << ": " << fp.iterations << " iterations, " << fixed(fp.seconds * 1e3, 2)
      << " ms; event simulation check: max |P(x) - x| = " << sci(fp.residual) << "\n";
  // Which of Ipopt's routes answered (shooting.hpp, anchor_to_guess).
  const std::string route_mark = "; route: ";
  const auto route = fp.message.find(route_mark);
  if (route != std::string::npos)
    out << fp.solver << " route: " << fp.message.substr(route + route_mark.size()) << "\n";
}

nlohmann::ordered_json search_json(const Problem& problem, const SearchResult& search) {
  const SearchOptions& o = problem.search;
  return {{"algorithm", to_string(o.algorithm)},
          {"seed", o.seed},
          {"starts", o.starts},
          {"local_searches", search.local_searches},
          {"step_evaluations", search.map_evaluations},
          {"falls", search.falls},
          {"candidates", search.candidates},
          {"polished", search.polished},
          {"polish_failures", search.polish_failures},
          {"duplicates", search.duplicates},
          {"seconds", search.seconds},
          {"message", search.message}};
}

nlohmann::ordered_json gaits_json(const Problem& problem, const SearchResult& search,
                                  const nlohmann::ordered_json& warm_start) {
  nlohmann::ordered_json gaits = nlohmann::ordered_json::array();
  for (const Gait& g : search.gaits) {
    nlohmann::ordered_json gait = {{"fixed_point", vector_json(g.x)}, {"period", g.period}};
    gait.update(measures_json(*problem.model, g.x, g.period, problem.params, problem.integrator));
    gait.update(nlohmann::ordered_json{
        {"phase_durations", g.phase_durations},
        {"eigenvalues", complex_pairs_json(g.stability.multipliers)},
        {"eigenvectors", complex_columns_json(g.stability.eigenvectors)},
        {"section_eigenvalues", complex_pairs_json(g.stability.section_multipliers)},
        {"max_abs_eigenvalue", g.stability.max_abs_multiplier},
        {"stable", g.stability.stable},
        {"residual", g.residual},
        {"feasibility", feasibility_json(*problem.model, g.x, g.period, problem.params,
                                         problem.integrator)}});
    gaits.push_back(std::move(gait));
  }
  nlohmann::ordered_json j = {{"model", problem.model->info().name},
                              {"params", params_json(problem)},
                              {"state_names", problem.model->info().state_names},
                              {"gaits", gaits},
                              {"warm_start", warm_start}};
  if (search.interrupted) j["interrupted"] = true;
  if (search.time_limit_reached) j["time_limit_reached"] = true;
  return j;
}

void print_gaits(std::ostream& out, const Problem& problem, const SearchResult& search) {
  out << problem.model->info().name << " (" << params_text(problem) << ")\n";
  out << search.gaits.size() << " period-one gait(s), by period:\n";
  const auto& names = problem.model->info().state_names;
  out << "  period        ";
  for (const auto& n : names) out << n << std::string(n.size() < 15 ? 15 - n.size() : 1, ' ');
  out << "step     speed     max|mult|  stable\n";
  for (const Gait& g : search.gaits) {
    out << "  " << fixed(g.period, 8);
    for (Eigen::Index i = 0; i < g.x.size(); ++i) out << " " << fixed(g.x[i], 10);
    const GaitMeasures m = measure_gait(*problem.model, g.x, problem.params, g.period, problem.integrator);
    out << " " << fixed(m.step_length, 6) << " " << fixed(m.speed, 6);
    out << "  " << fixed(g.stability.max_abs_multiplier, 5) << "  "
        << (g.stability.stable ? "yes" : "no") << "\n";
  }
  out << "search: " << to_string(problem.search.algorithm) << ", seed " << problem.search.seed
      << ", " << fixed(search.seconds, 3) << " s; " << search.message << "\n";
}

nlohmann::ordered_json walk_json(const Problem& problem, const Eigen::VectorXd& x0, const WalkResult& walk) {
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const Event& e : walk.events)
    events.push_back({{"step", e.step},
                      {"phase", e.phase},
                      {"time", e.time},
                      {"x_minus", vector_json(e.x_minus)},
                      {"x_plus", vector_json(e.x_plus)}});
  nlohmann::ordered_json j = {
      {"model", problem.model->info().name},
      {"params", params_json(problem)},
      {"state_names", problem.model->info().state_names},
      {"initial_state", vector_json(x0)},
      {"status", to_string(walk.status)},
      {"message", walk.message},
      {"steps_completed", walk.steps_completed},
      {"time", walk.time},
      {"final_state", vector_json(walk.x_end)},
      {"step_periods", walk.step_periods},
      {"events", events},
  };
  if (walk.interrupted) j["interrupted"] = true;
  return j;
}

void print_walk(std::ostream& out, const Problem& problem, const Eigen::VectorXd& x0,
                const WalkResult& walk) {
  out << problem.model->info().name << " (" << params_text(problem) << ")\n";
  out << "initial state:\n";
  print_state(out, problem, x0);
  out << "events (time, pre-impact state -> post-impact state):\n";
  for (const Event& e : walk.events) {
    out << "  step " << e.step << " phase " << e.phase << "  t = " << fixed(e.time, 8) << "\n     ";
    for (Eigen::Index i = 0; i < e.x_minus.size(); ++i) out << " " << fixed(e.x_minus[i], 8);
    out << "\n  -> ";
    for (Eigen::Index i = 0; i < e.x_plus.size(); ++i) out << " " << fixed(e.x_plus[i], 8);
    out << "\n";
  }
  if (walk.interrupted)
    out << walk.message << " (" << fixed(walk.time, 8) << " time units)\n";
  else if (walk.completed())
    out << "walked " << walk.steps_completed << " steps in " << fixed(walk.time, 8)
        << " time units\n";
  else
    out << "FALL after " << walk.steps_completed << " complete steps: " << walk.message
        << " (" << to_string(walk.status) << ")\n";
}

}  // namespace gaitcycle::cli
