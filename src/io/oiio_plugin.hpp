// OpenImageIO, loaded on first use (internal).
//
// Debian's OpenImageIO links about 250 shared libraries (ffmpeg, OpenCV, GDAL, ...): linking it into the
// executable costs ~0.35 s at every start, before main(). So it lives in a small module,
// liborogen_oiio.so (src/io/oiio/), that io dlopen()s the first time a TIFF or EXR is written or an image is
// imported. The module is looked for next to the executable, in <exe>/../lib/orogen, and in the build tree.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace orogen::io {

enum class OiioSample { UInt8 = 0, UInt16 = 1, Float = 2 };

struct OiioImage {
  int width = 0;
  int height = 0;
  int channels = 0;
  bool isFloat = false;       // the file stores float or half samples
  std::vector<float> pixels;  // channel 0 only, row-major; integer formats as 0..1 of their range
};

// The ABI between orogen_io and the module (same compiler, same standard library).
struct OiioModuleApi {
  int version;  // kOiioModuleVersion
  // `format`: OIIO format name ("tiff", "openexr", "png"); `compression`: e.g. "zip" (may be empty).
  bool (*write)(const char* path, const char* format, int width, int height, int channels, int sample,
                const void* pixels, const char* compression, std::string* error);
  // Reads channel 0 as float; rejects images larger than maxSize a side before decoding.
  bool (*read)(const char* path, int maxSize, OiioImage* out, std::string* error);
};
inline constexpr int kOiioModuleVersion = 1;

Status oiioWrite(const std::filesystem::path& path, const char* format, int width, int height, int channels,
                 OiioSample sample, const void* pixels, const char* compression = "");
Result<OiioImage> oiioRead(const std::filesystem::path& path, int maxSize);

}  // namespace orogen::io
