// Atomic file writes: every file Orogen saves goes through here, so a failed or interrupted save never
// leaves a half-written file and never damages the user's previous file.
#pragma once

#include <filesystem>
#include <functional>
#include <mutex>
#include <ostream>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace orogen::io {

struct AtomicWriteOptions {
  bool keepBackup = false;  // rename the previous file to NAME.bak before replacing it
  bool outsideBatch = false;  // replace the file now even while a WriteBatch is open (caches, not outputs)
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

// The files of one run that land together or not at all (`orogen generate`: a heightmap, its sidecar, a normal
// map, port exports, splat maps, a saved project). While a batch is open, every writeFileAtomically() and
// writePathAtomically() of the process, from any thread, writes and flushes its temporary file as usual but
// does not rename it: the batch keeps it. commit() then renames them all over their targets; when a rename
// fails, every target it already replaced gets its previous file back (kept as a hard link until the end)
// and the error names the file. A batch destroyed without commit() removes its temporary files, so a run
// that fails anywhere leaves every earlier file as it was. One batch at a time (asserted).
class WriteBatch {
 public:
  WriteBatch();
  ~WriteBatch();
  WriteBatch(const WriteBatch&) = delete;
  WriteBatch& operator=(const WriteBatch&) = delete;

  Status commit();
  // The targets staged so far, in the order they were staged.
  std::vector<std::filesystem::path> targets() const;

  struct Staged {
    std::filesystem::path target, tmp;
    AtomicWriteOptions options;
  };
  void stage(Staged s);  // called by the writers above

 private:
  mutable std::mutex mutex_;
  std::vector<Staged> staged_;
  bool done_ = false;
};

// Test hook: when set, writeFileAtomically fails right before the rename (simulates a crash mid-save).
void setAtomicWriteFailureForTesting(bool fail);

}  // namespace orogen::io
