// What loading an image holds (io::probeLoadBytes, the core's ImageProber) against what importHeightmap really
// allocates, for every format with a codec of Orogen's own, and estimateMemory() counting it at the nodes that
// load images (image, stamp, sculpt and paint layers). Its own binary (io_memory_tests): it replaces operator
// new/delete with the counting ones (tests/common/counting_new.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "common/counting_new.hpp"
#include "core/evaluator.hpp"
#include "io/exr_codec.hpp"
#include "io/image_import.hpp"
#include "io/io_test_util.hpp"
#include "io/png_codec.hpp"
#include "io/tiff_codec.hpp"

namespace orogen::io {
namespace {

constexpr int kW = 613, kH = 411;  // not square, so width and height cannot be swapped unseen

struct ImageMemory : test::TempDirTest {
  void SetUp() override {
    TempDirTest::SetUp();
    registerImageLoader();
  }
  std::vector<float> ramp() const {
    std::vector<float> v(std::size_t(kW) * kH);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) v[std::size_t(y) * kW + std::size_t(x)] = float(x + y) / float(kW + kH);
    return v;
  }
  // Writes the ramp as `name` (its extension picks the format).
  std::string write(const std::string& name) const {
    const std::vector<float> f = ramp();
    std::vector<std::uint16_t> u(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) u[i] = std::uint16_t(std::lround(f[i] * 65535.0f));
    const std::filesystem::path p = dir / name;
    if (name.ends_with(".png")) {
      EXPECT_TRUE(writePng(p, kW, kH, 1, 16, u.data()));
    } else if (name.ends_with(".tif")) {
      EXPECT_TRUE(writeTiff(p, kW, kH, 32, f.data()));
    } else if (name.ends_with(".exr")) {
      EXPECT_TRUE(writeExr(p, kW, kH, f.data()));
    }
    if (name.ends_with(".r16")) test::spit(p, std::string(reinterpret_cast<const char*>(u.data()), u.size() * 2));
    if (name.ends_with(".asc")) {
      std::string s = "ncols " + std::to_string(kW) + "\nnrows " + std::to_string(kH) +
                      "\nxllcorner 0\nyllcorner 0\ncellsize 30\nNODATA_value -9999\n";
      char num[32];
      for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
          std::snprintf(num, sizeof num, "%.3f ", double(f[std::size_t(y) * kW + std::size_t(x)]) * 1000.0);
          s += num;
        }
        s += '\n';
      }
      test::spit(p, s);
    }
    return name;
  }
  ImageLoadRequest request(const std::string& name) const {
    ImageLoadRequest r;
    r.path = name;
    r.baseDir = dir.string();
    if (name.ends_with(".r16")) r.rawWidth = kW, r.rawHeight = kH;
    return r;
  }
};

// Declared at least what a load allocates, and not much more (1.25x + 128 KiB), for each format.
TEST_F(ImageMemory, DeclaredBytesCoverWhatEachFormatsLoadAllocates) {
  for (const char* name : {"a.png", "a.tif", "a.exr", "a.r16", "a.asc"}) {
    SCOPED_TRACE(name);
    const ImageLoadRequest req = request(write(name));
    auto declared = probeLoadBytes(req);
    ASSERT_TRUE(declared) << declared.error().describe();
    EXPECT_EQ(orogen::imageLoadBytes(req), *declared) << "the core's prober is io's";
    long long measured = 0;
    {
      Result<Heightmap> map = Error("not run");
      measured = testing::peakBytesDuring([&] { map = importHeightmap(req); });
      ASSERT_TRUE(map) << map.error().describe();
      EXPECT_EQ(map->width(), kW);
      EXPECT_EQ(map->height(), kH);
    }
    std::printf("%s: declared %llu B (%.2f a pixel), measured %lld B (%.2f)\n", name,
                (unsigned long long)*declared, double(*declared) / (kW * kH), measured, double(measured) / (kW * kH));
    EXPECT_GE(double(*declared), double(measured)) << "a load allocates more than probeLoadBytes says";
    EXPECT_LE(double(*declared), 1.25 * double(measured) + 131072.0) << "probeLoadBytes overstates a load";
  }
}

TEST_F(ImageMemory, MissingOrDamagedFilesGiveAnErrorAndNoFigure) {
  EXPECT_FALSE(probeLoadBytes(request("none.png")));
  test::spit(dir / "bad.png", "not a png at all");
  auto bad = probeLoadBytes(request("bad.png"));
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().describe().find("bad.png"), std::string::npos) << bad.error().describe();
  EXPECT_EQ(orogen::imageLoadBytes(request("bad.png")), 0u) << "the run reports the error itself";
}

// estimateMemory() adds the image's load at the node that loads it: a 613 x 411 image on a 65² map dwarfs
// the maps, so the estimate without it would be a fraction of the run's peak.
TEST_F(ImageMemory, EstimatesCountTheImagesNodesLoad) {
  struct Case {
    const char* type;
    std::vector<std::string> settings;
    const char* fileKey;
    const char* port;  // the output that loads the image
  };
  const std::vector<Case> cases = {
      {"image", {}, "path", ""},
      {"stamp", {"shape=image"}, "image", ""},
      {"sculpt", {}, "layer", ""},
      {"paint", {}, "layer", "mask"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.type);
    // A file of its own: the loader keeps a copy of a file it loaded twice, and a copy is not a decode.
    const std::string file = write(std::string("big-") + c.type + ".tif");
    const std::uint64_t load = *probeLoadBytes(request(file));
    Document d;
    d.terrain.width = d.terrain.height = 65;
    d.baseDir = dir.string();
    ASSERT_TRUE(d.addNode(c.type));
    d.nodes.back().id = "n";
    d.output = PortRef{"n", c.port};
    for (const std::string& s : c.settings) ASSERT_TRUE(d.applySetting("n." + s)) << s;
    ASSERT_TRUE(d.nodes.back().params.setText(c.fileKey, file));
    auto e = estimateMemory(d);
    ASSERT_TRUE(e) << e.error().describe();
    EXPECT_GE(e->peakBytes, load + e->mapBytes) << "the image's load is not in the estimate";
    EXPECT_EQ(e->peakNode, "n");
    // And the evaluation's real peak is within it.
    long long measured = 0;
    Result<EvalResult> r = Error("not run");
    measured = testing::peakBytesDuring([&] { r = evaluate(d); });
    ASSERT_TRUE(r) << r.error().describe();
    r = Error("freed");
    std::printf("%s: estimate %llu B, evaluation peak %lld B\n", c.type, (unsigned long long)e->peakBytes, measured);
    EXPECT_GE(double(e->peakBytes), double(measured)) << "the run's peak is beyond the estimate";
    EXPECT_GE(double(measured), 0.9 * double(load)) << "the run did not load the image";
  }
}

}  // namespace
}  // namespace orogen::io
