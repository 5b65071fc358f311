// Generator-specific properties: simplex, value noise, Worley, Voronoi, the shared fractal options and
// domain warp (both the `warp` filter and the noise nodes' warp option).
#include <cmath>
#include <set>

#include "core/nodes/toolbox_noise.hpp"
#include "toolbox_test_util.hpp"

namespace orogen {
namespace {

using namespace toolbox_test;
namespace tb = nodes::toolbox;

// 10 m spacing: 129 samples over 1280 m.
const WorldExtent kExt{1280.0, 1000.0};

RunSpec gen(std::string_view type, std::function<void(ParamSet&)> set, int w = 129, int h = 97) {
  return RunSpec{type, std::move(set), nullptr, nullptr, w, h, kExt};
}

TEST(ToolboxNoise, SimdKernelsMatchTheScalarReferenceBitForBit) {
  std::vector<float> u(301), v(301);
  for (std::size_t i = 0; i < u.size(); ++i) {
    u[i] = float(i) * 0.0173f - 1.3f;
    v[i] = std::sin(float(i) * 0.37f) * 2.1f;
  }
  std::vector<tb::NoiseSettings> all;
  for (int interp = 0; interp < 2; ++interp) {
    tb::NoiseSettings s;
    s.basis = tb::Basis::Value;
    s.interp = tb::Interp(interp);
    all.push_back(s);
  }
  tb::NoiseSettings simplex;
  simplex.basis = tb::Basis::Simplex;
  all.push_back(simplex);
  for (int m = 0; m < 3; ++m)
    for (int c = 0; c < 3; ++c) {
      tb::NoiseSettings s;
      s.basis = tb::Basis::Worley;
      s.metric = tb::Metric(m);
      s.cell = tb::CellValue(c);
      s.jitter = 0.8f;
      all.push_back(s);
    }
  for (const auto& s : all) {
    std::vector<float> ref(u.size());
    tb::BasisJob job{&s, u.data(), v.data(), 4000000000u, 123u, 99u, int(u.size()), ref.data()};
    tb::basisScalar(job);
    forEachSimdTarget([&](const std::string& target) {
      std::vector<float> got(u.size(), -7.0f);
      tb::BasisJob j = job;
      j.out = got.data();
      tb::basisSimd(j);
      for (std::size_t i = 0; i < u.size(); ++i)
        ASSERT_EQ(got[i], ref[i]) << target << " basis " << int(s.basis) << " metric " << int(s.metric) << " i " << i;
    });
  }
}

TEST(ToolboxNoise, NodesIdenticalOnEverySimdTarget) {
  for (const char* type : {"simplex", "value-noise", "worley"}) {
    std::vector<Heightmap> outs;
    forEachSimdTarget([&](const std::string&) {
      outs.push_back(runOk(gen(type, [](ParamSet& p) {
        ASSERT_TRUE(p.set("octaves", 3));
        ASSERT_TRUE(p.set("warp", 50.0));
      })));
    });
    for (std::size_t i = 1; i < outs.size(); ++i) EXPECT_EQ(outs[i], outs[0]) << type;
  }
}

TEST(ToolboxNoise, ExtremeParametersStayFinite) {
  for (const char* type : {"simplex", "value-noise", "worley"}) {
    const Heightmap m = runOk(gen(type, [](ParamSet& p) {
      ASSERT_TRUE(p.set("octaves", 16));
      ASSERT_TRUE(p.set("lacunarity", 4.0));
      ASSERT_TRUE(p.set("offset_x", -1.0e7));
      ASSERT_TRUE(p.set("offset_y", 1.0e7));
      ASSERT_TRUE(p.set("warp", 5000.0));
      if (p.indexOf("frequency") >= 0) { ASSERT_TRUE(p.set("frequency", 200.0)); }
      if (p.indexOf("cell_size") >= 0) { ASSERT_TRUE(p.set("cell_size", 1.0)); }
    }, 40, 20));
    EXPECT_TRUE(allFinite(m)) << type;
    EXPECT_GE(minOf(m), -1.0f) << type;
    EXPECT_LE(maxOf(m), 2.0f) << type;
  }
}

TEST(ToolboxNoise, ValueAndSimplexStayInRange) {
  for (const char* type : {"simplex", "value-noise"})
    for (const char* fractal : {"fbm", "billow", "ridged"}) {
      const Heightmap m = runOk(gen(type, [=](ParamSet& p) {
        ASSERT_TRUE(p.setFromText("fractal", fractal));
        ASSERT_TRUE(p.set("frequency", 20.0));
        ASSERT_TRUE(p.set("amplitude", 0.5));
        ASSERT_TRUE(p.set("elevation", 0.5));
      }));
      EXPECT_GE(minOf(m), 0.0f) << type << " " << fractal;
      EXPECT_LE(maxOf(m), 1.0f) << type << " " << fractal;
      EXPECT_GT(stddev(m), 0.05) << type << " " << fractal << ": not flat";
    }
}

// The shared fractal options are functions of the basis value: billow = 2|n| - 1, ridged = 2(1 - |n|)² - 1.
TEST(ToolboxNoise, BillowAndRidgedDeriveFromTheBasisExactly) {
  for (const char* type : {"simplex", "value-noise"}) {
    const auto with = [&](const char* fractal) {
      return runOk(gen(type, [=](ParamSet& p) {
        ASSERT_TRUE(p.setFromText("fractal", fractal));
        ASSERT_TRUE(p.set("octaves", 1));
        ASSERT_TRUE(p.set("frequency", 15.0));
        ASSERT_TRUE(p.set("amplitude", 1.0));
        ASSERT_TRUE(p.set("elevation", 0.0));
      }));
    };
    const Heightmap n = with("fbm"), billow = with("billow"), ridged = with("ridged");
    for (std::size_t i = 0; i < n.sampleCount(); ++i) {
      const float a = std::abs(n.data()[i]), r = 1.0f - a;
      ASSERT_EQ(billow.data()[i], 2.0f * a - 1.0f) << type;
      ASSERT_EQ(ridged.data()[i], 2.0f * (r * r) - 1.0f) << type;
    }
  }
}

TEST(ToolboxValueNoise, BetweenItsLatticeValues) {
  // Cells of 80 m = 8 samples: lattice points fall on samples; every sample lies between its cell's corners.
  for (const char* interp : {"smoothstep", "quintic"}) {
    const Heightmap m = runOk(gen("value-noise", [=](ParamSet& p) {
      ASSERT_TRUE(p.setFromText("interpolation", interp));
      ASSERT_TRUE(p.set("octaves", 1));
      ASSERT_TRUE(p.set("frequency", 12.5));
    }));
    for (int y = 0; y + 8 < m.height(); ++y)
      for (int x = 0; x + 8 < m.width(); ++x) {
        const int cx = x / 8 * 8, cy = y / 8 * 8;
        const float c[] = {m.at(cx, cy), m.at(cx + 8, cy), m.at(cx, cy + 8), m.at(cx + 8, cy + 8)};
        EXPECT_GE(m.at(x, y), *std::min_element(c, c + 4) - 1e-6f);
        EXPECT_LE(m.at(x, y), *std::max_element(c, c + 4) + 1e-6f);
      }
  }
}

TEST(ToolboxSimplex, ContinuousAndZeroMeanish) {
  const Heightmap m = runOk(gen("simplex", [](ParamSet& p) {
    ASSERT_TRUE(p.set("octaves", 1));
    ASSERT_TRUE(p.set("frequency", 10.0));  // 100 m features, 10 samples each
    ASSERT_TRUE(p.set("amplitude", 1.0));
    ASSERT_TRUE(p.set("elevation", 0.0));
  }, 257, 257));
  EXPECT_NEAR(mean(m), 0.0, 0.1);
  float worst = 0.0f;
  for (int y = 0; y < m.height(); ++y)
    for (int x = 1; x < m.width(); ++x) worst = std::max(worst, std::abs(m.at(x, y) - m.at(x - 1, y)));
  EXPECT_LT(worst, 0.35f) << "neighbouring samples 1/10 cell apart";
}

TEST(ToolboxWorley, F1IsZeroAtFeaturePointsOnAGrid) {
  // Jitter 0: feature points at cell centres. Cells of 80 m = 8 samples: centres at samples 4 + 8k.
  for (const char* metric : {"euclidean", "manhattan", "chebyshev"}) {
    const Heightmap m = runOk(gen("worley", [=](ParamSet& p) {
      ASSERT_TRUE(p.setFromText("metric", metric));
      ASSERT_TRUE(p.set("jitter", 0.0));
      ASSERT_TRUE(p.set("cell_size", 80.0));
    }));
    for (int y = 4; y < m.height(); y += 8)
      for (int x = 4; x < m.width(); x += 8) ASSERT_EQ(m.at(x, y), 0.0f) << metric << " " << x << "," << y;
    EXPECT_GT(m.at(0, 0), 0.3f) << metric;  // cell corner: far from every point
  }
}

TEST(ToolboxWorley, F1MatchesBruteForceNearestPoint) {
  const double cell = 70.0;
  const Heightmap m = runOk(gen("worley", [=](ParamSet& p) { ASSERT_TRUE(p.set("cell_size", cell)); }));
  // The node's seed for octave 0 (as in runNoise).
  const std::uint64_t h = mix64(1 + 0 * 0x9e3779b97f4a7c15ull);
  const std::uint32_t seed = std::uint32_t(h ^ (h >> 32));
  for (int y = 0; y < m.height(); y += 7)
    for (int x = 0; x < m.width(); x += 5) {
      const double u = x * 10.0 / cell, v = y * 10.0 / cell;
      double best = 1e9;
      for (int cy = int(std::floor(v)) - 2; cy <= int(std::floor(v)) + 2; ++cy)
        for (int cx = int(std::floor(u)) - 2; cx <= int(std::floor(u)) + 2; ++cx) {
          float px, py;
          tb::worleyFeature(std::uint32_t(cx), std::uint32_t(cy), seed, 1.0f, px, py);
          best = std::min(best, std::hypot(double(px) - u, double(py) - v));
        }
      EXPECT_NEAR(m.at(x, y), std::min(best, 1.0), 2e-5) << x << "," << y;
    }
}

TEST(ToolboxWorley, ValuesOrderedAndInRange) {
  const auto with = [](const char* value) {
    return runOk(gen("worley", [=](ParamSet& p) {
      ASSERT_TRUE(p.setFromText("value", value));
      ASSERT_TRUE(p.set("jitter", 0.7));
    }));
  };
  const Heightmap f1 = with("f1"), f2 = with("f2"), ridge = with("f2_minus_f1");
  for (const Heightmap* m : {&f1, &f2, &ridge}) {
    EXPECT_GE(minOf(*m), 0.0f);
    EXPECT_LE(maxOf(*m), 1.0f);
  }
  for (std::size_t i = 0; i < f1.sampleCount(); ++i) EXPECT_GE(f2.data()[i] / 0.75f, f1.data()[i] - 1e-5f);
  EXPECT_LT(minOf(ridge), 0.05f) << "F2 - F1 reaches ~0 on the cell borders";
}

TEST(ToolboxVoronoi, SitesKeepTheMinimumRadiusAndCount) {
  const auto sites = tb::voronoiSites(10000.0, 8000.0, 60, 300.0, 42);
  EXPECT_EQ(sites.size(), 60u);
  for (std::size_t i = 0; i < sites.size(); ++i) {
    EXPECT_GE(sites[i].x, 0.0);
    EXPECT_LT(sites[i].x, 10000.0);
    EXPECT_GE(sites[i].z, 0.0);
    EXPECT_LT(sites[i].z, 8000.0);
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE(std::hypot(sites[i].x - sites[j].x, sites[i].z - sites[j].z), 600.0);
  }
  EXPECT_LT(tb::voronoiSites(1000.0, 1000.0, 500, 200.0, 1).size(), 50u) << "cannot fit: fewer cells";
}

TEST(ToolboxVoronoi, MatchesBruteForceNearestSites) {
  const auto set = [](const char* mode) {
    return [=](ParamSet& p) {
      ASSERT_TRUE(p.setFromText("mode", mode));
      ASSERT_TRUE(p.set("cells", 40));
      ASSERT_TRUE(p.set("min_radius", 30.0));
    };
  };
  const Heightmap plateaus = runOk(gen("voronoi", set("plateaus"))), cones = runOk(gen("voronoi", set("cones")));
  const auto sites = tb::voronoiSites(kExt.sizeMetres, 960.0, 40, 30.0, 1);  // RunSpec's seed is 1
  ASSERT_EQ(sites.size(), 40u);
  for (int y = 0; y < plateaus.height(); y += 3)
    for (int x = 0; x < plateaus.width(); x += 3) {
      double d1 = 1e300, d2 = 1e300;
      float h = 0.0f;
      for (const auto& s : sites) {
        const double d = std::hypot(s.x - x * 10.0, s.z - y * 10.0);
        if (d < d1) {
          d2 = d1;
          d1 = d;
          h = s.height;
        } else if (d < d2) {
          d2 = d;
        }
      }
      ASSERT_EQ(plateaus.at(x, y), h) << x << "," << y;
      ASSERT_NEAR(cones.at(x, y), 1.0 - 2.0 * d1 / (d1 + d2), 1e-5) << x << "," << y;
    }
}

TEST(ToolboxVoronoi, PlateausHaveOneHeightPerCellConesPeakAtSites) {
  const Heightmap plateaus = runOk(gen("voronoi", [](ParamSet& p) {
    ASSERT_TRUE(p.set("cells", 12));
    ASSERT_TRUE(p.set("min_radius", 50.0));
  }));
  std::set<float> levels(plateaus.data().begin(), plateaus.data().end());
  EXPECT_LE(levels.size(), 12u);
  EXPECT_GE(levels.size(), 6u);
  const Heightmap cones = runOk(gen("voronoi", [](ParamSet& p) {
    ASSERT_TRUE(p.setFromText("mode", "cones"));
    ASSERT_TRUE(p.set("cells", 12));
    ASSERT_TRUE(p.set("min_radius", 50.0));
  }));
  EXPECT_GE(minOf(cones), 0.0f);
  EXPECT_LE(maxOf(cones), 1.0f);
  EXPECT_GT(maxOf(cones), 0.9f);
  EXPECT_LT(minOf(cones), 0.1f);
}

TEST(ToolboxWarp, ZeroStrengthIsIdentityAndValuesComeFromTheInput) {
  const Heightmap in = bumpy(80, 60, kExt);
  EXPECT_EQ(runOk({"warp", [](ParamSet& p) { ASSERT_TRUE(p.set("strength", 0.0)); }, &in}), in);
  const Heightmap w = runOk({"warp", [](ParamSet& p) { ASSERT_TRUE(p.set("strength", 80.0)); }, &in});
  EXPECT_NE(w, in);
  EXPECT_GE(minOf(w), minOf(in));
  EXPECT_LE(maxOf(w), maxOf(in));
  Heightmap flat(30, 30, kExt, 0.42f);
  const Heightmap wf = runOk({"warp", nullptr, &flat});
  for (float v : wf.data()) EXPECT_FLOAT_EQ(v, 0.42f);
}

TEST(ToolboxWarp, NoiseWarpOptionBendsTheField) {
  const auto with = [](double warp) {
    return runOk(gen("simplex", [=](ParamSet& p) { ASSERT_TRUE(p.set("warp", warp)); }));
  };
  const Heightmap plain = with(0.0), bent = with(200.0);
  EXPECT_NE(plain, bent);
  EXPECT_NEAR(stddev(plain), stddev(bent), 0.5 * stddev(plain)) << "same kind of field, moved around";
}

}  // namespace
}  // namespace orogen
