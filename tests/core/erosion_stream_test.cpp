// Flow routing and stream-power physics (src/core/erosion). Small grids: this also runs under ASan+UBSan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/erosion/flow_routing.hpp"
#include "core/erosion/port_scale.hpp"
#include "core/erosion/stream_power.hpp"
#include "core/hydrology/fill.hpp"
#include "d8_reference.hpp"
#include "terrain_fixtures.hpp"
#include "toolbox_test_util.hpp"

namespace orogen::erosion {
namespace {

std::vector<std::int32_t> stackPositions(const FlowGraph& g) {
  std::vector<std::int32_t> pos(g.size(), -1);
  for (std::size_t k = 0; k < g.stack.size(); ++k) pos[std::size_t(g.stack[k])] = std::int32_t(k);
  return pos;
}

bool isEdge(const FlowGraph& g, std::int32_t i) {
  const int x = i % g.width, y = i / g.width;
  return x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1;
}

// Every cell appears once in the stack, after its receiver; outlets are exactly the edge cells;
// receiverPos points at the receiver's stack entry; chunkOrder lists every chunk, largest first.
void expectValidGraph(const FlowGraph& g) {
  const auto pos = stackPositions(g);
  ASSERT_EQ(g.receiverPos.size(), g.stack.size());
  for (std::size_t k = 0; k < g.stack.size(); ++k)
    ASSERT_EQ(g.receiverPos[k], pos[std::size_t(g.receiver[std::size_t(g.stack[k])])]) << "stack entry " << k;
  std::vector<std::int32_t> order = g.chunkOrder;
  const auto size = [&](std::int32_t c) { return g.chunkStart[std::size_t(c) + 1] - g.chunkStart[std::size_t(c)]; };
  for (std::size_t k = 1; k < order.size(); ++k) ASSERT_GE(size(order[k - 1]), size(order[k]));
  std::sort(order.begin(), order.end());
  for (int c = 0; c < g.chunkCount(); ++c) ASSERT_EQ(order[std::size_t(c)], c);
  ASSERT_EQ(order.size(), std::size_t(g.chunkCount()));
  for (std::size_t i = 0; i < g.size(); ++i) {
    ASSERT_GE(pos[i], 0) << "cell " << i << " missing from the stack";
    const std::int32_t r = g.receiver[i];
    if (isEdge(g, std::int32_t(i))) {
      ASSERT_EQ(r, std::int32_t(i));
      continue;
    }
    ASSERT_NE(r, std::int32_t(i)) << "interior cell " << i << " is an outlet";
    ASSERT_LE(std::abs(r % g.width - std::int32_t(i) % g.width), 1);
    ASSERT_LE(std::abs(r / g.width - std::int32_t(i) / g.width), 1) << "receiver is not a neighbour";
    ASSERT_LT(pos[std::size_t(r)], pos[i]) << "donor " << i << " before its receiver " << r;
  }
}

TEST(FlowRouting, TiltedPlaneAreaIsUpslopeCellsInColumn) {
  const int w = 33, h = 41;
  Heightmap plane = fixtures::tiltedPlane(w, h);
  RowRunner rows(2);
  FlowGraph g;
  ASSERT_TRUE(routeFlow(plane, g, rows));
  expectValidGraph(g);
  const double cellArea = std::pow(plane.spacingMetres(), 2);
  std::vector<double> area;
  drainageArea(g, cellArea, area, rows);
  for (int y = 0; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      // Interior cells drain north down their column; row 0 receives the whole column (rows 0..h-2).
      const double cells = y == 0 ? double(h - 1) : double(h - 1 - y);
      ASSERT_DOUBLE_EQ(area[std::size_t(y * w + x)], cells * cellArea) << x << "," << y;
    }
}

TEST(FlowRouting, ConeAreaGrowsAsTheEnclosedDisc) {
  const int n = 129;
  Heightmap c = fixtures::cone(n);
  RowRunner rows(2);
  FlowGraph g;
  ASSERT_TRUE(routeFlow(c, g, rows));
  expectValidGraph(g);
  std::vector<std::uint32_t> cells;
  drainageCells(g, cells, rows);
  const double ctr = 0.5 * (n - 1);
  const auto radius = [&](std::int32_t i) { return std::hypot(i % n - ctr, i / n - ctr); };
  for (double r0 : {8.0, 16.0, 32.0, 48.0}) {
    // Flow leaving the disc of radius r0 (cells inside whose receiver is outside) carries exactly the
    // cells inside: everything on a cone drains outwards.
    double inside = 0.0, crossing = 0.0;
    // Per cell on the rim: the analytic contributing area of an annulus sector, pi r0^2 / (2 pi r0) per
    // cell of contour, i.e. r0 / 2 cells; D8 concentrates flow along 8 directions, so compare the mean.
    double rimSum = 0.0;
    int rimCount = 0;
    for (std::int32_t i = 0; i < n * n; ++i) {
      const double ri = radius(i);
      if (ri < r0) {
        inside += 1.0;
        if (radius(g.receiver[std::size_t(i)]) >= r0) crossing += cells[std::size_t(i)];
      }
      if (ri >= r0 && ri < r0 + 1.0) {
        rimSum += cells[std::size_t(i)];
        ++rimCount;
      }
    }
    EXPECT_DOUBLE_EQ(crossing, inside) << "r0 " << r0;
    const double meanRim = rimSum / rimCount;
    const double analytic = (M_PI * (r0 + 1.0) * (r0 + 1.0)) / rimCount;  // the disc through the rim, shared by its cells
    EXPECT_NEAR(meanRim / analytic, 1.0, 0.25) << "r0 " << r0 << " mean rim area " << meanRim << " analytic " << analytic;
  }
}

TEST(FlowRouting, OutletAreasSumToTheWholeGrid) {
  Heightmap m = fixtures::noiseTerrain(129, 7);
  RowRunner rows(2);
  FlowGraph g;
  ASSERT_TRUE(routeFlow(m, g, rows));
  EXPECT_GT(g.pitsResolved, 0) << "a noise map has pits: the test should exercise the basin graph";
  expectValidGraph(g);
  const double cellArea = std::pow(m.spacingMetres(), 2);
  std::vector<double> area;
  drainageArea(g, cellArea, area, rows);
  double outlets = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.receiver[i] == std::int32_t(i)) outlets += area[i];
  EXPECT_NEAR(outlets, double(g.size()) * cellArea, 1e-6 * double(g.size()) * cellArea);
}

TEST(FlowRouting, PitInABowlDrainsToTheEdge) {
  const int n = 65;
  Heightmap bowl(n, n);
  const double c = 0.5 * (n - 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double r = std::hypot(x - c, y - c) / c;
      bowl.at(x, y) = float(0.5 + 0.3 * r * r);        // a bowl: lowest at the centre
      if (r > 0.9) bowl.at(x, y) = float(0.2 + r * 0.1);  // a rim falling away to the edge
    }
  RowRunner rows(1);
  FlowGraph g;
  ASSERT_TRUE(routeFlow(bowl, g, rows));
  EXPECT_GE(g.pitsResolved, 1);
  expectValidGraph(g);
  // The centre's path reaches an edge cell.
  std::int32_t i = std::int32_t(c) * n + std::int32_t(c);
  int steps = 0;
  while (g.receiver[std::size_t(i)] != i && steps < n * n) {
    i = g.receiver[std::size_t(i)];
    ++steps;
  }
  EXPECT_TRUE(isEdge(g, i));
  std::vector<std::uint32_t> cells;
  drainageCells(g, cells, rows);
  EXPECT_GT(cells[std::size_t(i)], std::uint32_t(n * n / 2)) << "the whole bowl drains out through one pass";
}


// Both paths (double precision, the stream-power solver's, and float, the hydrology nodes') pick receivers with
// Highway. On the same values, with ties (heights rounded to whole metres), flats, NaN cells and a width that
// leaves a scalar tail, every SIMD target must give the scalar rule's receivers, and both the same graph.
TEST(FlowRouting, VectorisedReceiversMatchTheScalarRuleOnEveryTarget) {
  const Heightmap noise = fixtures::noiseTerrain(67, 3);
  Heightmap m(67, 41, noise.extent());
  for (int y = 0; y < 41; ++y)
    for (int x = 0; x < 67; ++x) m.at(x, y) = std::round(noise.at(x, y) * 40.0f);  // many equal neighbours
  for (int y = 10; y < 20; ++y)
    for (int x = 30; x < 45; ++x) m.at(x, y) = 7.0f;  // a flat
  m.at(12, 9) = std::numeric_limits<float>::quiet_NaN();
  m.at(50, 30) = std::numeric_limits<float>::quiet_NaN();
  std::vector<double> d(m.data().begin(), m.data().end());
  const std::vector<std::int32_t> reference = fixtures::d8Receivers(m);
  RowRunner rows(2);
  FlowGraph first;
  ASSERT_TRUE(routeFlow(m, first, rows));
  ASSERT_GT(first.pitsResolved, 0);
  const auto targets = toolbox_test::forEachSimdTarget([&](const std::string& target) {
    FlowGraph gf, gd, sinksF, sinksD;
    ASSERT_TRUE(routeFlow(m, sinksF, rows, {false, true}));
    ASSERT_TRUE(routeFlow(std::span<const double>(d), 67, 41, sinksD, rows, {false, true}));
    EXPECT_TRUE(std::equal(reference.begin(), reference.end(), sinksF.receiver.begin())) << "float, " << target;
    EXPECT_TRUE(std::equal(reference.begin(), reference.end(), sinksD.receiver.begin())) << "double, " << target;
    ASSERT_TRUE(routeFlow(m, gf, rows));
    ASSERT_TRUE(routeFlow(std::span<const double>(d), 67, 41, gd, rows));
    EXPECT_EQ(gd.receiver, gf.receiver) << target;
    EXPECT_EQ(gd.stack, gf.stack) << target;
    EXPECT_EQ(gf.receiver, first.receiver) << target;
    EXPECT_EQ(gd.pitsResolved, gf.pitsResolved) << target;
  });
  EXPECT_FALSE(targets.empty());
}

TEST(FlowRouting, FillLeavesNoPitsAndThreadsAgree) {
  Heightmap m = fixtures::noiseTerrain(97, 3);
  EXPECT_GT(countPits(m), 0u);
  RowRunner rows(1);
  Heightmap filled = m;
  ASSERT_TRUE(hydrology::fillDepressions(filled, true, rows));
  EXPECT_EQ(countPits(filled), 0u);
  for (std::size_t i = 0; i < m.sampleCount(); ++i) ASSERT_GE(filled.data()[i], m.data()[i]);
  FlowGraph g1, g8;
  RowRunner r8(8);
  ASSERT_TRUE(routeFlow(m, g1, rows));
  ASSERT_TRUE(routeFlow(m, g8, r8));
  EXPECT_EQ(g1.receiver, g8.receiver);
  EXPECT_EQ(g1.stack, g8.stack);
}

// Steady state of dh/dt = U - K A^m S^n: S = (U/K)^(1/n) A^(-m/n). Fit log S = a + b log A on the cells.
struct Fit {
  double slope = 0.0, intercept = 0.0;
};
Fit fitLine(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return {sxy / sxx, my - sxy / sxx * mx};
}

void expectSteadyState(double m, double nExp) {
  StreamPowerParams p;
  p.upliftMetresPerYear = 1e-3;
  p.erodibility = nExp == 1.0 ? 2e-5 : 2e-7;
  p.m = m;
  p.n = nExp;
  p.diffusivity = 0.0;
  p.timeStepYears = 5e4;
  const int n = 49;
  Heightmap init = fixtures::noiseTerrain(n, 11, 3.0, 3, {4800.0, 100.0});
  for (float& v : init.data()) v *= 0.01f;
  StreamPowerSolver s(p, n, n, init.spacingMetres());
  for (std::size_t i = 0; i < init.sampleCount(); ++i) s.metres()[i] = double(init.data()[i]) * 100.0;
  RowRunner rows(2);
  double change = 0.0;
  for (int step = 0; step < 3000; ++step) {
    const std::vector<double> before(s.metres().begin(), s.metres().end());
    ASSERT_TRUE(s.step(rows));
    change = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i) change = std::max(change, std::abs(s.metres()[i] - before[i]));
    if (change < 1e-9) break;
  }
  ASSERT_LT(change, 1e-6) << "not at steady state";
  ASSERT_TRUE(s.route(rows));  // the graph and drainage of the final surface
  const FlowGraph& g = s.graph();
  const double dx = init.spacingMetres();
  std::vector<double> la, ls;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const std::int32_t r = g.receiver[i];
    if (r == std::int32_t(i)) continue;
    const double slope = (s.metres()[i] - s.metres()[std::size_t(r)]) / (g.receiverDistance(std::int32_t(i)) * dx);
    ASSERT_GT(slope, 0.0);
    la.push_back(std::log(double(s.drainageCells()[i]) * dx * dx));
    ls.push_back(std::log(slope));
  }
  const Fit f = fitLine(la, ls);
  EXPECT_NEAR(-f.slope, m / nExp, 0.1 * m / nExp) << "concavity";
  const double prefactor = std::pow(p.upliftMetresPerYear / p.erodibility, 1.0 / nExp);
  EXPECT_NEAR(std::exp(f.intercept) / prefactor, 1.0, 0.1) << "steepness (U/K)^(1/n)";
}

TEST(StreamPower, SteadyStateFollowsFlintsLawLinear) { expectSteadyState(0.5, 1.0); }
TEST(StreamPower, SteadyStateFollowsFlintsLawNonLinear) { expectSteadyState(0.6, 1.5); }

void expectBitIdentical(double diffusivity) {
  StreamPowerParams p;
  p.durationYears = 20 * p.timeStepYears;
  p.diffusivity = diffusivity;
  const Heightmap init = fixtures::noiseTerrain(129, 5);
  Heightmap ref;
  Heightmap refFlow, refErosion;
  for (int threads : {1, 2, 8}) {
    Heightmap h = init, flow(129, 129), erosion(129, 129);
    RowRunner rows(threads);
    auto r = streamPower(p, h, {&flow, &erosion}, rows);
    ASSERT_TRUE(r) << r.error().describe();
    EXPECT_GE(r->diffusionSubsteps, 1);
    if (threads == 1) {
      ref = h;
      refFlow = flow;
      refErosion = erosion;
      EXPECT_FALSE(h == init);
    } else {
      EXPECT_TRUE(h == ref) << threads << " threads";
      EXPECT_TRUE(flow == refFlow) << threads << " threads";
      EXPECT_TRUE(erosion == refErosion) << threads << " threads";
    }
  }
  for (float v : refFlow.data()) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
  for (float v : refErosion.data()) ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
}

// The ports are in world units (port_scale.hpp): erosion is the metres removed over its fixed scale, so the
// map's largest value is the report's maximum over that scale (not 1, as when each map was divided by its
// own maximum); flow is the drainage area's transfer, the same at every cell that drains as much.
TEST(StreamPower, PortsAreMetresAndSquareMetresOverFixedScales) {
  StreamPowerParams p;
  p.durationYears = 5 * p.timeStepYears;
  const Heightmap init = fixtures::noiseTerrain(129, 5);
  Heightmap h = init, flow(129, 129), erosion(129, 129);
  RowRunner rows(2);
  auto r = streamPower(p, h, {&flow, &erosion}, rows);
  ASSERT_TRUE(r) << r.error().describe();
  ASSERT_GT(r->maxErosionMetres, 0.0);
  EXPECT_FLOAT_EQ(*std::max_element(erosion.data().begin(), erosion.data().end()),
                  depthPort(r->maxErosionMetres, kStreamPowerErosionScaleMetres));
  // No time steps: the flow of the input, routed in metres as the solver does.
  p.durationYears = 0.0;
  h = init;
  ASSERT_TRUE(streamPower(p, h, {&flow, nullptr}, rows));
  StreamPowerSolver solver(p, 129, 129, init.spacingMetres());
  for (std::size_t i = 0; i < init.sampleCount(); ++i)
    solver.metres()[i] = double(init.data()[i]) * init.extent().maxHeightMetres;
  ASSERT_TRUE(solver.route(rows));
  const std::vector<std::uint32_t>& cells = solver.drainageCells();
  const double cellArea = init.spacingMetres() * init.spacingMetres();
  int channels = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ASSERT_EQ(flow.data()[i], flowPort(cells[i] * cellArea, kStreamPowerFlowLowM2, kStreamPowerFlowHighM2)) << i;
    channels += flow.data()[i] > 0.0f;
  }
  EXPECT_GT(channels, 100);
  EXPECT_EQ(flowPort(1.0e4, 1.0e4, 1.0e8), 0.0f);
  EXPECT_FLOAT_EQ(flowPort(1.0e6, 1.0e4, 1.0e8), 0.5f);
  EXPECT_EQ(flowPort(1.0e9, 1.0e4, 1.0e8), 1.0f);
}

// A V-shaped valley on 1 km, 0.3 |x - 500 m| + 0.05 y (metres), draining north: its floor collects the whole
// map's width, a drainage area in m² that does not depend on the resolution, and its sides drain less than a
// hectare. At 129² and 513² (no time steps: the routing of the input) the flow ports agree at the same world
// positions within 0.01 wherever the floor drains at least 100 m of valley (near its head a coarse cell's own
// area is a larger part of what drains there). Over log(cells) / log(samples) (before) they differed by up
// to 0.09 (the sides: a cell draining only itself is 0 at both sizes, one fine cell from the edge 0.09).
TEST(StreamPower, FlowPortAgreesAtTwoResolutions) {
  const auto flowOf = [](int n) {
    Heightmap h(n, n, WorldExtent{1000.0, 1000.0});
    const double s = h.spacingMetres();
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) h.at(x, y) = float((0.3 * std::fabs(x * s - 500.0) + 0.05 * y * s) / 1000.0);
    StreamPowerParams p;
    p.durationYears = 0.0;
    Heightmap flow(n, n);
    RowRunner rows(2);
    EXPECT_TRUE(streamPower(p, h, {&flow, nullptr}, rows));
    return flow;
  };
  const Heightmap coarse = flowOf(129), fine = flowOf(513);
  double worst = 0.0;
  float floorFlow = 0.0f;
  for (int y = 0; y < 129; ++y) {
    if (y * 1000.0 / 128.0 > 900.0) break;
    for (int x = 0; x < 129; ++x) worst = std::max(worst, double(std::fabs(coarse.at(x, y) - fine.at(4 * x, 4 * y))));
    floorFlow = std::max(floorFlow, coarse.at(64, y));
  }
  EXPECT_GT(floorFlow, 0.45f) << "the valley floor drains the map (1 km², 0.5)";
  EXPECT_LE(worst, 0.01);
}

// D dt / dx^2 = 0.66 (ADI) and 0.16 (explicit) on a 129^2, 10 km grid.
TEST(StreamPower, BitIdenticalForOneTwoEightThreadsAdi) { expectBitIdentical(0.2); }
TEST(StreamPower, BitIdenticalForOneTwoEightThreadsExplicit) { expectBitIdentical(0.05); }

// h = A exp(-r^2 / (2 s^2)) under dh/dt = D lap h stays Gaussian with s^2 + 2 D t: the peak falls to
// A s0^2 / (s0^2 + 2 D t). Here 2 D t = s0^2: half the height. D dt / dx^2 = 2 takes the ADI scheme,
// 0.2 the explicit one.
void expectGaussianDiffusion(double timeStep, int steps) {
  StreamPowerParams p;
  p.upliftMetresPerYear = 0.0;
  p.erodibility = 0.0;
  p.diffusivity = 1.0;
  p.timeStepYears = timeStep;
  const int n = 129;
  const double dx = 10.0, s0 = 80.0;
  StreamPowerSolver solver(p, n, n, dx);
  const double c = 0.5 * (n - 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      solver.metres()[std::size_t(y * n + x)] = 100.0 * std::exp(-(std::pow((x - c) * dx, 2) + std::pow((y - c) * dx, 2)) / (2 * s0 * s0));
  RowRunner rows(2);
  for (int step = 0; step < steps; ++step) ASSERT_TRUE(solver.step(rows));  // t = 3200 yr: 2 D t = s0^2
  const double peak = solver.metres()[std::size_t(64 * n + 64)];
  EXPECT_NEAR(peak, 50.0, 1.5);
  // Symmetric, and the edges stay at base level.
  EXPECT_DOUBLE_EQ(solver.metres()[std::size_t(64 * n + 60)], solver.metres()[std::size_t(60 * n + 64)]);
  EXPECT_DOUBLE_EQ(solver.metres()[0], 100.0 * std::exp(-2 * std::pow(c * dx, 2) / (2 * s0 * s0)));
}

// A plane (in x and y) has no curvature: diffusion between its fixed edges must leave it as it is.
TEST(StreamPower, DiffusionLeavesAPlaneAlone) {
  for (double timeStep : {20.0, 500.0}) {  // D dt / dx^2 = 0.2 (explicit) and 5 (ADI, 2 substeps)
    StreamPowerParams p;
    p.upliftMetresPerYear = 0.0;
    p.erodibility = 0.0;
    p.diffusivity = 1.0;
    p.timeStepYears = timeStep;
    const int w = 40, h = 31;
    StreamPowerSolver solver(p, w, h, 10.0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) solver.metres()[std::size_t(y * w + x)] = 100.0 + 3.0 * x + 7.0 * y;
    const std::vector<double> start(solver.metres().begin(), solver.metres().end());
    RowRunner rows(2);
    for (int step = 0; step < 10; ++step) ASSERT_TRUE(solver.step(rows));
    for (std::size_t i = 0; i < start.size(); ++i) ASSERT_NEAR(solver.metres()[i], start[i], 1e-9) << "dt " << timeStep << " cell " << i;
  }
}

TEST(StreamPower, DiffusionSpreadsAGaussianAsTheHeatEquationAdi) { expectGaussianDiffusion(200.0, 16); }
TEST(StreamPower, DiffusionSpreadsAGaussianAsTheHeatEquationExplicit) { expectGaussianDiffusion(20.0, 160); }

TEST(StreamPower, CancelStopsWithinAStepAndLeavesTheMapAlone) {
  StreamPowerParams p;
  p.durationYears = 1000 * p.timeStepYears;
  const Heightmap init = fixtures::noiseTerrain(65, 2);
  Heightmap h = init;
  CancelToken token;
  RowRunner rows(2, &token);
  float last = 0.0f;
  rows.setProgress([&](float f) {
    last = f;
    if (f >= 0.003f) token.cancel();  // after 3 of 1000 steps
  });
  auto r = streamPower(p, h, {}, rows);
  ASSERT_FALSE(r);
  EXPECT_TRUE(r.error().isCancelled());
  EXPECT_LT(last, 0.01f);
  EXPECT_TRUE(h == init);
}

TEST(StreamPower, RejectsOutOfRangeParameters) {
  StreamPowerParams p;
  p.n = 9.0;
  Heightmap h = fixtures::noiseTerrain(17, 1);
  RowRunner rows(1);
  auto r = streamPower(p, h, {}, rows);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().context().parameter, "n");
  EXPECT_EQ(streamPowerParamTable().size(), 16u);
  p.n = 1.0;
  p.channelAreaM2 = -1.0;
  r = streamPower(p, h, {}, rows);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().context().parameter, "channel_area");
}

}  // namespace
}  // namespace orogen::erosion
