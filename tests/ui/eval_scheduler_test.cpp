#include "ui/eval_scheduler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace orogen::ui {
namespace {

using namespace std::chrono_literals;

// A filter whose runs the test controls, seen from inside the evaluation. Each run is tagged by its
// document's seed. A run records that it started and how many runs were inside run() at once, then waits
// until the test releases its tag, or (unless the tag is held) until its cancel token is set, or until a safety
// timeout passes (so a broken scheduler makes a test fail instead of hang). It records whether it saw its
// cancel token set, and returns cancelled if so, else fills input + 0.25.
class ProbeFilter final : public NodeType {
 public:
  struct Run {
    std::uint32_t tag = 0;
    bool sawCancel = false;
    bool timedOut = false;
    bool finished = false;
  };
  static constexpr auto kSafetyTimeout = 30s;  // only turns a hang into a failure (loaded or sanitizer CI)

  std::string_view type() const override { return "test-probe"; }
  std::string_view label() const override { return "Probe (test)"; }
  std::string_view help() const override { return "test only"; }
  NodeCategory category() const override { return NodeCategory::Filter; }
  std::span<const ParamSpec> ownParams() const override { return {}; }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> outputs) const override {
    Heightmap& out = *outputs[0];
    const std::uint32_t tag = ctx.terrain.seed;
    std::size_t me = 0;
    {
      std::lock_guard lock(mutex_);
      me = runs_.size();
      runs_.push_back({tag});
      maxInside_ = std::max(maxInside_, ++inside_);
    }
    changed_.notify_all();
    const auto deadline = std::chrono::steady_clock::now() + kSafetyTimeout;
    bool sawCancel = false, timedOut = false;
    for (;;) {
      {
        std::lock_guard lock(mutex_);
        if (ctx.rows.cancelled() && !sawCancel) {
          sawCancel = runs_[me].sawCancel = true;
          changed_.notify_all();
        }
        if (released_.count(tag) || (sawCancel && !held_.count(tag))) break;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        timedOut = true;
        break;
      }
      std::this_thread::sleep_for(1ms);
    }
    {
      std::lock_guard lock(mutex_);
      runs_[me].timedOut = timedOut;
      runs_[me].finished = true;
      --inside_;
    }
    changed_.notify_all();
    if (ctx.rows.cancelled()) return Error::cancelled();
    ctx.rows.forRows(out.height(), [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < out.width(); ++x) out.row(y)[x] = ctx.input->row(y)[x] + 0.25f;
    });
    return {};
  }

  // Test side.
  void release(std::uint32_t tag) {
    {
      std::lock_guard lock(mutex_);
      released_.insert(tag);
    }
    changed_.notify_all();
  }
  void hold(std::uint32_t tag) {  // keep running after a cancel, until released
    std::lock_guard lock(mutex_);
    held_.insert(tag);
  }
  // Waits (at most the safety timeout) until `pred(runs)` holds; returns whether it did.
  template <class Pred>
  bool waitFor(Pred pred) const {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, kSafetyTimeout + 2s, [&] { return pred(runs_); });
  }
  bool waitStarted(std::uint32_t tag) const {
    return waitFor([&](const std::vector<Run>& runs) {
      return std::any_of(runs.begin(), runs.end(), [&](const Run& r) { return r.tag == tag; });
    });
  }
  bool waitCancelSeen(std::uint32_t tag) const {
    return waitFor([&](const std::vector<Run>& runs) {
      return std::any_of(runs.begin(), runs.end(), [&](const Run& r) { return r.tag == tag && r.sawCancel; });
    });
  }
  std::vector<Run> runs() const {
    std::lock_guard lock(mutex_);
    return runs_;
  }
  std::vector<std::uint32_t> startedTags() const {
    std::vector<std::uint32_t> tags;
    for (const Run& r : runs()) tags.push_back(r.tag);
    return tags;
  }
  int inside() const {
    std::lock_guard lock(mutex_);
    return inside_;
  }
  int maxInside() const {
    std::lock_guard lock(mutex_);
    return maxInside_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  mutable std::vector<Run> runs_;
  mutable int inside_ = 0;
  mutable int maxInside_ = 0;
  std::set<std::uint32_t> released_;
  std::set<std::uint32_t> held_;
};

Document probeDoc(const ProbeFilter& probe, std::uint32_t tag) {
  Document d;
  d.terrain.width = d.terrain.height = 33;
  d.terrain.seed = tag;
  Node n;
  n.id = n.name = "probe";
  n.type = &probe;
  n.params = ParamSet(probe.schema());
  d.nodes.push_back(std::move(n));
  d.output = PortRef{"probe", {}};
  return d;
}

Document bigDoc(int side, int nodes) {
  Document d;
  d.terrain.width = d.terrain.height = side;
  for (int i = 0; i < nodes; ++i) EXPECT_TRUE(d.addNode("constant").ok());
  return d;
}

TEST(EvalScheduler, PreviewSizeKeepsAspectAndOddSizes) {
  TerrainSettings t;
  t.width = 1025;
  t.height = 513;
  EXPECT_EQ(EvalScheduler::previewSize(t, 257), std::make_pair(257, 129));
  t.width = t.height = 129;
  EXPECT_EQ(EvalScheduler::previewSize(t, 257), std::make_pair(129, 129));
}

TEST(EvalScheduler, LatestWinsAndStaleFullJobsAreCancelled) {
  ProbeFilter probe;
  EvalScheduler s;
  // Full job 1 runs (and keeps running after its cancel until released, so 2 and 3 are both submitted while
  // it runs); 2 is replaced by 3 while waiting and never starts; 1 sees its cancel token set; 3 runs.
  probe.hold(1);
  probe.release(3);
  s.submit(probeDoc(probe, 1), 1, EvalQuality::Full);
  ASSERT_TRUE(probe.waitStarted(1));
  s.submit(probeDoc(probe, 2), 2, EvalQuality::Full);
  s.submit(probeDoc(probe, 3), 3, EvalQuality::Full);
  EXPECT_TRUE(probe.waitCancelSeen(1)) << "the stale running full job was not cancelled";
  probe.release(1);
  s.waitIdle();
  auto out = s.takeResult();
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->revision, 3u);
  ASSERT_TRUE(out->result.ok()) << out->result.error().describe();
  EXPECT_FLOAT_EQ(out->result->heightmap->at(1, 1), 0.25f);
  EXPECT_EQ(probe.startedTags(), (std::vector<std::uint32_t>{1, 3})) << "2 was replaced before it started";
  const EvalStatus st = s.status();
  EXPECT_EQ(st.jobsCancelled, 1u);
  EXPECT_EQ(st.jobsStarted, 2u);
  EXPECT_FALSE(st.busy);
  EXPECT_FALSE(s.takeResult().has_value());  // taken already
}

TEST(EvalScheduler, NoTwoEvaluationsAtOnceAndSubmitDoesNotWaitForTheRunningJob) {
  ProbeFilter probe;
  EvalScheduler s;
  // A running preview is left to finish (a drag keeps showing pictures): a full job submitted meanwhile must
  // wait for it, not run beside it, and submit() itself must return at once.
  s.submit(probeDoc(probe, 1), 1, EvalQuality::Preview);
  ASSERT_TRUE(probe.waitStarted(1));
  probe.release(2);
  const auto t0 = std::chrono::steady_clock::now();
  s.submit(probeDoc(probe, 2), 2, EvalQuality::Full);
  const double submitMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  {
    const auto runs = probe.runs();
    ASSERT_EQ(runs.size(), 1u) << "the full job started while the preview was still running";
    EXPECT_FALSE(runs[0].finished) << "submit() returned only after the running preview had ended (it waited "
                                   << submitMs << " ms)";
  }
  std::this_thread::sleep_for(100ms);  // time for a (wrong) second evaluation to start
  EXPECT_EQ(probe.inside(), 1);
  EXPECT_EQ(probe.startedTags(), (std::vector<std::uint32_t>{1})) << "job 2 ran beside the running preview";
  EXPECT_TRUE(s.status().busy);
  probe.release(1);
  s.waitIdle();
  EXPECT_EQ(probe.startedTags(), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(probe.maxInside(), 1) << "two evaluations ran at once";
  for (const auto& r : probe.runs()) {
    EXPECT_FALSE(r.sawCancel) << "job " << r.tag << ": a running preview is not cancelled";
    EXPECT_FALSE(r.timedOut) << "job " << r.tag;
  }
  auto out = s.takeResult();
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->revision, 2u) << "latest wins: the preview's older result is not shown after it";
  EXPECT_EQ(out->quality, EvalQuality::Full);
  EXPECT_EQ(s.status().maxConcurrent, 1);
}

TEST(EvalScheduler, ASlowRunningPreviewIsCancelledByANewerSubmit) {
  ProbeFilter probe;
  EvalScheduler s;  // grace 250 ms
  probe.hold(1);
  probe.release(2);
  s.submit(probeDoc(probe, 1), 1, EvalQuality::Preview);
  ASSERT_TRUE(probe.waitStarted(1));
  std::this_thread::sleep_for(400ms);  // a slow preview (an erosion node)
  s.submit(probeDoc(probe, 2), 2, EvalQuality::Preview);
  EXPECT_TRUE(probe.waitCancelSeen(1)) << "the slow stale preview was left running";
  probe.release(1);
  s.waitIdle();
  auto out = s.takeResult();
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->revision, 2u);
  EXPECT_EQ(s.status().jobsCancelled, 1u);
}

TEST(EvalScheduler, PreviewRunsAtReducedResolution) {
  EvalScheduler::Options o;
  o.previewMaxSide = 65;
  EvalScheduler s(o);
  s.submit(bigDoc(513, 1), 1, EvalQuality::Preview);
  s.waitIdle();
  auto out = s.takeResult();
  ASSERT_TRUE(out && out->result.ok());
  EXPECT_EQ(out->quality, EvalQuality::Preview);
  EXPECT_EQ(out->result->heightmap->width(), 65);
}

TEST(EvalScheduler, ErrorsAreReportedAndWakeIsCalled) {
  EvalScheduler s;
  std::atomic<int> wakes{0};
  s.setWakeCallback([&] { ++wakes; });
  Document bad = bigDoc(33, 1);
  bad.nodes[0].link(kInputKey) = PortRef::parse("missing");
  s.submit(bad, 1, EvalQuality::Full);
  s.waitIdle();
  auto out = s.takeResult();
  ASSERT_TRUE(out.has_value());
  EXPECT_FALSE(out->result.ok());
  EXPECT_GE(wakes.load(), 1);
}

TEST(EvalScheduler, DestructorCancelsRunningWork) {
  for (const EvalQuality quality : {EvalQuality::Full, EvalQuality::Preview}) {
    ProbeFilter probe;
    {
      EvalScheduler s;
      s.submit(probeDoc(probe, 1), 1, quality);
      ASSERT_TRUE(probe.waitStarted(1));
    }  // the destructor must cancel the running job (without a cancel it would run until the safety timeout)
    const auto runs = probe.runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_TRUE(runs[0].sawCancel) << (quality == EvalQuality::Full ? "full" : "preview")
                                   << ": the running job never saw its cancel token set";
    EXPECT_FALSE(runs[0].timedOut);
    EXPECT_TRUE(runs[0].finished) << "the destructor returned before the running job ended";
  }
}

TEST(EvalScheduler, CancelAllCancelsTheRunningJobAndDropsTheWaitingOne) {
  ProbeFilter probe;
  EvalScheduler s;
  probe.hold(1);
  s.submit(probeDoc(probe, 1), 1, EvalQuality::Preview);
  ASSERT_TRUE(probe.waitStarted(1));
  s.submit(probeDoc(probe, 2), 2, EvalQuality::Full);  // waits behind the preview
  s.cancelAll();
  EXPECT_TRUE(probe.waitCancelSeen(1));
  probe.release(1);
  s.waitIdle();
  EXPECT_EQ(probe.startedTags(), (std::vector<std::uint32_t>{1}));
  EXPECT_FALSE(s.takeResult().has_value()) << "cancelled jobs produce no output";
  EXPECT_EQ(s.status().jobsCancelled, 1u);
}

}  // namespace
}  // namespace orogen::ui
