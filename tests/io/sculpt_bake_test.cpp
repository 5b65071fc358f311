// Sculpt and paint baked to 16-bit PNG and EXR and loaded back through the real loader (issue 29 item 6,
// core/sculpt/layer.hpp): a painted mask and a sculpt node's delta written as `orogen generate --export`
// writes ports (masks: 0..1 over the full 16-bit range, or float), then read by a node with only `layer` set.
// The PNG bakes come back within their quantisation (mask: 1/65535; heights: layer_scale / 32767 m), the EXR
// ones exactly (mask) or within float rounding (heights); missing and damaged files are one line naming the
// node, the parameter and the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/evaluator.hpp"
#include "io/export.hpp"
#include "io/image_import.hpp"
#include "io/io_test_util.hpp"

namespace orogen::io {
namespace {

struct SculptBake : test::TempDirTest {
  void SetUp() override {
    TempDirTest::SetUp();
    registerImageLoader();
  }
  // Hills (id "base") into a `type` node (id "hand") with these strokes and layer: 129² over 4 km, 1000 m.
  Document doc(const char* type, const std::string& strokes, const std::string& layer = {}) const {
    Document d;
    d.terrain.width = d.terrain.height = 129;
    d.terrain.sizeMetres = 4000.0;
    d.terrain.maxHeightMetres = 1000.0;
    d.baseDir = dir.string();
    EXPECT_TRUE(d.addNode("fbm"));
    d.nodes.back().id = "base";
    EXPECT_TRUE(d.addNode(type));
    Node& n = d.nodes.back();
    n.id = "hand";
    n.link(kInputKey) = PortRef{"base", {}};
    EXPECT_TRUE(n.params.setText("strokes", strokes));
    EXPECT_TRUE(n.params.setText("layer", layer));
    d.output = PortRef{"hand", {}};
    return d;
  }
  // The terrain and the node's port `port`.
  EvalResult run(const Document& d, const char* port) const {
    EvalOptions opt;
    opt.outputs = {PortRef{"hand", port}, PortRef{"base", {}}};
    auto r = evaluate(d, opt);
    EXPECT_TRUE(r) << r.error().describe();
    return r ? std::move(r).value() : EvalResult{};
  }
  void bake(const Heightmap& port, const std::string& file) const {
    HeightExportOptions o;
    o.mask = true;  // as generate writes a NODE:PORT export
    o.source = "hand:port";
    auto w = exportHeightmap(port, dir / file, o);
    ASSERT_TRUE(w) << w.error().describe();
  }
};

double largestDifference(const Heightmap& a, const Heightmap& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.sampleCount(); ++i) worst = std::max(worst, std::abs(double(a.data()[i]) - b.data()[i]));
  return worst;
}

TEST_F(SculptBake, APaintedMaskRoundTripsThrough16BitPngAndExr) {
  const std::string strokes = "paint r=700 f=0.5 s=0.7: 1000 1000, 3000 1500; smooth r=900 s=1 scale=150: 2000 1300; "
                              "fill-slope r=900 f=0.2 s=0.5 lo=5 hi=90: 1000 3000; erase r=300 s=0.6: 2500 1500";
  const EvalResult painted = run(doc("paint", strokes), "mask");
  const Heightmap& mask = *painted.outputs[0];
  int partial = 0;
  for (float v : mask.data()) partial += v > 0.01f && v < 0.99f;
  EXPECT_GT(partial, 500);
  bake(mask, "mask.png");
  bake(mask, "mask.exr");
  const EvalResult png = run(doc("paint", "", "mask.png"), "mask");
  EXPECT_LE(largestDifference(*png.outputs[0], mask), 1.0 / 65535.0);
  const EvalResult exr = run(doc("paint", "", "mask.exr"), "mask");
  EXPECT_EQ(largestDifference(*exr.outputs[0], mask), 0.0);
}

TEST_F(SculptBake, SculptStrokesRoundTripThroughTheDeltaPort) {
  const std::string strokes = "raise r=900 f=0.6 s=85: 1000 1000, 3000 1500; raise r=500 s=-70: 2800 3000; "
                              "roughen r=800 s=12 scale=120: 1500 2800; ramp r=300 s=0.5 h=400 h2=600: 500 500, 3500 600";
  const Document d = doc("sculpt", strokes);
  const EvalResult sculpted = run(d, "delta");
  const Heightmap &delta = *sculpted.outputs[0], &in = *sculpted.outputs[1];
  const auto [lo, hi] = std::minmax_element(delta.data().begin(), delta.data().end());
  EXPECT_GT(*lo, 0.0f);  // nothing clipped: every change within +/- layer_scale (100 m)
  EXPECT_LT(*hi, 1.0f);
  EXPECT_GT(largestDifference(*sculpted.heightmap, in) * 1000.0, 80.0);
  bake(delta, "delta.png");
  bake(delta, "delta.exr");
  const double pngMetres = largestDifference(*run(doc("sculpt", "", "delta.png"), "delta").heightmap, *sculpted.heightmap) * 1000.0;
  const double exrMetres = largestDifference(*run(doc("sculpt", "", "delta.exr"), "delta").heightmap, *sculpted.heightmap) * 1000.0;
  std::printf("delta round trip: 16-bit PNG %.5f m, EXR %.6f m (layer_scale 100 m)\n", pngMetres, exrMetres);
  EXPECT_LE(pngMetres, 100.0 / 32767.0);
  EXPECT_LE(exrMetres, 1e-3);
}

TEST_F(SculptBake, MissingAndDamagedLayersNameTheNodeTheParameterAndTheFile) {
  test::spit(dir / "bad.png", "\x89PNG\r\n\x1a\n not really");
  for (const char* type : {"sculpt", "paint"})
    for (const char* file : {"nope.png", "bad.png"}) {
      EvalOptions opt;
      opt.outputs = {PortRef{"hand", std::string(type) == "paint" ? "mask" : ""}};
      auto r = evaluate(doc(type, "", file), opt);
      ASSERT_FALSE(r) << type << " " << file;
      const std::string e = r.error().describe();
      EXPECT_NE(e.find("node 'hand': parameter 'layer': "), std::string::npos) << e;
      EXPECT_NE(e.find(file), std::string::npos) << e;
      EXPECT_EQ(e.find('\n'), std::string::npos) << e;
      EXPECT_EQ(r.error().exitCode(), 1) << e;
    }
}

}  // namespace
}  // namespace orogen::io
