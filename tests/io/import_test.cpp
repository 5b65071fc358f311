// The image node and the loaders: round trips through a document, resampling, and robustness against
// corrupt, truncated, random and oversized files (run under ASan+UBSan in build/asan).
#include "io/image_import.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <random>

#include "core/evaluator.hpp"
#include "io/export.hpp"
#include "io/io_test_util.hpp"
#include "io/project.hpp"

// LeakSanitizer: OpenImageIO 2.4 keeps copies of per-image error strings it never frees (inside
// ImageInput::geterror); that is the library's, not ours. Only read when the test runs under LSan.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libOpenImageIO\n"; }

namespace orogen::io {
namespace {
namespace fs = std::filesystem;
using test::slurp;
using test::spit;

Heightmap ramp(int w, int h, WorldExtent ext = {1000.0, 400.0}) {
  Heightmap m(w, h, ext);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at(x, y) = 0.1f + 0.8f * float(x + 2 * (h - 1 - y)) / float(w - 1 + 2 * (h - 1));
  return m;
}

Document imageDocument(int w, int h, const std::string& path, double maxHeight = 400.0) {
  Document d;
  d.terrain.width = w;
  d.terrain.height = h;
  d.terrain.sizeMetres = 1000.0;
  d.terrain.maxHeightMetres = maxHeight;
  Node* n = *d.addNode("image");
  EXPECT_TRUE(n->params.setText("path", path));
  return d;
}

struct Import : test::TempDirTest {
  void SetUp() override {
    TempDirTest::SetUp();
    registerImageLoader();  // as app::runCli does once for every command and the editor
  }
  // An image node document living in `dir` (its relative paths resolve there).
  Document imageDocument(int w, int h, const std::string& path, double maxHeight = 400.0) const {
    Document d = orogen::io::imageDocument(w, h, path, maxHeight);
    d.baseDir = dir.string();
    return d;
  }
};

TEST_F(Import, ImageNodeReproducesAnExportedMap) {
  const Heightmap src = ramp(33, 17);
  HeightExportOptions range;
  range.normalisation = Normalisation::Range;  // 0..65535 == 0..max height, so heights come back as they were
  ASSERT_TRUE(exportHeightmap(src, dir / "h.png", range));
  ASSERT_TRUE(exportHeightmap(src, dir / "h.exr"));
  for (const char* name : {"h.png", "h.exr"}) {
    SCOPED_TRACE(name);
    auto r = evaluate(imageDocument(33, 17, name));
    ASSERT_TRUE(r) << r.error().describe();
    for (int y = 0; y < 17; ++y)
      for (int x = 0; x < 33; ++x) ASSERT_NEAR(r->heightmap->at(x, y), src.at(x, y), 1.0 / 65535.0) << x << "," << y;
  }
  // Metres stay metres when the document's max height differs (EXR), integer files scale with it (PNG).
  auto exr = evaluate(imageDocument(33, 17, "h.exr", 800.0));
  ASSERT_TRUE(exr);
  EXPECT_NEAR(exr->heightmap->at(5, 5), src.at(5, 5) / 2.0f, 1e-6);
}

TEST_F(Import, ResamplesToTheDocumentSizeAndFlips) {
  const Heightmap src = ramp(65, 65);
  ASSERT_TRUE(exportHeightmap(src, dir / "h.exr"));
  auto r = evaluate(imageDocument(17, 9, (dir / "h.exr").string()));
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_NEAR(r->heightmap->at(0, 0), src.at(0, 0), 1e-6);
  EXPECT_NEAR(r->heightmap->at(16, 8), src.at(64, 64), 1e-6);
  EXPECT_NEAR(r->heightmap->at(8, 4), src.at(32, 32), 1e-6);
  Document flipped = imageDocument(17, 9, "h.exr");
  ASSERT_TRUE(flipped.nodes[0].params.setFromText("flip_y", "true"));
  auto f = evaluate(flipped);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->heightmap->at(0, 0), src.at(0, 64), 1e-6);
  // stretch: lowest..highest -> 0..1
  Document stretched = imageDocument(17, 9, "h.exr");
  ASSERT_TRUE(stretched.nodes[0].params.setFromText("fit", "stretch"));
  auto s = evaluate(stretched);
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->stats.min, 0.0f, 1e-6);
  EXPECT_NEAR(s->stats.max, 1.0f, 1e-6);
}

TEST_F(Import, ImageNodeErrorsNameNodeAndFile) {
  auto none = evaluate(imageDocument(9, 9, ""));
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().describe(), "node 'image': parameter 'path': no file chosen: set the 'path' parameter");
  auto missing = evaluate(imageDocument(9, 9, "gone.png"));
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().describe(), (dir / "gone.png").string() + ": node 'image': no such file");
}

TEST_F(Import, ImageNodeSurvivesAProjectRoundTrip) {
  const Document d = imageDocument(9, 9, "dem/alps \"north\".asc");
  auto p = parseProject(projectToXml(d), "p.xml");
  ASSERT_TRUE(p) << p.error().describe();
  EXPECT_EQ(p->document, d);
}

TEST_F(Import, RawNeedsAMatchingSize) {
  spit(dir / "x.r16", std::string(2 * 9 * 9, '\x01'));
  ImageLoadRequest req{(dir / "x.r16").string(), 0, 0, false};
  auto square = importHeightmap(req);
  ASSERT_TRUE(square) << square.error().describe();
  EXPECT_EQ(square->width(), 9);
  EXPECT_NEAR(square->at(0, 0), 257.0 / 65535.0, 1e-7);
  req.rawWidth = 10;
  req.rawHeight = 9;
  auto wrong = importHeightmap(req);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().describe().find("has 162 bytes; a 10x9 grid needs 180"), std::string::npos)
      << wrong.error().describe();
  spit(dir / "odd.raw", std::string(7, '\0'));
  EXPECT_FALSE(importHeightmap({(dir / "odd.raw").string(), 0, 0, false}));
}

TEST_F(Import, OversizedFilesAreRejectedBeforeDecoding) {
  spit(dir / "big.asc", "ncols 100000\nnrows 100000\ncellsize 1\n1 2 3\n");
  auto asc = importHeightmap({(dir / "big.asc").string(), 0, 0, false});
  ASSERT_FALSE(asc);
  EXPECT_NE(asc.error().describe().find("image is 100000x100000"), std::string::npos) << asc.error().describe();
  spit(dir / "big.r16", std::string(64, '\0'));
  auto raw = importHeightmap({(dir / "big.r16").string(), 20000, 20000, false});
  ASSERT_FALSE(raw);
  EXPECT_NE(raw.error().describe().find("20000x20000"), std::string::npos);
  // A PNG whose header claims 70000 x 3 pixels (CRC fixed up so the decoder trusts it).
  Heightmap small(4, 3);
  ASSERT_TRUE(exportHeightmap(small, dir / "s.png"));
  std::string png = slurp(dir / "s.png");
  png[16] = 0, png[17] = 1, png[18] = 0x11, png[19] = 0x70;  // width 70000
  std::uint32_t crc = 0xffffffffu;
  for (int i = 12; i < 29; ++i) {
    crc ^= static_cast<unsigned char>(png[std::size_t(i)]);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  crc ^= 0xffffffffu;
  for (int i = 0; i < 4; ++i) png[std::size_t(29 + i)] = char((crc >> (24 - 8 * i)) & 0xff);
  spit(dir / "wide.png", png);
  auto wide = importHeightmap({(dir / "wide.png").string(), 0, 0, false});
  ASSERT_FALSE(wide);
  EXPECT_NE(wide.error().describe().find("70000x3"), std::string::npos) << wide.error().describe();
}

TEST_F(Import, AsciiGridHeaderVariantsAndNodata) {
  spit(dir / "a.asc", "NCOLS 3\nNROWS 2\nXLLCORNER 10\nYLLCORNER 20\nCELLSIZE 5\nNODATA_VALUE -9999\n1 2 3\n4 -9999 6\n");
  auto a = importHeightmap({(dir / "a.asc").string(), 0, 0, false});
  ASSERT_TRUE(a) << a.error().describe();
  EXPECT_EQ(a->at(2, 0), 3.0f);
  EXPECT_EQ(a->at(1, 1), 1.0f);  // NODATA -> lowest valid height
  EXPECT_DOUBLE_EQ(a->extent().sizeMetres, 10.0);
  spit(dir / "short.asc", "ncols 3\nnrows 2\ncellsize 5\n1 2 3\n4\n");
  auto s = importHeightmap({(dir / "short.asc").string(), 0, 0, false});
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().describe().find("file ends after 4 of 6 values"), std::string::npos) << s.error().describe();
}

// Every loader, fed truncated copies of valid files and random bytes: an error or a value, never a crash.
TEST_F(Import, FuzzTruncatedAndRandomBytes) {
  const Heightmap src = ramp(19, 13);
  std::vector<fs::path> valid;
  HeightExportOptions f32;
  f32.bits = 32;
  for (const char* name : {"v.png", "v.tif", "v.exr", "v.r16", "v.asc"}) {
    ASSERT_TRUE(exportHeightmap(src, dir / name));
    valid.push_back(dir / name);
  }
  ASSERT_TRUE(exportHeightmap(src, dir / "vf.tif", f32));
  valid.push_back(dir / "vf.tif");
  std::mt19937 rng(12345);
  int ok = 0, failed = 0;
  const auto feed = [&](const fs::path& like, const std::string& bytes, int n) {
    const fs::path f = dir / ("fuzz-" + std::to_string(n) + like.extension().string());
    spit(f, bytes);
    auto r = importHeightmap({f.string(), 0, 0, false});
    (r ? ok : failed)++;
    if (!r) {
      EXPECT_FALSE(r.error().describe().empty());
    }
    fs::remove(f);
  };
  int n = 0;
  for (const fs::path& v : valid) {
    const std::string bytes = slurp(v);
    // Truncations at a spread of lengths, including inside the header.
    for (std::size_t len : {std::size_t(0), std::size_t(1), std::size_t(8), std::size_t(16), std::size_t(33),
                            bytes.size() / 4, bytes.size() / 2, bytes.size() - 1})
      if (len < bytes.size()) feed(v, bytes.substr(0, len), n++);
    // Random byte flips in a valid file.
    for (int i = 0; i < 12; ++i) {
      std::string b = bytes;
      for (int k = 0; k < 8; ++k) b[rng() % b.size()] = char(rng());
      feed(v, b, n++);
    }
    // Pure noise with the same extension.
    for (int i = 0; i < 4; ++i) {
      std::string b(64 + rng() % 2048, '\0');
      for (char& c : b) c = char(rng());
      feed(v, b, n++);
    }
  }
  EXPECT_GT(failed, 50);
  // Project XML: truncations and flips never crash the parser, and it never half-loads.
  const std::string xml = projectToXml(imageDocument(9, 9, "x.png"));
  for (std::size_t len = 0; len < xml.size(); len += 7) {
    auto p = parseProject(std::string_view(xml).substr(0, len), "t.xml");
    EXPECT_FALSE(p) << len;
  }
  for (int i = 0; i < 200; ++i) {
    std::string b = xml;
    for (int k = 0; k < 3; ++k) b[rng() % b.size()] = char(rng());
    auto p = parseProject(b, "t.xml");
    if (!p) {
      EXPECT_EQ(p.error().describe().rfind("t.xml", 0), 0u);
    }
  }
}

}  // namespace
}  // namespace orogen::io
