// The gaitcycle executable end to end: results on the shipped problems, and one clear
// error line with a non-zero exit for every kind of bad input.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <vector>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// One line on stderr naming the problem, nothing on stdout, the given exit code.
void expect_error(const std::string& args, int code, const std::string& part) {
  const CliRun r = run(args);
  EXPECT_EQ(r.exit_code, code) << args << "\n" << r.err;
  EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << args << "\n" << r.err;
  EXPECT_EQ(r.out, "") << args;
}

TEST(Cli, FindSimplestJson) {
  const CliRun r = run("find " + problem("simplest.json") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["model"], "simplest");
  EXPECT_EQ(j["params"]["gamma"], 0.009);
  EXPECT_NEAR(j["fixed_point"][0].get<double>(), 0.20031090049483, 1e-8);
  EXPECT_NEAR(j["fixed_point"][2].get<double>(), -0.19983247291764, 1e-8);
  EXPECT_EQ(j["eigenvalues"].size(), 4u);
  EXPECT_NEAR(j["eigenvalues"][0][0].get<double>(), -0.19, 0.005);
  EXPECT_NEAR(std::abs(j["eigenvalues"][0][1].get<double>()), 0.55, 0.01);
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_LT(j["max_abs_eigenvalue"].get<double>(), 1.0);
  EXPECT_LT(j["residual"].get<double>(), 1e-10);
  EXPECT_EQ(j["solver"]["name"], "ipopt");
  EXPECT_EQ(j["solver"]["status"], "converged");
  EXPECT_EQ(j["solver"]["ipopt_status"], "Solve_Succeeded");
  EXPECT_EQ(j["solver"]["segments"], 4);
  EXPECT_GT(j["period"].get<double>(), 3.8);
  // Which route answered is part of the result, not only of a failure's message.
  EXPECT_NE(j["solver"]["message"].get<std::string>().find("route: the square solve (Newton"),
            std::string::npos)
      << j["solver"]["message"];
}

TEST(Cli, NewtonAndIpoptAgree) {
  const CliRun a = run("find " + problem("simplest.json") + " --solver newton --json");
  const CliRun b = run("find " + problem("simplest.json") + " --solver ipopt --segments 16 --json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["solver"]["name"], "newton");
  EXPECT_EQ(jb["solver"]["segments"], 16);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(ja["fixed_point"][i].get<double>(), jb["fixed_point"][i].get<double>(), 1e-9);
}

TEST(Cli, FindAllWithoutAGuess) {
  const std::string file = temp_path("no_guess.json");
  std::ofstream(file) << R"({"model": "simplest", "params": {"gamma": 0.009}})";
  const CliRun r = run("find " + file + " --all --seed 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["gaits"].size(), 2u);
  EXPECT_LT(j["gaits"][0]["period"].get<double>(), j["gaits"][1]["period"].get<double>());
  EXPECT_FALSE(j["gaits"][0]["stable"].get<bool>());
  EXPECT_TRUE(j["gaits"][1]["stable"].get<bool>());
  EXPECT_NEAR(j["gaits"][1]["fixed_point"][0].get<double>(), 0.20031090049483, 1e-8);
  EXPECT_EQ(j["warm_start"]["name"], "search");
  EXPECT_EQ(j["warm_start"]["seed"], 3);
  EXPECT_GT(j["warm_start"]["seconds"].get<double>(), 0.0);
  // Without --all and without a guess: the search, and its most stable gait.
  const CliRun one = run("find " + file + " --json");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(nlohmann::json::parse(one.out)["stable"].get<bool>());
  // The paper's route.
  const CliRun ivp = run("find " + file + " --warm-start ivp --json");
  ASSERT_EQ(ivp.exit_code, 0) << ivp.err;
  EXPECT_EQ(nlohmann::json::parse(ivp.out)["warm_start"]["events"], 50);
  // Uphill: none, and why.
  const CliRun uphill = run("find " + file + " --all --set gamma=-0.01");
  EXPECT_EQ(uphill.exit_code, 1);
  EXPECT_EQ(uphill.out, "");
  EXPECT_NE(uphill.err.find("no gait: " + file + ": no passive gait exists at these parameters "
                            "(for the walkers: a level or uphill slope"),
            std::string::npos)
      << uphill.err;
}

TEST(Cli, ContinueFollowsTheCascade) {
  const std::string csv = temp_path("cascade.csv");
  const CliRun r = run("continue " + problem("simplest_cascade.json") + " --to 0.018 --out " + csv + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["branches"].size(), 3u);  // period 1, 2, 4 by slope 0.018
  EXPECT_EQ(j["branches"][0]["cycle_steps"], 1);
  EXPECT_EQ(j["branches"][1]["cycle_steps"], 2);
  EXPECT_EQ(j["branches"][2]["cycle_steps"], 4);
  const auto& pd = j["branches"][0]["bifurcations"][0];
  EXPECT_EQ(pd["type"], "period_doubling");
  EXPECT_NEAR(pd["parameter"].get<double>(), 0.0150884380, 1e-8);
  EXPECT_NEAR(pd["eigenvalues"][0][0].get<double>(), -1.0, 1e-6);
  EXPECT_NEAR(j["branches"][1]["bifurcations"][0]["parameter"].get<double>(), 0.0176693749, 1e-8);
  EXPECT_EQ(j["branches"][1]["points"][0]["step_periods"].size(), 2u);
  const std::string text = slurp(csv);
  EXPECT_EQ(text.rfind("branch,cycle_steps,gamma,theta_st,phi,theta_st_dot,phi_dot,period,"
                       "max_abs_multiplier,stable,mu0_re,mu0_im", 0), 0u);
}

TEST(Cli, ContinueTableTwoAndFlags) {
  const CliRun r = run("continue " + problem("table2_curved_radius.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("period-1 branch: reached_end: reached r = 0.15"), std::string::npos) << r.out;
  const CliRun flags = run("continue " + problem("simplest.json") +
                           " --param gamma --from 0.009 --to 0.01 --method natural --json");
  ASSERT_EQ(flags.exit_code, 0) << flags.err;
  EXPECT_EQ(nlohmann::json::parse(flags.out)["branches"][0]["points"].back()["parameter"], 0.01);
  expect_error("continue " + problem("simplest.json"), 2, "give --param, --from and --to");
  expect_error("continue " + problem("simplest.json") + " --param slope --from 0 --to 1", 2,
               "--param = \"slope\": must be one of gamma");
  expect_error("continue " + problem("simplest.json") + " --param gamma --from 0.009 --to 0.01 --method euler",
               2, "--method = \"euler\": must be one of arclength or natural");
}

TEST(Cli, NoGaitOnALevelOrUphillSlopeSaysWhatItMeansFirst) {
  // The guess's routes fail there too: what that means comes first, their internals after.
  const std::string file = problem("simplest.json");
  for (const char* slope : {"-0.01", "0"})
    for (const char* solver : {"ipopt", "newton"}) {
      const std::string args = std::string("find ") + file + " --set gamma=" + slope + " --solver " + solver;
      const CliRun r = run(args);
      EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
      EXPECT_EQ(lines(r.err), 1) << r.err;
      EXPECT_EQ(r.err.rfind("gaitcycle find: no gait: " + file +
                                ": no passive gait exists at these parameters (for the walkers: a "
                                "level or uphill slope, which supplies no energy)",
                            0),
                0u)
          << r.err;
      EXPECT_NE(r.err.find("; what the solvers said: " + std::string(solver) + " "), std::string::npos)
          << r.err;
    }
}

TEST(Cli, GuessOffTheSectionIsProjectedOntoItAndTheNoteSaysSo) {
  // phi = 0.5 is off the simplest walker's section (phi = 2 theta_st = 0.4 there).
  const std::string base = "find " + problem("simplest.json") + " --json --state ";
  const CliRun off = run(base + "0.2,0.5,-0.2,-0.016");
  ASSERT_EQ(off.exit_code, 0) << off.err;
  const auto j = nlohmann::json::parse(off.out);
  ASSERT_TRUE(j.contains("note")) << off.out;
  EXPECT_NE(j["note"].get<std::string>().find(
                "the guess (--state) is off the model's section: phi 0.5 projected to 0.4"),
            std::string::npos)
      << j["note"];
  EXPECT_NEAR(j["fixed_point"][0].get<double>(), 0.20031090049483, 1e-8);  // the long gait
  // The distance is from the projected guess: phi 0.4 against the gait's 0.40062.
  EXPECT_LT(j["warm_start"]["distance"].get<double>(), 0.01);
  // On the section: nothing to say.
  const CliRun on = run(base + "0.2,0.4,-0.2,-0.016");
  ASSERT_EQ(on.exit_code, 0) << on.err;
  EXPECT_FALSE(nlohmann::json::parse(on.out).contains("note")) << on.out;
}

TEST(Cli, PeriodKNoteHasALinePerRoute) {
  // At slope 0.018 from the default guess the direct 4-step solve and Newton fail; the
  // cascade reaches the period-4 gait (CliTrust.PeriodKGaitsFromTheDefaultProblemDownTheCascade).
  const CliRun r = run("find " + problem("simplest.json") + " --set gamma=0.018 --cycle-steps 4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t at = r.out.find("note: ");
  ASSERT_NE(at, std::string::npos) << r.out;
  std::istringstream note(r.out.substr(at));
  std::vector<std::string> rows;
  for (std::string line; std::getline(note, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 3u) << r.out;
  EXPECT_EQ(rows[0].rfind("note: the direct 4-step ipopt solve failed (", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("  Newton on the 4-step map: ", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("  so reached by hand: period-one gait at gamma = 0.009", 0), 0u) << rows[2];
}

TEST(Cli, ContinueSummaryPrintsItsNumbersToTenDecimals) {
  // The period doubling's multiplier is -1 to ~1e-10: with every digit it read
  // -1.0000000000779787. Every number of the summary has at most 10 decimals.
  const CliRun r = run("continue " + problem("simplest_cascade.json") + " --to 0.016");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("period_doubling at gamma = 0.01508843"), std::string::npos) << r.out;
  const std::regex long_decimals("[0-9]\\.[0-9]{11,}");
  EXPECT_FALSE(std::regex_search(r.out, long_decimals)) << r.out;
}

TEST(Cli, FindPeriodTwoGait) {
  const std::string file = temp_path("period2.json");
  std::ofstream(file) << R"({"model": "simplest", "params": {"gamma": 0.016},
                             "guess": {"state": [0.2405, 0.481, -0.2338, -0.0265], "period": 3.9}})";
  for (const char* solver : {"newton", "ipopt"}) {
    const CliRun r = run("find " + file + " --cycle-steps 2 --solver " + solver + " --json");
    ASSERT_EQ(r.exit_code, 0) << solver << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["cycle_steps"], 2);
    ASSERT_EQ(j["section_states"].size(), 2u);
    ASSERT_EQ(j["step_periods"].size(), 2u);
    EXPECT_GT(std::abs(j["section_states"][0][0].get<double>() - j["section_states"][1][0].get<double>()), 1e-3);
    EXPECT_NEAR(j["period"].get<double>(),
                j["step_periods"][0].get<double>() + j["step_periods"][1].get<double>(), 1e-9);
    EXPECT_TRUE(j["stable"].get<bool>()) << solver;  // the period-2 gait is stable at 0.016
  }
}

TEST(Cli, UnconvergedIpoptIsNoGait) {
  const std::string file = temp_path("one_iteration.json");
  std::ofstream(file) << R"({"model": "simplest", "guess": {"state": [0.24, 0.48, -0.24, -0.019],
                             "period": 4.6}, "ipopt": {"max_iter": 1}})";
  const CliRun r = run("find " + file + " --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("no gait: " + file + ": ipopt not_converged: Ipopt stopped: "
                       "Maximum_Iterations_Exceeded after 1 iterations, max |c| = "),
            std::string::npos)
      << r.err;
}

TEST(Cli, FindCompassHumanAndSetOverride) {
  CliRun r = run("find " + problem("compass_goswami.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("stable period-one gait"), std::string::npos) << r.out;
  // --set moves the gait: a smaller slope gives a slower, shorter step.
  r = run("find " + problem("compass_goswami.json") + " --set gamma=0.05 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["params"]["gamma"], 0.05);
}

TEST(Cli, SimulateWritesCsvAndEvents) {
  const std::string csv = temp_path("walk.csv");
  std::remove(csv.c_str());
  const CliRun r = run("simulate " + problem("simplest.json") + " --steps 3 --out " + csv + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["steps_completed"], 3);
  EXPECT_EQ(j["events"].size(), 3u);
  const std::string text = slurp(csv);
  EXPECT_EQ(text.rfind("time,step,phase,theta_st,phi,theta_st_dot,phi_dot\n", 0), 0u);
  // Without integrator.output_dt a row per accepted integrator step: how many is the
  // integrator's business (about 17 a step with DOP853 at 1e-10, 78 with Dormand-Prince 5),
  // so the rows are checked for what they hold: the start state at time 0, times that
  // never go back, steps 0..2 in order, and each step ending on its heel strike's state.
  std::vector<std::vector<double>> rows;
  {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::istringstream cells(line);
      std::string cell;
      while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
      ASSERT_EQ(row.size(), 7u) << line;
      rows.push_back(row);
    }
  }
  ASSERT_GE(rows.size(), 2u + 3u);  // the start, and at least a step and an event per step
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(rows.front()[3 + i], j["initial_state"][i].get<double>());
  EXPECT_EQ(rows.front()[0], 0.0);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_GE(rows[r][0], rows[r - 1][0]) << "row " << r;
    EXPECT_GE(rows[r][1], rows[r - 1][1]) << "row " << r;
  }
  for (int e = 0; e < 3; ++e) {  // the last row of step e is the state just before its event
    std::size_t last = 0;
    for (std::size_t r = 0; r < rows.size(); ++r)
      if (rows[r][1] == e) last = r;
    EXPECT_DOUBLE_EQ(rows[last][0], j["events"][e]["time"].get<double>());
    for (int i = 0; i < 4; ++i)
      EXPECT_EQ(rows[last][3 + i], j["events"][e]["x_minus"][i].get<double>()) << e;
  }
  // With integrator.output_dt the rows are that grid of phase time, the phase's start and
  // its event: ceil(T_s / dt) + 1 per step s, whatever steps the integrator takes.
  const std::string sampled = temp_path("sampled.json");
  std::ofstream(sampled) << R"({"model": "simplest", "params": {"gamma": 0.009},
                              "guess": {"state": [0.2, 0.4, -0.2, -0.015], "period": 3.9},
                              "integrator": {"output_dt": 0.01}})";
  const CliRun s = run("simulate " + sampled + " --steps 3 --out " + csv + " --json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto walk = nlohmann::json::parse(s.out);
  int expected = 0;
  for (const auto& period : walk["step_periods"])
    expected += static_cast<int>(std::ceil(period.get<double>() / 0.01)) + 1;
  EXPECT_EQ(lines(slurp(csv)), 1 + expected);
}

TEST(Cli, SimulatedFallIsAResultNotAnError) {
  const CliRun r = run("simulate " + problem("simplest.json") + " --state 0.2,0.4,-2,0 --steps 5");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("FALL after 0 complete steps: step 0: fell forward"), std::string::npos)
      << r.out;
}

TEST(Cli, BadInputGivesOneLineAndNonZeroExit) {
  const std::string bad = temp_path("bad.json");
  std::ofstream(bad) << "{\"model\": \"simplest\", ";
  const std::string unknown = temp_path("unknown.json");
  std::ofstream(unknown) << R"({"model": "hexapod"})";
  const std::string p = problem("simplest.json");
  expect_error("find /no/such/file.json", 2, "/no/such/file.json: cannot open this problem file (No such file or directory)");
  expect_error("find " + bad, 2, "malformed JSON");
  expect_error("find " + unknown, 2, "model = \"hexapod\": must be one of compass, curved, flat, kneed or simplest");
  expect_error("find " + p + " --set beta=1", 2, "--set beta = 1: must be a parameter of model simplest");
  expect_error("find " + p + " --set gamma=nan", 2, "--set gamma = \"nan\": must be a finite number");
  expect_error("find " + p + " --set gamma=abc", 2, "--set gamma = \"abc\": must be a finite number");
  expect_error("find " + p + " --set gamma=3", 2, "--set gamma = 3: must be a number in [-0.78");
  expect_error("find " + p + " --set gamma", 2, "must be NAME=VALUE");
  expect_error("find " + p + " --state 0.2,0.4", 2, "--state = \"0.2,0.4\": must be 4 comma-separated finite numbers");
  expect_error("find " + p + " --frobnicate", 2, "frobnicate");
  expect_error("find", 2, "problem");
  expect_error("simulate " + p + " --steps 0", 2, "--steps = 0: must be an integer in [1, 100000]");
  expect_error("find " + p + " --solver bvp4c", 2, "--solver = \"bvp4c\": must be one of ipopt or newton");
  expect_error("find " + p + " --warm-start magic", 2, "--warm-start = \"magic\": must be one of guess, ivp or search");
  expect_error("find " + p + " --all --warm-start ivp", 2, "--all finds every gait with --warm-start search");
  expect_error("find " + p + " --all --solver newton", 2, "polishes its candidates with ipopt");
  expect_error("find " + p + " --seed -5", 2, "--seed = -5: must be an integer in [0, 4294967295]");
  expect_error("find " + p + " --segments 0", 2, "--segments = 0: must be an integer in [1, 1000]");
  const std::string bad_option = temp_path("bad_option.json");
  std::ofstream(bad_option) << R"({"model": "simplest", "guess": {"state": [0.2, 0.4, -0.2, -0.016],
                                   "period": 3.9}, "ipopt": {"tolerance": 1e-9}})";
  expect_error("find " + bad_option, 2, ": ipopt.tolerance = 1e-09: must be an option and value Ipopt accepts");
  // Newton needs the guess to complete a step; multiple shooting does not (it may find a
  // real, verified gait from a guess that falls), but a standing start gives it nothing.
  expect_error("find " + p + " --solver newton --state 0.2,0.4,-2,0", 1,
               "no gait: " + p + ": newton guess_failed: the guess falls (its step does not complete): "
               "step 0: fell forward");
  const std::string standing = temp_path("standing.json");
  std::ofstream(standing) << R"({"model": "simplest", "guess": {"state": [0, 0, 0, 0], "period": 0.01}})";
  expect_error("find " + standing, 1, "no gait: " + standing + ": ipopt not_converged");
}

TEST(Cli, FailedOutputLeavesNoFile) {
  const CliRun r = run("simulate " + problem("simplest.json") + " --out /no/such/dir/walk.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out = \"/no/such/dir/walk.csv\": its folder \"/no/such/dir\" does not exist"),
            std::string::npos) << r.err;
}

TEST(Cli, ModelsListsParameters) {
  const CliRun r = run("models --json");
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 5u);
  EXPECT_EQ(j[0]["name"], "compass");
  EXPECT_EQ(j[0]["params"][1]["name"], "beta");
  EXPECT_EQ(j[1]["name"], "curved");
  EXPECT_EQ(j[1]["params"][3]["name"], "r");
  EXPECT_EQ(j[2]["name"], "flat");
  EXPECT_EQ(j[2]["phase_names"].size(), 2u);
  // Phases of their own size list their own states.
  EXPECT_EQ(j[3]["name"], "kneed");
  EXPECT_EQ(j[3]["state_names"].size(), 4u);
  ASSERT_EQ(j[3]["phase_state_names"].size(), 2u);
  EXPECT_EQ(j[3]["phase_state_names"][0].size(), 6u);
  EXPECT_EQ(j[3]["phase_state_names"][1].size(), 4u);
}

}  // namespace
}  // namespace gaitcycle::testing
