#include "io/export.hpp"

#include <gtest/gtest.h>
#include <png.h>  // decodes the normal maps' three channels (orogen_io links libpng)
#include <tiny_gltf.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/shading.hpp"
#include "io/atomic_file.hpp"
#include "io/image_import.hpp"
#include "io/io_test_util.hpp"

namespace orogen::io {
namespace {
namespace fs = std::filesystem;
using test::slurp;

// 37x21 map: heights k/65535 for a spread of k covering 0 and 65535, north rows higher than south rows.
Heightmap testMap(int w = 37, int h = 21) {
  Heightmap m(w, h, WorldExtent{1800.0, 500.0});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int k = ((h - 1 - y) * 3001 + x * 1297) % 65536;
      m.at(x, y) = float(double(k) / 65535.0);
    }
  m.at(0, 0) = 1.0f;
  m.at(w - 1, h - 1) = 0.0f;
  return m;
}

struct Export : test::TempDirTest {
  Heightmap map = testMap();
  nlohmann::json sidecar(const fs::path& p) { return nlohmann::json::parse(slurp(sidecarPath(p))); }
};

// Reads back through the importer (row 0 = north) and checks every sample.
void expectIntegerRoundTrip(const Heightmap& src, const fs::path& file, double levels, const ImageLoadRequest& base = {}) {
  ImageLoadRequest req = base;
  req.path = file.string();
  auto back = importHeightmap(req);
  ASSERT_TRUE(back) << back.error().describe();
  ASSERT_EQ(back->width(), src.width());
  ASSERT_EQ(back->height(), src.height());
  EXPECT_EQ(back->extent().maxHeightMetres, 0.0);  // integer formats carry no unit
  for (int y = 0; y < src.height(); ++y)
    for (int x = 0; x < src.width(); ++x) {
      const double want = std::round(double(src.at(x, y)) * levels);
      ASSERT_EQ(std::round(double(back->at(x, y)) * levels), want) << x << "," << y;
    }
}

TEST_F(Export, Png16IsExactAndNorthUp) {
  const fs::path f = dir / "h.png";
  auto r = exportHeightmap(map, f);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_TRUE(r->warnings.empty());
  expectIntegerRoundTrip(map, f, 65535.0);
  // PNG bytes: 16-bit greyscale (IHDR bit depth 16, colour type 0).
  const std::string bytes = slurp(f);
  ASSERT_GT(bytes.size(), 26u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_EQ(int(bytes[24]), 16);
  EXPECT_EQ(int(bytes[25]), 0);
}

TEST_F(Export, Png8WhenAskedFor) {
  const fs::path f = dir / "h8.png";
  HeightExportOptions opt;
  opt.bits = 8;
  ASSERT_TRUE(exportHeightmap(map, f, opt));
  EXPECT_EQ(int(slurp(f)[24]), 8);
  ImageLoadRequest req;
  req.path = f.string();
  auto back = importHeightmap(req);
  ASSERT_TRUE(back);
  for (std::size_t i = 0; i < map.sampleCount(); ++i)
    EXPECT_NEAR(back->data()[i], map.data()[i], 0.5 / 255.0 + 1e-6);
  EXPECT_EQ(sidecar(f)["sample_type"], "uint8");
}

TEST_F(Export, Tiff16AndFloatTiffAndExr) {
  ASSERT_TRUE(exportHeightmap(map, dir / "h.tif"));
  expectIntegerRoundTrip(map, dir / "h.tif", 65535.0);
  HeightExportOptions f32;
  f32.bits = 32;
  for (const char* name : {"f.tif", "f.exr"}) {
    SCOPED_TRACE(name);
    const fs::path f = dir / name;
    ASSERT_TRUE(exportHeightmap(map, f, f32));
    ImageLoadRequest req;
    req.path = f.string();
    auto back = importHeightmap(req);
    ASSERT_TRUE(back) << back.error().describe();
    EXPECT_EQ(back->extent().maxHeightMetres, 1.0);  // metres
    for (int y = 0; y < map.height(); ++y)
      for (int x = 0; x < map.width(); ++x)
        ASSERT_EQ(back->at(x, y), float(double(map.at(x, y)) * 500.0)) << x << "," << y;
    EXPECT_EQ(sidecar(f)["normalisation"]["mode"], "metres");
  }
  HeightExportOptions bad;
  bad.bits = 8;
  auto r = exportHeightmap(map, dir / "x.exr", bad);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().exitCode(), 2);
  EXPECT_FALSE(fs::exists(dir / "x.exr"));
}

TEST_F(Export, RawLittleAndBigEndianAndFlip) {
  HeightExportOptions le, be, flip;
  be.bigEndian = true;
  flip.flipY = true;
  ASSERT_TRUE(exportHeightmap(map, dir / "le.r16", le));
  ASSERT_TRUE(exportHeightmap(map, dir / "be.raw", be));
  ASSERT_TRUE(exportHeightmap(map, dir / "flip.r16", flip));
  const std::string a = slurp(dir / "le.r16"), b = slurp(dir / "be.raw"), c = slurp(dir / "flip.r16");
  ASSERT_EQ(a.size(), map.sampleCount() * 2);
  // Sample (0,0) is the highest point: 65535 = ff ff; sample (1,0) checks byte order.
  const auto u16le = [](const std::string& s, std::size_t i) {
    return unsigned(static_cast<unsigned char>(s[2 * i])) | unsigned(static_cast<unsigned char>(s[2 * i + 1])) << 8;
  };
  const auto u16be = [](const std::string& s, std::size_t i) {
    return unsigned(static_cast<unsigned char>(s[2 * i])) << 8 | unsigned(static_cast<unsigned char>(s[2 * i + 1]));
  };
  const unsigned want1 = unsigned(std::lround(double(map.at(1, 0)) * 65535.0));
  EXPECT_EQ(u16le(a, 0), 65535u);
  EXPECT_EQ(u16le(a, 1), want1);
  EXPECT_EQ(u16be(b, 1), want1);
  EXPECT_NE(want1 & 0xff, want1 >> 8);  // the test would not see a swap otherwise
  // Flipped: the first row of the file is the south row.
  const std::size_t w = std::size_t(map.width());
  const std::size_t lastRow = std::size_t(map.height() - 1) * w;
  for (std::size_t x = 0; x < w; ++x) EXPECT_EQ(u16le(c, x), u16le(a, lastRow + x));
  EXPECT_EQ(sidecar(dir / "be.raw")["byte_order"], "big-endian");
  EXPECT_EQ(sidecar(dir / "flip.r16")["orientation"]["row0"], "south");
  expectIntegerRoundTrip(map, dir / "le.r16", 65535.0, {"", 37, 21, false});
  expectIntegerRoundTrip(map, dir / "be.raw", 65535.0, {"", 37, 21, true});
}

TEST_F(Export, AsciiGridIsExactMetres) {
  const fs::path f = dir / "h.asc";
  ASSERT_TRUE(exportHeightmap(map, f));
  const std::string text = slurp(f);
  EXPECT_EQ(text.rfind("ncols 37\nnrows 21\n", 0), 0u);
  EXPECT_NE(text.find("cellsize 50\n"), std::string::npos);  // 1800 m / 36
  ImageLoadRequest req;
  req.path = f.string();
  auto back = importHeightmap(req);
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_DOUBLE_EQ(back->extent().sizeMetres, 1800.0);
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) ASSERT_EQ(back->at(x, y), float(double(map.at(x, y)) * 500.0));
}

TEST_F(Export, SidecarDescribesScaleAndEngines) {
  Heightmap m(65, 65, WorldExtent{2000.0, 1000.0});
  for (int y = 0; y < 65; ++y)
    for (int x = 0; x < 65; ++x) m.at(x, y) = 0.2f + 0.5f * float(x) / 64.0f;  // 200 .. 700 m
  const fs::path f = dir / "t.png";
  auto r = exportHeightmap(m, f);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->sidecar, dir / "t.png.json");
  const auto j = sidecar(f);
  EXPECT_EQ(j["width"], 65);
  EXPECT_EQ(j["height"], 65);
  EXPECT_DOUBLE_EQ(j["metres_per_pixel"].get<double>(), 31.25);
  EXPECT_NEAR(j["min_height_m"].get<double>(), 200.0, 1e-3);
  EXPECT_NEAR(j["max_height_m"].get<double>(), 700.0, 1e-3);
  EXPECT_EQ(j["normalisation"]["mode"], "minmax");
  EXPECT_NEAR(j["normalisation"]["height_at_value_max_m"].get<double>(), 700.0, 1e-3);
  // Unreal: 0..65535 spans 65535 * z_scale / 128 cm = 500 m.
  const double zScale = j["unreal"]["z_scale"].get<double>();
  EXPECT_NEAR(65535.0 * zScale / 128.0, 50000.0, 1e-2);
  EXPECT_NEAR(j["unreal"]["xy_scale"].get<double>(), 3125.0, 1e-9);
  // Value 0 sits at 200 m: location + (0 - 32768) * z / 128 = 20000 cm.
  EXPECT_NEAR(j["unreal"]["location_z_cm"].get<double>() - 32768.0 * zScale / 128.0, 20000.0, 1e-2);
  EXPECT_NEAR(j["unity"]["terrain_height_m"].get<double>(), 500.0, 1e-3);
  EXPECT_NEAR(j["unity"]["position_y_m"].get<double>(), 200.0, 1e-3);
  EXPECT_EQ(j["orientation"]["row0"], "north");
}

TEST_F(Export, RangeNormalisationClipsAndWarns) {
  Heightmap m(9, 9, WorldExtent{100.0, 100.0}, 0.5f);
  m.at(3, 3) = 1.5f;
  HeightExportOptions opt;
  opt.normalisation = Normalisation::Range;
  auto r = exportHeightmap(m, dir / "r.png", opt);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->warnings.size(), 1u);
  EXPECT_NE(r->warnings[0].find("1 samples"), std::string::npos) << r->warnings[0];
  ImageLoadRequest req;
  req.path = (dir / "r.png").string();
  auto back = importHeightmap(req);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->at(3, 3), 1.0f);
  EXPECT_NEAR(back->at(0, 0), 0.5f, 1.0 / 65535.0);
}

// An 8-bit RGB PNG decoded with libpng's simplified API: all three channels, row-major.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> px;
  int at(int x, int y, int c) const { return px[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3 + std::size_t(c)]; }
};

RgbImage readRgbPng(const fs::path& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  RgbImage out;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    ADD_FAILURE() << path << ": " << img.message;
    return out;
  }
  EXPECT_EQ(img.format & PNG_FORMAT_FLAG_COLOR, PNG_FORMAT_FLAG_COLOR) << path << ": not a colour PNG";
  EXPECT_EQ(img.format & PNG_FORMAT_FLAG_ALPHA, 0u) << path << ": has alpha";
  img.format = PNG_FORMAT_RGB;
  out.width = int(img.width);
  out.height = int(img.height);
  out.px.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.px.data(), 0, nullptr)) {
    ADD_FAILURE() << path << ": " << img.message;
    png_image_free(&img);
    out = {};
  }
  return out;
}

TEST_F(Export, NormalMapConventions) {
  // Heights rise to the east and to the north: normals face west, south (world +Z) and up.
  Heightmap m(17, 17, WorldExtent{160.0, 100.0});
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 17; ++x) m.at(x, y) = 0.01f * float(x) + 0.02f * float(16 - y);
  ASSERT_TRUE(exportNormalMap(m, dir / "gl.png", NormalConvention::OpenGl));
  ASSERT_TRUE(exportNormalMap(m, dir / "dx.png", NormalConvention::DirectX));
  EXPECT_EQ(sidecar(dir / "gl.png")["convention"], "opengl");
  EXPECT_EQ(sidecar(dir / "dx.png")["convention"], "directx");
  const RgbImage gl = readRgbPng(dir / "gl.png"), dx = readRgbPng(dir / "dx.png");
  ASSERT_EQ(gl.width, 17);
  ASSERT_EQ(gl.height, 17);
  ASSERT_EQ(dx.width, 17);
  ASSERT_EQ(dx.height, 17);
  const auto encode = [](float v) { return std::round((v * 0.5f + 0.5f) * 255.0f); };
  const auto decode = [](int c) { return float(c) / 255.0f * 2.0f - 1.0f; };
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 17; ++x) {
      SCOPED_TRACE("pixel " + std::to_string(x) + "," + std::to_string(y));
      const Normal n = normalAt(m, x, y);  // world: +X east, +Y up, +Z south
      // R = east and B = up in both conventions; G = north (-Z) in OpenGL, south (+Z) in DirectX.
      EXPECT_NEAR(gl.at(x, y, 0), encode(n[0]), 0.51);
      EXPECT_NEAR(gl.at(x, y, 1), encode(-n[2]), 0.51);
      EXPECT_NEAR(gl.at(x, y, 2), encode(n[1]), 0.51);
      EXPECT_NEAR(dx.at(x, y, 0), encode(n[0]), 0.51);
      EXPECT_NEAR(dx.at(x, y, 1), encode(n[2]), 0.51);
      EXPECT_NEAR(dx.at(x, y, 2), encode(n[1]), 0.51);
      EXPECT_EQ(gl.at(x, y, 0), dx.at(x, y, 0)) << "red is the same in both";
      EXPECT_EQ(gl.at(x, y, 2), dx.at(x, y, 2)) << "blue is the same in both";
      EXPECT_NEAR(gl.at(x, y, 1) + dx.at(x, y, 1), 255, 1) << "green flips between the conventions";
      // The decoded vectors are unit normals facing west, up, and south (OpenGL green down, DirectX up).
      for (const RgbImage* img : {&gl, &dx}) {
        const float r = decode(img->at(x, y, 0)), g = decode(img->at(x, y, 1)), b = decode(img->at(x, y, 2));
        EXPECT_NEAR(std::sqrt(r * r + g * g + b * b), 1.0f, 0.02f);
        EXPECT_LT(r, -0.05f) << "faces west";
        EXPECT_GT(b, 0.5f) << "faces up";
      }
      EXPECT_LT(gl.at(x, y, 1), 128 - 10) << "OpenGL green: the normal points away from north";
      EXPECT_GT(dx.at(x, y, 1), 128 + 10) << "DirectX green: the normal points south";
      if (HasFailure()) return;  // one pixel's report is enough
    }
  EXPECT_FALSE(exportNormalMap(m, dir / "n.tif"));
}

TEST_F(Export, ColourMapUsesTheRendererPalette) {
  Heightmap m(9, 9, WorldExtent{1000.0, 100.0}, 0.9f);  // flat, high: snow
  ViewSettings view;
  auto r = exportColourMap(m, dir / "c.png", view);
  ASSERT_TRUE(r) << r.error().describe();
  ImageLoadRequest req;
  req.path = (dir / "c.png").string();
  auto back = importHeightmap(req);  // channel 0 = red
  ASSERT_TRUE(back);
  const Rgb want = surfaceColour(view, 0.9f, Normal{0.0f, 1.0f, 0.0f});
  EXPECT_NEAR(back->at(4, 4) * 255.0f, std::round(want[0] * 255.0f), 0.51f);
  EXPECT_EQ(sidecar(dir / "c.png")["kind"], "colour-map");
}

TEST_F(Export, ColourMapDrawsTheSeaAsTheRendererDoes) {
  Heightmap m(9, 9, WorldExtent{1000.0, 100.0}, 0.2f);  // a flat floor at 20 m
  m.at(0, 0) = 0.5f;                                    // one dry sample at 50 m
  ViewSettings view;
  auto r = exportColourMap(m, dir / "sea.png", view, true, nullptr, true, 30.0);
  ASSERT_TRUE(r) << r.error().describe();
  ImageLoadRequest req;
  req.path = (dir / "sea.png").string();
  auto back = importHeightmap(req);  // channel 0 = red
  ASSERT_TRUE(back);
  const Rgb lit = shadeSample(view, 0.2f, Normal{0.0f, 1.0f, 0.0f});
  const Rgb want = shadeWater(view, lit, 10.0f, 1.0f, sunDirection(view)[1]);
  EXPECT_NEAR(back->at(6, 6) * 255.0f, std::round(want[0] * 255.0f), 0.51f);
  EXPECT_GT(std::abs(want[0] - lit[0]) * 255.0f, 10.0f) << "water should not look like the dry floor";
  EXPECT_EQ(sidecar(dir / "sea.png")["sea_level_m"], 30.0);
  auto dry = exportColourMap(m, dir / "dry.png", view, true);
  ASSERT_TRUE(dry);
  EXPECT_TRUE(sidecar(dir / "dry.png")["sea_level_m"].is_null());
}

TEST_F(Export, ObjMeshHasNormalsUvsAndMetres) {
  const fs::path f = dir / "m.obj";
  ASSERT_TRUE(exportHeightmap(map, f));
  std::istringstream in(slurp(f));
  std::string line;
  std::size_t v = 0, vn = 0, vt = 0, faces = 0;
  std::string firstV;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0 && v++ == 0) firstV = line;
    vn += line.rfind("vn ", 0) == 0;
    vt += line.rfind("vt ", 0) == 0;
    faces += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(v, map.sampleCount());
  EXPECT_EQ(vn, map.sampleCount());
  EXPECT_EQ(vt, map.sampleCount());
  EXPECT_EQ(faces, std::size_t(36 * 20 * 2));
  EXPECT_EQ(firstV, "v -900 500 -500");  // north-west corner, highest point: 1.0 * 500 m; 1800 m x 1000 m
  auto j = sidecar(f);
  EXPECT_EQ(j["kind"], "mesh");
  EXPECT_EQ(j["triangles"], 36 * 20 * 2);
}

TEST_F(Export, GlbMeshAtChosenResolution) {
  const fs::path f = dir / "m.glb";
  HeightExportOptions opt;
  opt.meshResolution = 19;  // 37 -> 19 across, 21 -> 11 down
  ASSERT_TRUE(exportHeightmap(map, f, opt));
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, f.string())) << err;
  ASSERT_EQ(model.meshes.size(), 1u);
  const auto& prim = model.meshes[0].primitives[0];
  ASSERT_TRUE(prim.attributes.count("POSITION") && prim.attributes.count("NORMAL") && prim.attributes.count("TEXCOORD_0"));
  EXPECT_EQ(model.accessors[std::size_t(prim.attributes.at("POSITION"))].count, std::size_t(19 * 11));
  EXPECT_EQ(model.accessors[std::size_t(prim.indices)].count, std::size_t(18 * 10 * 6));
  const auto& pos = model.accessors[std::size_t(prim.attributes.at("POSITION"))];
  EXPECT_NEAR(pos.minValues[0], -900.0, 1e-3);
  EXPECT_NEAR(pos.maxValues[0], 900.0, 1e-3);
  EXPECT_NEAR(pos.maxValues[1], 500.0, 1e-2);
  // First triangle faces up (+Y): counter-clockwise seen from above.
  const auto& bv = model.bufferViews[std::size_t(pos.bufferView)];
  const float* p = reinterpret_cast<const float*>(model.buffers[0].data.data() + bv.byteOffset);
  const auto& ibv = model.bufferViews[std::size_t(model.accessors[std::size_t(prim.indices)].bufferView)];
  const auto* idx = reinterpret_cast<const std::uint32_t*>(model.buffers[0].data.data() + ibv.byteOffset);
  const float* a = p + idx[0] * 3;
  const float* b = p + idx[1] * 3;
  const float* c = p + idx[2] * 3;
  const float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  EXPECT_GT(e1[2] * e2[0] - e1[0] * e2[2], 0.0f);  // y component of e1 x e2
  EXPECT_EQ(sidecar(f)["vertices"]["x"], 19);
}

TEST_F(Export, UnknownExtensionAndFailuresLeaveNoFile) {
  auto r = exportHeightmap(map, dir / "h.bmp");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().exitCode(), 2);
  EXPECT_NE(r.error().message().find("known: .png"), std::string::npos);
  for (const char* name : {"a.png", "a.tif", "a.exr", "a.r16", "a.asc", "a.obj", "a.glb"}) {
    SCOPED_TRACE(name);
    setAtomicWriteFailureForTesting(true);
    auto st = exportHeightmap(map, dir / name);
    setAtomicWriteFailureForTesting(false);
    EXPECT_FALSE(st);
    EXPECT_FALSE(fs::exists(dir / name));
  }
  EXPECT_TRUE(fs::is_empty(dir));
  auto missing = exportHeightmap(map, dir / "no" / "a.png");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().describe().find("does not exist"), std::string::npos);
}

// An export is the file and its sidecar: when the sidecar cannot be written (here a folder is in its place),
// the export fails and the file it had written is removed again (it was left behind before).
TEST_F(Export, FailedSidecarLeavesNoHeightmap) {
  for (const char* name : {"b.png", "b.tif", "b.r16", "b.obj"}) {
    SCOPED_TRACE(name);
    fs::create_directories(dir / (std::string(name) + ".json") / "keep");
    auto r = exportHeightmap(map, dir / name);
    ASSERT_FALSE(r);
    EXPECT_FALSE(fs::exists(dir / name));
    EXPECT_TRUE(fs::is_directory(dir / (std::string(name) + ".json") / "keep")) << "the folder in the way is untouched";
  }
  fs::create_directories(dir / "n.png.json" / "keep");
  EXPECT_FALSE(exportNormalMap(map, dir / "n.png"));
  EXPECT_FALSE(fs::exists(dir / "n.png"));
}

}  // namespace
}  // namespace orogen::io
