#include "gnuplot_runner.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "echo.hpp"
#include "gaitcycle/errors.hpp"
#include "plot_text.hpp"
#include "stop_signal.hpp"

namespace gaitcycle::cli {
namespace {

bool is_executable_file(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

struct Run {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

// Runs `argv` in `directory`, capturing everything it prints. Between fork and exec the
// child calls only async-signal-safe functions.
Run run_in(const std::string& directory, const std::vector<std::string>& argv) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // The signals wait until the child is known to their handler (stop_signal.hpp), which
  // ends it before removing the temporaries it may be writing.
  sigset_t ending, previous;
  sigemptyset(&ending);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&ending, s);
  ::sigprocmask(SIG_BLOCK, &ending, &previous);
  const pid_t pid = ::fork();
  if (pid > 0) set_running_child(pid);
  if (pid != 0) ::sigprocmask(SIG_SETMASK, &previous, nullptr);
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::sigprocmask(SIG_SETMASK, &previous, nullptr);
    ::close(pipe_fds[0]);
    ::dup2(pipe_fds[1], STDOUT_FILENO);
    ::dup2(pipe_fds[1], STDERR_FILENO);
    ::close(pipe_fds[1]);
    if (::chdir(directory.c_str()) != 0) ::_exit(126);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(pipe_fds[1]);
  Run run;
  char buffer[4096];
  for (ssize_t got; (got = ::read(pipe_fds[0], buffer, sizeof buffer)) != 0;) {
    if (got < 0) {
      if (errno == EINTR) continue;
      break;
    }
    run.output.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  set_running_child(0);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// What gnuplot said besides the line its gif terminal always prints at the end: its first
// line, and how many more there were (a warning repeats once per frame).
std::string unexpected_output(const std::string& output) {
  static const std::regex frames("^[0-9]+ frames in animation sequence$");
  std::istringstream in(output);
  std::string line, first;
  int more = 0;
  while (std::getline(in, line)) {
    if (line.empty() || std::regex_match(line, frames)) continue;
    if (first.empty())
      first = line;
    else
      ++more;
  }
  if (more > 0) first += " (and " + std::to_string(more) + " more lines)";
  return first;
}

}  // namespace

std::string find_gnuplot() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/gnuplot";
    if (is_executable_file(candidate)) return candidate;
  }
  throw InvalidInput("gnuplot: not found on PATH; pictures are drawn with Debian's gnuplot "
                     "(apt-get install gnuplot-nox, or scripts/setup-deps)");
}

DrawnPicture::DrawnPicture(const PictureFiles& files, const std::string& flag)
    : data_(std::make_unique<AtomicFileWriter>(files.path(files.data), flag)),
      script_(std::make_unique<AtomicFileWriter>(files.path(files.script), flag)),
      image_(std::make_unique<AtomicFileWriter>(files.path(files.image), flag)) {}

void DrawnPicture::commit() {
  data_->commit();
  script_->commit();
  image_->commit();
}

DrawnPicture draw_picture(const std::string& gnuplot, const PictureFiles& files, const Picture& picture,
                          const std::string& flag) {
  // All three under unique temporaries beside them (atomic_file_writer.hpp): gnuplot reads
  // the data and script and draws the image there, and only a picture it drew without a
  // word is kept, for commit() to rename into place. Any failure, or a second signal,
  // leaves none of them; a user's NAME.png.partial is never touched.
  DrawnPicture drawn(files, flag);
  drawn.data_->write(picture.data);
  drawn.data_->flush();
  drawn.script_->write(picture.script);
  drawn.script_->flush();
  const auto name = [](const AtomicFileWriter& file) {  // relative to files.directory
    const std::string& path = file.temporary();
    return path.substr(path.find_last_of('/') + 1);
  };
  const Run run = run_in(files.directory, {gnuplot, "-e",
                                           "datafile = " + gp_quote(name(*drawn.data_)) +
                                               "; outfile = " + gp_quote(name(*drawn.image_)),
                                           name(*drawn.script_)});
  const std::string said = unexpected_output(run.output);
  if (run.exit_code != 0 || !said.empty())
    throw std::runtime_error("gnuplot failed to draw " + files.path(files.image) + " (exit " +
                             std::to_string(run.exit_code) + ")" + (said.empty() ? "" : ": " + said));
  return drawn;
}

void render_picture(const std::string& gnuplot, const PictureFiles& files, const Picture& picture,
                    const std::string& flag) {
  draw_picture(gnuplot, files, picture, flag).commit();
}

}  // namespace gaitcycle::cli
