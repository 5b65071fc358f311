// The sculpt node and its strokes (issue 29, core/sculpt/strokes.hpp): the text round trip, bad input named by
// stroke, brush profiles against the analytic falloff, flatten's height, resolution independence, tiles and
// thread counts bit for bit, and many strokes.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/parallel.hpp"
#include "sculpt_test_util.hpp"
#include "test_util.hpp"

namespace orogen {
namespace {

using sculpt::Brush;
using sculpt::Stroke;
using sculpt::StrokeSet;
using sculpttest::strokeDoc;

bool sameDouble(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool sameStroke(const Stroke& a, const Stroke& b) {
  bool same = a.brush == b.brush && sameDouble(a.radius, b.radius) && sameDouble(a.falloff, b.falloff) &&
              sameDouble(a.strength, b.strength) && sameDouble(a.scale, b.scale) && sameDouble(a.low, b.low) &&
              sameDouble(a.high, b.high) && a.height.has_value() == b.height.has_value() &&
              a.height2.has_value() == b.height2.has_value() && a.points.size() == b.points.size();
  if (same && a.height) same = sameDouble(*a.height, *b.height);
  if (same && a.height2) same = sameDouble(*a.height2, *b.height2);
  for (std::size_t i = 0; same && i < a.points.size(); ++i)
    same = sameDouble(a.points[i].x, b.points[i].x) && sameDouble(a.points[i].y, b.points[i].y);
  return same;
}

// A map of w x w over 10 km (2000 m max height) whose heights are a smooth function of world position.
Heightmap smoothBase(int w, double size = 10000.0) {
  Heightmap m(w, w, WorldExtent{size, 2000.0});
  const double h = m.spacingMetres();
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x)
      m.at(x, y) = float((600.0 + 150.0 * std::sin(x * h / 900.0) * std::cos(y * h / 1300.0) + 0.02 * x * h) / 2000.0);
  return m;
}

TEST(SculptStrokes, TextRoundTripsBitForBit) {
  std::vector<Stroke> strokes = sculpttest::randomStrokes(StrokeSet::Sculpt, 60, 10000.0, 7);
  strokes[0].points[0] = {-0.0, 1.0 / 3.0};
  strokes[1].radius = 0.1 + 0.2;
  strokes[2].points[1] = {1e-300, -98765.4321e3};
  const std::string text = sculpt::formatStrokes(strokes);
  EXPECT_EQ(text.find('\n'), std::string::npos);
  auto back = sculpt::parseStrokes(StrokeSet::Sculpt, text);
  ASSERT_TRUE(back) << back.error().describe();
  ASSERT_EQ(back->size(), strokes.size());
  for (std::size_t i = 0; i < strokes.size(); ++i) EXPECT_TRUE(sameStroke((*back)[i], strokes[i])) << i;
  EXPECT_EQ(sculpt::formatStrokes(*back), text);
  // Typed by hand: blanks, any key order, defaults; the canonical text spells everything out.
  auto typed = sculpt::parseStrokes(StrokeSet::Sculpt, "  raise  s=-3 r=40 :1 2 ,3 4 ;\n smooth r=8: 5 6;flatten r=10 h=+420: 7 8");
  ASSERT_TRUE(typed) << typed.error().describe();
  EXPECT_EQ(sculpt::formatStrokes(*typed),
            "raise r=40 f=0.5 s=-3: 1 2, 3 4; smooth r=8 f=0.5 s=1 scale=2: 5 6; flatten r=10 f=0.5 s=1 h=420: 7 8");
  EXPECT_TRUE(sculpt::parseStrokes(StrokeSet::Sculpt, " \t ")->empty());
  // The editor's append.
  auto appended = sculpt::appendStroke(StrokeSet::Sculpt, "raise r=40 f=0.5 s=-3: 1 2", strokes[3]);
  ASSERT_TRUE(appended);
  EXPECT_EQ(*appended, "raise r=40 f=0.5 s=-3: 1 2; " + sculpt::formatStroke(strokes[3]));
}

// A smooth stroke whose sigma spans the world: its kernel is capped at kMaxBlurTaps a side (it used to take
// 3 sigma / spacing taps: 6 GB and hours for sigma 1e6 m), so it finishes, and smooths.
TEST(SculptBrushes, AHugeSmoothKernelIsCapped) {
  EXPECT_EQ(sculpt::blurTaps(1.0e6, 1.0), sculpt::kMaxBlurTaps);
  EXPECT_EQ(sculpt::blurTaps(1.0e6, 1.0e-3), sculpt::kMaxBlurTaps);  // 3e9: past int, still capped
  EXPECT_EQ(sculpt::blurTaps(10.0, 5.0), 6);
  const auto r = evaluate(strokeDoc("sculpt", "smooth r=1000000 scale=1000000 s=1: 2000 2000"), {});
  ASSERT_TRUE(r) << r.error().describe();
  const auto bare = evaluate(strokeDoc("sculpt", ""), {});
  ASSERT_TRUE(bare);
  EXPECT_FALSE(*r->heightmap == *bare->heightmap);
}

TEST(SculptStrokes, BadInputIsRefusedNamingTheStroke) {
  const std::string ok = "raise r=10: 1 1; ";
  const auto message = [&](const std::string& second, StrokeSet set = StrokeSet::Sculpt) {
    auto r = sculpt::parseStrokes(set, ok + second);
    return r ? std::string("parsed") : r.error().message();
  };
  EXPECT_EQ(message("raise r=10: 1 nan"), "stroke 2: point 1: y is not a finite number ('nan')");
  EXPECT_EQ(message("raise r=10: 1 2, inf 3"), "stroke 2: point 2: x is not a finite number ('inf')");
  EXPECT_EQ(message("raise r=0: 1 2"), "stroke 2: radius must be > 0 and at most 1e+06 m, found 0");
  EXPECT_EQ(message("raise r=-5: 1 2"), "stroke 2: radius must be > 0 and at most 1e+06 m, found -5");
  EXPECT_EQ(message("smooth r=5 s=2: 1 2"), "stroke 2: strength must be between 0 and 1, found 2");
  EXPECT_EQ(message("blur r=5: 1 2"),
            "stroke 2: unknown brush 'blur' (sculpt brushes: raise, smooth, flatten, roughen, ramp, erase)");
  EXPECT_EQ(message("paint r=5: 1 2"),
            "stroke 2: brush 'paint' is not a sculpt brush (sculpt brushes: raise, smooth, flatten, roughen, ramp, erase)");
  EXPECT_EQ(message("raise r=5 h=3: 1 2").substr(0, 39), "stroke 2: unknown setting 'h=3' for bru");
  EXPECT_EQ(sculpt::parseStrokes(StrokeSet::Paint, "paint r=1: 1 1; fill-slope r=5 lo=40 hi=20: 1 2").error().message(),
            "stroke 2: lo (40) must not exceed hi (20)");
  EXPECT_EQ(message("raise f=0.5: 1 2"), "stroke 2: no radius: give r=METRES");
  EXPECT_EQ(message("raise r=5 1: 2"), "stroke 2: unknown setting '1' for brush 'raise' (expected KEY=VALUE, keys: r, f, s)");
  EXPECT_EQ(message("raise r=5:"), "stroke 2: no points after ':'");
  // A noise or blur scale too small to sample (an out-of-range integer in the noise lattice) is refused.
  EXPECT_EQ(message("roughen r=300 scale=1e-300 s=10: 100 100"),
            "stroke 2: scale must be between 0.01 and 1e+06 m, found 1e-300");
  EXPECT_EQ(message(""), "stroke 2: empty (two ';' in a row, or one at the start or end)");
  // A million points: refused before reading them.
  std::string million = "raise r=5: 1 1";
  for (int i = 1; i < 1000000; ++i) million += ", 1 1";
  EXPECT_EQ(message(million), "stroke 2 has 1000000 points (at most 100000 a stroke)");
  // Through the node: one line naming the node, the parameter and the stroke.
  auto r = evaluate(strokeDoc("sculpt", ok + "raise r=0: 1 2"), {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().describe(),
            "node 'subject': parameter 'strokes': stroke 2: radius must be > 0 and at most 1e+06 m, found 0");
  EXPECT_EQ(r.error().exitCode(), 2);
}

// The analytic falloff: 1 within r (1 - f), 0 from r, smoothstep between; a swept disk along a segment.
TEST(SculptBrushes, RaiseFollowsTheAnalyticProfile) {
  const double r = 300.0, f = 0.4, s = 25.0;
  const auto analytic = [&](double d) {
    if (d >= r) return 0.0;
    if (d <= r * (1.0 - f)) return 1.0;
    const double t = (r - d) / (r * f);
    return t * t * (3.0 - 2.0 * t);
  };
  Heightmap flat(257, 257, WorldExtent{10000.0, 2000.0}, 0.25f);
  Stroke st;
  st.radius = r;
  st.falloff = f;
  st.strength = s;
  st.points = {{3000.0, 5000.0}, {7000.0, 5000.0}};  // along y = 5000: d = |y - 5000| between the ends
  Heightmap m = flat;
  RowRunner rows(2);
  ASSERT_TRUE(sculpt::applySculptStroke(st, flat, 2000.0, m, rows));
  const double h = m.spacingMetres();
  double worst = 0.0;
  int inside = 0;
  for (int y = 0; y < 257; ++y)
    for (int x = 0; x < 257; ++x) {
      const double px = x * h, py = y * h;
      const double cx = std::clamp(px, 3000.0, 7000.0);
      const double d = std::hypot(px - cx, py - 5000.0);
      const double got = (double(m.at(x, y)) - 0.25) * 2000.0;
      worst = std::max(worst, std::abs(got - s * analytic(d)));
      inside += d < r;
      if (d >= r) {
        EXPECT_EQ(m.at(x, y), 0.25f) << x << "," << y;  // untouched, bit for bit
      }
    }
  EXPECT_GT(inside, 1000);
  EXPECT_LT(worst, 1e-4);  // metres: float rounding of 0.25 + 25 m / 2000 m
  EXPECT_DOUBLE_EQ(sculpt::brushWeight(st, 100.0), analytic(100.0));
  EXPECT_DOUBLE_EQ(sculpt::brushWeight(st, 250.0), analytic(250.0));
  EXPECT_DOUBLE_EQ(sculpt::distanceToStroke(st, {2000.0, 5000.0}), 1000.0);
}

TEST(SculptBrushes, FlattenReachesItsHeightWithinOneCentimetre) {
  const Heightmap base = smoothBase(257);
  for (bool typed : {true, false}) {
    Stroke st;
    st.brush = Brush::Flatten;
    st.radius = 600.0;
    st.falloff = 0.3;
    st.strength = 1.0;
    if (typed) st.height = 420.0;
    st.points = {{2500.0, 2500.0}, {4000.0, 3000.0}, {5000.0, 4500.0}};
    Heightmap m = base;
    RowRunner rows(2);
    ASSERT_TRUE(sculpt::applySculptStroke(st, base, 2000.0, m, rows));
    const double target = typed ? 420.0 : double(base.sampleBilinear(2500.0 / base.spacingMetres(), 2500.0 / base.spacingMetres())) * 2000.0;
    const double h = m.spacingMetres();
    int core = 0;
    for (int y = 0; y < 257; ++y)
      for (int x = 0; x < 257; ++x) {
        if (sculpt::distanceToStroke(st, {x * h, y * h}) > st.radius * (1.0 - st.falloff)) continue;
        EXPECT_NEAR(double(m.at(x, y)) * 2000.0, target, 0.01) << x << "," << y << (typed ? " typed" : " from start");
        ++core;
      }
    EXPECT_GT(core, 500);
  }
}

TEST(SculptBrushes, EraseRestoresTheInputAndRampGrades) {
  const Heightmap base = smoothBase(129);
  auto strokes = sculpt::parseStrokes(StrokeSet::Sculpt,
                                      "raise r=800 s=50: 5000 5000; roughen r=800 s=20 scale=100: 5000 5000; "
                                      "erase r=2000 f=0 s=1: 5000 5000; ramp r=400 f=0 s=1 h=100 h2=300: 1000 8000, 9000 8000");
  ASSERT_TRUE(strokes);
  Heightmap m = base;
  RowRunner rows(2);
  ASSERT_TRUE(sculpt::applySculptStrokes(*strokes, base, 2000.0, m, rows));
  const double h = m.spacingMetres();
  for (int y = 0; y < 129; ++y)
    for (int x = 0; x < 129; ++x) {
      if (std::hypot(x * h - 5000.0, y * h - 5000.0) < 2000.0) {
        EXPECT_EQ(m.at(x, y), base.at(x, y));
      }
      if (std::abs(y * h - 8000.0) < 390.0 && x * h >= 1000.0 && x * h <= 9000.0) {
        EXPECT_NEAR(m.at(x, y) * 2000.0, 100.0 + 200.0 * (x * h - 1000.0) / 8000.0, 0.01);
      }
    }
}

// One stroke set at 513² and at 2049² over the same world, compared where the grids coincide (every 4th
// sample of the fine one).
TEST(SculptBrushes, PreviewAndExportResolutionsAgree) {
  const char* text =
      "raise r=700 f=0.6 s=80: 1500 1500, 3000 2200, 4500 2000; raise r=300 f=0.3 s=-40: 6000 6000, 6500 7000; "
      "smooth r=900 f=0.5 s=1 scale=150: 2000 2000, 4000 2000; flatten r=600 f=0.4 s=0.8: 7000 3000, 8000 3500; "
      "flatten r=500 f=0.5 s=1 h=700: 3000 7500; roughen r=800 f=0.5 s=15 scale=300: 5000 5000, 6000 4000; "
      "ramp r=350 f=0.3 s=1: 1000 9000, 9000 8500; erase r=400 f=0.5 s=0.7: 3000 2000";
  auto strokes = sculpt::parseStrokes(StrokeSet::Sculpt, text);
  ASSERT_TRUE(strokes) << strokes.error().describe();
  RowRunner rows(2);
  const Heightmap coarseBase = smoothBase(513), fineBase = smoothBase(2049);
  Heightmap coarse = coarseBase, fine = fineBase;
  ASSERT_TRUE(sculpt::applySculptStrokes(*strokes, coarseBase, 2000.0, coarse, rows));
  ASSERT_TRUE(sculpt::applySculptStrokes(*strokes, fineBase, 2000.0, fine, rows));
  double sum = 0.0, worst = 0.0, change = 0.0;
  for (int y = 0; y < 513; ++y)
    for (int x = 0; x < 513; ++x) {
      const double d = (double(coarse.at(x, y)) - fine.at(4 * x, 4 * y)) * 2000.0;
      sum += d * d;
      worst = std::max(worst, std::abs(d));
      change = std::max(change, std::abs(double(coarse.at(x, y)) - coarseBase.at(x, y)) * 2000.0);
    }
  const double rmse = std::sqrt(sum / (513.0 * 513.0));
  std::printf("513² vs 2049²: RMSE %.4f m, largest difference %.3f m (largest stroke change %.1f m)\n", rmse, worst,
              change);
  EXPECT_GT(change, 50.0);
  EXPECT_LT(rmse, 0.25);
  EXPECT_LT(worst, 5.0);
}

TEST(SculptNode, TilesMatchTheWholeWorldBitForBit) {
  // Smooth strokes, flatten and ramp from the surface at their points, crossing the tiles' edges.
  const std::string text =
      "raise r=900 s=120: 1000 1000, 5000 4000, 9000 2000; smooth r=1200 s=1 scale=400: 2000 5000, 8000 5000; "
      "flatten r=700 f=0.3 s=1: 3300 2000, 6000 6500; ramp r=500 s=0.9: 500 6500, 9500 6000; "
      "smooth r=600 s=0.7: 6600 2000; roughen r=800 s=30 scale=250: 3300 4000, 6700 3000; erase r=500 s=1: 5000 4000";
  const Document d = strokeDoc("sculpt", text);
  EXPECT_EQ(sculpttest::tilesDiffering(d, {}, 3, 2), 0);
  EXPECT_EQ(sculpttest::tilesDiffering(d, {}, 2, 3), 0);
}

TEST(SculptNode, BitIdenticalForAnyThreadCount) {
  const std::vector<Stroke> strokes = sculpttest::randomStrokes(StrokeSet::Sculpt, 200, 10000.0, 3, 1500.0);
  const Document d = strokeDoc("sculpt", sculpt::formatStrokes(strokes), 257, 257);
  const Heightmap one = testutil::eval(d, 1);
  EXPECT_TRUE(sculpttest::sameBits(one, testutil::eval(d, 3)));
  EXPECT_TRUE(sculpttest::sameBits(one, testutil::eval(d, 8)));
}

// The loose functional check of many strokes (bench/sculpt_bench.cpp times 10,000 at 1025²).
TEST(SculptNode, TenThousandStrokesParseAndApply) {
  const std::string text = sculpt::formatStrokes(sculpttest::randomStrokes(StrokeSet::Sculpt, 10000, 10000.0, 11));
  const auto t0 = std::chrono::steady_clock::now();
  const Document d = strokeDoc("sculpt", text, 513, 513);
  EvalOptions opt;
  auto r = evaluate(d, opt);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r) << r.error().describe();
  std::printf("10,000 strokes (%zu bytes of text) at 513²: %.3f s\n", text.size(), seconds);
  EXPECT_LT(seconds, 20.0);  // loose: sanitizers and a busy machine
  for (float v : r->heightmap->data()) ASSERT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace orogen
