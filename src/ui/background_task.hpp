// BackgroundTask: one long job off the UI thread (exports), with progress, cancel and a result the UI picks
// up. The editor's evaluation has its own scheduler (eval_scheduler.hpp); this is for the rest: work that
// must not block the frame loop but is not latest-wins.
//
// Threads: start(), state(), takeFinished() and cancel() from the UI thread; the job runs on a thread of its
// own and reports progress through the RowRunner it is given (which also carries the cancel token). The wake
// callback (optional) is called from that thread when the job ends, to wake an event loop.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace orogen::ui {

class BackgroundTask {
 public:
  using Job = std::function<Status(RowRunner& rows)>;
  struct State {
    bool busy = false;
    float progress = 0.0f;  // [0, 1], as the job reports it
    double runningMilliseconds = 0.0;
    std::string label;      // what runs ("Exporting heightmap.png")
  };

  BackgroundTask() = default;
  ~BackgroundTask();  // cancels a running job and joins it
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;

  void setWakeCallback(std::function<void()> wake);
  // Starts `job` on its own thread with a RowRunner of `threads` (0: all cores). False if one is running.
  bool start(std::string label, Job job, int threads = 0);
  State state() const;
  // The finished job's status, once (std::nullopt while running or when already taken).
  std::optional<Status> takeFinished();
  void cancel() { cancel_.cancel(); }
  // The token cancel() sets (reset by start()): for a job that hands it on, e.g. to EvalOptions::cancel.
  const CancelToken& cancelToken() const { return cancel_; }
  // Blocks until the running job (if any) has finished (tests, shutdown).
  void wait();

 private:
  mutable std::mutex mutex_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<float> progress_{0.0f};
  CancelToken cancel_;
  std::string label_;
  std::chrono::steady_clock::time_point started_;
  std::optional<Status> finished_;
  std::function<void()> wake_;
};

}  // namespace orogen::ui
