#pragma once
// A file written in pieces that appears only when complete. The text goes to a temporary
// with a unique name in the target's own folder (".NAME.PID.XXXXXX.tmp": the same file
// system, so the rename is atomic), and commit() renames it over PATH. The temporary is
// removed on every path the process controls: destroyed without commit() (an error, an
// exception), or a second SIGINT/SIGTERM (stop_signal.hpp). Concurrent writers of one
// path each write their own temporary; the last rename wins, with a complete file. A
// user's file named like the target plus ".partial" is never touched. A writer given a
// StopRequest asks it at every write (and every megabyte of one) and before the rename: a
// signal while writing then leaves no file (Interrupted is thrown), never a part of one.

#include <cstdio>
#include <string>

#include "gaitcycle/stop.hpp"

namespace gaitcycle::cli {

class AtomicFileWriter {
 public:
  /// Creates the temporary; InvalidInput naming `flag` and the path if it cannot. `stop`
  /// (may be empty) ends the writing: the temporary is removed and Interrupted thrown.
  AtomicFileWriter(const std::string& path, const std::string& flag = "--out", StopRequest stop = {});
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// Appends `text`, asking the StopRequest first and before each further megabyte of it.
  void write(const std::string& text);
  /// Flushes what was written to the temporary (for another program to read it there);
  /// InvalidInput if that failed.
  void flush();
  /// Flushes, closes and renames onto the path (unless the StopRequest asks to stop);
  /// InvalidInput if any of it failed.
  void commit();

  /// The temporary's path: the target's folder, then ".NAME.PID.XXXXXX.tmp".
  const std::string& temporary() const { return temporary_; }

  /// Removes the temporaries of every writer alive (unlink only: async-signal-safe).
  static void discard_all_in_signal_handler() noexcept;

 private:
  void discard() noexcept;
  void stop_if_asked();
  std::string path_, temporary_, flag_;
  StopRequest stop_;
  std::FILE* file_ = nullptr;
  int slot_ = -1;  // where the signal handler finds the temporary's name, if a slot was free
};

/// Writes the whole `content` to `path` with an AtomicFileWriter.
void write_file_atomically(const std::string& path, const std::string& content,
                           const std::string& flag = "--out", StopRequest stop = {});

}  // namespace gaitcycle::cli
