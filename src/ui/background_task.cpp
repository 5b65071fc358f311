#include "ui/background_task.hpp"

#include <algorithm>
#include <exception>

namespace orogen::ui {

BackgroundTask::~BackgroundTask() {
  cancel_.cancel();
  if (thread_.joinable()) thread_.join();
}

void BackgroundTask::setWakeCallback(std::function<void()> wake) {
  std::lock_guard lock(mutex_);
  wake_ = std::move(wake);
}

bool BackgroundTask::start(std::string label, Job job, int threads) {
  if (running_.load()) return false;
  if (thread_.joinable()) thread_.join();  // the previous job has ended; reap its thread
  {
    std::lock_guard lock(mutex_);
    label_ = std::move(label);
    started_ = std::chrono::steady_clock::now();
    finished_.reset();
  }
  cancel_.reset();
  progress_.store(0.0f);
  running_.store(true);
  thread_ = std::thread([this, job = std::move(job), threads] {
    RowRunner rows(threads, &cancel_);
    rows.setProgress([this](float p) {
      float cur = progress_.load(std::memory_order_relaxed);
      while (p > cur && !progress_.compare_exchange_weak(cur, p, std::memory_order_relaxed)) {
      }
    });
    Status st;
    try {
      st = job(rows);
    } catch (const std::exception& e) {  // e.g. out of memory: an error for the user, not std::terminate
      st = Error(std::string("unexpected failure: ") + e.what());
    }
    std::function<void()> wake;
    {
      std::lock_guard lock(mutex_);
      finished_ = std::move(st);
      wake = wake_;
    }
    progress_.store(1.0f);
    running_.store(false);
    if (wake) wake();
  });
  return true;
}

BackgroundTask::State BackgroundTask::state() const {
  State s;
  s.busy = running_.load();
  s.progress = std::clamp(progress_.load(), 0.0f, 1.0f);
  std::lock_guard lock(mutex_);
  s.label = label_;
  if (s.busy)
    s.runningMilliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
  return s;
}

std::optional<Status> BackgroundTask::takeFinished() {
  if (running_.load()) return std::nullopt;
  std::lock_guard lock(mutex_);
  std::optional<Status> out = std::move(finished_);
  finished_.reset();
  return out;
}

void BackgroundTask::wait() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace orogen::ui
