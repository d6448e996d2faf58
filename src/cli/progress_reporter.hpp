#pragma once
// Progress of a long computation on stderr, from a thread of its own: on a terminal a
// live bar (points done, rate, ETA) redrawn a few times a second; otherwise (a log file,
// a batch job) one plain line every few seconds; nothing when quiet.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace gaitcycle::cli {

class ProgressReporter {
 public:
  enum class Style { kBar, kLines, kQuiet };
  /// kBar when stderr is a terminal, else kLines; kQuiet when `quiet`.
  static Style style_for_stderr(bool quiet);

  /// Starts reporting `done` (updated by the workers) out of `total` points.
  ProgressReporter(const std::string& label, const std::atomic<long>& done, long total, Style style);
  ~ProgressReporter();  ///< finish()
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  /// Stops the thread; a bar is left at its final state with a newline.
  void finish();

 private:
  void loop();
  std::string line() const;

  std::string label_;
  const std::atomic<long>& done_;
  long total_;
  Style style_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace gaitcycle::cli
