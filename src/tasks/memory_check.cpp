#include "tasks/memory_check.hpp"

#include <algorithm>
#include <string>

#include "core/system_memory.hpp"

namespace orogen::tasks {

double exportBytesPerSample(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".r16" || ext == ".raw") return 4.0;           // 16- or 32-bit samples
  if (ext == ".png") return 6.0;                            // 16-bit or RGB samples + zlib output
  // Float formats: /usr/bin/time -f %M of a 1025^2 fbm written as GeoTIFF (GDAL) and EXR held 11.6-12 bytes a
  // sample more than the result's map (a float copy, the encoder's blocks and compressed chunks).
  if (ext == ".tif" || ext == ".tiff") return 12.0;
  if (ext == ".exr") return 12.0;
  if (ext == ".asc") return 16.0;                           // text: up to ~14 characters a sample
  if (ext == ".obj" || ext == ".glb") return 64.0;          // vertex (position, normal) + two triangles
  return 8.0;
}

Result<MemoryNeed> memoryNeed(const Document& doc, const EvalOptions& eo, double exportBytesPerSample) {
  auto e = estimateMemory(doc, eo);
  if (!e) return std::move(e).error();
  MemoryNeed need;
  need.evaluation = *e;
  const std::uint64_t exportBytes = std::uint64_t(exportBytesPerSample * double(e->mapBytes / sizeof(float)));
  need.exportBytes = exportBytes;
  const std::uint64_t result = std::uint64_t(1 + eo.outputs.size()) * e->mapBytes;
  need.bytes = std::max(e->peakBytes, result + exportBytes);
  return need;
}

Status checkMemory(const Document& doc, const EvalOptions& eo, double exportBytesPerSample) {
  auto need = memoryNeed(doc, eo, exportBytesPerSample);
  if (!need) return std::move(need).error();
  const auto available = availableMemory();
  if (!available || need->bytes <= available->bytes) return {};
  const TerrainSettings& t = doc.terrain;
  const bool window = eo.window.width > 0;  // a tile's window: its own size
  const int w = window ? eo.window.width : eo.width > 0 ? eo.width : t.width;
  const int h = window ? eo.window.height : eo.height > 0 ? eo.height : t.height;
  const MemoryEstimate& e = need->evaluation;
  std::string where = std::to_string(e.peakMaps) + (e.peakMaps == 1 ? " map" : " maps") + " of " + formatBytes(e.mapBytes);
  if (!e.peakNode.empty()) where += " at node '" + e.peakNode + "'";
  if (need->bytes > e.peakBytes) where += "; the result and its exports " + formatBytes(need->bytes);
  return Error(std::to_string(w) + "x" + std::to_string(h) + " needs about " + formatBytes(need->bytes) + " (" + where +
               "), but only " + formatBytes(available->bytes) + " is available (" + available->source +
               (window ? "): try more tiles or a smaller --tile-size" : "): try a smaller --size"));
}

}  // namespace orogen::tasks
