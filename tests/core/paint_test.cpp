// The paint node (issue 29): a 0..1 mask painted with strokes (core/sculpt/strokes.hpp), its height the input's;
// the mask stays in 0..1, fills select by height and slope, it masks and drives other nodes, and tiles match.
#include <gtest/gtest.h>

#include <cmath>

#include "core/parallel.hpp"
#include "sculpt_test_util.hpp"
#include "test_util.hpp"

namespace orogen {
namespace {

using sculpt::StrokeSet;
using sculpttest::strokeDoc;

EvalResult evalWithMask(const Document& d, int threads = 2) {
  EvalOptions opt;
  opt.threads = threads;
  opt.outputs = {PortRef{"subject", "mask"}, PortRef{"base", {}}};
  auto r = evaluate(d, opt);
  EXPECT_TRUE(r) << r.error().describe();
  return std::move(r).value();
}

TEST(PaintNode, MaskStaysInZeroToOneAndTheHeightPassesThrough) {
  auto strokes = sculpttest::randomStrokes(StrokeSet::Paint, 400, 10000.0, 5, 2500.0);
  strokes.push_back(*sculpt::parseStrokes(StrokeSet::Paint, "paint r=2000 f=0.2 s=1: 5000 5000")->begin());
  const Document d = strokeDoc("paint", sculpt::formatStrokes(strokes), 129, 129);
  const EvalResult r = evalWithMask(d);
  const Heightmap& mask = *r.outputs[0];
  int painted = 0, full = 0;
  for (float v : mask.data()) {
    ASSERT_GE(v, 0.0f);
    ASSERT_LE(v, 1.0f);
    painted += v > 0.0f;
    full += v == 1.0f;
  }
  EXPECT_GT(painted, 1000);
  EXPECT_GT(full, 10);
  EXPECT_TRUE(sculpttest::sameBits(*r.heightmap, *r.outputs[1]));  // the height is the input, bit for bit
  EXPECT_TRUE(sculpttest::sameBits(mask, *evalWithMask(d, 5).outputs[0]));
}

TEST(PaintNode, PaintEraseAndSmoothFollowTheBrush) {
  Heightmap base(129, 129, WorldExtent{10000.0, 2000.0}, 0.5f), mask(129, 129, WorldExtent{10000.0, 2000.0}, 0.0f);
  auto strokes = sculpt::parseStrokes(StrokeSet::Paint,
                                      "paint r=3000 f=0.5 s=1: 5000 5000; erase r=1000 f=0 s=1: 5000 5000; "
                                      "smooth r=4000 s=1 scale=800: 5000 5000");
  ASSERT_TRUE(strokes);
  RowRunner rows(2);
  ASSERT_TRUE(sculpt::applyPaintStroke((*strokes)[0], base, 2000.0, mask, rows));
  const double h = mask.spacingMetres();
  for (int y = 0; y < 129; y += 4)
    for (int x = 0; x < 129; x += 4)
      EXPECT_NEAR(mask.at(x, y), sculpt::brushWeight((*strokes)[0], std::hypot(x * h - 5000.0, y * h - 5000.0)), 1e-6);
  ASSERT_TRUE(sculpt::applyPaintStroke((*strokes)[1], base, 2000.0, mask, rows));
  EXPECT_EQ(mask.at(64, 64), 0.0f);
  EXPECT_EQ(mask.at(64, 64 + 9), 0.0f);  // 703 m from the centre
  ASSERT_TRUE(sculpt::applyPaintStroke((*strokes)[2], base, 2000.0, mask, rows));
  EXPECT_GT(mask.at(64, 64), 0.05f);  // the hole is blurred in
  EXPECT_LT(mask.at(64, 64), 0.9f);
}

TEST(PaintNode, FillSelectsByHeightAndSlope) {
  // A plane rising east: height 20 + 0.1 x metres (slope atan(0.1) = 5.7 degrees), a steeper band in the middle.
  Heightmap base(201, 201, WorldExtent{10000.0, 2000.0});
  const double h = base.spacingMetres();
  for (int y = 0; y < 201; ++y)
    for (int x = 0; x < 201; ++x) base.at(x, y) = float((20.0 + 0.1 * x * h + (y >= 90 && y <= 110 ? 0.5 * x * h : 0.0)) / 2000.0);
  RowRunner rows(2);
  {
    Heightmap mask(201, 201, base.extent(), 0.0f);
    auto s = sculpt::parseStrokes(StrokeSet::Paint, "fill-height r=3000 f=0 s=1 lo=300 hi=500: 5000 2000");
    ASSERT_TRUE(s);
    ASSERT_TRUE(sculpt::applyPaintStrokes(*s, base, 2000.0, mask, rows));
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 201; ++x) {
        const double z = double(base.at(x, y)) * 2000.0;
        const bool under = std::hypot(x * h - 5000.0, y * h - 2000.0) < 3000.0;
        EXPECT_EQ(mask.at(x, y), under && z >= 300.0 && z <= 500.0 ? 1.0f : 0.0f) << x << "," << y;
      }
  }
  {
    Heightmap mask(201, 201, base.extent(), 0.0f);
    auto s = sculpt::parseStrokes(StrokeSet::Paint, "fill-slope r=20000 f=0 s=1 lo=20 hi=90: 5000 5000");
    ASSERT_TRUE(s);
    ASSERT_TRUE(sculpt::applyPaintStrokes(*s, base, 2000.0, mask, rows));
    EXPECT_EQ(mask.at(100, 20), 0.0f);   // 5.7 degrees
    EXPECT_EQ(mask.at(100, 100), 1.0f);  // atan(0.6) = 31 degrees
  }
}

// The mask as another node's mask input and as a map-driven parameter.
TEST(PaintNode, MaskMasksAndDrivesOtherNodes) {
  Document d = strokeDoc("paint", "paint r=2500 f=0.3 s=1: 3000 3000, 6000 3500", 97, 97);
  ASSERT_TRUE(d.addNode("invert"));
  Node& inv = d.nodes.back();
  inv.id = "inv";
  inv.link(kInputKey) = PortRef{"subject", {}};
  ASSERT_TRUE(d.applyLink("inv.mask=subject:mask"));
  ASSERT_TRUE(d.addNode("fbm"));
  d.nodes.back().id = "driven";
  d.nodes.back().link(kInputKey) = PortRef{};
  ASSERT_TRUE(d.applyLink("driven.amplitude=subject:mask,0,0.5"));
  d.output = PortRef{"inv", {}};
  ASSERT_TRUE(d.validate()) << d.validate().error().describe();
  EvalOptions opt;
  opt.outputs = {PortRef{"subject", "mask"}, PortRef{"base", {}}, PortRef{"driven", {}}};
  auto r = evaluate(d, opt);
  ASSERT_TRUE(r) << r.error().describe();
  const Heightmap &mask = *r->outputs[0], &base = *r->outputs[1], &driven = *r->outputs[2];
  int unpainted = 0, painted = 0;
  for (std::size_t i = 0; i < mask.sampleCount(); ++i) {
    if (mask.data()[i] == 0.0f) {
      EXPECT_EQ(r->heightmap->data()[i], base.data()[i]);  // no mask: the invert does nothing
      ++unpainted;
    } else if (mask.data()[i] == 1.0f) {
      EXPECT_NE(r->heightmap->data()[i], base.data()[i]);
      ++painted;
    }
  }
  EXPECT_GT(unpainted, 100);
  EXPECT_GT(painted, 100);
  // Driven to amplitude 0 where unpainted: the fbm is its flat elevation there, and varies where painted.
  const auto [lo, hi] = testutil::minMax(driven);
  EXPECT_LT(lo, hi);
}

TEST(PaintNode, TilesMatchTheWholeWorldBitForBit) {
  const std::string text =
      "paint r=1500 f=0.5 s=0.8: 1000 1000, 5000 4000, 9000 2000; smooth r=2000 s=1 scale=500: 2000 5000, 8000 5000; "
      "fill-slope r=3000 s=1 lo=10 hi=60: 3300 3000; fill-height r=2500 s=0.7 lo=0 hi=900: 6600 5000; "
      "erase r=800 s=1: 5000 4000";
  const Document d = strokeDoc("paint", text);
  EXPECT_EQ(sculpttest::tilesDiffering(d, {PortRef{"subject", "mask"}}, 3, 2), 0);
}

}  // namespace
}  // namespace orogen
