// Row-parallel execution with cancellation and progress, on oneTBB.
//
// Nodes fill their output with RowRunner::forRows(); each block of rows is computed independently and
// writes only its own rows, so results are bit-identical for any thread count.
#pragma once

#include <atomic>
#include <functional>
#include <memory>

namespace orogen {

// Shared flag a caller sets to stop an evaluation. Safe to set from any thread.
class CancelToken {
 public:
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  void reset() { cancelled_.store(false, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

// Progress in [0, 1] of the whole evaluation; called from worker threads (keep it cheap, thread-safe).
using ProgressFn = std::function<void(float)>;

// The most worker threads an evaluation uses (--threads above it is refused; RowRunner clamps to it).
inline constexpr int kMaxThreads = 1024;

class RowRunner {
 public:
  // threads <= 0: all hardware threads. `cancel` may be null.
  explicit RowRunner(int threads = 0, const CancelToken* cancel = nullptr);
  ~RowRunner();
  RowRunner(const RowRunner&) = delete;
  RowRunner& operator=(const RowRunner&) = delete;

  int threads() const { return threads_; }
  bool cancelled() const { return cancel_ && cancel_->cancelled(); }

  // Runs fn(y0, y1) for blocks [y0, y1) covering [0, rows), in parallel. Blocks are small (a few rows) so a
  // cancel request is seen within one block. Returns false if cancelled (some rows were not computed).
  bool forRows(int rows, const std::function<void(int y0, int y1)>& fn);

  // Progress reporting: the evaluator tells the runner which slice of total progress the current node owns.
  void setProgress(ProgressFn fn) { progress_ = std::move(fn); }
  // Reports are non-decreasing: a node that makes several passes (forRows calls) over its span reports
  // only progress beyond what was already reported (with several threads two reports may still arrive
  // out of order).
  void setProgressSpan(float begin, float end) {
    spanBegin_ = progressBegin_ = begin;
    spanEnd_ = progressEnd_ = end;
    if (begin > reported_.load(std::memory_order_relaxed)) reported_.store(begin, std::memory_order_relaxed);
  }

  // For nodes with several passes: the following forRows() calls report over [from, to] (fractions of the
  // span the evaluator gave the current node), e.g. pass k of n: setStage(k / n, (k + 1) / n).
  void setStage(float from, float to) {
    progressBegin_ = spanBegin_ + (spanEnd_ - spanBegin_) * from;
    progressEnd_ = spanBegin_ + (spanEnd_ - spanBegin_) * to;
  }
  // Reports `fraction` [0, 1] of the current node's work directly (serial loops, batches). Reports stay
  // non-decreasing. Thread-safe.
  void report(float fraction);

 private:
  int threads_;
  const CancelToken* cancel_;
  struct Arena;  // a oneTBB task_arena limited to threads_ (pimpl keeps TBB out of headers)
  std::unique_ptr<Arena> arena_;
  ProgressFn progress_;
  void reportAbsolute(float p);
  float spanBegin_ = 0.0f;  // the node's span (setProgressSpan)
  float spanEnd_ = 1.0f;
  float progressBegin_ = 0.0f;  // the current stage within it (setStage)
  float progressEnd_ = 1.0f;
  std::atomic<float> reported_{0.0f};  // highest progress reported so far
};

}  // namespace orogen
