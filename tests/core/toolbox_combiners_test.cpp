// Combiner and shape properties: mix, lerp by mask, add/subtract/multiply/min/max, join, radial, linear.
#include <cmath>

#include "toolbox_test_util.hpp"

namespace orogen {
namespace {

using namespace toolbox_test;

RunSpec two(std::string_view type, const Heightmap& a, const Heightmap& b, double weight = -1.0) {
  RunSpec s{type, nullptr, &a, &b};
  if (weight >= 0.0) s.set = [weight](ParamSet& p) { ASSERT_TRUE(p.set("weight", weight)); };
  return s;
}

TEST(ToolboxMix, WeightZeroIsInputAOneIsInputB) {
  const Heightmap a = bumpy(40, 30, {}, 1), b = bumpy(40, 30, {}, 2);
  EXPECT_EQ(runOk(two("mix", a, b, 0.0)), a);
  EXPECT_EQ(runOk(two("mix", a, b, 1.0)), b);
  const Heightmap half = runOk(two("mix", a, b, 0.5));
  for (std::size_t i = 0; i < a.sampleCount(); ++i)
    EXPECT_NEAR(half.data()[i], 0.5f * (a.data()[i] + b.data()[i]), 1e-6f);
}

TEST(ToolboxArithmetic, AddSubtractMultiplyMinMax) {
  const Heightmap a = bumpy(24, 24, {}, 1), b = bumpy(24, 24, {}, 2);
  const Heightmap add = runOk(two("add", a, b)), sub = runOk(two("subtract", a, b)),
                  mul = runOk(two("multiply", a, b)), lo = runOk(two("min", a, b)), hi = runOk(two("max", a, b));
  for (std::size_t i = 0; i < a.sampleCount(); ++i) {
    const float x = a.data()[i], y = b.data()[i];
    EXPECT_FLOAT_EQ(add.data()[i], x + y);
    EXPECT_FLOAT_EQ(sub.data()[i], x - y);
    EXPECT_FLOAT_EQ(mul.data()[i], x * y);
    EXPECT_EQ(lo.data()[i], std::min(x, y));
    EXPECT_EQ(hi.data()[i], std::max(x, y));
  }
  for (const char* t : {"add", "subtract", "multiply", "min", "max"}) EXPECT_EQ(runOk(two(t, a, b, 0.0)), a) << t;
  const Heightmap addHalf = runOk(two("add", a, b, 0.5));
  EXPECT_FLOAT_EQ(addHalf.data()[5], a.data()[5] + 0.5f * b.data()[5]);
}

TEST(ToolboxLerp, MaskPicksBetweenInputs) {
  // Lerp outputs input 2; the evaluator's mask step blends it with input 1: A + (B - A) * mask.
  Document d;
  d.terrain.width = 101;
  d.terrain.height = 5;
  ASSERT_TRUE(d.addNode("constant"));
  ASSERT_TRUE(d.addNode("constant"));
  ASSERT_TRUE(d.addNode("linear-gradient"));  // the mask: 0 in the west .. 1 in the east
  ASSERT_TRUE(d.nodes[0].params.set("height", 0.2));
  ASSERT_TRUE(d.nodes[1].params.set("height", 0.9));
  const std::string ia = d.nodes[0].id, ib = d.nodes[1].id, im = d.nodes[2].id;
  Node* l = *d.addNode("lerp");
  l->link(kInputKey) = PortRef::parse(ia);
  l->link(kInput2Key) = PortRef::parse(ib);
  l->link(kMaskKey) = PortRef::parse(im);
  auto r = evaluate(d);
  ASSERT_TRUE(r) << r.error().describe();
  const Heightmap& h = *r->heightmap;
  EXPECT_FLOAT_EQ(h.at(0, 2), 0.2f);
  EXPECT_FLOAT_EQ(h.at(100, 2), 0.9f);
  EXPECT_NEAR(h.at(50, 2), 0.55f, 1e-5f);
  d.nodes.back().link(kMaskKey) = {};
  auto r2 = evaluate(d);
  ASSERT_TRUE(r2);
  EXPECT_FLOAT_EQ(r2->heightmap->at(0, 2), 0.9f) << "without a mask: input 2";
}

TEST(ToolboxCombiner, NeedsASecondInput) {
  Document d;
  d.terrain.width = d.terrain.height = 9;
  ASSERT_TRUE(d.addNode("constant"));
  ASSERT_TRUE(d.addNode("mix"));
  auto r = evaluate(d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message().find("input2"), std::string::npos);
}

TEST(ToolboxJoin, AOnOneSideBOnTheOtherBlendedAcrossWidth) {
  const WorldExtent ext{1000.0, 1000.0};  // 101 samples: 10 m apart
  Heightmap a(101, 21, ext, 0.1f), b(101, 21, ext, 0.8f);
  const auto join = [&](double dir, double width, double pos) {
    RunSpec s{"join", [=](ParamSet& p) {
                ASSERT_TRUE(p.set("direction", dir));
                ASSERT_TRUE(p.set("width", width));
                ASSERT_TRUE(p.set("position", pos));
              },
              &a, &b};
    return runOk(s);
  };
  const Heightmap e = join(0.0, 200.0, 0.5);  // line at x = 500 m, blend 400..600 m
  for (int x = 0; x <= 40; ++x) EXPECT_EQ(e.at(x, 10), 0.1f) << x;
  for (int x = 60; x <= 100; ++x) EXPECT_EQ(e.at(x, 10), 0.8f) << x;
  EXPECT_NEAR(e.at(50, 10), 0.45f, 1e-5f);
  for (int x = 1; x <= 100; ++x) EXPECT_GE(e.at(x, 10), e.at(x - 1, 10));
  const Heightmap w = join(180.0, 0.0, 0.25);  // towards west: B in the west, A east of x = 750 m
  EXPECT_EQ(w.at(0, 3), 0.8f);
  EXPECT_EQ(w.at(70, 3), 0.8f);
  EXPECT_EQ(w.at(80, 3), 0.1f);
  const Heightmap s = join(90.0, 0.0, 0.5);  // towards south: A north, B south
  EXPECT_EQ(s.at(50, 0), 0.1f);
  EXPECT_EQ(s.at(50, 20), 0.8f);
}

TEST(ToolboxRadial, ProfilesPeakAtTheCentreAndReachZeroAtTheRadius) {
  const WorldExtent ext{2000.0, 1000.0};  // 101 samples, 20 m apart; centre at sample 50
  for (const char* profile : {"gradient", "cone", "island"}) {
    const Heightmap m = runOk({"radial", [=](ParamSet& p) {
                                 ASSERT_TRUE(p.setFromText("profile", profile));
                                 ASSERT_TRUE(p.set("radius", 600.0));
                                 ASSERT_TRUE(p.set("height", 0.8));
                               },
                               nullptr, nullptr, 101, 101, ext});
    EXPECT_FLOAT_EQ(m.at(50, 50), 0.8f) << profile;
    EXPECT_NEAR(m.at(50 + 30, 50), 0.0f, 1e-5f) << profile;  // exactly at the radius
    EXPECT_EQ(m.at(0, 0), 0.0f) << profile;
    for (int x = 51; x <= 100; ++x) EXPECT_LE(m.at(x, 50), m.at(x - 1, 50)) << profile << x;
    EXPECT_FLOAT_EQ(m.at(50 + 10, 50), m.at(50, 40)) << "round: same value at the same distance";
  }
  const Heightmap island = runOk({"radial", [](ParamSet& p) {
                                    ASSERT_TRUE(p.setFromText("profile", "island"));
                                    ASSERT_TRUE(p.set("radius", 600.0));
                                    ASSERT_TRUE(p.set("falloff", 0.5));
                                  },
                                  nullptr, nullptr, 101, 101, ext});
  EXPECT_EQ(island.at(50 + 14, 50), 1.0f) << "flat top inside (1 - falloff) * radius";
  const Heightmap cone = runOk({"radial", [](ParamSet& p) {
                                  ASSERT_TRUE(p.setFromText("profile", "cone"));
                                  ASSERT_TRUE(p.set("radius", 600.0));
                                }, nullptr, nullptr, 101, 101, ext});
  EXPECT_NEAR(cone.at(50 + 15, 50), 0.5f, 1e-6f) << "cone: linear sides";
}

TEST(ToolboxLinearGradient, RunsFromLowToHighAlongTheDirection) {
  const auto grad = [](double dir) {
    return runOk({"linear-gradient", [=](ParamSet& p) {
                    ASSERT_TRUE(p.set("direction", dir));
                    ASSERT_TRUE(p.set("low", 0.2));
                    ASSERT_TRUE(p.set("high", 0.7));
                  },
                  nullptr, nullptr, 65, 33});
  };
  const Heightmap e = grad(0.0);
  for (int y = 0; y < 33; ++y) {
    EXPECT_NEAR(e.at(0, y), 0.2f, 1e-6f);
    EXPECT_NEAR(e.at(64, y), 0.7f, 1e-6f);
    EXPECT_EQ(e.at(17, y), e.at(17, 0)) << "constant along each column";
  }
  const Heightmap diag = grad(45.0);
  EXPECT_NEAR(diag.at(0, 0), 0.2f, 1e-6f);
  EXPECT_NEAR(diag.at(64, 32), 0.7f, 1e-6f);
  EXPECT_GT(diag.at(40, 20), diag.at(39, 20));
  EXPECT_GT(diag.at(40, 20), diag.at(40, 19));
}

}  // namespace
}  // namespace orogen
