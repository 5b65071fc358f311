// PNG writing with libpng directly (internal). The most common export (16-bit heightmaps, 8-bit normal and
// colour maps) stays fast and does not need OpenImageIO, which is loaded only on demand (oiio_plugin.hpp).
#pragma once

#include <filesystem>

#include "core/error.hpp"

namespace orogen::io {

struct PngWriteOptions {
  int compression = 1;  // zlib level 0-9
};

// Writes `pixels` (row-major, `channels` interleaved 1 = grey or 3 = RGB, 8 or 16 bits per sample in host
// byte order) to `path` (not atomically: callers go through writePathAtomically).
Status writePng(const std::filesystem::path& path, int width, int height, int channels, int bits,
                const void* pixels, const PngWriteOptions& options = {});

}  // namespace orogen::io
