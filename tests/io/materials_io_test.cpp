// Material layers in project files (round trip, canonical form, errors with lines) and the splat-map export
// (normalised 8-bit weights, layer order, files, errors).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "core/document.hpp"
#include "core/materials/materials.hpp"
#include "core/shading.hpp"
#include "io/io_test_util.hpp"
#include "io/png_codec.hpp"
#include "io/presets.hpp"
#include "io/project.hpp"
#include "io/export.hpp"
#include "io/splat_export.hpp"

namespace orogen::io {
namespace {
namespace fs = std::filesystem;
using test::slurp;
using test::spit;

MaterialLayer layer(std::string name) {
  MaterialLayer m;
  m.name = std::move(name);
  return m;
}

Document layeredDocument() {
  Document d;
  d.terrain.width = 33;
  d.terrain.height = 33;
  EXPECT_TRUE(d.addNode("fbm"));
  EXPECT_TRUE(d.addNode("hydraulic"));
  MaterialLayer grass = layer("grass"), rock = layer("rock"), scree = layer("scree");
  grass.colour = {0.29f, 0.45f, 0.2f};
  grass.tint = 0.15f;
  rock.colour = {0.42f, 0.38f, 0.35f};
  rock.slopeMinDegrees = 35.0f;
  rock.slopeSoftDegrees = 6.0f;
  rock.noise = 0.3f;
  rock.noiseScaleMetres = 25.5f;
  scree.mask = PortRef::parse("hydraulic:deposition");
  scree.invertMask = true;
  scree.heightMinMetres = -12.5f;
  scree.heightMaxMetres = 1800.0f;
  scree.opacity = 0.8f;
  d.materials = {grass, rock, scree};
  return d;
}

TEST(ProjectMaterials, RoundTripIsByteIdenticalAndWritesOnlyNonDefaults) {
  const Document d = layeredDocument();
  const std::string xml = projectToXml(d);
  EXPECT_NE(xml.find("  <materials>\n"
                     "    <layer name=\"grass\" colour=\"0.29 0.45 0.2\" tint=\"0.15\"/>\n"
                     "    <layer name=\"rock\" colour=\"0.42 0.38 0.35\" slope-min-deg=\"35\" slope-soft-deg=\"6\" "
                     "noise=\"0.3\" noise-scale-m=\"25.5\"/>\n"
                     "    <layer name=\"scree\" colour=\"0.5 0.5 0.5\" height-min-m=\"-12.5\" height-max-m=\"1800\" "
                     "opacity=\"0.8\" mask=\"hydraulic:deposition\" invert-mask=\"true\"/>\n"
                     "  </materials>\n"),
            std::string::npos)
      << xml;
  auto p = parseProject(xml, "m.xml");
  ASSERT_TRUE(p) << p.error().describe();
  EXPECT_EQ(p->document.materials, d.materials);
  EXPECT_EQ(p->document, d);
  EXPECT_EQ(projectToXml(p->document), xml);
  // No layers: no element, and an old file loads with none.
  Document none = d;
  none.materials.clear();
  const std::string plain = projectToXml(none);
  EXPECT_EQ(plain.find("materials"), std::string::npos);
  auto q = parseProject(plain, "n.xml");
  ASSERT_TRUE(q);
  EXPECT_TRUE(q->document.materials.empty());
}

TEST(ProjectMaterials, AMaskMayNameTheNodeByItsDisplayNameAndIsSavedById) {
  Document d = layeredDocument();
  d.nodes[1].name = "Erode";
  std::string xml = projectToXml(d);
  const std::string by = "mask=\"hydraulic:deposition\"";
  xml.replace(xml.find(by), by.size(), "mask=\"Erode:deposition\"");
  auto p = parseProject(xml, "m.xml");
  ASSERT_TRUE(p) << p.error().describe();
  EXPECT_EQ(p->document.materials[2].mask.text(), "hydraulic:deposition");
}

std::string errorOf(const std::string& layers) {
  const std::string xml = std::string("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<orogen-project version=\"2\">\n") +
                          "  <terrain width=\"33\" height=\"33\"/>\n" +
                          "  <node id=\"erode\" type=\"hydraulic\"/>\n" + layers + "</orogen-project>\n";
  auto p = parseProject(xml, "t.xml");
  EXPECT_FALSE(p) << "expected an error for:\n" << xml;
  return p ? std::string() : p.error().describe();
}

TEST(ProjectMaterials, ErrorsNameFileLineLayerAndField) {
  const std::string open = "  <materials>\n    <layer name=\"grass\"/>\n";  // lines 5 and 6
  EXPECT_EQ(errorOf(open + "    <layer name=\"rock\" opacty=\"1\"/>\n  </materials>\n"),
            "t.xml:7: <layer>: unknown attribute 'opacty' (known: name, colour, tint, height-min-m, height-max-m, "
            "height-soft-m, slope-min-deg, slope-max-deg, slope-soft-deg, noise, noise-scale-m, opacity, mask, "
            "invert-mask)");
  EXPECT_EQ(errorOf(open + "    <layer name=\"rock\" opacity=\"1.5\"/>\n  </materials>\n"),
            "t.xml:7: material layer 'rock': opacity=\"1.5\": must be a number between 0 and 1");
  EXPECT_EQ(errorOf(open + "\n    <layer name=\"rock.png\"/>\n  </materials>\n"),
            "t.xml:8: material layer 'rock.png': name=\"rock.png\": use 1-40 letters, digits, '_' or '-' (it names "
            "the splat-map files)");
  EXPECT_EQ(errorOf(open + "    <layer name=\"grass\"/>\n  </materials>\n"), "t.xml:7: material layer 'grass': duplicate name");
  EXPECT_EQ(errorOf(open + "    <layer colour=\"1 1 1\"/>\n  </materials>\n"), "t.xml:7: <layer> needs a name attribute");
  EXPECT_EQ(errorOf(open + "    <layer name=\"snow\" height-min-m=\"3000\" height-max-m=\"2000\"/>\n  </materials>\n"),
            "t.xml:7: material layer 'snow': height-min-m 3000 is above height-max-m 2000");
  EXPECT_EQ(errorOf(open + "    <layer name=\"wet\" mask=\"erode:fl0w\"/>\n  </materials>\n"),
            "t.xml:7: material layer 'wet': mask 'erode:fl0w': a hydraulic node has no port 'fl0w' (ports: height, "
            "flow, erosion, deposition)");
  EXPECT_EQ(errorOf(open + "    <layer name=\"wet\" mask=\"river\"/>\n  </materials>\n").rfind(
                "t.xml:7: material layer 'wet': mask 'river': no node with id or name 'river'", 0),
            0u);
  EXPECT_EQ(errorOf(open + "    <layer name=\"wet\" colour=\"1 0.5\"/>\n  </materials>\n"),
            "t.xml:7: material layer 'wet': colour=\"1 0.5\": must be three numbers between 0 and 1 (\"R G B\")");
  EXPECT_EQ(errorOf(open + "    <tile name=\"x\"/>\n  </materials>\n"),
            "t.xml:7: unknown element <tile> inside <materials> (allowed: <layer>)");
  EXPECT_EQ(errorOf(open + "  </materials>\n  <materials/>\n"), "t.xml:8: duplicate element <materials>");
  EXPECT_EQ(errorOf("  <materials kind=\"x\"/>\n"), "t.xml:5: <materials>: unknown attribute 'kind' (known: )");
}

// ---- splat maps ----------------------------------------------------------------------------------------

struct SplatExport : test::TempDirTest {};

constexpr int kN = 48;

Heightmap rampAndFlat() {
  // West half flat at 100 m, east half a 60-degree ramp rising eastwards; 10 m spacing, max height 2000 m.
  Heightmap m(kN, kN, {10.0 * (kN - 1), 2000.0});
  const double rise = 10.0 * std::tan(60.0 * M_PI / 180.0);
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) m.at(x, y) = float((x < kN / 2 ? 100.0 : 100.0 + (x - kN / 2 + 1) * rise) / 2000.0);
  return m;
}

std::vector<MaterialLayer> sixLayers() {
  MaterialLayer rock = layer("rock");
  rock.slopeMinDegrees = 40.0f;
  MaterialLayer a = layer("a_soft"), b = layer("b-band"), c = layer("c"), e = layer("e"), f = layer("f");
  a.opacity = 0.37f;
  b.opacity = 0.51f;
  c.noise = 0.5f;  // soft edge 20..40 degrees: full on the flat, none on the ramp
  c.slopeMaxDegrees = 30.0f;
  c.slopeSoftDegrees = 20.0f;
  c.opacity = 0.29f;
  e.opacity = 0.13f;
  f.opacity = 0.0f;
  return {layer("base"), rock, a, b, c, e, f};
}

TerrainSettings terrainOf(const Heightmap& m) {
  TerrainSettings t;
  t.width = m.width();
  t.height = m.height();
  t.sizeMetres = m.extent().sizeMetres;
  t.maxHeightMetres = m.extent().maxHeightMetres;
  return t;
}

PngBytes read(const fs::path& p) {
  auto r = readPngBytes(p);
  EXPECT_TRUE(r) << r.error().describe();
  return r ? *r : PngBytes{};
}

TEST_F(SplatExport, WeightsSumTo255AndFollowTheRules) {
  const Heightmap map = rampAndFlat();
  const auto layers = sixLayers();  // 7 layers: two RGBA files, the second with one unused channel
  const LayerWeights w = computeLayerWeights(layers, terrainOf(map), map, {});
  auto r = exportSplatMaps(layers, w, map, dir / "t");
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(r->files.size(), 2u + 7u + 1u);
  const PngBytes s0 = read(dir / "t_splat0.png"), s1 = read(dir / "t_splat1.png");
  ASSERT_EQ(s0.channels, 4);
  ASSERT_EQ(s1.channels, 4);
  ASSERT_EQ(s0.width, kN);
  ASSERT_EQ(s0.height, kN);
  std::vector<PngBytes> grey;
  for (const MaterialLayer& m : layers) {
    grey.push_back(read(dir / ("t_" + m.name + ".png")));
    ASSERT_EQ(grey.back().channels, 1) << m.name;
    ASSERT_EQ(grey.back().width, kN);
  }
  const std::size_t n = std::size_t(kN) * kN;
  for (std::size_t i = 0; i < n; ++i) {
    int rgbaSum = 0, greySum = 0;
    for (int c = 0; c < 4; ++c) rgbaSum += s0.pixels[i * 4 + std::size_t(c)] + s1.pixels[i * 4 + std::size_t(c)];
    ASSERT_EQ(s1.pixels[i * 4 + 3], 0) << "unused channel";
    for (const PngBytes& g : grey) greySum += g.pixels[i];
    ASSERT_EQ(rgbaSum, 255) << i;
    ASSERT_EQ(greySum, 255) << i;
    for (std::size_t l = 0; l < layers.size(); ++l) {
      const int q = (l < 4 ? s0 : s1).pixels[i * 4 + l % 4];
      ASSERT_EQ(q, grey[l].pixels[i]) << "the RGBA and grey files agree";
      ASSERT_LE(std::abs(float(q) - w.layer(int(l))[i] * 255.0f), 1.0f);
    }
  }
  // Layer 1 (rock, slopes above 40 degrees) in channel G of splat0: none on the flat west half, and full on the
  // 60-degree east half except where later layers cover it (their coverage is the same on both halves).
  const float left = (1.0f - 0.37f) * (1.0f - 0.51f) * (1.0f - 0.13f);  // c's slope rule is 0 at 60 degrees
  for (int y = 0; y < kN; ++y) {
    for (int x = 0; x < kN / 2 - 1; ++x) ASSERT_EQ(s0.pixels[std::size_t(y * kN + x) * 4 + 1], 0) << x;
    for (int x = kN / 2 + 1; x < kN; ++x)
      ASSERT_NEAR(s0.pixels[std::size_t(y * kN + x) * 4 + 1], left * 255.0f, 1.0f) << x;
  }
}

TEST_F(SplatExport, SteepLayerIsFullOnTheRampAndZeroOnTheFlatAlone) {
  const Heightmap map = rampAndFlat();
  MaterialLayer rock = layer("rock");
  rock.slopeMinDegrees = 40.0f;
  const std::vector<MaterialLayer> layers = {layer("grass"), rock};
  const LayerWeights w = computeLayerWeights(layers, terrainOf(map), map, {});
  ASSERT_TRUE(exportSplatMaps(layers, w, map, dir / "s"));
  const PngBytes rockGrey = read(dir / "s_rock.png"), grassGrey = read(dir / "s_grass.png");
  const PngBytes s0 = read(dir / "s_splat0.png");
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) {
      const std::size_t i = std::size_t(y * kN + x);
      if (x < kN / 2 - 1) {
        ASSERT_EQ(rockGrey.pixels[i], 0);
        ASSERT_EQ(grassGrey.pixels[i], 255);
      } else if (x > kN / 2) {
        ASSERT_EQ(rockGrey.pixels[i], 255);
        ASSERT_EQ(grassGrey.pixels[i], 0);
      }
      ASSERT_EQ(s0.pixels[i * 4 + 0], grassGrey.pixels[i]);
      ASSERT_EQ(s0.pixels[i * 4 + 1], rockGrey.pixels[i]);
      ASSERT_EQ(s0.pixels[i * 4 + 2], 0);
      ASSERT_EQ(s0.pixels[i * 4 + 3], 0);
    }
  // Row 0 is north, as the heightmap: a north-south split shows it.
  Heightmap ns(kN, kN, map.extent());
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) ns.at(x, y) = y < kN / 2 ? 0.9f : 0.1f;
  MaterialLayer high = layer("high");
  high.heightMinMetres = 1000.0f;
  const std::vector<MaterialLayer> hl = {layer("low"), high};
  ASSERT_TRUE(exportSplatMaps(hl, computeLayerWeights(hl, terrainOf(ns), ns, {}), ns, dir / "ns"));
  const PngBytes h = read(dir / "ns_high.png");
  EXPECT_EQ(h.pixels[0], 255) << "north-west corner: high";
  EXPECT_EQ(h.pixels[std::size_t(kN * kN - 1)], 0) << "south-east corner: low";
  SplatExportOptions flip;
  flip.flipY = true;
  ASSERT_TRUE(exportSplatMaps(hl, computeLayerWeights(hl, terrainOf(ns), ns, {}), ns, dir / "fl", flip));
  EXPECT_EQ(read(dir / "fl_high.png").pixels[0], 0) << "flipY: row 0 is south";
}

TEST_F(SplatExport, SidecarNamesTheLayersInFileOrder) {
  const Heightmap map = rampAndFlat();
  const auto layers = sixLayers();
  ASSERT_TRUE(exportSplatMaps(layers, computeLayerWeights(layers, terrainOf(map), map, {}), map, dir / "alps"));
  const auto j = nlohmann::json::parse(slurp(dir / "alps.json"));
  EXPECT_EQ(j["kind"], "splat-maps");
  EXPECT_EQ(j["width"], kN);
  EXPECT_EQ(j["height"], kN);
  EXPECT_DOUBLE_EQ(j["size_m"]["x"].get<double>(), 10.0 * (kN - 1));
  EXPECT_DOUBLE_EQ(j["max_height_setting_m"].get<double>(), 2000.0);
  EXPECT_EQ(j["orientation"]["row0"], "north");
  ASSERT_EQ(j["splat_files"], (nlohmann::json{"alps_splat0.png", "alps_splat1.png"}));
  ASSERT_EQ(j["layers"].size(), layers.size());
  const char* channels[] = {"r", "g", "b", "a"};
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const auto& e = j["layers"][l];
    EXPECT_EQ(e["index"], l);
    EXPECT_EQ(e["name"], layers[l].name);
    EXPECT_EQ(e["splat_file"], l < 4 ? "alps_splat0.png" : "alps_splat1.png");
    EXPECT_EQ(e["channel"], channels[l % 4]);
    EXPECT_EQ(e["weight_file"], "alps_" + layers[l].name + ".png");
    EXPECT_TRUE(fs::exists(dir / e["weight_file"].get<std::string>()));
  }
  EXPECT_TRUE(j["engines"].contains("unity"));
  EXPECT_TRUE(j["engines"].contains("unreal"));
}

TEST_F(SplatExport, ClearErrorsAndNothingWritten) {
  const Heightmap map = rampAndFlat();
  std::vector<MaterialLayer> layers = {layer("grass"), layer("bad name")};
  const auto w = computeLayerWeights(layers, terrainOf(map), map, {});
  auto r = exportSplatMaps(layers, w, map, dir / "x");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind(), Error::Kind::Usage);
  EXPECT_NE(r.error().message().find("name 'bad name' is not valid"), std::string::npos) << r.error().message();
  layers[1].name = "splat1";
  auto s = checkSplatExport(layers, dir / "x");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message().find("'splat1' is taken by the RGBA splat file x_splat1.png"), std::string::npos)
      << s.error().message();
  layers[1].name = "rock";
  EXPECT_TRUE(checkSplatExport(layers, dir / "x"));
  auto none = checkSplatExport({}, dir / "x");
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message().find("no material layers"), std::string::npos);
  auto folder = checkSplatExport(layers, dir / "missing" / "x");
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().kind(), Error::Kind::Usage);
  EXPECT_NE(folder.error().message().find("does not exist"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST_F(SplatExport, ColourMapPaintsTheLayersAlbedo) {
  const Heightmap map = rampAndFlat();
  MaterialLayer red = layer("red"), blue = layer("blue");
  red.colour = {1.0f, 0.0f, 0.0f};
  blue.colour = {0.0f, 0.0f, 1.0f};
  blue.slopeMinDegrees = 40.0f;
  const std::vector<MaterialLayer> layers = {red, blue};
  const LayerWeights w = computeLayerWeights(layers, terrainOf(map), map, {});
  const std::vector<float> albedo = layerAlbedo(layers, w, 1, map.spacingMetres());
  ViewSettings view;
  auto r = exportColourMap(map, dir / "c.png", view, false, nullptr, true, std::nullopt, albedo);
  ASSERT_TRUE(r) << r.error().describe();
  const PngBytes c = read(dir / "c.png");
  ASSERT_EQ(c.channels, 3);
  const auto px = [&](int x, int y, int k) { return int(c.pixels[std::size_t(y * kN + x) * 3 + std::size_t(k)]); };
  EXPECT_EQ(px(2, 5, 0), 255);  // flat: red
  EXPECT_EQ(px(2, 5, 2), 0);
  EXPECT_EQ(px(kN - 3, 5, 0), 0);  // the 60-degree ramp: blue
  EXPECT_EQ(px(kN - 3, 5, 2), 255);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "c.png.json"))["shading"], "materials");
  // Lit: the flat part takes the sun and sky light as the palette does (shadeAlbedo, the shader's twin).
  ASSERT_TRUE(exportColourMap(map, dir / "lit.png", view, true, nullptr, false, std::nullopt, albedo));
  const PngBytes lit = read(dir / "lit.png");
  const Rgb want = shadeAlbedo(view, Rgb{1.0f, 0.0f, 0.0f}, Normal{0.0f, 1.0f, 0.0f});
  EXPECT_NEAR(lit.pixels[std::size_t(5 * kN + 2) * 3], want[0] * 255.0f, 1.0f);
  EXPECT_GT(want[0], view.ambient + 0.2f);
}

TEST(PresetMaterials, AlpineAndVolcanicIslandCarryTheIssuesLayers) {
  const auto names = [](std::string_view preset) {
    auto p = loadPreset(preset);
    EXPECT_TRUE(p) << preset;
    std::vector<std::string> out;
    if (p)
      for (const MaterialLayer& m : p->document.materials) out.push_back(m.name);
    return out;
  };
  const auto has = [](const std::vector<std::string>& v, std::string_view n) {
    return std::find(v.begin(), v.end(), n) != v.end();
  };
  const auto alpine = names("alpine");
  EXPECT_GE(alpine.size(), 4u);
  for (const char* n : {"grass", "rock", "scree", "snow"}) EXPECT_TRUE(has(alpine, n)) << n;
  const auto island = names("volcanic-island");
  for (const char* n : {"sand", "grass", "rock", "ash"}) EXPECT_TRUE(has(island, n)) << n;
}

}  // namespace
}  // namespace orogen::io
