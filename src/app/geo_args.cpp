#include "app/geo_args.hpp"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cfloat>
#include <cmath>

#include "io/gdal_plugin.hpp"

namespace orogen::app {
namespace {

// A whole, finite number (from_chars: no spaces, no "0x", no trailing text).
std::optional<double> parseNumber(std::string_view s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool isTif(const std::string& output) {
  const auto dot = output.rfind('.');
  if (dot == std::string::npos) return false;
  std::string ext = output.substr(dot);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".tif" || ext == ".tiff";
}

}  // namespace

void addGeoArgs(CLI::App* cmd, GeoArgs* a) {
  const char* group = "GeoTIFF (docs/gis.md)";
  cmd->add_option("--crs", a->crs, "GeoTIFF: the coordinate reference system, e.g. EPSG:32633 (projected, metres)")
      ->group(group);
  cmd->add_option("--origin", a->origin,
                  "GeoTIFF: X,Y in CRS metres of the world's north-west sample (default 0,0)")
      ->group(group);
  cmd->add_option("--nodata", a->nodata, "GeoTIFF: the nodata value to declare (e.g. -9999)")->group(group);
  cmd->add_flag("--cog", a->cog, "GeoTIFF: write a Cloud-Optimised GeoTIFF (tiled, with overviews)")->group(group);
  cmd->add_flag("--geotiff", a->geotiff, "Write .tif as a georeferenced float32 GeoTIFF in metres (through GDAL)")
      ->group(group);
}

Result<std::optional<io::GeoTiffOptions>> resolveGeoArgs(const GeoArgs& a, const std::string& output) {
  const char* flag = !a.crs.empty()      ? "--crs"
                     : !a.origin.empty() ? "--origin"
                     : !a.nodata.empty() ? "--nodata"
                     : a.cog             ? "--cog"
                     : a.geotiff         ? "--geotiff"
                                         : nullptr;
  if (!flag) return std::optional<io::GeoTiffOptions>();
  if (!isTif(output)) return Error::usage(std::string(flag) + " needs a .tif output (-o NAME.tif)");
  io::GeoTiffOptions g;
  g.cog = a.cog;
  if (!a.origin.empty()) {
    const auto comma = a.origin.find(',');
    const auto x = comma == std::string::npos ? std::nullopt : parseNumber(std::string_view(a.origin).substr(0, comma));
    const auto y = comma == std::string::npos ? std::nullopt : parseNumber(std::string_view(a.origin).substr(comma + 1));
    if (!x || !y) return Error::usage("--origin " + a.origin + ": expected X,Y in metres");
    g.originX = *x;
    g.originY = *y;
  }
  if (!a.nodata.empty()) {
    const auto v = parseNumber(a.nodata);
    if (!v || std::fabs(*v) > double(FLT_MAX))
      return Error::usage("--nodata " + a.nodata + ": expected a finite float32 number (e.g. -9999)");
    g.nodata = *v;
  }
  if (!a.crs.empty()) {
    auto crs = io::gdalParseCrs(a.crs);
    if (!crs) {
      if (crs.error().kind() != Error::Kind::Usage) return std::move(crs).error();
      return Error::usage("--crs " + a.crs + ": GDAL does not know this CRS (e.g. EPSG:3857, EPSG:32633)");
    }
    if (crs->geographic)
      return Error::usage("--crs " + a.crs + ": " + crs->name +
                          " is geographic (degrees); heights are sampled metres apart: choose a projected CRS in "
                          "metres (e.g. EPSG:3857, EPSG:32633)");
    if (std::fabs(crs->linearUnitMetres - 1.0) > 1e-9)
      return Error::usage("--crs " + a.crs + ": " + crs->name + " is not in metres (its unit is " +
                          std::to_string(crs->linearUnitMetres) + " m): choose a CRS in metres (e.g. EPSG:32633)");
    g.crs = a.crs;
    g.crsName = crs->name;
  }
  return std::optional<io::GeoTiffOptions>(std::move(g));
}

}  // namespace orogen::app
