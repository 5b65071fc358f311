// The heightmap core's algorithms (issue 3): Perlin, fBm, ridged, inverse ridged, diamond-square,
// midpoint displacement and terracing. Value ranges, known properties, determinism, seeds, resolution and
// SIMD-target independence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <set>

#include "core/evaluator.hpp"
#include "core/hash.hpp"
#include "core/noise/fractal.hpp"
#include "core/noise/subdivision.hpp"
#include "core/parallel.hpp"
#include "test_util.hpp"

namespace orogen {
namespace {

using testutil::eval;
using testutil::minMax;
using testutil::oneNode;

TEST(Perlin, ScalarNoiseInRangeAndZeroAtLattice) {
  float lo = 1.0f, hi = -1.0f;
  for (int i = 0; i < 20000; ++i) {
    const double x = -50.0 + 0.0137 * i, y = 3.0 + 0.0071 * i;
    const float n = noise::perlin(x, y, 7u);
    ASSERT_GE(n, -1.0f);
    ASSERT_LE(n, 1.0f);
    lo = std::min(lo, n);
    hi = std::max(hi, n);
  }
  EXPECT_LT(lo, -0.5f) << "noise should use most of its range";
  EXPECT_GT(hi, 0.5f);
  for (int y = -3; y <= 3; ++y)
    for (int x = -3; x <= 3; ++x) EXPECT_EQ(noise::perlin(x, y, 99u), 0.0f);
  EXPECT_NE(noise::perlin(0.3, 0.7, 1u), noise::perlin(0.3, 0.7, 2u));
}

// 65 x 65 over 640 m: 10 m spacing; 12.5 cells per km puts a lattice line every 8 samples.
Document latticeDoc(std::string_view type, std::vector<std::string> extra = {}) {
  std::vector<std::string> s = {"frequency=12.5", "amplitude=1", "elevation=0"};
  s.insert(s.end(), extra.begin(), extra.end());
  return oneNode(type, 65, 65, s, 640.0);
}

TEST(Perlin, NodeIsZeroAtLatticePointsBeforeOffsetAndAmplitude) {
  const Heightmap m = eval(latticeDoc("perlin"));
  int nonZero = 0;
  for (int y = 0; y < 65; ++y)
    for (int x = 0; x < 65; ++x) {
      if (x % 8 == 0 && y % 8 == 0)
        EXPECT_EQ(m.at(x, y), 0.0f) << x << "," << y;
      else
        nonZero += m.at(x, y) != 0.0f;
    }
  EXPECT_GT(nonZero, 3000);
  auto [mn, mx] = minMax(m);
  EXPECT_GE(mn, -1.0f);
  EXPECT_LE(mx, 1.0f);
  // Elevation and amplitude map the same field linearly.
  const Heightmap m2 = eval(latticeDoc("perlin", {"amplitude=0.25", "elevation=0.5"}));
  EXPECT_EQ(m2.at(8, 8), 0.5f);
  EXPECT_NEAR(m2.at(3, 5), 0.5f + 0.25f * m.at(3, 5), 1e-6);
}

TEST(Fbm, OneOctaveEqualsPerlin) {
  const Heightmap p = eval(oneNode("perlin", 97, 61, {"frequency=1.7", "seed=5", "offset_x=-1234.5"}));
  const Heightmap f =
      eval(oneNode("fbm", 97, 61, {"octaves=1", "frequency=1.7", "seed=5", "offset_x=-1234.5"}));
  EXPECT_EQ(p, f);
}

TEST(Fbm, RangeAndMoreOctavesAddDetail) {
  for (int oct : {1, 4, 16}) {
    const Heightmap m = eval(oneNode("fbm", 80, 80, {"octaves=" + std::to_string(oct), "amplitude=0.5",
                                                     "elevation=0.5", "frequency=2"}));
    auto [mn, mx] = minMax(m);
    EXPECT_GE(mn, 0.0f) << oct;
    EXPECT_LE(mx, 1.0f) << oct;
    EXPECT_GT(mx - mn, 0.2f) << oct;
  }
  // Octaves beyond the first change the result.
  EXPECT_NE(eval(oneNode("fbm", 40, 40, {"octaves=2"})), eval(oneNode("fbm", 40, 40, {"octaves=3"})));
}

TEST(Ridged, NonNegativeAndBounded) {
  for (const char* type : {"ridged", "inverse-ridged"}) {
    const Heightmap m = eval(oneNode(type, 90, 70, {"elevation=0", "amplitude=1", "frequency=3"}));
    auto [mn, mx] = minMax(m);
    EXPECT_GE(mn, 0.0f) << type;
    EXPECT_LE(mx, 1.0f) << type;
    EXPECT_GT(mx - mn, 0.1f) << type;
  }
}

TEST(Ridged, InverseIsRidgedUpsideDown) {
  const Heightmap r = eval(oneNode("ridged", 50, 50, {"seed=3", "octaves=6"}));
  const Heightmap i = eval(oneNode("inverse-ridged", 50, 50, {"seed=3", "octaves=6"}));
  for (std::size_t k = 0; k < r.sampleCount(); ++k) EXPECT_NEAR(r.data()[k] + i.data()[k], 1.0f, 1e-5);
}

TEST(Ridged, SharpnessAndOffsetMatter) {
  const Heightmap a = eval(oneNode("ridged", 40, 40));
  EXPECT_NE(a, eval(oneNode("ridged", 40, 40, {"sharpness=5"})));
  EXPECT_NE(a, eval(oneNode("ridged", 40, 40, {"offset=0.8"})));
}

TEST(DiamondSquare, KeepsItsCornerSeeds) {
  for (bool diamond : {true, false}) {
    noise::SubdivisionSettings s;
    s.diamondSquare = diamond;
    s.roughness = 0.6;
    s.seed = 1234;
    const int n = 65;
    std::vector<float> g(std::size_t(n * n));
    RowRunner rows(2);
    ASSERT_TRUE(noise::subdivide(s, n, g.data(), rows));
    const std::uint32_t L = noise::kReferenceLattice;
    EXPECT_EQ(g[0], noise::latticeRandom(0, 0, 1234));
    EXPECT_EQ(g[std::size_t(n - 1)], noise::latticeRandom(L, 0, 1234));
    EXPECT_EQ(g[std::size_t((n - 1) * n)], noise::latticeRandom(0, L, 1234));
    EXPECT_EQ(g[std::size_t(n * n - 1)], noise::latticeRandom(L, L, 1234));
    const double bound = noise::subdivisionBound(0.6);
    for (float v : g) ASSERT_LE(std::abs(v), bound + 1e-4);
    // The range is the grid's min and max.
    noise::SubdivisionRange r;
    ASSERT_TRUE(noise::subdivisionRange(g.data(), n, n, n, rows, r));
    EXPECT_EQ(r.lo, *std::min_element(g.begin(), g.end()));
    EXPECT_EQ(r.hi, *std::max_element(g.begin(), g.end()));
  }
  // Through the node: the corners keep their seeds' order, mapped linearly with the rest of the map.
  Document d = oneNode("diamond-square", 33, 33, {"amplitude=1", "elevation=0", "roughness=0.5"});
  const Heightmap m = eval(d);
  const std::uint64_t seed = mixSeed(d.terrain.seed, 0);
  const float c00 = noise::latticeRandom(0, 0, seed), c11 = noise::latticeRandom(16384, 16384, seed);
  EXPECT_EQ(m.at(0, 0) < m.at(32, 32), c00 < c11);
}

// Amplitude is the swing the user gets: the map spans elevation -/+ amplitude, for any size (2^n+1 or
// cropped), seed, roughness and algorithm. (The old scaling divided by the worst-case bound: a fifth to a
// half of this swing, e.g. about 0.7 x amplitude instead of 2 x amplitude at roughness 0.55.)
TEST(DiamondSquare, SwingMatchesAmplitude) {
  struct Size {
    int w, h;
  };
  for (const char* type : {"diamond-square", "midpoint"})
    for (Size size : {Size{65, 65}, Size{257, 257}, Size{300, 180}, Size{1025, 1025}})
      for (std::uint32_t seed : {1u, 2u, 77u})
        for (const char* rough : {"0.3", "0.55", "0.9"}) {
          Document d = oneNode(type, size.w, size.h,
                               {std::string("roughness=") + rough, "amplitude=0.3", "elevation=0.4"});
          d.terrain.seed = seed;
          const Heightmap m = eval(d);
          auto [mn, mx] = minMax(m);
          const std::string what = std::string(type) + " " + std::to_string(size.w) + "x" +
                                   std::to_string(size.h) + " seed " + std::to_string(seed) + " roughness " +
                                   rough;
          EXPECT_NEAR(mx - mn, 0.6, 1e-4) << what;
          EXPECT_NEAR(mn, 0.1, 1e-4) << what;
          EXPECT_NEAR(mx, 0.7, 1e-4) << what;
        }
  // Amplitude scales the swing linearly, elevation shifts it.
  const Heightmap a = eval(oneNode("diamond-square", 129, 129, {"amplitude=1", "elevation=0"}));
  const Heightmap b = eval(oneNode("diamond-square", 129, 129, {"amplitude=0.25", "elevation=0.5"}));
  for (std::size_t i = 0; i < a.sampleCount(); ++i) ASSERT_NEAR(b.data()[i], 0.5f + 0.25f * a.data()[i], 1e-6);
  auto [mn, mx] = minMax(a);
  EXPECT_NEAR(mn, -1.0f, 1e-5);
  EXPECT_NEAR(mx, 1.0f, 1e-5);
}

// Fits b = s * a + t from the two extremes of a and returns the largest deviation from it.
double affineMisfit(const std::vector<float>& a, const std::vector<float>& b) {
  const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
  const std::size_t il = std::size_t(lo - a.begin()), ih = std::size_t(hi - a.begin());
  const double s = (double(b[ih]) - double(b[il])) / (double(*hi) - double(*lo));
  const double t = double(b[il]) - s * double(*lo);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(s * double(a[i]) + t - double(b[i])));
  return worst;
}

TEST(DiamondSquare, RangeRoughnessAndAnySize) {
  for (const char* type : {"diamond-square", "midpoint"}) {
    const Heightmap smooth = eval(oneNode(type, 129, 129, {"roughness=0.2"}));
    const Heightmap rough = eval(oneNode(type, 129, 129, {"roughness=0.8"}));
    for (const Heightmap* m : {&smooth, &rough}) {
      auto [mn, mx] = minMax(*m);
      EXPECT_GE(mn, -1e-6f) << type;
      EXPECT_LE(mx, 1.0f + 1e-6f) << type;
    }
    // Roughness: neighbouring samples differ more (at the same swing).
    const auto meanStep = [](const Heightmap& m) {
      double s = 0;
      for (int y = 0; y < m.height(); ++y)
        for (int x = 1; x < m.width(); ++x) s += std::abs(m.at(x, y) - m.at(x - 1, y));
      return s / double(m.sampleCount());
    };
    EXPECT_GT(meanStep(rough), 3.0 * meanStep(smooth)) << type;
    // A non-2^n+1, non-square size is the top-left crop of the next 2^n+1 grid (scaled to its own range).
    const Heightmap crop = eval(oneNode(type, 100, 60, {"roughness=0.8"}));
    ASSERT_EQ(crop.width(), 100);
    ASSERT_EQ(crop.height(), 60);
    std::vector<float> full, part;
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 100; ++x) {
        full.push_back(rough.at(x, y));
        part.push_back(crop.at(x, y));
      }
    EXPECT_LT(affineMisfit(full, part), 1e-5) << type;
  }
}

TEST(DiamondSquare, TileableEdgesMatch) {
  for (const char* type : {"diamond-square", "midpoint"}) {
    const Heightmap m = eval(oneNode(type, 65, 65, {"tileable=true", "roughness=0.7"}));
    for (int i = 0; i < 65; ++i) {
      EXPECT_EQ(m.at(i, 0), m.at(i, 64)) << type << " column " << i;
      EXPECT_EQ(m.at(0, i), m.at(64, i)) << type << " row " << i;
    }
    EXPECT_NE(m, eval(oneNode(type, 65, 65, {"tileable=false", "roughness=0.7"})));
  }
}

TEST(DiamondSquare, FinerGridSharesTheCoarseGridsSamples) {
  RowRunner rows(2);
  for (bool diamond : {true, false}) {
    // Raw grids: bit-identical at the shared samples.
    noise::SubdivisionSettings s;
    s.diamondSquare = diamond;
    s.seed = 99;
    std::vector<float> coarse(129 * 129), fine(257 * 257);
    ASSERT_TRUE(noise::subdivide(s, 129, coarse.data(), rows));
    ASSERT_TRUE(noise::subdivide(s, 257, fine.data(), rows));
    for (int y = 0; y < 129; ++y)
      for (int x = 0; x < 129; ++x)
        ASSERT_EQ(coarse[std::size_t(y * 129 + x)], fine[std::size_t(2 * y * 257 + 2 * x)]) << diamond;
  }
  // Through the nodes (each map scaled by its own range): the same heights within 0.5% of the swing.
  for (const char* type : {"diamond-square", "midpoint"}) {
    const Heightmap coarse = eval(oneNode(type, 257, 257));
    const Heightmap fine = eval(oneNode(type, 1025, 1025));
    double worst = 0.0;
    for (int y = 0; y < 257; ++y)
      for (int x = 0; x < 257; ++x) worst = std::max(worst, double(std::abs(coarse.at(x, y) - fine.at(4 * x, 4 * y))));
    EXPECT_LT(worst, 0.005) << type;  // swing 1 (amplitude 0.5)
  }
}

TEST(Terrace, HardStepsHaveAtMostStepsPlateausWithinInputRange) {
  for (const char* uneven : {"0", "0.8"}) {
    Document d = oneNode("fbm", 120, 90, {"octaves=6"});
    const Heightmap in = eval(d);
    ASSERT_TRUE(d.addNode("terrace"));
    ASSERT_TRUE(d.applySetting("terrace.steps=7"));
    ASSERT_TRUE(d.applySetting("terrace.smoothness=0"));
    ASSERT_TRUE(d.applySetting(std::string("terrace.uneven=") + uneven));
    const Heightmap out = eval(d);
    std::set<float> levels(out.data().begin(), out.data().end());
    EXPECT_LE(levels.size(), 7u) << uneven;
    EXPECT_GE(levels.size(), 5u) << uneven;
    auto [imn, imx] = minMax(in);
    auto [omn, omx] = minMax(out);
    EXPECT_GE(omn, imn);
    EXPECT_LE(omx, imx);
    EXPECT_EQ(omn, imn) << "lowest plateau is the input's minimum";
  }
}

TEST(Terrace, MonotoneKeepsShapeAndSmoothnessOneIsIdentity) {
  Document d = oneNode("fbm", 100, 100, {"octaves=5"});
  const Heightmap in = eval(d);
  ASSERT_TRUE(d.addNode("terrace"));
  for (const char* uneven : {"0", "1"}) {
    ASSERT_TRUE(d.applySetting(std::string("terrace.uneven=") + uneven));
    ASSERT_TRUE(d.applySetting("terrace.smoothness=0.3"));
    const Heightmap out = eval(d);
    std::vector<std::pair<float, float>> pairs;
    for (std::size_t i = 0; i < in.sampleCount(); ++i) pairs.emplace_back(in.data()[i], out.data()[i]);
    std::sort(pairs.begin(), pairs.end());
    for (std::size_t i = 1; i < pairs.size(); ++i) ASSERT_LE(pairs[i - 1].second, pairs[i].second) << uneven;
    ASSERT_TRUE(d.applySetting("terrace.smoothness=1"));
    const Heightmap same = eval(d);
    auto [mn, mx] = minMax(in);
    if (std::string(uneven) == "0") {  // even spacing: identity up to rounding
      EXPECT_LT(testutil::maxAbsDiff(in, same), 1e-5 * (mx - mn));
    }
  }
  // Uneven spacing depends on the seed.
  ASSERT_TRUE(d.applySetting("terrace.smoothness=0"));
  const Heightmap a = eval(d);
  ASSERT_TRUE(d.applySetting("terrace.seed=9"));
  EXPECT_NE(a, eval(d));
}

TEST(Terrace, FlatInputPassesThrough) {
  Document d = oneNode("constant", 20, 20);
  ASSERT_TRUE(d.addNode("terrace"));
  const Heightmap m = eval(d);
  for (float v : m.data()) ASSERT_EQ(v, 0.5f);
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, DeterministicAndSeedSensitive) {
  const std::string type = GetParam();
  Document d = testutil::withInput(type, 70, 45);
  const Heightmap a = eval(d);
  EXPECT_EQ(a, eval(d)) << "same document, same heights";
  Document other = d;
  ASSERT_TRUE(other.nodes.back().params.set("seed", 77));
  if (type != "terrace") {
    EXPECT_NE(a, eval(other)) << "node seed";
  }
  other = d;
  other.terrain.seed = 2;
  EXPECT_NE(a, eval(other)) << "global seed";
}

TEST_P(EveryAlgorithm, BitIdenticalForAnyThreadCount) {
  const Document d = testutil::withInput(GetParam(), 131, 77);
  const Heightmap one = eval(d, 1);
  EXPECT_EQ(one, eval(d, 2));
  EXPECT_EQ(one, eval(d, 3));
  EXPECT_EQ(one, eval(d, 8));
}

INSTANTIATE_TEST_SUITE_P(Core, EveryAlgorithm, ::testing::ValuesIn(testutil::coreTypes()),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

TEST(Noise, ResolutionIndependent) {
  for (const char* type : {"fbm", "ridged", "inverse-ridged"}) {
    const std::vector<std::string> s = {"octaves=5", "frequency=0.8", "offset_x=250"};
    const Heightmap fine = eval(oneNode(type, 1025, 1025, s));
    const Heightmap coarse = eval(oneNode(type, 513, 513, s));
    const Heightmap down = fine.resampled(513, 513);
    EXPECT_LT(testutil::maxAbsDiff(down, coarse), 1e-3) << type;
  }
}

TEST(Noise, SimdTargetsBitIdentical) {
  const std::vector<std::string> targets = noise::simdTargets();
  ASSERT_GE(targets.size(), 2u);
  EXPECT_EQ(targets.back(), "scalar");
  std::string list;
  for (const std::string& t : targets) list += " " + t;
  std::cout << "SIMD targets compared:" << list << "\n";
  // Odd width (vector tails), huge offsets, and a frequency above one cell per sample (integer steps).
  const std::vector<std::vector<std::string>> cases = {
      {"octaves=9", "frequency=0.9"},
      {"octaves=16", "lacunarity=3.7", "frequency=150", "offset_x=-9999999", "offset_y=123456.7"},
  };
  std::vector<Heightmap> reference;
  for (const std::string& target : targets) {
    ASSERT_TRUE(noise::forceSimdTarget(target)) << target;
    EXPECT_EQ(noise::activeSimdTarget(), target);
    std::size_t i = 0;
    for (const char* type : {"perlin", "fbm", "ridged", "inverse-ridged"}) {
      for (const auto& c : cases) {
        std::vector<std::string> s;
        for (const std::string& kv : c)  // perlin has no octave parameters
          if (std::string(type) != "perlin" || (kv.rfind("octaves", 0) != 0 && kv.rfind("lacunarity", 0) != 0))
            s.push_back(kv);
        const Heightmap m = eval(oneNode(type, 203, 7, s, 20000.0));
        if (reference.size() <= i)
          reference.push_back(m);
        else if (!(m == reference[i])) {
          std::size_t k = 0;
          while (m.data()[k] == reference[i].data()[k]) ++k;
          ADD_FAILURE() << target << " differs from " << targets.front() << " for " << type << " case " << i
                        << " at sample " << k << ": " << m.data()[k] << " vs " << reference[i].data()[k];
        }
        ++i;
      }
    }
  }
  ASSERT_TRUE(noise::forceSimdTarget(""));
  EXPECT_FALSE(noise::forceSimdTarget("no-such-target"));
  ASSERT_TRUE(noise::forceSimdTarget(""));
  EXPECT_EQ(noise::activeSimdTarget(), targets.front());
}

}  // namespace
}  // namespace orogen
