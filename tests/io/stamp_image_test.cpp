// Image stamps through the real loader (the image node's, io/image_import.hpp): a 16-bit PNG written here with
// io::writePng, placed by the stamp node, and a missing or damaged file refused in one line naming the node
// and the file.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/evaluator.hpp"
#include "io/image_import.hpp"
#include "io/io_test_util.hpp"
#include "io/png_codec.hpp"

namespace orogen::io {
namespace {

struct StampImage : test::TempDirTest {
  void SetUp() override {
    TempDirTest::SetUp();
    registerImageLoader();
  }
  // 161 x 161 samples over 160 m (1 m apart); a stamp of 80 m at (80, 80): a 9 x 5 image's column px lies at
  // x = 40 + 10 px, its row py at y = 60 + 10 py (halfV = 40 m * 4 / 8).
  Document doc(const std::string& file) const {
    Document d;
    d.terrain.width = d.terrain.height = 161;
    d.terrain.sizeMetres = 160.0;
    d.terrain.maxHeightMetres = 100.0;
    d.baseDir = dir.string();
    EXPECT_TRUE(d.addNode("stamp"));
    d.nodes.back().id = "rock";
    d.output = PortRef{"rock", {}};
    for (const char* s : {"shape=image", "x=80", "y=80", "size=80", "height=50", "falloff=0"})
      EXPECT_TRUE(d.applySetting(std::string("rock.") + s)) << s;
    EXPECT_TRUE(d.nodes.back().params.setText("image", file));
    return d;
  }
};

TEST_F(StampImage, A16BitPngIsPlacedStretchedAndSampledBilinearly) {
  std::vector<std::uint16_t> px(9 * 5);
  for (int i = 0; i < 45; ++i) px[std::size_t(i)] = std::uint16_t(1000 + (i * 7919) % 60000);
  ASSERT_TRUE(writePng(dir / "rock.png", 9, 5, 1, 16, px.data()));
  auto r = evaluate(doc("rock.png"));
  ASSERT_TRUE(r) << r.error().describe();
  const Heightmap& m = *r->heightmap;
  double lo = 65535, hi = 0;
  for (std::uint16_t v : px) lo = std::min(lo, double(v)), hi = std::max(hi, double(v));
  const auto f = [&](int x, int y) { return (double(px[std::size_t(y * 9 + x)]) - lo) / (hi - lo); };
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 9; ++x) {
      if (x == 0 || x == 8 || y == 0 || y == 4) continue;  // the edge: weight 0, the input
      EXPECT_NEAR(m.at(40 + 10 * x, 60 + 10 * y), 0.5 * f(x, y), 1e-6) << x << "," << y;
      // Halfway between two columns: their mean.
      EXPECT_NEAR(m.at(45 + 10 * x, 60 + 10 * y), 0.25 * (f(x, y) + f(x + 1, y)), 1e-6) << x << "," << y;
    }
  EXPECT_EQ(m.at(80, 59), 0.0f);   // north of the footprint
  EXPECT_EQ(m.at(121, 80), 0.0f);  // east of it
}

TEST_F(StampImage, MissingAndDamagedFilesNameTheNodeAndTheFile) {
  auto r = evaluate(doc("nope.png"));
  ASSERT_FALSE(r);
  std::string e = r.error().describe();
  EXPECT_NE(e.find("node 'rock'"), std::string::npos) << e;
  EXPECT_NE(e.find("nope.png"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  test::spit(dir / "bad.png", "\x89PNG\r\n\x1a\n not really");
  r = evaluate(doc("bad.png"));
  ASSERT_FALSE(r);
  e = r.error().describe();
  EXPECT_NE(e.find("node 'rock'"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.png"), std::string::npos) << e;
}

}  // namespace
}  // namespace orogen::io
