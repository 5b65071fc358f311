// Image layers of the sculpt and paint nodes (issue 29 item 6, core/sculpt/layer.hpp) through a loader set
// here: the paint mask starts at the layer, the sculpt layer adds (v - 0.5) * 2 * layer_scale metres, the
// delta port reads back through the layer, the layer is bilinear in world space and exact on tiles, an empty
// layer leaves the bits alone, and bad files are refused naming the node, the parameter and the file. The real
// PNG/EXR round trips are tests/io/sculpt_bake_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "core/image_source.hpp"
#include "core/sculpt/layer.hpp"
#include "sculpt_test_util.hpp"

namespace orogen {
namespace {

using sculpttest::sameBits;
using sculpttest::strokeDoc;

// Images by name for the loader; any other name is "no such file", as the real loader says.
struct LayerFiles {
  ImageLoader previous = imageLoader();
  std::map<std::string, Heightmap> files;
  LayerFiles() {
    setImageLoader([this](const ImageLoadRequest& r) -> Result<Heightmap> {
      auto it = files.find(r.path);
      if (it == files.end()) return std::move(Error("no such file").inFile(r.path));
      return it->second;
    });
  }
  ~LayerFiles() { setImageLoader(previous); }
};

// A smooth 0..1 pattern of w x h samples.
Heightmap pattern(int w, int h) {
  Heightmap m(w, h, WorldExtent{1.0, 0.0});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      m.at(x, y) = float(0.5 + 0.45 * std::sin(0.37 * x + 0.11 * y) * std::cos(0.23 * y - 0.05 * x));
  return m;
}

EvalResult run(const Document& d, std::vector<PortRef> outputs, int threads = 2) {
  EvalOptions opt;
  opt.threads = threads;
  opt.outputs = std::move(outputs);
  auto r = evaluate(d, opt);
  EXPECT_TRUE(r) << r.error().describe();
  return r ? std::move(r).value() : EvalResult{};
}

Document layerDoc(const char* type, const std::string& strokes, const std::string& layer, int w = 97, int h = 71) {
  Document d = strokeDoc(type, strokes, w, h);
  EXPECT_TRUE(d.nodes.back().params.setText("layer", layer));
  return d;
}

TEST(PaintLayer, TheMaskStartsAtTheLayerSampleForSample) {
  LayerFiles files;
  files.files["m.png"] = pattern(97, 71);
  const EvalResult r = run(layerDoc("paint", "", "m.png"), {PortRef{"subject", "mask"}});
  ASSERT_EQ(r.outputs.size(), 1u);
  EXPECT_TRUE(sameBits(*r.outputs[0], files.files["m.png"]));
  // Strokes apply on top, and the mask stays in 0..1.
  const EvalResult painted = run(layerDoc("paint", "paint r=1500 s=1: 5000 3500", "m.png"), {PortRef{"subject", "mask"}});
  const Heightmap& m = *painted.outputs[0];
  EXPECT_EQ(m.at(48, 35), 1.0f);
  EXPECT_EQ(m.at(2, 2), files.files["m.png"].at(2, 2));
}

TEST(PaintLayer, ASmallerLayerIsBilinearCornerToCornerAndValuesClampToZeroOne) {
  LayerFiles files;
  Heightmap img(3, 2);  // spans the 97 x 71 world: column c at x = 48 c, row r at y = 70 r
  const float v[6] = {0.0f, 1.0f, 0.25f, 0.5f, 1.5f, -2.0f};
  for (int i = 0; i < 6; ++i) img.at(i % 3, i / 3) = v[i];
  files.files["s.exr"] = img;
  const EvalResult r = run(layerDoc("paint", "", "s.exr"), {PortRef{"subject", "mask"}});
  const Heightmap& m = *r.outputs[0];
  EXPECT_EQ(m.at(0, 0), 0.0f);
  EXPECT_EQ(m.at(48, 0), 1.0f);
  EXPECT_EQ(m.at(96, 70), 0.0f);  // -2 clamped
  EXPECT_EQ(m.at(48, 70), 1.0f);  // 1.5 clamped
  EXPECT_FLOAT_EQ(m.at(24, 0), 0.5f);
  EXPECT_FLOAT_EQ(m.at(24, 35), 0.5f * (0.5f + 0.75f));  // top 0.5, bottom (0.5 + 1) / 2
}

TEST(SculptLayer, TheLayerAddsItsHeightsBeforeTheStrokes) {
  LayerFiles files;
  files.files["d.png"] = pattern(97, 71);
  Document d = layerDoc("sculpt", "", "d.png");
  ASSERT_TRUE(d.applySetting("subject.layer_scale=40"));
  const EvalResult r = run(d, {PortRef{"base", {}}});
  const Heightmap &out = *r.heightmap, &in = *r.outputs[0];
  const double maxH = d.terrain.maxHeightMetres;
  for (int y = 0; y < 71; ++y)
    for (int x = 0; x < 97; ++x) {
      const double want = in.at(x, y) * maxH + (double(files.files["d.png"].at(x, y)) - 0.5) * 80.0;
      ASSERT_NEAR(out.at(x, y) * maxH, want, 1e-3) << x << "," << y;
    }
  // Erase restores the layered input, not the bare one.
  const EvalResult erased = run(layerDoc("sculpt", "raise r=3000 s=50: 5000 3500; erase r=4000 f=0 s=1: 5000 3500", "d.png"), {});
  const EvalResult layered = run(layerDoc("sculpt", "", "d.png"), {});
  EXPECT_EQ(erased.heightmap->at(48, 35), layered.heightmap->at(48, 35));
}

// Strokes baked through the delta port and read back through the layer (no file quantisation here: the
// 16-bit PNG round trip is tests/io/sculpt_bake_test.cpp).
TEST(SculptLayer, TheDeltaPortReadsBackThroughTheLayer) {
  LayerFiles files;
  const std::string strokes = "raise r=2000 f=0.6 s=70: 3000 3000, 6000 4000; raise r=800 s=-35: 8000 2000; "
                              "smooth r=1500 s=1 scale=300: 4500 3500";
  Document d = strokeDoc("sculpt", strokes);
  ASSERT_TRUE(d.applySetting("subject.layer_scale=250"));
  const EvalResult baked = run(d, {PortRef{"subject", "delta"}, PortRef{"base", {}}});
  double change = 0.0;
  for (std::size_t i = 0; i < baked.heightmap->sampleCount(); ++i)
    change = std::max(change, std::abs(double(baked.heightmap->data()[i]) - baked.outputs[1]->data()[i]));
  EXPECT_GT(change * d.terrain.maxHeightMetres, 100.0);
  files.files["delta.exr"] = *baked.outputs[0];
  Document reload = layerDoc("sculpt", "", "delta.exr");
  ASSERT_TRUE(reload.applySetting("subject.layer_scale=250"));
  const EvalResult back = run(reload, {});
  double worst = 0.0;
  for (std::size_t i = 0; i < back.heightmap->sampleCount(); ++i)
    worst = std::max(worst, std::abs(double(back.heightmap->data()[i]) - baked.heightmap->data()[i]));
  EXPECT_LT(worst * d.terrain.maxHeightMetres, 1e-3);
  // Beyond +/- layer_scale the delta clips.
  const EvalResult clipped = run(strokeDoc("sculpt", "raise r=1000 f=0 s=150: 5000 3500"), {PortRef{"subject", "delta"}});
  EXPECT_EQ(clipped.outputs[0]->at(48, 35), 1.0f);
  EXPECT_EQ(clipped.outputs[0]->at(0, 0), 0.5f);
}

TEST(SculptLayer, WithoutALayerTheBitsAndTheHeightDoNotDependOnTheDeltaPort) {
  const auto strokes = sculpttest::randomStrokes(sculpt::StrokeSet::Sculpt, 60, 10000.0, 9, 1200.0);
  const Document d = strokeDoc("sculpt", sculpt::formatStrokes(strokes));
  const EvalResult plain = run(d, {});
  const EvalResult withDelta = run(d, {PortRef{"subject", "delta"}}, 3);
  EXPECT_TRUE(sameBits(*plain.heightmap, *withDelta.heightmap));
  Document zero = d;  // a layer of exactly 0.5 everywhere changes nothing, bit for bit
  LayerFiles files;
  files.files["half.png"] = Heightmap(5, 5, {}, 0.5f);
  ASSERT_TRUE(zero.nodes.back().params.setText("layer", "half.png"));
  EXPECT_TRUE(sameBits(*plain.heightmap, *run(zero, {}).heightmap));
}

TEST(SculptLayer, TilesMatchTheWholeWorldBitForBit) {
  LayerFiles files;
  files.files["d.png"] = pattern(41, 29);  // resampled: bilinear at world positions
  files.files["m.png"] = pattern(97, 71);  // the world's size: sample for sample
  const std::string strokes = "raise r=900 s=60: 1000 1000, 5000 4000; smooth r=1200 s=1 scale=400: 2000 5000, 8000 5000; "
                              "erase r=500 s=1: 5000 4000";
  EXPECT_EQ(sculpttest::tilesDiffering(layerDoc("sculpt", strokes, "d.png"), {PortRef{"subject", "delta"}}, 3, 2), 0);
  EXPECT_EQ(sculpttest::tilesDiffering(layerDoc("sculpt", "", "m.png"), {PortRef{"subject", "delta"}}, 2, 3), 0);
  const std::string paint = "paint r=1500 s=0.8: 1000 1000, 9000 2000; smooth r=2000 s=1 scale=500: 2000 5000";
  EXPECT_EQ(sculpttest::tilesDiffering(layerDoc("paint", paint, "d.png"), {PortRef{"subject", "mask"}}, 3, 2), 0);
  EXPECT_EQ(sculpttest::tilesDiffering(layerDoc("paint", "", "m.png"), {PortRef{"subject", "mask"}}, 2, 3), 0);
}

TEST(SculptLayer, BadFilesNameTheNodeTheParameterAndTheFile) {
  LayerFiles files;
  Heightmap nan(4, 4, {}, 0.5f);
  nan.at(2, 1) = NAN;
  files.files["nan.exr"] = nan;
  for (const char* type : {"sculpt", "paint"}) {
    EvalOptions opt;
    opt.outputs = {PortRef{"subject", std::string(type) == "paint" ? "mask" : ""}};
    auto r = evaluate(layerDoc(type, "", "missing.png"), opt);
    ASSERT_FALSE(r) << type;
    EXPECT_EQ(r.error().describe(), "missing.png: node 'subject': parameter 'layer': no such file") << type;
    r = evaluate(layerDoc(type, "", "nan.exr"), opt);
    ASSERT_FALSE(r) << type;
    EXPECT_EQ(r.error().describe(),
              "node 'subject': parameter 'layer': layer 'nan.exr': sample (2, 1) is not a finite number (a 0..1 "
              "image is expected)")
        << type;
  }
  // A layer_scale out of range is refused like any parameter.
  Document d = layerDoc("sculpt", "", "missing.png");
  EXPECT_FALSE(d.applySetting("subject.layer_scale=0"));
}

}  // namespace
}  // namespace orogen
