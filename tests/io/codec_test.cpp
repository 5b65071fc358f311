// The direct TIFF and EXR codecs (tiff_codec.hpp, exr_codec.hpp) and the row-by-row PNG reader: exact round
// trips at every sample depth, files that OpenImageIO (an independent decoder, and the old writer) agrees
// with sample for sample, and damaged files that give one clear error naming the file (run under ASan+UBSan).
#include <gtest/gtest.h>
#include <png.h>

#include <cstring>
#include <random>

#include "io/exr_codec.hpp"
#include "core/image_source.hpp"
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


// A PNG written by libpng with the given layout: 16-bit samples (host order) or 8-bit, `channels` 1 or 3.
void writePngWith(const fs::path& path, int w, int h, int bits, int channels, int interlace, int filters,
                  const void* pixels) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, f);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, filters);
  png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), bits, channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB,
               interlace, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bits == 16) png_set_swap(png);
  const std::size_t stride = std::size_t(w) * std::size_t(channels) * std::size_t(bits / 8);
  std::vector<png_bytep> rows(static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y)
    rows[std::size_t(y)] = const_cast<png_bytep>(static_cast<const unsigned char*>(pixels) + std::size_t(y) * stride);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
}

// The fast path undoes every PNG filter (libpng's adaptive choice uses all five on such data), at 16-bit
// grey and 8-bit RGB; the libpng path still reads what the fast path leaves to it (Adam7 interlacing).
TEST_F(Codecs, PngEveryFilterAndInterlacedAreExact) {
  const int w = 57, h = 31;
  const std::size_t n = std::size_t(w) * std::size_t(h);
  std::vector<std::uint16_t> u16(n);
  std::vector<std::uint8_t> rgb(n * 3);
  std::mt19937 rng(11);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t x = i % std::size_t(w), y = i / std::size_t(w);
    u16[i] = std::uint16_t(x * 900 + y * 1500 + (i % 7 == 0 ? rng() % 4000 : 0));  // smooth, with noise
    for (std::size_t c = 0; c < 3; ++c) rgb[i * 3 + c] = std::uint8_t(x * 3 + y * (c + 1) + (i % 5 ? 0 : rng() % 60));
  }
  for (int interlace : {PNG_INTERLACE_NONE, PNG_INTERLACE_ADAM7}) {
    SCOPED_TRACE(interlace);
    writePngWith(dir / "g.png", w, h, 16, 1, interlace, PNG_ALL_FILTERS, u16.data());
    writePngWith(dir / "c.png", w, h, 8, 3, interlace, PNG_ALL_FILTERS, rgb.data());
    EXPECT_EQ(int(slurp(dir / "g.png")[28]), interlace);  // IHDR interlace method
    auto g = importHeightmap({(dir / "g.png").string(), 0, 0, false});
    ASSERT_TRUE(g) << g.error().describe();
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(std::lround(g->data()[i] * 65535.0), u16[i]) << i;
    auto c = importHeightmap({(dir / "c.png").string(), 0, 0, false});
    ASSERT_TRUE(c) << c.error().describe();
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(std::lround(c->data()[i] * 255.0), rgb[i * 3]) << i;  // red
  }
}

// The image loader keeps a file's map from its second load on: the first load of every `orogen generate`
// copies nothing. Told apart by rewriting the file with the same size and time (what the cache key sees).
TEST_F(Codecs, LoaderCachesAFileFromItsSecondLoad) {
  registerImageLoader();
  const fs::path f = dir / "x.r16";
  const auto write = [&](char byte) {
    std::error_code ec;
    const auto when = fs::exists(f) ? fs::last_write_time(f) : fs::file_time_type::clock::now();
    spit(f, std::string(2 * 9 * 9, byte));
    fs::last_write_time(f, when, ec);
  };
  const auto load = [&] {
    auto m = imageLoader()({f.string(), 0, 0, false});
    EXPECT_TRUE(m);
    return m ? std::lround(m->at(0, 0) * 65535.0) : -1;
  };
  write('\x01');
  EXPECT_EQ(load(), 0x0101);
  write('\x02');
  EXPECT_EQ(load(), 0x0202);  // the first load kept no map: read again
  write('\x03');
  EXPECT_EQ(load(), 0x0202);  // the second load's map
}

}  // namespace
}  // namespace orogen::io
