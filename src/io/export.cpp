#include "io/export.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/hash.hpp"
#include "core/huge_pages.hpp"
#include "core/normals.hpp"
#include "core/parallel.hpp"
#include "core/shading.hpp"
#include "io/atomic_file.hpp"
#include "io/exr_codec.hpp"
#include "io/file_util.hpp"
#include "io/gdal_plugin.hpp"
#include "io/mesh_export.hpp"
#include "io/png_codec.hpp"
#include "io/tiff_codec.hpp"

namespace orogen::io {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// Runs fn(y0, y1) over all rows, in parallel when a runner is given.
void eachRow(RowRunner* rows, int h, const std::function<void(int, int)>& fn) {
  if (rows)
    rows->forRows(h, fn);
  else
    fn(0, h);
}

struct HeightRange {
  float lo = 0.0f, hi = 0.0f;  // normalised
};

HeightRange rangeOf(const Heightmap& map) {
  HeightRange r{INFINITY, -INFINITY};
  for (float v : map.data()) {
    r.lo = std::min(r.lo, v);
    r.hi = std::max(r.hi, v);
  }
  if (!std::isfinite(r.lo) || !std::isfinite(r.hi)) r = {0.0f, 0.0f};
  return r;
}

// A tile's "tile" record: every flag `orogen verify` and --if-changed need to describe its job again (the same
// for every format, GeoTIFF included).
Json tileSidecar(const HeightExportOptions::Tile& t) {
  return {{"tiles", {t.tilesX, t.tilesY}}, {"index", {t.i, t.j}}, {"pass", t.pass},
          {"overlap", t.overlap},          {"tile_size", t.tileSize}, {"range_pass_size", t.rangePassSize}};
}

Json baseSidecar(const Heightmap& map, const fs::path& path, std::string_view kind, const HeightRange& r) {
  const double mh = map.extent().maxHeightMetres;
  Json j;
  j["generator"] = "orogen";
  j["file"] = path.filename().string();
  j["kind"] = kind;
  j["width"] = map.width();
  j["height"] = map.height();
  j["metres_per_pixel"] = map.spacingMetres();
  j["size_m"] = {{"x", map.widthMetres()}, {"z", map.depthMetres()}};
  if (map.isWindow())  // a tile: where it sits in the world's sample grid
    j["world"] = {{"width", map.worldWidth()}, {"height", map.worldHeight()}, {"x0", map.originX()}, {"y0", map.originY()},
                  {"size_m", {{"x", map.extent().sizeMetres}, {"z", map.worldDepthMetres()}}}};
  j["min_height_m"] = double(r.lo) * mh;
  j["max_height_m"] = double(r.hi) * mh;
  j["max_height_setting_m"] = mh;
  return j;
}

// Writes PATH.json for the file just written at `path`. An export is the file and its sidecar together: if
// the sidecar cannot be written, the file is removed again, so a failed export leaves nothing behind.
Status writeSidecar(const fs::path& path, const Json& j, ExportResult& result) {
  const fs::path side = sidecarPath(path);
  const std::string text = j.dump(2) + "\n";
  Status st = writeFileAtomically(side, [&](std::ostream& out) -> Status {
    out.write(text.data(), std::streamsize(text.size()));
    return {};
  });
  if (!st) {
    std::error_code ec;
    fs::remove(path, ec);
    return st;
  }
  result.sidecar = side;
  return {};
}

// Sidecar "export", "samples" and "document" of a raster export (defined at the end of this file).
void addContentHashes(Json& j, const Heightmap& map, ExportFormat format, const HeightExportOptions& opt,
                      const HeightRange& range, RowRunner* rows);

enum class Sample { UInt8, UInt16, Float };

// Writes an image to the temporary path the atomic writer gives us, each format with its own library: PNG
// with libpng, TIFF with libtiff, EXR with OpenEXR (none loads OpenImageIO). `format`: "png", "tiff" or
// "openexr" (float samples, one channel); `threads` compress TIFF strips and EXR blocks in parallel.
Status writeImage(const fs::path& path, std::string_view format, int w, int h, int channels, Sample sample,
                  const void* pixels, int pngCompression = 1, int threads = 1) {
  return writePathAtomically(path, [&](const fs::path& tmp) -> Status {
    const int bits = sample == Sample::UInt8 ? 8 : sample == Sample::UInt16 ? 16 : 32;
    if (format == "png") return writePng(tmp, w, h, channels, bits, pixels, {pngCompression});
    assert(channels == 1 && "writeImage: TIFF and EXR heightmaps have one channel");
    if (format == "tiff") return writeTiff(tmp, w, h, bits, pixels, threads);
    assert(sample == Sample::Float && "writeImage: EXR stores float samples");
    return writeExr(tmp, w, h, static_cast<const float*>(pixels), threads);
  });
}

}  // namespace

Status writeRgbaPng(const fs::path& path, int width, int height, const std::vector<std::uint8_t>& rgba) {
  const std::size_t n = std::size_t(width) * std::size_t(height);
  assert(rgba.size() == n * 4 && "writeRgbaPng: rgba must hold width * height * 4 bytes");
  std::vector<std::uint8_t> rgb(n * 3);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t c = 0; c < 3; ++c) rgb[i * 3 + c] = rgba[i * 4 + c];
  return writeImage(path, "png", width, height, 3, Sample::UInt8, rgb.data());
}

namespace {

// An encoder's output buffer, not zero-filled: every sample is written by the row loops that fill it, which
// then also fault its fresh pages in, in parallel (zero-filling a 2049^2 buffer first cost ~10 ms per file).
// Large ones sit on transparent huge pages (core/huge_pages.hpp): one fault per 2 MiB instead of per 4 KiB.
template <class T>
using SampleBuffer = std::vector<T, UninitHugePageAllocator<T>>;

std::size_t rowIndex(int y, int h, bool flip) { return std::size_t(flip ? h - 1 - y : y); }

struct IntegerEncoding {
  double lo = 0.0, hi = 1.0;  // normalised heights that map to 0 and the format's maximum
  std::string mode;
};

IntegerEncoding integerEncoding(const HeightRange& r, Normalisation n) {
  if (n == Normalisation::Range) return {0.0, 1.0, "range"};
  return {double(r.lo), double(r.hi), "minmax"};
}

// Heights -> unsigned integers 0..maxValue. Returns the number of clipped samples.
template <class T>
std::size_t encodeIntegers(const Heightmap& map, const IntegerEncoding& e, double maxValue, bool flip,
                           SampleBuffer<T>& out, RowRunner* rows) {
  const int w = map.width(), h = map.height();
  assert(out.size() == map.sampleCount());
  const double span = e.hi - e.lo;
  const float scale = span > 0.0 ? float(maxValue / span) : 0.0f;
  const float lo = float(e.lo);
  const float top = float(maxValue);
  std::vector<std::size_t> clipped(std::size_t(h), 0);
  eachRow(rows, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* src = map.row(y);
      T* dst = out.data() + rowIndex(y, h, flip) * std::size_t(w);
      std::size_t c = 0;
      for (int x = 0; x < w; ++x) {
        float v = (src[x] - lo) * scale + 0.5f;
        c += (v < 0.0f) | (v > top + 1.0f);
        v = std::clamp(v, 0.0f, top);
        dst[x] = T(v);
      }
      clipped[std::size_t(y)] = c;
    }
  });
  std::size_t total = 0;
  for (std::size_t c : clipped) total += c;
  return total;
}

void addEngineScales(Json& j, const Heightmap& map, const IntegerEncoding& e, double maxValue) {
  const double mh = map.extent().maxHeightMetres;
  const double loM = e.lo * mh, hiM = e.hi * mh;
  const double rangeM = hiM - loM;
  // Unreal: height_cm = location_z + (v - 32768) * z_scale / 128, for 16-bit v.
  const double zScale = rangeM * 12800.0 / 65535.0;
  if (maxValue == 65535.0) {
    j["unreal"] = {{"z_scale", zScale},
                   {"xy_scale", map.spacingMetres() * 100.0},
                   {"location_z_cm", loM * 100.0 + 32768.0 * zScale / 128.0}};
  }
  // Unity: height = v / max * terrain height, placed at position y.
  j["unity"] = {{"terrain_width_m", map.widthMetres()},
                {"terrain_length_m", map.depthMetres()},
                {"terrain_height_m", rangeM},
                {"position_y_m", loM},
                {"heightmap_resolution", map.width()}};
}

// Rows of text produced in parallel, then written in order.
Status writeTextRows(const fs::path& path, const std::string& header, int rowCount,
                     const std::function<void(int, std::string&)>& row, RowRunner* rows,
                     const std::string& footer = {}) {
  std::vector<std::string> texts(static_cast<std::size_t>(rowCount));
  eachRow(rows, rowCount, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) row(y, texts[std::size_t(y)]);
  });
  if (rows && rows->cancelled()) return Error::cancelled();
  return writeFileAtomically(path, [&](std::ostream& out) -> Status {
    out.write(header.data(), std::streamsize(header.size()));
    for (const std::string& t : texts) out.write(t.data(), std::streamsize(t.size()));
    out.write(footer.data(), std::streamsize(footer.size()));
    return {};
  });
}

void appendFloat(std::string& s, float v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}

Result<ExportResult> exportRaster(const Heightmap& map, const fs::path& path, ExportFormat format,
                                  const HeightExportOptions& opt, RowRunner* rows) {
  ExportResult result;
  const HeightRange range = rangeOf(map);
  const int w = map.width(), h = map.height();
  const double mh = map.extent().maxHeightMetres;
  const std::string_view fmtName = exportFormatName(format);
  int bits = opt.bits;
  if (bits == 0) bits = format == ExportFormat::Exr ? 32 : 16;
  const auto badBits = [&](std::string_view allowed) {
    return Error::usage(std::string(fmtName) + " cannot store " + std::to_string(bits) + "-bit heights (allowed: " +
                        std::string(allowed) + ")");
  };
  switch (format) {
    case ExportFormat::Png: if (bits != 8 && bits != 16) return badBits("8, 16"); break;
    case ExportFormat::Tiff: if (bits != 16 && bits != 32) return badBits("16, 32"); break;
    case ExportFormat::Exr: if (bits != 32) return badBits("32"); break;
    case ExportFormat::Raw: if (bits != 16) return badBits("16"); break;
    case ExportFormat::Asc: if (bits != 32 && opt.bits != 0) return badBits("32 (text, metres)"); break;
    default: break;
  }
  if (format == ExportFormat::Asc) bits = 32;
  Json j = baseSidecar(map, path, opt.mask ? "mask" : "heightmap", range);
  if (!opt.source.empty()) j["source"] = opt.source;
  if (opt.tile) j["tile"] = tileSidecar(*opt.tile);
  j["sea_level_m"] = opt.seaLevelMetres ? Json(*opt.seaLevelMetres) : Json(nullptr);
  j["format"] = fmtName;
  j["orientation"] = {{"row0", opt.flipY ? "south" : "north"}, {"column0", "west"}};

  const bool isFloat = bits == 32;
  if (isFloat) {
    j["sample_type"] = format == ExportFormat::Asc ? "text" : "float32";
    j["normalisation"] = {{"mode", "metres"}};
    if (format == ExportFormat::Asc) {
      const double cell = map.spacingMetres();
      char buf[32];
      auto r = std::to_chars(buf, buf + sizeof buf, cell);
      // The south-west sample's centre, the world's at 0,0 (a tile's where it sits in its world).
      const auto num = [](double v) {
        char b[32];
        auto e = std::to_chars(b, b + sizeof b, v);
        return std::string(b, e.ptr);
      };
      const double xll = double(map.originX()) * map.spacingMetres();
      const double yll = double(map.worldHeight() - map.originY() - h) * map.spacingMetres();
      const std::string header = "ncols " + std::to_string(w) + "\nnrows " + std::to_string(h) + "\nxllcenter " +
                                 num(xll) + "\nyllcenter " + num(yll) + "\ncellsize " + std::string(buf, r.ptr) +
                                 "\nNODATA_value -9999\n";
      OROGEN_TRY(writeTextRows(path, header, h, [&](int y, std::string& s) {
        const float* src = map.row(int(rowIndex(y, h, opt.flipY)));
        s.reserve(std::size_t(w) * 10);
        for (int x = 0; x < w; ++x) {
          if (x) s += ' ';
          appendFloat(s, float(double(src[x]) * mh));
        }
        s += '\n';
      }, rows));
    } else {
      SampleBuffer<float> metres(map.sampleCount());
      eachRow(rows, h, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* src = map.row(y);
          float* dst = metres.data() + rowIndex(y, h, opt.flipY) * std::size_t(w);
          for (int x = 0; x < w; ++x) dst[x] = float(double(src[x]) * mh);
        }
      });
      OROGEN_TRY(writeImage(path, format == ExportFormat::Exr ? "openexr" : "tiff", w, h, 1, Sample::Float,
                            metres.data(), 1, rows ? rows->threads() : 1));
    }
  } else {
    const double maxValue = bits == 8 ? 255.0 : 65535.0;
    const IntegerEncoding enc = integerEncoding(range, opt.normalisation);
    j["sample_type"] = bits == 8 ? "uint8" : "uint16";
    j["normalisation"] = {{"mode", enc.mode},
                          {"value_min", 0},
                          {"value_max", maxValue},
                          {"height_at_value_min_m", enc.lo * mh},
                          {"height_at_value_max_m", enc.hi * mh}};
    if (format == ExportFormat::Raw) j["byte_order"] = opt.bigEndian ? "big-endian" : "little-endian";
    std::size_t clipped = 0;
    if (bits == 8) {
      SampleBuffer<std::uint8_t> px(map.sampleCount());
      clipped = encodeIntegers(map, enc, maxValue, opt.flipY, px, rows);
      OROGEN_TRY(writeImage(path, "png", w, h, 1, Sample::UInt8, px.data(), opt.pngCompression));
    } else {
      SampleBuffer<std::uint16_t> px(map.sampleCount());
      clipped = encodeIntegers(map, enc, maxValue, opt.flipY, px, rows);
      if (format == ExportFormat::Raw) {
        const bool swap = opt.bigEndian;  // the file order; this build runs on little-endian x86-64/arm64
        if (swap)
          for (std::size_t i = 0; i < px.size(); ++i) px[i] = std::uint16_t((px[i] >> 8) | (px[i] << 8));
        OROGEN_TRY(writeFileAtomically(path, [&](std::ostream& out) -> Status {
          out.write(reinterpret_cast<const char*>(px.data()), std::streamsize(px.size() * 2));
          return {};
        }));
      } else {
        OROGEN_TRY(writeImage(path, format == ExportFormat::Png ? "png" : "tiff", w, h, 1, Sample::UInt16,
                              px.data(), opt.pngCompression, rows ? rows->threads() : 1));
      }
    }
    if (clipped)
      result.warnings.push_back(std::to_string(clipped) + " samples lie outside 0.." +
                                std::to_string(int(mh)) + " m and were clipped in " + path.filename().string() +
                                " (use the default minmax normalisation to keep them)");
    addEngineScales(j, map, enc, maxValue);
  }
  j["bits"] = bits;
  if (opt.sidecar) addContentHashes(j, map, format, opt, range, rows);
  if (opt.sidecar) OROGEN_TRY(writeSidecar(path, j, result));
  return result;
}

// A georeferenced float32 GeoTIFF through the GDAL module (HeightExportOptions::geo, docs/gis.md).
Result<ExportResult> exportGeoTiff(const Heightmap& map, const fs::path& path, const HeightExportOptions& opt,
                                   RowRunner* rows) {
  const GeoTiffOptions& geo = *opt.geo;
  if (opt.bits != 0 && opt.bits != 32)
    return Error::usage("a GeoTIFF stores float32 metres: --bits " + std::to_string(opt.bits) + " does not apply (use 32)");
  if (opt.flipY) return Error::usage("a GeoTIFF is north-up: --flip-y does not apply");
  ExportResult result;
  const HeightRange range = rangeOf(map);
  const int w = map.width(), h = map.height();
  const double mh = map.extent().maxHeightMetres;
  SampleBuffer<float> metres(map.sampleCount());
  eachRow(rows, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* src = map.row(y);
      float* dst = metres.data() + std::size_t(y) * std::size_t(w);
      for (int x = 0; x < w; ++x) dst[x] = float(double(src[x]) * mh);
    }
  });
  GdalWriteSpec spec;
  spec.width = w;
  spec.height = h;
  spec.samples = metres.data();
  spec.geoTransform = geoTransformOf(map, geo);
  spec.crs = geo.crs.c_str();
  spec.hasNodata = geo.nodata.has_value();
  spec.nodata = geo.nodata.value_or(0.0);
  spec.cog = geo.cog;
  spec.threads = rows ? rows->threads() : 1;
  OROGEN_TRY(writePathAtomically(path, [&](const fs::path& tmp) -> Status { return gdalWriteGeoTiff(tmp, spec); }));

  Json j = baseSidecar(map, path, opt.mask ? "mask" : "heightmap", range);
  if (!opt.source.empty()) j["source"] = opt.source;
  j["sea_level_m"] = opt.seaLevelMetres ? Json(*opt.seaLevelMetres) : Json(nullptr);
  j["format"] = exportFormatName(ExportFormat::Tiff);
  j["orientation"] = {{"row0", "north"}, {"column0", "west"}};
  j["sample_type"] = "float32";
  j["normalisation"] = {{"mode", "metres"}};
  j["bits"] = 32;
  j["geotiff"] = {{"crs", geo.crs.empty() ? Json(nullptr) : Json(geo.crs)},
                  {"crs_name", geo.crsName.empty() ? Json(nullptr) : Json(geo.crsName)},
                  {"origin", {{"x", geo.originX}, {"y", geo.originY}}},
                  {"nodata", geo.nodata ? Json(*geo.nodata) : Json(nullptr)},
                  {"cog", geo.cog},
                  {"geotransform", spec.geoTransform},
                  {"area_or_point", "Area"},
                  {"world_origin_sample", {{"column", map.originX()}, {"row", map.originY()}}}};
  if (opt.tile) j["tile"] = tileSidecar(*opt.tile);
  if (opt.sidecar) addContentHashes(j, map, ExportFormat::Tiff, opt, range, rows);
  if (opt.sidecar) OROGEN_TRY(writeSidecar(path, j, result));
  return result;
}

Result<ExportResult> exportMesh(const Heightmap& map, const fs::path& path, ExportFormat format,
                                const HeightExportOptions& opt, RowRunner* rows) {
  auto m = writeMeshFile(map, path, format, opt, rows);  // mesh_export.cpp
  if (!m) return std::move(m).error();
  ExportResult result;
  Json j = baseSidecar(map, path, "mesh", rangeOf(map));
  if (!opt.source.empty()) j["source"] = opt.source;
  j["sea_level_m"] = opt.seaLevelMetres ? Json(*opt.seaLevelMetres) : Json(nullptr);
  j["format"] = exportFormatName(format);
  j["vertices"] = {{"x", m->gridWidth}, {"z", m->gridHeight}, {"count", m->vertices}};
  j["triangles"] = m->triangles;
  j["mesh_metres_per_vertex"] = map.widthMetres() / double(m->gridWidth - 1);
  if (m->errorBounded)  // an RTIN over that grid: x and z are the grid's, vertices its samples kept
    j["mesh_error_m"] = {{"triangulation", "rtin"}, {"bound", opt.meshErrorMetres}, {"measured", m->measuredErrorMetres}};
  j["axes"] = {{"up", "+Y"}, {"east", "+X"}, {"south", "+Z"}, {"units", "metres"}, {"origin", "centre"}};
  if (opt.sidecar) OROGEN_TRY(writeSidecar(path, j, result));
  return result;
}

std::uint8_t unorm8(float v) { return std::uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

}  // namespace

fs::path sidecarPath(const fs::path& path) {
  fs::path p = path;
  p += ".json";
  return p;
}

Result<ExportFormat> exportFormatFor(const fs::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".png") return ExportFormat::Png;
  if (ext == ".tif" || ext == ".tiff") return ExportFormat::Tiff;
  if (ext == ".exr") return ExportFormat::Exr;
  if (ext == ".r16" || ext == ".raw") return ExportFormat::Raw;
  if (ext == ".asc") return ExportFormat::Asc;
  if (ext == ".obj") return ExportFormat::Obj;
  if (ext == ".glb") return ExportFormat::Glb;
  return Error::usage(path.string() + ": unknown output extension '" + ext +
                      "' (known: .png, .tif, .tiff, .exr, .r16, .raw, .asc, .obj, .glb)");
}

std::string_view exportFormatName(ExportFormat f) {
  switch (f) {
    case ExportFormat::Png: return "png";
    case ExportFormat::Tiff: return "tiff";
    case ExportFormat::Exr: return "exr";
    case ExportFormat::Raw: return "raw";
    case ExportFormat::Asc: return "asc";
    case ExportFormat::Obj: return "obj";
    case ExportFormat::Glb: return "glb";
  }
  return "?";
}

bool isMeshFormat(ExportFormat f) { return f == ExportFormat::Obj || f == ExportFormat::Glb; }

Result<ExportResult> exportHeightmap(const Heightmap& map, const fs::path& path, const HeightExportOptions& options,
                                     RowRunner* rows) {
  auto format = exportFormatFor(path);
  if (!format) return std::move(format).error();
  if (map.empty()) return Error("nothing to export: the heightmap is empty").inFile(path.string());
  if (options.pngCompression < 0 || options.pngCompression > 9)
    return Error::usage("PNG compression " + std::to_string(options.pngCompression) + ": must be between 0 and 9");
  if (isMeshFormat(*format)) {
    if (options.mask)
      return Error::usage(path.string() + ": " + options.source + " is a 0..1 mask, not heights: write it as an image");
    return exportMesh(map, path, *format, options, rows);
  }
  if (options.mask) {
    // Stored as values 0..1: the same map with a "maximum height" of 1, encoded over the full range.
    Heightmap unit = map;
    WorldExtent unitExtent = map.extent();  // a tile keeps its place in the world
    unitExtent.maxHeightMetres = 1.0;
    unit.setExtent(unitExtent);
    HeightExportOptions o = options;
    o.normalisation = Normalisation::Range;
    if (*format == ExportFormat::Tiff && o.geo) return exportGeoTiff(unit, path, o, rows);
    return exportRaster(unit, path, *format, o, rows);
  }
  if (*format == ExportFormat::Tiff && options.geo) return exportGeoTiff(map, path, options, rows);
  return exportRaster(map, path, *format, options, rows);
}

std::array<double, 6> geoTransformOf(const Heightmap& map, const GeoTiffOptions& geo) {
  const double s = map.spacingMetres();
  return {geo.originX + (double(map.originX()) - 0.5) * s, s, 0.0, geo.originY - (double(map.originY()) - 0.5) * s,
          0.0, -s};
}

Result<ExportResult> exportNormalMap(const Heightmap& map, const fs::path& path, NormalConvention convention,
                                     RowRunner* rows, bool sidecar) {
  if (lowerExtension(path) != ".png") return Error::usage(path.string() + ": normal maps are written as .png");
  const int w = map.width(), h = map.height();
  const auto normals = computeNormals(map, 1.0f, rows);
  SampleBuffer<std::uint8_t> px(map.sampleCount() * 3);
  const float gSign = convention == NormalConvention::OpenGl ? -1.0f : 1.0f;  // world z points south
  eachRow(rows, h, [&](int y0, int y1) {
    for (std::size_t i = std::size_t(y0) * std::size_t(w); i < std::size_t(y1) * std::size_t(w); ++i) {
      const Normal& n = normals[i];
      px[i * 3 + 0] = unorm8(n[0] * 0.5f + 0.5f);
      px[i * 3 + 1] = unorm8(gSign * n[2] * 0.5f + 0.5f);
      px[i * 3 + 2] = unorm8(n[1] * 0.5f + 0.5f);
    }
  });
  OROGEN_TRY(writeImage(path, "png", w, h, 3, Sample::UInt8, px.data()));
  ExportResult result;
  Json j = baseSidecar(map, path, "normal-map", rangeOf(map));
  j["format"] = "png";
  j["bits"] = 8;
  j["convention"] = convention == NormalConvention::OpenGl ? "opengl" : "directx";
  j["channels"] = {{"r", "+X east"},
                   {"g", convention == NormalConvention::OpenGl ? "north (-Z)" : "south (+Z)"},
                   {"b", "+Y up"}};
  j["orientation"] = {{"row0", "north"}, {"column0", "west"}};
  if (sidecar) OROGEN_TRY(writeSidecar(path, j, result));
  return result;
}

Result<ExportResult> exportColourMap(const Heightmap& map, const fs::path& path, const ViewSettings& view, bool lit,
                                     RowRunner* rows, bool sidecar, std::optional<double> seaLevelMetres,
                                     std::span<const float> albedo) {
  if (lowerExtension(path) != ".png") return Error::usage(path.string() + ": colour maps are written as .png");
  assert((albedo.empty() || albedo.size() == map.sampleCount() * 3) && "exportColourMap: albedo of another size");
  const int w = map.width(), h = map.height();
  const auto normals = computeNormals(map, view.exaggeration, rows);
  const double mh = map.extent().maxHeightMetres;
  const double sea = seaLevelMetres && mh > 0.0 ? *seaLevelMetres / mh : -INFINITY;  // normalised
  const Normal sun = sunDirection(view);
  SampleBuffer<std::uint8_t> px(map.sampleCount() * 3);
  eachRow(rows, h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* src = map.row(y);
      for (int x = 0; x < w; ++x) {
        const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
        Rgb c;
        if (!albedo.empty()) {
          const Rgb a{albedo[i * 3], albedo[i * 3 + 1], albedo[i * 3 + 2]};
          c = lit ? shadeAlbedo(view, a, normals[i]) : a;
        } else {
          c = lit ? shadeSample(view, src[x], normals[i]) : surfaceColour(view, src[x], normals[i]);
        }
        // Water as the renderer draws it, seen from straight above (the sun's glint only when lit).
        if (sea > double(src[x])) c = shadeWater(view, c, float((sea - double(src[x])) * mh), 1.0f, lit ? sun[1] : 0.0f);
        px[i * 3 + 0] = unorm8(c[0]);
        px[i * 3 + 1] = unorm8(c[1]);
        px[i * 3 + 2] = unorm8(c[2]);
      }
    }
  });
  OROGEN_TRY(writeImage(path, "png", w, h, 3, Sample::UInt8, px.data()));
  ExportResult result;
  Json j = baseSidecar(map, path, "colour-map", rangeOf(map));
  j["format"] = "png";
  j["bits"] = 8;
  j["shading"] = albedo.empty() ? std::string(kShadingModeNames[std::size_t(view.shading)]) : std::string("materials");
  j["lit"] = lit;
  j["sea_level_m"] = seaLevelMetres ? Json(*seaLevelMetres) : Json(nullptr);
  j["orientation"] = {{"row0", "north"}, {"column0", "west"}};
  if (sidecar) OROGEN_TRY(writeSidecar(path, j, result));
  return result;
}

// ---- Samples as stored, and the sidecar's content hashes (orogen verify, docs/export.md) ---------------

namespace {

int effectiveBits(ExportFormat format, const HeightExportOptions& opt) {
  if (format == ExportFormat::Asc || (format == ExportFormat::Tiff && opt.geo)) return 32;
  if (opt.bits != 0) return opt.bits;
  return format == ExportFormat::Exr ? 32 : 16;
}

// The samples exportRaster() stores (without the mask step: exportHeightmap() has already applied it), in
// file order, little-endian, handed to piece(data, bytes) a block of rows at a time: hashing them needs no
// full-size buffer (fresh pages cost more than the encoding). Integer samples go through the exporter's own
// encodeIntegers(), on a copy of each block's rows. `header` gets their description (no bytes); `range` is
// rangeOf(map).
template <class Fn>
Status forStoredSamples(const Heightmap& map, ExportFormat format, const HeightExportOptions& opt,
                        const HeightRange& range, RowRunner* rows, EncodedSamples& header, Fn&& piece) {
  if (isMeshFormat(format))
    return Error::usage(std::string(exportFormatName(format)) + " is a mesh, not a raster of samples");
  const int bits = effectiveBits(format, opt);
  if (bits != 8 && bits != 16 && bits != 32)
    return Error::usage(std::to_string(bits) + "-bit samples are not a raster export");
  const int w = map.width(), h = map.height();
  const double mh = map.extent().maxHeightMetres;
  header.format = std::string(exportFormatName(format));
  header.width = w;
  header.height = h;
  header.type = bits == 32 ? SampleType::Float32 : bits == 8 ? SampleType::UInt8 : SampleType::UInt16;
  const double maxValue = bits == 8 ? 255.0 : 65535.0;
  const IntegerEncoding enc = integerEncoding(range, opt.normalisation);
  if (bits != 32) {
    header.metresAtZero = enc.lo * mh;
    header.metresPerUnit = (enc.hi - enc.lo) * mh / maxValue;
  }
  const int blockRows = std::min(h, 64);
  // File rows [r0, r0 + n) are map rows [r0, r0 + n), or with flipY map rows h - r0 - n .. h - r0 - 1
  // reversed.
  Heightmap block;  // integer formats: the block's map rows, encoded with flip = opt.flipY
  const std::size_t blockSamples = std::size_t(w) * std::size_t(blockRows);
  SampleBuffer<std::uint8_t> px8(bits == 8 ? blockSamples : 0);
  SampleBuffer<std::uint16_t> px16(bits == 16 ? blockSamples : 0);
  std::vector<float> metres;  // float formats
  if (bits == 32)
    metres.resize(std::size_t(blockRows) * std::size_t(w));
  else
    block = Heightmap(w, blockRows, map.extent());
  for (int r0 = 0; r0 < h; r0 += blockRows) {
    const int n = std::min(blockRows, h - r0);
    const std::size_t rowBytes = std::size_t(w) * sampleBytes(header.type);
    if (bits == 32) {
      eachRow(rows, n, [&](int i0, int i1) {
        for (int i = i0; i < i1; ++i) {
          const int fileRow = r0 + i;
          const float* src = map.row(opt.flipY ? h - 1 - fileRow : fileRow);
          float* dst = metres.data() + std::size_t(i) * std::size_t(w);
          for (int x = 0; x < w; ++x) dst[x] = float(double(src[x]) * mh);
        }
      });
      piece(metres.data(), std::size_t(n) * rowBytes);  // little-endian host (sample_hash.cpp)
      continue;
    }
    // The block's n map rows, in map order; a short last block fills the rows that come out first.
    const int firstMapRow = opt.flipY ? h - r0 - n : r0;
    const int at = opt.flipY ? blockRows - n : 0;
    for (int i = 0; i < n; ++i)
      std::memcpy(block.row(at + i), map.row(firstMapRow + i), std::size_t(w) * sizeof(float));
    if (bits == 8) {
      encodeIntegers(block, enc, maxValue, opt.flipY, px8, rows);
      piece(px8.data(), std::size_t(n) * rowBytes);
    } else {
      encodeIntegers(block, enc, maxValue, opt.flipY, px16, rows);
      piece(px16.data(), std::size_t(n) * rowBytes);
    }
  }
  return {};
}

void addContentHashes(Json& j, const Heightmap& map, ExportFormat format, const HeightExportOptions& opt,
                      const HeightRange& range, RowRunner* rows) {
  j["sidecar_version"] = kSidecarVersion;
  // What verify needs to encode the samples again exactly as they were written.
  // source null: the document's final terrain (a node id could be "terrain").
  j["export"] = {{"source", opt.source.empty() ? Json(nullptr) : Json(opt.source)},
                 {"mask", opt.mask},
                 {"bits", effectiveBits(format, opt)},
                 {"normalise", opt.normalisation == Normalisation::Range ? "range" : "minmax"},
                 {"flip_y", opt.flipY},
                 {"big_endian", opt.bigEndian && format == ExportFormat::Raw},
                 {"options_key", hashHex(exportOptionsKey(format, opt))}};
  EncodedSamples header;
  std::optional<XxhStream> hash;  // begun at the first piece, once `header` is filled in
  const auto piece = [&](const void* data, std::size_t bytes) {
    if (!hash) hash.emplace(header);
    hash->update(data, bytes);
  };
  if (!forStoredSamples(map, format, opt, range, rows, header, piece).ok() || !hash) return;
  if (header.type != SampleType::Float32) {
    j["export"]["height_at_value_0_m"] = header.metresAtZero;
    j["export"]["metres_per_value"] = header.metresPerUnit;
  }
  j["samples"] = {{"algorithm", kSampleHashAlgorithm},
                  {"hash", hashHex(hash->digest())},
                  {"header", sampleHashHeader(header)},
                  {"type", sampleTypeName(header.type)},
                  {"count", header.count()},
                  {"row_order", opt.flipY ? "south first (file order)" : "north first (file order)"}};
  if (opt.document) {
    const ExportDocument& d = *opt.document;
    j["document"] = {{"generator_version", d.generatorVersion},
                     {"content_key", hashHex(d.contentKey)},
                     {"text_algorithm", kSampleHashAlgorithm},
                     {"text_hash", hashHex(xxh64(d.projectText))},
                     {"base_dir", d.baseDir},
                     {"project", d.projectText}};
    Json inputs = Json::array();
    for (const ExportDocument::Input& in : d.inputs)
      inputs.push_back({{"node", in.node},
                        {"parameter", in.parameter},
                        {"path", in.path},
                        {"bytes", in.digest ? Json(in.digest->bytes) : Json(nullptr)},
                        {"xxh64", in.digest ? Json(hashHex(in.digest->hash)) : Json(nullptr)}});
    j["document"]["inputs"] = std::move(inputs);
  }
}

Result<EncodedSamples> encodeRaster(const Heightmap& map, ExportFormat format, const HeightExportOptions& opt,
                                    RowRunner* rows) {
  EncodedSamples s;
  std::vector<std::uint8_t> bytes;
  bytes.reserve(map.sampleCount() * 4);
  OROGEN_TRY(forStoredSamples(map, format, opt, rangeOf(map), rows, s, [&](const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes.insert(bytes.end(), p, p + n);
  }));
  s.bytes = std::move(bytes);
  return s;
}

}  // namespace

std::uint64_t exportOptionsKey(ExportFormat format, const HeightExportOptions& opt) {
  Hasher h;
  h.add(std::string_view("export-options 1")).add(exportFormatName(format));
  h.add(std::uint64_t(effectiveBits(format, opt))).add(std::uint64_t(opt.normalisation == Normalisation::Range));
  h.add(std::uint64_t(opt.flipY)).add(std::uint64_t(opt.bigEndian && format == ExportFormat::Raw));
  h.add(std::uint64_t(format == ExportFormat::Png ? opt.pngCompression : 0));
  h.add(std::uint64_t(opt.mask)).add(std::string_view(opt.source));
  h.add(std::uint64_t(opt.seaLevelMetres.has_value())).add(opt.seaLevelMetres.value_or(0.0));
  h.add(std::uint64_t(opt.geo.has_value() && format == ExportFormat::Tiff));
  if (opt.geo && format == ExportFormat::Tiff)
    h.add(std::string_view(opt.geo->crs)).add(opt.geo->originX).add(opt.geo->originY)
        .add(std::uint64_t(opt.geo->nodata.has_value())).add(opt.geo->nodata.value_or(0.0)).add(std::uint64_t(opt.geo->cog));
  h.add(std::uint64_t(opt.tile.has_value()));
  if (opt.tile)
    h.add(std::uint64_t(opt.tile->tilesX)).add(std::uint64_t(opt.tile->tilesY)).add(std::uint64_t(opt.tile->i))
        .add(std::uint64_t(opt.tile->j)).add(std::string_view(opt.tile->pass)).add(std::uint64_t(opt.tile->overlap))
        .add(std::uint64_t(opt.tile->tileSize)).add(std::uint64_t(opt.tile->rangePassSize));
  return h.value();
}

Result<EncodedSamples> encodeHeightSamples(const Heightmap& map, ExportFormat format,
                                           const HeightExportOptions& options, RowRunner* rows) {
  if (map.empty()) return Error("nothing to encode: the heightmap is empty");
  if (options.mask) {
    // As exportHeightmap(): values 0..1, encoded over the full range.
    Heightmap unit = map;
    WorldExtent unitExtent = map.extent();  // a tile keeps its place in the world
    unitExtent.maxHeightMetres = 1.0;
    unit.setExtent(unitExtent);
    HeightExportOptions o = options;
    o.normalisation = Normalisation::Range;
    return encodeRaster(unit, format, o, rows);
  }
  return encodeRaster(map, format, options, rows);
}

}  // namespace orogen::io
