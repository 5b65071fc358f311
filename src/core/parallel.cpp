#include "core/parallel.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <thread>

namespace orogen {

struct RowRunner::Arena {
  explicit Arena(int threads) : arena(threads) {}
  oneapi::tbb::task_arena arena;
};

RowRunner::RowRunner(int threads, const CancelToken* cancel)
    : threads_(std::min(kMaxThreads, threads > 0 ? threads : std::max(1, int(std::thread::hardware_concurrency())))),
      cancel_(cancel),
      arena_(threads_ > 1 ? std::make_unique<Arena>(threads_) : nullptr) {}

RowRunner::~RowRunner() = default;

bool RowRunner::forRows(int rows, const std::function<void(int, int)>& fn) {
  if (cancelled()) return false;
  // At least 8 blocks per thread and at most 16 rows per block: a cancel request is seen within one block
  // (well under 50 ms even for 8-octave noise at 16385 wide), and a block is still large enough to keep
  // scheduling overhead negligible. Blocks only decide which rows a task computes, never the result.
  const int grain = std::clamp(rows / (threads_ * 8), 1, 16);
  std::atomic<int> done{0};
  const auto block = [&](int y0, int y1) {
    if (cancelled()) return;
    fn(y0, y1);
    const int d = done.fetch_add(y1 - y0, std::memory_order_relaxed) + (y1 - y0);
    if (progress_) reportAbsolute(progressBegin_ + (progressEnd_ - progressBegin_) * float(d) / float(rows));
  };
  if (threads_ == 1) {
    // One thread needs no scheduler: the same blocks in order on this thread. (Starting oneTBB costs a fresh
    // process about 2 ms, a third of an 8-octave 1025^2 fBm.)
    for (int y0 = 0; y0 < rows && !cancelled(); y0 += grain) block(y0, std::min(rows, y0 + grain));
    return !cancelled();
  }
  arena_->arena.execute([&] {
    oneapi::tbb::parallel_for(
        oneapi::tbb::blocked_range<int>(0, rows, grain),
        [&](const oneapi::tbb::blocked_range<int>& r) { block(r.begin(), r.end()); },
        oneapi::tbb::simple_partitioner());
  });
  return !cancelled();
}

void RowRunner::reportAbsolute(float p) {
  float prev = reported_.load(std::memory_order_relaxed);
  while (p > prev && !reported_.compare_exchange_weak(prev, p, std::memory_order_relaxed)) {
  }
  if (p > prev) progress_(p);
}

void RowRunner::report(float fraction) {
  if (!progress_) return;
  reportAbsolute(spanBegin_ + (spanEnd_ - spanBegin_) * std::clamp(fraction, 0.0f, 1.0f));
}

}  // namespace orogen
