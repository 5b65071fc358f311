// Atomic file writes: every file Orogen saves goes through here, so a failed or interrupted save never
// leaves a half-written file and never damages the user's previous file.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

#include "core/error.hpp"

namespace orogen::io {

struct AtomicWriteOptions {
  bool keepBackup = false;  // rename the previous file to NAME.bak before replacing it
};

// Writes `path` atomically: calls `write` with a stream on a temporary file in the same folder, flushes and
// fsyncs it, then renames it over `path`. If `write` returns an error, or any step fails, the temporary file
// is removed and `path` is untouched. Errors name the file.
Status writeFileAtomically(const std::filesystem::path& path,
                           const std::function<Status(std::ostream&)>& write,
                           const AtomicWriteOptions& options = {});

// Same, for writers that need a file name (image codecs): `write` gets the temporary path to write to.
Status writePathAtomically(const std::filesystem::path& path,
                           const std::function<Status(const std::filesystem::path& tmp)>& write,
                           const AtomicWriteOptions& options = {});

// Test hook: when set, writeFileAtomically fails right before the rename (simulates a crash mid-save).
void setAtomicWriteFailureForTesting(bool fail);

}  // namespace orogen::io
