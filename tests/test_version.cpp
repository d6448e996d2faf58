// `gaitcycle --version`: the version CMake was given, the configured commit, and where
// Ipopt, MUMPS and BLAS really come from. The dynamic loader (ldd) is the judge of which
// shared libraries the tool loads; a library it does not list must be linked statically.

#include <gtest/gtest.h>
#include <limits.h>
#include <stdlib.h>

#include <cstdio>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "gaitcycle/version.hpp"

namespace gaitcycle::testing {
namespace {

std::string real_path(const std::string& path) {
  char resolved[PATH_MAX];
  return realpath(path.c_str(), resolved) ? resolved : path;
}

// The shared libraries ldd says the program loads, as resolved files.
std::string loaded_files(const std::string& program) {
  std::string files;
  FILE* pipe = popen(("ldd " + program).c_str(), "r");
  if (pipe == nullptr) return files;
  char line[4096];
  const std::regex entry(R"(=>\s+(/\S+))");
  std::smatch m;
  while (std::fgets(line, sizeof line, pipe)) {
    const std::string text = line;
    if (std::regex_search(text, m, entry)) files += real_path(m[1]) + "\n";
  }
  pclose(pipe);
  return files;
}

TEST(Version, FirstLineIsTheProjectVersionAndCommit) {
  const CliRun r = run("--version");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string first = r.out.substr(0, r.out.find('\n'));
  EXPECT_EQ(first, std::string("gaitcycle ") + GAITCYCLE_PROJECT_VERSION + " (commit " + build_commit() + ")");
  // git describe --always: an abbreviated hash, perhaps after a tag, perhaps "-dirty".
  EXPECT_TRUE(std::regex_match(build_commit(), std::regex(R"(unknown|(.+-g)?[0-9a-f]{12,40}(-dirty)?)")))
      << build_commit();
}

TEST(Version, NamesWhereIpoptMumpsAndBlasAreLoadedFrom) {
  const CliRun r = run("--version");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string program = real_path(GAITCYCLE_CLI);
  const std::string loaded = loaded_files(GAITCYCLE_CLI);
  ASSERT_NE(loaded.find("libc.so"), std::string::npos) << "ldd gave no list:\n" << loaded;
  // Each library's line, and the part of a file name that marks it in ldd's list.
  const std::map<std::string, std::regex> libraries = {
      {"Ipopt", std::regex("libipopt")}, {"MUMPS", std::regex("libdmumps")},
      {"BLAS", std::regex("blas|libmkl")}};
  for (const auto& [name, marker] : libraries) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex("\n" + name + "( [^:\n]*)?: ([^\n]*)\n")))
        << name << " missing in:\n" << r.out;
    const std::string where = m[2];
    const bool listed = std::regex_search(loaded, marker);
    if (where.rfind("linked statically into ", 0) == 0) {
      EXPECT_EQ(where.substr(23), program);
      EXPECT_FALSE(listed) << name << " said static, but ldd lists it:\n" << loaded;
    } else {
      EXPECT_TRUE(listed) << name << ": " << where;
      EXPECT_NE(loaded.find(where + "\n"), std::string::npos) << name << ": " << where << " is not in\n"
                                                               << loaded;
    }
  }
  EXPECT_NE(r.out.find("Ipopt 3."), std::string::npos) << r.out;  // the header's version
}

TEST(Version, TheLibraryInTheTestProgramIsTheSharedOneLoaded) {
  // The test program links Ipopt shared: every library is a file the process has mapped.
  std::stringstream maps;
  maps << slurp("/proc/self/maps");
  for (const LinkedLibrary& library : linked_libraries()) {
    ASSERT_FALSE(library.file.empty()) << library.name;
    EXPECT_FALSE(library.built_in) << library.name;
    EXPECT_NE(maps.str().find(" " + library.file + "\n"), std::string::npos)
        << library.name << ": " << library.file;
  }
}

TEST(Version, IsAFlagOfTheToolNotOfACommand) {
  const CliRun r = run("find " + problem("simplest.json") + " --version");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--version: not a flag of this command"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace gaitcycle::testing
