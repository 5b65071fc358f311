// Nonlinear hillslope transport (src/core/erosion/hillslope.hpp): analytic steady state, stability at long
// steps, mass balance, determinism, cancellation. Small grids (also runs under ASan+UBSan).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/erosion/hillslope.hpp"

namespace orogen::erosion {
namespace {

// Deterministic pseudo-random value in [0, 1) for cell i (splitmix64).
double noise01(std::uint64_t i) {
  std::uint64_t z = i * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E5Bull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

double maxFaceSlope(const std::vector<double>& h, int w, int hh, double dx) {
  double s = 0.0;
  for (int y = 0; y < hh; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      if (x + 1 < w) s = std::max(s, std::abs(h[i + 1] - h[i]) / dx);
      if (y + 1 < hh) s = std::max(s, std::abs(h[i + std::size_t(w)] - h[i]) / dx);
    }
  return s;
}

// Steady slope of the nonlinear law at distance x from the divide: U x = D S / (1 - (S / Sc)^2).
double steadySlope(double x, double u, double d, double sc) {
  if (x <= 0.0) return 0.0;
  const double q = u * x / d;
  return (-1.0 + std::sqrt(1.0 + 4.0 * q * q / (sc * sc))) * sc * sc * d / (2.0 * u * x);
}

// A 1-D ridge: N = 101 cells across (x, edge columns at base level 0), uplift U applied before each step, on a
// strip 401 rows long (its ends at base level too) so the middle row is 2000 m from the ends, where the
// ends' pull has decayed (by ~exp(-pi 2000 / 1000)). Returns the middle row once a step changes it by
// under 1e-10 m (or after maxSteps).
std::vector<double> ridgeSteadyState(double dt, int maxSteps, int* stepsTaken, std::vector<double>* divide = nullptr) {
  const int w = 101, hh = 401, mid = hh / 2;
  const double dx = 10.0, u = 4.0e-5;
  const HillslopeParams p{0.01, 1.0};
  NonlinearHillslope solver(w, hh, dx);
  std::vector<double> h(std::size_t(w * hh), 0.0);
  RowRunner rows(2);
  int s = 0;
  const auto midRow = [&] { return std::vector<double>(h.begin() + mid * w, h.begin() + (mid + 1) * w); };
  for (; s < maxSteps; ++s) {
    const std::vector<double> before = midRow();
    for (int y = 1; y < hh - 1; ++y)
      for (int x = 1; x < w - 1; ++x) h[std::size_t(y * w + x)] += u * dt;
    EXPECT_TRUE(solver.step(h, p, dt, rows).ok());
    if (divide) divide->push_back(h[std::size_t(mid * w + w / 2)]);
    double change = 0.0;
    for (int x = 0; x < w; ++x) change = std::max(change, std::abs(h[std::size_t(mid * w + x)] - before[std::size_t(x)]));
    if (change < 1e-10) break;
  }
  *stepsTaken = s;
  return midRow();
}

void expectSteadyRidge(const std::vector<double>& row) {
  const int w = int(row.size()), c = w / 2;
  const double dx = 10.0, u = 4.0e-5, d = 0.01, sc = 1.0, L = c * dx;
  // Exact height: integral of the steady slope from x to L (Simpson, 200 intervals per cell).
  const auto exact = [&](double x0) {
    const int n = 200 * int(std::lround((L - x0) / dx)) + 2;
    const double hstep = (L - x0) / n;
    double s = steadySlope(x0, u, d, sc) + steadySlope(L, u, d, sc);
    for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * steadySlope(x0 + k * hstep, u, d, sc);
    return s * hstep / 3.0;
  };
  const double relief = exact(0.0);
  // The law is nonlinear here: linear diffusion would give U L^2 / (2 D) = 500 m (this: 273 m).
  EXPECT_LT(relief, 0.6 * u * L * L / (2.0 * d));
  double worst = 0.0;
  for (int x = 0; x < w; ++x) worst = std::max(worst, std::abs(row[std::size_t(x)] - exact(std::abs(x - c) * dx)));
  EXPECT_LT(worst, 0.01 * relief) << "relief " << relief << " m";
  for (int x = 1; x < w - 1; ++x)  // convex everywhere: a ridge, not a plane
    EXPECT_LT(row[std::size_t(x - 1)] - 2.0 * row[std::size_t(x)] + row[std::size_t(x + 1)], 0.0) << x;
  const double curvature = (row[std::size_t(c - 1)] - 2.0 * row[std::size_t(c)] + row[std::size_t(c + 1)]) / (dx * dx);
  EXPECT_NEAR(curvature, -u / d, 0.02 * u / d);
}

TEST(NonlinearHillslope, RidgeReachesTheAnalyticSteadyProfile) {
  int steps = 0;
  const auto row = ridgeSteadyState(1.0e5, 20000, &steps);
  EXPECT_LT(steps, 20000);
  expectSteadyRidge(row);
}

// Approaching the steady state with slopes up to 0.78 Sc at dt = 1e5 yr (grid-scale D dt / dx^2 = 10, up to
// 60 with the law's conductance): the divide rises monotonically, no ringing. (A frozen-conductance Picard
// linearisation instead builds a staircase that never drains: tried, the cells beside the edge rise by U dt
// every step.)
TEST(NonlinearHillslope, SteadyStateIsApproachedWithoutOscillating) {
  int steps = 0;
  std::vector<double> divide;
  (void)ridgeSteadyState(1.0e5, 20000, &steps, &divide);
  ASSERT_GT(divide.size(), 10u);
  for (std::size_t k = 1; k < divide.size(); ++k) ASSERT_GE(divide[k], divide[k - 1] - 1e-9) << "step " << k;
}

// Rough cone, flanks at 3 Sc, dt = 1e5 yr: no new extrema (the limiter), flanks relaxed to Sc within 10 steps
// (the critical-slope projection). Broken on purpose: without the limiter the minimum drops (by 0.08 m at step
// 1; by 0.8 m with neither fix); without the projection the face slope is still 1.5 Sc after 10 steps.
TEST(NonlinearHillslope, LongStepOnSteepSlopesIsStableAndBounded) {
  const int w = 65, hh = 65;
  const double dx = 10.0, sc = 1.2;
  const HillslopeParams p{0.01, sc};
  std::vector<double> h(std::size_t(w * hh));
  for (int y = 0; y < hh; ++y)
    for (int x = 0; x < w; ++x) {
      const double r = std::hypot(x - 32.0, y - 27.0) * dx;
      const std::size_t i = std::size_t(y * w + x);
      h[i] = std::max(0.0, 3.0 * sc * (250.0 - r)) + 2.0 * noise01(i);  // slopes up to 3 Sc, a little rough
      if (x == 0 || y == 0 || x == w - 1 || y == hh - 1) h[i] = 5.0;
    }
  EXPECT_GT(maxFaceSlope(h, w, hh, dx), 2.9 * sc);
  NonlinearHillslope solver(w, hh, dx);
  RowRunner rows(2);
  double lo = *std::min_element(h.begin(), h.end()), hi = *std::max_element(h.begin(), h.end());
  double peakBefore = hi;
  for (int s = 0; s < 10; ++s) {
    ASSERT_TRUE(solver.step(h, p, 1.0e5, rows).ok());
    for (double v : h) ASSERT_TRUE(std::isfinite(v));
    const double nlo = *std::min_element(h.begin(), h.end()), nhi = *std::max_element(h.begin(), h.end());
    EXPECT_GE(nlo, lo - 1e-9) << "step " << s;  // no new minimum
    EXPECT_LE(nhi, hi + 1e-9) << "step " << s;  // no new maximum
    EXPECT_LE(nhi, peakBefore + 1e-9) << "step " << s;  // the peak only comes down (no ringing)
    peakBefore = nhi;
    lo = nlo;
    hi = nhi;
  }
  EXPECT_LT(maxFaceSlope(h, w, hh, dx), 1.05 * sc);  // the steep flanks relaxed to Sc
}

// Largest gradient over all 2x2 blocks of cells (the mean x and y differences of each block): direction-free,
// so a slope diagonal to the grid counts fully (axis faces see it / sqrt 2).
double maxBlockGradient(const std::vector<double>& h, int w, int hh, double dx) {
  double s = 0.0;
  for (int y = 0; y + 1 < hh; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x), W = std::size_t(w);
      const double gx = 0.5 * (h[i + 1] - h[i] + h[i + W + 1] - h[i + W]);
      const double gy = 0.5 * (h[i + W] - h[i] + h[i + W + 1] - h[i + 1]);
      s = std::max(s, std::hypot(gx, gy) / dx);
    }
  return s;
}

// A smooth cone with flanks at 2 Sc (Sc = tan 40 deg) in every direction, diagonals included, on a 129^2
// grid, dt = 1e5 yr: within N = 4 steps no 2x2 block is steeper than 1.1 Sc, and extrema never grow.
// (Measured: 1.67, 1.17, 1.11, 1.04 Sc after steps 1-4. Broken on purpose, without the projection: 3.7 Sc.)
TEST(NonlinearHillslope, SteepConeRelaxesToTheCriticalSlopeInEveryDirection) {
  const int w = 129, hh = 129;
  const double dx = 10.0, sc = 0.8391;
  std::vector<double> h(std::size_t(w * hh));
  for (int y = 0; y < hh; ++y)
    for (int x = 0; x < w; ++x) {
      const bool edge = x == 0 || y == 0 || x == w - 1 || y == hh - 1;
      h[std::size_t(y * w + x)] = edge ? 0.0 : std::max(0.0, 2.0 * sc * (300.0 - std::hypot(x - 64.0, y - 64.0) * dx));
    }
  ASSERT_GT(maxBlockGradient(h, w, hh, dx), 1.99 * sc);
  NonlinearHillslope solver(w, hh, dx);
  RowRunner rows(2);
  double hi = *std::max_element(h.begin(), h.end());
  for (int s = 0; s < 4; ++s) {
    ASSERT_TRUE(solver.step(h, HillslopeParams{0.01, sc}, 1.0e5, rows).ok());
    const double nhi = *std::max_element(h.begin(), h.end());
    EXPECT_LE(nhi, hi + 1e-9) << "step " << s;
    EXPECT_GE(*std::min_element(h.begin(), h.end()), -1e-9) << "step " << s;
    hi = nhi;
  }
  EXPECT_LE(maxBlockGradient(h, w, hh, dx), 1.1 * sc);
  EXPECT_GT(hi, 150.0);  // relaxed, not flattened
}

TEST(NonlinearHillslope, InteriorVolumeChangeEqualsTheFluxIntoTheEdges) {
  const int w = 40, hh = 31;
  const double dx = 7.0;
  std::vector<double> h(std::size_t(w * hh));
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = 300.0 * noise01(i) + 2.0 * double(i % std::size_t(w));
  NonlinearHillslope solver(w, hh, dx);
  RowRunner rows(2);
  for (const double dt : {1.0e3, 1.0e5}) {
    const auto interior = [&] {
      double v = 0.0;
      for (int y = 1; y < hh - 1; ++y)
        for (int x = 1; x < w - 1; ++x) v += h[std::size_t(y * w + x)];
      return v * dx * dx;
    };
    const double before = interior();
    ASSERT_TRUE(solver.step(h, HillslopeParams{0.05, 1.0}, dt, rows).ok());
    const double change = interior() - before;
    EXPECT_GT(std::abs(solver.lastBoundaryOutflowM3()), 1.0);
    EXPECT_NEAR(change, -solver.lastBoundaryOutflowM3(), 1e-9 * std::abs(before)) << "dt " << dt;
  }
}

TEST(NonlinearHillslope, BitIdenticalForAnyThreadCount) {
  const int w = 131, hh = 97;
  std::vector<double> init(std::size_t(w * hh));
  for (std::size_t i = 0; i < init.size(); ++i) init[i] = 400.0 * noise01(i) + 3.0 * double(i / std::size_t(w));
  std::vector<std::vector<double>> results;
  for (const int threads : {1, 2, 3}) {
    std::vector<double> h = init;
    NonlinearHillslope solver(w, hh, 10.0);
    RowRunner rows(threads);
    for (int s = 0; s < 3; ++s) ASSERT_TRUE(solver.step(h, HillslopeParams{}, 5.0e4, rows).ok());
    EXPECT_EQ(solver.lastIterations(), 1);
    results.push_back(h);
  }
  EXPECT_TRUE(results[0] == results[1]);
  EXPECT_TRUE(results[0] == results[2]);
  EXPECT_FALSE(results[0] == init);
}

TEST(NonlinearHillslope, CancelledStepLeavesHeightsUnchanged) {
  const int w = 257, hh = 257;
  std::vector<double> h(std::size_t(w * hh));
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = 100.0 * noise01(i);
  const std::vector<double> init = h;
  NonlinearHillslope solver(w, hh, 10.0);
  for (const bool early : {true, false}) {
    CancelToken token;
    RowRunner rows(2, &token);
    if (early) token.cancel();
    else rows.setProgress([&](float) { token.cancel(); });  // cancels within the first pass
    const Status st = solver.step(h, HillslopeParams{}, 1.0e4, rows);
    ASSERT_FALSE(st.ok());
    EXPECT_TRUE(st.error().isCancelled());
    EXPECT_TRUE(h == init);
  }
}

// What one step leaves steep (a rough 3 Sc cone after a single long step) is relaxed cell by cell to the cap on
// every face, conserving mass, touching nothing that was not steep, the same for any thread count.
TEST(NonlinearHillslope, RelaxSteepFacesCapsEveryFace) {
  const int w = 97, hh = 97;
  const double dx = 10.0, sc = 0.84;  // 40 degrees
  std::vector<double> h(std::size_t(w * hh));
  for (int y = 0; y < hh; ++y)
    for (int x = 0; x < w; ++x) {
      const double r = std::hypot(x - 40.0, y - 52.0) * dx;
      const std::size_t i = std::size_t(y * w + x);
      h[i] = std::max(0.0, 3.0 * sc * (250.0 - r)) + 2.0 * noise01(i);
      if (x == 0 || y == 0 || x == w - 1 || y == hh - 1) h[i] = 1.0;
    }
  NonlinearHillslope solver(w, hh, dx);
  RowRunner rows(2);
  ASSERT_TRUE(solver.step(h, HillslopeParams{0.01, sc}, 2.0e4, rows).ok());
  ASSERT_GT(maxFaceSlope(h, w, hh, dx), 1.5 * sc);  // one step leaves steep faces
  const std::vector<double> before = h;
  std::vector<double> serial = h;
  auto left = solver.relaxSteepFaces(h, sc, h.size(), rows);
  ASSERT_TRUE(left.ok());
  EXPECT_EQ(*left, 0u);
  EXPECT_LE(maxFaceSlope(h, w, hh, dx), sc * 1.01 * (1.0 + 1e-9));
  double change = 0.0;
  for (int y = 1; y < hh - 1; ++y)
    for (int x = 1; x < w - 1; ++x) change += h[std::size_t(y * w + x)] - before[std::size_t(y * w + x)];
  EXPECT_NEAR(change * dx * dx, 0.0, 1e-9 * 250.0 * 250.0 * 3.0 * dx * dx);  // interior mass kept
  // Far from the cone nothing was steep: nothing moved (relaxed to Sc, the 250 m cone of 3 Sc spreads to 3^(1/3)
  // 250 = 360 m).
  for (int y = 0; y < hh; ++y)
    for (int x = 0; x < w; ++x) {
      if (std::hypot(x - 40.0, y - 52.0) * dx > 420.0) {
        ASSERT_EQ(h[std::size_t(y * w + x)], before[std::size_t(y * w + x)]) << x << "," << y;
      }
    }
  RowRunner one(1);
  ASSERT_TRUE(solver.relaxSteepFaces(serial, sc, serial.size(), one).ok());
  EXPECT_TRUE(serial == h);
  // A budget too small leaves cells steep, and says how many.
  std::vector<double> partial = before;
  auto some = solver.relaxSteepFaces(partial, sc, 10, rows);
  ASSERT_TRUE(some.ok());
  EXPECT_GT(*some, 0u);
  EXPECT_FALSE(solver.relaxSteepFaces(partial, 0.0, 10, rows).ok());
}

TEST(NonlinearHillslope, RefusesBadParameters) {
  NonlinearHillslope solver(4, 4, 1.0);
  std::vector<double> h(16, 0.0), wrong(15, 0.0);
  RowRunner rows(1);
  EXPECT_FALSE(solver.step(wrong, HillslopeParams{}, 1.0, rows).ok());
  EXPECT_FALSE(solver.step(h, HillslopeParams{-1.0, 1.0}, 1.0, rows).ok());
  EXPECT_FALSE(solver.step(h, HillslopeParams{0.01, 0.0}, 1.0, rows).ok());
  EXPECT_FALSE(solver.step(h, HillslopeParams{}, -1.0, rows).ok());
  EXPECT_TRUE(solver.step(h, HillslopeParams{}, 0.0, rows).ok());
}

}  // namespace
}  // namespace orogen::erosion
