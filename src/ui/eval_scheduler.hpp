// EvalScheduler: evaluates documents on one worker thread for the editor.
//
//   - latest wins: a submit() replaces any request still waiting, and cancels the running job (except a
//     preview younger than Options::previewGraceMs, left to finish so a slider drag keeps showing pictures);
//   - never two evaluations at once (one worker), so never two for the same target;
//   - preview then refine: a Preview request evaluates at a reduced resolution (EvalOptions width/height);
//     the caller submits Full when the drag ends. Preview and full keep separate EvalCaches (a cache keeps
//     only its last chain);
//   - each result carries the time of the edit that asked for it, so the UI can measure edit-to-screen
//     latency.
//
// Threads: submit(), takeResult(), status() from the UI thread; the optional wake callback is called from the
// worker thread (use it to wake an event loop, e.g. glfwPostEmptyEvent).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/evaluator.hpp"

namespace orogen::ui {

enum class EvalQuality { Preview, Full };

using EvalClock = std::chrono::steady_clock;

struct EvalOutput {
  std::uint64_t ticket = 0;         // submit() number that produced it
  std::uint64_t revision = 0;       // the caller's document revision
  EvalQuality quality = EvalQuality::Full;
  Result<EvalResult> result{Error("not evaluated")};
  EvalClock::time_point requested;  // when submit() was called
  double evalMilliseconds = 0.0;    // worker time for this job
  std::vector<PortRef> outputs;     // the outputs asked for (result->outputs holds them)
  // Full evaluations: the final terrain's thumbnail (Options::finalThumbnailSize), made on the worker (the
  // output node's own when it has that size), for the history; null otherwise.
  std::shared_ptr<const Thumbnail> finalThumbnail;
};

struct EvalStatus {
  bool busy = false;           // a job is running or waiting
  float progress = 0.0f;       // of the running job, [0, 1]
  double runningMilliseconds = 0.0;  // how long the running job has run
  EvalQuality quality = EvalQuality::Full;
  std::string node;            // the node the running job is working on (empty: none yet, or cached)
  std::uint64_t jobsStarted = 0;
  std::uint64_t jobsCancelled = 0;
  std::uint64_t jobsFinished = 0;
  int maxConcurrent = 0;       // most evaluations ever running at once (one worker: 1)
};

class EvalScheduler {
 public:
  struct Options {
    int threads = 0;            // EvalOptions::threads
    int previewMaxSide = 257;   // preview resolution: the document's, scaled down to at most this side
    // A submit() cancels the running job, except a preview that has run less than this (left to finish).
    int previewGraceMs = 250;
    // Full evaluations make a thumbnail of each node's height this many samples on a side (the graph
    // canvas), on the worker, kept in its cache with the node's maps; 0: none.
    int thumbnailSize = 64;
    // ... and of the final terrain this many samples on a side (EvalOutput::finalThumbnail); 0: none.
    int finalThumbnailSize = 64;
  };
  EvalScheduler();
  explicit EvalScheduler(Options options);
  ~EvalScheduler();  // cancels and joins
  EvalScheduler(const EvalScheduler&) = delete;
  EvalScheduler& operator=(const EvalScheduler&) = delete;

  void setWakeCallback(std::function<void()> wake);

  // Queues an evaluation of `document` (a copy), also returning the node `outputs` named (EvalOptions::outputs).
  // Returns its ticket (increasing).
  std::uint64_t submit(Document document, std::uint64_t revision, EvalQuality quality,
                       EvalClock::time_point requested = EvalClock::now(), std::vector<PortRef> outputs = {});
  // Cancels the running and waiting jobs.
  void cancelAll();

  // The newest finished job not yet taken, if it is newer than the last one taken (older results that
  // finished late are dropped). Cancelled jobs produce no output.
  std::optional<EvalOutput> takeResult();
  EvalStatus status() const;
  // Blocks until no job is running or waiting (tests, --frames runs).
  void waitIdle();

  // The resolution a preview of `settings` evaluates at.
  static std::pair<int, int> previewSize(const TerrainSettings& settings, int maxSide);

 private:
  struct Job {
    Document document;
    std::uint64_t ticket = 0;
    std::uint64_t revision = 0;
    EvalQuality quality = EvalQuality::Full;
    EvalClock::time_point requested;
    std::vector<PortRef> outputs;
  };
  void run();

  Options options_;
  mutable std::mutex mutex_;
  std::condition_variable wakeWorker_;
  std::condition_variable idle_;
  std::optional<Job> pending_;
  bool running_ = false;
  EvalQuality runningQuality_ = EvalQuality::Full;
  EvalClock::time_point runningSince_;
  std::string runningNode_;
  std::optional<EvalOutput> finished_;
  std::uint64_t nextTicket_ = 1;
  std::uint64_t lastTaken_ = 0;
  bool stop_ = false;
  CancelToken cancel_;  // for the running job
  std::atomic<float> progress_{0.0f};
  std::atomic<int> concurrent_{0};
  EvalStatus counters_;
  std::function<void()> wake_;
  EvalCache previewCache_;  // worker thread only
  EvalCache fullCache_;     // worker thread only
  std::thread worker_;
};

}  // namespace orogen::ui
