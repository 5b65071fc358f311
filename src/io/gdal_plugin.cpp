#include "io/gdal_plugin.hpp"

#include <atomic>
#include <mutex>

#include "io/file_util.hpp"
#include "io/module_loader.hpp"

namespace orogen::io {
namespace fs = std::filesystem;
namespace {

struct Loaded {
  const GdalModuleApi* api = nullptr;
  std::string error;
};

std::atomic<bool> gLoaded{false};

const Loaded& module() {
  static const Loaded loaded = [] {
#ifdef OROGEN_GDAL_MODULE_PATH
    const char* buildPath = OROGEN_GDAL_MODULE_PATH;
#else
    const char* buildPath = nullptr;
#endif
    const LoadedModule m = loadModule("liborogen_gdal.so", "orogen_gdal_module", kGdalModuleVersion, buildPath, "GDAL");
    if (m.api) gLoaded = true;
    return Loaded{static_cast<const GdalModuleApi*>(m.api), m.error};
  }();
  return loaded;
}

struct ProgressUser {
  const std::function<void(double)>* fn;
};
void progressCall(double fraction, void* user) {
  const auto* p = static_cast<const ProgressUser*>(user);
  if (p && p->fn && *p->fn) (*p->fn)(fraction);
}

}  // namespace

bool gdalLoaded() { return gLoaded; }

Result<GdalCrs> gdalParseCrs(const std::string& text) {
  const Loaded& m = module();
  if (!m.api) return Error(m.error);
  GdalCrs c;
  std::string error;
  if (!m.api->crs(text.c_str(), &c.wkt, &c.name, &c.geographic, &c.linearUnitMetres, &error))
    return Error::usage(oneLine(error));
  return c;
}

Status gdalWriteGeoTiff(const fs::path& path, const GdalWriteSpec& spec) {
  const Loaded& m = module();
  if (!m.api) return Error(m.error).inFile(path.string());
  std::string error;
  if (!m.api->writeGeoTiff(path.c_str(), &spec, &error))
    return Error("cannot write GeoTIFF: " + oneLine(error)).inFile(path.string());
  return {};
}

Result<GdalRasterInfo> gdalInfo(const fs::path& path) {
  const Loaded& m = module();
  if (!m.api) return Error(m.error).inFile(path.string());
  GdalRasterInfo info;
  std::string error;
  if (!m.api->info(path.c_str(), &info, &error)) return Error(oneLine(error)).inFile(path.string());
  return info;
}

Result<GdalRaster> gdalRead(const fs::path& path, int maxSize) {
  const Loaded& m = module();
  if (!m.api) return Error(m.error).inFile(path.string());
  GdalRaster r;
  std::string error;
  if (!m.api->read(path.c_str(), maxSize, &r, &error)) {
    if (r.info.width > maxSize || r.info.height > maxSize)
      return Error("raster is " + std::to_string(r.info.width) + "x" + std::to_string(r.info.height) +
                   ": the largest supported heightmap is " + std::to_string(maxSize) + "x" + std::to_string(maxSize))
          .inFile(path.string());
    return Error("cannot read raster: " + oneLine(error)).inFile(path.string());
  }
  return r;
}

Status gdalBuildVrt(const fs::path& vrt, const std::vector<fs::path>& inputs, const std::function<void(double)>& progress) {
  const Loaded& m = module();
  if (!m.api) return Error(m.error).inFile(vrt.string());
  std::vector<std::string> names;
  for (const fs::path& p : inputs) names.push_back(p.string());
  std::vector<const char*> ptrs;
  for (const std::string& n : names) ptrs.push_back(n.c_str());
  ProgressUser user{&progress};
  std::string error;
  if (!m.api->buildVrt(vrt.c_str(), ptrs.data(), int(ptrs.size()), progress ? progressCall : nullptr, &user, &error))
    return Error(oneLine(error)).inFile(vrt.string());
  return {};
}

Status gdalTranslateToGeoTiff(const fs::path& source, const fs::path& path, int threads,
                              const std::function<void(double)>& progress) {
  const Loaded& m = module();
  if (!m.api) return Error(m.error).inFile(path.string());
  ProgressUser user{&progress};
  std::string error;
  if (!m.api->translateToGeoTiff(source.c_str(), path.c_str(), threads, progress ? progressCall : nullptr, &user, &error))
    return Error(oneLine(error)).inFile(path.string());
  return {};
}

}  // namespace orogen::io
