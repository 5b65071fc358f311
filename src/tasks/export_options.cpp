#include "tasks/export_options.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "core/heightmap.hpp"

namespace orogen::tasks {

io::HeightExportOptions documentExportOptions(const Document& doc, const ViewSettings* view,
                                              const std::string& generatorVersion, bool sidecar) {
  io::HeightExportOptions opt;
  if (doc.terrain.hasSea) opt.seaLevelMetres = doc.terrain.seaLevelMetres;
  opt.sidecar = sidecar;
  // The sidecars record the document as evaluated, for `orogen verify` (cmd_verify.cpp).
  if (sidecar) opt.document = io::makeExportDocument(doc, view, generatorVersion);
  return opt;
}

Status checkExportFormatOptions(io::ExportFormat f, int b, bool bigEndian, double meshErrorMetres) {
  const bool bitsOk = b == 0 || io::isMeshFormat(f) || (f == io::ExportFormat::Png && (b == 8 || b == 16)) ||
                      (f == io::ExportFormat::Tiff && (b == 16 || b == 32)) || (f == io::ExportFormat::Exr && b == 32) ||
                      (f == io::ExportFormat::Raw && b == 16) || (f == io::ExportFormat::Asc && b == 32);
  if (!bitsOk)
    return Error::usage("--bits " + std::to_string(b) + ": " + std::string(io::exportFormatName(f)) + " takes " +
                        (f == io::ExportFormat::Png    ? "8 or 16"
                         : f == io::ExportFormat::Tiff ? "16 or 32"
                         : f == io::ExportFormat::Raw  ? "16"
                                                       : "32"));
  if (bigEndian && f != io::ExportFormat::Raw) return Error::usage("--big-endian applies to .r16/.raw output only");
  if (meshErrorMetres != 0.0 && !io::isMeshFormat(f))
    return Error::usage("--mesh-error applies to .obj/.glb output only");
  return {};
}

Status checkExportValues(int pngCompression, double meshErrorMetres, int meshResolution) {
  if (pngCompression < 0 || pngCompression > 9)
    return Error::usage("--png-compression " + std::to_string(pngCompression) + ": must be between 0 and 9");
  if (!std::isfinite(meshErrorMetres) || meshErrorMetres < 0.0 || meshErrorMetres > 1e6) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, meshErrorMetres);
    return Error::usage("--mesh-error " + std::string(buf, r.ptr) +
                        ": must be 0 (every sample) or a positive number of metres up to 1000000");
  }
  if (meshResolution < 0 || meshResolution == 1 || meshResolution > kMaxSize)
    return Error::usage("--mesh-resolution " + std::to_string(meshResolution) + ": must be 0 (full) or between 2 and " +
                        std::to_string(kMaxSize));
  return {};
}

Result<io::Normalisation> parseNormalisation(const std::string& text) {
  if (text == "minmax") return io::Normalisation::MinMax;
  if (text == "range") return io::Normalisation::Range;
  return Error::usage("--normalise " + text + ": must be minmax or range");
}

}  // namespace orogen::tasks
