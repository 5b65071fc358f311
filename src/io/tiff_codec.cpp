#include "io/tiff_codec.hpp"

#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include "io/file_util.hpp"

namespace orogen::io {
namespace fs = std::filesystem;
namespace {

// libtiff's messages go to the open call's own handler (never to stderr): the first error is kept.
struct Messages {
  std::string first;
};

extern "C" int onTiffError(TIFF*, void* user, const char* module, const char* fmt, va_list ap) {
  auto* m = static_cast<Messages*>(user);
  if (m && m->first.empty()) {
    char buf[512];
    std::vsnprintf(buf, sizeof buf, fmt, ap);
    m->first = module && *module ? std::string(module) + ": " + buf : std::string(buf);
  }
  return 1;  // handled: libtiff's global handler (stderr) is not called
}
extern "C" int onTiffWarning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

struct TiffCloser {
  void operator()(TIFF* t) const { TIFFClose(t); }
};
using TiffPtr = std::unique_ptr<TIFF, TiffCloser>;

TiffPtr open(const fs::path& path, const char* mode, Messages& messages) {
  TIFFOpenOptions* opts = TIFFOpenOptionsAlloc();
  if (!opts) return nullptr;
  TIFFOpenOptionsSetErrorHandlerExtR(opts, onTiffError, &messages);
  TIFFOpenOptionsSetWarningHandlerExtR(opts, onTiffWarning, &messages);
  // A damaged header must not make libtiff allocate gigabytes: no single buffer beyond 1 GiB + a little
  // (a 16385^2 float image is 1 GiB, read strip by strip).
  TIFFOpenOptionsSetMaxSingleMemAlloc(opts, tmsize_t(1) << 30);
  TiffPtr t(TIFFOpenExt(path.c_str(), mode, opts));
  TIFFOpenOptionsFree(opts);
  return t;
}

std::string orDefault(const Messages& m, const char* fallback) { return m.first.empty() ? fallback : oneLine(m.first); }

constexpr std::uint32_t kRowsPerStrip = 32;

// Sample -> float as OpenImageIO converts: unsigned v / max, signed max(v / max, -1), float as stored.
template <class T>
float toFloat(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if constexpr (std::is_floating_point_v<T>) {
    return float(v);
  } else if constexpr (std::is_signed_v<T>) {
    return std::max(float(double(v) / double(std::numeric_limits<T>::max())), -1.0f);
  } else {
    return float(double(v) / double(std::numeric_limits<T>::max()));
  }
}

using Convert = float (*)(const unsigned char*);

Convert converterFor(std::uint16_t format, std::uint16_t bits) {
  switch (format) {
    case SAMPLEFORMAT_UINT:
      return bits == 8 ? toFloat<std::uint8_t> : bits == 16 ? toFloat<std::uint16_t> : bits == 32 ? toFloat<std::uint32_t> : nullptr;
    case SAMPLEFORMAT_INT:
      return bits == 8 ? toFloat<std::int8_t> : bits == 16 ? toFloat<std::int16_t> : bits == 32 ? toFloat<std::int32_t> : nullptr;
    case SAMPLEFORMAT_IEEEFP: return bits == 32 ? toFloat<float> : bits == 64 ? toFloat<double> : nullptr;
    default: return nullptr;
  }
}

}  // namespace

Status writeTiff(const fs::path& path, int width, int height, int bits, const void* pixels) {
  if (bits != 8 && bits != 16 && bits != 32) return Error("TIFF writer: unsupported layout").inFile(path.string());
  Messages messages;
  TiffPtr t = open(path, "w", messages);
  if (!t) return Error("cannot create file: " + orDefault(messages, "libtiff cannot open it")).inFile(path.string());
  TIFF* tif = t.get();
  const bool isFloat = bits == 32;
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, std::uint32_t(width));
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, std::uint32_t(height));
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, std::uint16_t(bits));
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, std::uint16_t(1));
  TIFFSetField(tif, TIFFTAG_SAMPLEFORMAT, std::uint16_t(isFloat ? SAMPLEFORMAT_IEEEFP : SAMPLEFORMAT_UINT));
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, std::uint16_t(PHOTOMETRIC_MINISBLACK));
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, std::uint16_t(PLANARCONFIG_CONTIG));
  TIFFSetField(tif, TIFFTAG_ORIENTATION, std::uint16_t(ORIENTATION_TOPLEFT));
  TIFFSetField(tif, TIFFTAG_ROWSPERSTRIP, kRowsPerStrip);
  TIFFSetField(tif, TIFFTAG_COMPRESSION, std::uint16_t(COMPRESSION_ADOBE_DEFLATE));
  TIFFSetField(tif, TIFFTAG_PREDICTOR, std::uint16_t(isFloat ? PREDICTOR_FLOATINGPOINT : PREDICTOR_HORIZONTAL));
  // Level 1: heightmaps shrink barely more at higher levels and take several times longer (as for PNG).
  TIFFSetField(tif, TIFFTAG_ZIPQUALITY, 1);
  TIFFSetField(tif, TIFFTAG_SOFTWARE, "Orogen");
  const std::size_t rowBytes = std::size_t(width) * std::size_t(bits / 8);
  // libtiff's predictor may difference the buffer it is given in place: encode from a copy of each strip.
  std::vector<unsigned char> strip(rowBytes * kRowsPerStrip);
  const auto* src = static_cast<const unsigned char*>(pixels);
  for (std::uint32_t y = 0, s = 0; y < std::uint32_t(height); y += kRowsPerStrip, ++s) {
    const std::uint32_t rows = std::min(kRowsPerStrip, std::uint32_t(height) - y);
    const std::size_t bytes = rowBytes * rows;
    std::memcpy(strip.data(), src + std::size_t(y) * rowBytes, bytes);
    if (TIFFWriteEncodedStrip(tif, s, strip.data(), tmsize_t(bytes)) < 0)
      return Error("cannot write TIFF: " + orDefault(messages, "write failed (disk full?)")).inFile(path.string());
  }
  if (!TIFFWriteDirectory(tif))
    return Error("cannot write TIFF: " + orDefault(messages, "write failed (disk full?)")).inFile(path.string());
  TIFFClose(t.release());
  if (!messages.first.empty()) return Error("cannot write TIFF: " + oneLine(messages.first)).inFile(path.string());
  return {};
}

TiffRead readTiff(const fs::path& path, int maxSize, DecodedImage& out, std::string& error) {
  Messages messages;
  out = {};
  TiffPtr t = open(path, "r", messages);
  if (!t) {
    error = orDefault(messages, "not a TIFF file");
    return TiffRead::Failed;
  }
  TIFF* tif = t.get();
  std::uint32_t w = 0, h = 0;
  std::uint16_t bits = 1, spp = 1, format = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG, photometric = 0;
  if (!TIFFGetField(tif, TIFFTAG_IMAGEWIDTH, &w) || !TIFFGetField(tif, TIFFTAG_IMAGELENGTH, &h)) {
    error = orDefault(messages, "no image size");
    return TiffRead::Failed;
  }
  TIFFGetFieldDefaulted(tif, TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLESPERPIXEL, &spp);
  TIFFGetFieldDefaulted(tif, TIFFTAG_SAMPLEFORMAT, &format);
  TIFFGetFieldDefaulted(tif, TIFFTAG_PLANARCONFIG, &planar);
  TIFFGetField(tif, TIFFTAG_PHOTOMETRIC, &photometric);
  out.width = int(std::min<std::uint32_t>(w, std::uint32_t(std::numeric_limits<int>::max())));
  out.height = int(std::min<std::uint32_t>(h, std::uint32_t(std::numeric_limits<int>::max())));
  if (w < 1 || h < 1 || w > std::uint32_t(maxSize) || h > std::uint32_t(maxSize)) return TiffRead::Ok;
  const Convert convert = converterFor(format, bits);
  const bool plainPhotometric = photometric == PHOTOMETRIC_MINISBLACK || photometric == PHOTOMETRIC_MINISWHITE ||
                                photometric == PHOTOMETRIC_RGB || photometric == PHOTOMETRIC_SEPARATED;
  if (!convert || spp < 1 || !plainPhotometric || photometric == PHOTOMETRIC_MINISWHITE) {
    error = "unsupported TIFF layout (" + std::to_string(bits) + "-bit samples, format " + std::to_string(format) +
            ", photometric " + std::to_string(photometric) + ")";
    return TiffRead::Unsupported;
  }
  out.isFloat = format == SAMPLEFORMAT_IEEEFP;
  const std::size_t bytesPerSample = bits / 8u;
  // Interleaved samples: channel 0 is every spp-th sample; planar: plane 0 holds channel 0 alone.
  const std::size_t step = planar == PLANARCONFIG_CONTIG ? bytesPerSample * spp : bytesPerSample;
  out.pixels.assign(std::size_t(w) * std::size_t(h), 0.0f);
  const auto failed = [&](const char* fallback) {
    error = orDefault(messages, fallback);
    out.pixels.clear();
    return TiffRead::Failed;
  };
  if (TIFFIsTiled(tif)) {
    std::uint32_t tw = 0, th = 0;
    if (!TIFFGetField(tif, TIFFTAG_TILEWIDTH, &tw) || !TIFFGetField(tif, TIFFTAG_TILELENGTH, &th) || tw == 0 || th == 0)
      return failed("bad tile size");
    const tmsize_t tileBytes = TIFFTileSize(tif);
    if (tileBytes <= 0 || std::size_t(tileBytes) < std::size_t(tw) * th * step) return failed("bad tile size");
    std::vector<unsigned char> tile(static_cast<std::size_t>(tileBytes));
    for (std::uint32_t ty = 0; ty < h; ty += th)
      for (std::uint32_t tx = 0; tx < w; tx += tw) {
        if (TIFFReadTile(tif, tile.data(), tx, ty, 0, 0) < 0) return failed("cannot decode a tile");
        const std::uint32_t rows = std::min(th, h - ty), cols = std::min(tw, w - tx);
        for (std::uint32_t y = 0; y < rows; ++y) {
          const unsigned char* row = tile.data() + std::size_t(y) * tw * step;
          float* dst = out.pixels.data() + std::size_t(ty + y) * w + tx;
          for (std::uint32_t x = 0; x < cols; ++x) dst[x] = convert(row + std::size_t(x) * step);
        }
      }
  } else {
    const tmsize_t lineBytes = TIFFScanlineSize(tif);
    if (lineBytes <= 0 || std::size_t(lineBytes) < std::size_t(w) * step) return failed("bad scanline size");
    std::vector<unsigned char> line(static_cast<std::size_t>(lineBytes));
    for (std::uint32_t y = 0; y < h; ++y) {
      if (TIFFReadScanline(tif, line.data(), y, 0) < 0) return failed("cannot decode a scanline");
      float* dst = out.pixels.data() + std::size_t(y) * w;
      for (std::uint32_t x = 0; x < w; ++x) dst[x] = convert(line.data() + std::size_t(x) * step);
    }
  }
  if (!messages.first.empty()) return failed("");
  return TiffRead::Ok;
}

}  // namespace orogen::io
