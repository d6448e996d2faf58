#pragma once
// Runs the gaitcycle executable as a child process the test can signal while it works:
// stdout and stderr go to files, the exit code (or 128 + the signal that ended it) comes
// from wait().

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "cli_runner.hpp"

extern char** environ;

namespace gaitcycle::testing {

class CliProcess {
 public:
  /// Starts `gaitcycle args...`, stdout to `out`, stderr to `err`.
  CliProcess(const std::vector<std::string>& args, const std::string& out, const std::string& err) {
    std::vector<std::string> all = {GAITCYCLE_CLI};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    started_ = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) == 0;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~CliProcess() {
    if (started_ && !waited_) {
      kill(pid_, SIGKILL);
      wait();
    }
  }
  bool started() const { return started_; }
  void signal(int sig) const { kill(pid_, sig); }
  /// The exit code; 128 + the signal if a signal ended it.
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
  bool started_ = false, waited_ = false;
};

}  // namespace gaitcycle::testing
