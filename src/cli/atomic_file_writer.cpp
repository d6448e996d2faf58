#include "atomic_file_writer.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <utility>

#include "echo.hpp"
#include "output_path.hpp"
#include "gaitcycle/errors.hpp"
#include "stop_signal.hpp"

namespace gaitcycle::cli {
namespace {

// The temporaries alive, for the signal handler: fixed buffers (a handler may not
// allocate), each holding a complete name whenever its flag is set. A command writes one
// or two files at a time, a --plot set up to 12 (four pictures of three files); a writer
// that finds no free slot still works, and only a second signal would leave its temporary.
constexpr int kSlots = 16;
char slot_names[kSlots][PATH_MAX + 1];
std::atomic<bool> slot_taken[kSlots];
std::atomic<bool> slot_armed[kSlots];
static_assert(std::atomic<bool>::is_always_lock_free, "read by the signal handler");

int claim_slot(const std::string& name) {
  if (name.size() > PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (slot_taken[i].compare_exchange_strong(expected, true)) {
      std::memcpy(slot_names[i], name.c_str(), name.size() + 1);
      slot_armed[i].store(true);
      return i;
    }
  }
  return -1;
}

void release_slot(int slot) {
  if (slot < 0) return;
  slot_armed[slot].store(false);
  slot_taken[slot].store(false);
}

// The mode a plain fopen() would give (0666 less the umask): mkstemps makes 0600.
mode_t default_mode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(const std::string& path, const std::string& flag, StopRequest stop)
    : path_(path), flag_(flag), stop_(std::move(stop)) {
  std::string pattern =
      folder_of(path) + "/." + name_of(path) + "." + std::to_string(::getpid()) + ".XXXXXX.tmp";
  const auto fail = [&](const std::string& why) {
    throw InvalidInput(flag_ + " = " + echo_text(path_) + ": " + why);
  };
  if (pattern.size() > PATH_MAX) fail("the path is too long for a temporary file beside it");
  // The slot is armed before the file exists, and mkstemps fills in the name in place: a
  // second signal in between unlinks a name that does not exist yet, or the file.
  slot_ = claim_slot(pattern);
  char* name = slot_ >= 0 ? slot_names[slot_] : pattern.data();
  const int fd = ::mkstemps(name, 4);  // fills in the XXXXXX, keeps ".tmp"
  if (fd < 0) {
    const int error = errno;
    release_slot(slot_);
    slot_ = -1;
    fail(std::string("cannot create a file in its folder (") + std::strerror(error) + ")");
  }
  temporary_ = name;
  ::fchmod(fd, default_mode());
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    discard();
    fail("cannot write its temporary file");
  }
  // Rows are small: a large buffer makes a million of them a few hundred write calls.
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 20);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (file_) std::fclose(file_);
  discard();
}

void AtomicFileWriter::discard() noexcept {
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
  release_slot(slot_);
  slot_ = -1;
}

void AtomicFileWriter::stop_if_asked() {
  if (!stop_ || !stop_()) return;
  if (file_) std::fclose(file_);
  file_ = nullptr;
  discard();
  throw Interrupted();
}

void AtomicFileWriter::write(const std::string& text) {
  constexpr std::size_t kPiece = 1 << 20;
  stop_if_asked();
  for (std::size_t at = 0; at < text.size(); at += kPiece) {
    if (at) stop_if_asked();
    if (file_) std::fwrite(text.data() + at, 1, std::min(kPiece, text.size() - at), file_);
  }
}

void AtomicFileWriter::flush() {
  if (!file_ || std::fflush(file_) != 0 || std::ferror(file_) != 0)
    throw InvalidInput(flag_ + " = " + echo_text(path_) + ": writing failed (" + std::strerror(errno) + ")");
}

void AtomicFileWriter::commit() {
  stop_if_asked();
  const bool written = file_ && std::ferror(file_) == 0;
  const int error_before = errno;
  const bool closed = file_ && std::fclose(file_) == 0;
  file_ = nullptr;
  if (!written || !closed) {
    const int error = closed ? error_before : errno;
    discard();
    throw InvalidInput(flag_ + " = " + echo_text(path_) + ": writing failed (" + std::strerror(error) + ")");
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    discard();
    throw InvalidInput(flag_ + " = " + echo_text(path_) + ": cannot replace it (" + std::strerror(error) + ")");
  }
  temporary_.clear();  // it is the target now
  release_slot(slot_);
  slot_ = -1;
}

void AtomicFileWriter::discard_all_in_signal_handler() noexcept {
  for (int i = 0; i < kSlots; ++i)
    if (slot_armed[i].load()) ::unlink(slot_names[i]);
}

void write_file_atomically(const std::string& path, const std::string& content, const std::string& flag,
                           StopRequest stop) {
  AtomicFileWriter file(path, flag, std::move(stop));
  file.write(content);
  file.commit();
}

}  // namespace gaitcycle::cli
