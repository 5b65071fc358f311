// Terrain analysis (src/core/analysis): measures against shapes with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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
  EXPECT_EQ(r.depressions, 0u);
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

TEST(Geomorphometry, DepressionsOfNoiseArePositiveAndOfAFilledMapZero) {
  Heightmap m = fixtures::noiseTerrain(129, 4);
  const TerrainReport raw = analyze(m);
  EXPECT_GT(raw.depressions, 0u);
  EXPECT_GT(raw.depressionAreaFraction, 0.0);
  EXPECT_GE(raw.depressionCells, raw.depressions);
  RowRunner rows(1);
  ASSERT_TRUE(hydrology::fillDepressions(m, true, rows));
  const TerrainReport filled = analyze(m);
  EXPECT_EQ(filled.depressions, 0u);
  EXPECT_EQ(filled.depressionAreaFraction, 0.0);
  // A flat map drains to its edges: no depression, every interior cell a flat routed out.
  const TerrainReport flat = analyze(Heightmap(33, 33, {}, 0.5f));
  EXPECT_EQ(flat.depressions, 0u);
  EXPECT_EQ(flat.flatsResolved, 31 * 31);
}

// A plane in whole metres rising from the north edge (row 0, 100 m) by 1 m a row, with three depressions:
// two flat-bottomed boxes (no cell of them lower than all its neighbours) and a one-cell pit.
Heightmap planeWithDepressions() {
  const int n = 40;
  Heightmap m(n, n, {3900.0, 200.0});
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) m.at(x, y) = float((100.0 + y) / 200.0);
  for (int y = 10; y <= 13; ++y)  // 5 x 4 box at 90 m; its lowest rim is row 9 (109 m): 19 m deep
    for (int x = 5; x <= 9; ++x) m.at(x, y) = float(90.0 / 200.0);
  for (int y = 25; y <= 28; ++y)  // 3 x 4 box at 100 m; rim row 24 (124 m): 24 m deep
    for (int x = 20; x <= 22; ++x) m.at(x, y) = float(100.0 / 200.0);
  m.at(30, 15) = float(100.0 / 200.0);  // rim row 14 (114 m): 14 m deep
  return m;
}

TEST(Geomorphometry, DepressionsWithFlatBottomsAreCountedWithTheirArea) {
  const TerrainReport r = analyze(planeWithDepressions());
  // By hand: filling raises the 20 + 12 + 1 cells and nothing else (the rims are at the spill height).
  EXPECT_EQ(r.depressions, 3u);
  EXPECT_EQ(r.depressionCells, 33u);
  EXPECT_DOUBLE_EQ(r.depressionAreaFraction, 33.0 / 1600.0);
  EXPECT_NEAR(r.deepestDepressionMetres, 24.0, 1e-4);
}

// A V-shaped valley on a w x h grid (w odd) of `dx` m cells: the channel runs down the middle column from
// row 1 to the south edge; hillslopes fall to it sideways by `side` m a column (steeper than any channel
// step, so every hillslope cell drains straight to the channel). Edges are outlets, so the channel cell of
// row y drains the interior cells of rows 1..y: A(y) = (w - 2) y cells, known without routing. The channel
// falls from row y to y + 1 by S(y) dx with S(y) = ks A(y)^-theta (Flint's law built in, not measured),
// ks such that the last step (row h - 2) drops `lastDrop` m; row 0 stands `side` m above row 1. round:
// every height to whole metres, as a DEM stores them.
Heightmap vValley(int w, int h, double dx, double theta, double lastDrop, double side, bool round) {
  const int c = (w - 1) / 2;
  const auto area = [&](int y) { return double(w - 2) * double(y) * dx * dx; };
  const double ks = lastDrop / dx / std::pow(area(h - 2), -theta);
  std::vector<double> channel(std::size_t(h), 0.0);
  for (int y = h - 2; y >= 1; --y) channel[std::size_t(y)] = channel[std::size_t(y + 1)] + ks * std::pow(area(y), -theta) * dx;
  channel[0] = channel[1] + side;
  double top = 0.0;
  std::vector<double> metres(std::size_t(w) * std::size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double base = round ? std::round(channel[std::size_t(y)]) : channel[std::size_t(y)];
      const double v = base + side * std::abs(x - c);
      metres[std::size_t(y) * std::size_t(w) + std::size_t(x)] = v;
      top = std::max(top, v);
    }
  Heightmap m(w, h, {dx * (w - 1), top});
  for (std::size_t i = 0; i < metres.size(); ++i) m.data()[i] = float(metres[i] / top);
  return m;
}

TEST(Geomorphometry, DrainageDensityAndHackOfAVValleyAreTheHandComputedOnes) {
  const int w = 33, h = 129;
  const double dx = 100.0;
  const TerrainReport r = analyze(vValley(w, h, dx, 0.5, 1.0, 40.0, false));
  // Channels: A >= max(0.1 km^2, 25 cells) = 25 cells. The middle column's rows 1..127 drain 31 y >= 31 cells
  // each, a hillslope cell at most the 15 cells beside it: 127 channel cells of 100 m steps plus the outlet
  // (row 128, on the edge: no step). 12.7 km of channel on 3.2 km x 12.8 km = 40.96 km^2: 0.31006 km/km^2.
  EXPECT_EQ(r.channelCells, 128u);
  EXPECT_NEAR(r.drainageDensityPerKm, 12.7 / 40.96, 1e-9);
  // Hack: the channel cell of row y has A = 31 y cells and its longest path comes from column 1 of row 1:
  // 15 steps sideways, y - 1 down: L = (14 + y) dx. The same fit over these pairs (fitLine is tested below).
  std::vector<double> la, ll;
  for (int y = 1; y <= h - 2; ++y) {
    la.push_back(std::log10(31.0 * y * dx * dx));
    ll.push_back(std::log10((14.0 + y) * dx));
  }
  const LogFit hand = fitLine(la, ll, true);
  ASSERT_TRUE(std::isfinite(hand.exponent));
  EXPECT_NEAR(r.hack.exponent, hand.exponent, 1e-9);
  EXPECT_NEAR(r.hack.r2, hand.r2, 1e-9);
  EXPECT_EQ(r.hack.cells, hand.cells);
}

TEST(Geomorphometry, FitLineOfAPowerLawIsItsExponent) {
  std::vector<double> x, y;
  for (int i = 0; i < 200; ++i) {
    x.push_back(2.0 + 0.01 * i);
    y.push_back(0.57 * x.back() + 1.0);
  }
  for (bool binned : {false, true}) {
    const LogFit f = fitLine(x, y, binned);
    EXPECT_NEAR(f.exponent, 0.57, 1e-12);
    EXPECT_NEAR(f.r2, 1.0, 1e-12);
  }
  EXPECT_EQ(fitLine(x, y, false).cells, 200u);
  EXPECT_EQ(fitLine(x, y, true).bins, 20);
  // Scatter lowers r2 below 1 even when the bin means lie on the line.
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += (i % 2 ? 0.3 : -0.3);
  EXPECT_LT(fitLine(x, y, true).r2, 0.9);
  EXPECT_TRUE(std::isnan(fitLine({1.0, 2.0}, {1.0, 2.0}, false).exponent));
}

// theta of a V-valley built with S = ks A^-theta and rounded to whole metres: the last channel step drops
// 1 m, so rounding leaves steps of 0, 1 or 2 m near the outlet.
TEST(Geomorphometry, ConcavityOfAnIntegerRoundedFlintProfileIsItsTheta) {
  for (double theta : {0.3, 0.45, 0.6}) {
    const TerrainReport r = analyze(vValley(33, 129, 100.0, theta, 1.0, 50.0, true));
    EXPECT_NEAR(r.concavity.theta, theta, 0.02) << "chi, theta " << theta;
    EXPECT_GT(r.concavity.r2, 0.999) << theta;
    EXPECT_NEAR(r.slopeArea.exponent, theta, 0.03) << "slope-area, theta " << theta;
    EXPECT_GT(r.slopeArea.r2, 0.9) << theta;
    EXPECT_LT(r.slopeArea.r2, 0.999) << theta;  // of the cells: the rounding scatters them
    // Unrounded, chi finds it to the search step.
    EXPECT_NEAR(analyze(vValley(33, 129, 100.0, theta, 1.0, 50.0, false)).concavity.theta, theta, 0.0021) << theta;
  }
}

// A stream-power steady state (n = 1, no diffusion): Flint's law with theta = m by construction of the
// solver; rounded: every height to whole metres, as a DEM stores them.
Heightmap steadyState(double m, double spacing, int n, bool rounded) {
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
    if (step % 50 == 0) before.assign(s.metres().begin(), s.metres().end());
    EXPECT_TRUE(s.step(rows));
    if (step % 50 != 0) continue;
    double change = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i) change = std::max(change, std::abs(s.metres()[i] - before[i]));
    if (change < 1e-9) break;
  }
  double top = 0.0;
  for (double v : s.metres()) top = std::max(top, rounded ? std::round(v) : v);
  Heightmap out(n, n, {spacing * (n - 1), top});
  for (std::size_t i = 0; i < out.sampleCount(); ++i)
    out.data()[i] = float((rounded ? std::round(s.metres()[i]) : s.metres()[i]) / top);
  return out;
}

TEST(Geomorphometry, ConcavityOfIntegerRoundedStreamPowerSteadyStatesIsM) {
  for (double m : {0.3, 0.45, 0.6}) {
    const Heightmap ss = steadyState(m, 100.0, 97, true);
    const TerrainReport r = analyze(ss);
    EXPECT_NEAR(r.concavity.theta, m, 0.02) << "chi, m " << m;
    EXPECT_NEAR(r.slopeArea.exponent, m, 0.03) << "slope-area, m " << m;
    if (m != 0.45) continue;
    // Threads do not change anything.
    const TerrainReport r1 = analyze(ss, 1);
    EXPECT_EQ(r1.concavity.theta, r.concavity.theta);
    EXPECT_EQ(r1.slopeArea.exponent, r.slopeArea.exponent);
    EXPECT_EQ(r1.hack.exponent, r.hack.exponent);
    EXPECT_EQ(r1.meanSlopeDegrees, r.meanSlopeDegrees);
  }
}

TEST(Geomorphometry, ChannelMeasuresOfAMapAndOfItsFilledSelfAreEqual) {
  // Routing runs over the filled surface, so filling first changes no channel measure.
  Heightmap m = fixtures::noiseTerrain(129, 4, 4.0, 6, {12800.0, 1500.0});
  const TerrainReport raw = analyze(m);
  RowRunner rows(1);
  ASSERT_TRUE(hydrology::fillDepressions(m, false, rows));
  const TerrainReport filled = analyze(m);
  EXPECT_GT(raw.depressions, 0u);
  EXPECT_EQ(filled.depressions, 0u);
  EXPECT_EQ(raw.hack.exponent, filled.hack.exponent);
  EXPECT_EQ(raw.concavity.theta, filled.concavity.theta);
  EXPECT_EQ(raw.drainageDensityPerKm, filled.drainageDensityPerKm);
  EXPECT_EQ(raw.channelCells, filled.channelCells);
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
