// Terrain analysis (src/core/analysis): measures against shapes with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/geomorphometry.hpp"
#include "core/erosion/flow_routing.hpp"
#include "core/erosion/stream_power.hpp"
#include "core/hydrology/fill.hpp"
#include "terrain_fixtures.hpp"

namespace orogen::analysis {
namespace {

TerrainReport analyze(const Heightmap& m, int threads = 2) {
  RowRunner rows(threads);
  auto r = analyzeTerrain(m, rows);
  EXPECT_TRUE(r) << r.error().describe();
  return r ? *r : TerrainReport{};
}

TEST(Geomorphometry, HypsometricIntegralOfARampIsOneHalf) {
  const Heightmap plane = fixtures::tiltedPlane(65, 129);
  const TerrainReport r = analyze(plane);
  EXPECT_NEAR(r.hypsometricIntegral, 0.5, 1e-6);
  EXPECT_NEAR(r.meanMetres, 1000.0, 1e-3);
  // A 2000 m rise over the map's depth (128 * 156.25 m = 20 km): atan(0.1) = 5.71 degrees everywhere.
  EXPECT_NEAR(r.meanSlopeDegrees, std::atan(2000.0 / plane.depthMetres()) * 180.0 / M_PI, 1e-3);
  EXPECT_EQ(r.slopeHistogram.counts[1], 65u * 129u);  // the 5-10 degree bin
  std::uint64_t total = 0;
  for (auto c : r.heightHistogram.counts) total += c;
  EXPECT_EQ(total, 65u * 129u);
  EXPECT_EQ(r.pits, 0u);
}

TEST(Geomorphometry, HypsometricIntegralOfAConeIsOneThird) {
  // A square-based cone (pyramid): volume = base * height / 3, so HI = 1/3 as for a round cone.
  const int n = 257;
  Heightmap p(n, n);
  const double c = 0.5 * (n - 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) p.at(x, y) = float(1.0 - std::max(std::abs(x - c), std::abs(y - c)) / c);
  EXPECT_NEAR(analyze(p).hypsometricIntegral, 1.0 / 3.0, 0.005);
}

TEST(Geomorphometry, PitFractionOfNoiseIsPositiveAndOfAFilledMapZero) {
  Heightmap m = fixtures::noiseTerrain(129, 4);
  const TerrainReport raw = analyze(m);
  EXPECT_GT(raw.pitFraction, 0.0);
  EXPECT_GT(raw.pits, 0u);
  RowRunner rows(1);
  ASSERT_TRUE(hydrology::fillDepressions(m, true, rows));
  const TerrainReport filled = analyze(m);
  EXPECT_EQ(filled.pits, 0u);
  EXPECT_EQ(filled.pitFraction, 0.0);
  // A flat map has no closed pit (a pit is strictly lower than all 8 neighbours), and drains anyway.
  const TerrainReport flat = analyze(Heightmap(33, 33, {}, 0.5f));
  EXPECT_EQ(flat.pits, 0u);
  EXPECT_EQ(flat.depressionsResolved, 31 * 31);
}

// A stream-power steady state: Flint's law with theta = m / n by construction.
Heightmap steadyState(double m, double spacing, int n) {
  erosion::StreamPowerParams p;
  p.upliftMetresPerYear = 1e-3;
  p.erodibility = 2e-5;
  p.m = m;
  p.n = 1.0;
  p.diffusivity = 0.0;
  p.timeStepYears = 5e4;
  Heightmap init = fixtures::noiseTerrain(n, 9, 4.0, 4, {spacing * (n - 1), 1.0});
  erosion::StreamPowerSolver s(p, n, n, spacing);
  for (std::size_t i = 0; i < init.sampleCount(); ++i) s.metres()[i] = double(init.data()[i]);
  RowRunner rows(2);
  std::vector<double> before;
  for (int step = 0; step < 2000; ++step) {  // until the heights stop changing
    if (step % 50 == 0) before = s.metres();
    EXPECT_TRUE(s.step(rows));
    if (step % 50 != 0) continue;
    double change = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i) change = std::max(change, std::abs(s.metres()[i] - before[i]));
    if (change < 1e-9) break;
  }
  double top = 0.0;
  for (double v : s.metres()) top = std::max(top, v);
  Heightmap out(n, n, {spacing * (n - 1), top});
  for (std::size_t i = 0; i < out.sampleCount(); ++i) out.data()[i] = float(s.metres()[i] / top);
  return out;
}

TEST(Geomorphometry, ConcavityOfAStreamPowerSteadyStateIsMOverN) {
  const Heightmap ss = steadyState(0.45, 100.0, 97);
  const TerrainReport r = analyze(ss);
  EXPECT_NEAR(r.concavity.exponent, 0.45, 0.045) << "bins " << r.concavity.bins;
  EXPECT_GT(r.concavity.r2, 0.95);
  EXPECT_GT(r.drainageDensityPerKm, 0.0);
  EXPECT_GT(r.channelCells, 0u);
  // Hack's exponent of a D8 network on a square grid: between the plane's 1 and compact basins' 0.5.
  EXPECT_GT(r.hack.exponent, 0.45);
  EXPECT_LT(r.hack.exponent, 0.75);
  // Threads do not change anything.
  const TerrainReport r1 = analyze(ss, 1);
  EXPECT_EQ(r1.concavity.exponent, r.concavity.exponent);
  EXPECT_EQ(r1.hack.exponent, r.hack.exponent);
  EXPECT_EQ(r1.meanSlopeDegrees, r.meanSlopeDegrees);
}

TEST(Geomorphometry, HackExponentOfParallelColumnsIsOne) {
  // On a tilted plane each column is a basin: length grows as the area, h = 1.
  const TerrainReport r = analyze(fixtures::tiltedPlane(33, 257, 1.0f, {1000.0, 100.0}));
  EXPECT_NEAR(r.hack.exponent, 1.0, 0.02);
}

TEST(Geomorphometry, RejectsAMapWithoutHeightUnit) {
  Heightmap m(9, 9, {1000.0, 0.0});
  RowRunner rows(1);
  EXPECT_FALSE(analyzeTerrain(m, rows));
}

}  // namespace
}  // namespace orogen::analysis
