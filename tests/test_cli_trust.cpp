// The command lines of the "gaits a user can trust" issue, end to end: each gives the
// right answer (or says why not), in the output format its --out asks for.

#include <cmath>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

nlohmann::json json_of(const CliRun& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

TEST(CliTrust, FlatFeetShortGaitEndsAtItsHeelStrikeNotTheScuff) {
  const auto j = json_of(run("find " + problem("table1_flat_long.json") +
                             " --set gamma=0.009 --set c=0.05 --set d=0.05 --state "
                             "0.24599,0.49198,-0.22614,-0.02119 --solver newton --json"));
  EXPECT_NEAR(j["period"].get<double>(), 3.134, 1e-3);
  EXPECT_FALSE(j["stable"].get<bool>());
}

TEST(CliTrust, FlatFeetSearchListsNoOverlappingGait) {
  const auto j = json_of(run("find " + problem("table1_flat_long.json") +
                             " --set gamma=0.005 --set beta=0 --set a=0 --set c=0.09 --set d=0.09 --all --json"));
  ASSERT_GE(j["gaits"].size(), 2u);
  for (const auto& g : j["gaits"]) {
    EXPECT_LT(g["fixed_point"][2].get<double>(), 0.0) << g.dump();
    EXPECT_GT(g["period"].get<double>(), 3.0) << "not the T = 2.24 non-gait";
    EXPECT_TRUE(g["feasibility"]["valid"].get<bool>()) << g.dump();
  }
}

TEST(CliTrust, StateWithoutPeriodTakesItsOwnStep) {
  // The state is next to the short gait (on the section); the file's period (3.9) is the
  // long gait's.
  const std::string args = "find " + problem("simplest.json") +
                           " --set gamma=0.0145 --state 0.22694,0.45388,-0.23430,-0.02293 --json";
  const auto own = json_of(run(args));
  EXPECT_NEAR(own["period"].get<double>(), 3.0764, 1e-4);
  EXPECT_FALSE(own.contains("note")) << own["note"];
  EXPECT_EQ(own["warm_start"]["origin"], "--state");
  // Asked for the long gait's period, it finds that gait and says it is far from the state.
  const auto asked = json_of(run(args + " --period 3.9"));
  EXPECT_NEAR(asked["period"].get<double>(), 3.9097, 1e-4);
  ASSERT_TRUE(asked.contains("note"));
  EXPECT_NE(asked["note"].get<std::string>().find("may not be the gait you meant"), std::string::npos);
  // Newton ignores periods and finds the short gait from that state too.
  const auto newton = json_of(run(args + " --solver newton"));
  EXPECT_NEAR(newton["period"].get<double>(), 3.0764, 1e-4);
  // --period is checked.
  const CliRun bad = run(args + " --period -1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--period"), std::string::npos) << bad.err;
}

TEST(CliTrust, HeavyLegSearchAnswersWithTheStableGait) {
  const auto j = json_of(run("find " + problem("compass_goswami.json") +
                             " --set gamma=0.0779 --set beta=1.9073 --set a=0.7129 --warm-start search --json"));
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_NEAR(j["period"].get<double>(), 1.558, 1e-3);
}

TEST(CliTrust, PeriodKGaitsFromTheDefaultProblemDownTheCascade) {
  // From the shipped guess (slope 0.009's long gait): period 2 at 0.016, 4 at 0.018 and 8
  // at 0.0183, each a gait of exactly that minimal period.
  struct Case {
    double gamma;
    int k;
  };
  for (const Case c : {Case{0.016, 2}, Case{0.018, 4}, Case{0.0183, 8}}) {
    const auto j = json_of(run("find " + problem("simplest.json") + " --set gamma=" +
                               std::to_string(c.gamma) + " --cycle-steps " + std::to_string(c.k) + " --json"));
    ASSERT_EQ(j["cycle_steps"], c.k);
    const auto& states = j["section_states"];
    ASSERT_EQ(states.size(), static_cast<std::size_t>(c.k));
    // Distinct section states: the minimal period is K (period-doubled orbits near their
    // birth are ~1e-3 apart; the fixed point itself is exact to ~1e-11).
    for (int a = 0; a < c.k; ++a)
      for (int b = a + 1; b < c.k; ++b)
        EXPECT_GT(std::abs(states[a][0].get<double>() - states[b][0].get<double>()), 1e-5)
            << "K " << c.k << " states " << a << ", " << b;
    ASSERT_TRUE(j.contains("note")) << "the route is reported";
    EXPECT_NE(j["note"].get<std::string>().find("doubling"), std::string::npos) << j["note"];
  }
}

TEST(CliTrust, PeriodKRouteDoesNotHingeOnTheLastBits) {
  // The slope 0.016 and its neighbours up to 3 ulps away: the direct 2-step Ipopt solve from
  // the slope-0.009 guess lands on the period-2 gait for some of them (-3 ulps did, before
  // that route needed Newton's confirmation; so did 0.016 itself with OpenBLAS), so each must
  // take the cascade route and give the same gait.
  const auto find_at = [](double gamma) {
    std::ostringstream set;
    set << std::setprecision(std::numeric_limits<double>::max_digits10) << gamma;
    return json_of(run("find " + problem("simplest.json") + " --set gamma=" + set.str() +
                       " --cycle-steps 2 --json"));
  };
  const auto reference = find_at(0.016);
  ASSERT_TRUE(reference.contains("note"));
  ASSERT_NE(reference["note"].get<std::string>().find("doubling"), std::string::npos) << reference["note"];
  for (int ulps : {-3, -2, -1, 1, 2, 3}) {
    double gamma = 0.016;
    for (int i = 0; i < std::abs(ulps); ++i) gamma = std::nextafter(gamma, ulps < 0 ? 0.0 : 1.0);
    const auto j = find_at(gamma);
    ASSERT_TRUE(j.contains("note")) << ulps << " ulps";
    EXPECT_NE(j["note"].get<std::string>().find("doubling"), std::string::npos)
        << ulps << " ulps: " << j["note"];
    // One gait: two solves of it agree to ~1e-7 (the 2-step fixed point's conditioning
    // times its ~1e-10 convergence); the slope's 3 ulps move it by ~1e-17.
    for (int s = 0; s < 2; ++s)
      for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(j["section_states"][s][i].get<double>(),
                    reference["section_states"][s][i].get<double>(), 1e-7)
            << ulps << " ulps, state " << s << ", coordinate " << i;
  }
}

TEST(CliTrust, OutExtensionDecidesTheFormat) {
  const std::string base = "continue " + problem("table2_point_slope.json") + " --to 0.0095";
  const std::string json_file = temp_path("branch.json"), csv_file = temp_path("branch.csv");
  const CliRun j = run(base + " --out " + json_file + " --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(json_file)), nlohmann::json::parse(j.out))
      << "the file holds the --json object";
  ASSERT_EQ(run(base + " --out " + csv_file).exit_code, 0);
  EXPECT_EQ(slurp(csv_file).rfind("branch,cycle_steps,gamma,theta_st", 0), 0u);
  const CliRun bad = run(base + " --out " + temp_path("branch.txt"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("must end in .json"), std::string::npos) << bad.err;
  // simulate too: the JSON file carries the trajectory.
  const std::string sim = temp_path("walk.json");
  ASSERT_EQ(run("simulate " + problem("simplest.json") + " --steps 2 --out " + sim).exit_code, 0);
  const auto walk = nlohmann::json::parse(slurp(sim));
  EXPECT_EQ(walk["steps_completed"], 2);
  EXPECT_EQ(walk["trajectory"]["columns"][3], "theta_st");
  EXPECT_GT(walk["trajectory"]["rows"].size(), 10u);
  for (const std::string& f : {json_file, csv_file, sim}) std::remove(f.c_str());
}

TEST(CliTrust, ContinuationWithTinyStepsRunsToTheEnd) {
  // Once a segfault: the branch's last point was held by reference across a reallocation.
  const CliRun r = run("continue " + problem("simplest.json") +
                       " --param gamma --from 0.009 --to 0.0092 --step 1e-5 --max-step 1e-5 --json");
  const auto j = json_of(r);
  EXPECT_EQ(j["branches"][0]["status"], "reached_end");
  EXPECT_GE(j["branches"][0]["points"].size(), 20u);
  EXPECT_TRUE(j["branches"][0]["points"][0]["feasibility"]["valid"].get<bool>());
}

TEST(CliTrust, HumanSummaryStatesThePhysicalValidity) {
  const CliRun r = run("find " + problem("simplest.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("physically valid: min normal force"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace gaitcycle::testing
