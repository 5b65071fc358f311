// Filter-specific properties: clamp, remap, normalise, invert, power, curve, blur, sharpen, white noise,
// quantise, height and slope selectors.
#include <cmath>

#include "toolbox_test_util.hpp"

namespace orogen {
namespace {

using namespace toolbox_test;

TEST(ToolboxClamp, KeepsValuesInsideAndLimitsOthers) {
  const Heightmap in = bumpy(64, 40);
  const Heightmap out = runOk({"clamp", [](ParamSet& p) {
                                 ASSERT_TRUE(p.set("low", 0.4));
                                 ASSERT_TRUE(p.set("high", 0.6));
                               },
                               &in});
  for (std::size_t i = 0; i < in.sampleCount(); ++i) {
    const float v = in.data()[i], o = out.data()[i];
    if (v >= 0.4f && v <= 0.6f) { EXPECT_EQ(o, v); }
    EXPECT_GE(o, 0.4f);
    EXPECT_LE(o, 0.6f);
  }
  EXPECT_EQ(minOf(out), 0.4f);
  EXPECT_EQ(maxOf(out), 0.6f);
}

TEST(ToolboxClamp, RejectsLowAboveHigh) {
  auto r = runNode({"clamp", [](ParamSet& p) { ASSERT_TRUE(p.set("low", 0.7)); ASSERT_TRUE(p.set("high", 0.2)); }});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().context().parameter, "low");
}

TEST(ToolboxRemap, MapsEndpointsExactly) {
  Heightmap in(8, 2);
  const float f0 = 0.1f, f1 = 0.73f;
  in.at(0, 0) = f0;
  in.at(1, 0) = f1;
  in.at(2, 0) = 0.5f * (f0 + f1);
  in.at(3, 0) = -0.5f;
  const Heightmap out = runOk({"remap", [&](ParamSet& p) {
                                 ASSERT_TRUE(p.set("from_low", f0));
                                 ASSERT_TRUE(p.set("from_high", f1));
                                 ASSERT_TRUE(p.set("to_low", 0.3));
                                 ASSERT_TRUE(p.set("to_high", -0.45));
                               },
                               &in});
  EXPECT_EQ(out.at(0, 0), 0.3f);
  EXPECT_EQ(out.at(1, 0), -0.45f);
  EXPECT_NEAR(out.at(2, 0), 0.5f * (0.3f - 0.45f), 1e-6f);
  EXPECT_GT(out.at(3, 0), 0.3f);  // unclamped: extrapolates beyond to_low
}

TEST(ToolboxRemap, ClampKeepsTheTargetRange) {
  const Heightmap in = bumpy(32, 32);
  const Heightmap out = runOk({"remap", [](ParamSet& p) {
                                 ASSERT_TRUE(p.set("from_low", 0.4));
                                 ASSERT_TRUE(p.set("from_high", 0.6));
                                 ASSERT_TRUE(p.set("clamp", 1));
                               },
                               &in});
  EXPECT_EQ(minOf(out), 0.0f);
  EXPECT_EQ(maxOf(out), 1.0f);
}

TEST(ToolboxNormalise, StretchesToTheRangeExactly) {
  const Heightmap in = bumpy(50, 30);
  const Heightmap out = runOk({"normalise", [](ParamSet& p) {
                                 ASSERT_TRUE(p.set("low", -0.25));
                                 ASSERT_TRUE(p.set("high", 1.5));
                               },
                               &in});
  EXPECT_EQ(minOf(out), -0.25f);
  EXPECT_EQ(maxOf(out), 1.5f);
  Heightmap flat(8, 8, {}, 0.3f);
  const Heightmap f = runOk({"normalise", nullptr, &flat});
  EXPECT_EQ(maxOf(f), 0.0f) << "a flat input maps to low";
}

TEST(ToolboxInvert, KeepsRangeAndIsItsOwnInverse) {
  const Heightmap in = bumpy(40, 40);
  const Heightmap once = runOk({"invert", nullptr, &in});
  EXPECT_EQ(minOf(once), minOf(in));
  EXPECT_NEAR(maxOf(once), maxOf(in), 1e-6f);
  const Heightmap twice = runOk({"invert", nullptr, &once});
  for (std::size_t i = 0; i < in.sampleCount(); ++i) EXPECT_NEAR(twice.data()[i], in.data()[i], 1e-6f);
  // The highest point becomes the lowest.
  const auto hi = std::max_element(in.data().begin(), in.data().end()) - in.data().begin();
  EXPECT_EQ(once.data()[std::size_t(hi)], minOf(in));
}

TEST(ToolboxPower, KeepsEndpointsAndDeepensValleys) {
  const Heightmap in = bumpy(40, 40);
  const Heightmap sq = runOk({"power", [](ParamSet& p) { ASSERT_TRUE(p.set("exponent", 2.0)); }, &in});
  EXPECT_EQ(minOf(sq), minOf(in));
  EXPECT_NEAR(maxOf(sq), maxOf(in), 1e-6f);
  EXPECT_LT(mean(sq), mean(in)) << "exponent > 1 pulls the middle heights down";
  const Heightmap id = runOk({"power", [](ParamSet& p) { ASSERT_TRUE(p.set("exponent", 1.0)); }, &in});
  for (std::size_t i = 0; i < in.sampleCount(); ++i) EXPECT_NEAR(id.data()[i], in.data()[i], 1e-6f);
}

TEST(ToolboxCurve, PassesThroughControlPointsAndDefaultIsIdentity) {
  Heightmap in(8, 2);
  const float xs[] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};
  for (int i = 0; i < 5; ++i) in.at(i, 0) = xs[i];
  in.at(5, 0) = 0.6f;
  in.at(6, 0) = 1.2f;
  const double ys[] = {0.1, 0.15, 0.3, 0.8, 0.9};
  const Heightmap out = runOk({"curve", [&](ParamSet& p) {
                                 for (int i = 0; i < 5; ++i) ASSERT_TRUE(p.set("y" + std::to_string(i), ys[i]));
                               },
                               &in});
  for (int i = 0; i < 5; ++i) EXPECT_EQ(out.at(i, 0), float(ys[i])) << i;
  EXPECT_GT(out.at(5, 0), 0.3f);  // monotone between control points
  EXPECT_LT(out.at(5, 0), 0.8f);
  EXPECT_NEAR(out.at(6, 0), 0.9f + 0.2f, 1e-6f);  // slope 1 beyond the last point
  const Heightmap b = bumpy(33, 33);
  const Heightmap id = runOk({"curve", nullptr, &b});
  for (std::size_t i = 0; i < b.sampleCount(); ++i) EXPECT_NEAR(id.data()[i], b.data()[i], 1e-5f);
}

TEST(ToolboxBlur, KeepsTheMeanAndSmooths) {
  const WorldExtent ext{1000.0, 500.0};
  const Heightmap in = bumpy(129, 97, ext, 3, 0.5f);
  const Heightmap out = runOk({"blur", [](ParamSet& p) { ASSERT_TRUE(p.set("radius", 40.0)); }, &in});
  EXPECT_NEAR(mean(out), mean(in), 2e-3);
  EXPECT_LT(stddev(out), 0.8 * stddev(in));
  EXPECT_GE(minOf(out), minOf(in));
  EXPECT_LE(maxOf(out), maxOf(in));
  Heightmap flat(40, 30, ext, 0.37f);
  const Heightmap f = runOk({"blur", [](ParamSet& p) { ASSERT_TRUE(p.set("radius", 100.0)); }, &flat});
  for (float v : f.data()) EXPECT_NEAR(v, 0.37f, 1e-6f);
  const Heightmap none = runOk({"blur", [](ParamSet& p) { ASSERT_TRUE(p.set("radius", 0.0)); }, &in});
  EXPECT_EQ(none, in);
}

TEST(ToolboxBlur, RadiusIsInMetres) {
  // The same terrain at two resolutions blurred by the same radius in metres looks the same.
  const WorldExtent ext{2000.0, 1000.0};
  Heightmap a(65, 65, ext), b(129, 129, ext);
  for (int y = 0; y < 129; ++y)
    for (int x = 0; x < 129; ++x) b.at(x, y) = (x > 64) ? 1.0f : 0.0f;
  for (int y = 0; y < 65; ++y)
    for (int x = 0; x < 65; ++x) a.at(x, y) = (x > 32) ? 1.0f : 0.0f;
  const auto set = [](ParamSet& p) { ASSERT_TRUE(p.set("radius", 300.0)); };
  const Heightmap ra = runOk({"blur", set, &a}), rb = runOk({"blur", set, &b});
  for (int x = 0; x < 65; ++x) EXPECT_NEAR(ra.at(x, 10), rb.at(2 * x, 20), 0.06f) << x;
}

TEST(ToolboxSimd, BlurAndSlopeBitIdenticalOnEverySimdTarget) {
  const WorldExtent ext{1000.0, 500.0};
  const Heightmap in = bumpy(131, 37, ext, 5, 0.5f);  // odd width: vector body and scalar tail
  const auto blur = [](ParamSet& p) { ASSERT_TRUE(p.set("radius", 55.0)); };
  const auto slope = [](ParamSet& p) { ASSERT_TRUE(p.set("low", 60.0)); ASSERT_TRUE(p.set("falloff", 40.0)); };
  std::vector<Heightmap> blurs, slopes;
  const auto names = forEachSimdTarget([&](const std::string&) {
    blurs.push_back(runOk({"blur", blur, &in}));
    slopes.push_back(runOk({"slope-mask", slope, &in}));
  });
  ASSERT_FALSE(blurs.empty());
  EXPECT_GT(maxOf(slopes[0]), 0.1f);
  EXPECT_LT(minOf(slopes[0]), 0.9f);
  for (std::size_t i = 1; i < blurs.size(); ++i) {
    EXPECT_EQ(blurs[i], blurs[0]) << names[i] << " vs " << names[0];
    EXPECT_EQ(slopes[i], slopes[0]) << names[i] << " vs " << names[0];
  }
}

TEST(ToolboxSharpen, ExaggeratesDetailKeepsFlatAndMean) {
  const WorldExtent ext{1000.0, 500.0};
  const Heightmap in = bumpy(96, 96, ext, 9, 0.3f);
  const Heightmap out = runOk({"sharpen", [](ParamSet& p) { ASSERT_TRUE(p.set("radius", 30.0)); }, &in});
  EXPECT_GT(stddev(out), 1.05 * stddev(in));
  EXPECT_NEAR(mean(out), mean(in), 3e-3);
  Heightmap flat(20, 20, ext, 0.6f);
  const Heightmap f = runOk({"sharpen", nullptr, &flat});
  for (float v : f.data()) EXPECT_NEAR(v, 0.6f, 1e-6f);
}

TEST(ToolboxWhiteNoise, StaysWithinAmplitudeAndIsCentred) {
  Heightmap flat(128, 128, {}, 0.5f);
  const Heightmap out = runOk({"white-noise", [](ParamSet& p) { ASSERT_TRUE(p.set("amplitude", 0.1)); }, &flat});
  EXPECT_GE(minOf(out), 0.4f);
  EXPECT_LE(maxOf(out), 0.6f);
  EXPECT_NEAR(mean(out), 0.5, 0.002);
  EXPECT_GT(stddev(out), 0.05);  // uniform on [-0.1, 0.1]: sd 0.0577
  RunSpec other{"white-noise", [](ParamSet& p) { ASSERT_TRUE(p.set("amplitude", 0.1)); }, &flat};
  other.seed = 2;
  EXPECT_NE(runOk(other), out);
}

TEST(ToolboxQuantise, OutputsOnlyLevelsWithinHalfAStep) {
  const Heightmap in = bumpy(50, 50);
  const Heightmap out = runOk({"quantise", [](ParamSet& p) {
                                 ASSERT_TRUE(p.set("step", 0.1));
                                 ASSERT_TRUE(p.set("offset", 0.02));
                               },
                               &in});
  for (std::size_t i = 0; i < in.sampleCount(); ++i) {
    const float o = out.data()[i];
    const float k = (o - 0.02f) / 0.1f;
    EXPECT_NEAR(k, std::round(k), 1e-4f);
    EXPECT_LE(std::abs(o - in.data()[i]), 0.05f + 1e-6f);
  }
}

TEST(ToolboxHeightMask, ZeroBelowOneAboveWithTheFalloff) {
  // Heights 0..1 x 2000 m along x; select above 1000 m with a 200 m falloff.
  Heightmap in(201, 3, {10000.0, 2000.0});
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 201; ++x) in.at(x, y) = float(x) / 200.0f;
  const Heightmap m = runOk({"height-mask", [](ParamSet& p) {
                               ASSERT_TRUE(p.set("low", 1000.0));
                               ASSERT_TRUE(p.set("falloff", 200.0));
                             },
                             &in});
  for (int x = 0; x < 201; ++x) {
    const double metres = x * 10.0;
    if (metres <= 900.0) { EXPECT_EQ(m.at(x, 1), 0.0f) << metres; }
    if (metres >= 1100.0) { EXPECT_EQ(m.at(x, 1), 1.0f) << metres; }
    if (x > 0) { EXPECT_GE(m.at(x, 1), m.at(x - 1, 1)); }
  }
  EXPECT_NEAR(m.at(100, 1), 0.5f, 1e-6f);  // 1000 m: the middle of the falloff
  EXPECT_GT(m.at(95, 1), 0.0f);
  EXPECT_LT(m.at(105, 1), 1.0f);
  const Heightmap inv = runOk({"height-mask", [](ParamSet& p) {
                                 ASSERT_TRUE(p.set("low", 1000.0));
                                 ASSERT_TRUE(p.set("invert", 1));
                               },
                               &in});
  EXPECT_EQ(inv.at(0, 0), 1.0f);
  EXPECT_EQ(inv.at(200, 0), 0.0f);
}

TEST(ToolboxSlopeMask, SelectsByAngleInDegrees) {
  // A plane rising 2000 m over 10 km: atan(0.2) = 11.31 degrees everywhere, at any resolution.
  for (int size : {33, 129}) {
    const Heightmap plane = runOk({"linear-gradient", nullptr, nullptr, nullptr, size, size, {10000.0, 2000.0}});
    const auto sel = [&](double lo) {
      return runOk({"slope-mask", [=](ParamSet& p) {
                      ASSERT_TRUE(p.set("low", lo));
                      ASSERT_TRUE(p.set("falloff", 1.0));
                    },
                    &plane});
    };
    const Heightmap gentle = sel(10.0), steep = sel(12.5);
    EXPECT_EQ(minOf(gentle), 1.0f) << size;  // 11.31 > 10.5: selected everywhere (edges included)
    EXPECT_EQ(maxOf(steep), 0.0f) << size;   // 11.31 < 12: nowhere
    const Heightmap mid = sel(std::atan(0.2) * 180.0 / 3.14159265358979);
    EXPECT_NEAR(mean(mid), 0.5, 0.01) << "the threshold is the middle of the falloff";
  }
}

TEST(ToolboxSlopeMask, RejectsLowAboveHigh) {
  auto r = runNode({"slope-mask", [](ParamSet& p) { ASSERT_TRUE(p.set("low", 50.0)); ASSERT_TRUE(p.set("high", 20.0)); }});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message().find("low"), std::string::npos);
}

}  // namespace
}  // namespace orogen
