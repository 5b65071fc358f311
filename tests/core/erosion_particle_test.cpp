// Particle hydraulic erosion and thermal erosion (src/core/erosion): physics, determinism, robustness.
// Sizes are small (<= 257^2, the resolution test 513^2) so that the suite stays fast under ASan.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <string>
#include <thread>

#include "core/erosion/hydraulic.hpp"
#include "core/erosion/port_scale.hpp"
#include "core/erosion/thermal.hpp"
#include "core/parallel.hpp"
#include "core/terrain_fixtures.hpp"

namespace orogen {
namespace {

using erosion::HydraulicMaps;
using erosion::HydraulicParams;
using erosion::ThermalParams;

constexpr double kPi = 3.14159265358979323846;

// f(x, z) in world metres -> normalised height.
Heightmap world(int n, double sizeMetres, double maxHeight, const std::function<double(double, double)>& f) {
  Heightmap h(n, n, WorldExtent{sizeMetres, maxHeight});
  const double s = h.spacingMetres();
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) h.at(x, y) = float(f(x * s, y * s));
  return h;
}

// Smooth hills: a sum of sines and two cones, defined in world coordinates on a 5 km square.
double hills(double x, double z) {
  const double L = 5000.0;
  double v = 0.45 + 0.12 * std::sin(2 * kPi * x / L * 1.3) * std::cos(2 * kPi * z / L * 1.1) +
             0.06 * std::sin(2 * kPi * (x + 0.6 * z) / L * 3.1 + 1.0);
  const double c1 = std::hypot(x - 1800.0, z - 2200.0), c2 = std::hypot(x - 3600.0, z - 3100.0);
  v += 0.25 * std::max(0.0, 1.0 - c1 / 1400.0) + 0.18 * std::max(0.0, 1.0 - c2 / 1000.0);
  return v;
}

double heightSum(const Heightmap& h) {
  double s = 0.0;
  for (float v : h.data()) s += double(v);
  return s;
}

bool finiteAll(const Heightmap& h) {
  for (float v : h.data())
    if (!std::isfinite(v)) return false;
  return true;
}

HydraulicParams smallParams(double perKm2 = 2000.0) {
  HydraulicParams p;
  p.dropletsPerKm2 = perKm2;
  p.maxLifetime = 600.0;
  p.radiusMetres = 60.0;
  return p;
}

// ---- hydraulic ------------------------------------------------------------------------------------------

TEST(HydraulicErosion, ConservesMaterial) {
  Heightmap h = world(129, 5000.0, 1000.0, hills);
  const Heightmap in = h;
  RowRunner rows(2);
  auto r = erosion::hydraulic(smallParams(), h, {}, rows);
  ASSERT_TRUE(r) << r.error().describe();
  const erosion::HydraulicReport& rep = *r;
  EXPECT_EQ(rep.droplets, 50000u);
  ASSERT_GT(rep.eroded, 0.0);
  ASSERT_GT(rep.deposited, 0.0);
  // The report balances: what was taken is on the ground again, off the edge or still in droplets.
  EXPECT_NEAR(rep.eroded, rep.deposited + rep.carriedOff + rep.suspended, 1e-4 * rep.eroded);
  // The terrain agrees: its volume changed by deposited - eroded (float rounding of the cells: 0.5%).
  const double cellVolume = h.extent().maxHeightMetres * h.spacingMetres() * h.spacingMetres();
  const double dv = (heightSum(h) - heightSum(in)) * cellVolume;
  EXPECT_NEAR(dv, rep.deposited - rep.eroded, 5e-3 * rep.eroded);
  EXPECT_TRUE(finiteAll(h));
}

TEST(HydraulicErosion, LowersRidgesAndFillsValleys) {
  // Parallel ridges along z (wavelength 1 km, 200 m relief): crests lose material, valley floors gain.
  Heightmap h = world(129, 4000.0, 1000.0, [](double x, double) { return 0.5 + 0.1 * std::sin(2 * kPi * x / 1000.0); });
  const Heightmap in = h;
  RowRunner rows(2);
  auto r = erosion::hydraulic(smallParams(4000.0), h, {}, rows);
  ASSERT_TRUE(r) << r.error().describe();
  double crest = 0.0, valley = 0.0, slope = 0.0;
  int nc = 0, nv = 0, ns = 0;
  for (int y = 8; y < 121; ++y)
    for (int x = 8; x < 121; ++x) {
      const double ph = std::sin(2 * kPi * x * h.spacingMetres() / 1000.0);
      const double d = double(h.at(x, y)) - double(in.at(x, y));
      if (ph > 0.95) crest += d, ++nc;
      if (ph < -0.95) valley += d, ++nv;
      if (std::abs(ph) < 0.3) slope += d, ++ns;
    }
  crest /= nc;
  valley /= nv;
  slope /= ns;
  EXPECT_LT(crest, 0.0);
  EXPECT_GT(valley, 0.0);
  EXPECT_LT(slope, 0.0);  // flanks are cut
  // Relief shrinks.
  EXPECT_GT(valley - crest, 1e-4);
}

TEST(HydraulicErosion, BitIdenticalForAnyThreadCount) {
  const Heightmap in = world(257, 10000.0, 2000.0, [](double x, double z) { return hills(x * 0.5, z * 0.5); });
  Heightmap ref, refFlow, refEro, refDep;
  erosion::HydraulicReport refRep;
  for (int threads : {1, 2, 8}) {
    Heightmap h = in, flow(257, 257), ero(257, 257), dep(257, 257);
    RowRunner rows(threads);
    auto r = erosion::hydraulic(smallParams(500.0), h, HydraulicMaps{&flow, &ero, &dep}, rows);
    ASSERT_TRUE(r) << r.error().describe();
    if (threads == 1) {
      ref = h, refFlow = flow, refEro = ero, refDep = dep, refRep = *r;
      continue;
    }
    EXPECT_TRUE(h == ref) << threads << " threads";
    EXPECT_TRUE(flow == refFlow) << threads << " threads";
    EXPECT_TRUE(ero == refEro) << threads << " threads";
    EXPECT_TRUE(dep == refDep) << threads << " threads";
    EXPECT_EQ(r->eroded, refRep.eroded);
    EXPECT_EQ(r->deposited, refRep.deposited);
    EXPECT_EQ(r->carriedOff, refRep.carriedOff);
    EXPECT_EQ(r->suspended, refRep.suspended);
  }
  EXPECT_FALSE(ref == in);
}

// The ports are in world units (port_scale.hpp): erosion and deposition the net change in metres over their
// fixed scale, flow a drainage area. (Each used to be divided by its map's maximum, so its largest value was 1
// whatever happened, and a tile's mask differed from the world's.)
TEST(HydraulicErosion, MasksAreMetresOverAFixedScale) {
  Heightmap h = world(129, 5000.0, 1000.0, hills);
  const Heightmap in = h;
  Heightmap flow(129, 129), ero(129, 129), dep(129, 129);
  RowRunner rows(2);
  auto r = erosion::hydraulic(smallParams(), h, HydraulicMaps{&flow, &ero, &dep}, rows);
  ASSERT_TRUE(r) << r.error().describe();
  int partial = 0, flowing = 0;
  for (std::size_t i = 0; i < h.sampleCount(); ++i) {
    const float f = flow.data()[i], e = ero.data()[i], d = dep.data()[i], dh = h.data()[i] - in.data()[i];
    ASSERT_TRUE(f >= 0.0f && f <= 1.0f);
    const double metres = double(dh) * 1000.0;
    ASSERT_EQ(e, erosion::depthPort(-metres, erosion::kHydraulicErosionScaleMetres)) << i;
    ASSERT_EQ(d, erosion::depthPort(metres, erosion::kHydraulicDepositionScaleMetres)) << i;
    if (dh > 0) { EXPECT_TRUE(d > 0 && e == 0); }
    if (dh < 0) { EXPECT_TRUE(e > 0 && d == 0); }
    partial += (e > 0.0f && e < 1.0f) || (d > 0.0f && d < 1.0f);
    flowing += f > 0.0f;
  }
  EXPECT_GT(partial, 1000) << "the scale does not saturate every changed sample";
  EXPECT_GT(flowing, 100) << "droplets from more than 100 m² pass some samples";
}

TEST(HydraulicErosion, SpeedNeverGoesNaNClimbing) {
  // A steep bowl with strong gravity: droplets race down and climb the far side until speed^2 hits 0.
  Heightmap h = world(129, 2000.0, 1000.0, [](double x, double z) {
    const double r = std::hypot(x - 1000.0, z - 1000.0) / 1000.0;
    return 0.9 * r * r;
  });
  HydraulicParams p = smallParams(5000.0);
  p.gravity = 100.0;
  p.inertia = 0.9;
  RowRunner rows(2);
  auto r = erosion::hydraulic(p, h, {}, rows);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_TRUE(finiteAll(h));
  EXPECT_TRUE(std::isfinite(r->eroded) && std::isfinite(r->deposited) && std::isfinite(r->suspended));
}

TEST(HydraulicErosion, SpeedUpdateClampsAtZero) {
  EXPECT_EQ(erosion::dropletSpeedAfter(1.0f, 3.0f), 2.0f);
  EXPECT_EQ(erosion::dropletSpeedAfter(1.0f, -5.0f), 0.0f);  // climbing: stops, no sqrt(-4)
  EXPECT_EQ(erosion::dropletSpeedAfter(0.0f, -1.0f), 0.0f);
}

TEST(HydraulicErosion, NonFiniteCellsDoNotSpread) {
  Heightmap h = world(129, 5000.0, 1000.0, hills);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  h.at(40, 40) = nan;
  h.at(41, 40) = nan;
  h.at(90, 70) = inf;
  h.at(20, 100) = -inf;
  Heightmap ero(129, 129), dep(129, 129), flow(129, 129);
  RowRunner rows(2);
  auto r = erosion::hydraulic(smallParams(), h, HydraulicMaps{&flow, &ero, &dep}, rows);
  ASSERT_TRUE(r) << r.error().describe();
  int bad = 0;
  for (float v : h.data()) bad += std::isfinite(v) ? 0 : 1;
  EXPECT_EQ(bad, 4);
  EXPECT_TRUE(std::isnan(h.at(40, 40)) && std::isnan(h.at(41, 40)));
  EXPECT_EQ(h.at(90, 70), inf);
  EXPECT_EQ(h.at(20, 100), -inf);
  EXPECT_TRUE(finiteAll(ero) && finiteAll(dep) && finiteAll(flow));
  EXPECT_TRUE(std::isfinite(r->eroded) && std::isfinite(r->suspended));
}

TEST(HydraulicErosion, CancelReturnsPromptly) {
  Heightmap h = world(257, 10000.0, 2000.0, hills);
  CancelToken token;
  RowRunner rows(2, &token);
  HydraulicParams p = smallParams(1e6);  // 1e8 droplets: far more than runs before the cancel
  std::atomic<long long> cancelAt{0};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    cancelAt = std::chrono::steady_clock::now().time_since_epoch().count();
    token.cancel();
  });
  auto r = erosion::hydraulic(p, h, {}, rows);
  const long long end = std::chrono::steady_clock::now().time_since_epoch().count();
  canceller.join();
  ASSERT_FALSE(r);
  EXPECT_TRUE(r.error().isCancelled());
  const double ms = double(end - cancelAt.load()) * 1e-6;
  EXPECT_LT(ms, 100.0);  // ~20 ms of work at most between checks (ASan included)
}

TEST(HydraulicErosion, ProgressIsSmooth) {
  Heightmap h = world(129, 5000.0, 1000.0, hills);
  RowRunner rows(1);
  std::vector<float> reports;
  rows.setProgress([&](float f) { reports.push_back(f); });
  auto r = erosion::hydraulic(smallParams(), h, {}, rows);
  ASSERT_TRUE(r);
  ASSERT_GT(reports.size(), 10u);
  float largestJump = 0.0f, prev = 0.0f;
  for (float f : reports) largestJump = std::max(largestJump, f - prev), prev = f;
  EXPECT_LT(largestJump, 0.1f);
  EXPECT_NEAR(reports.back(), 1.0f, 1e-6);
}

TEST(HydraulicErosion, RejectsOutOfRangeParameters) {
  Heightmap h(16, 16);
  RowRunner rows(1);
  HydraulicParams p;
  p.inertia = 1.5;
  auto r = erosion::hydraulic(p, h, {}, rows);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().context().parameter, "inertia");
  p = HydraulicParams{};
  p.erodeSpeed = std::nan("");
  EXPECT_FALSE(erosion::hydraulic(p, h, {}, rows));
}

// The eroded change (out - in) at fine resolution, tent-downsampled by `f`.
Heightmap downsampleChange(const Heightmap& out, const Heightmap& in, int f) {
  Heightmap change = out;
  for (std::size_t i = 0; i < change.sampleCount(); ++i) change.data()[i] -= in.data()[i];
  return f == 1 ? change : fixtures::tentDownsample(change, f);
}

// RMSE(coarse change, downsampled fine change) / RMS(coarse change) for the hills at n and f*(n-1)+1.
double resolutionMismatch(int n, int f, double perKm2) {
  const int m = f * (n - 1) + 1;
  Heightmap c = world(n, 5000.0, 1000.0, hills), fine = world(m, 5000.0, 1000.0, hills);
  const Heightmap c0 = c, f0 = fine;
  RowRunner rows(2);
  HydraulicParams p = smallParams(perKm2);
  EXPECT_TRUE(erosion::hydraulic(p, c, {}, rows));
  EXPECT_TRUE(erosion::hydraulic(p, fine, {}, rows));
  const Heightmap df = downsampleChange(fine, f0, f), dc = downsampleChange(c, c0, 1);
  double se = 0.0, ss = 0.0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double a = dc.at(x, y), b = df.at(x, y);
      se += (a - b) * (a - b);
      ss += a * a;
    }
  const double rel = std::sqrt(se / ss);
  std::printf("resolution %d vs %d->%d: RMSE %.3g m, RMS change %.3g m, ratio %.3f\n", n, m, n,
              std::sqrt(se / (n * n)) * 1000.0, std::sqrt(ss / (n * n)) * 1000.0, rel);
  return rel;
}

TEST(HydraulicErosion, ResolutionIndependent129vs513) {
  EXPECT_LT(resolutionMismatch(129, 4, 2000.0), 0.3);  // measured 0.183 (RMSE 1.57 m, change 8.59 m RMS)
}

// Slow (2049^2): run once by hand with --gtest_also_run_disabled_tests.
TEST(HydraulicErosion, DISABLED_ResolutionIndependent513vs2049) {
  EXPECT_LT(resolutionMismatch(513, 4, 2000.0), 0.3);  // measured 0.162 (RMSE 1.45 m, change 8.95 m RMS)
}

// Brushes at or below a few samples on fine spacings (where one 10 m reference step spans several
// samples): no droplet may dig more than the drop it just made or fill more than it carries, so the map
// stays within the input's range widened by its relief, and the material balances. Before the per-node
// clamp a single-node brush at 3 m spacing lowered a node by (10 / 3)^2 ~ 11x the drop, and pits and
// spikes fed each other up to +-1e20 m.
void expectBoundedForBrushes(std::initializer_list<double> radiiSamples) {
  // Terraced ridges (flats, steps and pits) in world metres, 300 m relief.
  auto badlands = [](double x, double z) {
    const double v = 0.5 + 0.18 * std::sin(x / 37.0) * std::cos(z / 53.0) + 0.12 * std::sin((x + 0.7 * z) / 19.0) +
                     0.05 * std::sin(x / 7.0 + std::cos(z / 9.0));
    const double t = v * 9.0, f = std::floor(t), r = t - f;
    return (f + std::clamp((r - 0.35) / 0.3, 0.0, 1.0)) / 9.0;
  };
  for (double spacing : {3.0, 6.0}) {
    const int n = 129;
    const Heightmap in = world(n, spacing * (n - 1), 300.0, badlands);
    float lo = in.data()[0], hi = lo;
    for (float v : in.data()) lo = std::min(lo, v), hi = std::max(hi, v);
    const float relief = hi - lo;
    for (double radiusSamples : radiiSamples)
      for (double capacity : {1.0, 4.0, 16.0}) {
        Heightmap h = in;
        HydraulicParams p;
        p.dropletsPerKm2 = erosion::dropletsPerKm2FromPerPixel(0.5, h);
        p.radiusMetres = radiusSamples * spacing;
        p.capacity = capacity;
        RowRunner rows(2);
        auto r = erosion::hydraulic(p, h, {}, rows);
        ASSERT_TRUE(r) << r.error().describe();
        float mn = h.data()[0], mx = mn;
        for (float v : h.data()) mn = std::min(mn, v), mx = std::max(mx, v);
        const std::string what = "spacing " + std::to_string(spacing) + " m, radius " + std::to_string(radiusSamples) +
                                 " samples, capacity " + std::to_string(capacity);
        EXPECT_GE(mn, lo - relief) << what;
        EXPECT_LE(mx, hi + relief) << what;
        ASSERT_GT(r->eroded, 0.0) << what;
        EXPECT_NEAR(r->eroded, r->deposited + r->carriedOff + r->suspended, 1e-4 * r->eroded) << what;
        const double cellVolume = h.extent().maxHeightMetres * spacing * spacing;
        const double dv = (heightSum(h) - heightSum(in)) * cellVolume;
        EXPECT_NEAR(dv, r->deposited - r->eroded, 5e-3 * r->eroded) << what;
      }
  }
}

TEST(HydraulicErosion, SmallBrushesStayBounded) { expectBoundedForBrushes({0.25, 0.5, 1.0}); }

// Brushes of 1.5..3 samples: before the turn-back rule (a droplet whose new direction opposes the old does
// not erode on that step) a droplet trapped in a pit rocked between two positions with the same nearest
// node, kept its speed (no friction) and dug the pit deeper each swing: min -1.9..-3.1 at 3 m spacing
// against the bound -0.40.
TEST(HydraulicErosion, SmallBrushesStayBoundedWider) { expectBoundedForBrushes({1.5, 2.0, 3.0}); }

TEST(ErosionEdgeCases, TinyAndNonSquareMaps) {
  for (auto [w, h] : {std::pair{2, 2}, std::pair{2, 50}, std::pair{37, 5}, std::pair{129, 17}}) {
    Heightmap m(w, h, WorldExtent{1000.0, 500.0});
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) m.at(x, y) = float(0.5 + 0.3 * std::sin(0.7 * x) * std::cos(0.4 * y));
    const double before = heightSum(m);
    RowRunner rows(2);
    HydraulicParams p = smallParams(20000.0);
    Heightmap flow(w, h), ero(w, h), dep(w, h);
    auto r = erosion::hydraulic(p, m, HydraulicMaps{&flow, &ero, &dep}, rows);
    ASSERT_TRUE(r) << w << "x" << h;
    EXPECT_TRUE(finiteAll(m) && finiteAll(flow) && finiteAll(ero) && finiteAll(dep)) << w << "x" << h;
    EXPECT_NEAR(r->eroded, r->deposited + r->carriedOff + r->suspended, 1e-4 * r->eroded + 1e-9);
    const double mid = heightSum(m);
    Heightmap talus(w, h);
    ASSERT_TRUE(erosion::thermal(ThermalParams{20.0, 30, 1.0}, m, &talus, rows)) << w << "x" << h;
    EXPECT_TRUE(finiteAll(m) && finiteAll(talus)) << w << "x" << h;
    EXPECT_NEAR(heightSum(m), mid, 1e-5 * std::abs(before));
  }
  Heightmap m(16, 16), wrong(8, 8);
  RowRunner rows(1);
  EXPECT_FALSE(erosion::hydraulic(HydraulicParams{}, m, HydraulicMaps{&wrong, nullptr, nullptr}, rows));
  EXPECT_FALSE(erosion::thermal(ThermalParams{}, m, &wrong, rows));
}

// ---- thermal --------------------------------------------------------------------------------------------

double maxSlope(const Heightmap& h) {
  const double s = h.spacingMetres(), Hm = h.extent().maxHeightMetres;
  double m = 0.0;
  for (int y = 0; y < h.height(); ++y)
    for (int x = 0; x < h.width(); ++x)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int X = x + dx, Y = y + dy;
          if ((dx == 0 && dy == 0) || X < 0 || Y < 0 || X >= h.width() || Y >= h.height()) continue;
          const double dist = s * std::sqrt(double(dx * dx + dy * dy));
          m = std::max(m, (double(h.at(x, y)) - double(h.at(X, Y))) * Hm / dist);
        }
  return m;
}

Heightmap spike() {  // a 60 degree cone on flat ground: 1 km wide map, 800 m max height
  return world(65, 1000.0, 800.0, [](double x, double z) {
    return std::max(0.0, 600.0 - std::hypot(x - 500.0, z - 500.0) * std::tan(60.0 * kPi / 180.0)) / 800.0;
  });
}

TEST(ThermalErosion, NoSlopeAboveTalusAfterEnoughIterations) {
  Heightmap h = spike();
  ASSERT_GT(maxSlope(h), 1.6);
  RowRunner rows(2);
  // Material moves about a sample per iteration: the 600 m cone needs ~1000 at 15.6 m spacing (measured:
  // max slope 0.628 after 400, 0.580 after 1000, tan 30 = 0.577).
  auto r = erosion::thermal(ThermalParams{30.0, 1000, 1.0}, h, nullptr, rows);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_LT(maxSlope(h), std::tan(30.0 * kPi / 180.0) * 1.01);
  EXPECT_GT(r->moved, 0.0);
}

TEST(ThermalErosion, ConservesMass) {
  Heightmap h = spike();
  const double before = heightSum(h);
  Heightmap talus(65, 65);
  RowRunner rows(2);
  auto r = erosion::thermal(ThermalParams{30.0, 100, 0.5}, h, &talus, rows);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_NEAR(heightSum(h), before, 1e-5 * before);
  // The talus mask marks where material came to rest: the foot of the cone, not its top.
  EXPECT_EQ(talus.at(32, 32), 0.0f);
  float mx = 0.0f;
  for (float v : talus.data()) mx = std::max(mx, v);
  EXPECT_EQ(mx, 1.0f);
}

TEST(ThermalErosion, GentleSlopesAreUnchanged) {
  Heightmap h = world(65, 1000.0, 800.0, [](double x, double z) { return (0.3 * x + 0.2 * z) / 800.0; });
  const Heightmap in = h;
  RowRunner rows(2);
  ASSERT_TRUE(erosion::thermal(ThermalParams{30.0, 20, 1.0}, h, nullptr, rows));
  EXPECT_TRUE(h == in);
}

TEST(ThermalErosion, BitIdenticalForAnyThreadCount) {
  const Heightmap in = world(257, 2000.0, 2000.0, hills);
  Heightmap ref, refTalus;
  for (int threads : {1, 2, 8}) {
    Heightmap h = in, talus(257, 257);
    RowRunner rows(threads);
    ASSERT_TRUE(erosion::thermal(ThermalParams{20.0, 10, 0.5}, h, &talus, rows));
    if (threads == 1) {
      ref = h, refTalus = talus;
      continue;
    }
    EXPECT_TRUE(h == ref) << threads << " threads";
    EXPECT_TRUE(talus == refTalus) << threads << " threads";
  }
  EXPECT_FALSE(ref == in);
}

TEST(ThermalErosion, NonFiniteCellsAreWalls) {
  Heightmap h = spike();
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  h.at(30, 32) = nan;
  h.at(34, 32) = inf;
  h.at(32, 36) = -inf;
  RowRunner rows(2);
  auto r = erosion::thermal(ThermalParams{30.0, 50, 0.5}, h, nullptr, rows);
  ASSERT_TRUE(r);
  int bad = 0;
  for (float v : h.data()) bad += std::isfinite(v) ? 0 : 1;
  EXPECT_EQ(bad, 3);
  EXPECT_TRUE(std::isnan(h.at(30, 32)));
  EXPECT_EQ(h.at(34, 32), inf);
  EXPECT_EQ(h.at(32, 36), -inf);
  EXPECT_TRUE(std::isfinite(r->moved));
}

TEST(ThermalErosion, CancelReturnsPromptly) {
  Heightmap h = world(257, 2000.0, 2000.0, hills);
  CancelToken token;
  RowRunner rows(2, &token);
  std::atomic<long long> cancelAt{0};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    cancelAt = std::chrono::steady_clock::now().time_since_epoch().count();
    token.cancel();
  });
  auto r = erosion::thermal(ThermalParams{10.0, 10000, 0.5}, h, nullptr, rows);
  const long long end = std::chrono::steady_clock::now().time_since_epoch().count();
  canceller.join();
  ASSERT_FALSE(r);
  EXPECT_TRUE(r.error().isCancelled());
  EXPECT_LT(double(end - cancelAt.load()) * 1e-6, 100.0);
}

}  // namespace
}  // namespace orogen
