// Resuming a tile plan (orogen plan, docs/tiles.md "Running a plan"): `orogen generate --if-changed` skips an
// output that is already current, so a re-run plan, a resubmitted Slurm array or a retried pod only
// evaluates the tiles that are missing, damaged or of another document.
#pragma once

#include <cstdint>
#include <filesystem>

#include "core/error.hpp"

namespace orogen::app {

// True when OUT and OUT.json exist, the sidecar (sidecar_version 2, export_sidecar.hpp) records a document
// whose content key is `contentKey`, and the file's samples still hash to the sidecar's samples hash (the
// same check as `orogen verify`'s first step, without recomputing). False for anything else: no file, no or
// a damaged sidecar, another document, a changed or truncated file (it is then written again). Usage error
// only for an OUT whose extension is not a heightmap format.
Result<bool> outputIsCurrent(const std::filesystem::path& out, std::uint64_t contentKey);

}  // namespace orogen::app
