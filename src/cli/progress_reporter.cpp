#include "progress_reporter.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace gaitcycle::cli {
namespace {

// A bar is redrawn often enough to look live and rarely enough to cost nothing; a plain
// line every 5 s keeps a batch log short (720 lines an hour) yet shows a job is alive.
constexpr auto kBarInterval = std::chrono::milliseconds(200);
constexpr auto kLineInterval = std::chrono::seconds(5);
constexpr int kBarWidth = 30;

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

}  // namespace

ProgressReporter::Style ProgressReporter::style_for_stderr(bool quiet) {
  if (quiet) return Style::kQuiet;
  return isatty(STDERR_FILENO) ? Style::kBar : Style::kLines;
}

ProgressReporter::ProgressReporter(const std::string& label, const std::atomic<long>& done,
                                   long total, Style style)
    : label_(label), done_(done), total_(total), style_(style),
      start_(std::chrono::steady_clock::now()) {
  if (style_ != Style::kQuiet) thread_ = std::thread([this] { loop(); });
}

ProgressReporter::~ProgressReporter() { finish(); }

void ProgressReporter::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return;
    finished_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (style_ == Style::kBar) std::fprintf(stderr, "\r%s\n", line().c_str());
}

std::string ProgressReporter::line() const {
  const long done = done_.load(std::memory_order_relaxed);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  const double eta = rate > 0.0 ? (total_ - done) / rate : NAN;
  const double fraction = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
  char text[256];
  if (style_ == Style::kBar) {
    std::string bar(kBarWidth, ' ');
    for (int i = 0; i < static_cast<int>(fraction * kBarWidth); ++i) bar[i] = '#';
    std::snprintf(text, sizeof text, "%s [%s] %3.0f%%  %ld/%ld points  %.0f points/s  ETA %s   ",
                  label_.c_str(), bar.c_str(), 100.0 * fraction, done, total_, rate,
                  duration_text(eta).c_str());
  } else {
    std::snprintf(text, sizeof text, "%s: %ld of %ld points (%.1f%%), %.0f points/s, ETA %s",
                  label_.c_str(), done, total_, 100.0 * fraction, rate, duration_text(eta).c_str());
  }
  return text;
}

void ProgressReporter::loop() {
  const auto interval = style_ == Style::kBar
                            ? std::chrono::duration_cast<std::chrono::milliseconds>(kBarInterval)
                            : std::chrono::duration_cast<std::chrono::milliseconds>(kLineInterval);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, interval, [this] { return finished_; })) {
    if (style_ == Style::kBar)
      std::fprintf(stderr, "\r%s", line().c_str());
    else
      std::fprintf(stderr, "%s\n", line().c_str());
    std::fflush(stderr);
  }
}

}  // namespace gaitcycle::cli
