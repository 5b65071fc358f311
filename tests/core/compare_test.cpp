// core/compare: the statistics of B - A in metres, resampling B onto A's grid, the legend's nice range and
// the diverging ramp, with exact values.
#include "core/compare/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orogen::compare {
namespace {

Heightmap fromValues(int w, int h, std::initializer_list<float> v) {
  Heightmap m(w, h, WorldExtent{1000.0, 1000.0});
  std::size_t i = 0;
  for (float f : v) m.data()[i++] = f;
  return m;
}

TEST(Compare, StatsOfKnownDifferences) {
  // maxHeight 1000 m: d = B - A = {125, 0, -250, 0, 250, 0} m (all exact in binary).
  const Heightmap a = fromValues(3, 2, {0.0f, 0.25f, 0.5f, 0.5f, 0.75f, 1.0f});
  const Heightmap b = fromValues(3, 2, {0.125f, 0.25f, 0.25f, 0.5f, 1.0f, 1.0f});
  auto s = differenceStats(a, b, 1000.0);
  ASSERT_TRUE(s) << s.error().describe();
  EXPECT_DOUBLE_EQ(s->meanMetres, 125.0 / 6.0);
  EXPECT_DOUBLE_EQ(s->meanAbsMetres, 625.0 / 6.0);
  EXPECT_DOUBLE_EQ(s->minMetres, -250.0);
  EXPECT_DOUBLE_EQ(s->maxMetres, 250.0);
  EXPECT_DOUBLE_EQ(s->maxAbsMetres, 250.0);
  EXPECT_DOUBLE_EQ(s->rmseMetres, std::sqrt(140625.0 / 6.0));
  EXPECT_EQ(s->samples, 6u);
  EXPECT_EQ(s->width, 3);
  EXPECT_EQ(s->height, 2);
  // The difference field gives the same numbers, and B - A with the roles swapped flips the signs.
  auto d = differenceMetres(a, b, 1000.0);
  ASSERT_TRUE(d);
  EXPECT_FLOAT_EQ(d->at(2, 0), -250.0f);
  EXPECT_FLOAT_EQ(d->at(1, 1), 250.0f);
  const DifferenceStats f = statsOf(*d);
  EXPECT_DOUBLE_EQ(f.meanMetres, s->meanMetres);
  EXPECT_DOUBLE_EQ(f.rmseMetres, s->rmseMetres);
  auto r = differenceStats(b, a, 1000.0);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->minMetres, -250.0);
  EXPECT_DOUBLE_EQ(r->meanMetres, -125.0 / 6.0);
}

TEST(Compare, NegativeOnlyDifferenceHasNegativeMax) {
  // The signed max is the largest d, not the largest |d|: every sample lower gives a negative max.
  const Heightmap a = fromValues(2, 2, {0.5f, 0.5f, 0.5f, 0.5f});
  const Heightmap b = fromValues(2, 2, {0.25f, 0.375f, 0.25f, 0.25f});
  auto s = differenceStats(a, b, 2000.0);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->maxMetres, -250.0);
  EXPECT_DOUBLE_EQ(s->minMetres, -500.0);
  EXPECT_DOUBLE_EQ(s->maxAbsMetres, 500.0);
}

TEST(Compare, ItselfIsZero) {
  Heightmap a(17, 9);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 17; ++x) a.at(x, y) = float(x * y) / 200.0f;
  auto s = differenceStats(a, a, 2000.0);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->meanMetres, 0.0);
  EXPECT_EQ(s->maxAbsMetres, 0.0);
  EXPECT_EQ(s->rmseMetres, 0.0);
  EXPECT_EQ(s->samples, 17u * 9u);
}

TEST(Compare, SizesMustMatch) {
  auto s = differenceStats(Heightmap(65, 65), Heightmap(33, 33), 2000.0);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().describe(), "A is 65x65 samples, B is 33x33: the sizes must match (resample B onto A's grid first)");
  EXPECT_EQ(s.error().kind(), Error::Kind::Usage);
  EXPECT_FALSE(differenceMetres(Heightmap(4, 4), Heightmap(4, 5), 1.0));
}

TEST(Compare, ResampleOntoAGridBilinearly) {
  // B: 3x3, each row 0, 0.5, 1 -> on a 5x5 grid 0, 0.25, 0.5, 0.75, 1 (corners on corners).
  const Heightmap b = fromValues(3, 3, {0.0f, 0.5f, 1.0f, 0.0f, 0.5f, 1.0f, 0.0f, 0.5f, 1.0f});
  auto r = resampleOnto(Heightmap(5, 5), b);
  ASSERT_TRUE(r) << r.error().describe();
  ASSERT_EQ(r->width(), 5);
  ASSERT_EQ(r->height(), 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_FLOAT_EQ(r->at(x, y), 0.25f * float(x)) << x << "," << y;
  auto same = resampleOnto(Heightmap(3, 3), b);
  ASSERT_TRUE(same);
  EXPECT_TRUE(*same == b);
  // 5x3 covers half the depth of 3x3 at the same width: refused.
  auto bad = resampleOnto(Heightmap(5, 3), b);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().describe(),
            "A is 5x3 samples, B is 3x3: different shapes cover different ground (the same (width-1):(height-1) is needed)");
  EXPECT_TRUE(resampleOnto(Heightmap(9, 5), Heightmap(5, 3)));  // 8:4 == 4:2
}

TEST(Compare, ComparableTerrains) {
  TerrainSettings a, b;
  EXPECT_TRUE(checkComparable(a, b));
  b.width = 513;  // resolution alone does not matter
  EXPECT_TRUE(checkComparable(a, b));
  b.sizeMetres = 8000.0;
  auto st = checkComparable(a, b);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().describe(), "A is 10000 m wide, B is 8000 m: terrains of different sizes in metres are not compared");
  b.sizeMetres = a.sizeMetres;
  b.maxHeightMetres = 2500.0;
  st = checkComparable(a, b);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().describe(), "A's maximum height is 2000 m, B's is 2500 m: they must be the same to compare heights");
}

TEST(Compare, NiceRange) {
  EXPECT_DOUBLE_EQ(niceRange(0.0), 1.0);
  EXPECT_DOUBLE_EQ(niceRange(std::nan("")), 1.0);
  EXPECT_DOUBLE_EQ(niceRange(0.3), 0.5);
  EXPECT_DOUBLE_EQ(niceRange(1.0), 1.0);
  EXPECT_DOUBLE_EQ(niceRange(1.01), 2.0);
  EXPECT_DOUBLE_EQ(niceRange(2.2), 2.5);
  EXPECT_DOUBLE_EQ(niceRange(3.7), 5.0);
  EXPECT_DOUBLE_EQ(niceRange(5.0), 5.0);
  EXPECT_DOUBLE_EQ(niceRange(7.0), 10.0);
  EXPECT_DOUBLE_EQ(niceRange(21.0), 25.0);
  EXPECT_DOUBLE_EQ(niceRange(100.0), 100.0);
  EXPECT_DOUBLE_EQ(niceRange(101.0), 200.0);
  EXPECT_DOUBLE_EQ(niceRange(999.0), 1000.0);
  EXPECT_DOUBLE_EQ(niceRange(0.0012), 0.002);
}

TEST(Compare, DivergingRamp) {
  EXPECT_EQ(divergingColour(0.0, 10.0), (Rgb8{255, 255, 255}));
  EXPECT_EQ(divergingColour(-10.0, 10.0), (Rgb8{33, 102, 172}));
  EXPECT_EQ(divergingColour(10.0, 10.0), (Rgb8{178, 24, 43}));
  EXPECT_EQ(divergingColour(-50.0, 10.0), (Rgb8{33, 102, 172}));  // clamped
  EXPECT_EQ(divergingColour(1e9, 10.0), (Rgb8{178, 24, 43}));
  // Half way: 255 + (end - 255) / 2, rounded to nearest (x.5 away from zero).
  EXPECT_EQ(divergingColour(5.0, 10.0), (Rgb8{217, 140, 149}));
  EXPECT_EQ(divergingColour(-5.0, 10.0), (Rgb8{144, 179, 214}));
  EXPECT_EQ(divergingColour(std::nan(""), 10.0), (Rgb8{255, 255, 255}));
}

TEST(Compare, TickLabels) {
  EXPECT_EQ(tickLabel(0.0), "0");
  EXPECT_EQ(tickLabel(12.5), "+12.5");
  EXPECT_EQ(tickLabel(-25.0), "-25");
  EXPECT_EQ(tickLabel(0.25), "+0.25");
  EXPECT_EQ(tickLabel(25000.0), "+25000");
}

}  // namespace
}  // namespace orogen::compare
