// SIGINT and SIGTERM end the long commands cleanly: the work finished is written as a
// complete, valid file marked incomplete ("interrupted": true in JSON, a final comment
// line in CSV), and the exit code is 130 (SIGINT) or 143 (SIGTERM).

#include <dirent.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_process.hpp"

namespace gaitcycle::testing {
namespace {

using namespace std::chrono_literals;

// A run that is still working when the signal comes: the continuation has 1e5 points of
// at most 1e-6 to take (tens of seconds), the search 10000 starts, the walk 1e5 steps.
const char* kLongBranch = R"({"model": "simplest",
  "guess": {"state": [0.2, 0.4, -0.2, -0.016], "period": 3.9},
  "continuation": {"param": "gamma", "from": 0.009, "to": 0.3, "max_step": 1e-6, "max_points": 100000}})";
const char* kLongSearch = R"({"model": "simplest", "search": {"starts": 10000}})";
const char* kLongWalk = R"({"model": "simplest", "guess": {"state": [0.2, 0.4, -0.2, -0.016]},
  "integrator": {"output_dt": 0.5}})";

std::string write(const std::string& name, const char* content) {
  const std::string path = temp_path(name);
  std::ofstream(path) << content;
  return path;
}

// Starts the command, lets it work for `delay`, sends `sig`; returns the exit code.
int interrupt_once(const std::vector<std::string>& args, std::chrono::milliseconds delay, int sig,
                   std::string* out, std::string* err) {
  const std::string out_file = temp_path("stdout"), err_file = temp_path("stderr");
  CliProcess process(args, out_file, err_file);
  EXPECT_TRUE(process.started());
  std::this_thread::sleep_for(delay);
  process.signal(sig);
  const int code = process.wait();
  *out = slurp(out_file);
  *err = slurp(err_file);
  std::remove(out_file.c_str());
  std::remove(err_file.c_str());
  return code;
}

// Interrupts the command once it has finished some work: the delay doubles from 0.3 s
// while the signal keeps arriving before the first unit of work (a loaded machine or a
// sanitizer build starts slower), so no sleep has to guess the machine's speed. The work
// finished grows with the delay and all of it is written after the signal, so the first
// delay is short.
// `started` tells from the output whether the work had begun (by default: the command did
// not say that nothing was finished).
int interrupt(const std::vector<std::string>& args, int sig, std::string* out = nullptr,
              std::string* err = nullptr,
              const std::function<bool(const std::string&, const std::string&)>& started = {}) {
  std::string out_text, err_text;
  int code = 0;
  for (auto delay = std::chrono::milliseconds(300); delay <= std::chrono::milliseconds(20000); delay *= 2) {
    code = interrupt_once(args, delay, sig, &out_text, &err_text);
    const bool begun = err_text.find("before anything was finished") == std::string::npos &&
                       out_text.find("after 0 of") == std::string::npos &&
                       (!started || started(out_text, err_text));
    if (begun) break;
  }
  if (out) *out = out_text;
  if (err) *err = err_text;
  return code;
}

std::string last_line(const std::string& text) {
  const auto end = text.find_last_not_of('\n');
  const auto begin = text.find_last_of('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

// Temporary output files left in the test's folder (".NAME.PID.XXXXXX.tmp").
int temporaries_of(const std::string& name) {
  int n = 0;
  DIR* dir = opendir(::testing::TempDir().c_str());
  if (!dir) return -1;
  while (const dirent* e = readdir(dir)) {
    const std::string f = e->d_name;
    n += f.rfind("." + name, 0) == 0 && f.size() > 4 && f.compare(f.size() - 4, 4, ".tmp") == 0;
  }
  closedir(dir);
  return n;
}

TEST(Interrupts, ContinueKeepsItsPointsInAValidJsonFile) {
  const std::string problem = write("branch.json", kLongBranch), out = temp_path("points.json");
  std::string stdout_text;
  const auto has_points = [&](const std::string&, const std::string&) {
    const auto j = nlohmann::json::parse(slurp(out), nullptr, false);
    return !j.is_discarded() && j["branches"][0]["points"].size() > 1;
  };
  EXPECT_EQ(interrupt({"continue", problem, "--out", out}, SIGINT, &stdout_text, nullptr, has_points), 130);
  const auto j = nlohmann::json::parse(slurp(out));
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_EQ(j["branches"][0]["status"], "interrupted");
  EXPECT_GT(j["branches"][0]["points"].size(), 1u);
  // Each point's feasibility was assessed as it was found, not left for the writing.
  for (const auto& point : j["branches"][0]["points"]) EXPECT_TRUE(point["feasibility"].is_object());
  EXPECT_NE(stdout_text.find("period-1 branch: interrupted: interrupted at gamma = "), std::string::npos)
      << stdout_text;
}

TEST(Interrupts, ContinueKeepsItsPointsInACsvFileEndingInAComment) {
  const std::string problem = write("branch.json", kLongBranch), out = temp_path("points.csv");
  const auto has_points = [&](const std::string&, const std::string&) { return lines(slurp(out)) > 3; };
  EXPECT_EQ(interrupt({"continue", problem, "--out", out}, SIGTERM, nullptr, nullptr, has_points), 143);
  const std::string csv = slurp(out);
  EXPECT_EQ(csv.rfind("branch,cycle_steps,gamma,", 0), 0u);
  EXPECT_EQ(last_line(csv).rfind("# interrupted (SIGTERM)", 0), 0u) << last_line(csv);
  EXPECT_GT(lines(csv), 3);
}

TEST(Interrupts, FindAllPrintsTheGaitsFoundMarked) {
  const std::string problem = write("search.json", kLongSearch);
  std::string out;
  EXPECT_EQ(interrupt({"find", problem, "--all", "--json"}, SIGINT, &out), 130);
  const auto j = nlohmann::json::parse(out);
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_TRUE(j["gaits"].is_array());
  EXPECT_NE(j["warm_start"]["message"].get<std::string>().find("interrupted: "), std::string::npos);
}

TEST(Interrupts, SimulateWritesTheStepsTaken) {
  const std::string problem = write("walk.json", kLongWalk), csv = temp_path("walk.csv"),
                    json = temp_path("walk_out.json");
  // A signal that beats the handler's installation (a slow start on a loaded machine) ends
  // the process with the same 128 + signal and writes nothing: only a walk that says it
  // was interrupted has begun and handled the signal.
  const auto handled = [](const std::string& out, const std::string&) {
    return out.find("interrupted after ") != std::string::npos;
  };
  EXPECT_EQ(interrupt({"simulate", problem, "--steps", "100000", "--out", csv}, SIGINT, nullptr,
                      nullptr, handled),
            130);
  const std::string text = slurp(csv);
  EXPECT_EQ(text.rfind("time,step,phase,theta_st", 0), 0u);
  EXPECT_EQ(last_line(text).rfind("# interrupted (SIGINT): interrupted after ", 0), 0u) << last_line(text);
  EXPECT_EQ(interrupt({"simulate", problem, "--steps", "100000", "--out", json}, SIGTERM, nullptr,
                      nullptr, handled),
            143);
  const auto j = nlohmann::json::parse(slurp(json));
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_GT(j["steps_completed"].get<int>(), 0);
  EXPECT_LT(j["steps_completed"].get<int>(), 100000);
  EXPECT_EQ(j["trajectory"]["rows"].back()[1].get<int>() + 1, j["steps_completed"].get<int>())
      << "the last row belongs to the last complete step";
}

// A signal once the result is being written (its temporary exists): the command stops
// writing, leaves no file and no temporary, and exits 130; never a part of the file. Should
// the writing finish before the signal lands, the file is whole, and the walk is made longer
// for another try: the writer's check of the stop flag must show within a few.
TEST(Interrupts, ASignalWhileWritingLeavesTheWholeFileOrNone) {
  const std::string problem = write("dense_walk.json", R"({"model": "simplest",
    "guess": {"state": [0.2, 0.4, -0.2, -0.016]}, "integrator": {"output_dt": 0.01}})");
  const std::string out = temp_path("written.json");
  const std::string name = out.substr(out.find_last_of('/') + 1);
  const auto exists = [&] { return std::ifstream(out).good(); };
  bool stopped_while_writing = false;
  for (int steps = 100; steps <= 1600 && !stopped_while_writing; steps *= 2) {
    std::remove(out.c_str());
    CliProcess process({"simulate", problem, "--steps", std::to_string(steps), "--out", out},
                       temp_path("stdout"), temp_path("stderr"));
    ASSERT_TRUE(process.started());
    // Until writing begins or is over (the bound only keeps a broken run from hanging).
    for (int poll = 0; poll < 1000000 && temporaries_of(name) == 0 && !exists(); ++poll)
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    process.signal(SIGINT);
    const int code = process.wait();
    EXPECT_EQ(temporaries_of(name), 0) << steps << " steps";
    if (code == 130) {
      EXPECT_FALSE(exists()) << "interrupted while writing, yet a file was left (" << steps << " steps)";
      stopped_while_writing = true;
      continue;
    }
    ASSERT_EQ(code, 0) << steps << " steps";
    const auto j = nlohmann::json::parse(slurp(out));
    EXPECT_EQ(j["steps_completed"].get<int>(), steps);
    EXPECT_FALSE(j.contains("interrupted"));
  }
  EXPECT_TRUE(stopped_while_writing) << "the signal never landed while the file was being written";
  std::remove(out.c_str());
}

TEST(Interrupts, ASecondSignalEndsAtOnceAndLeavesNoTemporary) {
  // About 150000 rows (20 MB of CSV) to write: the two signals land before, during and
  // after the write of the temporary; the second ends the process as SIGINT does (exit
  // status 128 + 2), and whatever it interrupted, no temporary is left behind.
  const std::string out = temp_path("twice.csv");
  for (int k = 0; k < 8; ++k) {
    CliProcess process({"simulate", problem("simplest.json"), "--steps", "2000", "--out", out},
                       temp_path("stdout"), temp_path("stderr"));
    std::this_thread::sleep_for(std::chrono::milliseconds(60 * k));
    process.signal(SIGINT);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    process.signal(SIGINT);
    const int code = process.wait();
    EXPECT_TRUE(code == 130 || code == 0) << code;
    EXPECT_EQ(temporaries_of(out.substr(out.find_last_of('/') + 1)), 0) << "after " << 60 * k << " ms";
  }
  std::remove(out.c_str());
}

}  // namespace
}  // namespace gaitcycle::testing
