#include "output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include "echo.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle::cli {
namespace {

// The temporary being written, for the signal handler: a fixed buffer (the handler may
// not allocate) that holds a complete name whenever `armed` is set.
char temporary_name[PATH_MAX + 1];
volatile std::sig_atomic_t armed = 0;

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

[[noreturn]] void fail(const std::string& flag, const std::string& path, const std::string& why) {
  throw InvalidInput(flag + " = " + echo_text(path) + ": " + why);
}

// The file mode a plain open() would give (0666 less the umask): mkstemps makes 0600.
mode_t default_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

// Removes the temporary unless the rename committed it.
struct Temporary {
  std::string name;
  bool committed = false;
  ~Temporary() {
    if (!committed) ::unlink(name.c_str());
    armed = 0;
  }
};

}  // namespace

OutputFormat check_output_path(const std::string& path, const std::string& flag) {
  const std::string name = name_of(path);
  const auto dot = name.find_last_of('.');
  std::string ext = dot == std::string::npos ? std::string() : name.substr(dot);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".json" && ext != ".csv")
    fail(flag, path, std::string(ext.empty() ? "no extension" : "extension " + echo_text(ext)) +
                         ": must end in .json (the --json object) or .csv (the table)");
  const std::string folder = folder_of(path);
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0)
    fail(flag, path, "its folder " + echo_text(folder) + " does not exist (" + std::strerror(errno) + ")");
  if (!S_ISDIR(st.st_mode)) fail(flag, path, echo_text(folder) + " is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    fail(flag, path, "its folder " + echo_text(folder) + " is not writable (" + std::strerror(errno) + ")");
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail(flag, path, "is a directory: give a file name");
    if (!S_ISREG(st.st_mode))
      fail(flag, path, "exists and is not a regular file (a device, pipe or socket would be replaced)");
  }
  return ext == ".json" ? OutputFormat::kJson : OutputFormat::kCsv;
}

void write_output_file(const std::string& path, const std::string& content, const std::string& flag) {
  std::string pattern = folder_of(path) + "/." + name_of(path) + "." + std::to_string(::getpid()) +
                        ".XXXXXX.tmp";
  if (pattern.size() > PATH_MAX) fail(flag, path, "the path is too long for a temporary file next to it");
  Temporary temporary;
  armed = 0;
  std::memcpy(temporary_name, pattern.c_str(), pattern.size() + 1);
  armed = 1;  // before the file exists: a signal in between removes nothing, or the file
  const int fd = ::mkstemps(temporary_name, 4);  // fills in the XXXXXX, keeps ".tmp"
  if (fd < 0) fail(flag, path, std::string("cannot create a file in its folder: ") + std::strerror(errno));
  temporary.name = temporary_name;
  ::fchmod(fd, default_mode());
  std::size_t written = 0;
  int error = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      error = errno;
      break;
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) fail(flag, path, std::string("writing failed: ") + std::strerror(error));
  if (::rename(temporary.name.c_str(), path.c_str()) != 0)
    fail(flag, path, std::string("cannot replace it: ") + std::strerror(errno));
  temporary.committed = true;
}

void remove_temporary_output() noexcept {
  if (armed) ::unlink(temporary_name);
}

}  // namespace gaitcycle::cli
