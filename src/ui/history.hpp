// The terrain history (issue 15, item 2): every full-resolution terrain the editor shows, with the document
// that made it, and a memory-bounded cache of their heightmaps keyed by content key. Headless (no ImGui);
// EditorModel owns one of each (EditorModel::terrainHistory(), resultCache()); docs/history.md.
//
//   - TerrainHistory: the entries (oldest first here, newest first in the panel), capped by count and by
//     the bytes its folder uses; persisted beside the project as NAME.history/ (index.json + per entry the
//     project text N.xml and the thumbnail N.thumb), every file written atomically. A folder that cannot be
//     read is renamed aside (NAME.history.damaged-TIMESTAMP) and the history starts empty.
//   - ResultCache: LRU of evaluated terrains by content key, bounded by bytes (the entries' heightmaps, and
//     the water and material-mask maps that came with them).
//
// Threads: UI thread only, except readSavedHeights() (any thread). The heights files are written on a thread
// of TerrainHistory's own (flush()).
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <list>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/stats.hpp"
#include "core/thumbnail.hpp"
#include "io/result_cache.hpp"

namespace orogen::ui {

// The content key of `document`'s final heights at its own size: io::resultCacheKey() (the evaluator's content
// key and the size and time of the files its image nodes read), as `orogen generate --cache` keys results.
Result<std::uint64_t> documentContentKey(const Document& document);

// Side of the thumbnails the history keeps (a terrain's longer side is scaled to this).
inline constexpr int kHistoryThumbnailSize = 64;

struct HistoryEntry {
  std::uint64_t id = 0;             // 1, 2, 3, ... in order of recording; never reused in one history
  std::int64_t unixMilliseconds = 0;  // wall-clock time it was recorded
  std::uint64_t contentKey = 0;     // its terrain's io::resultCacheKey() (= EvalResult::contentKey without image nodes)
  int width = 0, height = 0;        // the evaluated size
  double evalMilliseconds = 0.0;    // how long its evaluation took
  Thumbnail thumbnail;
  std::string documentText;         // the project file text of the evaluated document (ProjectCodec::toText)
  // Given to record(): the heights, saved by flush() as heights/KEY.orc for the newest kHeightsKept entries
  // (then released: the ResultCache is what holds heights in memory).
  std::shared_ptr<const Heightmap> heights;
  HeightStats heightStats;
};

// How many of the newest entries keep their heights on disk (NAME.history/heights/, within the disk cap).
inline constexpr std::size_t kHeightsKept = 8;

struct HistoryLimits {
  std::size_t maxEntries = 100;
  std::uint64_t maxDiskBytes = 256ull << 20;  // what NAME.history/ may hold
};

class TerrainHistory {
 public:
  TerrainHistory() = default;
  TerrainHistory(TerrainHistory&&) = default;
  TerrainHistory& operator=(TerrainHistory&&) = default;
  ~TerrainHistory() { waitForWrites(); }
  static constexpr const char* kIndexName = "index.json";

  // PROJECT's folder: "dir/NAME.xml" -> "dir/NAME.history".
  static std::filesystem::path folderFor(const std::filesystem::path& projectPath);

  // Oldest first.
  const std::vector<HistoryEntry>& entries() const { return entries_; }
  const HistoryEntry* find(std::uint64_t id) const;
  const HistoryEntry* newest() const { return entries_.empty() ? nullptr : &entries_.back(); }
  // The folder entries are saved to; empty: in memory only (an untitled project).
  const std::filesystem::path& folder() const { return folder_; }

  // Adds `entry` as the newest (its id is assigned here), unless its content key equals the newest entry's
  // (the same terrain again: returns null). Drops the oldest entries beyond the limits, and writes the entry
  // and the index when a folder is attached (a write error is returned in `error`; the entry stays in memory).
  const HistoryEntry* record(HistoryEntry entry, std::optional<Error>* error = nullptr);
  // Removes every entry (and their files).
  Status clear();
  // With deferred writes (the editor), record() only queues the files: flush() writes them (the editor calls
  // it at the end of a frame, after the new terrain went to the screen, and when it closes or switches
  // projects). Without, record() writes at once.
  void setDeferredWrites(bool defer) { deferWrites_ = defer; }
  // flush() never waits and writes nothing itself: the entries' files, the index, the removals and the
  // heights (64 MiB an entry at 4097², each file written atomically with an fsync) go to a writer thread of
  // TerrainHistory's own, as one batch. While the writer still runs, what comes meanwhile is merged into the
  // next batch (the newest index, only the heights still among the newest kHeightsKept: coalesced), which a
  // later flush() (the next frame's) starts. clear() and the caps' removals go through the same queue, in order.
  Status flush();
  // Blocks until every queued batch is written (the destructor; Open of a folder with writes pending; tests).
  // Its error comes from the next flush().
  void waitForWrites();
  // Batches queued or being written (nothing to wait for: false).
  bool writing() const { return writer_.valid() || !batches_.empty(); }
  // The heights saved for content key `key` (heights/KEY.orc), if this history has them. An error: the file
  // is damaged (io::readCachedResult). Waits for the writer: tests; the editor reads with readSavedHeights()
  // on a worker.
  Result<std::optional<io::CachedResult>> readHeights(std::uint64_t key);
  // Where the heights files are (empty: in memory only), and their reading on any thread: a file not
  // written yet (queued, or the writer's) reads as absent; a damaged one is an error.
  std::filesystem::path heightsFolder() const { return folder_.empty() ? folder_ : folder_ / "heights"; }
  static Result<std::optional<io::CachedResult>> readSavedHeights(const std::filesystem::path& heightsFolder,
                                                                  std::uint64_t key);
  // Whether the newest kHeightsKept entries include one of key `key` (whose heights may be on disk).
  bool mayHaveHeights(std::uint64_t key) const;
  // Tests: called on the writer thread before it writes (to hold it at a gate).
  void setWriterHookForTesting(std::function<void()> hook) { writerHook_ = std::move(hook); }

  void setLimits(const HistoryLimits& limits);
  const HistoryLimits& limits() const { return limits_; }
  // Bytes the history's files take on disk (0 in memory).
  std::uint64_t diskBytes() const;

  // Switches to the history saved in `folder` (a project was opened): the entries in memory are dropped and
  // the folder's are read. A missing folder is an empty history. A folder that cannot be read (bad index, a
  // missing or unreadable entry file) is renamed to FOLDER.damaged-YYYYMMDD-HHMMSS and the history starts
  // empty: the returned string is the one warning to show. Empty `folder`: an empty history in memory.
  std::optional<std::string> load(const std::filesystem::path& folder);
  // Keeps the entries in memory and saves them all to `folder` from now on (Save As of a project), on the
  // writer thread like flush(): a write error comes from the next flush().
  Status moveTo(const std::filesystem::path& folder);

 private:
  std::string indexText() const;
  void enforceLimits(std::vector<std::uint64_t>* dropped);
  void reapWriter(bool wait);
  void startWriter();
  struct PendingHeights {
    std::uint64_t key;
    std::shared_ptr<const Heightmap> heights;
    HeightStats stats;
  };
  // What the writer thread does in one go, in this order: entries' files, the index, removals, the heights.
  struct WriteBatch {
    std::filesystem::path folder;
    bool replaceFolder = false;         // first remove what the folder holds (moveTo: Save As over another)
    std::vector<HistoryEntry> entries;  // their id, document text and thumbnail (no heights)
    std::optional<std::string> index;   // the newest index.json text
    std::vector<std::uint64_t> remove;  // entries whose files go
    bool removeHeights = false;         // heights/ goes (clear())
    std::vector<PendingHeights> heights;
    bool trim = false;  // then heights/ keeps only `keep`, within `budget` bytes (`newest` stays)
    std::set<std::uint64_t> keep;
    std::uint64_t budget = 0, newest = 0;
  };
  WriteBatch& batch();  // the last queued batch for folder_, or a new one
  void queueIndexAndRemovals(const std::vector<std::uint64_t>& dropped);
  static Status runBatch(const WriteBatch& b);

  std::vector<HistoryEntry> entries_;
  std::vector<std::uint64_t> unwritten_;     // recorded, files not written yet (deferred writes)
  std::vector<std::uint64_t> droppedOnDisk_;  // dropped by the caps, files still to delete after the index
  bool deferWrites_ = false;
  std::uint64_t nextId_ = 1;
  HistoryLimits limits_;
  std::filesystem::path folder_;
  std::future<Status> writer_;
  std::filesystem::path writerFolder_;  // the running batch's
  std::deque<WriteBatch> batches_;      // waiting for the writer, oldest first
  std::optional<Error> writeError_;     // of the last batch that failed, for the next flush()
  std::function<void()> writerHook_;
};

// Evaluated terrains by content key, least recently used dropped first once their bytes pass the limit.
class ResultCache {
 public:
  static constexpr std::size_t kDefaultMaxBytes = std::size_t(512) << 20;
  struct Item {
    std::uint64_t key = 0;
    std::shared_ptr<const Heightmap> heightmap;
    HeightStats stats;
    std::uint64_t contentKey = 0;   // EvalResult::contentKey (the key above also covers image files)
    double evalMilliseconds = 0.0;  // what its evaluation took
    // The outputs the editor evaluated with it (water surface, the material layers' masks) and the document
    // they belong to: only a lookup for an equal document may use them (the content key covers the final
    // heights, not the other nodes' ports). extrasComplete: they were evaluated (not while a port was shown).
    bool extrasComplete = false;
    std::shared_ptr<const Heightmap> water;
    std::vector<std::shared_ptr<const Heightmap>> materialMasks;
    std::shared_ptr<const Document> document;
    std::string baseDir;
    std::shared_ptr<const Thumbnail> thumbnail;  // the history's thumbnail of the heights (null: none yet)
    std::size_t bytes = 0;  // computed by put()
  };

  explicit ResultCache(std::size_t maxBytes = kDefaultMaxBytes) : maxBytes_(maxBytes) {}
  // Adds or replaces the item for its key (it becomes the most recently used); evicts the least recently
  // used until the bytes fit. An item larger than the whole limit is not kept.
  void put(Item item);
  // The item for `key`, marked as used; null when absent.
  const Item* find(std::uint64_t key);
  // The item for the terrain of `document` (its content key `key`): needs the extras (water, masks) when the
  // document has water sources or masked material layers, and then only an item of an equal document counts.
  const Item* findFor(std::uint64_t key, const Document& document, const std::string& baseDir, bool needsExtras);
  bool contains(std::uint64_t key) const { return index_.count(key) != 0; }
  void setMaxBytes(std::size_t maxBytes);
  std::size_t maxBytes() const { return maxBytes_; }
  std::size_t bytes() const { return bytes_; }
  std::size_t size() const { return lru_.size(); }
  void clear();

 private:
  void evict();
  std::list<Item> lru_;  // most recently used first
  std::unordered_map<std::uint64_t, std::list<Item>::iterator> index_;
  std::size_t bytes_ = 0;
  std::size_t maxBytes_;
};

}  // namespace orogen::ui
