// `orogen generate --export-paths FILE`: every enabled path node's bed as a polyline in world metres
// (docs/paths.md): GeoJSON (.geojson) or CSV (.csv), written atomically.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "core/error.hpp"
#include "core/paths/path.hpp"

namespace orogen::io {

enum class PathExportFormat { GeoJson, Csv };

// By extension, case-insensitive: .geojson or .csv; anything else is a usage error naming both.
Result<PathExportFormat> pathExportFormatFor(std::string_view file);

struct PathExport {
  std::string node;  // node id
  double widthMetres = 0.0;
  double maxGradePercent = 0.0;
  bool descendOnly = false;
  paths::PathBed bed;  // computed against the node's input (paths::computePathBed)
};

// GeoJSON: a FeatureCollection, one LineString per path with [x, y, z] in metres (x east, y south from the
// north-west corner, z the bed height) and properties {"node", "width", "max_grade", "descend_only"}.
// CSV: header `node,index,x,y,z`, one row per bed sample. Numbers are shortest round-trip decimals. A path with
// an empty bed (fewer than two distinct points) is left out. Errors name the file.
Status writePathExport(const std::filesystem::path& file, PathExportFormat format, std::span<const PathExport> paths);

}  // namespace orogen::io
