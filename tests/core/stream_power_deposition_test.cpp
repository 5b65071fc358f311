// Erosion-deposition in stream power (G > 0; src/core/erosion/incision.hpp): the Davy & Lague steady
// slope, fans at a valley mouth, mass balance, the G -> 0 limit and thread independence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/erosion/port_scale.hpp"
#include "core/erosion/stream_power.hpp"
#include "terrain_fixtures.hpp"

namespace orogen::erosion {
namespace {

constexpr double kWall = 1.0e5;  // edge cells this high are never a receiver: closed edges

// A one-cell-wide channel: column x = 1 of a 3 x len grid drains to its outlet (1, 0); every other edge
// cell is a wall. Starts as a plane rising 1 m a cell.
void channel(StreamPowerSolver& s, int len) {
  auto& h = s.metres();
  for (int y = 0; y < len; ++y)
    for (int x = 0; x < 3; ++x) h[std::size_t(y * 3 + x)] = (x == 1 && y < len - 1) ? double(y) : kWall;
}

StreamPowerParams channelParams(double g) {
  StreamPowerParams p;
  p.upliftMetresPerYear = 1.0e-3;
  p.erodibility = 1.0e-4;
  p.m = 0.5;
  p.n = 1.0;
  p.diffusivity = 0.0;
  p.timeStepYears = 1.0e4;
  p.channelAreaM2 = 0.0;
  p.deposition = g;
  return p;
}

// Steady state of dh/dt = U - K A^m S + (G / A) Qs: all uplifted rock passes through, Qs = U A_up (the
// donors' area), so K A^m S = U (1 + G A_up / A): with G = 1 the channel stands twice as steep far
// downstream as with G = 0. Starting from the G = 0 steady state, G = 1 makes the channel aggrade.
TEST(StreamPowerDeposition, SteadyChannelSlopeIsDavyLague) {
  const int len = 80;
  const double dx = 100.0;
  RowRunner rows(1);
  StreamPowerSolver s0(channelParams(0.0), 3, len, dx);
  channel(s0, len);
  for (int k = 0; k < 400; ++k) ASSERT_TRUE(s0.step(rows));
  StreamPowerSolver s1(channelParams(1.0), 3, len, dx);
  s1.metres() = s0.metres();
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(s1.step(rows));
  const StreamPowerParams p = channelParams(1.0);
  for (int y = 1; y < len - 1; ++y) {
    const double cells = double(len - 1 - y);  // drainage of (1, y), itself included
    const double slope = (s1.metres()[std::size_t(y * 3 + 1)] - s1.metres()[std::size_t((y - 1) * 3 + 1)]) / dx;
    const double expected = p.upliftMetresPerYear * (1.0 + p.deposition * (cells - 1.0) / cells) /
                            (p.erodibility * std::pow(cells * dx * dx, p.m));
    EXPECT_NEAR(slope, expected, 0.03 * expected) << "row " << y;
    const double slope0 = (s0.metres()[std::size_t(y * 3 + 1)] - s0.metres()[std::size_t((y - 1) * 3 + 1)]) / dx;
    const double expected0 = p.upliftMetresPerYear / (p.erodibility * std::pow(cells * dx * dx, p.m));
    EXPECT_NEAR(slope0, expected0, 0.03 * expected0) << "row " << y;
    EXPECT_GT(s1.metres()[std::size_t(y * 3 + 1)], s0.metres()[std::size_t(y * 3 + 1)]) << "aggraded, row " << y;
  }
  EXPECT_EQ(s1.depositionIterationsLastStep(), 1);  // n = 1, nothing filled: one exact pass
}

// A steep V-shaped valley (rows y >= kMouth; its flanks also shed onto the plain along the range front, so
// the fan is checked along the valley's axis) opening onto a gently tilted plain (rows y < kMouth) that
// drains to the lower edge. Edges other than the plain's lower edge are walls unless `oneOutlet`, where only
// the cell below the valley's axis is open.
constexpr int kW = 65, kH = 97, kMouth = 48, kAxis = 32;
Heightmap fanTerrain(bool oneOutlet) {
  const double dx = 50.0, top = 1500.0;
  Heightmap m(kW, kH, WorldExtent{dx * (kW - 1), top});
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double across = std::abs(x - kAxis) * dx;
      double h;
      if (y >= kMouth) h = 100.0 + (y - kMouth) * dx * 0.15 + across * 0.05;  // the valley
      else h = 0.002 * y * dx + (oneOutlet ? 0.001 * across : 0.0);        // the plain
      const bool edge = x == 0 || y == 0 || x == kW - 1 || y == kH - 1;
      if (edge && !(y == 0 && (!oneOutlet || x == kAxis))) h = top;
      m.data()[std::size_t(y * kW + x)] = float(h / top);
    }
  return m;
}

StreamPowerParams fanParams(double g) {
  StreamPowerParams p;
  p.upliftMetresPerYear = 0.0;
  p.erodibility = 1.0e-5;
  p.channelAreaM2 = 0.0;
  p.diffusivity = 0.0;
  p.timeStepYears = 1.0e4;
  p.durationYears = 5.0e4;
  p.deposition = g;
  return p;
}

TEST(StreamPowerDeposition, FanFormsAtTheValleyMouth) {
  for (double g : {0.0, 1.0}) {
    Heightmap h = fanTerrain(false), dep(kW, kH);
    RowRunner rows(2);
    auto r = streamPower(fanParams(g), h, {nullptr, nullptr, &dep}, rows);
    ASSERT_TRUE(r) << r.error().describe();
    const auto at = [&](int x, int y) { return double(dep.data()[std::size_t(y * kW + x)]) * kStreamPowerDepositionScaleMetres; };
    if (g == 0.0) {
      for (float v : dep.data()) ASSERT_EQ(v, 0.0f);
      continue;
    }
    EXPECT_GE(r->depositionIterationsMax, 1);
    EXPECT_LE(r->depositionIterationsMax, 3);
    // Thickest at the mouth (metres), thinning all the way down the fan; nothing laid down in the valley.
    EXPECT_GT(at(kAxis, kMouth - 1), 5.0);
    for (int y = kMouth - 1; y > 3; --y) EXPECT_GT(at(kAxis, y), at(kAxis, y - 1)) << "row " << y;
    for (int y = kMouth; y < kH - 1; ++y) EXPECT_EQ(at(kAxis, y), 0.0) << "row " << y;
    // A cone: the surface slope along the axis is steeper near the mouth than further out on the fan.
    const auto z = [&](int y) { return double(h.data()[std::size_t(y * kW + kAxis)]) * 1500.0; };
    const double near = (z(kMouth - 1) - z(kMouth - 6)) / 5.0, far = (z(kMouth - 20) - z(kMouth - 25)) / 5.0;
    EXPECT_GT(near, 1.3 * far);
    EXPECT_GT(far, 0.0);
  }
}

// U = 0, closed edges but one outlet: what was eroded is what was laid down plus what left.
TEST(StreamPowerDeposition, MassErodedIsDepositedPlusOut) {
  const Heightmap init = fanTerrain(true);
  const double top = init.extent().maxHeightMetres, dx = init.spacingMetres();
  StreamPowerParams p = fanParams(1.0);
  StreamPowerSolver s(p, kW, kH, dx);
  for (std::size_t i = 0; i < init.sampleCount(); ++i) s.metres()[i] = double(init.data()[i]) * top;
  const std::vector<double> h0(s.metres().begin(), s.metres().end());
  RowRunner rows(2);
  double out = 0.0;
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(s.step(rows));
    out += s.sedimentOutLastStepM3();
  }
  double eroded = 0.0, deposited = 0.0;
  for (std::size_t i = 0; i < h0.size(); ++i) {
    eroded += std::max(0.0, h0[i] - s.metres()[i]) * dx * dx;
    deposited += std::max(0.0, s.metres()[i] - h0[i]) * dx * dx;
  }
  EXPECT_GT(deposited, 0.05 * eroded);
  EXPECT_GT(out, 0.0);
  EXPECT_NEAR(eroded, deposited + out, 1e-4 * eroded) << "eroded " << eroded << " deposited " << deposited;
}

// n = 1 is solved exactly, not to a tolerance: after a step every cell satisfies its implicit equation
// h (1 + F) = h* + c qin + F h_receiver, c = min(G / cells, 1), qin = what its donors pass on (their qin plus
// h* - h), or is filled (h_receiver + 1e-6 m, h* + c qin not above h_receiver). A noise terrain with pits
// (filled cells) and basins of thousands of cells, where Gauss-Seidel took 20 passes to get within 1 mm.
TEST(StreamPowerDeposition, LinearSolveSatisfiesTheImplicitEquations) {
  StreamPowerParams p;
  p.deposition = 1.0;
  p.diffusivity = 0.0;
  p.channelAreaM2 = 0.0;
  const Heightmap init = fixtures::noiseTerrain(129, 3);
  const int n = 129;
  const double dx = init.spacingMetres(), top = init.extent().maxHeightMetres;
  StreamPowerSolver s(p, n, n, dx);
  for (std::size_t i = 0; i < init.sampleCount(); ++i) s.metres()[i] = double(init.data()[i]) * top;
  RowRunner rows(2);
  for (int k = 0; k < 4; ++k) ASSERT_TRUE(s.step(rows));
  std::vector<double> ht(s.metres().begin(), s.metres().end());
  for (int y = 1; y < n - 1; ++y)
    for (int x = 1; x < n - 1; ++x) ht[std::size_t(y * n + x)] += p.upliftMetresPerYear * p.timeStepYears;
  ASSERT_TRUE(s.step(rows));
  const auto& h = s.metres();
  const FlowGraph& g = s.graph();
  std::vector<double> cells(h.size(), 0.0), qin(h.size(), 0.0);
  for (std::size_t k = g.stack.size(); k-- > 0;) {  // donors first
    const std::int32_t i = g.stack[k], r = g.receiver[std::size_t(i)];
    cells[std::size_t(i)] += 1.0;
    if (r == i) continue;
    cells[std::size_t(r)] += cells[std::size_t(i)];
    qin[std::size_t(r)] += qin[std::size_t(i)] + ht[std::size_t(i)] - h[std::size_t(i)];
  }
  int filled = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const std::int32_t r = g.receiver[i];
    if (r == std::int32_t(i)) continue;
    const double e0 = ht[i] + std::min(p.deposition / cells[i], 1.0) * qin[i], hr = h[std::size_t(r)];
    if (e0 <= hr) {
      ++filled;
      EXPECT_NEAR(h[i], hr + 1e-6, 1e-9);
      continue;
    }
    const double f = p.erodibility * p.timeStepYears * std::pow(cells[i] * dx * dx, p.m) /
                     (g.receiverDistance(std::int32_t(i)) * dx);
    worst = std::max(worst, std::abs(h[i] * (1.0 + f) - (e0 + f * hr)) / (1.0 + f));
  }
  EXPECT_GT(filled, 0);
  EXPECT_LT(worst, 1e-7) << "metres";
  EXPECT_GE(s.depositionIterationsLastStep(), 1);
}

// G -> 0 is the detachment-limited solver (the unchanged code path at G = 0), bit for bit.
TEST(StreamPowerDeposition, VanishingGIsTheDetachmentLimitedBits) {
  StreamPowerParams p;
  p.durationYears = 10 * p.timeStepYears;
  const Heightmap init = fixtures::noiseTerrain(129, 3);
  Heightmap a = init, b = init;
  RowRunner rows(2);
  ASSERT_TRUE(streamPower(p, a, {}, rows));
  p.deposition = 1e-300;
  auto r = streamPower(p, b, {}, rows);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->depositionIterationsMax, 1);
  EXPECT_FALSE(a == init);
  EXPECT_TRUE(a == b);
}

TEST(StreamPowerDeposition, BitIdenticalForOneAndTwoThreads) {
  StreamPowerParams p;
  p.durationYears = 10 * p.timeStepYears;
  p.deposition = 1.0;
  const Heightmap init = fixtures::noiseTerrain(129, 5);
  Heightmap ref, refDep;
  for (int threads : {1, 2}) {
    Heightmap h = init, dep(129, 129);
    RowRunner rows(threads);
    auto r = streamPower(p, h, {nullptr, nullptr, &dep}, rows);
    ASSERT_TRUE(r) << r.error().describe();
    if (threads == 1) {
      ref = h;
      refDep = dep;
      EXPECT_FALSE(h == init);
    } else {
      EXPECT_TRUE(h == ref);
      EXPECT_TRUE(dep == refDep);
    }
  }
  EXPECT_TRUE(std::any_of(refDep.data().begin(), refDep.data().end(), [](float v) { return v > 0.0f; }));
}

}  // namespace
}  // namespace orogen::erosion
