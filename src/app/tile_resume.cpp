#include "app/tile_resume.hpp"

#include <system_error>

#include "app/export_sidecar.hpp"
#include "io/export.hpp"
#include "io/sample_hash.hpp"

namespace orogen::app {
namespace fs = std::filesystem;

Result<bool> outputIsCurrent(const fs::path& out, std::uint64_t contentKey) {
  auto format = io::exportFormatFor(out);
  if (!format) return std::move(format).error();
  if (io::isMeshFormat(*format)) return false;  // meshes carry no samples hash: always written
  std::error_code ec;
  if (!fs::is_regular_file(out, ec) || !fs::is_regular_file(io::sidecarPath(out), ec)) return false;
  auto sidecar = readSidecar(out);
  if (!sidecar) return false;
  auto rec = readRecord(*sidecar, out, *format);
  if (!rec || rec->contentKey != contentKey) return false;
  std::size_t notIntegral = 0;
  auto stored = readFileSamples(out, *rec, notIntegral);
  if (!stored || stored->width != rec->width || stored->height != rec->height || notIntegral != 0) return false;
  return io::sampleHash(*stored) == rec->samplesHash;
}

}  // namespace orogen::app
