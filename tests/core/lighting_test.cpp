// Sun shadows and ambient occlusion (src/core/lighting/lighting.hpp).
#include "core/lighting/lighting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace orogen::lighting {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSpacing = 10.0;        // metres between samples
constexpr double kMetresPerUnit = 100.0;  // metres of height 1.0
constexpr int kSize = 129;

// A flat plane at 0 with one 1-sample-wide wall of height `wall` (normalised): a column (north-south) at x,
// or a row (east-west) at y.
Heightmap wallMap(bool column, int at, float wall) {
  Heightmap m(kSize, kSize);
  for (int i = 0; i < kSize; ++i) {
    if (column) {
      m.at(at, i) = wall;
    } else {
      m.at(i, at) = wall;
    }
  }
  return m;
}

struct WallCase {
  double azimuth;  // the sun's compass bearing
  bool column;     // the wall is a column (else a row)
  int at;          // its column or row
  int stepX, stepY;  // one step along the shadow (away from the sun), from the wall at (64, 64) or (at, 64)
  double stepsPerMetre;  // shadow steps per metre of shadow along the sun direction
};

// Counts the shadowed samples (visibility < 0.5) walking away from the sun from the wall, and checks that
// the rest of that walk, and the sun side of the wall, are lit.
void checkWallShadow(const WallCase& c, double elevation) {
  const float wall = 0.5f;  // 50 m
  const Heightmap map = wallMap(c.column, c.at, wall);
  const Heightmap shadow = sunShadow(map, kSpacing, kMetresPerUnit, c.azimuth, elevation, 2);
  const int x0 = c.column ? c.at : 64, y0 = c.column ? 64 : c.at;
  SCOPED_TRACE(testing::Message() << "azimuth " << c.azimuth << " elevation " << elevation);
  EXPECT_EQ(shadow.at(x0, y0), 1.0f) << "the wall's top is lit";
  int shadowed = 0;
  int i = 1;
  for (; x0 + i * c.stepX >= 0 && x0 + i * c.stepX < kSize && y0 + i * c.stepY >= 0 && y0 + i * c.stepY < kSize;
       ++i) {
    if (shadow.at(x0 + i * c.stepX, y0 + i * c.stepY) >= 0.5f) break;
    ++shadowed;
  }
  const double expected = double(wall) * kMetresPerUnit / std::tan(elevation * kPi / 180.0) * c.stepsPerMetre;
  EXPECT_NEAR(double(shadowed), expected, 1.0) << "shadow length in samples";
  // Beyond the shadow's soft edge (one more sample) the plane is lit again, fully.
  for (i += 1; x0 + i * c.stepX >= 0 && x0 + i * c.stepX < kSize && y0 + i * c.stepY >= 0 &&
               y0 + i * c.stepY < kSize;
       ++i)
    ASSERT_EQ(shadow.at(x0 + i * c.stepX, y0 + i * c.stepY), 1.0f) << "lit beyond the shadow, step " << i;
  // The sun side of the wall is lit.
  for (int j = 1; j < 20; ++j) {
    const int x = x0 - j * c.stepX, y = y0 - j * c.stepY;
    if (x < 0 || x >= kSize || y < 0 || y >= kSize) break;
    ASSERT_EQ(shadow.at(x, y), 1.0f) << "sun side, step " << j;
  }
}

TEST(Lighting, WallShadowLengthIsHeightOverTanElevation) {
  const double diagonal = 1.0 / (kSpacing * std::sqrt(2.0));  // one diagonal step per sqrt(2) samples
  const double az120 = std::sin(120.0 * kPi / 180.0) / kSpacing;  // columns per metre along the sun direction
  const WallCase cases[] = {
      {90.0, true, 110, -1, 0, 1.0 / kSpacing},   // from the east: shadow to the west
      {270.0, true, 18, 1, 0, 1.0 / kSpacing},    // from the west
      {0.0, false, 18, 0, 1, 1.0 / kSpacing},     // from the north: shadow to the south (rows grow south)
      {180.0, false, 110, 0, -1, 1.0 / kSpacing}, // from the south
      {135.0, false, 110, -1, -1, diagonal},      // from the south-east: shadow to the north-west
      {315.0, false, 18, 1, 1, diagonal},         // from the north-west
      {45.0, true, 110, -1, 1, diagonal},         // from the north-east, a north-south wall
      {120.0, true, 110, -1, 0, az120},           // off the axes and diagonals: interpolated lines
  };
  for (const WallCase& c : cases)
    for (double elevation : {20.0, 35.0, 50.0, 70.0}) checkWallShadow(c, elevation);
}

TEST(Lighting, SunAtTheZenithCastsNoShadow) {
  const Heightmap map = wallMap(true, 64, 0.5f);
  for (double az : {0.0, 90.0, 135.0, 200.0}) {
    const Heightmap s = sunShadow(map, kSpacing, kMetresPerUnit, az, 90.0, 2);
    for (float v : s.data()) ASSERT_EQ(v, 1.0f);
  }
}

TEST(Lighting, FlatPlaneIsLitAndOpenEverywhere) {
  const Heightmap plane(97, 75, {}, 0.3f);
  for (double az : {0.0, 45.0, 90.0, 123.0, 200.0, 301.0})
    for (double el : {0.5, 10.0, 45.0, 89.5}) {
      const Heightmap s = sunShadow(plane, kSpacing, kMetresPerUnit, az, el, 2);
      ASSERT_EQ(s.width(), plane.width());
      ASSERT_EQ(s.height(), plane.height());
      for (float v : s.data()) ASSERT_EQ(v, 1.0f) << "azimuth " << az << " elevation " << el;
    }
  // A grazing sun over fine samples and tall units: the step's rise (2e-8 units) is below a float's
  // resolution of the heights, so the horizon test must not round it away.
  for (double el : {0.01, 0.1}) {
    const Heightmap s = sunShadow(plane, 1.0, 8000.0, 123.0, el, 2);
    for (float v : s.data()) ASSERT_EQ(v, 1.0f) << "grazing elevation " << el;
  }
  // Full resolution (radius within kAoMaxSteps samples) and the coarse grid (a radius of 100 samples).
  for (double radius : {30.0, 150.0, 1000.0})
    for (int directions : {8, 5, 1}) {
      const Heightmap ao = ambientOcclusion(plane, kSpacing, kMetresPerUnit, radius, directions, 2);
      ASSERT_EQ(ao.width(), plane.width());
      ASSERT_EQ(ao.height(), plane.height());
      for (float v : ao.data()) ASSERT_EQ(v, 1.0f) << "radius " << radius << " directions " << directions;
    }
}

// A V-shaped valley along y centred at x = 64, `depth` deep (normalised), 8 samples to each rim, flat beyond.
Heightmap valley(float depth) {
  Heightmap m(kSize, 65);
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < kSize; ++x) m.at(x, y) = depth * float(std::min(std::abs(x - 64), 8)) / 8.0f;
  return m;
}

TEST(Lighting, ValleyBottomIsDarkerThanItsRimsAndDarkerTheDeeper) {
  for (double radius : {150.0, 600.0}) {  // full resolution; the coarse grid
    SCOPED_TRACE(testing::Message() << "radius " << radius);
    float previous = 1.0f;
    for (float depth : {0.2f, 0.4f, 0.8f, 1.6f}) {  // side slopes 0.25, 0.5, 1, 2
      const Heightmap ao = ambientOcclusion(valley(depth), kSpacing, kMetresPerUnit, radius, 8, 2);
      const float bottom = ao.at(64, 32), rimWest = ao.at(56, 32), rimEast = ao.at(72, 32);
      EXPECT_LT(bottom, rimWest - 0.01f) << "depth " << depth;
      EXPECT_LT(bottom, rimEast - 0.01f) << "depth " << depth;
      EXPECT_LT(bottom, previous) << "deeper valleys are darker, depth " << depth;
      EXPECT_GT(ao.at(4, 32), 0.99f) << "far from the valley the sky is open";
      previous = bottom;
    }
  }
}

// Each direction of a pair sees its own side: a wall 3 samples to the north, or (mirrored) to the south, or to
// the east or west, darkens a sample equally; 6 samples away, less.
TEST(Lighting, OcclusionSeesEachDirectionsOwnSide) {
  for (int directions : {2, 4, 8}) {
    SCOPED_TRACE(testing::Message() << directions << " directions");
    float reference = -1.0f;
    for (auto [column, offset] : {std::pair{false, -3}, {false, 3}, {true, -3}, {true, 3}}) {
      if (directions == 2 && column) continue;  // north and south only
      const Heightmap map = wallMap(column, 64 + offset, 0.5f);
      const float near = ambientOcclusion(map, kSpacing, kMetresPerUnit, 120.0, directions, 2).at(64, 64);
      const float far =
          ambientOcclusion(wallMap(column, 64 + 2 * offset, 0.5f), kSpacing, kMetresPerUnit, 120.0, directions, 2)
              .at(64, 64);
      EXPECT_LT(near, 0.99f) << "wall at " << (column ? "column" : "row") << " offset " << offset;
      EXPECT_LT(near, far) << "a nearer wall is darker, offset " << offset;
      if (reference < 0.0f) reference = near;
      EXPECT_NEAR(near, reference, 1e-6) << "mirrored walls darken equally, offset " << offset;
    }
  }
}

// A rough deterministic terrain: a few sines and a hashed jitter.
Heightmap roughTerrain(int w, int h) {
  Heightmap m(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint32_t k = std::uint32_t(x) * 73856093u ^ std::uint32_t(y) * 19349663u;
      k = (k ^ (k >> 13)) * 0x5bd1e995u;
      const double jitter = double(k >> 8) / double(1u << 24);
      m.at(x, y) = float(0.5 + 0.25 * std::sin(x * 0.07) * std::cos(y * 0.05) + 0.1 * std::sin(x * 0.31 + y * 0.23) +
                         0.02 * jitter);
    }
  return m;
}

// Brute force: marches from the sample towards the sun in quarter-sample steps over the bilinear surface;
// shadowed when a point rises above the ray by more than `margin` metres.
bool bruteForceShadowed(const Heightmap& m, int x, int y, double az, double el, double margin) {
  const double dx = std::sin(az * kPi / 180.0), dy = -std::cos(az * kPi / 180.0), tanEl = std::tan(el * kPi / 180.0);
  const double h0 = m.at(x, y) * kMetresPerUnit;
  for (double t = 0.25;; t += 0.25) {
    const double px = x + t * dx, py = y + t * dy;
    if (px < 0.0 || py < 0.0 || px > m.width() - 1 || py > m.height() - 1) return false;
    if (m.sampleBilinear(px, py) * kMetresPerUnit > h0 + t * kSpacing * tanEl + margin) return true;
  }
}

// The sweep agrees with a brute-force ray march everywhere except within a sample of a shadow edge.
TEST(Lighting, ShadowAgreesWithABruteForceRayMarch) {
  Heightmap map(97, 81);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x)
      map.at(x, y) = float(1.0 + 0.8 * std::sin(x * 0.11) * std::cos(y * 0.09) + 0.4 * std::sin(x * 0.05 + y * 0.13));
  for (double az : {0.0, 90.0, 135.0, 200.0, 250.0, 333.0})
    for (double el : {8.0, 25.0}) {
      const Heightmap s = sunShadow(map, kSpacing, kMetresPerUnit, az, el, 2);
      int shadowed = 0, disagree = 0, awayFromEdges = 0;
      for (int y = 1; y + 1 < map.height(); ++y)
        for (int x = 1; x + 1 < map.width(); ++x) {
          const bool brute = bruteForceShadowed(map, x, y, az, el, 0.0);
          shadowed += brute;
          if (brute == (s.at(x, y) < 0.5f)) continue;
          ++disagree;
          // Allowed only at an edge: a neighbour the brute force sees the other way, or a near-tie (the ray
          // grazes the surface within half a step's rise).
          bool edge = std::abs(s.at(x, y) - 0.5f) < 0.5f;
          for (int j = -1; j <= 1 && !edge; ++j)
            for (int i = -1; i <= 1 && !edge; ++i) edge = bruteForceShadowed(map, x + i, y + j, az, el, 0.0) != brute;
          const double graze = 0.5 * kSpacing * std::tan(el * kPi / 180.0);
          edge = edge || bruteForceShadowed(map, x, y, az, el, graze) != bruteForceShadowed(map, x, y, az, el, -graze);
          if (!edge) ++awayFromEdges;
        }
      SCOPED_TRACE(testing::Message() << "azimuth " << az << " elevation " << el << ": " << shadowed << " shadowed, "
                                      << disagree << " disagree");
      EXPECT_GT(shadowed, 100) << "the terrain casts shadows";
      EXPECT_EQ(awayFromEdges, 0);
      EXPECT_LT(disagree, shadowed / 10 + 5);
    }
}

// Small and thin maps, extreme angles and radii: the output has the input's size, values finite in [0, 1].
TEST(Lighting, EdgeCasesStayInRange) {
  const auto inRange = [](const Heightmap& m, int w, int h) {
    if (m.width() != w || m.height() != h) return false;
    for (float v : m.data())
      if (!(v >= 0.0f && v <= 1.0f)) return false;
    return true;
  };
  for (auto [w, h] : {std::pair{2, 2}, {2, 9}, {9, 2}, {3, 3}, {17, 5}}) {
    Heightmap map(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) map.at(x, y) = float((x * 7 + y * 3) % 5) * 0.2f;
    for (double az : {0.0, 44.9, 45.0, 90.0, 179.99, 225.0, 359.0, -30.0, 720.0})
      for (double el : {-5.0, 0.0, 0.001, 30.0, 89.999, 90.0, 120.0})
        ASSERT_TRUE(inRange(sunShadow(map, kSpacing, kMetresPerUnit, az, el, 2), w, h))
            << w << "x" << h << " azimuth " << az << " elevation " << el;
    for (double radius : {-1.0, 0.0, 5.0, 10.0, 100.0, 1e6})
      for (int directions : {1, 2, 3, 8, 16})
        ASSERT_TRUE(inRange(ambientOcclusion(map, kSpacing, kMetresPerUnit, radius, directions, 2), w, h))
            << w << "x" << h << " radius " << radius << " directions " << directions;
  }
  // Elevation 0 or below: no direct sun at all.
  const Heightmap plane(9, 9, {}, 0.5f);
  const Heightmap down = sunShadow(plane, kSpacing, kMetresPerUnit, 90.0, 0.0, 1);
  for (float v : down.data()) ASSERT_EQ(v, 0.0f);
}

bool bitIdentical(const Heightmap& a, const Heightmap& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.data().data(), b.data().data(), a.sampleCount() * sizeof(float)) == 0;
}

TEST(Lighting, BitIdenticalForAnyThreadCount) {
  const Heightmap map = roughTerrain(301, 257);
  for (double az : {17.0, 90.0, 200.0, 315.0}) {
    const Heightmap one = sunShadow(map, kSpacing, kMetresPerUnit, az, 12.0, 1);
    double dark = 0.0;
    for (float v : one.data()) dark += 1.0 - double(v);
    EXPECT_GT(dark, 100.0) << "the test terrain casts shadows, azimuth " << az;
    for (int threads : {2, 8}) EXPECT_TRUE(bitIdentical(one, sunShadow(map, kSpacing, kMetresPerUnit, az, 12.0, threads)));
  }
  for (double radius : {80.0, 500.0})
    for (int directions : {8, 7}) {
      const Heightmap one = ambientOcclusion(map, kSpacing, kMetresPerUnit, radius, directions, 1);
      for (int threads : {2, 8})
        EXPECT_TRUE(bitIdentical(one, ambientOcclusion(map, kSpacing, kMetresPerUnit, radius, directions, threads)))
            << "radius " << radius << " directions " << directions << " threads " << threads;
    }
}

}  // namespace
}  // namespace orogen::lighting
