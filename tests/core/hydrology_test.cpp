// Hydrology (src/core/hydrology, the fill, flow and rivers nodes). Small grids: this also runs under
// ASan+UBSan.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <limits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numeric>
#include <vector>

#include "../../bench/fill_baseline.hpp"
#include "core/document.hpp"
#include "core/erosion/flow_routing.hpp"
#include "core/evaluator.hpp"
#include "core/hydrology/fill.hpp"
#include "core/hydrology/flow.hpp"
#include "core/hydrology/rivers.hpp"
#include "terrain_fixtures.hpp"

namespace orogen::hydrology {
namespace {

constexpr int kDx[8] = {0, 0, -1, 1, -1, 1, -1, 1};
constexpr int kDy[8] = {-1, 1, 0, 0, -1, -1, 1, 1};

bool isEdge(const Heightmap& m, int x, int y) { return x == 0 || y == 0 || x == m.width() - 1 || y == m.height() - 1; }

// Interior cells with no strictly lower neighbour: pits and flats (stricter than erosion::countPits, which
// counts only cells strictly lower than all 8).
std::size_t cellsWithoutLowerNeighbour(const Heightmap& m) {
  std::size_t n = 0;
  for (int y = 1; y < m.height() - 1; ++y)
    for (int x = 1; x < m.width() - 1; ++x) {
      bool lower = false;
      for (int k = 0; k < 8 && !lower; ++k) lower = m.at(x + kDx[k], y + kDy[k]) < m.at(x, y);
      n += lower ? 0 : 1;
    }
  return n;
}

// Noise quantised to `levels` steps: terraces with wide flats (pits that touch at equal height).
Heightmap terraced(int size, std::uint32_t seed, int levels) {
  Heightmap m = fixtures::noiseTerrain(size, seed);
  for (float& v : m.data()) v = std::floor(v * float(levels)) / float(levels);
  return m;
}

// V-shaped valley: h = |x - xc| * sx + y * sy. Hillslopes drain across to the channel column xc, which
// drains north to row 0.
Heightmap valley(int w, int h, double sx = 0.01, double sy = 0.001) {
  Heightmap m(w, h);
  const int xc = w / 2;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at(x, y) = float(std::abs(x - xc) * sx + y * sy);
  return m;
}

std::vector<double> cellsOf(const Heightmap& m, FlowMethod method, bool depressions = true, int threads = 2) {
  RowRunner rows(threads);
  FlowParams p;
  p.method = method;
  p.depressions = depressions;
  HugeVector<double> cells;
  EXPECT_TRUE(drainageCells(m, p, cells, rows));
  return std::vector<double>(cells.begin(), cells.end());
}

double edgeSum(const Heightmap& m, const std::vector<double>& cells) {
  double s = 0.0;
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x)
      if (isEdge(m, x, y)) s += cells[std::size_t(y) * std::size_t(m.width()) + std::size_t(x)];
  return s;
}

// ---- fill

TEST(Fill, FloatStepsAreNextafter) {
  const float inf = std::numeric_limits<float>::infinity(), tiny = std::numeric_limits<float>::denorm_min();
  for (const float x : {0.0f, -0.0f, tiny, -tiny, 1.0f, -1.0f, 0.5f, 1e-30f, -3e7f, std::numeric_limits<float>::max(),
                        -std::numeric_limits<float>::max(), inf, -inf}) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(nextUp(x)), std::bit_cast<std::uint32_t>(std::nextafter(x, inf))) << x;
    EXPECT_EQ(std::bit_cast<std::uint32_t>(nextDown(x)), std::bit_cast<std::uint32_t>(std::nextafter(x, -inf))) << x;
  }
  EXPECT_TRUE(std::isnan(nextUp(std::nanf(""))));
  EXPECT_TRUE(std::isnan(nextDown(std::nanf(""))));
}

TEST(Fill, LeavesNoPitsOrFlatsAndNeverLowers) {
  for (const Heightmap& m : {fixtures::noiseTerrain(129, 3), terraced(129, 5, 12)}) {
    ASSERT_GT(cellsWithoutLowerNeighbour(m), 0u);
    Heightmap f = m;
    RowRunner rows(2);
    ASSERT_TRUE(fillDepressions(f, true, rows));
    EXPECT_EQ(erosion::countPits(f), 0u);
    EXPECT_EQ(cellsWithoutLowerNeighbour(f), 0u) << "epsilon: every interior cell has a strictly lower neighbour";
    std::size_t raised = 0;
    for (std::size_t i = 0; i < m.sampleCount(); ++i) {
      ASSERT_GE(f.data()[i], m.data()[i]);
      raised += f.data()[i] > m.data()[i] ? 1 : 0;
    }
    EXPECT_GT(raised, 0u);
    // Every cell reaches the edge by strictly descending steps (the D8 routing of the result has no pits).
    erosion::FlowGraph g;
    ASSERT_TRUE(erosion::routeFlow(f, g, rows));
    EXPECT_EQ(g.pitsResolved, 0);
  }
}

// Without epsilon the fill is the Priority-Flood result bit for bit; with epsilon it lies above that by float
// steps only.
TEST(Fill, MatchesThePriorityQueueBaseline) {
  for (const Heightmap& m : {fixtures::noiseTerrain(129, 3), fixtures::noiseTerrain(200, 11, 6.0, 7), terraced(129, 5, 12)}) {
    RowRunner rows(2);
    Heightmap fast = m, slow = m, fastEps = m, slowEps = m;
    ASSERT_TRUE(fillDepressions(fast, false, rows));
    bench::priorityFloodFill(slow, false);
    EXPECT_TRUE(fast == slow);
    ASSERT_TRUE(fillDepressions(fastEps, true, rows));
    bench::priorityFloodFill(slowEps, true);
    double maxAbove = 0.0, maxDiff = 0.0;
    for (std::size_t i = 0; i < m.sampleCount(); ++i) {
      ASSERT_GE(fastEps.data()[i], slow.data()[i]);
      maxAbove = std::max(maxAbove, double(fastEps.data()[i]) - double(slow.data()[i]));
      maxDiff = std::max(maxDiff, std::abs(double(fastEps.data()[i]) - double(slowEps.data()[i])));
    }
    EXPECT_LT(maxAbove, 1e-4) << "epsilon raises by float steps (1e-4 of the max height: 0.2 m at 2000 m)";
    EXPECT_LT(maxDiff, 1e-4);
  }
}

TEST(Fill, AFlatMapDrainsToItsNearestEdge) {
  const Heightmap flat(65, 65, {}, 0.5f);
  RowRunner rows(2);
  erosion::FlowGraph g;
  ASSERT_TRUE(erosion::routeFlow(flat, g, rows));
  EXPECT_EQ(g.pitsResolved, 63 * 63);
  std::vector<std::uint32_t> cells;
  erosion::drainageCells(g, cells, rows);
  // Breadth first from the border: no cell collects more than a wedge of the square, and the receivers point
  // to a neighbour one step nearer the edge.
  EXPECT_LT(*std::max_element(cells.begin(), cells.end()), 65u * 65u / 4u);
  for (int y = 1; y < 64; ++y)
    for (int x = 1; x < 64; ++x) {
      const std::int32_t r = g.receiver[std::size_t(y * 65 + x)];
      const auto dist = [](int px, int py) { return std::min({px, py, 64 - px, 64 - py}); };
      ASSERT_EQ(dist(r % 65, r / 65), dist(x, y) - 1) << x << "," << y;
    }
  Heightmap f = flat;
  ASSERT_TRUE(fillDepressions(f, true, rows));
  EXPECT_EQ(cellsWithoutLowerNeighbour(f), 0u);
}

// ---- breach

TEST(Breach, LeavesNoPitsNeverRaisesAndChangesOnlyPaths) {
  const Heightmap noise = fixtures::noiseTerrain(129, 3), steps = terraced(129, 5, 12);
  for (const Heightmap* mp : {&noise, &steps}) {
    const Heightmap& m = *mp;
    RowRunner rows(2);
    Heightmap b = m, f = m;
    ASSERT_TRUE(breachDepressions(b, rows));
    ASSERT_TRUE(fillDepressions(f, true, rows));
    EXPECT_EQ(erosion::countPits(b), 0u);
    EXPECT_EQ(cellsWithoutLowerNeighbour(b), 0u);
    std::size_t breached = 0, filled = 0;
    for (std::size_t i = 0; i < m.sampleCount(); ++i) {
      ASSERT_LE(b.data()[i], m.data()[i]);
      breached += b.data()[i] < m.data()[i] ? 1 : 0;
      filled += f.data()[i] > m.data()[i] ? 1 : 0;
    }
    EXPECT_GT(breached, 0u);
    // On noise, breaching cuts paths where filling raises whole basins (on terraces both touch every flat,
    // by float steps).
    if (&m == &noise) {
      EXPECT_LT(breached * 3, filled) << "breached " << breached << ", filled " << filled;
    }
    erosion::FlowGraph g;
    ASSERT_TRUE(erosion::routeFlow(b, g, rows));
    EXPECT_EQ(g.pitsResolved, 0);
  }
}

// A single closed bowl with a rim: the breach cuts one channel from the pit out over the rim.
TEST(Breach, CutsOneChannelOutOfABowl) {
  const int n = 65;
  Heightmap bowl(n, n);
  const double c = 0.5 * (n - 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double r = std::hypot(x - c, y - c) / c;
      bowl.at(x, y) = float(r < 0.8 ? 0.3 + 0.2 * r : 0.46 - 0.3 * (r - 0.8));  // rim at r = 0.8
    }
  RowRunner rows(1);
  Heightmap b = bowl;
  erosion::FlowGraph g;
  ASSERT_TRUE(breachDepressions(b, g, rows));
  EXPECT_EQ(cellsWithoutLowerNeighbour(b), 0u);
  // The changed cells form one chain from the pit along the receivers.
  std::int32_t i = std::int32_t(c) * n + std::int32_t(c);
  std::size_t onPath = 0;
  while (g.receiver[std::size_t(i)] != i) {
    const std::int32_t r = g.receiver[std::size_t(i)];
    ASSERT_LT(b.data()[std::size_t(r)], b.data()[std::size_t(i)]);
    onPath += b.data()[std::size_t(i)] < bowl.data()[std::size_t(i)] ? 1 : 0;
    i = r;
  }
  std::size_t changed = 0;
  for (std::size_t k = 0; k < bowl.sampleCount(); ++k) changed += b.data()[k] < bowl.data()[k] ? 1 : 0;
  EXPECT_GT(changed, 10u);
  EXPECT_EQ(changed, onPath) << "only the spill path from the pit changes";
}

// ---- flow

// The shares of cell i's flow that go to each neighbour k (summing to 1), as drainageCells routes: D8 all to
// the steepest (first of equals), MFD in proportion to slope^p. All 0 for a cell without a lower neighbour.
void sharesOf(const Heightmap& m, int i, FlowMethod method, double p, double share[8]) {
  const int w = m.width(), x = i % w, y = i / w;
  double sum = 0.0, best = 0.0;
  int bk = -1;
  for (int k = 0; k < 8; ++k) {
    const double drop = double(m.data()[std::size_t(i)]) - double(m.at(x + kDx[k], y + kDy[k]));
    const double s = drop > 0.0 ? drop / (k < 4 ? 1.0 : std::sqrt(2.0)) : 0.0;
    share[k] = method == FlowMethod::Mfd && s > 0.0 ? std::pow(s, p) : 0.0;
    sum += share[k];
    if (s > best) best = s, bk = k;
  }
  for (int k = 0; k < 8; ++k) share[k] = method == FlowMethod::Mfd ? (sum > 0.0 ? share[k] / sum : 0.0) : (k == bk ? 1.0 : 0.0);
}

// Flow conservation over a region R of interior cells: what leaves R less what enters it is R's own cells
// (each its own unit).
double netOutflow(const Heightmap& m, const std::vector<double>& cells, FlowMethod method,
                  const std::function<bool(int x, int y)>& inR, double* size) {
  const int w = m.width();
  double net = 0.0;
  *size = 0.0;
  for (int y = 1; y < m.height() - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      const bool in = inR(x, y);
      *size += in ? 1.0 : 0.0;
      double share[8];
      sharesOf(m, y * w + x, method, 1.1, share);
      for (int k = 0; k < 8; ++k) {
        const int nx = x + kDx[k], ny = y + kDy[k];
        const bool nIn = !isEdge(m, nx, ny) && inR(nx, ny);
        if (in != nIn) net += (in ? 1.0 : -1.0) * cells[std::size_t(y * w + x)] * share[k];
      }
    }
  return net;
}

TEST(Flow, TiltedPlaneD8AndMfdMatchTheColumnAbove) {
  const int w = 129, h = 33;
  const Heightmap plane = fixtures::tiltedPlane(w, h);
  const auto d8 = cellsOf(plane, FlowMethod::D8), mfd = cellsOf(plane, FlowMethod::Mfd);
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      const std::size_t i = std::size_t(y * w + x);
      ASSERT_EQ(d8[i], double(h - 1 - y)) << x << "," << y;
      // MFD spreads sideways by at most one column a row: away from the side edges, the column's cells.
      if (x - 1 >= h - 2 - y && w - 2 - x >= h - 2 - y) {
        ASSERT_NEAR(mfd[i], double(h - 1 - y), 1e-9 * h) << x << "," << y;
      }
    }
  EXPECT_DOUBLE_EQ(edgeSum(plane, d8), double(w * h));
  EXPECT_NEAR(edgeSum(plane, mfd), double(w * h), 1e-9 * w * h);
}

TEST(Flow, VValleyChannelCollectsBothHillslopes) {
  const int w = 65, h = 65, xc = w / 2;
  const Heightmap v = valley(w, h);
  const auto d8 = cellsOf(v, FlowMethod::D8), mfd = cellsOf(v, FlowMethod::Mfd);
  for (int y = 1; y < h - 1; ++y) {
    const double analytic = double(w - 2) * double(h - 1 - y);  // every interior cell in rows y..h-2
    EXPECT_EQ(d8[std::size_t(y * w + xc)], analytic) << y;
    for (int x = 1; x < w - 1; ++x) {
      if (x != xc) {
        ASSERT_EQ(d8[std::size_t(y * w + x)], double(x > xc ? w - 1 - x : x)) << x << "," << y;
      }
    }
    // MFD: the hillslopes drift north as they drain across (their NW share exceeds the SW one), so the
    // channel at row y misses the hillslope flow crossing that row, the same amount on every row away from
    // the ends: the channel gains exactly one row of cells (w - 2) a row there; and the net flow out of the
    // rows y.. (channel and hillslopes, less what drifts in from the north) is every cell in them.
    if (y >= 12 && y < h - 18) {
      EXPECT_NEAR(mfd[std::size_t(y * w + xc)] - mfd[std::size_t((y + 1) * w + xc)], double(w - 2), 0.01) << y;
    }
    if (y >= 2) {  // the drift: under 4 rows of hillslope a row
      EXPECT_GT(analytic - mfd[std::size_t(y * w + xc)], 0.0) << y;
      EXPECT_LT(analytic - mfd[std::size_t(y * w + xc)], 4.0 * (w - 2)) << y;
    }
    double size = 0.0;
    const double out = netOutflow(v, mfd, FlowMethod::Mfd, [&](int, int ry) { return ry >= y; }, &size);
    EXPECT_NEAR(out, size, 1e-9 * size) << y;
  }
  EXPECT_NEAR(edgeSum(v, mfd), double(w * h), 1e-9 * w * h);
}

// Everything on a cone drains outwards: the flow leaving a disc carries exactly its cells (D8 and MFD). MFD is
// nearly isotropic: the cells just outside the disc share that flow evenly (D8 concentrates it on 8 rays).
TEST(Flow, ConeFluxThroughEveryCircleIsTheDisc) {
  const int n = 129;
  const Heightmap c = fixtures::cone(n);
  const double ctr = 0.5 * (n - 1);
  const auto radius = [&](int x, int y) { return std::hypot(x - ctr, y - ctr); };
  for (const FlowMethod method : {FlowMethod::D8, FlowMethod::Mfd}) {
    const auto cells = cellsOf(c, method);
    for (double r0 : {8.0, 16.0, 32.0, 48.0}) {
      double inside = 0.0;
      const double crossing = netOutflow(c, cells, method, [&](int x, int y) { return radius(x, y) < r0; }, &inside);
      EXPECT_NEAR(crossing, inside, 1e-9 * inside) << int(method) << " r0 " << r0;
      // The cells just outside the disc share its flow: pi (r0 + 1)^2 over the rim's cells each, on average.
      double rimSum = 0.0, rimSq = 0.0;
      int rimCount = 0;
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const double ri = radius(x, y);
          if (ri < r0 || ri >= r0 + 1.0) continue;
          const double a = cells[std::size_t(y * n + x)];
          rimSum += a;
          rimSq += a * a;
          ++rimCount;
        }
      const double mean = rimSum / rimCount, cv = std::sqrt(rimSq / rimCount - mean * mean) / mean;
      const double analytic = M_PI * (r0 + 1.0) * (r0 + 1.0) / rimCount;
      if (method == FlowMethod::Mfd) {
        EXPECT_NEAR(mean / analytic, 1.0, 0.15) << "r0 " << r0 << " mean " << mean << " analytic " << analytic;
        EXPECT_LT(cv, 0.25) << "r0 " << r0 << ": MFD spreads evenly round the cone";
      } else {
        EXPECT_NEAR(mean / analytic, 1.0, 0.25) << "r0 " << r0;
        EXPECT_GT(cv, 0.5) << "r0 " << r0 << ": D8 concentrates flow on rays";
      }
    }
  }
}

TEST(Flow, AllFlowReachesTheEdgeOrASink) {
  const Heightmap m = fixtures::noiseTerrain(129, 7);
  const double n = double(m.sampleCount());
  EXPECT_EQ(edgeSum(m, cellsOf(m, FlowMethod::D8)), n);
  EXPECT_NEAR(edgeSum(m, cellsOf(m, FlowMethod::Mfd)), n, 1e-9 * n);
  // Without depression routing, pits keep what reaches them.
  for (const FlowMethod method : {FlowMethod::D8, FlowMethod::Mfd}) {
    const auto cells = cellsOf(m, method, false);
    double sinks = 0.0;
    std::size_t sinkCount = 0;
    for (int y = 1; y < m.height() - 1; ++y)
      for (int x = 1; x < m.width() - 1; ++x) {
        bool lower = false;
        for (int k = 0; k < 8 && !lower; ++k) lower = m.at(x + kDx[k], y + kDy[k]) < m.at(x, y);
        if (!lower) {
          sinks += cells[std::size_t(y * m.width() + x)];
          ++sinkCount;
        }
      }
    EXPECT_GT(sinkCount, 0u);
    EXPECT_NEAR(edgeSum(m, cells) + sinks, n, 1e-9 * n) << int(method);
    EXPECT_LT(edgeSum(m, cells), 0.9 * n) << int(method);
  }
}

TEST(Flow, PortsFollowTheirFormulas) {
  const Heightmap plane = fixtures::tiltedPlane(65, 65, 0.2f);  // 400 m over 10 km: tan(beta) = 0.04
  const auto cells = cellsOf(plane, FlowMethod::D8);
  RowRunner rows(2);
  Heightmap flow(65, 65), wet(65, 65);
  flowMap(cells, flow, rows);
  wetnessMap(plane, cells, wet, rows);
  const double dx = plane.spacingMetres(), tanBeta = 0.2 * 2000.0 / (64 * dx);
  for (int y : {1, 10, 40, 63}) {
    const std::size_t i = std::size_t(y * 65 + 30);
    EXPECT_FLOAT_EQ(flow.data()[i], float(std::log(cells[i]) / std::log(65.0 * 65.0)));
    EXPECT_NEAR(wet.data()[i], std::log(cells[i] * dx / tanBeta) / kWetnessRange, 1e-6) << y;
  }
  // Flat ground: the slope floor.
  const Heightmap flat(33, 33, {}, 0.3f);
  const auto fc = cellsOf(flat, FlowMethod::D8);
  Heightmap fw(33, 33, flat.extent());
  wetnessMap(flat, fc, fw, rows);
  const std::size_t mid = 16 * 33 + 16;
  EXPECT_NEAR(fw.data()[mid], std::min(1.0, std::log(fc[mid] * flat.spacingMetres() / kWetnessMinSlope) / kWetnessRange), 1e-6);
}

// ---- rivers

struct Carved {
  Heightmap input, filled, out, mask, water;
  erosion::FlowGraph graph;           // D8 on the filled input, as carveRivers routes
  std::vector<std::uint32_t> cells;
  RiverReport report;
};

Carved carve(const Heightmap& input, const RiverParams& p, int threads = 2) {
  Carved c{input, input, input, Heightmap(input.width(), input.height(), input.extent()),
           Heightmap(input.width(), input.height(), input.extent()), {}, {}, {}};
  RowRunner rows(threads);
  EXPECT_TRUE(fillDepressions(c.filled, true, rows));
  EXPECT_TRUE(erosion::routeFlow(c.filled, c.graph, rows));
  erosion::drainageCells(c.graph, c.cells, rows);
  auto r = carveRivers(p, c.out, {&c.mask, &c.water}, rows);
  EXPECT_TRUE(r);
  if (r) c.report = *r;
  return c;
}

TEST(Rivers, BedsDescendMasksStayOnChannelsWaterSitsInThem) {
  const Heightmap m = fixtures::noiseTerrain(257, 2);
  RiverParams p;
  p.thresholdKm2 = 0.3;
  p.widthCoef = 10.0;
  p.lakeAreaKm2 = 1e4;  // no lake stops a river here (see LakesInterruptChannels)
  const Carved c = carve(m, p);
  const double cellKm2 = std::pow(m.spacingMetres(), 2) * 1e-6;
  const auto channel = [&](std::size_t i) { return double(c.cells[i]) * cellKm2 >= p.thresholdKm2; };
  const float* F = c.filled.data().data();
  const auto& rcv = c.graph.receiver;
  std::size_t channels = 0;
  double maxReach = 0.0;
  for (std::size_t i = 0; i < m.sampleCount(); ++i) {
    if (!channel(i)) continue;
    ++channels;
    const std::int32_t r = rcv[i];
    ASSERT_TRUE(channel(std::size_t(r)));
    if (r != std::int32_t(i)) {
      ASSERT_LT(c.out.data()[std::size_t(r)], c.out.data()[i]) << "bed rises at " << i;
    }
    maxReach = std::max(maxReach, 0.5 * riverWidthMetres(p, double(c.cells[i]) * cellKm2) + p.bankMetres);
    ASSERT_LE(c.out.data()[i], F[i] - float(riverDepthMetres(p, double(c.cells[i]) * cellKm2) / 2000.0) + 1e-6f);
    ASSERT_EQ(c.mask.data()[i], 1.0f);
    ASSERT_GT(c.water.data()[i], c.out.data()[i]);
  }
  EXPECT_EQ(channels, c.report.channelCells);
  EXPECT_GT(channels, 200u);
  // Away from every channel (farther than its half width + bank): untouched, mask and water 0.
  const int w = m.width();
  const int reach = int(std::ceil(maxReach / m.spacingMetres()));
  std::size_t far = 0;
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < w; ++x) {
      bool near = false;
      for (int dy = -reach; dy <= reach && !near; ++dy)
        for (int dx = -reach; dx <= reach && !near; ++dx) {
          const int X = x + dx, Y = y + dy;
          near = X >= 0 && Y >= 0 && X < w && Y < m.height() && channel(std::size_t(Y * w + X));
        }
      const std::size_t i = std::size_t(y * w + x);
      if (!near) {
        ++far;
        ASSERT_EQ(c.mask.data()[i], 0.0f);
        ASSERT_EQ(c.water.data()[i], 0.0f);
        ASSERT_EQ(c.out.data()[i], c.filled.data()[i]);
      }
      ASSERT_LE(c.out.data()[i], c.filled.data()[i]);
      ASSERT_GE(c.mask.data()[i], 0.0f);
      ASSERT_LE(c.mask.data()[i], 1.0f);
      if (c.water.data()[i] != 0.0f) {
        ASSERT_GT(c.water.data()[i], c.out.data()[i]);
      }
    }
  EXPECT_GT(far, m.sampleCount() / 4);
}

// A dam across a valley holds a lake: the river is cut down to the lake, not across it, and starts again
// below the dam; its bed still strictly descends all the way, the lake surface included.
TEST(Rivers, LakesInterruptChannels) {
  Heightmap v = valley(129, 257, 0.004, 0.0005);
  v.setExtent({2560.0, 2000.0});  // 20 m cells; the floor rises 1 m a row, the sides 8 m a cell
  for (int y = 100; y < 104; ++y)
    for (int x = 0; x < 129; ++x) v.at(x, y) = std::max(v.at(x, y), float((y * 1.0 + 30.0) / 2000.0));  // a 30 m dam
  RiverParams p;
  p.thresholdKm2 = 0.5;
  p.lakeAreaKm2 = 0.01;
  const Carved c = carve(v, p);
  const double cellKm2 = 400.0 * 1e-6;
  const float* F = c.filled.data().data();
  std::size_t lakeChannel = 0, cut = 0;
  for (std::size_t i = 0; i < v.sampleCount(); ++i) {
    if (double(c.cells[i]) * cellKm2 < p.thresholdKm2) continue;
    const std::int32_t r = c.graph.receiver[i];
    if (r != std::int32_t(i)) {
      ASSERT_LT(c.out.data()[std::size_t(r)], c.out.data()[i]) << i;
    }
    if (F[i] > v.data()[i]) {  // on the lake
      ++lakeChannel;
      ASSERT_EQ(c.out.data()[i], F[i]);
      ASSERT_EQ(c.mask.data()[i], 0.0f);
    } else if (c.mask.data()[i] == 1.0f) {
      ++cut;
    }
  }
  EXPECT_GT(lakeChannel, 10u);
  EXPECT_GT(cut, 100u);
  EXPECT_EQ(c.mask.at(64, 60), 1.0f) << "below the dam";
  EXPECT_EQ(c.mask.at(64, 200), 1.0f) << "above the lake";
  // Without the lake rule the lake is cut through.
  p.lakeAreaKm2 = 1e4;
  const Carved through = carve(v, p);
  EXPECT_EQ(through.mask.at(64, 110), 1.0f);
}

TEST(Rivers, WidthGrowsDownstream) {
  EXPECT_LT(riverWidthMetres({}, 1.0), riverWidthMetres({}, 10.0));
  EXPECT_LT(riverDepthMetres({}, 1.0), riverDepthMetres({}, 10.0));
  RiverParams cap;
  cap.maxWidthMetres = 20.0;
  EXPECT_EQ(riverWidthMetres(cap, 1e4), 20.0);
  // A valley draining north: the channel's bed (mask 1) is wider near the outlet than near the source.
  Heightmap v = valley(129, 257, 0.004, 0.0005);
  v.setExtent({2560.0, 2000.0});  // 20 m cells: 0.05 km² per row of the valley
  RiverParams p;
  p.thresholdKm2 = 0.5;
  p.widthCoef = 40.0;  // 40 m at 1 km²: about 36 m near the source, 140 m near the outlet
  p.bankMetres = 20.0;
  const Carved c = carve(v, p);
  const auto bedWidth = [&](int y) {
    int n = 0;
    for (int x = 0; x < 129; ++x) n += c.mask.at(x, y) == 1.0f ? 1 : 0;
    return n;
  };
  const int south = bedWidth(240), middle = bedWidth(128), north = bedWidth(8);
  EXPECT_GE(south, 1);
  EXPECT_LT(south, middle);
  EXPECT_LT(middle, north);
  // Bank: the mask falls off smoothly beside the bed.
  const int xc = 64;
  int edge = xc;
  while (c.mask.at(edge + 1, 128) == 1.0f) ++edge;
  EXPECT_GT(c.mask.at(edge + 1, 128), 0.0f);
  EXPECT_LT(c.mask.at(edge + 1, 128), 1.0f);
  EXPECT_EQ(c.mask.at(edge + 3, 128), 0.0f);  // 20 m of bank: one cell
}

// ---- nodes through a document

Document hydrologyDoc(int size, std::vector<std::string> settings = {}) {
  Document d;
  d.terrain.width = d.terrain.height = size;
  EXPECT_TRUE(d.addNode("fbm"));
  EXPECT_TRUE(d.nodes[0].params.set("octaves", 8));
  for (const char* t : {"fill", "flow", "rivers"}) EXPECT_TRUE(d.addNode(t));
  for (const std::string& s : settings) EXPECT_TRUE(d.applySetting(s)) << s;
  return d;
}

EvalResult evalPorts(const Document& d, const std::vector<std::string>& ports, int threads) {
  EvalOptions o;
  o.threads = threads;
  for (const std::string& p : ports) o.outputs.push_back(PortRef::parse(p));
  auto r = evaluate(d, o);
  EXPECT_TRUE(r) << r.error().describe();
  return r ? std::move(*r) : EvalResult{};
}

const std::vector<std::string> kAllPorts = {"fbm",          "fill", "fill:lakes", "flow",        "flow:flow",
                                            "flow:wetness", "rivers", "rivers:rivers", "rivers:water"};

TEST(HydrologyNodes, PortsThroughTheEvaluator) {
  Document d = hydrologyDoc(129, {"fill.min_depth=0"});
  const EvalResult r = evalPorts(d, kAllPorts, 2);
  ASSERT_EQ(r.outputs.size(), kAllPorts.size());
  const Heightmap &input = *r.outputs[0], &filled = *r.outputs[1], &lakes = *r.outputs[2], &flowH = *r.outputs[3],
                  &flow = *r.outputs[4], &wet = *r.outputs[5], &rivers = *r.outputs[6], &mask = *r.outputs[7],
                  &water = *r.outputs[8];
  EXPECT_EQ(*r.heightmap, rivers);
  EXPECT_EQ(flowH, filled) << "flow passes its input through";
  EXPECT_EQ(erosion::countPits(filled), 0u);
  std::size_t lakeCells = 0;
  for (std::size_t i = 0; i < input.sampleCount(); ++i) {
    ASSERT_GE(filled.data()[i], input.data()[i]);
    const double expect = std::clamp((double(filled.data()[i]) - double(input.data()[i])) * 2000.0 / 50.0, 0.0, 1.0);
    ASSERT_EQ(lakes.data()[i], float(expect)) << i;
    lakeCells += lakes.data()[i] > 0.01f ? 1 : 0;
    ASSERT_GE(flow.data()[i], 0.0f);
    ASSERT_LE(flow.data()[i], 1.0f);
    ASSERT_GE(wet.data()[i], 0.0f);
    ASSERT_LE(wet.data()[i], 1.0f);
    ASSERT_LE(rivers.data()[i], filled.data()[i]);
    ASSERT_GE(mask.data()[i], 0.0f);
    if (water.data()[i] != 0.0f) {
      ASSERT_GT(water.data()[i], rivers.data()[i]);
    }
  }
  EXPECT_GT(lakeCells, 0u) << "8-octave fBm has closed depressions";
  EXPECT_GT(*std::max_element(flow.data().begin(), flow.data().end()), 0.5f);
  EXPECT_GT(*std::max_element(mask.data().begin(), mask.data().end()), 0.99f);

  // min_depth: lakes shallower than it vanish from the port (the fill is the same); a deep lake keeps its
  // shallow margins.
  ASSERT_TRUE(d.applySetting("fill.min_depth=5"));
  const EvalResult r5 = evalPorts(d, {"fill", "fill:lakes"}, 2);
  EXPECT_EQ(*r5.outputs[0], filled);
  const Heightmap& lakes5 = *r5.outputs[1];
  std::size_t kept = 0, keptShallow = 0;
  for (std::size_t i = 0; i < input.sampleCount(); ++i) {
    const double depth = (double(filled.data()[i]) - double(input.data()[i])) * 2000.0;
    if (depth >= 5.0) {
      ASSERT_EQ(lakes5.data()[i], lakes.data()[i]) << "a cell 5 m deep is in a lake at least that deep";
    }
    if (lakes5.data()[i] == 0.0f) continue;
    ASSERT_EQ(lakes5.data()[i], lakes.data()[i]);
    ++kept;
    keptShallow += depth < 1.0 ? 1 : 0;
  }
  EXPECT_GT(kept, 0u);
  EXPECT_GT(keptShallow, 0u);
  ASSERT_TRUE(d.applySetting("fill.min_depth=10000"));
  const EvalResult rAll = evalPorts(d, {"fill:lakes"}, 2);
  EXPECT_EQ(*std::max_element(rAll.outputs[0]->data().begin(), rAll.outputs[0]->data().end()), 0.0f);

  // Breach mode: the lakes port is 0; the height is at most the input.
  ASSERT_TRUE(d.applySetting("fill.mode=breach"));
  const EvalResult rb = evalPorts(d, {"fbm", "fill", "fill:lakes"}, 2);
  for (std::size_t i = 0; i < input.sampleCount(); ++i) {
    ASSERT_LE(rb.outputs[1]->data()[i], rb.outputs[0]->data()[i]);
    ASSERT_EQ(rb.outputs[2]->data()[i], 0.0f);
  }
  EXPECT_EQ(erosion::countPits(*rb.outputs[1]), 0u);
}

// fill:water is the filled height where the lakes port is above 0 and 0 elsewhere, asked for with or without
// the lakes port; the document's water source is then the last node with a water port.
TEST(HydrologyNodes, FillWaterIsTheLakeSurface) {
  Document d = hydrologyDoc(129, {"fill.min_depth=2"});
  const EvalResult r = evalPorts(d, {"fill", "fill:lakes", "fill:water"}, 2);
  const Heightmap &filled = *r.outputs[0], &lakes = *r.outputs[1], &water = *r.outputs[2];
  std::size_t wet = 0;
  for (std::size_t i = 0; i < filled.sampleCount(); ++i) {
    ASSERT_EQ(water.data()[i], lakes.data()[i] > 0.0f ? filled.data()[i] : 0.0f) << i;
    wet += water.data()[i] > 0.0f ? 1 : 0;
  }
  EXPECT_GT(wet, 0u);
  const EvalResult alone = evalPorts(d, {"fill:water"}, 2);
  EXPECT_EQ(*alone.outputs[0], water);
  EXPECT_EQ(d.waterSources(), (std::vector<PortRef>{PortRef::parse("fill:water"), PortRef::parse("rivers:water")}));
  d.nodes[3].enabled = false;  // rivers off: the lakes are the water
  EXPECT_EQ(d.waterSources(), std::vector<PortRef>{PortRef::parse("fill:water")});
  d.nodes[1].enabled = false;
  EXPECT_TRUE(d.waterSources().empty());
  // The surface drawn is the maximum of the ports.
  const EvalResult both = evalPorts(hydrologyDoc(129, {"fill.min_depth=2"}), {"fill:water", "rivers:water"}, 2);
  const auto surface = waterSurface(both.outputs);
  for (std::size_t i = 0; i < surface->sampleCount(); ++i)
    ASSERT_EQ(surface->data()[i], std::max(both.outputs[0]->data()[i], both.outputs[1]->data()[i]));
}

TEST(HydrologyNodes, BitIdenticalForAnyThreadCount) {
  struct Case {
    std::vector<std::string> settings;
    bool fill = true;  // the fill node enabled
  };
  for (const Case& c : {Case{{}}, Case{{"fill.mode=breach", "flow.method=mfd"}},
                        Case{{"flow.method=mfd", "flow.depressions=false"}, false},
                        Case{{"flow.depressions=false", "rivers.threshold=0.05"}}}) {
    Document d = hydrologyDoc(129, c.settings);
    d.nodes[1].enabled = c.fill;
    std::vector<std::string> ports;
    for (const std::string& p : kAllPorts)
      if (c.fill || p.rfind("fill", 0) != 0) ports.push_back(p);
    const EvalResult one = evalPorts(d, ports, 1);
    for (int threads : {2, 8}) {
      const EvalResult many = evalPorts(d, ports, threads);
      ASSERT_EQ(many.outputs.size(), one.outputs.size());
      for (std::size_t k = 0; k < ports.size(); ++k)
        EXPECT_TRUE(*many.outputs[k] == *one.outputs[k]) << ports[k] << " with " << threads << " threads";
    }
  }
}

TEST(HydrologyNodes, TinyAndFlatMaps) {
  for (int size : {2, 3, 4, 7}) {
    for (const std::vector<std::string>& settings :
         std::vector<std::vector<std::string>>{{}, {"fill.mode=breach", "flow.method=mfd", "rivers.threshold=0.001"}}) {
      const EvalResult r = evalPorts(hydrologyDoc(size, settings), kAllPorts, 2);
      ASSERT_EQ(r.outputs.size(), kAllPorts.size()) << size;
      for (const auto& m : r.outputs)
        for (float v : m->data()) ASSERT_TRUE(std::isfinite(v)) << size;
    }
  }
  // A flat map (a constant node) drains through every node without a pit left.
  Document d;
  d.terrain.width = d.terrain.height = 65;
  ASSERT_TRUE(d.addNode("constant"));
  for (const char* t : {"fill", "flow", "rivers"}) ASSERT_TRUE(d.addNode(t));
  ASSERT_TRUE(d.applySetting("rivers.threshold=0.01"));
  const EvalResult r = evalPorts(d, {"fill", "flow:flow", "rivers"}, 2);
  EXPECT_EQ(cellsWithoutLowerNeighbour(*r.outputs[0]), 0u);
  EXPECT_LT(*std::max_element(r.outputs[1]->data().begin(), r.outputs[1]->data().end()), 0.8f)
      << "a flat drains to its nearest edge, not all through one cell";
}

// World units: a 129² preview and a 513² evaluation of the same document carve the same network (the fine
// mask tent-downsampled to 129² correlates with the coarse one, and holds as much river). OROGEN_FIGURES_SIZE=513
// compares 513² with 2049² instead; OROGEN_PRINT_FIGURES=1 prints the figures (docs/water-and-paths.md).
TEST(HydrologyNodes, RiversLookAlikeAtTwoResolutions) {
  const Document d = hydrologyDoc(129, {"rivers.threshold=0.5", "rivers.bank=200", "rivers.width_coef=20"});
  const auto at = [&](int size) {
    EvalOptions o;
    o.width = o.height = size;
    o.outputs = {PortRef::parse("rivers:rivers")};
    auto r = evaluate(d, o);
    EXPECT_TRUE(r) << r.error().describe();
    return r->outputs[0];
  };
  const char* sizeEnv = std::getenv("OROGEN_FIGURES_SIZE");
  const int c = sizeEnv ? std::atoi(sizeEnv) : 129;
  const auto coarse = at(c), fine = at((c - 1) * 4 + 1);
  const Heightmap fineMask = fixtures::tentDownsample(*fine, 4);
  double sc = 0.0, sf = 0.0, scf = 0.0, scc = 0.0, sff = 0.0;
  const double n = double(coarse->sampleCount());
  for (std::size_t i = 0; i < coarse->sampleCount(); ++i) {
    const double a = coarse->data()[i], b = fineMask.data()[i];
    sc += a, sf += b, scf += a * b, scc += a * a, sff += b * b;
  }
  const double corr = (scf - sc * sf / n) / std::sqrt((scc - sc * sc / n) * (sff - sf * sf / n));
  if (std::getenv("OROGEN_PRINT_FIGURES"))
    std::printf("rivers %d vs %d: mask correlation %.3f, river area fine / coarse %.3f\n", c, (c - 1) * 4 + 1, corr, sf / sc);
  EXPECT_GT(corr, 0.7) << "the river masks agree";
  EXPECT_NEAR(sf / sc, 1.0, 0.3) << "as much river at both sizes";
}

}  // namespace
}  // namespace orogen::hydrology
