// The direct TIFF and EXR codecs (tiff_codec.hpp, exr_codec.hpp) and the row-by-row PNG reader: exact round
// trips at every sample depth, files that OpenImageIO (an independent decoder, and the old writer) agrees
// with sample for sample, and damaged files that give one clear error naming the file (run under ASan+UBSan).
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "io/exr_codec.hpp"
#include "io/export.hpp"
#include "io/image_import.hpp"
#include "io/io_test_util.hpp"
#include "io/oiio_plugin.hpp"
#include "io/png_codec.hpp"
#include "io/tiff_codec.hpp"

namespace orogen::io {
namespace {
namespace fs = std::filesystem;
using test::slurp;
using test::spit;

struct Codecs : test::TempDirTest {};

// Sizes that leave a partial last TIFF strip (32 rows) and EXR block (16 rows), and a single row.
const std::pair<int, int> kSizes[] = {{37, 70}, {129, 33}, {5, 1}, {64, 16}};

std::vector<std::uint16_t> randomU16(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint16_t> v(n);
  for (auto& x : v) x = std::uint16_t(rng());
  v[0] = 0, v[n - 1] = 65535;
  return v;
}

// Finite floats of every exponent and sign (incompressible: EXR stores such blocks raw) or a smooth ramp in
// metres (compressible), as heightmaps are.
std::vector<float> floats(std::size_t n, unsigned seed, bool smooth) {
  std::mt19937 rng(seed);
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (smooth) {
      v[i] = 500.0f + 0.25f * float(i % 97) + float(i / 97);
    } else {
      std::uint32_t bits;
      do bits = std::uint32_t(rng());
      while (((bits >> 23) & 0xff) == 0xff);  // no NaN or infinity
      std::memcpy(&v[i], &bits, 4);
    }
  }
  return v;
}

void expectSameBits(const std::vector<float>& got, const std::vector<float>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    ASSERT_EQ(std::memcmp(&got[i], &want[i], 4), 0) << "sample " << i << ": " << got[i] << " != " << want[i];
}

TEST_F(Codecs, TiffRoundTripsExactlyAt8And16BitsAndFloat) {
  for (auto [w, h] : kSizes)
    for (int threads : {1, 3}) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " threads " + std::to_string(threads));
      const std::size_t n = std::size_t(w) * std::size_t(h);
      const auto u16 = randomU16(n, unsigned(w * h));
      ASSERT_TRUE(writeTiff(dir / "u16.tif", w, h, 16, u16.data(), threads));
      std::vector<std::uint8_t> u8(n);
      for (std::size_t i = 0; i < n; ++i) u8[i] = std::uint8_t(u16[i] >> 5);
      ASSERT_TRUE(writeTiff(dir / "u8.tif", w, h, 8, u8.data(), threads));
      for (bool smooth : {false, true}) {
        const auto f = floats(n, unsigned(n), smooth);
        ASSERT_TRUE(writeTiff(dir / "f.tif", w, h, 32, f.data(), threads));
        DecodedImage img;
        std::string error;
        ASSERT_EQ(readTiff(dir / "f.tif", kMaxSize, img, error), TiffRead::Ok) << error;
        EXPECT_TRUE(img.isFloat);
        expectSameBits(img.pixels, f);
      }
      DecodedImage img;
      std::string error;
      ASSERT_EQ(readTiff(dir / "u16.tif", kMaxSize, img, error), TiffRead::Ok) << error;
      ASSERT_EQ(img.width, w);
      ASSERT_EQ(img.height, h);
      EXPECT_FALSE(img.isFloat);
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(std::lround(img.pixels[i] * 65535.0), u16[i]) << i;
      ASSERT_EQ(readTiff(dir / "u8.tif", kMaxSize, img, error), TiffRead::Ok) << error;
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(std::lround(img.pixels[i] * 255.0), u8[i]) << i;
    }
}

TEST_F(Codecs, ExrRoundTripsFloatsExactly) {
  for (auto [w, h] : kSizes)
    for (bool smooth : {false, true})
      for (int threads : {1, 3}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + (smooth ? " smooth" : " random") + " threads " +
                     std::to_string(threads));
        const auto f = floats(std::size_t(w) * std::size_t(h), unsigned(w + h), smooth);
        ASSERT_TRUE(writeExr(dir / "f.exr", w, h, f.data(), threads));
        auto img = readExr(dir / "f.exr", kMaxSize, threads);
        ASSERT_TRUE(img) << img.error().describe();
        ASSERT_EQ(img->width, w);
        ASSERT_EQ(img->height, h);
        EXPECT_TRUE(img->isFloat);
        expectSameBits(img->pixels, f);
      }
}

// OpenImageIO, which wrote these formats before, decodes the new files to the same samples, and the new
// readers decode its files to the same samples.
TEST_F(Codecs, OpenImageIoAgreesBothWays) {
  const int w = 67, h = 45;
  const std::size_t n = std::size_t(w) * std::size_t(h);
  const auto u16 = randomU16(n, 7);
  const auto f = floats(n, 9, true);
  ASSERT_TRUE(writeTiff(dir / "ours16.tif", w, h, 16, u16.data(), 2));
  ASSERT_TRUE(writeTiff(dir / "oursf.tif", w, h, 32, f.data(), 2));
  ASSERT_TRUE(writeExr(dir / "ours.exr", w, h, f.data(), 2));
  ASSERT_TRUE(oiioWrite(dir / "theirs16.tif", "tiff", w, h, 1, OiioSample::UInt16, u16.data(), "zip"));
  ASSERT_TRUE(oiioWrite(dir / "theirsf.tif", "tiff", w, h, 1, OiioSample::Float, f.data(), "zip"));
  ASSERT_TRUE(oiioWrite(dir / "theirs.exr", "openexr", w, h, 1, OiioSample::Float, f.data(), "zip"));
  std::vector<float> want16(n);
  for (std::size_t i = 0; i < n; ++i) want16[i] = float(double(u16[i]) / 65535.0);
  for (const char* name : {"ours16.tif", "oursf.tif", "ours.exr"}) {
    SCOPED_TRACE(name);
    auto img = oiioRead(dir / name, kMaxSize);
    ASSERT_TRUE(img) << img.error().describe();
    std::vector<float> got(img->pixels.begin(), img->pixels.end());
    if (std::string(name) == "ours16.tif") {
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(std::lround(got[i] * 65535.0), u16[i]) << i;
    } else {
      expectSameBits(got, f);
    }
  }
  for (const char* name : {"theirs16.tif", "theirsf.tif", "theirs.exr"}) {
    SCOPED_TRACE(name);
    auto map = importHeightmap({(dir / name).string(), 0, 0, false});
    ASSERT_TRUE(map) << map.error().describe();
    const std::vector<float> got(map->data().begin(), map->data().end());
    if (std::string(name) == "theirs16.tif") {
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(std::lround(got[i] * 65535.0), u16[i]) << i;
    } else {
      expectSameBits(got, f);
    }
  }
}

TEST_F(Codecs, PngReadIntoDecodesRowsInPlace) {
  const int w = 41, h = 23;
  const auto u16 = randomU16(std::size_t(w) * std::size_t(h), 3);
  ASSERT_TRUE(writePng(dir / "a.png", w, h, 1, 16, u16.data()));
  std::vector<float> buf;
  auto size = readPngInto(dir / "a.png", kMaxSize, [&](int ww, int hh) {
    buf.resize(std::size_t(ww) * std::size_t(hh));
    return buf.data();
  });
  ASSERT_TRUE(size) << size.error().describe();
  EXPECT_EQ(size->width, w);
  EXPECT_EQ(size->height, h);
  for (std::size_t i = 0; i < buf.size(); ++i) ASSERT_EQ(std::lround(buf[i] * 65535.0), u16[i]) << i;
  // Too large: the size comes back and nothing is asked for.
  bool asked = false;
  auto big = readPngInto(dir / "a.png", 16, [&](int, int) {
    asked = true;
    return buf.data();
  });
  ASSERT_TRUE(big);
  EXPECT_FALSE(asked);
  EXPECT_EQ(big->width, w);
}

// A damaged heightmap gives one line that names the file, whatever the format and the damage.
TEST_F(Codecs, DamagedFilesGiveOneErrorNamingTheFile) {
  Heightmap map(70, 50, WorldExtent{1000.0, 300.0});
  for (std::size_t i = 0; i < map.sampleCount(); ++i) map.data()[i] = float(i % 251) / 251.0f;
  HeightExportOptions f32;
  f32.bits = 32;
  for (const char* name : {"h.png", "h.tif", "f.tif", "h.exr"}) {
    ASSERT_TRUE(exportHeightmap(map, dir / name, std::string(name) == "f.tif" ? f32 : HeightExportOptions{}));
    const std::string bytes = slurp(dir / name);
    std::string flipped = bytes;
    for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 16; ++i) flipped[i] = char(~flipped[i]);  // samples
    const std::string damages[] = {bytes.substr(0, bytes.size() / 2), bytes.substr(0, 12), flipped, std::string()};
    int k = 0;
    for (const std::string& damaged : damages) {
      const fs::path f = dir / ("bad" + std::to_string(k++) + "-" + name);
      SCOPED_TRACE(f.string());
      spit(f, damaged);
      auto r = importHeightmap({f.string(), 0, 0, false});
      // libtiff never checks a deflated strip's Adler-32 (its zlib path stops at the last byte it needs), so a
      // TIFF whose samples were damaged but still inflate may load: only no crash is asked of it.
      if (damaged.size() == bytes.size() && fs::path(name).extension() == ".tif" && r) continue;
      ASSERT_FALSE(r);
      const std::string d = r.error().describe();
      EXPECT_EQ(d.rfind(f.string() + ": ", 0), 0u) << d;
      EXPECT_EQ(d.find('\n'), std::string::npos) << d;
      EXPECT_NE(d.find("cannot read image"), std::string::npos) << d;
    }
  }
}

}  // namespace
}  // namespace orogen::io
