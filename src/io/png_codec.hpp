// PNG reading and writing with libpng directly (internal). The most common export (16-bit heightmaps, 8-bit normal and
// colour maps) stays fast and does not need OpenImageIO, which is loaded only on demand (oiio_plugin.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "core/error.hpp"

namespace orogen::io {

struct PngWriteOptions {
  int compression = 1;  // zlib level 0-9
};

// Writes `pixels` (row-major, `channels` interleaved 1 = grey, 3 = RGB or 4 = RGBA, 8 or 16 bits per sample in host
// byte order) to `path` (not atomically: callers go through writePathAtomically).
Status writePng(const std::filesystem::path& path, int width, int height, int channels, int bits,
                const void* pixels, const PngWriteOptions& options = {});

struct PngImage {
  int width = 0, height = 0;
  std::vector<float> pixels;  // the first channel (grey, or red), row-major, 0..1 of the sample range
};

// Reads a PNG of any colour type and depth (palette and low-bit grey expanded, alpha dropped, interlacing
// handled). Larger than maxSize x maxSize: width and height set and no pixels (nothing is decoded). A damaged
// file gives an error with libpng's message; nothing leaks (libpng's longjmp crosses C frames only).
Result<PngImage> readPng(const std::filesystem::path& path, int maxSize);

// The same decoder writing straight into the caller's memory: `destination(width, height)` is called once the
// header is read (and only when the image is at most maxSize a side) and returns room for width * height
// floats, row-major (or null to stop). A non-interlaced file is decoded row by row into it, with no copy of
// the whole image. Returns the size read; a larger image returns its size without calling `destination`.
struct PngSize {
  int width = 0, height = 0;
};
Result<PngSize> readPngInto(const std::filesystem::path& path, int maxSize,
                            const std::function<float*(int width, int height)>& destination);

// Reads an 8-bit PNG's samples as stored: every channel interleaved (grey, grey+alpha, RGB or RGBA), alpha
// kept. For checking exported weight maps (tests, tools); 16-bit files are reduced to 8 bits.
struct PngBytes {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> pixels;
};
Result<PngBytes> readPngBytes(const std::filesystem::path& path);

}  // namespace orogen::io
