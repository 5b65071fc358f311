#include "ui/eval_scheduler.hpp"

#include <gtest/gtest.h>

namespace orogen::ui {
namespace {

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
  EvalScheduler s;
  // A slow job (many big nodes), then a newer one: the slow one is cancelled, the newer one's result shown.
  Document slow = bigDoc(2049, 40);
  s.submit(slow, 1, EvalQuality::Full);
  while (s.status().jobsStarted == 0) std::this_thread::yield();
  Document fast = bigDoc(65, 1);
  ASSERT_TRUE(fast.nodes[0].params.set("height", 0.25).ok());
  s.submit(bigDoc(65, 2), 2, EvalQuality::Full);  // replaced while waiting: never runs
  s.submit(fast, 3, EvalQuality::Full);
  s.waitIdle();
  auto out = s.takeResult();
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->revision, 3u);
  ASSERT_TRUE(out->result.ok());
  EXPECT_FLOAT_EQ(out->result->heightmap->at(1, 1), 0.25f);
  const EvalStatus st = s.status();
  EXPECT_EQ(st.jobsCancelled, 1u);
  EXPECT_EQ(st.jobsStarted, 2u);  // revision 2 was dropped before it started
  EXPECT_EQ(st.maxConcurrent, 1);
  EXPECT_FALSE(st.busy);
  EXPECT_FALSE(s.takeResult().has_value());  // taken already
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
  bad.nodes[0].inputs.input = "missing";
  s.submit(bad, 1, EvalQuality::Full);
  s.waitIdle();
  auto out = s.takeResult();
  ASSERT_TRUE(out.has_value());
  EXPECT_FALSE(out->result.ok());
  EXPECT_GE(wakes.load(), 1);
}

TEST(EvalScheduler, DestructorCancelsRunningWork) {
  const auto t0 = EvalClock::now();
  {
    EvalScheduler s;
    s.submit(bigDoc(4097, 40), 1, EvalQuality::Full);
    while (s.status().jobsStarted == 0) std::this_thread::yield();
  }
  EXPECT_LT(std::chrono::duration<double>(EvalClock::now() - t0).count(), 5.0);
}

}  // namespace
}  // namespace orogen::ui
