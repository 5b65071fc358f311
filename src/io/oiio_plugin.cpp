#include "io/oiio_plugin.hpp"

#include <dlfcn.h>

#include <mutex>

#include "io/file_util.hpp"

namespace orogen::io {
namespace fs = std::filesystem;
namespace {

struct Loaded {
  const OiioModuleApi* api = nullptr;
  std::string error;
};

const Loaded& module() {
  static const Loaded loaded = [] {
    Loaded l;
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    const char* name = "liborogen_oiio.so";
    if (!ec) {
      candidates.push_back(exe.parent_path() / name);
      candidates.push_back(exe.parent_path().parent_path() / "lib" / "orogen" / name);
    }
#ifdef OROGEN_OIIO_MODULE_PATH
    candidates.emplace_back(OROGEN_OIIO_MODULE_PATH);
#endif
    std::string tried;
    for (const fs::path& c : candidates) {
      if (!fs::exists(c, ec)) {
        tried += (tried.empty() ? "" : ", ") + c.string();
        continue;
      }
      void* handle = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        const char* why = ::dlerror();
        l.error = "cannot load " + c.string() + ": " + (why ? why : "?");
        continue;
      }
      using Fn = const OiioModuleApi* (*)();
      auto fn = reinterpret_cast<Fn>(::dlsym(handle, "orogen_oiio_module"));
      const OiioModuleApi* api = fn ? fn() : nullptr;
      if (!api || api->version != kOiioModuleVersion) {
        l.error = c.string() + " is not a matching Orogen image module (rebuild Orogen)";
        continue;
      }
      l.api = api;
      return l;
    }
    if (l.error.empty()) l.error = "the OpenImageIO module liborogen_oiio.so is missing (looked in: " + tried + ")";
    return l;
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
