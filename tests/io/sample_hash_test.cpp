// The samples hash of export sidecars (io/sample_hash.hpp) and the samples it covers
// (io::encodeHeightSamples, the same encoding the exporter writes).
#include "io/sample_hash.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "io/export.hpp"
#include "io/io_test_util.hpp"

namespace orogen::io {
namespace {
namespace fs = std::filesystem;

EncodedSamples u16(int w, int h, std::vector<std::uint16_t> v, std::string format = "raw") {
  EncodedSamples s;
  s.format = std::move(format);
  s.width = w;
  s.height = h;
  s.type = SampleType::UInt16;
  s.bytes.resize(v.size() * 2);
  std::memcpy(s.bytes.data(), v.data(), s.bytes.size());
  return s;
}

EncodedSamples f32(int w, int h, std::vector<float> v) {
  EncodedSamples s;
  s.format = "exr";
  s.width = w;
  s.height = h;
  s.type = SampleType::Float32;
  s.bytes.resize(v.size() * 4);
  std::memcpy(s.bytes.data(), v.data(), s.bytes.size());
  return s;
}

TEST(SampleHash, Xxh64KnownVectors) {
  // The reference values of XXH64 with seed 0 (xxhsum -H1).
  EXPECT_EQ(xxh64(""), 0xef46db3751d8e999ull);
  EXPECT_EQ(xxh64("abc"), 0x44bc2cf5ad770999ull);
}

TEST(SampleHash, HeaderAndPinnedValues) {
  const EncodedSamples s = u16(3, 2, {1, 2, 3, 4, 5, 6});
  EXPECT_EQ(sampleHashHeader(s), "orogen-samples 1 raw 3x2 uint16\n");
  // xxh64 of the header then the samples as little-endian bytes: pinned (checked against an independent
  // pure-Python XXH64 when written), so the definition cannot drift.
  std::string stream = sampleHashHeader(s);
  stream.append(reinterpret_cast<const char*>(s.bytes.data()), s.bytes.size());
  EXPECT_EQ(sampleHash(s), xxh64(stream));
  EXPECT_EQ(hashHex(sampleHash(s)), "49701b6ac5d09e84");
  EXPECT_EQ(hashHex(sampleHash(f32(2, 1, {1.0f, -2.5f}))), "7220b8f18a3341fa");
}

TEST(SampleHash, SameSamplesSameHash) {
  EXPECT_EQ(sampleHash(u16(3, 2, {1, 2, 3, 4, 5, 6})), sampleHash(u16(3, 2, {1, 2, 3, 4, 5, 6})));
  EXPECT_EQ(sampleHash(f32(2, 2, {0.5f, 1.0f, 2.0f, 3.0f})), sampleHash(f32(2, 2, {0.5f, 1.0f, 2.0f, 3.0f})));
}

TEST(SampleHash, OneUlpOrOneUnitChangesIt) {
  const float v = 1234.5f;
  const float next = std::nextafter(v, INFINITY);
  EXPECT_NE(sampleHash(f32(2, 1, {v, 0.0f})), sampleHash(f32(2, 1, {next, 0.0f})));  // the first sample
  EXPECT_NE(sampleHash(f32(2, 1, {0.0f, v})), sampleHash(f32(2, 1, {0.0f, next})));  // and the last
  EXPECT_NE(sampleHash(u16(3, 2, {1, 2, 3, 4, 5, 6})), sampleHash(u16(3, 2, {1, 2, 3, 4, 5, 7})));
  // -0 and +0 are different bits, so different samples.
  EXPECT_NE(sampleHash(f32(2, 1, {0.0f, 1.0f})), sampleHash(f32(2, 1, {-0.0f, 1.0f})));
}

TEST(SampleHash, RowOrderShapeAndFormatMatter) {
  const auto base = sampleHash(u16(3, 2, {1, 2, 3, 4, 5, 6}));
  EXPECT_NE(base, sampleHash(u16(3, 2, {4, 5, 6, 1, 2, 3})));         // rows swapped (a flip)
  EXPECT_NE(base, sampleHash(u16(2, 3, {1, 2, 3, 4, 5, 6})));         // same bytes, another shape
  EXPECT_NE(base, sampleHash(u16(3, 2, {1, 2, 3, 4, 5, 6}, "png")));  // same samples, another format
}

TEST(SampleHash, HexRoundTrip) {
  std::uint64_t h = 0;
  EXPECT_EQ(hashHex(0x0123456789abcdefull), "0123456789abcdef");
  EXPECT_TRUE(parseHashHex("0123456789abcdef", h));
  EXPECT_EQ(h, 0x0123456789abcdefull);
  EXPECT_FALSE(parseHashHex("0123456789abcde", h));
  EXPECT_FALSE(parseHashHex("0123456789abcdeg", h));
  EXPECT_FALSE(parseHashHex("+123456789abcdef", h));
}

Heightmap rampMap(int w, int h) {
  Heightmap m(w, h, WorldExtent{1000.0, 400.0});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at(x, y) = float(0.1 + 0.8 * double(y * w + x) / double(w * h - 1));
  return m;
}

using EncodeSamples = test::TempDirTest;

// The encoding the hash covers is the file's: a RAW export's bytes, in every byte order and orientation.
TEST_F(EncodeSamples, MatchesRawFileBytes) {
  // 150 rows: blocks of 64 rows and a short last one (the samples are encoded a block at a time).
  for (const auto& [mw, mh] : {std::pair{9, 5}, std::pair{7, 150}})
    for (bool flip : {false, true})
      for (bool big : {false, true}) {
        HeightExportOptions o;
        o.flipY = flip;
        o.bigEndian = big;
        const Heightmap m = rampMap(mw, mh);
        const fs::path p = dir / "x.r16";
        ASSERT_TRUE(exportHeightmap(m, p, o).ok());
        auto s = encodeHeightSamples(m, ExportFormat::Raw, o);
        ASSERT_TRUE(s.ok());
        std::string file = test::slurp(p);
        ASSERT_EQ(file.size(), s->bytes.size());
        if (big)
          for (std::size_t i = 0; i + 1 < file.size(); i += 2) std::swap(file[i], file[i + 1]);
        EXPECT_EQ(0, std::memcmp(file.data(), s->bytes.data(), file.size()))
            << mw << "x" << mh << " flip " << flip << " big " << big;
        // The sidecar records the hash of exactly these samples.
        const auto j = nlohmann::json::parse(test::slurp(sidecarPath(p)));
        EXPECT_EQ(j["samples"]["hash"], hashHex(sampleHash(*s)));
        EXPECT_EQ(j["samples"]["header"],
                  "orogen-samples 1 raw " + std::to_string(mw) + "x" + std::to_string(mh) + " uint16\n");
        EXPECT_EQ(j["export"]["flip_y"], flip);
        EXPECT_EQ(j["export"]["big_endian"], big);
        EXPECT_FALSE(j.contains("document"));
      }
}

TEST_F(EncodeSamples, FlipReversesRows) {
  const Heightmap m = rampMap(4, 3);
  // (float samples; tall maps in blocks: MatchesRawFileBytes and cli.verify_formats)
  HeightExportOptions o;
  auto a = encodeHeightSamples(m, ExportFormat::Exr, o);
  o.flipY = true;
  auto b = encodeHeightSamples(m, ExportFormat::Exr, o);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->type, SampleType::Float32);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x)
      EXPECT_EQ(a->value(std::size_t(y * 4 + x)), b->value(std::size_t((2 - y) * 4 + x)));
  EXPECT_FLOAT_EQ(float(a->value(0)), float(double(m.at(0, 0)) * 400.0));
  EXPECT_NE(sampleHash(*a), sampleHash(*b));
}

TEST_F(EncodeSamples, MaskUsesTheFullRangeAndMeshesAreRefused) {
  Heightmap m(3, 2, WorldExtent{100.0, 700.0});
  m.at(0, 0) = 0.0f;
  m.at(1, 0) = 1.0f;
  m.at(2, 0) = 0.5f;
  HeightExportOptions o;
  o.mask = true;
  auto s = encodeHeightSamples(m, ExportFormat::Png, o);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->value(0), 0.0);
  EXPECT_EQ(s->value(1), 65535.0);
  EXPECT_EQ(s->value(2), 32768.0);
  o.bits = 32;
  auto f = encodeHeightSamples(m, ExportFormat::Tiff, o);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->value(1), 1.0);  // masks store 0..1, not metres
  EXPECT_FALSE(encodeHeightSamples(m, ExportFormat::Glb, {}).ok());
}

TEST_F(EncodeSamples, SidecarRecordsTheDocument) {
  const Heightmap m = rampMap(5, 5);
  HeightExportOptions o;
  auto d = std::make_shared<ExportDocument>();
  d->projectText = "<orogen-project version=\"3\"/>\n";
  d->contentKey = 0xfeedfacecafebeefull;
  d->baseDir = "/somewhere";
  d->generatorVersion = "1.2.3";
  o.document = d;
  const fs::path p = dir / "x.asc";
  ASSERT_TRUE(exportHeightmap(m, p, o).ok());
  const auto j = nlohmann::json::parse(test::slurp(sidecarPath(p)));
  EXPECT_EQ(j["sidecar_version"], kSidecarVersion);
  EXPECT_EQ(j["samples"]["type"], "float32");
  EXPECT_EQ(j["document"]["content_key"], "feedfacecafebeef");
  EXPECT_EQ(j["document"]["text_hash"], hashHex(xxh64(d->projectText)));
  EXPECT_EQ(j["document"]["project"], d->projectText);
  EXPECT_EQ(j["document"]["base_dir"], "/somewhere");
}

}  // namespace
}  // namespace orogen::io
