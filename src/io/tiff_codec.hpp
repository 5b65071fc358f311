// TIFF reading and writing with libtiff directly (internal). Heightmap exports and the image node's TIFF
// imports no longer load OpenImageIO (oiio_plugin.hpp), whose ~250 libraries took ~0.5 s to load and
// initialise at first use.
#pragma once

#include <filesystem>
#include <vector>

#include "core/error.hpp"

namespace orogen::io {

// One channel, row-major. Written the way OpenImageIO wrote Orogen's TIFFs: minimum-is-black greyscale,
// 32-row strips, deflate with the horizontal (integer) or floating-point predictor. `bits`: 8 or 16
// (unsigned integers, host order) or 32 (float); `threads` compress strips in parallel. Not atomic: callers
// go through writePathAtomically.
Status writeTiff(const std::filesystem::path& path, int width, int height, int bits, const void* pixels,
                 int threads = 1);

// A decoded single-channel image: the first channel (grey, or red), row-major.
struct DecodedImage {
  int width = 0, height = 0;
  bool isFloat = false;       // float samples (values as stored); else integers as 0..1 of their range
  std::vector<float> pixels;  // empty when the image is larger than maxSize a side (nothing decoded)
};

enum class TiffRead { Ok, Failed, Unsupported };

// Reads a TIFF with 8/16/32-bit unsigned or signed integer or 32/64-bit float samples, in strips or tiles,
// interleaved or planar (the first page; signed integers as OpenImageIO does: v / max, at least -1).
// Unsupported layouts (e.g. 1-, 12-bit or half-float samples, palettes, YCbCr) return Unsupported so the
// caller can hand the file to OpenImageIO. A damaged file gives Failed with libtiff's first message in
// `error`; larger than maxSize a side gives Ok with width and height and no pixels.
TiffRead readTiff(const std::filesystem::path& path, int maxSize, DecodedImage& out, std::string& error);

}  // namespace orogen::io
