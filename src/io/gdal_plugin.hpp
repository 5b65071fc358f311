// GDAL, loaded on first use (internal): GeoTIFF export, DEM import, `orogen stitch`.
//
// Debian's GDAL 3.6 links about 200 shared libraries (PROJ, GEOS, netCDF, HDF5, Poppler, ...). Linked into the
// executable they would cost every start of `orogen`, also the ones that never touch a GeoTIFF, so GDAL lives
// in a small module, liborogen_gdal.so (src/io/gdal/gdal_module.cpp), that io dlopen()s the first time one of
// these functions is called. `orogen` itself does not link libgdal (tests/app: cli.orogen_does_not_link_gdal
// checks `ldd orogen`). The module is looked for next to the executable, in <exe>/../lib/orogen, and in the
// build tree, as liborogen_oiio.so is (io/oiio_plugin.hpp).
//
// GDAL's own messages never reach stderr: the module collects them, and these functions return them in one
// Error line.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace orogen::io {

// ---- the ABI between orogen_io and the module (same compiler, same standard library) ------------------------

struct GdalWriteSpec {
  int width = 0, height = 0;
  const float* samples = nullptr;     // width * height float32, row-major, north row first
  std::array<double, 6> geoTransform{};  // GDAL's: x0, dx, 0, y0, 0, -dy (pixel corner of (0, 0))
  const char* crs = "";               // anything SetFromUserInput takes ("EPSG:32633"); empty: no CRS
  bool hasNodata = false;
  double nodata = 0.0;
  bool cog = false;                   // the COG driver (tiled, overviews, LAYOUT=COG) instead of GTiff
  int threads = 1;                    // compression threads
};

// What GDAL says of a raster (its first band).
struct GdalRasterInfo {
  int width = 0, height = 0, bands = 0;
  std::string dataType;                // GDAL's name: "Float32", "Int16", "Byte", ...
  bool isInteger = false, isSigned = false;
  bool hasGeoTransform = false;
  std::array<double, 6> geoTransform{0, 1, 0, 0, 0, 1};
  std::string crsWkt;                  // empty: none
  std::string crsName;                 // e.g. "WGS 84 / UTM zone 33N"
  bool geographic = false;             // degrees (SRTM .hgt): pixel sizes are angles
  double linearUnitMetres = 1.0;       // projected CRS: metres per unit of the geotransform
  bool hasNodata = false;
  double nodata = 0.0;
  double scale = 1.0, offset = 0.0;    // band value = raw * scale + offset
  std::string unit;                    // the band's unit ("m", "ft", "" unknown)
  std::string driver;                  // "GTiff", "SRTMHGT", "AAIGrid", ...
};

struct GdalRaster {
  GdalRasterInfo info;
  std::vector<float> samples;          // width * height, scale and offset applied; nodata and NaN as NaN
};

using GdalProgress = void (*)(double fraction, void* user);

struct GdalModuleApi {
  int version;  // kGdalModuleVersion
  // Parses `text` (no file or network access) and returns its WKT and whether it is geographic and its
  // linear unit in metres (projected CRSs).
  bool (*crs)(const char* text, std::string* wkt, std::string* name, bool* geographic, double* unitMetres,
              std::string* error);
  bool (*writeGeoTiff)(const char* path, const GdalWriteSpec* spec, std::string* error);
  // Band 1's description (no samples); read() also decodes its samples (rasters over maxSize a side are
  // refused before decoding, with out->info filled in).
  bool (*info)(const char* path, GdalRasterInfo* out, std::string* error);
  bool (*read)(const char* path, int maxSize, GdalRaster* out, std::string* error);
  // GDALBuildVRT of `inputs` (n paths) into `vrt`.
  bool (*buildVrt)(const char* vrt, const char* const* inputs, int n, GdalProgress progress, void* user,
                   std::string* error);
  // GDALTranslate of `source` into a tiled, deflate-compressed float32 GeoTIFF at `path`.
  bool (*translateToGeoTiff)(const char* source, const char* path, int threads, GdalProgress progress, void* user,
                             std::string* error);
};
inline constexpr int kGdalModuleVersion = 1;

// ---- what the rest of io calls --------------------------------------------------------------------------------

// True once the module is loaded (tests: commands that do not need GDAL never load it).
bool gdalLoaded();

struct GdalCrs {
  std::string wkt, name;
  bool geographic = false;
  double linearUnitMetres = 1.0;
};
// Errors are Runtime (the module is missing) or Usage (GDAL does not know `text`).
Result<GdalCrs> gdalParseCrs(const std::string& text);

Status gdalWriteGeoTiff(const std::filesystem::path& path, const GdalWriteSpec& spec);
Result<GdalRasterInfo> gdalInfo(const std::filesystem::path& path);
Result<GdalRaster> gdalRead(const std::filesystem::path& path, int maxSize);
Status gdalBuildVrt(const std::filesystem::path& vrt, const std::vector<std::filesystem::path>& inputs,
                    const std::function<void(double)>& progress = {});
Status gdalTranslateToGeoTiff(const std::filesystem::path& source, const std::filesystem::path& path, int threads,
                              const std::function<void(double)>& progress = {});

}  // namespace orogen::io
