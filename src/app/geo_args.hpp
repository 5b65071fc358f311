// `orogen generate`'s GeoTIFF flags (docs/gis.md): --crs, --origin, --nodata, --cog, --geotiff. Any of them sends
// a .tif output through GDAL (io::GeoTiffOptions) instead of the plain libtiff TIFF.
#pragma once

#include <optional>
#include <string>

#include "core/error.hpp"
#include "io/export.hpp"

namespace CLI {
class App;
}

namespace orogen::app {

struct GeoArgs {
  std::string crs;     // --crs EPSG:N
  std::string origin;  // --origin X,Y
  std::string nodata;  // --nodata V
  bool cog = false;    // --cog
  bool geotiff = false;  // --geotiff
};

void addGeoArgs(CLI::App* cmd, GeoArgs* args);

// nullopt when no GeoTIFF flag is given. Usage errors (exit 2, one line, before anything is evaluated or
// written): a flag without a .tif `output`, a malformed origin or nodata, a CRS GDAL does not know, or one that
// is not in metres. Only --crs loads GDAL (to validate it).
Result<std::optional<io::GeoTiffOptions>> resolveGeoArgs(const GeoArgs& args, const std::string& output);

}  // namespace orogen::app
