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

#include "io/deflate_chunks.hpp"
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

// The strips are predicted and deflated here, in parallel with libdeflate (deflate_chunks.hpp), and written
// as they are stored (TIFFWriteRawStrip): libtiff's own encoder is serial.
Status writeTiff(const fs::path& path, int width, int height, int bits, const void* pixels, int threads) {
  if (bits != 8 && bits != 16 && bits != 32) return Error("TIFF writer: unsupported layout").inFile(path.string());
  const bool isFloat = bits == 32;
  const std::size_t bytesPerSample = std::size_t(bits / 8);
  const std::size_t rowBytes = std::size_t(width) * bytesPerSample;
  const std::size_t strips = (std::size_t(height) + kRowsPerStrip - 1) / kRowsPerStrip;
  const auto* src = static_cast<const unsigned char*>(pixels);
  auto packed = deflateChunks(
      strips,
      [&](std::size_t s, std::vector<unsigned char>& raw) {
        const std::size_t y0 = s * kRowsPerStrip, y1 = std::min<std::size_t>(std::size_t(height), y0 + kRowsPerStrip);
        raw.resize((y1 - y0) * rowBytes);
        for (std::size_t y = y0; y < y1; ++y) {
          const unsigned char* in = src + y * rowBytes;
          unsigned char* out = raw.data() + (y - y0) * rowBytes;
          if (isFloat) {
            // PREDICTOR_FLOATINGPOINT (libtiff's fpDiff): the row's bytes as planes, most significant byte first,
            // then each byte minus the one before it.
            const std::size_t n = std::size_t(width);
            for (std::size_t x = 0; x < n; ++x)
              for (std::size_t b = 0; b < 4; ++b) out[(3 - b) * n + x] = in[x * 4 + b];  // little-endian host
            for (std::size_t i = rowBytes - 1; i > 0; --i) out[i] = static_cast<unsigned char>(out[i] - out[i - 1]);
          } else if (bits == 16) {
            // PREDICTOR_HORIZONTAL: each sample minus the one to its left, modulo 2^16.
            std::uint16_t prev = 0;
            for (int x = 0; x < width; ++x) {
              std::uint16_t v;
              std::memcpy(&v, in + std::size_t(x) * 2, 2);
              const std::uint16_t d = std::uint16_t(v - prev);
              prev = v;
              std::memcpy(out + std::size_t(x) * 2, &d, 2);
            }
          } else {
            unsigned char prev = 0;
            for (int x = 0; x < width; ++x) {
              out[x] = static_cast<unsigned char>(in[x] - prev);
              prev = in[x];
            }
          }
        }
      },
      1, threads, false);
  if (!packed) return Error("cannot write TIFF: " + packed.error().message()).inFile(path.string());

  Messages messages;
  TiffPtr t = open(path, "w", messages);
  if (!t) return Error("cannot create file: " + orDefault(messages, "libtiff cannot open it")).inFile(path.string());
  TIFF* tif = t.get();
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
  TIFFSetField(tif, TIFFTAG_SOFTWARE, "Orogen");
  for (std::size_t s = 0; s < strips; ++s) {
    std::vector<unsigned char>& z = (*packed)[s];
    if (TIFFWriteRawStrip(tif, std::uint32_t(s), z.data(), tmsize_t(z.size())) < 0)
      return Error("cannot write TIFF: " + orDefault(messages, "write failed (disk full?)")).inFile(path.string());
    std::vector<unsigned char>().swap(z);  // give each strip's memory back as it is written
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
  if (!convert || spp < 1 || spp > 64 || !plainPhotometric || photometric == PHOTOMETRIC_MINISWHITE) {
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
    // Whole strips (TIFFReadEncodedStrip): one decode call per strip rather than per row.
    std::uint32_t rowsPerStrip = h;
    TIFFGetFieldDefaulted(tif, TIFFTAG_ROWSPERSTRIP, &rowsPerStrip);
    rowsPerStrip = std::clamp<std::uint32_t>(rowsPerStrip, 1, h);
    const tmsize_t lineBytes = TIFFScanlineSize(tif);
    const tmsize_t stripBytes = TIFFStripSize(tif);
    if (lineBytes <= 0 || std::size_t(lineBytes) < std::size_t(w) * step ||
        stripBytes < lineBytes * tmsize_t(rowsPerStrip))
      return failed("bad strip size");
    std::vector<unsigned char> strip(static_cast<std::size_t>(stripBytes));
    const std::uint32_t strips = (h + rowsPerStrip - 1) / rowsPerStrip;  // of plane 0 when planar
    for (std::uint32_t s = 0; s < strips; ++s) {
      const std::uint32_t y0 = s * rowsPerStrip, rows = std::min(rowsPerStrip, h - y0);
      if (TIFFReadEncodedStrip(tif, s, strip.data(), stripBytes) < lineBytes * tmsize_t(rows))
        return failed("cannot decode a strip");
      for (std::uint32_t y = 0; y < rows; ++y) {
        const unsigned char* line = strip.data() + std::size_t(y) * std::size_t(lineBytes);
        float* dst = out.pixels.data() + std::size_t(y0 + y) * w;
        for (std::uint32_t x = 0; x < w; ++x) dst[x] = convert(line + std::size_t(x) * step);
      }
    }
  }
  if (!messages.first.empty()) return failed("");
  return TiffRead::Ok;
}

}  // namespace orogen::io
