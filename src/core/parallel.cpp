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
    : threads_(threads > 0 ? threads : std::max(1, int(std::thread::hardware_concurrency()))),
      cancel_(cancel),
      arena_(std::make_unique<Arena>(threads_)) {}

RowRunner::~RowRunner() = default;

bool RowRunner::forRows(int rows, const std::function<void(int, int)>& fn) {
  if (cancelled()) return false;
  // About 8 blocks per thread, at least 4 rows each: small enough for prompt cancels, large enough
  // to keep scheduling overhead negligible.
  const int grain = std::max(4, rows / (threads_ * 8));
  std::atomic<int> done{0};
  arena_->arena.execute([&] {
    oneapi::tbb::parallel_for(
        oneapi::tbb::blocked_range<int>(0, rows, grain),
        [&](const oneapi::tbb::blocked_range<int>& r) {
          if (cancelled()) return;
          fn(r.begin(), r.end());
          const int d = done.fetch_add(r.end() - r.begin(), std::memory_order_relaxed) + (r.end() - r.begin());
          if (progress_)
            progress_(progressBegin_ + (progressEnd_ - progressBegin_) * float(d) / float(rows));
        },
        oneapi::tbb::simple_partitioner());
  });
  return !cancelled();
}

}  // namespace orogen
