#pragma once
// Runs the gaitcycle executable for the CLI tests: exit code, stdout and stderr, through
// temporary files unique to the test and process (ctest runs tests in parallel processes).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace gaitcycle::testing {

struct CliRun {
  int exit_code;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Unique per test and process: ctest runs the tests in parallel processes.
inline std::string temp_path(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test_name = test->name();  // a parameterised test's "Name/Case" is one file
  for (char& c : test_name)
    if (c == '/') c = '_';
  return ::testing::TempDir() + "gaitcycle_" + test_name + "_" + std::to_string(getpid()) + "_" + name;
}

inline CliRun run(const std::string& args) {
  const std::string out = temp_path("stdout"), err = temp_path("stderr");
  const std::string cmd = std::string(GAITCYCLE_CLI) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CliRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::remove(out.c_str());
  std::remove(err.c_str());
  return r;
}

inline std::string problem(const std::string& name) { return std::string(GAITCYCLE_PROBLEMS) + "/" + name; }

inline int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace gaitcycle::testing
