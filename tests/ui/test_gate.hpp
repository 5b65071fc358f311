// A gate a worker thread waits at (tests): the test decides when the background work may finish, so what the
// UI-thread calls do meanwhile is checked without timing anything. The wait is bounded (kGateLimit) only so
// that code which waits for the worker (the bug these tests guard against) ends the test with a failure
// instead of a hang: `finished` is then already true when the UI-thread call returns.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>

namespace orogen::ui::testing {

inline constexpr auto kGateLimit = std::chrono::seconds(20);

struct Gate {
  std::mutex mutex;
  std::condition_variable cv;
  bool open = false;
  int entered = 0;
  std::atomic<int> finished{0};
  // On the worker: wait until release() (or kGateLimit).
  void pass() {
    std::unique_lock lock(mutex);
    ++entered;
    cv.notify_all();
    cv.wait_for(lock, kGateLimit, [&] { return open; });
    ++finished;
  }
  void waitEntered(int n = 1) {
    std::unique_lock lock(mutex);
    cv.wait(lock, [&] { return entered >= n; });
  }
  int enteredCount() {
    std::lock_guard lock(mutex);
    return entered;
  }
  void release() {
    std::lock_guard lock(mutex);
    open = true;
    cv.notify_all();
  }
};

}  // namespace orogen::ui::testing
