#include "input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "echo.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"

namespace gaitcycle {
namespace {

class InputFile {
 public:
  InputFile(const std::string& path, const std::string& what, std::int64_t max_bytes)
      : name_(echo_path(path)), what_(what) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) fail(std::string("cannot open this ") + what + " (" + std::strerror(errno) + ")");
    struct stat st {};
    if (::fstat(fd_, &st) != 0) fail(std::string("cannot read this ") + what + " (" + std::strerror(errno) + ")");
    if (S_ISDIR(st.st_mode)) fail("is a directory, not a " + what);
    if (S_ISFIFO(st.st_mode))
      fail("is a named pipe (FIFO), not a regular file: a " + what + " is read whole, from a file");
    if (!S_ISREG(st.st_mode)) fail("is not a regular file (a device or socket): give a " + what);
    if (st.st_size > max_bytes)
      fail("is " + std::to_string(st.st_size) + " bytes: a " + what + " is at most " +
           std::to_string(max_bytes >> 20) + " MiB");
    size_ = st.st_size;
  }
  ~InputFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  std::string read() const {
    std::string text(static_cast<std::size_t>(size_), '\0');
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t got = ::read(fd_, &text[done], text.size() - done);
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) fail(std::string("cannot read this ") + what_ + " (" + std::strerror(errno) + ")");
      if (got == 0) break;  // shrank while being read: what is there
      done += static_cast<std::size_t>(got);
    }
    text.resize(done);
    return text;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw InvalidInput(name_ + ": " + why); }
  std::string name_, what_;
  int fd_ = -1;
  std::int64_t size_ = 0;
};

}  // namespace

void check_input_file(const std::string& path, const std::string& what, std::int64_t max_bytes) {
  InputFile file(path, what, max_bytes);
}

std::string read_input_file(const std::string& path, const std::string& what, std::int64_t max_bytes) {
  return InputFile(path, what, max_bytes).read();
}

}  // namespace gaitcycle
