#include "ui/history.hpp"

#include <algorithm>
#include <atomic>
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
  if (!dropped.empty() && !folder_.empty() && writeIndex().ok())
    for (std::uint64_t id : dropped) removeFiles(id);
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

Status TerrainHistory::writeEntry(const HistoryEntry& e) {
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) return Error("cannot create the history folder '" + folder_.string() + "': " + ec.message());
  OROGEN_TRY(io::writeFileAtomically(documentFile(folder_, e.id), [&](std::ostream& out) -> Status {
    out << e.documentText;
    return {};
  }));
  return writeThumb(thumbFile(folder_, e.id), e.thumbnail);
}

Status TerrainHistory::writeIndex() const {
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
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) return Error("cannot create the history folder '" + folder_.string() + "': " + ec.message());
  return io::writeFileAtomically(folder_ / kIndexName, [&](std::ostream& out) -> Status {
    out << j.dump(1) << "\n";
    return {};
  });
}

void TerrainHistory::removeFiles(std::uint64_t id) const {
  std::error_code ec;
  fs::remove(documentFile(folder_, id), ec);
  fs::remove(thumbFile(folder_, id), ec);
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

namespace {

// Writes the heights and then keeps only `keep` (the newest entries' keys) within `budget` bytes.
// Stops between files once `stop` is set (clear()).
template <class Pending>
Status writeHeights(const fs::path& dir, const std::vector<Pending>& pending, const std::set<std::uint64_t>& keep,
                    std::uint64_t budget, std::uint64_t newest, const std::atomic<bool>& stop) {
  for (const Pending& p : pending) {
    if (stop) return {};
    OROGEN_TRY(io::writeCachedResult(dir, p.key, *p.heights, p.stats));
  }
  if (stop) return {};
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir, ec)) {
    const std::string name = f.path().filename().string();
    char* end = nullptr;
    const std::uint64_t key = std::strtoull(name.c_str(), &end, 16);
    if (f.path().extension() == ".orc" && std::string(end) == ".orc" && keep.count(key)) continue;
    fs::remove(f.path(), ec);
  }
  (void)io::trimResultCache(dir, budget, newest);
  return {};
}

}  // namespace

void TerrainHistory::reapWriter(bool wait) {
  if (!heightsWriter_.valid()) return;
  if (!wait && heightsWriter_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  if (Status st = heightsWriter_.get(); !st) writeError_ = std::move(st.error());
}

void TerrainHistory::waitForWrites() {
  reapWriter(true);
  if (queuedHeights_.empty()) return;
  startHeightsWriter();
  reapWriter(true);
}

bool TerrainHistory::mayHaveHeights(std::uint64_t key) const {
  if (folder_.empty()) return false;
  for (std::size_t i = entries_.size(), n = 0; i > 0 && n < kHeightsKept; --i, ++n)
    if (entries_[i - 1].contentKey == key) return true;
  return false;
}

void TerrainHistory::startHeightsWriter() {
  if (heightsWriter_.valid() || queuedHeights_.empty()) return;
  std::vector<PendingHeights> pending = std::move(queuedHeights_);
  queuedHeights_.clear();
  if (folder_.empty() || entries_.empty()) return;
  // Only the newest kHeightsKept entries' heights, and only what fits beside the entries in the disk cap.
  std::set<std::uint64_t> keep;
  for (std::size_t i = entries_.size(); i > 0 && keep.size() < kHeightsKept; --i) keep.insert(entries_[i - 1].contentKey);
  std::erase_if(pending, [&](const PendingHeights& p) { return !keep.count(p.key); });  // older meanwhile
  const std::uint64_t used = diskBytes();
  const std::uint64_t budget = used < limits_.maxDiskBytes ? limits_.maxDiskBytes - used : 0;
  writerStop_ = std::make_shared<std::atomic<bool>>(false);
  heightsWriter_ = std::async(std::launch::async, [dir = folder_ / "heights", pending = std::move(pending),
                                                   keep = std::move(keep), budget, newest = entries_.back().contentKey,
                                                   hook = writerHook_, stop = writerStop_] {
    if (hook) hook();
    return writeHeights(dir, pending, keep, budget, newest, *stop);
  });
}

Status TerrainHistory::flush() {
  reapWriter(false);  // never waits: a running writer takes the queue when it is done
  if (writeError_) {
    Error e = std::move(*writeError_);
    writeError_.reset();
    return e;
  }
  if (folder_.empty()) return {};
  if (!unwritten_.empty() || !droppedOnDisk_.empty()) {
    const std::vector<std::uint64_t> ids = std::move(unwritten_);
    unwritten_.clear();
    for (std::uint64_t id : ids)
      for (HistoryEntry& e : entries_)
        if (e.id == id) {  // not dropped by the caps meanwhile
          OROGEN_TRY(writeEntry(e));
          if (e.heights && entries_.size() - std::size_t(&e - entries_.data()) <= kHeightsKept) {
            std::erase_if(queuedHeights_, [&](const PendingHeights& p) { return p.key == e.contentKey; });
            queuedHeights_.push_back({e.contentKey, std::move(e.heights), e.heightStats});
          }
          e.heights.reset();
        }
    OROGEN_TRY(writeIndex());
    for (std::uint64_t d : droppedOnDisk_) removeFiles(d);
    droppedOnDisk_.clear();
  }
  startHeightsWriter();  // unless the previous one still runs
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
  // Not waited for: the running writer stops after its current file (which the next writer's trim removes).
  queuedHeights_.clear();
  if (writerStop_) *writerStop_ = true;
  const std::vector<HistoryEntry> old = std::move(entries_);
  entries_.clear();
  unwritten_.clear();
  for (std::uint64_t d : droppedOnDisk_) removeFiles(d);
  droppedOnDisk_.clear();
  if (folder_.empty()) return {};
  OROGEN_TRY(writeIndex());
  for (const HistoryEntry& e : old) removeFiles(e.id);
  std::error_code ec;
  fs::remove_all(folder_ / "heights", ec);
  return {};
}

std::optional<std::string> TerrainHistory::load(const fs::path& folder) {
  (void)flush();  // what the previous folder still waits for (its heights writer goes on alone)
  queuedHeights_.clear();  // heights the running writer had no time for yet: evaluated again if asked for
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
    if (!dropped.empty() && writeIndex().ok())
      for (std::uint64_t id : dropped) removeFiles(id);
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
  // Not waiting for the heights writer: it writes into the old folder (its queue goes to the new one).
  if (folder == folder_) return flush();
  (void)flush();
  unwritten_.clear();
  droppedOnDisk_.clear();
  folder_ = folder;
  if (folder.empty()) return {};
  std::error_code ec;
  // Another project's history under that name is replaced, as its project file is (Save As over it).
  if (fs::exists(folder, ec)) fs::remove_all(folder, ec);
  for (const HistoryEntry& e : entries_)
    if (auto st = writeEntry(e); !st) {
      folder_.clear();
      return st;
    }
  if (auto st = writeIndex(); !st) {
    folder_.clear();
    return st;
  }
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
