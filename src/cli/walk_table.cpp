#include "walk_table.hpp"

#include <algorithm>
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

namespace {

// The section's coordinates in the states of phase k (whose own coordinates may differ,
// e.g. the kneed walker's shank while the knee is free): index into them, or -1. Phase
// K means the section itself (the state after the last reset).
std::vector<int> section_columns(const ModelInfo& info, int k) {
  const auto& names = k < info.phase_count() ? info.phase_names_of_state(k) : info.state_names;
  std::vector<int> index;
  for (const auto& s : info.state_names) {
    const auto it = std::find(names.begin(), names.end(), s);
    index.push_back(it == names.end() ? -1 : int(it - names.begin()));
  }
  return index;
}

void append(std::vector<double>& row, const double* x, const std::vector<int>& index) {
  for (int i : index) row.push_back(i < 0 ? std::nan("") : x[i]);
}

}  // namespace

void write_walk_sets(PlotTable& table, const ModelInfo& info, const WalkTrace& trace) {
  const int n = info.state_dim(), K = info.phase_count();
  std::vector<std::vector<int>> index;  // per phase, and the section after the last
  for (int k = 0; k <= K; ++k) index.push_back(section_columns(info, k));
  std::vector<std::string> columns = {"time", "step", "phase"};
  for (const auto& s : info.state_names) columns.push_back(s);
  table.begin_set("walk (a curve per phase; the first row is the fixed point at time 0)", columns);
  for (std::size_t k = 0; k < trace.samples.size(); ++k) {
    const WalkSample& s = trace.samples[k];
    if (k > 0 && (s.step != trace.samples[k - 1].step || s.phase != trace.samples[k - 1].phase))
      table.break_curve();
    std::vector<double> row = {s.time, double(s.step), double(s.phase)};
    // A phase's samples are its own states, but a phase's first one may be the previous
    // reset's output, a section state (the fixed point, for the first row).
    append(row, s.x.data(), index[int(s.x.size()) == info.phase_dim(s.phase) ? s.phase : K]);
    table.row(row);
  }
  columns = {"time", "step", "phase"};
  for (const auto& s : info.state_names) columns.push_back(s + "_minus");
  for (const auto& s : info.state_names) columns.push_back(s + "_plus");
  table.begin_set("events (the states just before and after each reset)", columns);
  for (const Event& e : trace.walk.events) {
    std::vector<double> row = {e.time, double(e.step), double(e.phase)};
    append(row, e.x_minus.data(), index[e.phase]);
    append(row, e.x_plus.data(), index[e.phase + 1]);
    table.row(row);
  }
  if (trace.walk.events.empty()) {
    // gnuplot refuses an empty data set; a row of NaN draws nothing.
    table.row(std::vector<double>(static_cast<std::size_t>(3 + 2 * n), std::nan("")));
  }
}

}  // namespace gaitcycle::cli
