// Golden images: every built-in preset, evaluated at 129x129 and rendered at 320x180 with its default view,
// compared with tests/golden/PRESET.png (RMSE tolerance for driver rounding).
//
// Regenerate after an intended change (new look, changed preset), then look at the pictures before committing:
//   OROGEN_UPDATE_GOLDEN=1 build/tests/render/render_tests --gtest_filter='Golden*'
// (with VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json, as ctest sets it).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <filesystem>

#include "core/evaluator.hpp"
#include "core/materials/materials.hpp"
#include "io/export.hpp"
#include "io/presets.hpp"
#include "render/headless.hpp"
#include "render_test_util.hpp"

namespace orogen::render::test {
namespace {

namespace fs = std::filesystem;

constexpr double kMaxRmse = 2.0;  // 0..255 units

fs::path goldenDir() { return OROGEN_GOLDEN_DIR; }

bool readPng(const fs::path& path, Image& img) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) return false;
  const OIIO::ImageSpec& spec = in->spec();
  img.width = std::uint32_t(spec.width);
  img.height = std::uint32_t(spec.height);
  std::vector<std::uint8_t> rgb(std::size_t(spec.width) * std::size_t(spec.height) * 3);
  const bool ok = in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data());
  in->close();
  img.rgba.assign(rgb.size() / 3 * 4, 255);
  for (std::size_t i = 0; i < rgb.size() / 3; ++i)
    for (int c = 0; c < 3; ++c) img.rgba[i * 4 + std::size_t(c)] = rgb[i * 3 + std::size_t(c)];
  return ok;
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, PresetMatchesItsGoldenImage) {
  const std::string name = GetParam();
  auto project = io::loadPreset(name);
  ASSERT_TRUE(project.ok()) << project.error().describe();
  Document doc = project->document;
  doc.terrain.width = doc.terrain.height = 129;
  EvalOptions eo;
  eo.outputs = doc.waterSources();  // lakes and rivers, drawn as water as orogen render does
  const std::size_t waterPorts = eo.outputs.size();
  for (PortRef& m : materialMaskOutputs(doc)) eo.outputs.push_back(std::move(m));  // and the layers' masks
  auto result = evaluate(doc, eo);
  ASSERT_TRUE(result.ok()) << result.error().describe();
  RenderRequest req;
  req.width = 320;
  req.height = 180;
  req.view = project->view ? *project->view : ViewSettings{};
  if (doc.terrain.hasSea) req.seaLevelMetres = doc.terrain.seaLevelMetres;
  req.water = waterSurface(std::span(result->outputs).first(waterPorts));
  if (!doc.materials.empty())
    req.albedo = std::make_shared<const std::vector<float>>(materialAlbedo(
        doc.materials, doc.terrain, *result->heightmap, layerMasks(doc, result->outputs, waterPorts)));
  const Image img = renderOffscreen(context(), *result->heightmap, req).image;
  maybeSave(img, "golden-" + name);
  const fs::path golden = goldenDir() / (name + ".png");
  if (std::getenv("OROGEN_UPDATE_GOLDEN")) {
    ASSERT_TRUE(io::writeRgbaPng(golden, int(img.width), int(img.height), img.rgba).ok());
    GTEST_SKIP() << "wrote " << golden;
  }
  Image want;
  ASSERT_TRUE(readPng(golden, want)) << "missing golden " << golden << " (regenerate: see golden_test.cpp)";
  ASSERT_EQ(want.width, img.width);
  ASSERT_EQ(want.height, img.height);
  EXPECT_LE(rmse(img, want), kMaxRmse) << "differs from " << golden << "; if intended, regenerate (golden_test.cpp)";
}

INSTANTIATE_TEST_SUITE_P(Presets, Golden, ::testing::ValuesIn(io::presetNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

}  // namespace
}  // namespace orogen::render::test
