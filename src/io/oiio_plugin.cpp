#include "io/oiio_plugin.hpp"

#include <mutex>

#include "io/file_util.hpp"
#include "io/module_loader.hpp"

namespace orogen::io {
namespace fs = std::filesystem;
namespace {

struct Loaded {
  const OiioModuleApi* api = nullptr;
  std::string error;
};

const Loaded& module() {
  static const Loaded loaded = [] {
#ifdef OROGEN_OIIO_MODULE_PATH
    const char* buildPath = OROGEN_OIIO_MODULE_PATH;
#else
    const char* buildPath = nullptr;
#endif
    const LoadedModule m = loadModule("liborogen_oiio.so", "orogen_oiio_module", kOiioModuleVersion, buildPath, "image");
    return Loaded{static_cast<const OiioModuleApi*>(m.api), m.error};
  }();
  return loaded;
}

}  // namespace

Status oiioWrite(const fs::path& path, const char* format, int width, int height, int channels, OiioSample sample,
                 const void* pixels, const char* compression) {
  const Loaded& m = module();
  if (!m.api) return Error(m.error).inFile(path.string());
  std::string error;
  if (!m.api->write(path.c_str(), format, width, height, channels, int(sample), pixels, compression, &error))
    return Error("cannot write image: " + oneLine(error)).inFile(path.string());
  return {};
}

Result<OiioImage> oiioRead(const fs::path& path, int maxSize) {
  const Loaded& m = module();
  if (!m.api) return Error(m.error).inFile(path.string());
  OiioImage img;
  std::string error;
  if (!m.api->read(path.c_str(), maxSize, &img, &error)) {
    if (img.width > maxSize || img.height > maxSize)
      return Error("image is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                   ": the largest supported heightmap is " + std::to_string(maxSize) + "x" + std::to_string(maxSize))
          .inFile(path.string());
    return Error("cannot read image: " + oneLine(error)).inFile(path.string());
  }
  return img;
}

}  // namespace orogen::io
