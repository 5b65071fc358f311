// The realism measures (core/analysis/realism.hpp) on surfaces with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <random>
#include <vector>

#include "core/analysis/geomorphometry.hpp"
#include "core/analysis/realism.hpp"
#include "core/erosion/flow_routing.hpp"
#include "terrain_fixtures.hpp"

namespace orogen::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> plane(int w, int h, double dx, double gradX, double gradY) {
  std::vector<double> z(std::size_t(w) * std::size_t(h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) z[std::size_t(y) * std::size_t(w) + std::size_t(x)] = 100.0 + gradX * x * dx + gradY * y * dx;
  return z;
}

TEST(Realism, APlaneHasNoSlopeSpread) {
  RowRunner rows(2);
  // A slope of 0.1 (5.71 degrees) everywhere: IQR 0, every cell at the mode, no flats.
  const SlopeSpread s = slopeSpread(slopeDegrees(plane(65, 33, 10.0, 0.06, 0.08), 65, 33, 10.0, rows));
  EXPECT_NEAR(s.iqr, 0.0, 1e-4);
  EXPECT_NEAR(s.p25, std::atan(0.1) * 180.0 / kPi, 1e-4);
  EXPECT_DOUBLE_EQ(s.mode, 5.5);
  EXPECT_DOUBLE_EQ(s.modeShare, 1.0);
  EXPECT_DOUBLE_EQ(s.flatShare, 0.0);
  // A 1-degree plane is all flat.
  const double g = std::tan(kPi / 180.0);
  EXPECT_DOUBLE_EQ(slopeSpread(slopeDegrees(plane(17, 17, 30.0, g, 0.0), 17, 17, 30.0, rows)).flatShare, 1.0);
  EXPECT_DOUBLE_EQ(s.steepShare, 0.0);
  // A 61-degree wall is all steep, a 59-degree one not.
  for (const double deg : {61.0, 59.0})
    EXPECT_DOUBLE_EQ(slopeSpread(slopeDegrees(plane(17, 17, 30.0, std::tan(deg * kPi / 180.0), 0.0), 17, 17, 30.0, rows)).steepShare,
                     deg > 60.0 ? 1.0 : 0.0);
}

TEST(Realism, SlopePercentilesInterpolate) {
  // 0, 1, ..., 9, 10.2, 10.7: p25 at position 0.25 * 11 = 2.75, p75 at 8.25; the fullest 1-degree bin is
  // [10, 11) (two cells), so the mode is 10.5 and 8, 9, 10.2, 10.7 lie within 2.5 of it; 0 and 1 are flats.
  std::vector<float> s = {10.7f, 10.2f};
  for (int i = 9; i >= 0; --i) s.push_back(float(i));
  const SlopeSpread r = slopeSpread(s);
  EXPECT_NEAR(r.p25, 2.75, 1e-12);
  EXPECT_NEAR(r.p75, 8.25, 1e-12);
  EXPECT_NEAR(r.iqr, 5.5, 1e-12);
  EXPECT_DOUBLE_EQ(r.mode, 10.5);
  EXPECT_DOUBLE_EQ(r.modeShare, 4.0 / 12.0);
  EXPECT_DOUBLE_EQ(r.flatShare, 2.0 / 12.0);
}

TEST(Realism, HilltopLaplacianOfAParaboloidIsExact) {
  // z = -c (x^2 + y^2) + a tilt: Laplacian -4c everywhere; the quadratic fit reproduces it exactly.
  const int n = 81;
  const double dx = 10.0, c = 2e-4;  // -0.8 per km
  std::vector<double> z(std::size_t(n) * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double px = (x - 40) * dx, py = (y - 40) * dx;
      z[std::size_t(y) * n + std::size_t(x)] = 500.0 - c * (px * px + py * py) + 0.05 * px;
    }
  std::vector<std::uint8_t> mark(z.size(), 0);
  mark[std::size_t(40) * n + 40] = 1;
  mark[std::size_t(30) * n + 52] = 1;
  mark[std::size_t(2) * n + 2] = 1;  // its 100 m window leaves the map: not used
  std::uint64_t used = 0;
  EXPECT_NEAR(meanHilltopLaplacian(z, n, n, dx, 100.0, mark, used), -4.0 * c, 1e-10);
  EXPECT_EQ(used, 2u);
}

TEST(Realism, HilltopLaplacianOfASinusoidCrest) {
  // z = A cos(kx) cos(ky), wavelength 2 km: at a crest the Laplacian is -2 A k^2; the 100 m fit is within 2 %.
  const int n = 201;
  const double dx = 20.0, A = 300.0, k = 2.0 * kPi / 2000.0;
  std::vector<double> z(std::size_t(n) * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) z[std::size_t(y) * n + std::size_t(x)] = A * std::cos(k * x * dx) * std::cos(k * y * dx);
  std::vector<std::uint8_t> mark(z.size(), 0);
  mark[std::size_t(100) * n + 100] = 1;  // (2000 m, 2000 m): a crest
  std::uint64_t used = 0;
  const double lap = meanHilltopLaplacian(z, n, n, dx, hilltopRadiusMetres(dx), mark, used);
  EXPECT_NEAR(lap / (-2.0 * A * k * k), 1.0, 0.02);
}

// A real field with power spectrum ~ f^-beta: random phases, amplitude f^(-beta/2), by a separable DFT.
std::vector<double> powerLawSurface(int n, double dx, double beta, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi);
  using C = std::complex<double>;
  std::vector<C> f(std::size_t(n) * n);
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const double fx = double(u <= n / 2 ? u : u - n) / (n * dx), fy = double(v <= n / 2 ? v : v - n) / (n * dx);
      const double fr = std::hypot(fx, fy);
      f[std::size_t(v) * n + std::size_t(u)] = fr > 0.0 ? std::polar(std::pow(fr, -beta / 2.0), phase(rng)) : C(0.0);
    }
  std::vector<C> tw(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) tw[std::size_t(i)] = std::polar(1.0, 2.0 * kPi * i / n);
  std::vector<C> tmp(f.size());
  for (int v = 0; v < n; ++v)  // along x
    for (int x = 0; x < n; ++x) {
      C s = 0.0;
      for (int u = 0; u < n; ++u) s += f[std::size_t(v) * n + std::size_t(u)] * tw[std::size_t((u * x) % n)];
      tmp[std::size_t(v) * n + std::size_t(x)] = s;
    }
  std::vector<double> z(f.size());
  for (int y = 0; y < n; ++y)  // along y
    for (int x = 0; x < n; ++x) {
      C s = 0.0;
      for (int v = 0; v < n; ++v) s += tmp[std::size_t(v) * n + std::size_t(x)] * tw[std::size_t((v * y) % n)];
      z[std::size_t(y) * n + std::size_t(x)] = s.real();
    }
  return z;
}

TEST(Realism, SpectralSlopeOfAPowerLawSurface) {
  const int n = 256;
  const double dx = 25.0;  // 6.4 km: wavelengths 1 km .. 50 m
  for (double beta : {2.5, 3.5}) {
    const Spectrum s = spectralSlope(powerLawSurface(n, dx, beta, 7), n, n, dx);
    EXPECT_NEAR(s.beta, beta, 0.15) << "beta " << beta;
    EXPECT_GT(s.r2, 0.95);
    EXPECT_DOUBLE_EQ(s.minWavelengthMetres, 50.0);
    EXPECT_GE(s.bins, 10);
  }
  // Under 2 km across: no fit.
  EXPECT_TRUE(std::isnan(spectralSlope(powerLawSurface(64, 25.0, 3.0, 1), 64, 64, 25.0).beta));
}

// A graph of `n` cells in one row whose receivers are given (self: an outlet); stack: by index (each
// receiver must have a smaller index).
erosion::FlowGraph graph(int w, int h, const std::vector<std::int32_t>& receiver) {
  erosion::FlowGraph g;
  g.width = w;
  g.height = h;
  g.receiver.assign(receiver.begin(), receiver.end());
  g.stack.resize(receiver.size());
  for (std::size_t i = 0; i < receiver.size(); ++i) g.stack[i] = std::int32_t(i);
  return g;
}

TEST(Realism, StrahlerOrdersOfABinaryTree) {
  // A perfect binary tree of 15 channel cells (cell k drains to (k - 1) / 2; 0 is the outlet): N = 8, 4, 2, 1.
  std::vector<std::int32_t> rc(15);
  for (int k = 0; k < 15; ++k) rc[std::size_t(k)] = k == 0 ? 0 : (k - 1) / 2;
  std::vector<std::uint8_t> channel(15, 1);
  auto streams = strahlerStreams(graph(15, 1, rc), channel);
  EXPECT_EQ(streams, (std::vector<std::uint64_t>{8, 4, 2, 1}));
  EXPECT_NEAR(bifurcationRatio(streams), 2.0, 1e-12);
  // An order-1 tributary of two cells (17 -> 15) joining the order-3 stream at cell 1 ends there without
  // raising it (nor does its own single donor raise 15); a hillslope cell (16, not a channel) adds nothing.
  rc.push_back(1);
  rc.push_back(15);
  rc.push_back(15);
  channel.push_back(1);
  channel.push_back(0);
  channel.push_back(1);
  streams = strahlerStreams(graph(18, 1, rc), channel);
  EXPECT_EQ(streams, (std::vector<std::uint64_t>{9, 4, 2, 1}));
  EXPECT_TRUE(std::isnan(bifurcationRatio({5})));
}

// A channel along the line from (x0, y) at `deg` degrees, D8 steps: each cell drains to the next cell of the
// rasterised line; the last is an outlet. Other cells are outlets, not channels.
void alignmentOf(double deg, double& share) {
  const int w = 300, h = 300;
  std::vector<std::int32_t> rc(std::size_t(w) * h);
  for (std::size_t i = 0; i < rc.size(); ++i) rc[i] = std::int32_t(i);
  std::vector<std::uint8_t> channel(rc.size(), 0);
  const double t = std::tan(deg * kPi / 180.0);
  std::int32_t prev = -1;
  for (int x = 250; x >= 10; --x) {  // from the outlet upstream
    const auto i = std::int32_t(std::lround(20 + x * t) * w + x);
    if (prev >= 0 && i != prev) rc[std::size_t(i)] = prev;
    channel[std::size_t(i)] = 1;
    prev = i;
  }
  erosion::FlowGraph g;
  g.width = w;
  g.height = h;
  g.receiver.assign(rc.begin(), rc.end());
  share = gridAlignment(g, channel, 10.0).share;
}

TEST(Realism, GridAlignmentOfStraightChannels) {
  double share = 0.0;
  alignmentOf(0.0, share);
  EXPECT_DOUBLE_EQ(share, 1.0);
  alignmentOf(45.0, share);
  EXPECT_DOUBLE_EQ(share, 1.0);
  alignmentOf(22.5, share);
  EXPECT_LT(share, 0.05);
  alignmentOf(30.0, share);
  EXPECT_LT(share, 0.05);
}

TEST(Realism, LowpassCorrelationOfAMapWithItself) {
  RowRunner rows(2);
  const Heightmap a = fixtures::cone(129, {10000.0, 1000.0});
  auto self = lowpassCorrelation(a, a, rows);
  ASSERT_TRUE(self);
  EXPECT_NEAR(*self, 1.0, 1e-12);
  Heightmap neg = a;  // the same shape upside down
  for (float& v : neg.data()) v = 1.0f - v;
  EXPECT_NEAR(*lowpassCorrelation(a, neg, rows), -1.0, 1e-9);
  // A coarser copy, resampled onto the grid: nearly the same after the 2 km low-pass.
  const Heightmap coarse = fixtures::cone(33, {10000.0, 1000.0});
  EXPECT_GT(*lowpassCorrelation(a, coarse, rows), 0.999);
}

TEST(Realism, AnalyzeTerrainReportsIt) {
  RowRunner one(1), two(2);
  const Heightmap cone = fixtures::cone(129, {10000.0, 1000.0});
  auto a = analyzeTerrain(cone, one);
  auto b = analyzeTerrain(cone, two);
  ASSERT_TRUE(a && b);
  const RealismReport& r = a->realism;
  EXPECT_LT(r.slope.iqr, 0.5);  // a cone's slope is one angle (but at its tip)
  EXPECT_TRUE(std::isfinite(r.spectrum.beta));
  EXPECT_EQ(r.spectrum.beta, b->realism.spectrum.beta);  // any thread count, the same bits
  EXPECT_EQ(r.hilltopCurvaturePerKm, b->realism.hilltopCurvaturePerKm);
  EXPECT_EQ(r.alignment.share, b->realism.alignment.share);
}

}  // namespace
}  // namespace orogen::analysis
