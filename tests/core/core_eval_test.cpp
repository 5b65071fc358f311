// Evaluation of the core algorithms: cancellation promptness, progress, the node-chain cache, per-node
// timings, stats determinism and parameter validation messages.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "core/evaluator.hpp"
#include "test_util.hpp"

namespace orogen {
namespace {

using Clock = std::chrono::steady_clock;
using testutil::eval;
using testutil::oneNode;

// Starts evaluating, cancels after `after`, returns how long evaluate() took to return after the cancel.
double cancelLatencyMs(const Document& d, std::chrono::milliseconds after, bool& wasCancelled) {
  CancelToken token;
  EvalOptions opt;
  opt.cancel = &token;
  std::atomic<bool> started{false};
  opt.progress = [&](float) { started.store(true); };
  Clock::time_point cancelledAt;
  std::thread canceller([&] {
    while (!started.load()) std::this_thread::yield();
    std::this_thread::sleep_for(after);
    cancelledAt = Clock::now();
    token.cancel();
  });
  auto r = evaluate(d, opt);
  const auto returned = Clock::now();
  canceller.join();
  wasCancelled = !r && r.error().isCancelled();
  return std::chrono::duration<double, std::milli>(returned - cancelledAt).count();
}

// The requirement is 50 ms in a Release build; sanitizer builds run several times slower, so they get slack.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr double kCancelLimitMs = 200.0;
#else
constexpr double kCancelLimitMs = 50.0;
#endif

TEST(Cancel, PromptAt4097ForNoiseAndSubdivision) {
  for (const char* type : {"fbm", "diamond-square"}) {
    Document d = oneNode(type, 4097, 4097);  // fbm: the default 8 octaves
    bool cancelled = false;
    const double ms = cancelLatencyMs(d, std::chrono::milliseconds(5), cancelled);
    EXPECT_TRUE(cancelled) << type;
    EXPECT_LE(ms, kCancelLimitMs) << type << ": cancel took " << ms << " ms";
  }
}

TEST(Cancel, BeforeStartReturnsCancelledForEveryAlgorithm) {
  for (const std::string& type : testutil::coreTypes()) {
    Document d = testutil::withInput(type, 33, 33);
    CancelToken token;
    token.cancel();
    EvalOptions opt;
    opt.cancel = &token;
    auto r = evaluate(d, opt);
    ASSERT_FALSE(r) << type;
    EXPECT_TRUE(r.error().isCancelled()) << type;
  }
}

TEST(Progress, StaysInUnitRangeAndReachesOne) {
  Document d = oneNode("fbm", 257, 257);
  ASSERT_TRUE(d.addNode("terrace"));
  std::atomic<int> calls{0};
  std::atomic<bool> outOfRange{false};
  std::atomic<float> last{0.0f};
  EvalOptions opt;
  opt.threads = 1;  // one thread: reports arrive in order, so they must never go back
  std::atomic<bool> wentBack{false};
  opt.progress = [&](float p) {
    ++calls;
    if (!(p >= 0.0f && p <= 1.0f)) outOfRange = true;
    if (p < last.load()) wentBack = true;
    last = p;
  };
  ASSERT_TRUE(evaluate(d, opt));
  EXPECT_GT(calls.load(), 10);
  EXPECT_FALSE(outOfRange.load());
  EXPECT_FALSE(wentBack.load());
  EXPECT_EQ(last.load(), 1.0f);
}

Document threeNodeStack() {
  Document d = oneNode("fbm", 129, 129, {"octaves=6"});
  EXPECT_TRUE(d.addNode("ridged"));
  EXPECT_TRUE(d.applySetting("ridged.blend=add"));
  EXPECT_TRUE(d.applySetting("ridged.weight=0.3"));
  EXPECT_TRUE(d.addNode("terrace"));
  return d;
}

TEST(Cache, ChangingTheLastNodeReevaluatesOnlyIt) {
  Document d = threeNodeStack();
  EvalCache cache;
  EvalOptions opt;
  opt.cache = &cache;
  auto first = evaluate(d, opt);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->timings.size(), 3u);
  for (const auto& t : first->timings) EXPECT_FALSE(t.cached);
  ASSERT_TRUE(d.applySetting("terrace.smoothness=0.6"));
  auto second = evaluate(d, opt);
  ASSERT_TRUE(second);
  EXPECT_TRUE(second->timings[0].cached);
  EXPECT_TRUE(second->timings[1].cached);
  EXPECT_FALSE(second->timings[2].cached);
  EXPECT_EQ(second->timings[2].nodeId, "terrace");
  EXPECT_EQ(*second->heightmap, eval(d)) << "cached result equals a fresh evaluation";
  // Changing the first node invalidates everything below it.
  ASSERT_TRUE(d.applySetting("fbm.seed=4"));
  auto third = evaluate(d, opt);
  ASSERT_TRUE(third);
  for (const auto& t : third->timings) EXPECT_FALSE(t.cached);
  EXPECT_EQ(cache.size(), 3u);
}

TEST(Timings, OnePerEnabledNodeInOrderWithCachedFlagsAndASumWithinTheTotal) {
  // Big enough that every node does measurable work; a disabled node in the middle gets no timing.
  Document d = oneNode("fbm", 513, 513, {"octaves=6"});
  ASSERT_TRUE(d.addNode("perlin"));
  d.nodes.back().enabled = false;
  ASSERT_TRUE(d.addNode("ridged"));
  ASSERT_TRUE(d.applySetting("ridged.blend=add"));
  ASSERT_TRUE(d.addNode("terrace"));
  const std::vector<std::string> ids = {"fbm", "ridged", "terrace"};
  EvalCache cache;
  EvalOptions opt;
  opt.cache = &cache;
  const auto check = [&](const EvalResult& r, const std::vector<bool>& cached, const char* what) {
    SCOPED_TRACE(what);
    ASSERT_EQ(r.timings.size(), ids.size()) << "one timing per enabled node";
    double sum = 0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const NodeTiming& t = r.timings[i];
      EXPECT_EQ(t.nodeId, ids[i]) << "timing " << i << ": document order";
      EXPECT_EQ(t.cached, cached[i]) << t.nodeId;
      EXPECT_GE(t.milliseconds, 0.0) << t.nodeId;
      if (!t.cached) {
        EXPECT_GT(t.milliseconds, 0.0) << t.nodeId << " did real work at 513x513";
      }
      sum += t.milliseconds;
    }
    // The node runs are disjoint parts of the evaluation (a little slack for rounding only).
    EXPECT_LE(sum, r.totalMilliseconds + 1e-6) << "per-node times add up to more than the whole";
    EXPECT_GT(r.totalMilliseconds, 0.0);
  };
  auto first = evaluate(d, opt);
  ASSERT_TRUE(first);
  check(*first, {false, false, false}, "first evaluation");
  auto again = evaluate(d, opt);
  ASSERT_TRUE(again);
  check(*again, {true, true, true}, "unchanged: everything from the cache");
  EXPECT_LT(again->timings[0].milliseconds, first->timings[0].milliseconds)
      << "a cache hit costs less than 6 octaves of fBm at 513x513";
  ASSERT_TRUE(d.applySetting("terrace.steps=5"));
  auto edited = evaluate(d, opt);
  ASSERT_TRUE(edited);
  check(*edited, {true, true, false}, "last node edited");
  ASSERT_TRUE(d.applySetting("ridged.weight=0.4"));
  auto middle = evaluate(d, opt);
  ASSERT_TRUE(middle);
  check(*middle, {true, false, false}, "middle node edited");
  // The disabled node does not count even when enabled ones around it change; without a cache nothing is
  // cached.
  auto fresh = evaluate(d);
  ASSERT_TRUE(fresh);
  check(*fresh, {false, false, false}, "no cache");
}

TEST(Stats, BitIdenticalForAnyThreadCountAndMatchesDirectSums) {
  const Heightmap m = eval(oneNode("fbm", 301, 173));
  RowRunner one(1), three(3);
  const HeightStats a = computeStats(m, &one);
  const HeightStats b = computeStats(m, &three);
  const HeightStats c = computeStats(m);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.stddev, b.stddev);
  EXPECT_EQ(a.histogram, b.histogram);
  EXPECT_EQ(a.mean, c.mean);
  double sum = 0, sq = 0;
  float mn = std::numeric_limits<float>::infinity(), mx = -mn;
  for (float v : m.data()) {
    sum += v;
    sq += double(v) * v;
    mn = std::min(mn, v);
    mx = std::max(mx, v);
  }
  const double n = double(m.sampleCount());
  EXPECT_EQ(a.min, mn);
  EXPECT_EQ(a.max, mx);
  EXPECT_NEAR(a.mean, sum / n, 1e-9);
  EXPECT_NEAR(a.stddev, std::sqrt(sq / n - (sum / n) * (sum / n)), 1e-7);
  std::uint64_t total = 0;
  for (auto h : a.histogram) total += h;
  EXPECT_EQ(total, m.sampleCount());
}

TEST(Params, BadValuesRejectedWithNodeKeyValueAndRange) {
  Document d = oneNode("fbm", 17, 17);
  ASSERT_TRUE(d.addNode("terrace"));
  ASSERT_TRUE(d.addNode("diamond-square"));
  const auto expectError = [&](const std::string& assignment, const std::string& message) {
    auto st = d.applySetting(assignment);
    ASSERT_FALSE(st) << assignment;
    EXPECT_EQ(st.error().describe(), message) << assignment;
    EXPECT_EQ(st.error().exitCode(), 2) << assignment;
  };
  expectError("fbm.octaves=17",
              "node 'fbm': parameter 'octaves': value 17 is out of range: must be an integer between 1 and 16");
  expectError("fbm.octaves=0",
              "node 'fbm': parameter 'octaves': value 0 is out of range: must be an integer between 1 and 16");
  expectError("terrace.steps=1",
              "node 'terrace': parameter 'steps': value 1 is out of range: must be an integer between 2 and 64");
  expectError("diamond-square.roughness=1.5",
              "node 'diamond-square': parameter 'roughness': value 1.5 is out of range: must be between 0 and 1");
  for (const char* bad : {"nan", "inf", "-inf"}) {
    auto st = d.applySetting(std::string("fbm.frequency=") + bad);
    ASSERT_FALSE(st) << bad;
    EXPECT_EQ(st.error().context().node, "fbm");
    EXPECT_EQ(st.error().context().parameter, "frequency");
  }
  auto unknown = d.applySetting("fbm.octave=3");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().describe().find("octave"), std::string::npos);
  // The document is unchanged by rejected values.
  EXPECT_EQ(d.nodes[0].params.getInt("octaves"), 8);
}

TEST(Evaluator, GeneratorOnTopNeedsNoInputAndBlendsBelow) {
  // A replace generator at full weight is its own field; add/subtract blend with the stack above.
  Document d = oneNode("perlin", 40, 40);
  const Heightmap p = eval(d);
  ASSERT_TRUE(d.addNode("fbm"));
  ASSERT_TRUE(d.applySetting("fbm.blend=add"));
  ASSERT_TRUE(d.applySetting("fbm.weight=0.5"));
  const Heightmap f = eval(oneNode("fbm", 40, 40));
  const Heightmap sum = eval(d);
  for (std::size_t i = 0; i < sum.sampleCount(); ++i)
    ASSERT_FLOAT_EQ(sum.data()[i], p.data()[i] + 0.5f * f.data()[i]);
}

}  // namespace
}  // namespace orogen
