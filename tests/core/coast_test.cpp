// Sea level in the terrain settings and the `coast` mask node.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/document.hpp"
#include "core/evaluator.hpp"

namespace orogen {
namespace {

// A plane rising east from 0 to 1000 m over 1280 m (129 samples, 10 m apart): the shoreline of a sea at
// `sea` metres is the line x = sea * 1.28 m.
Document rampWithCoast(double sea, const char* side = "both") {
  Document d;
  d.terrain.width = d.terrain.height = 129;
  d.terrain.sizeMetres = 1280.0;
  d.terrain.maxHeightMetres = 1000.0;
  d.terrain.hasSea = true;
  d.terrain.seaLevelMetres = sea;
  EXPECT_TRUE(d.addNode("linear-gradient"));
  EXPECT_TRUE(d.addNode("coast"));
  EXPECT_TRUE(d.nodes[1].params.set("band", 200.0));
  EXPECT_TRUE(d.nodes[1].params.setFromText("side", side));
  return d;
}

double smoothFalloff(double d, double band) {
  const double t = std::clamp(d / band, 0.0, 1.0);
  return 1.0 - t * t * (3.0 - 2.0 * t);
}

TEST(Coast, MaskFallsOffWithTheDistanceToTheShoreInMetres) {
  for (double sea : {400.0, 437.5}) {
    auto r = evaluate(rampWithCoast(sea));
    ASSERT_TRUE(r) << r.error().describe();
    const Heightmap& m = *r->heightmap;
    const double shore = sea * 1.28;
    // Distances are exact to within one sample spacing (10 m): the shoreline's crossing is found on each
    // sample pair, but its offset along the pair adds to the distance in quadrature.
    for (int y : {0, 64, 128})
      for (int x = 0; x < 129; ++x) {
        const double d = std::abs(x * 10.0 - shore);
        const double v = m.at(x, y);
        ASSERT_LE(v, smoothFalloff(d - 10.0, 200.0) + 1e-6) << "x " << x << " sea " << sea;
        ASSERT_GE(v, smoothFalloff(d + 10.0, 200.0) - 1e-6) << "x " << x << " sea " << sea;
      }
    // The samples either side of the shore are as far from it as their crossing says.
    const int wet = int(std::floor(shore / 10.0));
    EXPECT_NEAR(m.at(wet, 64), smoothFalloff(shore - wet * 10.0, 200.0), 1e-5);
    EXPECT_NEAR(m.at(wet + 1, 64), smoothFalloff((wet + 1) * 10.0 - shore, 200.0), 1e-5);
    EXPECT_FLOAT_EQ(m.at(0, 0), 0.0f);  // 512 m from the shore
  }
}

// A round island (a cone): the transform equals the brute-force minimum over every seed of
// |q - p|^2 + seed(p), the seed being the squared offset of the shore crossing on p's own sample pairs.
TEST(Coast, DistanceTransformMatchesBruteForceOnARoundShore) {
  Document d;
  d.terrain.width = d.terrain.height = 49;
  d.terrain.sizeMetres = 480.0;
  d.terrain.maxHeightMetres = 100.0;
  d.terrain.hasSea = true;
  d.terrain.seaLevelMetres = 37.0;
  ASSERT_TRUE(d.addNode("radial"));
  ASSERT_TRUE(d.nodes[0].params.setFromText("profile", "cone"));
  ASSERT_TRUE(d.nodes[0].params.set("radius", 200.0));
  ASSERT_TRUE(d.addNode("coast"));
  ASSERT_TRUE(d.nodes[1].params.set("band", 150.0));
  EvalOptions o;
  o.outputs = {PortRef::parse("radial")};
  auto r = evaluate(d, o);
  ASSERT_TRUE(r) << r.error().describe();
  const Heightmap& h = *r->outputs[0];
  const int n = 49;
  const double sea = 0.37;
  std::vector<double> seed(std::size_t(n * n), 1e30);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double a = h.at(x, y) - sea;
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= n || ny[k] >= n) continue;
        const double b = h.at(nx[k], ny[k]) - sea;
        if ((a < 0.0) == (b < 0.0)) continue;
        const double t = std::clamp(a / (a - b), 0.0, 1.0);
        seed[std::size_t(y * n + x)] = std::min(seed[std::size_t(y * n + x)], t * t);
      }
    }
  int shoreSamples = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      double best = 1e30;
      for (int py = 0; py < n; ++py)
        for (int px = 0; px < n; ++px)
          best = std::min(best, double((x - px) * (x - px) + (y - py) * (y - py)) + seed[std::size_t(py * n + px)]);
      const double want = smoothFalloff(std::sqrt(best) * 10.0, 150.0);
      ASSERT_NEAR(r->heightmap->at(x, y), want, 1e-5) << x << "," << y;
      shoreSamples += seed[std::size_t(y * n + x)] < 1e30 ? 1 : 0;
    }
  EXPECT_GT(shoreSamples, 40);
}

TEST(Coast, SideKeepsOnlyLandOrSea) {
  auto land = evaluate(rampWithCoast(400.0, "land"));
  auto sea = evaluate(rampWithCoast(400.0, "sea"));
  ASSERT_TRUE(land && sea);
  for (int x = 0; x < 129; ++x) {
    const bool wet = x * 10.0 < 512.0;
    if (wet) EXPECT_EQ(land->heightmap->at(x, 64), 0.0f) << x;
    else EXPECT_EQ(sea->heightmap->at(x, 64), 0.0f) << x;
  }
  EXPECT_GT(land->heightmap->at(52, 64), 0.9f);
  EXPECT_GT(sea->heightmap->at(50, 64), 0.9f);
}

TEST(Coast, WithoutASeaTheErrorSaysHowToSetOne) {
  Document d = rampWithCoast(400.0);
  d.terrain.hasSea = false;
  auto r = evaluate(d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().describe().find("sea level"), std::string::npos) << r.error().describe();
  EXPECT_NE(r.error().describe().find("coast"), std::string::npos) << r.error().describe();
}

TEST(Coast, MovingTheSeaReRunsOnlyTheNodesThatReadIt) {
  EvalCache cache;
  EvalOptions o;
  o.cache = &cache;
  Document d = rampWithCoast(400.0);
  ASSERT_TRUE(evaluate(d, o));
  d.terrain.seaLevelMetres = 500.0;
  auto r = evaluate(d, o);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->timings.size(), 2u);
  EXPECT_TRUE(r->timings[0].cached) << "the ramp does not read the sea";
  EXPECT_FALSE(r->timings[1].cached) << "the coast does";
  EXPECT_GT(r->heightmap->at(64, 64), 0.9f);  // the new shore at 640 m
}

TEST(Coast, BitIdenticalForOneTwoEightThreads) {
  Document d = rampWithCoast(437.5);
  ASSERT_TRUE(d.nodes[0].params.set("direction", 33.0));  // an oblique shore
  Heightmap ref;
  for (int threads : {1, 2, 8}) {
    EvalOptions o;
    o.threads = threads;
    auto r = evaluate(d, o);
    ASSERT_TRUE(r);
    if (threads == 1) ref = *r->heightmap;
    else EXPECT_TRUE(*r->heightmap == ref) << threads;
  }
}

TEST(SeaLevel, OutOfRangeIsRejectedWithTheRange) {
  TerrainSettings t;
  t.hasSea = true;
  t.seaLevelMetres = 2.0e5;
  auto st = t.validate();
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("-100000 and 100000"), std::string::npos) << st.error().message();
  t.seaLevelMetres = std::nan("");
  EXPECT_FALSE(t.validate());
  t.hasSea = false;  // no sea: the level is not used
  EXPECT_TRUE(t.validate());
}

}  // namespace
}  // namespace orogen
