// Stream power as a landscape tool (issue 28): uplift following a map, the "how far" amount, the coarse
// evolution grid, channel width. Small grids: this also runs under ASan+UBSan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/erosion/multiscale.hpp"
#include "core/erosion/stream_power.hpp"
#include "terrain_fixtures.hpp"

namespace orogen::erosion {
namespace {

// Pearson correlation of two maps' samples.
double correlation(const Heightmap& a, const Heightmap& b) {
  double ma = 0, mb = 0;
  const std::size_t n = a.sampleCount();
  for (std::size_t i = 0; i < n; ++i) ma += a.data()[i], mb += b.data()[i];
  ma /= double(n), mb /= double(n);
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double da = a.data()[i] - ma, db = b.data()[i] - mb;
    sab += da * db, saa += da * da, sbb += db * db;
  }
  return sab / std::sqrt(saa * sbb);
}

StreamPowerParams landscape() {
  StreamPowerParams p;
  p.upliftMetresPerYear = 1e-3;
  p.erodibility = 5e-5;
  p.diffusivity = 0.01;
  p.timeStepYears = 2e4;
  p.channelAreaM2 = 2e4;
  return p;
}

TEST(StreamPowerLandscape, UpliftFollowsTheMap) {
  // A flat plain with an uplift map of one disc: rock rises in the disc only.
  Heightmap h(65, 65, {6400.0, 2000.0});
  for (float& v : h.data()) v = 0.01f;
  Heightmap disc(65, 65, h.extent());
  for (int y = 0; y < 65; ++y)
    for (int x = 0; x < 65; ++x) disc.at(x, y) = std::hypot(x - 32, y - 32) < 12 ? 1.0f : 0.0f;
  StreamPowerParams p = landscape();
  p.upliftFollows = 1.0;
  p.durationYears = 2e5;
  RowRunner rows(2);
  auto r = streamPower(p, h, {}, rows, &disc);
  ASSERT_TRUE(r) << r.error().message();
  EXPECT_GT(h.at(32, 32) * 2000.0f, 20.0f + 100.0f) << "the disc rose (200 m of uplift, less erosion)";
  EXPECT_NEAR(h.at(5, 5) * 2000.0f, 20.0f, 0.5f) << "outside the disc nothing rose";
  // Half-way: half the uplift everywhere plus half in the disc.
  Heightmap h2(65, 65, h.extent());
  for (float& v : h2.data()) v = 0.01f;
  p.upliftFollows = 0.5;
  ASSERT_TRUE(streamPower(p, h2, {}, rows, &disc));
  EXPECT_GT(h2.at(5, 5) * 2000.0f, 20.0f + 20.0f) << "uniform half of the uplift reaches the plain";
}

TEST(StreamPowerLandscape, AmountRunsAShareOfTheResponseTime) {
  const WorldExtent e{8000.0, 1500.0};
  const Heightmap input = fixtures::noiseTerrain(97, 3, 3.0, 6, e);
  StreamPowerParams p = landscape();
  p.upliftFollows = 1.0;
  RowRunner rows(2);
  const auto run = [&](double amount, StreamPowerReport* rep = nullptr) {
    StreamPowerParams q = p;
    q.amount = amount;
    Heightmap h = input;
    auto r = streamPower(q, h, {}, rows);
    EXPECT_TRUE(r);
    if (rep && r) *rep = *r;
    return h;
  };
  StreamPowerReport weak, strong;
  const Heightmap a = run(0.2, &weak), b = run(2.0, &strong);
  EXPECT_GT(weak.responseTimeYears, 1e4);
  EXPECT_TRUE(std::isfinite(weak.responseTimeYears));
  EXPECT_DOUBLE_EQ(weak.responseTimeYears, strong.responseTimeYears) << "a property of the input";
  EXPECT_NEAR(weak.years, 0.2 * weak.responseTimeYears, 1e-6 * weak.years);
  EXPECT_GE(weak.steps, kMinAmountSteps);
  EXPECT_LE(strong.steps, kMaxAmountSteps);
  EXPECT_GT(strong.maxErosionMetres, weak.maxErosionMetres);
  // A weathered landscape is the input's; a long run departs further from it.
  EXPECT_GT(correlation(a, input), 0.85);
  EXPECT_LT(correlation(b, input), correlation(a, input));
}

TEST(StreamPowerLandscape, FilesWithoutTheNewParametersKeepTheOldBehaviour) {
  // StreamPowerParams{} (what a file without the new keys means) runs for `duration` on the map's own grid:
  // the report says so.
  const Heightmap input = fixtures::noiseTerrain(65, 2, 3.0, 5);
  Heightmap h = input;
  StreamPowerParams p;
  p.durationYears = 1e5;
  RowRunner rows(1);
  auto r = streamPower(p, h, {}, rows);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->steps, 5);
  EXPECT_EQ(r->evolutionWidth, 65);
  EXPECT_EQ(r->responseTimeYears, 0.0);
}

TEST(StreamPowerLandscape, NoStepsLeaveTheMapAloneOnAnEvolutionGrid) {
  // amount 0 and duration 0: nothing runs, not even the full-resolution finish.
  const Heightmap input = fixtures::noiseTerrain(129, 4, 3.0, 6);
  Heightmap h = input;
  StreamPowerParams p = landscape();
  p.evolutionGrid = 65;
  p.criticalSlopeDegrees = 40.0;
  p.upliftFollows = 1.0;
  p.durationYears = 0.0;
  RowRunner rows(2);
  auto r = streamPower(p, h, {}, rows);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->steps, 0);
  EXPECT_TRUE(h == input);
}

TEST(Multiscale, APlaneGoesDownAndUpUnchanged) {
  const int w = 257, hh = 193;
  std::vector<double> fine(std::size_t(w) * hh);
  for (int y = 0; y < hh; ++y)
    for (int x = 0; x < w; ++x) fine[std::size_t(y) * w + x] = 3.0 * x - 2.0 * y + 7.0;
  const GridSize g = evolutionGridSize(w, hh, 65);
  EXPECT_EQ(g.width, 65);
  EXPECT_EQ(g.height, 49);
  // A narrow map keeps its own grid (its coarse short side would be 2 samples), as does one at most as big.
  EXPECT_EQ(evolutionGridSize(7, 1000, 257).width, 7);
  EXPECT_EQ(evolutionGridSize(200, 150, 257).width, 200);
  std::vector<double> coarse(std::size_t(g.width) * g.height);
  RowRunner rows(2);
  downsampleGrid(fine, w, hh, coarse, g, rows);
  // Interior coarse samples are tent means of a plane: the plane itself. (Edges are one-sided means.)
  for (int y = 1; y < g.height - 1; ++y)
    for (int x = 1; x < g.width - 1; ++x)
      ASSERT_NEAR(coarse[std::size_t(y) * g.width + x], 3.0 * 4 * x - 2.0 * 4 * y + 7.0, 1e-9) << x << "," << y;
  // Up: Catmull-Rom reproduces a plane exactly away from the clamped edges.
  std::vector<double> up(fine.size(), 0.0), plane(coarse.size());
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) plane[std::size_t(y) * g.width + x] = 3.0 * 4 * x - 2.0 * 4 * y;
  addUpsampledGrid(plane, g, up, w, hh, rows);
  for (int y = 8; y < hh - 8; ++y)
    for (int x = 8; x < w - 8; ++x) ASSERT_NEAR(up[std::size_t(y) * w + x], 3.0 * x - 2.0 * y, 1e-9);
  // Corners land on corners.
  EXPECT_NEAR(up[0], 0.0, 1e-12);
  EXPECT_NEAR(up[fine.size() - 1], 3.0 * 256 - 2.0 * 192, 1e-9);
}

TEST(StreamPowerLandscape, AnEvolutionGridMakesPreviewAndFinalAgree) {
  // The same world at 129² and 513² evolved on one 65² grid: the 513² result downsampled to 129² is close to
  // the 129² result (the detail steps differ); on their own grids the two differ far more.
  const WorldExtent e{6000.0, 1200.0};
  StreamPowerParams p = landscape();
  p.amount = 0.5;
  p.upliftFollows = 1.0;
  p.criticalSlopeDegrees = 0.0;
  RowRunner rows(2);
  const auto run = [&](int size, int grid) {
    Heightmap h = fixtures::noiseTerrain(size, 5, 3.0, 4, e);
    StreamPowerParams q = p;
    q.evolutionGrid = grid;
    auto r = streamPower(q, h, {}, rows);
    EXPECT_TRUE(r);
    return h;
  };
  const auto rmse = [](const Heightmap& a, const Heightmap& b) {
    double s = 0, lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < a.sampleCount(); ++i) {
      s += double(a.data()[i] - b.data()[i]) * double(a.data()[i] - b.data()[i]);
      lo = std::min(lo, double(a.data()[i])), hi = std::max(hi, double(a.data()[i]));
    }
    return std::sqrt(s / double(a.sampleCount())) / (hi - lo);
  };
  const Heightmap coarse = run(129, 65), fine = fixtures::tentDownsample(run(513, 65), 4);
  const double shared = rmse(coarse, fine);
  EXPECT_LT(shared, 0.03) << "RMSE as a share of relief";
  const Heightmap own = fixtures::tentDownsample(run(513, 0), 4);
  EXPECT_LT(shared, rmse(run(129, 0), own));
}

TEST(StreamPowerLandscape, ChannelsWidenAsTheSquareRootOfTheirArea) {
  // A long valley: a tilted V draining south to north, so drainage grows down the valley. With a channel
  // width the floor (the cells within 0.5 m of the channel's height) is about W1 sqrt(A / 1 km²) wide.
  const int w = 129, hh = 257;
  const WorldExtent e{1280.0, 1000.0};  // 10 m cells
  Heightmap h(w, hh, e);
  for (int y = 0; y < hh; ++y)
    for (int x = 0; x < w; ++x) h.at(x, y) = float((0.05 + 0.3 * y / (hh - 1.0) + 0.004 * std::abs(x - 64)) * 1.0);
  StreamPowerParams p;
  p.upliftMetresPerYear = 0.0;
  p.erodibility = 1e-4;
  p.diffusivity = 0.0;
  p.durationYears = 4e4;
  p.timeStepYears = 2e4;
  p.channelAreaM2 = 1e4;
  p.channelWidthMetres = 60.0;
  RowRunner rows(2);
  Heightmap flow(w, hh, e);
  ASSERT_TRUE(streamPower(p, h, {&flow, nullptr}, rows));
  // The channel of row y (its lowest interior cell) and its drainage area (the flow port inverted:
  // A = 1 ha x 10^(4 v)).
  const auto channel = [&](int y) {
    int best = 1;
    for (int x = 1; x < w - 1; ++x)
      if (h.at(x, y) < h.at(best, y)) best = x;
    return best;
  };
  const auto floorWidth = [&](int y) {
    const float lo = h.at(channel(y), y);
    int n = 0;
    for (int x = 1; x < w - 1; ++x) n += (h.at(x, y) - lo) * 1000.0f < 0.5f;
    return double(n) * 10.0;
  };
  const auto expected = [&](int y) {
    const double area = 1e4 * std::pow(10.0, 4.0 * double(flow.at(channel(y), y)));
    return 60.0 * std::sqrt(area / 1e6);
  };
  for (int y : {40, 120}) EXPECT_NEAR(floorWidth(y), expected(y), 25.0) << "row " << y;
  EXPECT_GT(floorWidth(40), floorWidth(120) * 1.2);
  EXPECT_GT(floorWidth(40), 30.0) << "several cells";
}

// Base-level edges hold the map's edge cells at their heights while the land inside erodes (every edge cell
// an outlet). Open edges evolve the land with a mirrored band around it: the edge cells change as the cells
// beside them do, and the rim is as rough as the inside (the comb of short gullies at base-level edges is gone).
TEST(StreamPowerLandscape, OpenEdgesLetTheEdgesEvolve) {
  const Heightmap input = fixtures::noiseTerrain(129, 4, 3.0, 6);
  struct Rim {
    double edgeOverNext;  // mean |change| of the edge cells / of the cells 1-3 samples in
    double rimCurvature;  // mean |Laplacian| 1-6 samples in / from 20 samples in
  };
  const auto run = [&](bool open) {
    Heightmap h = input;
    StreamPowerParams p = landscape();  // as eroded-alps, on a grid of half the map's
    p.upliftFollows = 1.0;
    p.amount = 0.3;
    p.evolutionGrid = 65;
    p.criticalSlopeDegrees = 40.0;
    p.randomRouting = true;
    p.channelWidthMetres = 150.0;
    p.deposition = 1.0;
    p.openEdges = open;
    RowRunner rows(2);
    auto r = streamPower(p, h, {}, rows);
    EXPECT_TRUE(r) << r.error().message();
    double edge = 0.0, next = 0.0, rim = 0.0, inside = 0.0;
    int ne = 0, nn = 0, nr = 0, ni = 0;
    for (int y = 0; y < 129; ++y)
      for (int x = 0; x < 129; ++x) {
        const int d = std::min({x, y, 128 - x, 128 - y});
        const double change = std::abs(double(input.at(x, y) - h.at(x, y)));
        if (d == 0) edge += change, ++ne;
        else if (d <= 3) next += change, ++nn;
        if (d == 0) continue;
        const double lap = std::abs(double(h.at(x - 1, y) + h.at(x + 1, y) + h.at(x, y - 1) + h.at(x, y + 1) - 4.0f * h.at(x, y)));
        if (d <= 6) rim += lap, ++nr;
        else if (d >= 20) inside += lap, ++ni;
      }
    return Rim{(edge / ne) / (next / nn), (rim / nr) / (inside / ni)};
  };
  const Rim base = run(false), open = run(true);
  std::printf("edge change / next: base-level %.2f, open %.2f; rim curvature / inside: base-level %.2f, open %.2f\n",
              base.edgeOverNext, open.edgeOverNext, base.rimCurvature, open.rimCurvature);
  EXPECT_LT(base.edgeOverNext, 0.3) << "base-level edges stay put";
  EXPECT_GT(open.edgeOverNext, 0.6) << "open edges evolve with the land beside them";
  EXPECT_LT(open.rimCurvature, 1.2);
}

}  // namespace
}  // namespace orogen::erosion
