// Randomised receivers of the flow routing (RouteOptions::randomReceivers, flow_routing.hpp): no locking
// onto the grid directions on a plane, valid single-receiver graphs with the pit handling unchanged,
// determinism over threads and seeds, and the default path still D8 bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <numbers>
#include <vector>

#include "core/erosion/flow_routing.hpp"
#include "d8_reference.hpp"
#include "terrain_fixtures.hpp"
#include "toolbox_test_util.hpp"

namespace orogen::erosion {
namespace {

constexpr double kPi = std::numbers::pi;

RouteOptions randomOptions(std::uint64_t seed, bool resolve = true, double exponent = 1.0) {
  RouteOptions o;
  o.resolveDepressions = resolve;
  o.randomReceivers = true;
  o.randomSeed = seed;
  o.randomExponent = exponent;
  return o;
}

// A plane falling towards the direction `degrees` (0 = +x, 90 = +y, i.e. south), in double precision.
std::vector<double> plane(int size, double degrees) {
  const double a = degrees * kPi / 180.0;
  std::vector<double> h(std::size_t(size) * std::size_t(size));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      h[std::size_t(y) * std::size_t(size) + std::size_t(x)] = 1000.0 - (x * std::cos(a) + y * std::sin(a));
  return h;
}

struct PathStats {
  double meanAngleError = 0.0;  // mean over paths of (overall direction, start to end) - true gradient, degrees
  double rmsAngleError = 0.0;   // the same, root mean square
  double alignedShare = 0.0;    // share of path length in 5-cell reaches within 2.5 degrees of a grid direction
};

// Follows the receivers from starts down the west side to the edge (paths of about `size` steps).
PathStats tracePaths(const FlowGraph& g, double degrees) {
  PathStats st;
  double aligned = 0.0, total = 0.0;
  int paths = 0;
  for (int y0 = 4; y0 < g.height / 2; y0 += 16) {
    std::vector<std::int32_t> path{y0 * g.width + 4};
    while (g.receiver[std::size_t(path.back())] != path.back() && path.size() < 4 * std::size_t(g.width))
      path.push_back(g.receiver[std::size_t(path.back())]);
    EXPECT_LT(path.size(), 2 * std::size_t(g.width)) << "a cycle in the receivers";
    const auto dx = [&](std::size_t a, std::size_t b) { return double(path[b] % g.width - path[a] % g.width); };
    const auto dy = [&](std::size_t a, std::size_t b) { return double(path[b] / g.width - path[a] / g.width); };
    const double overall = std::atan2(dy(0, path.size() - 1), dx(0, path.size() - 1)) * 180.0 / kPi;
    st.meanAngleError += overall - degrees;
    st.rmsAngleError += (overall - degrees) * (overall - degrees);
    for (std::size_t k = 0; k + 5 < path.size(); k += 5) {
      const double len = std::hypot(dx(k, k + 5), dy(k, k + 5));
      const double off = std::abs(std::remainder(std::atan2(dy(k, k + 5), dx(k, k + 5)) * 180.0 / kPi, 45.0));
      aligned += off <= 2.5 ? len : 0.0;
      total += len;
    }
    ++paths;
  }
  st.meanAngleError /= paths;
  st.rmsAngleError = std::sqrt(st.rmsAngleError / paths);
  st.alignedShare = aligned / total;
  return st;
}

// At 22.5 degrees D8's east and south-east slopes tie exactly, and rounding breaks the tie cell by cell (a
// mix of both directions; printed, not asserted); at 22 degrees D8 goes east everywhere. A random walk with
// the slope-weighted probabilities has no bias and a spread of ~1.6 degrees over 800 steps; its 5-cell
// reaches are integer vectors, so even unbiased it puts 0.217 of its length on exact grid directions (the
// exact expectation of this walk; 0.11 is the share for a continuous uniformly random direction).
TEST(FlowRoutingRandom, PlaneBetweenAnAxisAndADiagonalFollowsTheGradient) {
  const int size = 801;
  RowRunner rows(2);
  for (const double degrees : {22.0, 22.5}) {
    const std::vector<double> h = plane(size, degrees);
    FlowGraph d8;
    ASSERT_TRUE(routeFlow(h, size, size, d8, rows));
    const PathStats s8 = tracePaths(d8, degrees);
    std::printf("%.1f deg, D8: direction error mean %+.2f rms %.2f deg, aligned share %.3f\n", degrees,
                s8.meanAngleError, s8.rmsAngleError, s8.alignedShare);
    if (degrees == 22.0) {
      EXPECT_GT(std::abs(s8.meanAngleError), 20.0);  // locked onto east
      EXPECT_GT(s8.alignedShare, 0.95);
    }
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      FlowGraph g;
      ASSERT_TRUE(routeFlow(h, size, size, g, rows, randomOptions(seed)));
      const PathStats s = tracePaths(g, degrees);
      std::printf("%.1f deg, random seed %d: direction error mean %+.2f rms %.2f deg, aligned share %.3f\n", degrees,
                  int(seed), s.meanAngleError, s.rmsAngleError, s.alignedShare);
      EXPECT_LT(std::abs(s.meanAngleError), 1.5) << "seed " << seed;
      EXPECT_LT(s.rmsAngleError, 3.0) << "seed " << seed;
      EXPECT_LT(s.alignedShare, 0.25) << "seed " << seed;
    }
  }
}

bool strictlyLowerNeighbour(const Heightmap& m, std::int32_t i, std::int32_t r) {
  const int w = m.width();
  if (std::abs(r % w - i % w) > 1 || std::abs(r / w - i / w) > 1 || r == i) return false;
  return m.data()[std::size_t(r)] < m.data()[std::size_t(i)];
}

// Every cell once in the stack and after its receiver; receiverPos points at it; drainage sums to the cells.
void expectValidStack(const FlowGraph& g, RowRunner& rows) {
  std::vector<std::int32_t> pos(g.size(), -1);
  for (std::size_t k = 0; k < g.stack.size(); ++k) pos[std::size_t(g.stack[k])] = std::int32_t(k);
  for (std::size_t i = 0; i < g.size(); ++i) {
    ASSERT_GE(pos[i], 0) << "cell " << i << " missing";
    const std::int32_t r = g.receiver[i];
    if (r != std::int32_t(i)) {
      ASSERT_LT(pos[std::size_t(r)], pos[i]) << "donor " << i << " before its receiver";
    }
  }
  for (std::size_t k = 0; k < g.stack.size(); ++k)
    ASSERT_EQ(g.receiverPos[k], pos[std::size_t(g.receiver[std::size_t(g.stack[k])])]);
  std::vector<std::uint32_t> cells;
  drainageCells(g, cells, rows);
  std::uint64_t outlets = 0;
  for (std::size_t i = 0; i < g.size(); ++i) outlets += g.receiver[i] == std::int32_t(i) ? cells[i] : 0;
  EXPECT_EQ(outlets, g.size());
}

TEST(FlowRoutingRandom, ReceiversAreStrictlyLowerNeighboursAndPitsAreD8s) {
  const Heightmap m = fixtures::noiseTerrain(129, 3, 4.0, 8);
  RowRunner rows(2);
  FlowGraph d8, g;
  ASSERT_TRUE(routeFlow(m, d8, rows, {false, true}));
  ASSERT_TRUE(routeFlow(m, g, rows, randomOptions(11, false)));
  ASSERT_GT(d8.sinks, 20);
  EXPECT_EQ(g.sinks, d8.sinks);
  std::size_t notSteepest = 0;
  for (std::int32_t i = 0; i < std::int32_t(g.size()); ++i) {
    const std::int32_t r = g.receiver[std::size_t(i)];
    if (d8.receiver[std::size_t(i)] == i) {
      ASSERT_EQ(r, i) << "a D8 pit or outlet must stay one";
      continue;
    }
    ASSERT_TRUE(strictlyLowerNeighbour(m, i, r)) << "cell " << i;
    notSteepest += r != d8.receiver[std::size_t(i)] ? 1 : 0;
  }
  EXPECT_GT(notSteepest, g.size() / 5);
  expectValidStack(g, rows);

  FlowGraph d8r, gr;  // with the pits resolved: the same pits carved, and a valid stack
  ASSERT_TRUE(routeFlow(m, d8r, rows));
  ASSERT_TRUE(routeFlow(m, gr, rows, randomOptions(11)));
  EXPECT_EQ(gr.pitsResolved, d8r.pitsResolved);
  EXPECT_EQ(gr.sinks, 0);
  expectValidStack(gr, rows);
  for (std::int32_t i = 0; i < std::int32_t(gr.size()); ++i) {
    const int x = i % m.width(), y = i / m.width();
    if (x == 0 || y == 0 || x == m.width() - 1 || y == m.height() - 1) continue;
    ASSERT_NE(gr.receiver[std::size_t(i)], i) << "interior cell left as an outlet";
  }
}

bool sameGraph(const FlowGraph& a, const FlowGraph& b) {
  return a.receiver == b.receiver && a.stack == b.stack && a.receiverPos == b.receiverPos &&
         a.chunkStart == b.chunkStart && a.chunkOrder == b.chunkOrder && a.pitsResolved == b.pitsResolved;
}

TEST(FlowRoutingRandom, ThreadsAgreeSeedsRepeatAndDiffer) {
  const Heightmap m = fixtures::noiseTerrain(97, 5, 4.0, 8);
  std::vector<double> d(m.data().begin(), m.data().end());
  RowRunner one(1), two(2);
  for (const double p : {1.0, 2.0}) {
    FlowGraph a, b, c, e, f, fd;
    ASSERT_TRUE(routeFlow(m, a, one, randomOptions(42, true, p)));
    ASSERT_TRUE(routeFlow(m, b, two, randomOptions(42, true, p)));
    ASSERT_TRUE(routeFlow(m, c, two, randomOptions(42, true, p)));
    ASSERT_TRUE(routeFlow(m, e, two, randomOptions(43, true, p)));
    EXPECT_TRUE(sameGraph(a, b)) << "1 vs 2 threads, p " << p;
    EXPECT_TRUE(sameGraph(b, c)) << "the same seed twice, p " << p;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i) differ += a.receiver[i] != e.receiver[i] ? 1 : 0;
    EXPECT_GT(differ, a.size() / 5) << "seeds 42 and 43, p " << p;
    // The double grid holds the same values: the same receivers.
    ASSERT_TRUE(routeFlow(d, m.width(), m.height(), fd, one, randomOptions(42, true, p)));
    EXPECT_EQ(fd.receiver, a.receiver);
  }
}


TEST(FlowRoutingRandom, DefaultOptionsAreD8BitForBit) {
  Heightmap m = fixtures::noiseTerrain(101, 7, 4.0, 8);
  for (float& v : m.data()) v = std::round(v * 512.0f) / 512.0f;  // exact ties and flats
  RowRunner rows(2);
  FlowGraph sinks, def, off;
  ASSERT_TRUE(routeFlow(m, sinks, rows, {false, true}));
  const std::vector<std::int32_t> ref = fixtures::d8Receivers(m);
  EXPECT_TRUE(std::equal(sinks.receiver.begin(), sinks.receiver.end(), ref.begin(), ref.end()));
  ASSERT_TRUE(routeFlow(m, def, rows));
  RouteOptions o;
  o.randomSeed = 99;  // ignored while randomReceivers is false
  o.randomExponent = 3.0;
  ASSERT_TRUE(routeFlow(m, off, rows, o));
  EXPECT_TRUE(sameGraph(def, off));
}

TEST(FlowRoutingRandom, ExponentGoesFromUniformToSteepest) {
  const Heightmap m = fixtures::noiseTerrain(97, 9, 4.0, 8);
  RowRunner rows(2);
  FlowGraph d8, steep, uniform, linear;
  ASSERT_TRUE(routeFlow(m, d8, rows, {false, true}));
  const auto steepestShare = [&](const FlowGraph& g) {
    std::size_t same = 0, interior = 0;
    for (std::int32_t i = 0; i < std::int32_t(g.size()); ++i) {
      if (d8.receiver[std::size_t(i)] == i) continue;
      ++interior;
      same += g.receiver[std::size_t(i)] == d8.receiver[std::size_t(i)] ? 1 : 0;
    }
    return double(same) / double(interior);
  };
  ASSERT_TRUE(routeFlow(m, steep, rows, randomOptions(1, false, 60.0)));
  ASSERT_TRUE(routeFlow(m, linear, rows, randomOptions(1, false, 1.0)));
  ASSERT_TRUE(routeFlow(m, uniform, rows, randomOptions(1, false, 0.0)));
  const double s = steepestShare(steep), l = steepestShare(linear), u = steepestShare(uniform);
  std::printf("share of D8's receiver: p 60 %.3f, p 1 %.3f, p 0 %.3f\n", s, l, u);
  EXPECT_GT(s, 0.95);
  EXPECT_LT(l, s);
  EXPECT_LT(u, l);
  FlowGraph bad;
  EXPECT_FALSE(routeFlow(m, bad, rows, randomOptions(1, true, -1.0)));
  EXPECT_FALSE(routeFlow(m, bad, rows, randomOptions(1, true, std::nan(""))));
}

// The Highway pick (slope^1 weights): every SIMD target, float and double grids, a width whose scalar tail
// differs with the lane count (63 interior cells: 62 + 1, 60 + 3, 56 + 7),
// ties, a flat and NaN cells give the same receivers, and the same pits as D8.
TEST(FlowRoutingRandom, VectorisedPickIsTheSameOnEveryTarget) {
  const Heightmap noise = fixtures::noiseTerrain(67, 3);
  Heightmap m(65, 41, noise.extent());
  for (int y = 0; y < 41; ++y)
    for (int x = 0; x < 65; ++x) m.at(x, y) = std::round(noise.at(x, y) * 40.0f);
  for (int y = 10; y < 20; ++y)
    for (int x = 30; x < 45; ++x) m.at(x, y) = 7.0f;
  m.at(12, 9) = std::numeric_limits<float>::quiet_NaN();
  m.at(50, 30) = std::numeric_limits<float>::quiet_NaN();
  std::vector<double> d(m.data().begin(), m.data().end());
  RowRunner rows(2);
  FlowGraph first, d8;
  ASSERT_TRUE(routeFlow(m, first, rows, randomOptions(5, false)));
  ASSERT_TRUE(routeFlow(m, d8, rows, {false, true}));
  ASSERT_GT(d8.sinks, 0);
  for (std::size_t i = 0; i < first.size(); ++i)
    ASSERT_EQ(first.receiver[i] == std::int32_t(i), d8.receiver[i] == std::int32_t(i)) << "cell " << i;
  const auto targets = toolbox_test::forEachSimdTarget([&](const std::string& target) {
    FlowGraph gf, gd;
    ASSERT_TRUE(routeFlow(m, gf, rows, randomOptions(5, false)));
    ASSERT_TRUE(routeFlow(std::span<const double>(d), 65, 41, gd, rows, randomOptions(5, false)));
    EXPECT_EQ(gf.receiver, first.receiver) << "float, " << target;
    EXPECT_EQ(gd.receiver, first.receiver) << "double, " << target;
  });
  EXPECT_FALSE(targets.empty());
}

}  // namespace
}  // namespace orogen::erosion
