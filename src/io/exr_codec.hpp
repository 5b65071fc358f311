// OpenEXR reading and writing with the OpenEXR library directly (internal): heightmap exports and the image
// node's EXR imports no longer load OpenImageIO (oiio_plugin.hpp).
#pragma once

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "io/tiff_codec.hpp"  // DecodedImage

namespace orogen::io {

// One 32-bit float channel "Y" (as OpenImageIO named it), ZIP compression (16-line blocks), increasing y;
// `threads` (>= 1) compress blocks in parallel. Not atomic: callers go through writePathAtomically.
Status writeExr(const std::filesystem::path& path, int width, int height, const float* pixels, int threads = 1);

// Reads the first part's data window as float: channel R, else Y, else the first channel by name (half,
// float or uint samples). Larger than maxSize a side: width and height set and no pixels (nothing decoded).
// A damaged file gives an error naming it; deep images are refused.
Result<DecodedImage> readExr(const std::filesystem::path& path, int maxSize, int threads = 1);

}  // namespace orogen::io
