#include "ui/eval_scheduler.hpp"

#include <algorithm>
#include <cmath>

namespace orogen::ui {

EvalScheduler::EvalScheduler() : EvalScheduler(Options{}) {}

EvalScheduler::EvalScheduler(Options options) : options_(options) { worker_ = std::thread([this] { run(); }); }

EvalScheduler::~EvalScheduler() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    pending_.reset();
    cancel_.cancel();
  }
  wakeWorker_.notify_all();
  worker_.join();
}

void EvalScheduler::setWakeCallback(std::function<void()> wake) {
  std::lock_guard lock(mutex_);
  wake_ = std::move(wake);
}

std::pair<int, int> EvalScheduler::previewSize(const TerrainSettings& t, int maxSide) {
  const int side = std::max(t.width, t.height);
  if (side <= maxSide) return {t.width, t.height};
  const double s = double(maxSide - 1) / double(side - 1);  // keeps 2^n+1 sizes 2^m+1
  const auto scaled = [&](int v) { return std::max(kMinSize, int(std::lround(double(v - 1) * s)) + 1); };
  return {scaled(t.width), scaled(t.height)};
}

std::uint64_t EvalScheduler::submit(Document document, std::uint64_t revision, EvalQuality quality,
                                    EvalClock::time_point requested, std::vector<PortRef> outputs) {
  std::lock_guard lock(mutex_);
  const std::uint64_t ticket = nextTicket_++;
  pending_ = Job{std::move(document), ticket, revision, quality, requested, std::move(outputs)};
  // The running job is stale now: cancel it, unless it is a preview that started moments ago (a fast preview
  // is left to finish so that a continuous drag still produces pictures; a slow one, e.g. an erosion node's,
  // is cancelled like a full job).
  const bool youngPreview = runningQuality_ == EvalQuality::Preview &&
                            EvalClock::now() - runningSince_ < std::chrono::milliseconds(options_.previewGraceMs);
  if (running_ && !youngPreview) cancel_.cancel();
  wakeWorker_.notify_all();
  return ticket;
}

void EvalScheduler::cancelAll() {
  std::lock_guard lock(mutex_);
  pending_.reset();
  if (running_) cancel_.cancel();
}

std::optional<EvalOutput> EvalScheduler::takeResult() {
  std::lock_guard lock(mutex_);
  if (!finished_ || finished_->ticket <= lastTaken_) return std::nullopt;
  lastTaken_ = finished_->ticket;
  std::optional<EvalOutput> out = std::move(finished_);
  finished_.reset();
  return out;
}

EvalStatus EvalScheduler::status() const {
  std::lock_guard lock(mutex_);
  EvalStatus s = counters_;
  s.busy = running_ || pending_.has_value();
  s.progress = running_ ? progress_.load() : 0.0f;
  s.quality = running_ ? runningQuality_ : (pending_ ? pending_->quality : EvalQuality::Full);
  if (running_) s.node = runningNode_;
  s.runningMilliseconds =
      running_ ? std::chrono::duration<double, std::milli>(EvalClock::now() - runningSince_).count() : 0.0;
  return s;
}

void EvalScheduler::waitIdle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return !running_ && !pending_; });
}

void EvalScheduler::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wakeWorker_.wait(lock, [&] { return stop_ || pending_.has_value(); });
    if (stop_) return;
    Job job = std::move(*pending_);
    pending_.reset();
    running_ = true;
    runningQuality_ = job.quality;
    runningSince_ = EvalClock::now();
    runningNode_.clear();
    cancel_.reset();
    progress_ = 0.0f;
    ++counters_.jobsStarted;
    lock.unlock();

    const int now = ++concurrent_;
    EvalOptions eo;
    eo.threads = options_.threads;
    eo.cancel = &cancel_;
    eo.progress = [this](float p) { progress_.store(p, std::memory_order_relaxed); };
    eo.nodeStarted = [this](const Node& n) {
      std::lock_guard nodeLock(mutex_);
      runningNode_ = n.name.empty() ? n.id : n.name;
    };
    eo.outputs = job.outputs;
    eo.histogram = true;  // the Info panel
    if (job.quality == EvalQuality::Preview) {
      const auto [w, h] = previewSize(job.document.terrain, options_.previewMaxSide);
      eo.width = w;
      eo.height = h;
      eo.cache = &previewCache_;
    } else {
      eo.cache = &fullCache_;
      eo.thumbnailSize = options_.thumbnailSize;
    }
    const auto t0 = EvalClock::now();
    Result<EvalResult> result = evaluate(job.document, eo);
    const double ms = std::chrono::duration<double, std::milli>(EvalClock::now() - t0).count();
    std::shared_ptr<const Thumbnail> finalThumbnail;
    if (result.ok() && job.quality == EvalQuality::Full && options_.finalThumbnailSize > 0 && result->heightmap) {
      // The output node's thumbnail is the final terrain's when that node ran (enabled) at the same size.
      // (Its height port: Document::output may name another port, whose thumbnail is not the height's.)
      const Node* out = job.document.outputNode();
      const int at = out ? job.document.indexOf(out->id) : -1;
      const auto& thumbs = result->thumbnails;
      if (out && out->enabled && job.document.output.port.empty() &&
          options_.thumbnailSize == options_.finalThumbnailSize && at >= 0 &&
          thumbs.size() == job.document.nodes.size() && thumbs[std::size_t(at)])
        finalThumbnail = thumbs[std::size_t(at)];
      else
        finalThumbnail = std::make_shared<const Thumbnail>(makeThumbnail(*result->heightmap, options_.finalThumbnailSize));
    }
    --concurrent_;

    lock.lock();
    counters_.maxConcurrent = std::max(counters_.maxConcurrent, now);
    const bool cancelled = !result.ok() && result.error().isCancelled();
    if (cancelled) {
      ++counters_.jobsCancelled;
    } else {
      ++counters_.jobsFinished;
      finished_ = EvalOutput{job.ticket, job.revision, job.quality, std::move(result), job.requested, ms,
                             std::move(job.outputs), std::move(finalThumbnail)};
    }
    // Wake the consumer before reporting idle, so waitIdle() returning implies the wake happened.
    if (std::function<void()> wake = wake_; wake && !cancelled) {
      lock.unlock();
      wake();
      lock.lock();
    }
    running_ = false;
    if (!pending_) idle_.notify_all();
  }
}

}  // namespace orogen::ui
