// The basin on the command line: the CSV file and the summary, shards merged byte for byte
// into the single run's file, the merge's refusals, one-line errors for bad flags, and
// SIGINT / SIGTERM leaving the finished prefix with exit 130 / 143, streamed from the first
// block on (also for the largest grid, in the memory of a block).

#include <dirent.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_runner.hpp"
#include "gaitcycle/basin.hpp"

namespace gaitcycle::testing {
namespace {

const std::string kSlice = " --grid theta_st=0.15:0.25:24 --grid theta_st_dot=-0.30:-0.10:20";

std::string basin_args(const std::string& out, const std::string& more = "") {
  return "basin " + problem("simplest.json") + kSlice + " --quiet --out " + out + more;
}

std::vector<std::string> file_lines(const std::string& path) {
  std::vector<std::string> lines;
  std::istringstream in(slurp(path));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

const std::string kColumns = "theta_st,theta_st_dot,outcome,steps,distance";

// Index of the first row: after the comment lines, `# points: M` last, and the columns.
std::size_t first_row(const std::vector<std::string>& lines, long points) {
  std::size_t k = 0;
  while (k < lines.size() && lines[k].rfind("#", 0) == 0) ++k;
  EXPECT_GE(k, 2u);
  EXPECT_LT(k, lines.size());
  if (k < 1 || k >= lines.size()) return lines.size();
  EXPECT_EQ(lines[0], "# gaitcycle basin");
  EXPECT_EQ(lines[k - 1], "# points: " + std::to_string(points));
  EXPECT_EQ(lines[k], kColumns);
  return k + 1;
}

TEST(BasinCli, WritesTheGridInOrderAndSummarises) {
  const std::string out = temp_path("basin.csv");
  const CliRun r = run(basin_args(out, " --json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // --quiet
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"], 480);
  EXPECT_EQ(j["computed"], 480);
  EXPECT_FALSE(j["interrupted"].get<bool>());
  long sum = 0;
  for (const auto& [name, count] : j["counts"].items()) sum += count.get<long>();
  EXPECT_EQ(sum, 480);
  EXPECT_DOUBLE_EQ(j["converged_fraction"].get<double>(), j["counts"]["converged"].get<double>() / 480);
  EXPECT_NEAR(j["fixed_point"][0].get<double>(), 0.20031090049483, 1e-8);
  EXPECT_GT(j["points_per_second"].get<double>(), 0.0);

  const std::vector<std::string> lines = file_lines(out);
  const std::size_t row = first_row(lines, 480);
  ASSERT_EQ(lines.size(), row + 480u);
  EXPECT_NE(std::find(lines.begin(), lines.end(),
                      "# model: simplest"), lines.end());
  EXPECT_NE(std::find(lines.begin(), lines.end(),
                      "# params: gamma = 0.0089999999999999993"), lines.end());
  EXPECT_EQ(lines[row].rfind("0.14999999999999999,-0.29999999999999999,", 0), 0u) << lines[row];
  // The second row: the first axis moved on, the second did not.
  const BasinAxis first{0, 0.15, 0.25, 24};
  char expected[64];
  std::snprintf(expected, sizeof expected, "%.17g,-0.29999999999999999,", first.value(1));
  EXPECT_EQ(lines[row + 1].rfind(expected, 0), 0u) << lines[row + 1];
  EXPECT_EQ(lines.back().rfind("0.25,-0.10000000000000001,", 0), 0u) << lines.back();
  std::remove(out.c_str());
}

TEST(BasinCli, ShardsMergedEqualTheSingleRunByteForByte) {
  const std::string whole = temp_path("whole.csv"), two = temp_path("two.csv"),
                    merged = temp_path("merged.csv");
  ASSERT_EQ(run(basin_args(whole, " --threads 1")).exit_code, 0);
  ASSERT_EQ(run(basin_args(two, " --threads 2")).exit_code, 0);
  EXPECT_EQ(slurp(whole), slurp(two));  // 1 and 2 threads
  std::vector<std::string> parts;
  for (int s = 0; s < 3; ++s) {
    parts.push_back(temp_path("part" + std::to_string(s) + ".csv"));
    const CliRun r = run(basin_args(parts.back(), " --threads 2 --shard " + std::to_string(s) + "/3"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const CliRun m = run("basin-merge " + parts[2] + " " + parts[0] + " " + parts[1] + " --out " + merged);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(m.out, "");
  const std::string a = slurp(whole), b = slurp(merged);
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "merged file differs from the single run";
  for (const std::string& path : {whole, two, merged}) std::remove(path.c_str());
  for (const std::string& path : parts) std::remove(path.c_str());
}

TEST(BasinCli, MergeRefusesIncompleteOrForeignParts) {
  const std::string p0 = temp_path("p0.csv"), p1 = temp_path("p1.csv"),
                    other = temp_path("other.csv"), merged = temp_path("merged.csv");
  ASSERT_EQ(run(basin_args(p0, " --shard 0/2")).exit_code, 0);
  ASSERT_EQ(run(basin_args(p1, " --shard 1/2")).exit_code, 0);
  ASSERT_EQ(run(basin_args(other, " --shard 1/2 --steps 20")).exit_code, 0);
  auto expect_merge_error = [&](const std::string& parts, const std::string& part) {
    const CliRun r = run("basin-merge " + parts + " --out " + merged);
    EXPECT_EQ(r.exit_code, 2) << parts << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_FALSE(std::ifstream(merged).good()) << "no merged file after an error";
  };
  expect_merge_error(p0, "1 parts given");
  expect_merge_error(p0 + " " + p0, "shard 0 is also");
  expect_merge_error(p0 + " " + other, "describes another run");
  // A part cut short by an interrupt.
  const std::string cut = temp_path("cut.csv");
  std::vector<std::string> lines = file_lines(p1);
  {
    std::ofstream f(cut);
    for (std::size_t k = 0; k + 3 < lines.size(); ++k) f << lines[k] << "\n";
    f << "# interrupted: 5 of 240 points\n";
  }
  expect_merge_error(p0 + " " + cut, "(interrupted: 5 of 240 points): rerun that shard");
  expect_merge_error(p0 + " " + temp_path("missing.csv"), "missing.csv: cannot open this basin part (CSV)");
  for (const std::string& path : {p0, p1, other, cut}) std::remove(path.c_str());
}

// Real parts, corrupted one way at a time: each is refused naming the part and the line,
// and no merged file appears (test_bad_inputs.cpp holds one row per kind of damage).
TEST(BasinCli, MergeRefusesCorruptRowsNamingFileAndLine) {
  const std::string p0 = temp_path("c0.csv"), p1 = temp_path("c1.csv"), bad = temp_path("bad.csv"),
                    merged = temp_path("merged.csv");
  ASSERT_EQ(run(basin_args(p0, " --shard 0/2")).exit_code, 0);
  ASSERT_EQ(run(basin_args(p1, " --shard 1/2")).exit_code, 0);
  const std::string text = slurp(p1);
  const std::vector<std::string> rows = file_lines(p1);
  // 0-based index of the first row (its line is row + 1): after `# shard: 1/2` and the columns.
  const std::size_t row = std::find(rows.begin(), rows.end(), kColumns) - rows.begin() + 1;
  ASSERT_LT(row, rows.size());
  auto expect_refused = [&](const std::string& content, const std::string& part) {
    std::ofstream(bad, std::ios::binary) << content;
    const CliRun r = run("basin-merge " + p0 + " " + bad + " --out " + merged);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("gaitcycle: error: basin-merge part '" + bad + "': line ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
    EXPECT_FALSE(std::ifstream(merged).good()) << "no merged file after " << part;
  };
  auto with_row = [&](std::size_t k, const std::string& replacement) {
    std::string out;
    for (std::size_t i = 0; i < rows.size(); ++i) out += (i == row + k ? replacement : rows[i]) + "\n";
    return out;
  };
  const std::string last_line = std::to_string(rows.size());
  expect_refused(text.substr(0, text.size() - 4), "line " + last_line + ": row ");  // torn
  expect_refused(text.substr(0, text.size() - 4), "has no line end: the file was cut short");
  expect_refused(with_row(3, "garbage"), "line " + std::to_string(row + 4) + ": row \"garbage\": 1 field(s)");
  expect_refused(with_row(3, ""), "line " + std::to_string(row + 4) + ": row \"\": 1 field(s)");
  std::string nan_x = rows[row + 5];
  nan_x.replace(0, nan_x.find(','), "nan");
  expect_refused(with_row(5, nan_x), "line " + std::to_string(row + 6) + ": row \"nan,");
  expect_refused(with_row(5, nan_x), "not grid point 11: accepted: theta_st ");  // shard 1's 6th point
  expect_refused(with_row(0, rows[row + 1]), "not grid point 1:");  // a row repeated
  const CliRun intact = run("basin-merge " + p0 + " " + p1 + " --out " + merged);
  EXPECT_EQ(intact.exit_code, 0) << intact.err;
  for (const std::string& path : {p0, p1, bad, merged}) std::remove(path.c_str());
}

TEST(BasinCli, BadFlagsAreOneLineAndExitTwo) {
  const std::string out = temp_path("bad.csv");
  const std::string base = "basin " + problem("simplest.json") + " --out " + out;
  const std::string grid2 = " --grid theta_st_dot=-0.3:-0.1:10";
  auto expect_error = [&](const std::string& args, const std::string& part) {
    const CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_FALSE(std::ifstream(out).good()) << args << ": no file after an error";
  };
  expect_error(base + " --grid theta_st=0.1:0.2:10",
               "--grid: given 1 time(s): must be given exactly twice");
  expect_error(base + " --grid phi=0.1:0.5:10" + grid2,
               "--grid = \"phi=0.1:0.5:10\": phi is fixed by the section");
  expect_error(base + " --grid knee=0.1:0.5:10" + grid2,
               "--grid = \"knee=0.1:0.5:10\": NAME must be a free state coordinate of simplest: "
               "theta_st, theta_st_dot or phi_dot");
  expect_error(base + " --grid theta_st=0.3:0.1:10" + grid2,
               "--grid theta_st HI = 0.1: must be a number > 0.3");
  expect_error(base + " --grid theta_st=0.1:0.3:0" + grid2,
               "--grid theta_st N = 0: must be an integer in [1, 10000]");
  expect_error(base + " --grid theta_st=0.1:0.3:2.5" + grid2, "--grid theta_st N = 2.5: must be an integer");
  expect_error(base + " --grid theta_st=0.1:0.3:10001" + grid2, "--grid theta_st N = 10001: must be an integer in [1, 10000]");
  expect_error(base + " --grid theta_st=0.1:inf:10" + grid2, "--grid theta_st HI = \"inf\": must be a number > 0.1");
  expect_error(base + " --grid theta_st=0.1:0.3" + grid2, "--grid = \"theta_st=0.1:0.3\": must be NAME=LO:HI:N");
  expect_error(base + " --grid theta_st_dot=-0.5:-0.1:4" + grid2,
               "theta_st_dot is already the first axis");
  expect_error(base + " --grid theta_st=0.1:0.3:10" + grid2 + " --fix theta_st_dot=1",
               "--fix = \"theta_st_dot=1\": theta_st_dot is a grid axis");
  expect_error(base + " --grid theta_st=0.1:0.3:10" + grid2 + " --fix phi=1",
               "--fix = \"phi=1\": phi is fixed by the section");
  expect_error(base + " --grid theta_st=0.1:0.3:10" + grid2 + " --fix phi_dot=x",
               "--fix phi_dot = \"x\": must be a finite number");
  expect_error(base + " --grid theta_st=0.1:0.3:10" + grid2 + " --shard 3/3",
               "--shard I = 3: must be an integer in [0, 2] (0 <= I < N)");
  expect_error(base + " --grid theta_st=0.1:0.3:10" + grid2 + " --shard 1", "--shard = \"1\": must be I/N with integers 0 <= I < N");
  expect_error(base + " --grid theta_st=0.1:0.3:10" + grid2 + " --steps 0",
               "--steps = 0: must be an integer in [1, 100000]");
  expect_error(base + " --grid theta_st=0.1:0.3:10" + grid2 + " --tolerance -1",
               "--tolerance = -1: must be a number > 0");
  expect_error(base + " --grid theta_st=0.1:0.3:10" + grid2 + " --tolerance 1e-14",
               "--tolerance = 1e-14: must be above ");  // 10x the floor, the gait's residual / (1 - |mu|)
  expect_error(base + " --grid theta_st=0.1:0.3:10" + grid2 + " --tolerance 1e-14",
               ": walks cannot settle closer to this gait than about");
  expect_error(base + " --grid theta_st=0.1:0.3:10" + grid2 + " --threads 0",
               "--threads = 0: must be an integer in [1, 1024]");
  expect_error("basin " + problem("simplest.json") + " --grid theta_st=0.1:0.3:10" + grid2 +
                   " --out " + temp_path("basin.json"),
               "the basin is a table: must end in .csv");
  expect_error("basin " + problem("simplest.json") + " --grid theta_st=0.1:0.3:10" + grid2,
               "--out is required");
}

// Runs the CLI in the background; returns its pid. stdout and stderr go to files.
pid_t spawn_cli(const std::vector<std::string>& args, const std::string& out, const std::string& err) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    std::vector<char*> argv{const_cast<char*>(GAITCYCLE_CLI)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(GAITCYCLE_CLI, argv.data());
    _exit(127);
  }
  return pid;
}

// The temporary `basin` streams FILE's rows into (atomic_file_writer.hpp:
// ".NAME.PID.XXXXXX.tmp" beside FILE), "" while there is none.
std::string temporary_of(const std::string& path, pid_t pid) {
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  const std::string prefix = "." + path.substr(slash + 1) + "." + std::to_string(pid) + ".";
  std::string found;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* entry = readdir(d))
      if (std::string(entry->d_name).rfind(prefix, 0) == 0) found = dir + "/" + entry->d_name;
    closedir(d);
  }
  return found;
}

// Waits until the run has streamed its first complete row into the temporary: the signal
// then comes in the middle of the grid, whatever the machine's load. False if the process
// ended first or nothing came within a generous minute (then the rows are not streamed).
bool wait_for_first_row(const std::string& csv, pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, nullptr, WNOHANG) != 0) return false;
    const std::string text = slurp(temporary_of(csv, pid));
    const std::size_t columns = text.find(kColumns + "\n");
    if (columns != std::string::npos &&
        text.find('\n', columns + kColumns.size() + 1) != std::string::npos)
      return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// The peak RSS a streamed basin stays under. AddressSanitizer's shadow memory and its
// quarantine of freed blocks (256 MB by default) add to every process: 144-145 MB was
// measured under ASan for 500^2 and 10^4^2 grids alike (10 MB in Release). Results held for
// the whole 10^8 grid would still be 1.6 GB, far above either bound.
#if defined(__SANITIZE_ADDRESS__)
constexpr long kStreamedPeakKiB = 512L * 1024;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr long kStreamedPeakKiB = 512L * 1024;
#else
constexpr long kStreamedPeakKiB = 128L * 1024;
#endif
#else
constexpr long kStreamedPeakKiB = 128L * 1024;
#endif

// A grid of side x side points, too large to finish in the test, stopped by `signal` once
// its first row is in the temporary; the file must be the grid's first rows, then the
// interrupted line, and the process's memory must not grow with the grid.
void check_interrupt(int signal, int expected_code, int side) {
  const std::string csv = temp_path("interrupted.csv"), out = temp_path("out"), err = temp_path("err");
  const std::string n = std::to_string(side);
  const long points = static_cast<long>(side) * side;
  const pid_t pid = spawn_cli({"basin", problem("simplest.json"), "--grid", "theta_st=0.15:0.25:" + n,
                               "--grid", "theta_st_dot=-0.30:-0.10:" + n, "--threads", "2",
                               "--out", csv},
                              out, err);
  ASSERT_GT(pid, 0);
  const bool streaming = wait_for_first_row(csv, pid);
  kill(pid, streaming ? signal : SIGKILL);
  int status = 0;
  rusage usage{};
  ASSERT_EQ(wait4(pid, &status, 0, &usage), pid);
  ASSERT_TRUE(streaming) << "no row in the temporary before the run ended: " << slurp(err);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), expected_code) << slurp(err);
  // Rows are streamed a block (2^14 points, 256 KiB) at a time: the process stays near
  // its own ~10 MB, where results held for the whole grid would take 16 bytes a point
  // (1.6 GB for 10^8).
  EXPECT_LT(usage.ru_maxrss, kStreamedPeakKiB) << "peak RSS (KiB) of a " << n << " x " << n << " basin";
  const std::vector<std::string> lines = file_lines(csv);
  const std::size_t row = first_row(lines, points);
  ASSERT_GE(lines.size(), row + 1);
  const long rows = static_cast<long>(lines.size() - row) - 1;
  EXPECT_GT(rows, 0);
  EXPECT_LT(rows, points);
  EXPECT_EQ(lines.back(), "# interrupted: " + std::to_string(rows) + " of " +
                              std::to_string(points) + " points");
  const BasinAxis first{0, 0.15, 0.25, side}, second{2, -0.30, -0.10, side};
  for (long k = 0; k < rows; k += std::max(1L, rows / 50)) {  // rows in grid order
    char expected[64];
    std::snprintf(expected, sizeof expected, "%.17g,%.17g,", first.value(k % side), second.value(k / side));
    EXPECT_EQ(lines[row + k].rfind(expected, 0), 0u) << k << ": " << lines[row + k];
  }
  EXPECT_NE(slurp(err).find("interrupted: wrote the first " + std::to_string(rows)), std::string::npos)
      << slurp(err);
  EXPECT_NE(slurp(out).find("wrote " + csv), std::string::npos);
  for (const std::string& path : {csv, out, err}) std::remove(path.c_str());
}

TEST(BasinCli, InterruptKeepsTheFinishedRowsAndExits130) { check_interrupt(SIGINT, 130, 500); }

TEST(BasinCli, TerminateKeepsTheFinishedRowsAndExits143) { check_interrupt(SIGTERM, 143, 500); }

// Each axis at its limit, 10^8 points: rows from the first block on, a prompt stop, and
// memory of a block, not of the grid.
TEST(BasinCli, InterruptOfTheLargestGridKeepsItsFirstRows) {
  check_interrupt(SIGINT, 130, BasinAxis::kMaxCount);
}

}  // namespace
}  // namespace gaitcycle::testing
