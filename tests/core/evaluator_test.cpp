#include "core/evaluator.hpp"

#include <gtest/gtest.h>

#include <atomic>

namespace orogen {
namespace {

Document twoConstants(double a, double b, const char* blend) {
  Document d;
  d.terrain.width = 65;
  d.terrain.height = 33;
  EXPECT_TRUE(d.addNode("constant"));
  EXPECT_TRUE(d.addNode("constant"));
  EXPECT_TRUE(d.nodes[0].params.set("height", a));
  EXPECT_TRUE(d.nodes[1].params.set("height", b));
  EXPECT_TRUE(d.nodes[1].params.setFromText("blend", blend));
  return d;
}

float evalAt(const Document& d, int x = 3, int y = 5) {
  auto r = evaluate(d);
  EXPECT_TRUE(r) << r.error().describe();
  return r->heightmap->at(x, y);
}

TEST(Evaluator, EmptyDocumentGivesFlatZeroAtDocumentSize) {
  Document d;
  d.terrain.width = 17;
  d.terrain.height = 9;
  auto r = evaluate(d);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->heightmap->width(), 17);
  EXPECT_EQ(r->heightmap->height(), 9);
  EXPECT_EQ(r->stats.max, 0.0f);
}

TEST(Evaluator, BlendModes) {
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "replace")), 0.25f);
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "add")), 0.75f);
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "subtract")), 0.25f);
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "multiply")), 0.125f);
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "max")), 0.5f);
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "min")), 0.25f);
}

TEST(Evaluator, WeightScalesContribution) {
  auto d = twoConstants(0.5, 0.25, "add");
  ASSERT_TRUE(d.nodes[1].params.set("weight", 0.5));
  EXPECT_FLOAT_EQ(evalAt(d), 0.625f);
  ASSERT_TRUE(d.nodes[1].params.set("weight", 0.0));
  EXPECT_FLOAT_EQ(evalAt(d), 0.5f);
}

TEST(Evaluator, DisabledNodesAreSkipped) {
  auto d = twoConstants(0.5, 0.25, "add");
  d.nodes[1].enabled = false;
  EXPECT_FLOAT_EQ(evalAt(d), 0.5f);
  auto r = evaluate(d);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->timings.size(), 1u);
}

TEST(Evaluator, MaskLimitsWhereANodeApplies) {
  Document d = twoConstants(0.5, 0.25, "add");
  ASSERT_TRUE(d.addNode("constant"));  // the mask: 0 everywhere
  std::swap(d.nodes[1], d.nodes[2]);  // order: base, mask, adder
  d.nodes[1].params = ParamSet(d.nodes[1].type->schema());
  ASSERT_TRUE(d.nodes[1].params.set("height", 0.0));
  d.nodes[2].inputs.input = d.nodes[0].id;
  d.nodes[2].inputs.mask = d.nodes[1].id;
  ASSERT_TRUE(d.validate());
  EXPECT_FLOAT_EQ(evalAt(d), 0.5f) << "mask 0: node has no effect";
  ASSERT_TRUE(d.nodes[1].params.set("height", 1.0));
  EXPECT_FLOAT_EQ(evalAt(d), 0.75f) << "mask 1: node applies fully";
  ASSERT_TRUE(d.nodes[1].params.set("height", 0.5));
  EXPECT_FLOAT_EQ(evalAt(d), 0.625f);
}

TEST(Evaluator, CacheReusesUnchangedPrefix) {
  auto d = twoConstants(0.5, 0.25, "add");
  EvalCache cache;
  EvalOptions opt;
  opt.cache = &cache;
  auto r1 = evaluate(d, opt);
  ASSERT_TRUE(r1);
  EXPECT_FALSE(r1->timings[0].cached);
  ASSERT_TRUE(d.nodes[1].params.set("height", 0.125));
  auto r2 = evaluate(d, opt);
  ASSERT_TRUE(r2);
  EXPECT_TRUE(r2->timings[0].cached);
  EXPECT_FALSE(r2->timings[1].cached);
  EXPECT_FLOAT_EQ(r2->heightmap->at(0, 0), 0.625f);
  EXPECT_EQ(cache.size(), 2u);
}

TEST(Evaluator, CancelReturnsCancelled) {
  auto d = twoConstants(0.5, 0.25, "add");
  CancelToken token;
  token.cancel();
  EvalOptions opt;
  opt.cancel = &token;
  auto r = evaluate(d, opt);
  ASSERT_FALSE(r);
  EXPECT_TRUE(r.error().isCancelled());
}

TEST(Evaluator, ProgressReachesOne) {
  auto d = twoConstants(0.5, 0.25, "add");
  std::atomic<float> last{0.0f};
  EvalOptions opt;
  opt.progress = [&](float p) { last.store(p); };
  ASSERT_TRUE(evaluate(d, opt));
  EXPECT_FLOAT_EQ(last.load(), 1.0f);
}

TEST(Evaluator, ResolutionOverride) {
  auto d = twoConstants(0.5, 0.25, "add");
  EvalOptions opt;
  opt.width = 9;
  opt.height = 5;
  auto r = evaluate(d, opt);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->heightmap->width(), 9);
  EXPECT_EQ(r->heightmap->height(), 5);
}

TEST(Stats, MeanStddevHistogram) {
  Heightmap m(4, 2);
  const float v[] = {0, 1, 2, 3, 4, 5, 6, 7};
  for (int i = 0; i < 8; ++i) m.data()[std::size_t(i)] = v[i];
  auto s = computeStats(m);
  EXPECT_EQ(s.min, 0.0f);
  EXPECT_EQ(s.max, 7.0f);
  EXPECT_DOUBLE_EQ(s.mean, 3.5);
  EXPECT_NEAR(s.stddev, 2.2913, 1e-4);
  std::uint32_t total = 0;
  for (auto c : s.histogram) total += c;
  EXPECT_EQ(total, 8u);
  EXPECT_EQ(s.histogram[0], 1u);
  EXPECT_EQ(s.histogram[HeightStats::kBins - 1], 1u);
}

TEST(Heightmap, ResampleKeepsCornersAndLinearRamps) {
  Heightmap m(5, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) m.at(x, y) = float(x) + 10.0f * float(y);
  auto r = m.resampled(9, 3);
  EXPECT_FLOAT_EQ(r.at(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(r.at(8, 2), 44.0f);
  EXPECT_FLOAT_EQ(r.at(1, 1), 0.5f + 20.0f);
}

}  // namespace
}  // namespace orogen
