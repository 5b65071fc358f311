#include "io/path_export.hpp"

#include <cctype>
#include <charconv>
#include <nlohmann/json.hpp>
#include <ostream>

#include "io/atomic_file.hpp"

namespace orogen::io {

Result<PathExportFormat> pathExportFormatFor(std::string_view file) {
  std::string ext = std::filesystem::path(std::string(file)).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".geojson") return PathExportFormat::GeoJson;
  if (ext == ".csv") return PathExportFormat::Csv;
  return Error::usage(std::string(file) + ": unknown path export extension '" + ext + "' (known: .geojson .csv)");
}

namespace {
void put(std::ostream& os, double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  os.write(buf, r.ptr - buf);
}
}  // namespace

Status writePathExport(const std::filesystem::path& file, PathExportFormat format, std::span<const PathExport> paths) {
  return writeFileAtomically(file, [&](std::ostream& os) -> Status {
    if (format == PathExportFormat::Csv) {
      os << "node,index,x,y,z\n";
      for (const PathExport& p : paths) {
        if (p.bed.empty()) continue;
        for (std::size_t i = 0; i < p.bed.points.size(); ++i) {
          os << p.node << ',' << i << ',';
          put(os, p.bed.points[i].x);
          os << ',';
          put(os, p.bed.points[i].y);
          os << ',';
          put(os, p.bed.z[i]);
          os << '\n';
        }
      }
    } else {
      nlohmann::ordered_json fc;
      fc["type"] = "FeatureCollection";
      fc["features"] = nlohmann::ordered_json::array();
      for (const PathExport& p : paths) {
        if (p.bed.empty()) continue;
        nlohmann::ordered_json f;
        f["type"] = "Feature";
        f["properties"] = {{"node", p.node},
                           {"width", p.widthMetres},
                           {"max_grade", p.maxGradePercent},
                           {"descend_only", p.descendOnly}};
        nlohmann::ordered_json coords = nlohmann::ordered_json::array();
        for (std::size_t i = 0; i < p.bed.points.size(); ++i)
          coords.push_back({p.bed.points[i].x, p.bed.points[i].y, p.bed.z[i]});
        f["geometry"] = {{"type", "LineString"}, {"coordinates", std::move(coords)}};
        fc["features"].push_back(std::move(f));
      }
      os << fc.dump() << '\n';
    }
    if (!os) return Error("write failed");
    return {};
  });
}

}  // namespace orogen::io
