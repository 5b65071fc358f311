#include "ui/history.hpp"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <system_error>

#include "io/atomic_file.hpp"
#include "io/file_util.hpp"
#include "io/result_cache.hpp"

namespace fs = std::filesystem;


namespace orogen::ui {

Result<std::uint64_t> documentContentKey(const Document& document) { return io::resultCacheKey(document); }

namespace {

constexpr char kThumbMagic[8] = {'O', 'G', 'T', 'H', 'U', 'M', 'B', '1'};
constexpr std::uintmax_t kMaxEntryFileBytes = 64ull << 20;

fs::path documentFile(const fs::path& folder, std::uint64_t id) { return folder / (std::to_string(id) + ".xml"); }
fs::path thumbFile(const fs::path& folder, std::uint64_t id) { return folder / (std::to_string(id) + ".thumb"); }

std::uint64_t thumbBytes(const Thumbnail& t) { return sizeof kThumbMagic + 16 + t.grey.size(); }
// What one entry takes in its folder: its document and its thumbnail file (the index is not counted).
std::uint64_t entryBytes(const HistoryEntry& e) { return e.documentText.size() + thumbBytes(e.thumbnail); }

Status writeThumb(const fs::path& path, const Thumbnail& t) {
  return io::writeFileAtomically(path, [&](std::ostream& out) -> Status {
    const std::int32_t wh[2] = {t.width, t.height};
    const float range[2] = {t.min, t.max};
    out.write(kThumbMagic, sizeof kThumbMagic);
    out.write(reinterpret_cast<const char*>(wh), sizeof wh);
    out.write(reinterpret_cast<const char*>(range), sizeof range);
    out.write(reinterpret_cast<const char*>(t.grey.data()), std::streamsize(t.grey.size()));
    return {};
  });
}

Result<Thumbnail> readThumb(const fs::path& path) {
  auto bytes = io::readFileBytes(path, 1u << 24);
  if (!bytes) return std::move(bytes).error();
  const std::string& b = *bytes;
  if (b.size() < sizeof kThumbMagic + 16 || std::memcmp(b.data(), kThumbMagic, sizeof kThumbMagic) != 0)
    return Error(path.string() + ": not an Orogen thumbnail");
  Thumbnail t;
  std::int32_t wh[2];
  float range[2];
  std::memcpy(wh, b.data() + sizeof kThumbMagic, sizeof wh);
  std::memcpy(range, b.data() + sizeof kThumbMagic + 8, sizeof range);
  if (wh[0] < 0 || wh[1] < 0 || wh[0] > 1024 || wh[1] > 1024 ||
      b.size() != sizeof kThumbMagic + 16 + std::size_t(wh[0]) * std::size_t(wh[1]))
    return Error(path.string() + ": thumbnail size does not match its " + std::to_string(b.size()) + " bytes");
  t.width = wh[0];
  t.height = wh[1];
  t.min = range[0];
  t.max = range[1];
  t.grey.assign(b.begin() + std::ptrdiff_t(sizeof kThumbMagic + 16), b.end());
  return t;
}

std::string utcStamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  return buf;
}

std::string hex16(std::uint64_t v) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, v);
  return buf;
}

}  // namespace

fs::path TerrainHistory::folderFor(const fs::path& projectPath) {
  return projectPath.parent_path() / (projectPath.stem().string() + ".history");
}

const HistoryEntry* TerrainHistory::find(std::uint64_t id) const {
  for (const HistoryEntry& e : entries_)
    if (e.id == id) return &e;
  return nullptr;
}

std::uint64_t TerrainHistory::diskBytes() const {
  std::uint64_t n = 0;
  for (const HistoryEntry& e : entries_) n += entryBytes(e);
  return n;
}

void TerrainHistory::setLimits(const HistoryLimits& limits) {
  limits_ = limits;
  limits_.maxEntries = std::max<std::size_t>(limits_.maxEntries, 1);
  std::vector<std::uint64_t> dropped;
  enforceLimits(&dropped);
  if (!dropped.empty() && !folder_.empty()) queueIndexAndRemovals(dropped);
}

void TerrainHistory::enforceLimits(std::vector<std::uint64_t>* dropped) {
  // The newest entry always stays (a single document larger than the disk cap is still recorded).
  std::uint64_t bytes = diskBytes();
  while (entries_.size() > 1 && (entries_.size() > limits_.maxEntries || bytes > limits_.maxDiskBytes)) {
    bytes -= entryBytes(entries_.front());
    if (dropped) dropped->push_back(entries_.front().id);
    entries_.erase(entries_.begin());
  }
}

namespace {

Status writeEntryFiles(const fs::path& folder, const HistoryEntry& e) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error("cannot create the history folder '" + folder.string() + "': " + ec.message());
  OROGEN_TRY(io::writeFileAtomically(documentFile(folder, e.id), [&](std::ostream& out) -> Status {
    out << e.documentText;
    return {};
  }));
  return writeThumb(thumbFile(folder, e.id), e.thumbnail);
}

Status writeIndexFile(const fs::path& folder, const std::string& text) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return Error("cannot create the history folder '" + folder.string() + "': " + ec.message());
  return io::writeFileAtomically(folder / TerrainHistory::kIndexName, [&](std::ostream& out) -> Status {
    out << text;
    return {};
  });
}

void removeEntryFiles(const fs::path& folder, std::uint64_t id) {
  std::error_code ec;
  fs::remove(documentFile(folder, id), ec);
  fs::remove(thumbFile(folder, id), ec);
}

}  // namespace

std::string TerrainHistory::indexText() const {
  nlohmann::json j;
  j["format"] = "orogen-history";
  j["version"] = 1;
  j["next_id"] = nextId_;
  nlohmann::json list = nlohmann::json::array();
  for (const HistoryEntry& e : entries_)
    list.push_back({{"id", e.id},
                    {"time_ms", e.unixMilliseconds},
                    {"content_key", hex16(e.contentKey)},
                    {"width", e.width},
                    {"height", e.height},
                    {"eval_ms", e.evalMilliseconds}});
  j["entries"] = std::move(list);
  return j.dump(1) + "\n";
}

TerrainHistory::WriteBatch& TerrainHistory::batch() {
  if (batches_.empty() || batches_.back().folder != folder_) {
    batches_.emplace_back();
    batches_.back().folder = folder_;
  }
  return batches_.back();
}

void TerrainHistory::queueIndexAndRemovals(const std::vector<std::uint64_t>& dropped) {
  WriteBatch& b = batch();
  b.index = indexText();
  b.remove.insert(b.remove.end(), dropped.begin(), dropped.end());
}

const HistoryEntry* TerrainHistory::record(HistoryEntry entry, std::optional<Error>* error) {
  if (!entries_.empty() && entries_.back().contentKey == entry.contentKey) return nullptr;
  entry.id = nextId_++;
  if (folder_.empty()) entry.heights.reset();  // nowhere to save them: memory is the ResultCache's
  entries_.push_back(std::move(entry));
  const std::uint64_t id = entries_.back().id;
  std::vector<std::uint64_t> dropped;
  enforceLimits(&dropped);
  if (!folder_.empty()) {
    unwritten_.push_back(id);
    droppedOnDisk_.insert(droppedOnDisk_.end(), dropped.begin(), dropped.end());
    if (!deferWrites_)
      if (auto st = flush(); !st && error) *error = st.error();
  }
  return find(id);
}

// One batch, in order: the entries' files, the index, the removals, the heights, the trim of heights/.
Status TerrainHistory::runBatch(const WriteBatch& b) {
  if (b.replaceFolder) {
    std::error_code ec;
    if (fs::exists(b.folder, ec)) fs::remove_all(b.folder, ec);
  }
  for (const HistoryEntry& e : b.entries) OROGEN_TRY(writeEntryFiles(b.folder, e));
  if (b.index) OROGEN_TRY(writeIndexFile(b.folder, *b.index));
  for (std::uint64_t id : b.remove) removeEntryFiles(b.folder, id);
  const fs::path dir = b.folder / "heights";
  std::error_code ec;
  if (b.removeHeights) fs::remove_all(dir, ec);
  for (const PendingHeights& p : b.heights)
    if (!b.trim || b.keep.count(p.key)) OROGEN_TRY(io::writeCachedResult(dir, p.key, *p.heights, p.stats));
  if (!b.trim) return {};
  for (const auto& f : fs::directory_iterator(dir, ec)) {
    const std::string name = f.path().filename().string();
    char* end = nullptr;
    const std::uint64_t key = std::strtoull(name.c_str(), &end, 16);
    if (f.path().extension() == ".orc" && std::string(end) == ".orc" && b.keep.count(key)) continue;
    fs::remove(f.path(), ec);
  }
  (void)io::trimResultCache(dir, b.budget, b.newest);
  return {};
}

void TerrainHistory::reapWriter(bool wait) {
  if (!writer_.valid()) return;
  if (!wait && writer_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  if (Status st = writer_.get(); !st) writeError_ = std::move(st.error());
  writerFolder_.clear();
}

void TerrainHistory::waitForWrites() {
  for (;;) {
    reapWriter(true);
    if (batches_.empty()) return;
    startWriter();
  }
}

bool TerrainHistory::mayHaveHeights(std::uint64_t key) const {
  if (folder_.empty()) return false;
  for (std::size_t i = entries_.size(), n = 0; i > 0 && n < kHeightsKept; --i, ++n)
    if (entries_[i - 1].contentKey == key) return true;
  return false;
}

void TerrainHistory::startWriter() {
  if (writer_.valid() || batches_.empty()) return;
  WriteBatch b = std::move(batches_.front());
  batches_.pop_front();
  writerFolder_ = b.folder;
  writer_ = std::async(std::launch::async, [b = std::move(b), hook = writerHook_] {
    if (hook) hook();
    return runBatch(b);
  });
}

Status TerrainHistory::flush() {
  reapWriter(false);  // never waits: a running batch is followed by the next at a later flush
  if (writeError_) {
    Error e = std::move(*writeError_);
    writeError_.reset();
    return e;
  }
  if (!folder_.empty() && (!unwritten_.empty() || !droppedOnDisk_.empty())) {
    WriteBatch& b = batch();
    const std::vector<std::uint64_t> ids = std::move(unwritten_);
    unwritten_.clear();
    for (std::uint64_t id : ids)
      for (HistoryEntry& e : entries_)
        if (e.id == id) {  // not dropped by the caps meanwhile
          HistoryEntry files;
          files.id = e.id;
          files.documentText = e.documentText;
          files.thumbnail = e.thumbnail;
          b.entries.push_back(std::move(files));
          if (e.heights && entries_.size() - std::size_t(&e - entries_.data()) <= kHeightsKept) {
            std::erase_if(b.heights, [&](const PendingHeights& p) { return p.key == e.contentKey; });
            b.heights.push_back({e.contentKey, std::move(e.heights), e.heightStats});
          }
          e.heights.reset();
        }
    b.index = indexText();
    b.remove.insert(b.remove.end(), droppedOnDisk_.begin(), droppedOnDisk_.end());
    droppedOnDisk_.clear();
    if (!b.heights.empty()) {
      // Only the newest kHeightsKept entries' heights, and only what fits beside the entries in the disk cap.
      b.trim = true;
      b.keep.clear();
      for (std::size_t i = entries_.size(); i > 0 && b.keep.size() < kHeightsKept; --i) b.keep.insert(entries_[i - 1].contentKey);
      std::erase_if(b.heights, [&](const PendingHeights& p) { return !b.keep.count(p.key); });  // older meanwhile
      const std::uint64_t used = diskBytes();
      b.budget = used < limits_.maxDiskBytes ? limits_.maxDiskBytes - used : 0;
      b.newest = entries_.back().contentKey;
    }
  }
  startWriter();  // unless the previous batch still runs
  return {};
}

Result<std::optional<io::CachedResult>> TerrainHistory::readSavedHeights(const fs::path& heightsFolder, std::uint64_t key) {
  if (heightsFolder.empty()) return std::optional<io::CachedResult>{};
  return io::readCachedResult(heightsFolder, key);
}

Result<std::optional<io::CachedResult>> TerrainHistory::readHeights(std::uint64_t key) {
  waitForWrites();  // its error comes from the next flush()
  if (folder_.empty()) return std::optional<io::CachedResult>{};
  return io::readCachedResult(folder_ / "heights", key);
}

Status TerrainHistory::clear() {
  // Queued behind what the writer still does (not waited for): the empty index, then every file goes.
  const std::vector<HistoryEntry> old = std::move(entries_);
  entries_.clear();
  unwritten_.clear();
  if (folder_.empty()) {
    droppedOnDisk_.clear();
    return {};
  }
  WriteBatch& b = batch();
  b.heights.clear();
  b.trim = false;
  b.removeHeights = true;
  std::vector<std::uint64_t> ids = std::move(droppedOnDisk_);
  droppedOnDisk_.clear();
  for (const HistoryEntry& e : old) ids.push_back(e.id);
  queueIndexAndRemovals(ids);
  startWriter();
  return {};
}

std::optional<std::string> TerrainHistory::load(const fs::path& folder) {
  (void)flush();  // what the previous folder still waits for: written by the writer in the background
  // Reading a folder with writes still queued for it (the same project opened again): they go first.
  const bool pendingHere = !folder.empty() && (writerFolder_ == folder || std::any_of(batches_.begin(), batches_.end(),
                                                                                      [&](const WriteBatch& b) { return b.folder == folder; }));
  if (pendingHere) waitForWrites();
  entries_.clear();
  unwritten_.clear();
  droppedOnDisk_.clear();
  nextId_ = 1;
  folder_ = folder;
  if (folder.empty()) return std::nullopt;
  std::error_code ec;
  const fs::path indexPath = folder / kIndexName;
  if (!fs::exists(folder, ec)) return std::nullopt;  // no history yet
  std::string reason;
  std::vector<HistoryEntry> loaded;
  std::uint64_t nextId = 1;
  [&] {
    if (!fs::is_directory(folder, ec)) {
      reason = "it is not a folder";
      return;
    }
    if (!fs::exists(indexPath, ec)) {
      // A folder without an index holds nothing that was ever listed (the index is written after each entry).
      return;
    }
    auto text = io::readFileBytes(indexPath, kMaxEntryFileBytes);
    if (!text) {
      reason = text.error().describe();
      return;
    }
    try {
      const nlohmann::json j = nlohmann::json::parse(*text);
      if (j.at("format").get<std::string>() != "orogen-history") throw std::runtime_error("not an Orogen history index");
      if (j.at("version").get<int>() != 1)
        throw std::runtime_error("version " + std::to_string(j.at("version").get<int>()) + " (this build reads 1)");
      nextId = j.at("next_id").get<std::uint64_t>();
      std::set<std::uint64_t> ids;
      for (const nlohmann::json& je : j.at("entries")) {
        HistoryEntry e;
        e.id = je.at("id").get<std::uint64_t>();
        if (e.id == 0 || e.id >= nextId || !ids.insert(e.id).second)
          throw std::runtime_error("entry id " + std::to_string(e.id) + " is repeated or out of range");
        e.unixMilliseconds = je.at("time_ms").get<std::int64_t>();
        const std::string key = je.at("content_key").get<std::string>();
        char* end = nullptr;
        e.contentKey = std::strtoull(key.c_str(), &end, 16);
        if (key.size() != 16 || *end != '\0') throw std::runtime_error("bad content_key '" + key + "'");
        e.width = je.at("width").get<int>();
        e.height = je.at("height").get<int>();
        e.evalMilliseconds = je.at("eval_ms").get<double>();
        auto doc = io::readFileBytes(documentFile(folder, e.id), kMaxEntryFileBytes);
        if (!doc) throw std::runtime_error(doc.error().describe());
        e.documentText = std::move(*doc);
        auto thumb = readThumb(thumbFile(folder, e.id));
        if (!thumb) throw std::runtime_error(thumb.error().describe());
        e.thumbnail = std::move(*thumb);
        loaded.push_back(std::move(e));
      }
    } catch (const std::exception& ex) {
      reason = indexPath.string() + ": " + io::oneLine(ex.what());
    }
  }();
  if (reason.empty()) {
    entries_ = std::move(loaded);
    nextId_ = nextId;
    std::vector<std::uint64_t> dropped;
    enforceLimits(&dropped);  // the limits may be lower than when it was written
    if (!dropped.empty()) {
      queueIndexAndRemovals(dropped);
      startWriter();
    }
    return std::nullopt;
  }
  const fs::path aside = folder.string() + ".damaged-" + utcStamp();
  fs::rename(folder, aside, ec);
  if (ec) {
    folder_.clear();  // do not write over what could not be read
    return "History " + folder.string() + " could not be read (" + reason + ") nor moved aside (" + ec.message() +
           "): this session's history stays in memory";
  }
  return "History " + folder.string() + " could not be read (" + reason + "): moved to " + aside.filename().string() +
         ", starting an empty history";
}

Status TerrainHistory::moveTo(const fs::path& folder) {
  // Not waiting for the writer: its batches keep their folder (the old one).
  if (folder == folder_) return flush();
  (void)flush();
  if (writerFolder_ == folder || std::any_of(batches_.begin(), batches_.end(), [&](const WriteBatch& b) { return b.folder == folder; }))
    waitForWrites();  // Save As onto a folder with writes still queued for it
  unwritten_.clear();
  droppedOnDisk_.clear();
  folder_ = folder;
  if (folder.empty()) return {};
  // All entries to the new folder, on the writer too (a file and an fsync each: seconds for 100 entries).
  // Another project's history under that name is replaced, as its project file is (Save As over it). A write
  // error comes from the next flush().
  WriteBatch& b = batch();
  b.replaceFolder = true;
  for (const HistoryEntry& e : entries_) {
    HistoryEntry files;
    files.id = e.id;
    files.documentText = e.documentText;
    files.thumbnail = e.thumbnail;
    b.entries.push_back(std::move(files));
  }
  b.index = indexText();
  startWriter();
  return {};
}

// ---- ResultCache

void ResultCache::put(Item item) {
  std::size_t bytes = item.heightmap ? item.heightmap->sampleCount() * sizeof(float) : 0;
  if (item.water && item.water != item.heightmap) bytes += item.water->sampleCount() * sizeof(float);
  for (const auto& m : item.materialMasks)
    if (m && m != item.heightmap && m != item.water) bytes += m->sampleCount() * sizeof(float);
  item.bytes = bytes;
  if (auto it = index_.find(item.key); it != index_.end()) {
    bytes_ -= it->second->bytes;
    lru_.erase(it->second);
    index_.erase(it);
  }
  if (bytes > maxBytes_) return;
  lru_.push_front(std::move(item));
  index_[lru_.front().key] = lru_.begin();
  bytes_ += bytes;
  evict();
}

const ResultCache::Item* ResultCache::find(std::uint64_t key) {
  auto it = index_.find(key);
  if (it == index_.end()) return nullptr;
  lru_.splice(lru_.begin(), lru_, it->second);
  return &lru_.front();
}

const ResultCache::Item* ResultCache::findFor(std::uint64_t key, const Document& document, const std::string& baseDir,
                                              bool needsExtras) {
  auto it = index_.find(key);
  if (it == index_.end()) return nullptr;
  const Item& item = *it->second;
  if (needsExtras && !(item.extrasComplete && item.document && *item.document == document && item.baseDir == baseDir))
    return nullptr;
  return find(key);
}

void ResultCache::setMaxBytes(std::size_t maxBytes) {
  maxBytes_ = maxBytes;
  evict();
}

void ResultCache::clear() {
  lru_.clear();
  index_.clear();
  bytes_ = 0;
}

void ResultCache::evict() {
  while (bytes_ > maxBytes_ && !lru_.empty()) {
    bytes_ -= lru_.back().bytes;
    index_.erase(lru_.back().key);
    lru_.pop_back();
  }
}

}  // namespace orogen::ui
