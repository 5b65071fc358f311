// Mesh exports (.obj, .glb; io/mesh_export.hpp): read back, they hold the heightmap's samples exactly; the
// error-bounded RTIN mesh stays within its bound at every sample.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/normals.hpp"
#include "core/parallel.hpp"
#include "io/export.hpp"
#include "io/io_test_util.hpp"

namespace orogen::io {
namespace {
namespace fs = std::filesystem;
using test::slurp;

// A rough map: a slope, ridges and a hash-noise term, heights in [0, 1] over 500 m.
Heightmap roughMap(int w, int h) {
  Heightmap m(w, h, WorldExtent{2000.0, 500.0});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned k = unsigned(x) * 73856093u ^ unsigned(y) * 19349663u;
      const double noise = double((k * 2654435761u) >> 8 & 0xffff) / 65535.0;
      const double v = 0.3 + 0.25 * std::sin(x * 0.11) * std::cos(y * 0.07) + 0.002 * x + 0.01 * noise;
      m.at(x, y) = float(std::clamp(v, 0.0, 1.0));
    }
  return m;
}

struct GlbMesh {
  std::vector<float> pos, nrm, uv;
  std::vector<std::uint32_t> idx;
};

GlbMesh readGlb(const fs::path& f) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  GlbMesh m;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, f.string())) << err;
  if (model.meshes.empty()) return m;
  const auto& prim = model.meshes[0].primitives[0];
  const auto copy = [&](int accessor, auto& out, std::size_t components) {
    const auto& a = model.accessors[std::size_t(accessor)];
    const auto& bv = model.bufferViews[std::size_t(a.bufferView)];
    out.resize(a.count * components);
    std::memcpy(out.data(), model.buffers[0].data.data() + bv.byteOffset + a.byteOffset, out.size() * 4);
  };
  copy(prim.attributes.at("POSITION"), m.pos, 3);
  copy(prim.attributes.at("NORMAL"), m.nrm, 3);
  copy(prim.attributes.at("TEXCOORD_0"), m.uv, 2);
  copy(prim.indices, m.idx, 1);
  return m;
}

// Parses v / vn / vt / f lines (f a/a/a b/b/b c/c/c) into the GLB layout (0-based indices, glTF's v).
GlbMesh readObj(const fs::path& f) {
  std::istringstream in(slurp(f));
  std::string line;
  GlbMesh m;
  while (std::getline(in, line)) {
    const char* s = line.c_str();
    char* end = nullptr;
    const auto floats = [&](std::vector<float>& out, int n, int skip) {
      s += skip;
      for (int i = 0; i < n; ++i) {
        out.push_back(std::strtof(s, &end));
        EXPECT_NE(end, s) << line;
        s = end;
      }
    };
    if (line.rfind("v ", 0) == 0) floats(m.pos, 3, 2);
    else if (line.rfind("vn ", 0) == 0) floats(m.nrm, 3, 3);
    else if (line.rfind("vt ", 0) == 0) {
      floats(m.uv, 2, 3);
      m.uv.back() = 1.0f - m.uv.back();
    } else if (line.rfind("f ", 0) == 0) {
      s += 2;
      for (int c = 0; c < 3; ++c) {
        const unsigned long a = std::strtoul(s, &end, 10);
        EXPECT_EQ(*end, '/');
        const unsigned long b = std::strtoul(end + 1, &end, 10);
        const unsigned long d = std::strtoul(end + 1, &end, 10);
        EXPECT_TRUE(a == b && b == d) << line;
        m.idx.push_back(std::uint32_t(a - 1));
        s = end;
      }
    }
  }
  return m;
}

// Every vertex k of a full-resolution mesh is sample (k % w, k / w) with the exporter's position, normal
// and UV; two triangles per quad, all facing up.
void expectFullGrid(const Heightmap& map, const GlbMesh& m, bool exactUv) {
  const int w = map.width(), h = map.height();
  const std::size_t n = map.sampleCount();
  ASSERT_EQ(m.pos.size(), n * 3);
  ASSERT_EQ(m.nrm.size(), n * 3);
  ASSERT_EQ(m.uv.size(), n * 2);
  ASSERT_EQ(m.idx.size(), std::size_t(w - 1) * std::size_t(h - 1) * 6);
  const double sp = map.spacingMetres(), mh = map.extent().maxHeightMetres;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t k = std::size_t(y) * std::size_t(w) + std::size_t(x);
      ASSERT_EQ(m.pos[k * 3 + 0], float(double(x) * sp - map.widthMetres() / 2.0)) << x << "," << y;
      ASSERT_EQ(m.pos[k * 3 + 1], float(double(map.at(x, y)) * mh)) << x << "," << y;
      ASSERT_EQ(m.pos[k * 3 + 2], float(double(y) * sp - map.depthMetres() / 2.0)) << x << "," << y;
      const Normal nr = normalAt(map, x, y);
      for (int c = 0; c < 3; ++c) ASSERT_EQ(m.nrm[k * 3 + std::size_t(c)], nr[std::size_t(c)]) << x << "," << y;
      ASSERT_EQ(m.uv[k * 2], float(double(x) / double(w - 1)));
      if (exactUv) ASSERT_EQ(m.uv[k * 2 + 1], float(double(y) / double(h - 1)));
      else ASSERT_NEAR(m.uv[k * 2 + 1], float(double(y) / double(h - 1)), 1e-7f);  // OBJ stores 1 - v
    }
  std::vector<int> uses(n, 0);
  for (std::size_t t = 0; t < m.idx.size(); t += 3) {
    const float* a = &m.pos[std::size_t(m.idx[t]) * 3];
    const float* b = &m.pos[std::size_t(m.idx[t + 1]) * 3];
    const float* c = &m.pos[std::size_t(m.idx[t + 2]) * 3];
    ASSERT_GT((b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]), 0.0f) << "triangle " << t / 3;
    for (int i = 0; i < 3; ++i) ++uses[m.idx[t + std::size_t(i)]];
  }
  EXPECT_EQ(uses[0], 1);                          // the north-west corner: in the first triangle only
  EXPECT_EQ(uses[std::size_t(w) + 1], 6);         // an inner vertex: six triangles
}

struct MeshExport : test::TempDirTest {};

TEST_F(MeshExport, GlbAndObjHoldEverySampleAtFullResolution) {
  // Over 2^16 vertices and triangles: several blocks of the streaming writers, in parallel.
  const Heightmap map = roughMap(300, 250);
  RowRunner rows(2);
  for (const char* name : {"m.glb", "m.obj"}) {
    SCOPED_TRACE(name);
    std::vector<float> reports;
    HeightExportOptions opt;
    opt.progress = [&](float f) { reports.push_back(f); };  // two threads, but blocks report one at a time
    ASSERT_TRUE(exportHeightmap(map, dir / name, opt, &rows));
    const GlbMesh m = std::string(name) == "m.glb" ? readGlb(dir / name) : readObj(dir / name);
    expectFullGrid(map, m, std::string(name) == "m.glb");
    ASSERT_FALSE(reports.empty());
    EXPECT_TRUE(std::is_sorted(reports.begin(), reports.end()));
    EXPECT_FLOAT_EQ(reports.back(), 1.0f);
    EXPECT_GT(reports.size(), 4u) << "progress comes a block at a time";
  }
  // Without a runner the bytes are the same.
  HeightExportOptions opt;
  ASSERT_TRUE(exportHeightmap(map, dir / "serial.glb", opt));
  ASSERT_TRUE(exportHeightmap(map, dir / "serial.obj", opt));
  EXPECT_TRUE(slurp(dir / "serial.glb") == slurp(dir / "m.glb"));
  EXPECT_TRUE(slurp(dir / "serial.obj") == slurp(dir / "m.obj"));
}

// The .glb is the file tinygltf writes for the same model: loading it and writing it again with tinygltf
// gives the same bytes (the exporter wrote through tinygltf before it streamed the file itself).
TEST_F(MeshExport, GlbIsTheFileTinygltfWrites) {
  for (const auto& [w, h, res] : {std::tuple{37, 21, 0}, std::tuple{65, 65, 0}, std::tuple{130, 70, 50}}) {
    const Heightmap map = roughMap(w, h);
    HeightExportOptions opt;
    opt.meshResolution = res;
    const fs::path f = dir / "t.glb";
    ASSERT_TRUE(exportHeightmap(map, f, opt));
    tinygltf::TinyGLTF gltf;
    tinygltf::Model model;
    std::string err, warn;
    ASSERT_TRUE(gltf.LoadBinaryFromFile(&model, &err, &warn, f.string())) << err;
    std::ostringstream again;
    ASSERT_TRUE(gltf.WriteGltfSceneToStream(&model, again, false, true));
    EXPECT_TRUE(again.str() == slurp(f)) << w << "x" << h << " resolution " << res;
  }
}

// The largest distance (metres) of a sample of `map` from the surface of a mesh read back from a file, and
// whether every sample lies in some triangle. Grid coordinates come from the positions.
double maxDistanceFromSurface(const Heightmap& map, const GlbMesh& m, bool& covered) {
  const double sp = map.spacingMetres(), mh = map.extent().maxHeightMetres;
  const int w = map.width(), h = map.height();
  std::vector<char> seen(map.sampleCount(), 0);
  double worst = 0.0;
  for (std::size_t t = 0; t < m.idx.size(); t += 3) {
    double gx[3], gy[3], hy[3];
    for (int i = 0; i < 3; ++i) {
      const float* p = &m.pos[std::size_t(m.idx[t + std::size_t(i)]) * 3];
      gx[i] = std::round((double(p[0]) + map.widthMetres() / 2.0) / sp);
      gy[i] = std::round((double(p[2]) + map.depthMetres() / 2.0) / sp);
      hy[i] = double(p[1]);
    }
    const double det = (gy[1] - gy[2]) * (gx[0] - gx[2]) + (gx[2] - gx[1]) * (gy[0] - gy[2]);
    EXPECT_NE(det, 0.0);
    for (int y = int(std::min({gy[0], gy[1], gy[2]})); y <= int(std::max({gy[0], gy[1], gy[2]})); ++y)
      for (int x = int(std::min({gx[0], gx[1], gx[2]})); x <= int(std::max({gx[0], gx[1], gx[2]})); ++x) {
        const double l0 = ((gy[1] - gy[2]) * (x - gx[2]) + (gx[2] - gx[1]) * (y - gy[2])) / det;
        const double l1 = ((gy[2] - gy[0]) * (x - gx[2]) + (gx[0] - gx[2]) * (y - gy[2])) / det;
        const double l2 = 1.0 - l0 - l1;
        if (l0 < -1e-9 || l1 < -1e-9 || l2 < -1e-9) continue;
        seen[std::size_t(y) * std::size_t(w) + std::size_t(x)] = 1;
        worst = std::max(worst, std::fabs(double(map.at(x, y)) * mh - (l0 * hy[0] + l1 * hy[1] + l2 * hy[2])));
      }
  }
  covered = std::all_of(seen.begin(), seen.end(), [](char c) { return c != 0; });
  (void)h;
  return worst;
}

TEST_F(MeshExport, ErrorBoundedMeshStaysWithinItsBoundAtEverySample) {
  const Heightmap map = roughMap(129, 129);
  RowRunner rows(2);
  std::size_t previous = map.sampleCount() + 1;
  for (const double bound : {0.5, 3.0, 20.0}) {
    SCOPED_TRACE(bound);
    HeightExportOptions opt;
    opt.meshErrorMetres = bound;
    ASSERT_TRUE(exportHeightmap(map, dir / "e.glb", opt, &rows));
    ASSERT_TRUE(exportHeightmap(map, dir / "e.obj", opt, &rows));
    const GlbMesh glb = readGlb(dir / "e.glb"), obj = readObj(dir / "e.obj");
    ASSERT_EQ(glb.idx, obj.idx) << "both formats hold the same triangles";
    ASSERT_EQ(glb.pos, obj.pos);
    bool covered = false;
    const double worst = maxDistanceFromSurface(map, glb, covered);
    EXPECT_TRUE(covered) << "every sample lies in a triangle (no holes)";
    EXPECT_LE(worst, bound + 1e-3) << "float32 positions: within a millimetre of the bound";
    const std::size_t vertices = glb.pos.size() / 3;
    EXPECT_LT(vertices, previous) << "a looser bound keeps fewer vertices";
    previous = vertices;
    for (std::size_t t = 0; t < glb.idx.size(); t += 3) {  // every triangle faces up
      const float* a = &glb.pos[std::size_t(glb.idx[t]) * 3];
      const float* b = &glb.pos[std::size_t(glb.idx[t + 1]) * 3];
      const float* c = &glb.pos[std::size_t(glb.idx[t + 2]) * 3];
      ASSERT_GT((b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]), 0.0f) << "triangle " << t / 3;
    }
    const auto j = nlohmann::json::parse(slurp(sidecarPath(dir / "e.glb")));
    EXPECT_EQ(j["vertices"]["count"], vertices);
    EXPECT_EQ(j["triangles"], glb.idx.size() / 3);
    EXPECT_EQ(j["mesh_error_m"]["bound"], bound);
    EXPECT_LE(j["mesh_error_m"]["measured"].get<double>(), bound);
    EXPECT_NEAR(j["mesh_error_m"]["measured"].get<double>(), worst, 1e-3);
  }
  EXPECT_LT(previous, map.sampleCount() / 20) << "a 20 m bound on 500 m of relief keeps few vertices";
}

TEST_F(MeshExport, ErrorBoundNeedsAnRtinGridAndAPositiveNumber) {
  HeightExportOptions opt;
  opt.meshErrorMetres = 1.0;
  auto r = exportHeightmap(roughMap(100, 100), dir / "a.glb", opt);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().exitCode(), 2);
  EXPECT_NE(r.error().describe().find("2^n + 1"), std::string::npos) << r.error().describe();
  EXPECT_FALSE(fs::exists(dir / "a.glb"));
  opt.meshResolution = 65;  // 100 -> 65 across and down: an RTIN grid
  ASSERT_TRUE(exportHeightmap(roughMap(100, 100), dir / "b.glb", opt));
  opt.meshErrorMetres = -1.0;
  r = exportHeightmap(roughMap(65, 65), dir / "c.obj", opt);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().exitCode(), 2);
  opt.meshErrorMetres = std::nan("");
  EXPECT_FALSE(exportHeightmap(roughMap(65, 65), dir / "c.obj", opt));
}

TEST_F(MeshExport, CancelledExportLeavesNoFile) {
  CancelToken cancel;
  cancel.cancel();
  RowRunner rows(2, &cancel);
  for (const char* name : {"x.glb", "x.obj"}) {
    auto r = exportHeightmap(roughMap(65, 65), dir / name, {}, &rows);
    ASSERT_FALSE(r);
    EXPECT_FALSE(fs::exists(dir / name));
  }
}

}  // namespace
}  // namespace orogen::io
