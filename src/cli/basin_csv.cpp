#include "basin_csv.hpp"

#include <cstdio>

#include "format.hpp"

namespace gaitcycle::cli {
namespace {

std::string axis_text(const ModelInfo& info, const BasinAxis& axis) {
  return info.state_names[axis.coordinate] + " " + format_number(axis.lo) + ":" +
         format_number(axis.hi) + ":" + std::to_string(axis.count);
}

}  // namespace

std::string exact_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string basin_description(const Problem& problem, const BasinSpec& spec,
                              const Eigen::VectorXd& fixed_point) {
  const ModelInfo& info = problem.model->info();
  // `key: value` lines, as `plot basin` reads them (model, params, fixed_point).
  std::string text = "# gaitcycle basin\n# model: " + info.name + "\n# params:";
  for (int j = 0; j < info.parameter_count(); ++j)
    text += (j ? ", " : " ") + info.parameters[j].name + " = " + exact_number(problem.params[j]);
  text += "\n# fixed_point: " + exact_number(fixed_point[spec.first.coordinate]) + ", " +
          exact_number(fixed_point[spec.second.coordinate]) + "\n# gait:";
  for (int i = 0; i < info.state_dim(); ++i)
    text += (i ? ", " : " ") + info.state_names[i] + " = " + exact_number(fixed_point[i]);
  text += "\n# grid: " + axis_text(info, spec.first) + " (varies fastest), " +
          axis_text(info, spec.second) + "; start states on the section";
  for (const auto& [coordinate, value] : spec.fixed)
    text += ", " + info.state_names[coordinate] + " = " + exact_number(value);
  text += ", the rest at the fixed point\n";
  const IntegratorOptions& o = problem.integrator;
  text += "# walks: at most " + std::to_string(spec.steps) +
          " steps; converged: max-norm distance to the fixed point < " +
          format_number(spec.tolerance) + "; integrator abs_tol " + format_number(o.abs_tol) +
          ", rel_tol " + format_number(o.rel_tol) + ", max_phase_time " +
          format_number(o.max_phase_time) + ", initial_dt " + format_number(o.initial_dt) +
          ", max_dt " + format_number(o.max_dt) + "\n";
  text += kPointsPrefix + std::to_string(spec.point_count()) + "\n";
  return text;
}

std::string shard_line(const BasinShard& shard) {
  return kShardPrefix + std::to_string(shard.index) + "/" + std::to_string(shard.count) + "\n";
}

std::string column_line(const ModelInfo& info, const BasinSpec& spec) {
  return info.state_names[spec.first.coordinate] + "," + info.state_names[spec.second.coordinate] +
         ",outcome,steps,distance\n";
}

void append_row(std::string& out, const BasinSpec& spec, long index, const BasinPoint& point) {
  char text[128];
  const int length = std::snprintf(
      text, sizeof text, "%.17g,%.17g,%s,%d,%.17g\n",
      spec.first.value(static_cast<int>(index % spec.first.count)),
      spec.second.value(static_cast<int>(index / spec.first.count)), to_string(point.outcome),
      point.steps, point.distance);
  out.append(text, length);
}

std::string interrupted_line(long written, long total) {
  return kInterruptedPrefix + std::to_string(written) + " of " + std::to_string(total) +
         " points\n";
}

}  // namespace gaitcycle::cli
