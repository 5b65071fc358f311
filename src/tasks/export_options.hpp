// The export options of `orogen generate -o FILE` (cmd_generate.cpp) that the Python module's orogen.export()
// (src/python) shares: what a document puts into every export (its sea level, the sidecar's record for
// `orogen verify`), and the checks of --bits, --big-endian and --mesh-error against the file's format, with
// the CLI's messages.
#pragma once

#include <string>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/view_settings.hpp"
#include "io/export.hpp"

namespace orogen::tasks {

// The document's part of an export's options: the sea level (when the terrain has a sea) and, with
// `sidecar`, the sidecar's record of the document as evaluated (io::makeExportDocument; `view` optional).
io::HeightExportOptions documentExportOptions(const Document& document, const ViewSettings* view,
                                              const std::string& generatorVersion, bool sidecar = true);

// --bits B for a file of `format` (0: the format's default), --big-endian and --mesh-error M: usage errors
// as `orogen generate` words them ("--bits 12: png takes 8 or 16").
Status checkExportFormatOptions(io::ExportFormat format, int bits, bool bigEndian, double meshErrorMetres);

// --png-compression 0..9, --mesh-error M (0 or up to 1e6 metres) and --mesh-resolution R (0 or 2..kMaxSize):
// usage errors as `orogen generate` words them.
Status checkExportValues(int pngCompression, double meshErrorMetres, int meshResolution);

// --normalise minmax|range.
Result<io::Normalisation> parseNormalisation(const std::string& text);

}  // namespace orogen::tasks
