// What gaitcycle writes: --out files appear whole or not at all (a unique temporary in the
// target's folder, renamed over it), concurrent writers each leave a complete file, a
// user's own "<out>.partial" is never touched, and standard output holds only the result
// (Ipopt's console output goes to standard error).

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_process.hpp"

namespace gaitcycle::testing {
namespace {

using namespace std::chrono_literals;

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

std::string base_name(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

TEST(OutputFiles, AUsersPartialFileIsNeverTouched) {
  const std::string out = temp_path("walk.csv"), partial = out + ".partial";
  std::ofstream(partial) << "mine";
  ASSERT_EQ(run("simulate " + problem("simplest.json") + " --steps 2 --out " + out).exit_code, 0);
  EXPECT_EQ(slurp(partial), "mine");
  EXPECT_EQ(slurp(out).rfind("time,step,phase", 0), 0u);
  std::remove(partial.c_str());
}

TEST(OutputFiles, HaveTheModeAPlainOpenWouldGive) {
  const std::string out = temp_path("mode.json");
  ASSERT_EQ(run("simulate " + problem("simplest.json") + " --steps 1 --out " + out).exit_code, 0);
  struct stat st {};
  ASSERT_EQ(stat(out.c_str(), &st), 0);
  const mode_t mask = umask(0);
  umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

TEST(OutputFiles, ConcurrentWritersEachLeaveACompleteFile) {
  const std::string out = temp_path("shared.json");
  std::vector<std::unique_ptr<CliProcess>> writers;
  for (int i = 0; i < 4; ++i)
    writers.push_back(std::make_unique<CliProcess>(
        std::vector<std::string>{"simulate", problem("simplest.json"), "--steps", std::to_string(50 + i),
                                 "--out", out},
        temp_path("stdout" + std::to_string(i)), temp_path("stderr" + std::to_string(i))));
  for (auto& w : writers) EXPECT_EQ(w->wait(), 0);
  const auto j = nlohmann::json::parse(slurp(out));  // whole: one writer's, the last renamed
  EXPECT_GE(j["steps_completed"].get<int>(), 50);
  EXPECT_EQ(temporaries_of(base_name(out)), 0);
}

TEST(OutputFiles, TerminatedAtAnyMomentLeavesNoTemporaryAndNoHalfFile) {
  // About 150000 rows (20 MB of CSV): the signals land before, during and after the write.
  const std::string out = temp_path("big.csv");
  for (int k = 0; k < 8; ++k) {
    std::remove(out.c_str());
    CliProcess p({"simulate", problem("simplest.json"), "--steps", "2000", "--out", out}, temp_path("stdout"),
                 temp_path("stderr"));
    std::this_thread::sleep_for(std::chrono::milliseconds(60 * k));
    p.signal(SIGTERM);
    const int code = p.wait();
    EXPECT_TRUE(code == 143 || code == 0) << code;
    EXPECT_EQ(temporaries_of(base_name(out)), 0) << "after " << 60 * k << " ms";
    std::ifstream in(out);
    if (!in) continue;  // stopped before anything was written
    std::string line, last;
    int rows = 0;
    while (std::getline(in, line)) last = line, ++rows;
    EXPECT_TRUE(last.rfind("# interrupted (SIGTERM)", 0) == 0 || std::count(last.begin(), last.end(), ',') == 6)
        << "the file ends in a whole row or the interruption's comment: " << last;
  }
}

TEST(OutputFiles, APictureKilledWhileDrawnLeavesNoTemporary) {
  // plot is all or nothing: SIGTERM ends it at once, and before, while or after gnuplot
  // draws the animation from the data and script beside it, none of the three temporaries
  // stays behind.
  const std::string out = temp_path("walk.gif");
  const std::string stem = base_name(out).substr(0, base_name(out).size() - 4);
  for (int k = 0; k < 6; ++k) {
    CliProcess p({"plot", "walk", problem("simplest.json"), "--out", out}, temp_path("stdout"), temp_path("stderr"));
    std::this_thread::sleep_for(std::chrono::milliseconds(100 * k));
    p.signal(SIGTERM);
    const int code = p.wait();
    EXPECT_TRUE(code == 143 || code == 0) << code;
    for (const char* ext : {".gif", ".dat", ".gp"})
      EXPECT_EQ(temporaries_of(stem + ext), 0) << ext << " after " << 100 * k << " ms";
  }
  for (const char* ext : {".gif", ".dat", ".gp"}) std::remove((out.substr(0, out.size() - 4) + ext).c_str());
}

TEST(OutputFiles, IpoptConsoleOutputGoesToStandardError) {
  const std::string file = temp_path("verbose.json");
  std::ofstream(file) << R"({"model": "simplest", "guess": {"state": [0.2, 0.4, -0.2, -0.016], "period": 3.9},
                             "ipopt": {"print_level": 5}})";
  const CliRun r = run("find " + file + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NO_THROW(nlohmann::json::parse(r.out)) << r.out.substr(0, 500);
  EXPECT_NE(r.err.find("This is Ipopt version"), std::string::npos) << r.err.substr(0, 500);
  // Nothing on standard output when the run fails, even with Ipopt talking.
  const CliRun fail = run("find " + file + " --state 0,0,0,0 --period 0.01 --json");
  EXPECT_EQ(fail.exit_code, 1);
  EXPECT_EQ(fail.out, "");
}

}  // namespace
}  // namespace gaitcycle::testing
