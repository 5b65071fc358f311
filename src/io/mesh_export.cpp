#include "io/mesh_export.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/huge_pages.hpp"
#include "core/normals.hpp"
#include "core/parallel.hpp"
#include "core/terrain_mesh.hpp"
#include "io/atomic_file.hpp"

namespace orogen::io {
namespace fs = std::filesystem;

namespace {

// What a mesh file holds: vertices at sample positions of `map` and triangles over them. Either the full
// grid (every sample, two triangles per quad with the (i00, i01, i10), (i10, i01, i11) split that the
// exports always had) or an RTIN mesh (core/terrain_mesh.hpp) oriented counter-clockwise from above.
struct MeshSource {
  const Heightmap* map = nullptr;
  int w = 0, h = 0;              // the grid
  const mesh::MeshData* rtin = nullptr;  // null: the full grid
  std::size_t vertexCount() const { return rtin ? rtin->vertexCount() : std::size_t(w) * std::size_t(h); }
  std::size_t triangleCount() const {
    return rtin ? rtin->triangleCount() : std::size_t(w - 1) * std::size_t(h - 1) * 2;
  }
  void vertexAt(std::size_t k, int& x, int& y) const {
    if (rtin) {
      x = rtin->vertices[k * 2];
      y = rtin->vertices[k * 2 + 1];
    } else {
      x = int(k % std::size_t(w));
      y = int(k / std::size_t(w));
    }
  }
  // Triangle t's vertex indices (0-based), counter-clockwise seen from above (+Y).
  std::array<std::uint32_t, 3> triangle(std::size_t t) const {
    if (!rtin) {
      const std::size_t q = t / 2;
      const std::size_t qx = q % std::size_t(w - 1), qy = q / std::size_t(w - 1);
      const auto i00 = std::uint32_t(qy * std::size_t(w) + qx);
      const auto i10 = i00 + 1, i01 = i00 + std::uint32_t(w), i11 = i01 + 1;
      if (t % 2 == 0) return {i00, i01, i10};
      return {i10, i01, i11};
    }
    std::array<std::uint32_t, 3> v{rtin->indices[t * 3], rtin->indices[t * 3 + 1], rtin->indices[t * 3 + 2]};
    const auto px = [&](std::uint32_t i) { return std::int64_t(rtin->vertices[std::size_t(i) * 2]); };
    const auto pz = [&](std::uint32_t i) { return std::int64_t(rtin->vertices[std::size_t(i) * 2 + 1]); };
    // Up (+Y) normal of (v0, v1, v2) with x east and z south: (z1 - z0)(x2 - x0) - (x1 - x0)(z2 - z0) > 0.
    const std::int64_t up = (pz(v[1]) - pz(v[0])) * (px(v[2]) - px(v[0])) - (px(v[1]) - px(v[0])) * (pz(v[2]) - pz(v[0]));
    if (up < 0) std::swap(v[1], v[2]);
    return v;
  }
};

// One vertex's attributes, computed exactly as the tinygltf-era exporter did (double, then float).
struct VertexFrame {
  double sp, halfX, halfZ, mh;
  int w, h;
  explicit VertexFrame(const Heightmap& m)
      : sp(m.spacingMetres()), halfX(m.widthMetres() / 2.0), halfZ(m.depthMetres() / 2.0),
        mh(m.extent().maxHeightMetres), w(m.width()), h(m.height()) {}
  void position(const Heightmap& m, int x, int y, float* p) const {
    p[0] = float(double(x) * sp - halfX);
    p[1] = float(double(m.at(x, y)) * mh);
    p[2] = float(double(y) * sp - halfZ);
  }
  void uv(int x, int y, float* t) const {
    t[0] = float(double(x) / double(w - 1));
    t[1] = float(double(y) / double(h - 1));
  }
};

constexpr std::size_t kBlockItems = std::size_t(1) << 16;  // vertices or triangles per block written at once
constexpr int kPieces = 64;                                 // parallel pieces of a block

// Calls piece(k0, k1) over [0, count) in blocks, each block's pieces in parallel, then flush() after each
// block; reports progress over [from, to] of the export. False when cancelled.
template <class Piece, class Flush>
bool inBlocks(std::size_t count, RowRunner* rows, const HeightExportOptions& opt, float from, float to,
              Piece&& piece, Flush&& flush) {
  for (std::size_t b0 = 0; b0 < count; b0 += kBlockItems) {
    const std::size_t b1 = std::min(count, b0 + kBlockItems);
    const std::size_t n = b1 - b0;
    const auto run = [&](int p0, int p1) {
      for (int p = p0; p < p1; ++p)
        piece(p, b0 + n * std::size_t(p) / kPieces, b0 + n * std::size_t(p + 1) / kPieces);
    };
    if (rows) {
      if (!rows->forRows(kPieces, run)) return false;
    } else {
      run(0, kPieces);
    }
    if (!flush()) return false;
    if (opt.progress) opt.progress(from + (to - from) * float(double(b1) / double(count)));
  }
  return true;
}

// ---- .glb -------------------------------------------------------------------------------------------------

// The JSON chunk: exactly what tinygltf 2.x wrote for this model (keys sorted, byteOffset 0 left out, float
// bounds as doubles), so default exports keep their bytes.
std::string glbJson(std::size_t n, std::size_t triangles, const std::array<float, 3>& lo,
                    const std::array<float, 3>& hi) {
  using Json = nlohmann::json;  // std::map: sorted keys, as tinygltf's
  const auto view = [](std::size_t offset, std::size_t length, int target) {
    Json v = {{"buffer", 0}, {"byteLength", length}, {"target", target}};
    if (offset) v["byteOffset"] = offset;
    return v;
  };
  const std::size_t posOff = 0, nrmOff = n * 12, uvOff = n * 24, idxOff = n * 32;
  Json j;
  j["accessors"] = Json::array(
      {{{"bufferView", 0}, {"componentType", 5126}, {"count", n}, {"max", {double(hi[0]), double(hi[1]), double(hi[2])}},
        {"min", {double(lo[0]), double(lo[1]), double(lo[2])}}, {"type", "VEC3"}},
       {{"bufferView", 1}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}},
       {{"bufferView", 2}, {"componentType", 5126}, {"count", n}, {"type", "VEC2"}},
       {{"bufferView", 3}, {"componentType", 5125}, {"count", triangles * 3}, {"type", "SCALAR"}}});
  j["asset"] = {{"generator", "Orogen"}, {"version", "2.0"}};
  j["bufferViews"] = Json::array({view(posOff, n * 12, 34962), view(nrmOff, n * 12, 34962), view(uvOff, n * 8, 34962),
                                  view(idxOff, triangles * 12, 34963)});
  j["buffers"] = Json::array({{{"byteLength", idxOff + triangles * 12}}});
  j["meshes"] = Json::array(
      {{{"name", "terrain"},
        {"primitives", Json::array({{{"attributes", {{"NORMAL", 1}, {"POSITION", 0}, {"TEXCOORD_0", 2}}},
                                     {"indices", 3},
                                     {"mode", 4}}})}}});
  j["nodes"] = Json::array({{{"mesh", 0}, {"name", "terrain"}}});
  j["scene"] = 0;
  j["scenes"] = Json::array({{{"nodes", Json::array({0})}}});
  return j.dump();
}

void putU32(std::string& s, std::uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);  // little-endian host (x86-64, arm64)
  s.append(b, 4);
}

Status writeGlb(const MeshSource& src, const fs::path& path, const HeightExportOptions& opt, RowRunner* rows) {
  const Heightmap& map = *src.map;
  const std::size_t n = src.vertexCount(), triangles = src.triangleCount();
  const std::size_t bytes = n * (3 + 3 + 2) * 4 + triangles * 3 * 4;
  if (bytes > (std::size_t(1) << 31))
    return Error::usage("a " + std::to_string(src.w) + "x" + std::to_string(src.h) +
                        " mesh is too large for .glb (over 2 GiB): choose a lower mesh resolution");
  const VertexFrame f(map);
  std::array<float, 3> lo{}, hi{};
  lo[0] = float(-f.halfX);
  hi[0] = float(double(src.w - 1) * f.sp - f.halfX);
  lo[2] = float(-f.halfZ);
  hi[2] = float(double(src.h - 1) * f.sp - f.halfZ);
  if (!src.rtin) {  // every sample is a vertex: the map's range
    const auto [mn, mx] = std::minmax_element(map.data().begin(), map.data().end());
    lo[1] = float(double(*mn) * f.mh);
    hi[1] = float(double(*mx) * f.mh);
  } else {
    lo[1] = INFINITY;
    hi[1] = -INFINITY;
    for (std::size_t k = 0; k < n; ++k) {
      int x, y;
      src.vertexAt(k, x, y);
      const float v = float(double(map.at(x, y)) * f.mh);
      lo[1] = std::min(lo[1], v);
      hi[1] = std::max(hi[1], v);
    }
  }
  std::string json = glbJson(n, triangles, lo, hi);
  while (json.size() % 4) json += ' ';
  const std::size_t binBytes = (bytes + 3) / 4 * 4;  // always aligned: every part is a multiple of 4
  std::string head;
  head += "glTF";
  putU32(head, 2);
  putU32(head, std::uint32_t(12 + 8 + json.size() + 8 + binBytes));
  putU32(head, std::uint32_t(json.size()));
  head += "JSON";
  head += json;
  putU32(head, std::uint32_t(binBytes));
  head.append("BIN\0", 4);

  return writeFileAtomically(path, [&](std::ostream& out) -> Status {
    out.write(head.data(), std::streamsize(head.size()));
    std::vector<float, UninitHugePageAllocator<float>> block(kBlockItems * 3);
    const auto flushBytes = [&](std::size_t count) {
      return [&, count]() -> bool {
        out.write(reinterpret_cast<const char*>(block.data()), std::streamsize(count));
        return bool(out);
      };
    };
    const float total = 3.0f * float(n) + float(triangles);
    float done = 0.0f;
    // Positions, normals, UVs: one pass each over the vertices, a block at a time.
    for (int attribute = 0; attribute < 3; ++attribute) {
      const std::size_t floats = attribute == 2 ? 2 : 3;
      std::size_t base = 0;
      const bool ok = inBlocks(
          n, rows, opt, done / total, (done + float(n)) / total,
          [&](int, std::size_t k0, std::size_t k1) {
            for (std::size_t k = k0; k < k1; ++k) {
              int x, y;
              src.vertexAt(k, x, y);
              float* d = block.data() + (k % kBlockItems) * floats;
              if (attribute == 0) {
                f.position(map, x, y, d);
              } else if (attribute == 1) {
                const Normal nr = normalAt(map, x, y);
                d[0] = nr[0], d[1] = nr[1], d[2] = nr[2];
              } else {
                f.uv(x, y, d);
              }
            }
          },
          [&]() -> bool {
            const std::size_t count = std::min(kBlockItems, n - base);
            base += count;
            return flushBytes(count * floats * 4)();
          });
      if (!ok) return out ? Error::cancelled() : Error("write failed (disk full?)");
      done += float(n);
    }
    std::size_t base = 0;
    auto* idx = reinterpret_cast<std::uint32_t*>(block.data());
    const bool ok = inBlocks(
        triangles, rows, opt, done / total, 1.0f,
        [&](int, std::size_t t0, std::size_t t1) {
          for (std::size_t t = t0; t < t1; ++t) {
            const auto v = src.triangle(t);
            std::uint32_t* d = idx + (t % kBlockItems) * 3;
            d[0] = v[0], d[1] = v[1], d[2] = v[2];
          }
        },
        [&]() -> bool {
          const std::size_t count = std::min(kBlockItems, triangles - base);
          base += count;
          return flushBytes(count * 12)();
        });
    if (!ok) return out ? Error::cancelled() : Error("write failed (disk full?)");
    return {};
  });
}

// ---- .obj -------------------------------------------------------------------------------------------------

// One piece of a block's text, formatted in place (no per-number string appends: those cost more than the
// number formatting itself). Its buffer is reused from block to block.
struct TextPiece {
  std::unique_ptr<char[]> data;
  std::size_t capacity = 0, size = 0;
  char* begin(std::size_t worstCase) {  // room for worstCase bytes
    if (capacity < worstCase) {
      data.reset(new char[worstCase]);
      capacity = worstCase;
    }
    return data.get();
  }
};

char* putFloat(char* p, float v) { return std::to_chars(p, p + 32, v).ptr; }  // shortest round-trip

// "a/a/a" for the 1-based index a (the vertex, its UV and its normal share the number).
char* putCorner(char* p, std::uint64_t index) {
  char buf[24];
  const std::size_t len = std::size_t(std::to_chars(buf, buf + sizeof buf, index).ptr - buf);
  std::memcpy(p, buf, len);
  p[len] = '/';
  std::memcpy(p + len + 1, buf, len);
  p[2 * len + 1] = '/';
  std::memcpy(p + 2 * len + 2, buf, len);
  return p + 3 * len + 2;
}

// Worst cases: a float takes at most 15 characters ("-1.23456789e-05"), an index 20.
constexpr std::size_t kVertexTextBytes = 2 + 3 * 15 + 2 + 1 + 3 + 3 * 15 + 2 + 1 + 3 + 2 * 15 + 1 + 1;
constexpr std::size_t kFaceTextBytes = 2 + 3 * (3 * 20 + 2) + 2 + 1;

Status writeObj(const MeshSource& src, const fs::path& path, const HeightExportOptions& opt, RowRunner* rows) {
  const Heightmap& map = *src.map;
  const std::size_t n = src.vertexCount(), triangles = src.triangleCount();
  const VertexFrame f(map);
  return writeFileAtomically(path, [&](std::ostream& out) -> Status {
    const std::string header = "# Orogen terrain mesh: metres, +Y up, +X east, +Z south\no terrain\n";
    out.write(header.data(), std::streamsize(header.size()));
    std::vector<TextPiece> texts(kPieces);  // one block's text, a piece each
    const auto flush = [&]() -> bool {
      for (TextPiece& t : texts) {
        out.write(t.data.get(), std::streamsize(t.size));
        t.size = 0;
      }
      return bool(out);
    };
    const float total = float(n) + float(triangles);
    bool ok = inBlocks(
        n, rows, opt, 0.0f, float(n) / total,
        [&](int piece, std::size_t k0, std::size_t k1) {
          TextPiece& t = texts[std::size_t(piece)];
          char* const start = t.begin((k1 - k0) * kVertexTextBytes);
          char* p = start;
          for (std::size_t k = k0; k < k1; ++k) {
            int x, y;
            src.vertexAt(k, x, y);
            float v[3], uv[2];
            f.position(map, x, y, v);
            const Normal nr = normalAt(map, x, y);
            f.uv(x, y, uv);
            *p++ = 'v', *p++ = ' ';
            p = putFloat(p, v[0]), *p++ = ' ';
            p = putFloat(p, v[1]), *p++ = ' ';
            p = putFloat(p, v[2]);
            *p++ = '\n', *p++ = 'v', *p++ = 'n', *p++ = ' ';
            p = putFloat(p, nr[0]), *p++ = ' ';
            p = putFloat(p, nr[1]), *p++ = ' ';
            p = putFloat(p, nr[2]);
            *p++ = '\n', *p++ = 'v', *p++ = 't', *p++ = ' ';
            p = putFloat(p, uv[0]), *p++ = ' ';
            p = putFloat(p, 1.0f - uv[1]);
            *p++ = '\n';
          }
          t.size = std::size_t(p - start);
        },
        flush);
    if (ok)
      ok = inBlocks(
          triangles, rows, opt, float(n) / total, 1.0f,
          [&](int piece, std::size_t t0, std::size_t t1) {
            TextPiece& t = texts[std::size_t(piece)];
            char* const start = t.begin((t1 - t0) * kFaceTextBytes);
            char* p = start;
            for (std::size_t k = t0; k < t1; ++k) {
              const auto v = src.triangle(k);
              *p++ = 'f', *p++ = ' ';
              p = putCorner(p, std::uint64_t(v[0]) + 1), *p++ = ' ';
              p = putCorner(p, std::uint64_t(v[1]) + 1), *p++ = ' ';
              p = putCorner(p, std::uint64_t(v[2]) + 1);
              *p++ = '\n';
            }
            t.size = std::size_t(p - start);
          },
          flush);
    if (!ok) return out ? Error::cancelled() : Error("write failed (disk full?)");
    return {};
  });
}

std::string shortest(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

}  // namespace

Result<MeshFileInfo> writeMeshFile(const Heightmap& full, const fs::path& path, ExportFormat format,
                                   const HeightExportOptions& opt, RowRunner* rows) {
  if (opt.meshResolution == 1 || opt.meshResolution < 0 || opt.meshResolution > kMaxSize)
    return Error::usage("mesh resolution " + std::to_string(opt.meshResolution) + ": must be 0 (full) or between " +
                        std::to_string(kMinSize) + " and " + std::to_string(kMaxSize));
  if (!(opt.meshErrorMetres >= 0.0) || !std::isfinite(opt.meshErrorMetres))
    return Error::usage("mesh error " + shortest(opt.meshErrorMetres) +
                        " m: must be 0 (the full grid) or a positive number of metres");
  Heightmap resampled;
  const Heightmap* map = &full;
  if (opt.meshResolution >= 2 && opt.meshResolution != full.width()) {
    const int rw = std::min(opt.meshResolution, kMaxSize);
    const int rh = std::clamp(int(std::lround(double(full.height() - 1) * double(rw - 1) / double(full.width() - 1))) + 1,
                              kMinSize, kMaxSize);
    resampled = full.resampled(rw, rh);
    map = &resampled;
  }
  MeshFileInfo info;
  info.gridWidth = map->width();
  info.gridHeight = map->height();
  mesh::MeshData rtin;
  MeshSource src{map, map->width(), map->height(), nullptr};
  if (opt.meshErrorMetres > 0.0) {
    if (!mesh::isRtinSize(map->width(), map->height()))
      return Error::usage("an error-bounded mesh needs a square grid of 2^n + 1 samples (65, 129, ..., 4097): " +
                          std::to_string(map->width()) + "x" + std::to_string(map->height()) +
                          " is not one (choose --size or --mesh-resolution accordingly)")
          .inFile(path.string());
    rtin = mesh::buildErrorBoundedMesh(*map, opt.meshErrorMetres, rows, &info.measuredErrorMetres);
    src.rtin = &rtin;
    info.errorBounded = true;
  }
  info.vertices = src.vertexCount();
  info.triangles = src.triangleCount();
  if (format == ExportFormat::Obj)
    OROGEN_TRY(writeObj(src, path, opt, rows));
  else
    OROGEN_TRY(writeGlb(src, path, opt, rows));
  return info;
}

}  // namespace orogen::io
