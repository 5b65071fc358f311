#include "io/image_import.hpp"


#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <list>
#include <memory>
#include <mutex>

#include "io/exr_codec.hpp"
#include "io/file_util.hpp"
#include "io/gdal_plugin.hpp"
#include "io/oiio_plugin.hpp"
#include "io/png_codec.hpp"
#include "io/tiff_codec.hpp"

namespace orogen::io {
namespace fs = std::filesystem;
namespace {

constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(4) << 30;  // 4 GiB

Error tooLarge(const std::string& file, long long w, long long h) {
  return Error("image is " + std::to_string(w) + "x" + std::to_string(h) + ": heightmaps must be between " +
               std::to_string(kMinSize) + "x" + std::to_string(kMinSize) + " and " + std::to_string(kMaxSize) +
               "x" + std::to_string(kMaxSize))
      .inFile(file);
}

bool sizeOk(long long w, long long h) { return w >= kMinSize && h >= kMinSize && w <= kMaxSize && h <= kMaxSize; }

// A decoded float image as a heightmap: float files in metres, integer files as 0..1 of their range.
Result<Heightmap> toHeightmap(const fs::path& path, int w, int h, bool isFloat, std::vector<float>& pixels) {
  if (!sizeOk(w, h) || pixels.empty()) return tooLarge(path.string(), w, h);
  WorldExtent ext;
  ext.maxHeightMetres = isFloat ? 1.0 : 0.0;
  Heightmap map(w, h, ext);
  float* out = map.data().data();
  for (std::size_t i = 0; i < map.sampleCount(); ++i) out[i] = std::isfinite(pixels[i]) ? pixels[i] : 0.0f;
  return map;
}

// Formats without a codec of their own (JPEG, HDR, TGA, unusual TIFF layouts...): OpenImageIO, loaded on
// first use (~0.5 s).
Result<Heightmap> loadWithOiio(const fs::path& path) {
  auto img = oiioRead(path, kMaxSize);
  if (!img) return std::move(img).error();
  return toHeightmap(path, img->width, img->height, img->isFloat, img->pixels);
}

// Rasters GDAL reads (DEMs: GeoTIFF, SRTM .hgt, ...) through the GDAL module, loaded on first use. Heights stay
// in metres (extent().maxHeightMetres == 1) for every sample type but 8-bit, which is a picture's 0..1 as in
// PNG; a band unit of feet is converted. Nodata and NaN samples become the raster's lowest valid height (0 when
// there is none). The geotransform's pixel size gives extent().sizeMetres, as .asc's cellsize does (degrees of
// a geographic raster are converted at its centre latitude).
Result<Heightmap> loadWithGdal(const fs::path& path) {
  auto r = gdalRead(path, kMaxSize);
  if (!r) return std::move(r).error();
  const GdalRasterInfo& info = r->info;
  if (!sizeOk(info.width, info.height)) return tooLarge(path.string(), info.width, info.height);
  const bool picture = info.dataType == "Byte";
  std::string unit = info.unit;
  for (char& c : unit) c = char(std::tolower(static_cast<unsigned char>(c)));
  double toMetres = picture ? 1.0 / 255.0 : 1.0;
  if (unit == "ft" || unit == "foot" || unit == "feet" || unit == "international foot") toMetres = 0.3048;
  if (unit == "us-ft" || unit == "us survey foot" || unit == "ftus") toMetres = 1200.0 / 3937.0;
  WorldExtent ext;
  ext.maxHeightMetres = picture ? 0.0 : 1.0;
  if (info.hasGeoTransform) {
    double dx = std::fabs(info.geoTransform[1]);
    if (info.geographic) {
      const double lat = info.geoTransform[3] + info.geoTransform[5] * double(info.height) / 2.0;
      dx *= 111319.49079327357 * std::cos(lat * 3.14159265358979323846 / 180.0);
    } else {
      dx *= info.linearUnitMetres;
    }
    if (std::isfinite(dx) && dx * double(info.width - 1) >= 1.0) ext.sizeMetres = dx * double(info.width - 1);
  }
  Heightmap map(info.width, info.height, ext);
  float* out = map.data().data();
  float lowest = INFINITY;
  for (float v : r->samples)
    if (std::isfinite(v)) lowest = std::min(lowest, float(double(v) * toMetres));
  if (!std::isfinite(lowest)) lowest = 0.0f;
  for (std::size_t i = 0; i < map.sampleCount(); ++i)
    out[i] = std::isfinite(r->samples[i]) ? float(double(r->samples[i]) * toMetres) : lowest;
  return map;
}

// A TIFF with GeoTIFF tags (or GDAL's nodata tag) in its first directory: a DEM for GDAL, not a picture for
// libtiff. Only the header and the first directory's tag numbers are read.
bool isGeoTiff(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[16] = {};
  if (!in.read(reinterpret_cast<char*>(head), 8)) return false;
  const bool le = head[0] == 'I' && head[1] == 'I';
  if (!le && !(head[0] == 'M' && head[1] == 'M')) return false;
  const auto u16 = [le](const unsigned char* b) { return le ? unsigned(b[0]) | unsigned(b[1]) << 8 : unsigned(b[1]) | unsigned(b[0]) << 8; };
  const auto u64 = [le](const unsigned char* b, int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t(b[le ? i : n - 1 - i]) << (8 * i);
    return v;
  };
  const unsigned magic = u16(head + 2);
  const bool big = magic == 43;
  if (magic != 42 && !big) return false;
  std::uint64_t ifd = 0;
  if (big) {
    if (!in.read(reinterpret_cast<char*>(head + 8), 8)) return false;
    ifd = u64(head + 8, 8);
  } else {
    ifd = u64(head + 4, 4);
  }
  in.seekg(std::streamoff(ifd));
  unsigned char cnt[8] = {};
  if (!in.read(reinterpret_cast<char*>(cnt), big ? 8 : 2)) return false;
  const std::uint64_t n = std::min<std::uint64_t>(big ? u64(cnt, 8) : u16(cnt), 4096);
  const int entry = big ? 20 : 12;
  std::vector<unsigned char> tags(std::size_t(n) * std::size_t(entry));
  if (!in.read(reinterpret_cast<char*>(tags.data()), std::streamsize(tags.size()))) return false;
  for (std::uint64_t i = 0; i < n; ++i) {
    const unsigned tag = u16(tags.data() + i * std::uint64_t(entry));
    // ModelPixelScale, ModelTiepoint, ModelTransformation, GeoKeyDirectory, GDAL_NODATA
    if (tag == 33550 || tag == 33922 || tag == 34264 || tag == 34735 || tag == 42113) return true;
  }
  return false;
}

// Extensions of DEM formats no codec of Orogen's own reads: straight to GDAL.
bool isGdalExtension(const std::string& ext) {
  for (const char* e : {".hgt", ".dem", ".dt0", ".dt1", ".dt2", ".bil", ".bt", ".ter", ".grd", ".nc", ".img", ".adf",
                        ".flt", ".vrt", ".xyz"})
    if (ext == e) return true;
  return false;
}

// TIFF through libtiff (tiff_codec.hpp); layouts it does not handle go to OpenImageIO.
Result<Heightmap> loadTiff(const fs::path& path) {
  DecodedImage img;
  std::string error;
  switch (readTiff(path, kMaxSize, img, error)) {
    case TiffRead::Ok: return toHeightmap(path, img.width, img.height, img.isFloat, img.pixels);
    case TiffRead::Unsupported: return loadWithOiio(path);
    case TiffRead::Failed: break;
  }
  return Error("cannot read image: " + error).inFile(path.string());
}

Result<Heightmap> loadExr(const fs::path& path) {
  auto img = readExr(path, kMaxSize, 4);
  if (!img) return std::move(img).error();
  return toHeightmap(path, img->width, img->height, img->isFloat, img->pixels);
}

// PNG through libpng (png_codec.hpp): no OpenImageIO to load for the commonest heightmap format, and no
// leak on a damaged file (OpenImageIO's PNG reader longjmps over C++ frames).
Result<Heightmap> loadPng(const fs::path& path) {
  Heightmap map;
  int badW = -1, badH = -1;  // a size out of range, seen before decoding
  auto size = readPngInto(path, kMaxSize, [&](int w, int h) -> float* {
    if (!sizeOk(w, h)) {
      badW = w, badH = h;
      return nullptr;
    }
    WorldExtent ext;
    ext.maxHeightMetres = 0.0;  // integer samples: no unit of their own
    map = Heightmap(w, h, ext);
    return map.data().data();
  });
  if (badW >= 0) return tooLarge(path.string(), badW, badH);
  if (!size) return std::move(size).error();
  if (map.empty()) return tooLarge(path.string(), size->width, size->height);  // over kMaxSize: not decoded
  return map;
}

Result<Heightmap> loadRaw(const fs::path& path, int w, int h, bool bigEndian) {
  const std::string file = path.string();
  auto bytes = readFileBytes(path, kMaxFileBytes);
  if (!bytes) return std::move(bytes).error();
  const std::size_t n = bytes->size();
  if (w <= 0 || h <= 0) {
    // A square 16-bit grid: side = sqrt(bytes / 2).
    const auto side = (long long)std::llround(std::sqrt(double(n) / 2.0));
    if (side * side * 2 != (long long)n)
      return Error("RAW file of " + std::to_string(n) +
                   " bytes is not a square 16-bit grid: give its width and height")
          .inFile(file);
    w = h = int(std::min<long long>(side, kMaxSize + 1));
    if (!sizeOk(side, side)) return tooLarge(file, side, side);
  }
  if (!sizeOk(w, h)) return tooLarge(file, w, h);
  const std::size_t samples = std::size_t(w) * std::size_t(h);
  WorldExtent ext;
  ext.maxHeightMetres = 0.0;
  Heightmap map(w, h, ext);
  float* out = map.data().data();
  const auto* b = reinterpret_cast<const unsigned char*>(bytes->data());
  if (n == samples * 2) {
    for (std::size_t i = 0; i < samples; ++i) {
      const unsigned v = bigEndian ? (unsigned(b[2 * i]) << 8) | b[2 * i + 1] : (unsigned(b[2 * i + 1]) << 8) | b[2 * i];
      out[i] = float(double(v) / 65535.0);
    }
  } else if (n == samples) {
    for (std::size_t i = 0; i < samples; ++i) out[i] = float(double(b[i]) / 255.0);
  } else {
    return Error("RAW file has " + std::to_string(n) + " bytes; a " + std::to_string(w) + "x" + std::to_string(h) +
                 " grid needs " + std::to_string(samples * 2) + " (16-bit) or " + std::to_string(samples) +
                 " (8-bit)")
        .inFile(file);
  }
  return map;
}

// The header of an ESRI ASCII grid: ncols, nrows, xllcorner|xllcenter, yllcorner|yllcenter, cellsize, optional
// NODATA_value. Parsed from `p` (left after it), counting lines in `line`.
struct AscHeader {
  long long ncols = -1, nrows = -1;
  double cellsize = -1.0, nodata = 0.0;
  bool hasNodata = false;
};

void skipAscSpace(const char*& p, const char* end, int& line) {
  while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n' || *p == ',')) {
    if (*p == '\n') ++line;
    ++p;
  }
}

Error ascError(const fs::path& path, int line, const std::string& what) {
  return Error("ESRI ASCII grid: " + what).inFile(path.string(), line);
}

Result<AscHeader> parseAscHeader(const fs::path& path, const char*& p, const char* end, int& line) {
  AscHeader h;
  for (;;) {
    skipAscSpace(p, end, line);
    if (p >= end || !std::isalpha(static_cast<unsigned char>(*p))) break;
    const char* k = p;
    while (p < end && (std::isalnum(static_cast<unsigned char>(*p)) || *p == '_')) ++p;
    std::string key(k, p);
    std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    skipAscSpace(p, end, line);
    double v = 0.0;
    auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc() || !std::isfinite(v)) return ascError(path, line, "header '" + key + "' needs a number");
    p = r.ptr;
    if (key == "ncols") h.ncols = (long long)v;
    else if (key == "nrows") h.nrows = (long long)v;
    else if (key == "cellsize") h.cellsize = v;
    else if (key == "nodata_value") { h.nodata = v; h.hasNodata = true; }
    else if (key != "xllcorner" && key != "yllcorner" && key != "xllcenter" && key != "yllcenter")
      return ascError(path, line, "unknown header '" + key + "'");
  }
  if (h.ncols < 0 || h.nrows < 0) return ascError(path, line, "missing ncols or nrows");
  return h;
}

// ESRI ASCII grid: its header (parseAscHeader) then nrows lines of ncols numbers, the first line being the
// north edge.
Result<Heightmap> loadAsc(const fs::path& path) {
  const std::string file = path.string();
  auto bytes = readFileBytes(path, kMaxFileBytes);
  if (!bytes) return std::move(bytes).error();
  const char* p = bytes->data();
  const char* end = p + bytes->size();
  int line = 1;
  const auto skipSpace = [&] { skipAscSpace(p, end, line); };
  const auto bad = [&](const std::string& what) { return ascError(path, line, what); };
  auto header = parseAscHeader(path, p, end, line);
  if (!header) return std::move(header).error();
  const long long ncols = header->ncols, nrows = header->nrows;
  const double cellsize = header->cellsize, nodata = header->nodata;
  const bool hasNodata = header->hasNodata;
  if (!sizeOk(ncols, nrows)) return tooLarge(file, ncols, nrows);
  WorldExtent ext;
  ext.maxHeightMetres = 1.0;
  if (cellsize > 0.0 && cellsize * double(ncols - 1) >= 1.0) ext.sizeMetres = cellsize * double(ncols - 1);
  Heightmap map(int(ncols), int(nrows), ext);
  float* out = map.data().data();
  const std::size_t samples = map.sampleCount();
  std::vector<std::size_t> missing;
  float lowest = INFINITY;
  for (std::size_t i = 0; i < samples; ++i) {
    skipSpace();
    double v = 0.0;
    auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc())
      return bad(p >= end ? "file ends after " + std::to_string(i) + " of " + std::to_string(samples) + " values"
                          : "expected a number");
    p = r.ptr;
    if ((hasNodata && v == nodata) || !std::isfinite(v)) {
      missing.push_back(i);
      continue;
    }
    out[i] = float(v);
    lowest = std::min(lowest, out[i]);
  }
  skipSpace();
  if (p != end) return bad("more values than ncols x nrows");
  // NODATA cells become the lowest valid height (or 0 if there is none).
  for (std::size_t i : missing) out[i] = std::isfinite(lowest) ? lowest : 0.0f;
  return map;
}

fs::path resolve(const std::string& path, const fs::path& baseDir) {
  fs::path p(path);
  if (p.is_relative() && !baseDir.empty()) p = baseDir / p;
  return p;
}

struct CacheEntry {
  std::string key;
  std::shared_ptr<const Heightmap> map;  // null after the file's first load (see registerImageLoader)
};

}  // namespace

Result<Heightmap> importHeightmap(const ImageLoadRequest& req) {
  if (req.path.empty()) return Error::usage("no image file given");
  const fs::path path = resolve(req.path, req.baseDir);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return Error("no such file").inFile(path.string());
  const std::string ext = lowerExtension(path);
  if (ext == ".asc") return loadAsc(path);
  if (ext == ".raw" || ext == ".r16") return loadRaw(path, req.rawWidth, req.rawHeight, req.rawBigEndian);
  if (ext == ".png") return loadPng(path);
  if (ext == ".tif" || ext == ".tiff") return isGeoTiff(path) ? loadWithGdal(path) : loadTiff(path);
  if (ext == ".exr") return loadExr(path);
  if (isGdalExtension(ext)) return loadWithGdal(path);
  // Anything else: OpenImageIO's pictures, then any raster GDAL reads; the first error if neither does.
  auto oiio = loadWithOiio(path);
  if (oiio) return oiio;
  if (auto gdal = loadWithGdal(path)) return gdal;
  return oiio;
}

Result<std::uint64_t> probeLoadBytes(const ImageLoadRequest& req) {
  if (req.path.empty()) return Error::usage("no image file given");
  const fs::path path = resolve(req.path, req.baseDir);
  std::error_code ec;
  const std::uintmax_t fileBytes = fs::file_size(path, ec);
  if (ec) return Error("no such file").inFile(path.string());
  const std::string ext = lowerExtension(path);
  // Each loader's peak a pixel: PNG decodes into the heightmap (4 bytes); TIFF, EXR and GDAL decode into floats
  // and copy them into it (8); RAW and .asc hold the file's bytes beside it. Plus 64 KiB for rows, names and
  // the allocator's headers.
  const auto peak = [](int bytesPerPixel, long long w, long long h, std::uint64_t file = 0) -> std::uint64_t {
    return 64 * 1024 + std::uint64_t(bytesPerPixel) * std::uint64_t(std::max(0LL, w)) * std::uint64_t(std::max(0LL, h)) + file;
  };
  if (ext == ".raw" || ext == ".r16") {
    if (req.rawWidth > 0 && req.rawHeight > 0) return peak(4, req.rawWidth, req.rawHeight, fileBytes);
    return peak(4, (long long)(fileBytes / 2), 1, fileBytes);  // a square 16-bit grid
  }
  if (ext == ".asc") {
    std::ifstream in(path, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    const char* p = head.data();
    int line = 1;
    auto h = parseAscHeader(path, p, head.data() + head.size(), line);
    if (!h) return std::move(h).error();
    return peak(4, h->ncols, h->nrows, fileBytes);
  }
  if (ext == ".png") {
    auto size = readPngInto(path, 0, [](int, int) -> float* { return nullptr; });
    if (!size) return std::move(size).error();
    return peak(4, size->width, size->height);
  }
  if ((ext == ".tif" || ext == ".tiff") && !isGeoTiff(path)) {
    DecodedImage img;
    std::string error;
    if (readTiff(path, 0, img, error) == TiffRead::Ok) return peak(8, img.width, img.height);
  }
  if (ext == ".exr") {
    auto img = readExr(path, 0);
    if (!img) return std::move(img).error();
    return peak(8, img->width, img->height);
  }
  auto info = gdalInfo(path);  // DEMs, and anything else a loader hands to GDAL or OpenImageIO
  if (!info) return std::move(info).error();
  return peak(8, info->width, info->height);
}

void registerImageLoader() {
  setImageProber([](const ImageLoadRequest& req) { return probeLoadBytes(req); });
  struct Cache {
    std::mutex mutex;
    std::list<CacheEntry> entries;  // most recent first, at most 4
  };
  auto cache = std::make_shared<Cache>();
  setImageLoader([cache](const ImageLoadRequest& req) -> Result<Heightmap> {
    const fs::path path = resolve(req.path, req.baseDir);
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    const auto mtime = fs::last_write_time(path, ec);
    std::string key;
    if (!ec)
      key = fs::absolute(path, ec).string() + "|" + std::to_string(size) + "|" +
            std::to_string(mtime.time_since_epoch().count()) + "|" + std::to_string(req.rawWidth) + "x" +
            std::to_string(req.rawHeight) + (req.rawBigEndian ? "be" : "le");
    // A file's first load only leaves its key: a one-off evaluation (every `orogen generate`) then pays no
    // copy of the map into fresh memory, which cost more than decoding a 2049^2 PNG. From the second load on
    // (the editor evaluating the image node again) the map is kept and later loads are a copy of it.
    bool seen = false;
    if (!key.empty()) {
      std::lock_guard lock(cache->mutex);
      for (auto it = cache->entries.begin(); it != cache->entries.end(); ++it)
        if (it->key == key) {
          cache->entries.splice(cache->entries.begin(), cache->entries, it);
          if (it->map) return *it->map;
          seen = true;
          break;
        }
    }
    auto map = importHeightmap(req);
    if (map && !key.empty()) {
      std::lock_guard lock(cache->mutex);
      auto it = std::find_if(cache->entries.begin(), cache->entries.end(), [&](const CacheEntry& e) { return e.key == key; });
      if (it == cache->entries.end()) it = cache->entries.insert(cache->entries.begin(), CacheEntry{key, nullptr});
      if (seen && !it->map) it->map = std::make_shared<const Heightmap>(*map);
      cache->entries.splice(cache->entries.begin(), cache->entries, it);
      if (cache->entries.size() > 4) cache->entries.pop_back();
    }
    return map;
  });
}

}  // namespace orogen::io
