// `simulate --gait` walks from the gait `find` reports, and `--output-dt` samples the
// trajectory it writes on a regular grid.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace gaitcycle::testing {
namespace {

using Json = nlohmann::json;

Eigen::VectorXd vector_of(const Json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return v;
}

TEST(SimulateGait, WalksFromTheFoundFixedPoint) {
  const CliRun f = run("find " + problem("simplest.json") + " --json");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const Json found = Json::parse(f.out);
  const CliRun r = run("simulate " + problem("simplest.json") + " --gait --steps 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json walk = Json::parse(r.out);
  const Eigen::VectorXd x = vector_of(found["fixed_point"]);
  EXPECT_EQ(vector_of(walk["initial_state"]), x);
  // A fixed point: one step returns to it, to the find's residual (~1e-12).
  EXPECT_LE((vector_of(walk["final_state"]) - x).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_NEAR(walk["step_periods"][0].get<double>(), found["period"].get<double>(), 1e-10);
}

TEST(SimulateGait, NoGaitIsExitOne) {
  // Uphill: no passive gait; find says so, and so does simulate --gait, writing nothing.
  const std::string out = temp_path("walk.csv");
  const CliRun r = run("simulate " + problem("simplest.json") + " --set gamma=-0.01 --gait --out " + out);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("gaitcycle simulate: no gait: "), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out), "");
}

TEST(SimulateOutputDt, RowsAtThatSpacing) {
  const std::string out = temp_path("walk.csv");
  const double dt = 0.05;
  const CliRun r = run("simulate " + problem("simplest.json") + " --steps 2 --output-dt 0.05 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(slurp(out));
  std::string line;
  std::getline(csv, line);  // header
  std::vector<double> time;
  std::vector<int> step;
  while (std::getline(csv, line)) {
    double t = 0;
    int s = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%d", &t, &s), 2) << line;
    time.push_back(t);
    step.push_back(s);
  }
  // Each phase: its start, then every dt of phase time, then its end (closer than dt).
  int spaced = 0;
  for (std::size_t i = 1; i < time.size(); ++i) {
    const double gap = time[i] - time[i - 1];
    const bool phase_end = i + 1 == time.size() || step[i + 1] != step[i];
    if (step[i] != step[i - 1]) continue;  // the next phase's start: the same instant
    if (phase_end) {
      EXPECT_LE(gap, dt * (1 + 1e-12)) << "row " << i;
    } else {
      // Times are absolute: the grid of each phase is offset by its start (rounding ~1e-15).
      EXPECT_NEAR(gap, dt, 1e-12) << "row " << i;
      ++spaced;
    }
  }
  EXPECT_GT(spaced, 100);  // two steps of ~3.9 time units
}

TEST(SimulateOutputDt, InvalidValuesAreRefused) {
  const std::string out = temp_path("walk.csv");
  for (const char* value : {"-1", "1e-12", "x"}) {
    const CliRun r = run("simulate " + problem("simplest.json") + " --output-dt " + value + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << value;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--output-dt"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(out), "");
  }
  const CliRun r = run("simulate " + problem("simplest.json") + " --output-dt 0.1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--output-dt = 0.1: samples the trajectory that --out writes"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace gaitcycle::testing
