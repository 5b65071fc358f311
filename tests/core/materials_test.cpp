// Material layers: weights (rules, soft edges, masks, order, normalisation, determinism), validation,
// attributes and quantisation.
#include "core/materials/materials.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <numeric>

#include "core/document.hpp"
#include "test_util.hpp"

namespace orogen {
namespace {

constexpr int kN = 65;
constexpr double kSpacing = 10.0;  // metres
constexpr double kMaxHeight = 2000.0;

TerrainSettings terrain() {
  TerrainSettings t;
  t.width = kN;
  t.height = kN;
  t.sizeMetres = kSpacing * (kN - 1);
  t.maxHeightMetres = kMaxHeight;
  return t;
}

// heightMetres(x, y) in metres, normalised by kMaxHeight.
template <class F>
Heightmap mapOf(F heightMetres) {
  Heightmap m(kN, kN, terrain().extent());
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) m.at(x, y) = float(heightMetres(x, y) / kMaxHeight);
  return m;
}

MaterialLayer layer(std::string name) {
  MaterialLayer m;
  m.name = std::move(name);
  return m;
}

LayerWeights weightsOf(const std::vector<MaterialLayer>& layers, const Heightmap& map,
                       std::vector<const Heightmap*> masks = {}, int threads = 0) {
  return computeLayerWeights(layers, terrain(), map, masks, threads);
}

float weightAt(const LayerWeights& w, int l, int x, int y) { return w.layer(l)[std::size_t(y * w.width + x)]; }

std::vector<MaterialLayer> grassAndSteepRock() {
  MaterialLayer rock = layer("rock");
  rock.slopeMinDegrees = 40.0f;
  return {layer("grass"), rock};
}

TEST(MaterialWeights, SteepLayerIsZeroOnAFlatPlaneAndFullOnASixtyDegreeRamp) {
  const auto layers = grassAndSteepRock();
  const LayerWeights flat = weightsOf(layers, mapOf([](int, int) { return 300.0; }));
  ASSERT_EQ(flat.layers, 2);
  ASSERT_EQ(flat.weights.size(), std::size_t(2 * kN * kN));
  for (float v : flat.layer(1)) ASSERT_EQ(v, 0.0f);
  for (float v : flat.layer(0)) ASSERT_EQ(v, 1.0f);
  const double rise = kSpacing * std::tan(60.0 * M_PI / 180.0);
  const LayerWeights ramp = weightsOf(layers, mapOf([&](int x, int) { return 10.0 + x * rise; }));
  for (float v : ramp.layer(1)) ASSERT_EQ(v, 1.0f);  // every sample, the one-sided edges too
  for (float v : ramp.layer(0)) ASSERT_EQ(v, 0.0f);
  // A 30-degree ramp is below the rule.
  const double rise30 = kSpacing * std::tan(30.0 * M_PI / 180.0);
  const LayerWeights gentle = weightsOf(layers, mapOf([&](int x, int) { return x * rise30; }));
  for (float v : gentle.layer(1)) ASSERT_EQ(v, 0.0f);
}

TEST(MaterialWeights, HeightSoftEdgesAreSmoothstepsCentredOnTheLimits) {
  MaterialLayer snow = layer("snow");
  snow.heightMinMetres = 1000.0f;
  snow.heightSoftMetres = 200.0f;
  snow.heightMaxMetres = 1500.0f;
  // Heights in steps of 5 m along x, constant along y: 850 m at x = 0 ... 1170 m at x = 64.
  const auto w = weightsOf({layer("rock"), snow}, mapOf([](int x, int) { return 850.0 + 5.0 * x; }));
  EXPECT_EQ(weightAt(w, 1, 0, 10), 0.0f);    // 850 m
  EXPECT_EQ(weightAt(w, 1, 10, 10), 0.0f);   // 900 m: the edge's foot
  EXPECT_NEAR(weightAt(w, 1, 20, 10), 0.15625f, 1e-5f);  // 950 m: ss(0.25)
  EXPECT_NEAR(weightAt(w, 1, 30, 10), 0.5f, 1e-5f);      // 1000 m: the limit itself
  EXPECT_NEAR(weightAt(w, 1, 40, 10), 0.84375f, 1e-5f);  // 1050 m
  EXPECT_EQ(weightAt(w, 1, 50, 10), 1.0f);   // 1100 m
  EXPECT_EQ(weightAt(w, 1, 64, 10), 1.0f);
  for (int x = 0; x < kN; ++x) EXPECT_FLOAT_EQ(weightAt(w, 0, x, 10) + weightAt(w, 1, x, 10), 1.0f);
  // Without softness the rule is a step at the limit.
  snow.heightSoftMetres = 0.0f;
  const auto hard = weightsOf({layer("rock"), snow}, mapOf([](int x, int) { return 850.0 + 5.0 * x; }));
  EXPECT_EQ(weightAt(hard, 1, 29, 0), 0.0f);
  EXPECT_EQ(weightAt(hard, 1, 30, 0), 1.0f);
  // The upper limit: soft 200 m around 1500 m.
  snow.heightSoftMetres = 200.0f;
  const auto top = weightsOf({layer("rock"), snow}, mapOf([](int x, int) { return 1400.0 + 5.0 * x; }));
  EXPECT_EQ(weightAt(top, 1, 0, 0), 1.0f);                // 1400 m
  EXPECT_NEAR(weightAt(top, 1, 20, 0), 0.5f, 1e-5f);      // 1500 m
  EXPECT_EQ(weightAt(top, 1, 40, 0), 0.0f);               // 1600 m
}

TEST(MaterialWeights, MaskMultipliesCoverageAndInvertFlipsIt) {
  Heightmap mask(kN, kN, terrain().extent());
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) mask.at(x, y) = float(x) / float(kN - 1);
  mask.at(3, 3) = 1.7f;  // out of 0..1: clamped
  mask.at(4, 3) = -2.0f;
  MaterialLayer wet = layer("wet");
  wet.mask = PortRef::parse("erode:flow");
  const Heightmap flat = mapOf([](int, int) { return 100.0; });
  const auto w = weightsOf({layer("grass"), wet}, flat, {nullptr, &mask});
  for (int x = 5; x < kN; ++x) EXPECT_FLOAT_EQ(weightAt(w, 1, x, 7), float(x) / float(kN - 1)) << x;
  EXPECT_EQ(weightAt(w, 1, 3, 3), 1.0f);
  EXPECT_EQ(weightAt(w, 1, 4, 3), 0.0f);
  wet.invertMask = true;
  const auto inv = weightsOf({layer("grass"), wet}, flat, {nullptr, &mask});
  for (int x = 5; x < kN; ++x) EXPECT_FLOAT_EQ(weightAt(inv, 1, x, 7), 1.0f - float(x) / float(kN - 1)) << x;
  EXPECT_EQ(weightAt(inv, 1, 3, 3), 0.0f);
  // No evaluated mask (null, or a short list): the rules alone.
  const auto none = weightsOf({layer("grass"), wet}, flat, {});
  for (float v : none.layer(1)) ASSERT_EQ(v, 1.0f);
}

TEST(MaterialWeights, LaterLayersCoverEarlierOnesAndTheBaseTakesTheRest) {
  MaterialLayer a = layer("a"), b = layer("b");
  a.opacity = 0.6f;
  b.opacity = 0.5f;
  const auto w = weightsOf({layer("base"), a, b}, mapOf([](int, int) { return 0.0; }));
  EXPECT_FLOAT_EQ(weightAt(w, 2, 9, 9), 0.5f);        // b: its coverage
  EXPECT_FLOAT_EQ(weightAt(w, 1, 9, 9), 0.6f * 0.5f);  // a: its coverage of what b leaves
  EXPECT_FLOAT_EQ(weightAt(w, 0, 9, 9), 0.4f * 0.5f);  // the base: the rest
  // A full top layer hides everything below.
  b.opacity = 1.0f;
  const auto top = weightsOf({layer("base"), a, b}, mapOf([](int, int) { return 0.0; }));
  EXPECT_EQ(weightAt(top, 2, 1, 1), 1.0f);
  EXPECT_EQ(weightAt(top, 1, 1, 1), 0.0f);
  EXPECT_EQ(weightAt(top, 0, 1, 1), 0.0f);
  // The base layer's own rules do not matter: it takes what is left.
  MaterialLayer base = layer("base");
  base.heightMinMetres = 5000.0f;
  const auto only = weightsOf({base}, mapOf([](int, int) { return 0.0; }));
  for (float v : only.layer(0)) ASSERT_EQ(v, 1.0f);
}

std::vector<MaterialLayer> busyLayers() {
  MaterialLayer sand = layer("sand"), rock = layer("rock"), scree = layer("scree"), snow = layer("snow");
  sand.colour = {0.8f, 0.7f, 0.5f};
  sand.tint = 0.3f;
  rock.colour = {0.4f, 0.38f, 0.35f};
  rock.slopeMinDegrees = 25.0f;
  rock.slopeSoftDegrees = 10.0f;
  rock.noise = 0.6f;
  rock.noiseScaleMetres = 40.0f;
  rock.tint = 0.2f;
  scree.mask = PortRef::parse("m");
  scree.opacity = 0.7f;
  scree.noise = 1.0f;
  snow.colour = {0.95f, 0.95f, 0.97f};
  snow.heightMinMetres = 700.0f;
  snow.heightSoftMetres = 150.0f;
  snow.slopeMaxDegrees = 45.0f;
  snow.slopeSoftDegrees = 8.0f;
  snow.noise = 0.4f;
  return {sand, rock, scree, snow};
}

Heightmap hills() {
  // Slopes 0..~50 degrees and heights ~440..750 m: every rule of busyLayers() is partial somewhere.
  return mapOf([](int x, int y) { return 500.0 + 60.0 * std::sin(x * 0.15) * std::cos(y * 0.11) + 3.0 * x; });
}
Heightmap ramps() {
  Heightmap m(kN, kN, terrain().extent());
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) m.at(x, y) = 0.5f + 0.5f * std::sin(float(x * y) * 0.01f);
  return m;
}

TEST(MaterialWeights, WeightsSumToOneEverywhere) {
  const Heightmap map = hills(), mask = ramps();
  const auto w = weightsOf(busyLayers(), map, {nullptr, nullptr, &mask, nullptr});
  ASSERT_EQ(w.layers, 4);
  const std::size_t n = std::size_t(kN * kN);
  int partial = 0;
  for (std::size_t i = 0; i < n; ++i) {
    float sum = 0.0f;
    for (int l = 0; l < 4; ++l) {
      const float v = w.weights[std::size_t(l) * n + i];
      ASSERT_GE(v, 0.0f);
      ASSERT_LE(v, 1.0f);
      sum += v;
      partial += v > 0.01f && v < 0.99f;
    }
    ASSERT_NEAR(sum, 1.0f, 1e-5f) << i;
  }
  EXPECT_GT(partial, 400) << "the terrain should mix layers in many places";
}

TEST(MaterialWeights, NoiseBreaksUpOnlyTheSoftEdge) {
  MaterialLayer snow = layer("snow");
  snow.heightMinMetres = 1000.0f;
  snow.heightSoftMetres = 200.0f;
  snow.noise = 0.8f;
  snow.noiseScaleMetres = 30.0f;
  const auto w = weightsOf({layer("rock"), snow}, mapOf([](int x, int) { return 850.0 + 5.0 * x; }));
  float lo = 1.0f, hi = 0.0f;
  for (int y = 0; y < kN; ++y) {
    EXPECT_EQ(weightAt(w, 1, 5, y), 0.0f);   // below the band: still none
    EXPECT_EQ(weightAt(w, 1, 55, y), 1.0f);  // above: still full
    lo = std::min(lo, weightAt(w, 1, 30, y));
    hi = std::max(hi, weightAt(w, 1, 30, y));
  }
  EXPECT_LT(lo, hi - 0.2f) << "along the edge the noise varies the coverage";
}

TEST(MaterialWeights, BitIdenticalForAnyThreadCount) {
  const Heightmap map = hills(), mask = ramps();
  const auto layers = busyLayers();
  const auto one = weightsOf(layers, map, {nullptr, nullptr, &mask}, 1);
  for (int threads : {2, 3, 8}) {
    const auto many = weightsOf(layers, map, {nullptr, nullptr, &mask}, threads);
    EXPECT_EQ(one.weights, many.weights) << threads;
    EXPECT_EQ(layerAlbedo(layers, one, 7, kSpacing, 1), layerAlbedo(layers, many, 7, kSpacing, threads)) << threads;
  }
}

TEST(MaterialWeights, NoLayersGiveNoWeights) {
  const auto w = weightsOf({}, hills());
  EXPECT_EQ(w.layers, 0);
  EXPECT_TRUE(w.weights.empty());
}

TEST(MaterialAlbedo, IsTheWeightedSumOfTheColours) {
  MaterialLayer a = layer("a"), b = layer("b");
  a.colour = {1.0f, 0.0f, 0.0f};
  b.colour = {0.0f, 0.0f, 1.0f};
  b.opacity = 0.25f;
  const std::vector<MaterialLayer> layers = {a, b};
  const auto w = weightsOf(layers, mapOf([](int, int) { return 0.0; }));
  const auto rgb = layerAlbedo(layers, w, 1, kSpacing);
  ASSERT_EQ(rgb.size(), std::size_t(kN * kN * 3));
  EXPECT_FLOAT_EQ(rgb[0], 0.75f);
  EXPECT_FLOAT_EQ(rgb[1], 0.0f);
  EXPECT_FLOAT_EQ(rgb[2], 0.25f);
  // Tint varies the brightness around the colour, within the amplitude.
  std::vector<MaterialLayer> tinted = {layer("grey")};
  tinted[0].colour = {0.5f, 0.5f, 0.5f};
  tinted[0].tint = 0.4f;
  tinted[0].noiseScaleMetres = 5.0f;
  const auto wt = weightsOf(tinted, hills());
  const auto t = layerAlbedo(tinted, wt, 1, kSpacing);
  float lo = 1.0f, hi = 0.0f;
  for (std::size_t i = 0; i < t.size(); i += 3) {
    EXPECT_EQ(t[i], t[i + 1]);
    lo = std::min(lo, t[i]);
    hi = std::max(hi, t[i]);
  }
  EXPECT_GE(lo, 0.5f * 0.6f - 1e-6f);
  EXPECT_LE(hi, 0.5f * 1.4f + 1e-6f);
  EXPECT_GT(hi - lo, 0.1f);
}

TEST(MaterialValidation, NamesRangesAndOrder) {
  std::vector<MaterialLayer> ok = busyLayers();
  EXPECT_TRUE(validateMaterials(ok));
  const auto message = [](std::vector<MaterialLayer> v) {
    auto st = validateMaterials(v);
    EXPECT_FALSE(st);
    return st ? std::string() : st.error().message();
  };
  auto v = ok;
  v[1].name = "bad name";
  EXPECT_NE(message(v).find("name 'bad name' is not valid"), std::string::npos) << message(v);
  v = ok;
  v[1].name = std::string(41, 'a');
  EXPECT_FALSE(validateMaterials(v));
  v = ok;
  v[1].name = "";
  EXPECT_FALSE(validateMaterials(v));
  v = ok;
  v[2].name = "sand";
  EXPECT_NE(message(v).find("material layer 'sand': duplicate name"), std::string::npos) << message(v);
  v = ok;
  v[3].opacity = 1.5f;
  EXPECT_NE(message(v).find("material layer 'snow': opacity 1.5: must be between 0 and 1"), std::string::npos)
      << message(v);
  v = ok;
  v[3].heightSoftMetres = -1.0f;
  EXPECT_NE(message(v).find("height-soft-m -1: must be between 0 and 100000"), std::string::npos) << message(v);
  v = ok;
  v[3].slopeMaxDegrees = NAN;
  EXPECT_NE(message(v).find("slope-max-deg nan"), std::string::npos) << message(v);
  v = ok;
  v[3].heightMinMetres = 2000.0f;
  v[3].heightMaxMetres = 1000.0f;
  EXPECT_NE(message(v).find("height-min-m 2000 is above height-max-m 1000"), std::string::npos) << message(v);
  v = ok;
  v[1].slopeMinDegrees = 50.0f;
  v[1].slopeMaxDegrees = 40.0f;
  EXPECT_NE(message(v).find("slope-min-deg 50 is above slope-max-deg 40"), std::string::npos) << message(v);
  v = ok;
  v[0].colour = {0.5f, 1.5f, 0.0f};
  EXPECT_NE(message(v).find("material layer 'sand': colour"), std::string::npos) << message(v);
  EXPECT_TRUE(isValidMaterialName("Snow_2-high"));
  EXPECT_FALSE(isValidMaterialName("snow.png"));
  EXPECT_FALSE(isValidMaterialName("a/b"));
}

TEST(MaterialValidation, DocumentChecksMasksAgainstTheNodes) {
  Document d = testutil::oneNode("fbm", 33, 33);
  ASSERT_TRUE(d.addNode("hydraulic")) << "an erosion node with flow/deposition ports";
  const std::string erode = d.nodes.back().id;
  MaterialLayer wet = layer("wet");
  wet.mask = PortRef::parse(erode + ":flow");
  d.materials = {layer("grass"), wet};
  EXPECT_TRUE(d.validate()) << d.validate().error().describe();
  d.materials[1].mask = PortRef::parse("nosuch:flow");
  ASSERT_FALSE(d.validate());
  EXPECT_NE(d.validate().error().message().find("material layer 'wet': mask 'nosuch:flow'"), std::string::npos)
      << d.validate().error().message();
  d.materials[1].mask = PortRef::parse("fbm:flow");
  ASSERT_FALSE(d.validate());
  EXPECT_NE(d.validate().error().message().find("has no port 'flow'"), std::string::npos)
      << d.validate().error().message();
  d.materials[1].mask = PortRef::parse(erode + ":flow");
  d.materials[1].opacity = 3.0f;
  EXPECT_FALSE(d.validate());
  // Materials take part in equality.
  Document e = d;
  EXPECT_EQ(e, d);
  e.materials[1].invertMask = true;
  EXPECT_NE(e, d);
}

TEST(MaterialMasks, OutputsAndPointersFollowTheLayers) {
  Document d = testutil::oneNode("fbm", 33, 33);
  ASSERT_TRUE(d.addNode("hydraulic"));
  const std::string erode = d.nodes.back().id;
  MaterialLayer a = layer("a"), b = layer("b"), c = layer("c"), e = layer("e");
  b.mask = PortRef::parse(erode + ":deposition");
  e.mask = PortRef::parse(erode + ":flow");
  d.materials = {a, b, c, e};
  const auto outs = materialMaskOutputs(d);
  ASSERT_EQ(outs.size(), 2u);
  EXPECT_EQ(outs[0], b.mask);
  EXPECT_EQ(outs[1], e.mask);
  EvalOptions opt;
  opt.outputs = {PortRef::parse("fbm")};  // something else first
  opt.outputs.insert(opt.outputs.end(), outs.begin(), outs.end());
  auto r = evaluate(d, opt);
  ASSERT_TRUE(r) << r.error().describe();
  const auto masks = layerMasks(d, r->outputs, 1);
  ASSERT_EQ(masks.size(), 4u);
  EXPECT_EQ(masks[0], nullptr);
  EXPECT_EQ(masks[1], r->outputs[1].get());
  EXPECT_EQ(masks[2], nullptr);
  EXPECT_EQ(masks[3], r->outputs[2].get());
  // A disabled mask node is not evaluated: its layer has no mask.
  d.nodes.back().enabled = false;
  EXPECT_TRUE(materialMaskOutputs(d).empty());
  EXPECT_EQ(layerMasks(d, {}, 0), std::vector<const Heightmap*>(4, nullptr));
}

// A window of the world (a tile, Python's window=) is coloured as the world is there: the tint's noise is sampled
// at world positions, not from the window's corner.
TEST(MaterialAlbedo, AWindowsColourIsTheWorldsThere) {
  Document d = testutil::oneNode("fbm", 65, 65);
  MaterialLayer a = layer("a"), b = layer("b");
  a.tint = 0.5f;
  a.noiseScaleMetres = 20.0f;
  b.tint = 0.3f;
  b.slopeMinDegrees = 10.0f;
  d.materials = {a, b};
  auto whole = evaluate(d);
  ASSERT_TRUE(whole) << whole.error().describe();
  const std::vector<float> all = materialAlbedo(d.materials, d.terrain, *whole->heightmap, {});
  EvalOptions opt;
  opt.window = TileRect{17, 9, 30, 40};
  auto part = evaluate(d, opt);
  ASSERT_TRUE(part) << part.error().describe();
  const Heightmap& m = *part->heightmap;
  ASSERT_EQ(m.originX(), 17);
  const std::vector<float> win = materialAlbedo(d.materials, d.terrain, m, {});
  // Slopes at the window's edge see one side only: compare its interior.
  double worst = 0.0;
  for (int y = 1; y + 1 < m.height(); ++y)
    for (int x = 1; x + 1 < m.width(); ++x)
      for (int k = 0; k < 3; ++k) {
        const float v = win[(std::size_t(y) * std::size_t(m.width()) + std::size_t(x)) * 3 + std::size_t(k)];
        const float w = all[(std::size_t(y + 9) * 65 + std::size_t(x + 17)) * 3 + std::size_t(k)];
        worst = std::max(worst, double(std::abs(v - w)));
      }
  EXPECT_LT(worst, 1e-6) << "the window's tint starts again at its corner";
}

TEST(MaterialAttributes, WriteOnlyNonDefaultsAndReadThemBack) {
  MaterialLayer m = layer("scree");
  m.colour = {0.29f, 0.45f, 0.2f};
  m.slopeMinDegrees = 30.5f;
  m.noise = 0.1f;
  m.mask = PortRef::parse("erode:deposition");
  m.invertMask = true;
  const auto attrs = materialAttributes(m);
  std::vector<std::string> keys;
  for (const auto& [k, v] : attrs) keys.emplace_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "colour", "slope-min-deg", "noise", "mask", "invert-mask"}));
  EXPECT_EQ(attrs[1].second, "0.29 0.45 0.2");
  EXPECT_EQ(attrs[3].second, "0.1");
  MaterialLayer back;
  for (const auto& [k, v] : attrs) EXPECT_TRUE(setMaterialAttribute(back, k, v)) << k;
  EXPECT_EQ(back, m);
  auto st = setMaterialAttribute(back, "opacity", "2");
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().message(), "opacity=\"2\": must be a number between 0 and 1");
  EXPECT_FALSE(setMaterialAttribute(back, "colour", "1 1"));
  EXPECT_FALSE(setMaterialAttribute(back, "colour", "1 1 1 1"));
  EXPECT_FALSE(setMaterialAttribute(back, "name", "a b"));
  EXPECT_FALSE(setMaterialAttribute(back, "invert-mask", "yes"));
  EXPECT_NE(setMaterialAttribute(back, "opacty", "1").error().message().find("unknown material attribute 'opacty'"),
            std::string::npos);
}

TEST(MaterialQuantise, LargestRemainderSumsTo255) {
  std::array<std::uint8_t, 2> two{};
  quantiseWeights(std::array<float, 2>{0.5f, 0.5f}, two);
  EXPECT_EQ(two[0], 128);  // 127.5 each: the tie goes to the earlier layer
  EXPECT_EQ(two[1], 127);
  std::array<std::uint8_t, 3> three{};
  quantiseWeights(std::array<float, 3>{1.0f / 3.0f, 1.0f / 3.0f, 1.0f / 3.0f}, three);
  EXPECT_EQ(three[0] + three[1] + three[2], 255);
  EXPECT_EQ(three[0], 85);
  std::array<std::uint8_t, 3> skew{};
  quantiseWeights(std::array<float, 3>{0.1f, 0.2f, 0.7f}, skew);  // 25.5, 51, 178.5
  EXPECT_EQ(skew[0] + skew[1] + skew[2], 255);
  EXPECT_EQ(skew[1], 51);
  // Every sample of a busy terrain.
  const auto w = weightsOf(busyLayers(), hills());
  const std::size_t n = std::size_t(kN * kN);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<float, 4> v{};
    std::array<std::uint8_t, 4> q{};
    for (std::size_t l = 0; l < 4; ++l) v[l] = w.weights[l * n + i];
    quantiseWeights(v, q);
    int sum = 0;
    for (std::size_t l = 0; l < 4; ++l) {
      sum += q[l];
      ASSERT_LE(std::abs(float(q[l]) - v[l] * 255.0f), 1.0f);
    }
    ASSERT_EQ(sum, 255) << i;
  }
}

// The <layer> table of docs/file-format.md comes from the field table. To regenerate it:
//   OROGEN_UPDATE_DOCS=1 OROGEN_SOURCE_DIR=$PWD build/tests/core/core_tests --gtest_filter='MaterialFields.*'
TEST(MaterialFields, FileFormatDocIsUpToDate) {
  const char* src = std::getenv("OROGEN_SOURCE_DIR");
  if (!src) GTEST_SKIP() << "OROGEN_SOURCE_DIR not set";
  const std::string path = std::string(src) + "/docs/file-format.md";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in.good()) << "cannot read " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  std::string doc = ss.str();
  const std::string begin = "<!-- material fields: generated by materialFieldsMarkdown() -->\n",
                    end = "<!-- end material fields -->";
  const auto b = doc.find(begin), e = doc.find(end);
  ASSERT_TRUE(b != std::string::npos && e != std::string::npos && e > b) << "markers missing in " << path;
  const std::string table = materialFieldsMarkdown();
  if (std::getenv("OROGEN_UPDATE_DOCS")) {
    doc.replace(b + begin.size(), e - b - begin.size(), table);
    std::ofstream out(path, std::ios::binary);
    out << doc;
    ASSERT_TRUE(out.good());
    return;
  }
  EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), table)
      << "docs/file-format.md is stale: regenerate it (see this test's comment)";
}

}  // namespace
}  // namespace orogen
