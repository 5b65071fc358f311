// The editor's comparison model (ui/comparison.hpp), headless: sides, statistics, modes, the legend range,
// sides loaded on a worker, exit.
#include "ui/comparison.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace orogen::ui {
namespace {

ComparisonSide flatSide(std::string label, int w, int h, float value, double sizeMetres = 1000.0, double maxH = 1000.0) {
  ComparisonSide s;
  s.label = std::move(label);
  s.terrain.width = w;
  s.terrain.height = h;
  s.terrain.sizeMetres = sizeMetres;
  s.terrain.maxHeightMetres = maxH;
  auto m = std::make_shared<Heightmap>(w, h, s.terrain.extent(), value);
  s.heights = std::move(m);
  return s;
}

// Waits (at most 60 s) for a requested comparison to start or fail.
std::optional<Status> waitPoll(Comparison& c) {
  for (int i = 0; i < 6000; ++i) {
    if (auto st = c.poll()) return st;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

TEST(Comparison, StatsModesAndRange) {
  Comparison c;
  EXPECT_FALSE(c.active());
  EXPECT_EQ(c.mode(), Comparison::Mode::Difference);  // the default view
  ComparisonSide a = flatSide("A", 3, 3, 0.5f);
  ComparisonSide b = flatSide("B", 3, 3, 0.5f);
  auto hb = std::make_shared<Heightmap>(*b.heights);
  hb->at(0, 0) = 0.25f;   // -250 m
  hb->at(2, 2) = 0.625f;  // +125 m
  b.heights = hb;
  const std::uint64_t s0 = c.serial();
  ASSERT_TRUE(c.start(a, b));
  EXPECT_TRUE(c.active());
  EXPECT_GT(c.serial(), s0);
  EXPECT_DOUBLE_EQ(c.stats().meanMetres, -125.0 / 9.0);
  EXPECT_DOUBLE_EQ(c.stats().minMetres, -250.0);
  EXPECT_DOUBLE_EQ(c.stats().maxMetres, 125.0);
  EXPECT_DOUBLE_EQ(c.stats().maxAbsMetres, 250.0);
  EXPECT_DOUBLE_EQ(c.stats().rmseMetres, std::sqrt((62500.0 + 15625.0) / 9.0));
  ASSERT_TRUE(c.difference());
  EXPECT_FLOAT_EQ(c.difference()->at(0, 0), -250.0f);
  EXPECT_FLOAT_EQ(c.difference()->at(1, 1), 0.0f);
  EXPECT_FALSE(c.bResampled());
  EXPECT_DOUBLE_EQ(c.legendRange(), 250.0);  // niceRange(250) = 250 (2.5 x 10^2)

  // Mode changes are what the views follow; setting the same mode changes nothing.
  std::uint64_t s = c.serial();
  c.setMode(Comparison::Mode::SideBySide);
  EXPECT_EQ(c.mode(), Comparison::Mode::SideBySide);
  EXPECT_GT(c.serial(), s);
  s = c.serial();
  c.setMode(Comparison::Mode::SideBySide);
  EXPECT_EQ(c.serial(), s);
  c.setMode(Comparison::Mode::BOnly);
  c.setMode(Comparison::Mode::AOnly);
  EXPECT_EQ(c.mode(), Comparison::Mode::AOnly);
  EXPECT_GT(c.serial(), s);

  // The legend: the user's range, 0 (or nonsense) back to automatic.
  c.setLegendRange(50.0);
  EXPECT_DOUBLE_EQ(c.legendRange(), 50.0);
  c.setLegendRange(-3.0);
  EXPECT_DOUBLE_EQ(c.legendRange(), 250.0);

  // The difference's colours over the map and over a 5x5 copy (the viewport's quick picture).
  const std::vector<float> rgb = c.differenceAlbedo(3, 3);
  ASSERT_EQ(rgb.size(), 27u);
  EXPECT_FLOAT_EQ(rgb[0], 33.0f / 255.0f);  // -250 m at range 250: the ramp's blue
  EXPECT_FLOAT_EQ(rgb[1], 102.0f / 255.0f);
  EXPECT_FLOAT_EQ(rgb[3 * 4], 1.0f);        // 0 m: white
  EXPECT_EQ(c.differenceAlbedo(5, 5).size(), 75u);

  s = c.serial();
  c.exit();
  EXPECT_FALSE(c.active());
  EXPECT_GT(c.serial(), s);
  EXPECT_FALSE(c.difference());
}

TEST(Comparison, RefusesOtherGroundAndKeepsState) {
  Comparison c;
  ASSERT_TRUE(c.start(flatSide("A", 3, 3, 0.5f), flatSide("B", 3, 3, 0.25f)));
  const std::uint64_t s = c.serial();
  auto st = c.start(flatSide("A", 3, 3, 0.5f), flatSide("B", 3, 3, 0.5f, 2000.0));
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().describe(), "A is 1000 m wide, B is 2000 m: terrains of different sizes in metres are not compared");
  EXPECT_TRUE(c.active());  // the previous comparison stays
  EXPECT_EQ(c.serial(), s);
  EXPECT_DOUBLE_EQ(c.stats().meanMetres, -250.0);
  Comparison d;
  EXPECT_FALSE(d.start(flatSide("A", 3, 3, 0.5f), flatSide("B", 3, 3, 0.5f, 1000.0, 500.0)));
  EXPECT_FALSE(d.active());
}

TEST(Comparison, OtherResolutionIsResampledOntoA) {
  Comparison c;
  ComparisonSide b = flatSide("B", 3, 3, 0.0f);
  auto hb = std::make_shared<Heightmap>(*b.heights);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) hb->at(x, y) = 0.5f * float(x);  // 0, 0.5, 1 across
  b.heights = hb;
  ASSERT_TRUE(c.start(flatSide("A", 5, 5, 0.0f), b));
  EXPECT_TRUE(c.bResampled());
  EXPECT_EQ(c.stats().width, 5);
  // On A's grid B is 0, 0.25, 0.5, 0.75, 1 across: d = 0, 250, 500, 750, 1000 m.
  EXPECT_DOUBLE_EQ(c.stats().meanMetres, 500.0);
  EXPECT_DOUBLE_EQ(c.stats().maxMetres, 1000.0);
  EXPECT_FLOAT_EQ(c.difference()->at(1, 3), 250.0f);
}

TEST(Comparison, SidesLoadedOnAWorker) {
  Document doc;
  doc.terrain.width = doc.terrain.height = 33;
  ASSERT_TRUE(doc.addNode("fbm"));
  Document changed = doc;
  ASSERT_TRUE(changed.applySetting(changed.nodes.back().id + ".octaves=2"));
  Comparison c;
  auto a = evaluateSide(doc, "doc");
  ASSERT_TRUE(a) << a.error().describe();
  EXPECT_EQ(a->heights->width(), 33);
  c.request(Comparison::ready(*a), [changed](const CancelToken& cancel) { return evaluateSide(changed, "changed", 0, &cancel); });
  EXPECT_TRUE(c.loading());
  auto st = waitPoll(c);
  ASSERT_TRUE(st.has_value());
  ASSERT_TRUE(*st) << st->error().describe();
  EXPECT_FALSE(c.loading());
  EXPECT_TRUE(c.active());
  EXPECT_EQ(c.b().label, "changed");
  EXPECT_GT(c.stats().maxAbsMetres, 1.0);  // octaves 2 against the default: a real difference

  // The same document on both sides: zero.
  c.request([doc](const CancelToken& cancel) { return evaluateSide(doc, "again", 0, &cancel); }, Comparison::ready(*a));
  st = waitPoll(c);
  ASSERT_TRUE(st && *st);
  EXPECT_EQ(c.stats().maxAbsMetres, 0.0);
  EXPECT_EQ(c.a().label, "again");

  // A side that fails names its side; the comparison on screen stays.
  c.request(Comparison::ready(*a), [](const CancelToken&) -> Result<ComparisonSide> { return Error("cannot open project"); });
  st = waitPoll(c);
  ASSERT_TRUE(st.has_value());
  ASSERT_FALSE(*st);
  EXPECT_EQ(st->error().describe(), "B: cannot open project");
  EXPECT_TRUE(c.active());
}

// A gate a side's job waits at: the test decides when the background work may finish, so what the UI-thread
// calls do meanwhile is checked without timing anything. The wait is bounded (kGateLimit) only so that code
// that waits on the job (the old std::future replacement) ends the test with a failure instead of a hang.
constexpr auto kGateLimit = std::chrono::seconds(20);
struct Gate {
  std::mutex mutex;
  std::condition_variable cv;
  bool open = false, entered = false;
  std::atomic<bool> finished{false}, sawCancel{false};
  void enterAndWait(const CancelToken& cancel) {
    std::unique_lock lock(mutex);
    entered = true;
    cv.notify_all();
    cv.wait_for(lock, kGateLimit, [&] { return open; });
    sawCancel = cancel.cancelled();
    finished = true;
  }
  void waitEntered() {
    std::unique_lock lock(mutex);
    cv.wait(lock, [&] { return entered; });
  }
  void release() {
    std::lock_guard lock(mutex);
    open = true;
    cv.notify_all();
  }
};

// Compare started twice in a row (issue 26 item 10): the second request() returns while the first one's
// evaluation is still held at its gate (the old code replaced a std::async future, whose destructor waited
// for the evaluation to end), cancels it, and only the second comparison reaches the screen.
TEST(Comparison, ASecondRequestDoesNotWaitForTheFirst) {
  Comparison c;
  Gate gate;
  c.request(
      [&gate](const CancelToken& cancel) -> Result<ComparisonSide> {
        gate.enterAndWait(cancel);
        return flatSide("first", 3, 3, 0.5f);
      },
      Comparison::ready(flatSide("B", 3, 3, 0.25f)));
  gate.waitEntered();
  c.request(Comparison::ready(flatSide("second", 3, 3, 0.5f)), Comparison::ready(flatSide("B", 3, 3, 0.75f)));
  EXPECT_FALSE(gate.finished) << "request() waited for the previous request's evaluation";
  EXPECT_TRUE(c.loading());
  EXPECT_EQ(c.stopping(), 1u);  // the first one: cancelled, still running
  gate.release();
  auto st = waitPoll(c);
  ASSERT_TRUE(st && *st);
  EXPECT_EQ(c.a().label, "second");
  EXPECT_DOUBLE_EQ(c.stats().meanMetres, 250.0);
  while (c.stopping() > 0) {  // reaped by poll() once its thread ended
    (void)c.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(gate.sawCancel);
  EXPECT_FALSE(c.poll().has_value());  // the first comparison's result never arrives
  EXPECT_EQ(c.a().label, "second");
}

// Cancel (the Compare window's button): returns at once, the evaluation sees the cancel, the comparison on
// screen stays, and nothing arrives later.
TEST(Comparison, CancelStopsALoadWithoutWaiting) {
  Comparison c;
  ASSERT_TRUE(c.start(flatSide("A", 3, 3, 0.5f), flatSide("B", 3, 3, 0.25f)));
  const std::uint64_t serial = c.serial();
  Gate gate;
  c.request(Comparison::ready(flatSide("A2", 3, 3, 0.5f)), [&gate](const CancelToken& cancel) -> Result<ComparisonSide> {
    gate.enterAndWait(cancel);
    if (cancel.cancelled()) return Error::cancelled();
    return flatSide("B2", 3, 3, 0.0f);
  });
  gate.waitEntered();
  c.cancel();
  EXPECT_FALSE(gate.finished) << "cancel() waited for the evaluation";
  EXPECT_FALSE(c.loading());
  gate.release();
  while (c.stopping() > 0) {
    EXPECT_FALSE(c.poll().has_value());
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(gate.sawCancel);
  EXPECT_EQ(c.serial(), serial);
  EXPECT_EQ(c.b().label, "B");
  // A real evaluation cancelled mid-way ends with Error::cancelled() from evaluateSide.
  CancelToken t;
  t.cancel();
  Document doc;
  doc.terrain.width = doc.terrain.height = 33;
  ASSERT_TRUE(doc.addNode("fbm"));
  auto r = evaluateSide(doc, "x", 0, &t);
  ASSERT_FALSE(r);
  EXPECT_TRUE(r.error().isCancelled());
}

// B - A is computed on the worker: request() with two ready sides returns before the difference exists (the
// old code computed it in Comparison::start() on the UI thread, also when the current side followed an edit).
TEST(Comparison, TheDifferenceIsComputedOffTheCallingThread) {
  Comparison c;
  Gate gate;
  c.request(Comparison::ready(flatSide("A", 65, 65, 0.5f)), [&gate](const CancelToken& cancel) -> Result<ComparisonSide> {
    gate.enterAndWait(cancel);
    return flatSide("B", 65, 65, 0.25f);
  });
  gate.waitEntered();
  EXPECT_FALSE(c.poll().has_value());  // poll() does not wait for the worker either
  EXPECT_FALSE(c.active());
  EXPECT_FALSE(c.difference());
  gate.release();
  c.waitForRequest();
  auto st = c.poll();
  ASSERT_TRUE(st && *st);
  ASSERT_TRUE(c.difference());
  EXPECT_FLOAT_EQ(c.difference()->at(10, 10), -250.0f);
}

}  // namespace
}  // namespace orogen::ui
