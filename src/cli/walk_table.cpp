#include "walk_table.hpp"

#include <cmath>

#include "gaitcycle/errors.hpp"

namespace gaitcycle::cli {

std::vector<std::pair<int, int>> angle_rate_pairs(const ModelInfo& info, const std::string& kind) {
  const std::vector<std::string>& names = info.state_names;
  std::vector<std::pair<int, int>> pairs;
  std::size_t rates = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].size() > 4 && names[i].compare(names[i].size() - 4, 4, "_dot") == 0) {
      ++rates;
      continue;
    }
    std::size_t j = 0;
    while (j < names.size() && names[j] != names[i] + "_dot") ++j;
    if (j == names.size())
      throw InvalidInput("plot " + kind + ": model '" + info.name + "': state '" + names[i] +
                         "' has no rate '" + names[i] + "_dot' (" + kind +
                         " draws states named q and q_dot)");
    pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
  }
  if (rates != pairs.size() || pairs.empty())
    throw InvalidInput("plot " + kind + ": model '" + info.name +
                       "': its states do not pair up as q and q_dot");
  return pairs;
}

void write_walk_sets(PlotTable& table, const ModelInfo& info, const WalkTrace& trace) {
  const int n = info.state_dim();
  std::vector<std::string> columns = {"time", "step", "phase"};
  for (const auto& s : info.state_names) columns.push_back(s);
  table.begin_set("walk (a curve per phase; the first row is the fixed point at time 0)", columns);
  for (std::size_t k = 0; k < trace.samples.size(); ++k) {
    const WalkSample& s = trace.samples[k];
    if (k > 0 && (s.step != trace.samples[k - 1].step || s.phase != trace.samples[k - 1].phase))
      table.break_curve();
    std::vector<double> row = {s.time, double(s.step), double(s.phase)};
    row.insert(row.end(), s.x.data(), s.x.data() + n);
    table.row(row);
  }
  columns = {"time", "step", "phase"};
  for (const auto& s : info.state_names) columns.push_back(s + "_minus");
  for (const auto& s : info.state_names) columns.push_back(s + "_plus");
  table.begin_set("events (the states just before and after each reset)", columns);
  for (const Event& e : trace.walk.events) {
    std::vector<double> row = {e.time, double(e.step), double(e.phase)};
    row.insert(row.end(), e.x_minus.data(), e.x_minus.data() + n);
    row.insert(row.end(), e.x_plus.data(), e.x_plus.data() + n);
    table.row(row);
  }
  if (trace.walk.events.empty()) {
    // gnuplot refuses an empty data set; a row of NaN draws nothing.
    table.row(std::vector<double>(static_cast<std::size_t>(3 + 2 * n), std::nan("")));
  }
}

}  // namespace gaitcycle::cli
