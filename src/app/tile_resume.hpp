// Resuming work (`orogen generate --if-changed`, and through it orogen plan, docs/tiles.md "Running a plan"):
// an output that is already current is not written again, so a re-run plan, a resubmitted Slurm array or a
// retried pod only evaluates the tiles that are missing, damaged, or made from anything else.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/export.hpp"

namespace orogen::app {

// What an export must have been made from to be current: everything that shapes its bytes.
struct OutputKeys {
  std::uint64_t contentKey = 0;   // the document's (or the tile's) content key
  std::uint64_t optionsKey = 0;   // io::exportOptionsKey() of the options it would be written with
  std::vector<io::ExportDocument::Input> inputs;  // io::exportInputs(): each file the document reads, now
};

// Empty when OUT and OUT.json exist, the sidecar (export_sidecar.hpp) records the same content key, export
// options key and input files (path, size and xxh64 of each), and the file's samples still hash to the
// sidecar's samples hash (the same check as `orogen verify`'s first step, without recomputing). Otherwise
// why not, in a few words ("no file", "another document", "other export options", "input file ... changed
// ...", "its samples do not match its sidecar", ...): it is then written again. Usage error only for an OUT
// whose extension is not a heightmap format.
Result<std::string> whyNotCurrent(const std::filesystem::path& out, const OutputKeys& keys);

}  // namespace orogen::app
