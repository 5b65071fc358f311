// The content-hash cache of evaluated terrains on disk (`orogen generate --cache DIR`, docs/export.md), and the
// cache key the editor's history uses too (ui/history.hpp).
//
// One file per result, DIR/KEY.orc (KEY: 16 hex digits): a header (magic, version, key, size, extent, the
// height statistics), the float32 heights row by row, and a checksum of everything before it. Written
// atomically (atomic_file.hpp); a file that does not check out is reported as damaged, never used.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/stats.hpp"

namespace orogen::io {

// The key of `document`'s final heights: the evaluator's content key at the document's size, mixed with the
// size and modification time of every file an enabled node reads (Document::inputFiles(): canonical paths), so
// an edited image is a new key. Errors only when the content key cannot be computed (an invalid document).
Result<std::uint64_t> resultCacheKey(const Document& document);

struct CachedResult {
  Heightmap heightmap;
  HeightStats stats;
};

std::filesystem::path resultCacheFile(const std::filesystem::path& dir, std::uint64_t key);
// nullopt: no file for `key`. An error: the file exists but is damaged or unreadable (the message names it).
// A hit marks the file as used now (its modification time), for trimResultCache().
Result<std::optional<CachedResult>> readCachedResult(const std::filesystem::path& dir, std::uint64_t key);
// Creates `dir` if needed and writes the result atomically.
Status writeCachedResult(const std::filesystem::path& dir, std::uint64_t key, const Heightmap& heightmap,
                         const HeightStats& stats);
// Deletes the least recently used *.orc files of `dir` until they take at most maxBytes, never `keep`.
// Returns how many were removed.
int trimResultCache(const std::filesystem::path& dir, std::uint64_t maxBytes, std::uint64_t keep);

}  // namespace orogen::io
