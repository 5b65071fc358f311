#include "app/tile_resume.hpp"

#include <system_error>

#include "app/export_sidecar.hpp"
#include "io/sample_hash.hpp"

namespace orogen::app {
namespace fs = std::filesystem;

Result<std::string> whyNotCurrent(const fs::path& out, const OutputKeys& keys) {
  auto format = io::exportFormatFor(out);
  if (!format) return std::move(format).error();
  if (io::isMeshFormat(*format)) return std::string("a mesh (no samples hash): always written");
  std::error_code ec;
  if (!fs::is_regular_file(out, ec)) return std::string("no file");
  if (!fs::is_regular_file(io::sidecarPath(out), ec)) return std::string("no sidecar");
  auto sidecar = readSidecar(out);
  if (!sidecar) return std::string("its sidecar cannot be read");
  auto rec = readRecord(*sidecar, out, *format);
  if (!rec) return std::string("its sidecar is not one --if-changed can use");
  if (rec->contentKey != keys.contentKey) return std::string("made from another document");
  if (!rec->optionsKey || *rec->optionsKey != keys.optionsKey) return std::string("written with other export options");
  if (!rec->inputs) return std::string("its sidecar records no input files (an older Orogen wrote it)");
  if (std::string why = changedInput(*rec->inputs, keys.inputs); !why.empty()) return why;
  std::size_t notIntegral = 0;
  auto stored = readFileSamples(out, *rec, notIntegral);
  if (!stored || stored->width != rec->width || stored->height != rec->height || notIntegral != 0 ||
      io::sampleHash(*stored) != rec->samplesHash)
    return std::string("its samples do not match its sidecar");
  return std::string();
}

}  // namespace orogen::app
