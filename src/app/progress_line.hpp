// The progress line of a long command on a terminal (internal to src/app).
#pragma once

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

namespace orogen::app {

using Clock = std::chrono::steady_clock;
inline double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// "\rgenerating  42%" on stderr once the work has taken over a second, only when stderr is a terminal.
class ProgressLine {
 public:
  explicit ProgressLine(std::string label) : label_(std::move(label)), enabled_(::isatty(2) == 1) {
    // OROGEN_PROGRESS_AFTER_MS: the delay before the line appears (tests set 0 to see it on quick runs).
    if (const char* ms = std::getenv("OROGEN_PROGRESS_AFTER_MS")) delayMs_ = std::max(0.0, std::atof(ms));
  }
  ~ProgressLine() { clear(); }
  void update(float fraction) {
    if (!enabled_) return;
    const double elapsed = msSince(start_);
    if (elapsed < delayMs_) return;
    const int pct = std::clamp(int(fraction * 100.0f), 0, 100);
    if (pct == last_.load(std::memory_order_relaxed)) return;
    std::lock_guard lock(mutex_);
    if (pct <= last_) return;
    last_ = pct;
    if (node_.empty())
      std::fprintf(stderr, "\r%s %3d%%\033[K", label_.c_str(), pct);
    else
      std::fprintf(stderr, "\r%s %3d%% (%s)\033[K", label_.c_str(), pct, node_.c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  // The node being worked on, shown after the percentage.
  void setNode(std::string node) {
    std::lock_guard lock(mutex_);
    node_ = std::move(node);
  }
  // Starts a phase ("exporting"), shown at once without a percentage if a progress line is already up; its
  // update() calls then count from 0 % again (a mesh export reports its own progress) and name no node.
  void setPhase(std::string label) {
    std::lock_guard lock(mutex_);
    label_ = std::move(label);
    node_.clear();
    last_ = -1;
    if (shown_) {
      std::fprintf(stderr, "\r%s...\033[K", label_.c_str());
      std::fflush(stderr);
    }
  }
  void clear() {
    std::lock_guard lock(mutex_);
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  std::string label_;
  std::string node_;
  bool enabled_;
  double delayMs_ = 1000.0;
  Clock::time_point start_ = Clock::now();
  std::mutex mutex_;
  std::atomic<int> last_{-1};
  bool shown_ = false;
};

}  // namespace orogen::app
