// EditorModel's terrain history (ui/history.hpp, docs/history.md): recording what the editor showed, the
// result cache, viewing, restoring and exporting entries, and reading their saved heights on a worker.
// The rest of EditorModel is editor_model.cpp.
#include "ui/edit_commands.hpp"
#include "ui/editor_model.hpp"

namespace fs = std::filesystem;

namespace orogen::ui {

// ---- terrain history (ui/history.hpp, docs/history.md)

namespace {
std::int64_t unixMillisecondsNow() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}
// The outputs the editor asks for with the final terrain: the water ports, then the material layers' masks.
bool needsExtras(const Document& d) { return !d.waterSources().empty() || !materialMaskOutputs(d).empty(); }
}  // namespace

void EditorModel::flushHistory() {
  if (auto st = terrainHistory_.flush(); !st) setStatus("History not saved: " + st.error().describe(), true);
}

void EditorModel::applyHistorySettings() {
  HistoryLimits limits;
  limits.maxEntries = std::size_t(std::max(settings_.historyMaxEntries, 1));
  limits.maxDiskBytes = std::uint64_t(std::max(settings_.historyDiskMiB, 1)) << 20;
  terrainHistory_.setLimits(limits);
  resultCache_.setMaxBytes(std::size_t(std::max(settings_.historyCacheMiB, 0)) << 20);
}

void EditorModel::loadHistoryFor(const fs::path& projectPath) {
  stopViewingHistory();
  historyExport_.reset();
  if (heightsRead_) staleReads_.push_back(std::move(heightsRead_));  // the other project's: dropped when done
  notOnDiskKey_ = 0;
  const bool onDisk = !projectPath.empty() && options_.historyOnDisk;
  if (auto warning = terrainHistory_.load(onDisk ? TerrainHistory::folderFor(projectPath) : fs::path()))
    setStatus(*warning, true);
}

std::uint64_t EditorModel::nextSerial() {
  serialFloor_ = std::max({serialFloor_, terrain_.serial, viewTerrain_ ? viewTerrain_->serial : 0}) + 1;
  return serialFloor_;
}

std::optional<Document> EditorModel::historyDocument(const HistoryEntry& entry) {
  if (!codec_.parse) {
    setStatus("this build cannot read project files", true);
    return std::nullopt;
  }
  const fs::path name = (terrainHistory_.folder().empty() ? fs::path("history") : terrainHistory_.folder()) /
                        (std::to_string(entry.id) + ".xml");
  auto project = codec_.parse(entry.documentText, name.string());
  if (!project) {
    setStatus("History entry " + std::to_string(entry.id) + ": " + project.error().describe(), true);
    return std::nullopt;
  }
  Document d = std::move(project->document);
  d.baseDir = documentFolder();
  return d;
}

void EditorModel::recordTerrain(const RequestLayout& layout, bool hasShown, double evalMilliseconds) {
  const Document& doc = *layout.document;
  if (!terrain_.heightmap) return;
  if (!terrain_.fromCache) {
    auto key = documentContentKey(doc);
    if (!key) return;
    terrain_.historyKey = *key;
  }
  if (!terrain_.thumbnail) terrain_.thumbnail = std::make_shared<const Thumbnail>(historyThumbnail(layout));
  if (!terrain_.fromCache) {
    ResultCache::Item item;
    item.key = terrain_.historyKey;
    item.heightmap = terrain_.heightmap;
    item.stats = terrain_.stats;
    item.contentKey = terrain_.contentKey;
    item.evalMilliseconds = evalMilliseconds;
    item.extrasComplete = !hasShown;  // while a port is shown, the water and masks were not evaluated
    if (!hasShown) {
      item.water = terrain_.water;
      item.materialMasks = terrain_.materialMasks;
    }
    item.document = layout.document;
    item.baseDir = doc.baseDir;
    item.thumbnail = terrain_.thumbnail;
    resultCache_.put(std::move(item));
  }
  if (!codec_.toText) return;
  if (const HistoryEntry* newest = terrainHistory_.newest(); newest && newest->contentKey == terrain_.historyKey) return;
  HistoryEntry e;
  e.unixMilliseconds = unixMillisecondsNow();
  e.contentKey = terrain_.historyKey;
  e.width = terrain_.heightmap->width();
  e.height = terrain_.heightmap->height();
  e.evalMilliseconds = evalMilliseconds;
  e.thumbnail = *terrain_.thumbnail;
  e.documentText = codec_.toText(doc, nullptr);
  e.heights = terrain_.heightmap;
  e.heightStats = terrain_.stats;
  std::optional<Error> error;
  (void)terrainHistory_.record(std::move(e), &error);
  if (error) setStatus("History not saved: " + error->describe(), true);
}

// The thumbnail of a terrain that came without one (TerrainResult::thumbnail): for one from the cache or the
// disk, the thumbnail of the history entry of that key; only when there is none (an entry dropped by the caps
// whose heights are still cached without a thumbnail, or thumbnails turned off) is it made here (about 1 ms at
// 1025², 16 ms at 4097²).
Thumbnail EditorModel::historyThumbnail(const RequestLayout&) const {
  for (const HistoryEntry& e : terrainHistory_.entries())
    if (e.contentKey == terrain_.historyKey && e.thumbnail.width > 0) return e.thumbnail;
  return makeThumbnail(*terrain_.heightmap, kHistoryThumbnailSize);
}

void EditorModel::startHeightsRead(std::uint64_t key, std::uint64_t entry, const Document& document, std::uint64_t revision) {
  if (heightsRead_) staleReads_.push_back(std::move(heightsRead_));  // not waited for: reaped when done
  auto r = std::make_unique<HeightsRead>();
  r->key = key;
  r->entry = entry;
  r->revision = revision;
  r->document = std::make_shared<const Document>(document);
  r->result = std::make_shared<Result<std::optional<io::CachedResult>>>(std::optional<io::CachedResult>{});
  (void)r->task.start("Reading history heights",
                      [dir = terrainHistory_.heightsFolder(), key, out = r->result, hook = options_.heightsReadHook](RowRunner&) {
                        if (hook) hook();
                        *out = TerrainHistory::readSavedHeights(dir, key);  // the read and its checksum, here
                        return Status{};
                      },
                      1);
  heightsRead_ = std::move(r);
}

bool EditorModel::pollHeightsRead() {
  std::erase_if(staleReads_, [](const std::unique_ptr<HeightsRead>& r) { return !r->task.state().busy; });
  if (!heightsRead_ || !heightsRead_->task.takeFinished()) return false;
  std::unique_ptr<HeightsRead> r = std::move(heightsRead_);
  r->task.wait();  // finished: reaps its thread
  Result<std::optional<io::CachedResult>>& saved = *r->result;
  const bool forDocument = r->entry == 0;
  if (saved && *saved) {
    ResultCache::Item item;
    item.key = r->key;
    item.heightmap = std::make_shared<const Heightmap>(std::move((*saved)->heightmap));
    item.stats = (*saved)->stats;
    if (auto ck = contentKey(*r->document)) item.contentKey = *ck;
    item.document = r->document;
    item.baseDir = r->document->baseDir;
    for (const HistoryEntry& e : terrainHistory_.entries())
      if (e.contentKey == r->key && e.thumbnail.width > 0) item.thumbnail = std::make_shared<const Thumbnail>(e.thumbnail);
    resultCache_.put(std::move(item));
  } else {
    if (!saved) setStatus("History: " + saved.error().describe() + "; evaluating it again", true);
    notOnDiskKey_ = r->key;
  }
  const ResultCache::Item* item = resultCache_.find(r->key);
  if (forDocument) {
    // Still the document's terrain to show: from the cache now, or evaluated (the next submission).
    if (history_.revision() == r->revision) evaluateAgain();
    return false;
  }
  if (viewedEntry_ != r->entry) return false;  // no longer viewed: the heights stay in the cache
  if (item) {
    showHistoryItem(*item, *r->document);
    return true;
  }
  if (const HistoryEntry* e = terrainHistory_.find(r->entry)) evaluateHistoryEntry(*e, *r->document);
  return false;
}

EditorModel::CacheLookup EditorModel::showFromResultCache(const Document& snapshot, std::uint64_t revision) {
  auto key = documentContentKey(snapshot);
  if (!key) return CacheLookup::Missing;
  const bool extras = needsExtras(snapshot);
  const ResultCache::Item* item = resultCache_.findFor(*key, snapshot, snapshot.baseDir, extras);
  if (!item && !extras && *key != notOnDiskKey_ && terrainHistory_.mayHaveHeights(*key)) {
    // Saved beside the project: read on a worker (64 MiB and its checksum at 4097²), shown when it is done.
    scheduler_.cancelAll();  // what the worker does is for an older document
    staleTicket_ = lastTicket_;
    requestLayout_.clear();
    startHeightsRead(*key, 0, snapshot, revision);
    return CacheLookup::Reading;
  }
  if (!item) return CacheLookup::Missing;
  // What the worker still does or holds is for older documents: drop it.
  scheduler_.cancelAll();
  staleTicket_ = lastTicket_;
  requestLayout_.clear();
  terrain_.serial = nextSerial();
  terrain_.revision = revision;
  terrain_.quality = EvalQuality::Full;
  terrain_.heightmap = item->heightmap;
  terrain_.shown = item->heightmap;
  terrain_.shownOutput = {};
  terrain_.water = extras ? item->water : nullptr;
  terrain_.materials = snapshot.materials;
  terrain_.materialMasks = extras ? item->materialMasks
                                  : std::vector<std::shared_ptr<const Heightmap>>(snapshot.materials.size());
  terrain_.terrainSettings = snapshot.terrain;
  terrain_.stats = item->stats;
  terrain_.timings.clear();
  terrain_.thumbnail = item->thumbnail;
  terrain_.evalMilliseconds = 0.0;
  terrain_.requested = lastEdit_;
  terrain_.historyKey = *key;
  terrain_.contentKey = item->contentKey;
  terrain_.fromCache = true;
  if (statusIsError_ && status_.starts_with("Evaluation failed")) setStatus("");
  evalError_.reset();
  // On screen now: recorded as a terrain the editor showed (unless it is the newest entry already).
  RequestLayout layout;
  layout.document = std::make_shared<const Document>(snapshot);
  recordTerrain(layout, false, item->evalMilliseconds);
  return CacheLookup::Shown;
}

void EditorModel::showHistoryItem(const ResultCache::Item& item, const Document& document) {
  TerrainResult t;
  t.serial = nextSerial();
  t.revision = ~std::uint64_t(0);  // no revision of the document
  t.quality = EvalQuality::Full;
  t.heightmap = item.heightmap;
  t.shown = item.heightmap;
  const bool extras = item.extrasComplete && needsExtras(document);
  t.water = extras ? item.water : nullptr;
  t.materials = document.materials;
  t.materialMasks = extras ? item.materialMasks : std::vector<std::shared_ptr<const Heightmap>>(document.materials.size());
  t.terrainSettings = document.terrain;
  t.stats = item.stats;
  t.thumbnail = item.thumbnail;
  t.requested = viewRequested_;
  t.historyKey = item.key;
  t.contentKey = item.contentKey;
  t.fromCache = true;
  viewTerrain_ = std::move(t);
  serialFloor_ = viewTerrain_->serial;
}

void EditorModel::evaluateHistoryEntry(const HistoryEntry& entry, const Document& document) {
  std::vector<PortRef> outputs = document.waterSources();
  const std::size_t water = outputs.size();
  for (PortRef& mask : materialMaskOutputs(document)) outputs.push_back(std::move(mask));
  auto evaluated = std::make_shared<const Document>(document);
  const std::uint64_t ticket = scheduler_.submit(document, ~std::uint64_t(0), EvalQuality::Full, EvalClock::now(),
                                                 std::move(outputs));
  lastTicket_ = ticket;
  requestLayout_[ticket] = {false, water, std::move(evaluated)};
  historyTicket_ = ticket;
  historyTicketEntry_ = entry.id;
  // That submit cancelled the document's own evaluation if one ran: it is asked for again afterwards.
  if (!terrainUpToDate()) evaluateAgain();  // submitted again afterwards
}

bool EditorModel::takeHistoryResult(EvalOutput& out) {
  if (out.ticket <= staleTicket_) return true;  // superseded by a cached terrain
  if (historyTicket_ == 0 || out.ticket != historyTicket_) return false;
  const std::uint64_t id = historyTicketEntry_;
  historyTicket_ = historyTicketEntry_ = 0;
  const auto found = requestLayout_.find(out.ticket);
  const RequestLayout layout = found != requestLayout_.end() ? found->second : RequestLayout{};
  requestLayout_.erase(requestLayout_.begin(), requestLayout_.upper_bound(out.ticket));
  if (!out.result.ok() || !layout.document) {
    setStatus("History entry " + std::to_string(id) + ": evaluation failed: " + out.result.error().describe(), true);
    historyExport_.reset();
    return true;
  }
  EvalResult& r = out.result.value();
  const HistoryEntry* entry = terrainHistory_.find(id);
  auto key = documentContentKey(*layout.document);
  ResultCache::Item item;
  item.key = key ? *key : (entry ? entry->contentKey : 0);
  item.heightmap = r.heightmap;
  item.stats = r.stats;
  item.contentKey = r.contentKey;
  item.evalMilliseconds = out.evalMilliseconds;
  item.extrasComplete = true;
  const std::size_t water = std::min(layout.waterPorts, r.outputs.size());
  item.water = waterSurface(std::span(r.outputs).subspan(0, water));
  item.materialMasks.assign(layout.document->materials.size(), nullptr);
  const std::vector<const Heightmap*> masks = layerMasks(*layout.document, r.outputs, water);
  for (std::size_t l = 0; l < masks.size() && l < item.materialMasks.size(); ++l)
    for (const auto& o : r.outputs)
      if (o.get() == masks[l]) item.materialMasks[l] = o;
  item.document = layout.document;
  item.baseDir = layout.document->baseDir;
  item.thumbnail = out.finalThumbnail;
  if (viewedEntry_ == id) showHistoryItem(item, *layout.document);
  std::shared_ptr<const Heightmap> map = item.heightmap;
  resultCache_.put(std::move(item));
  if (historyExport_ && historyExport_->id == id) {
    const HistoryExport ex = *historyExport_;
    historyExport_.reset();
    if (auto st = startExportOf(map, ex.path, ex.options); !st) setStatus("Export failed: " + st.error().describe(), true);
  }
  return true;
}

Status EditorModel::viewHistoryEntry(std::uint64_t id) {
  const HistoryEntry* entry = terrainHistory_.find(id);
  if (!entry) return Error("no history entry " + std::to_string(id));
  std::optional<Document> doc = historyDocument(*entry);
  if (!doc) return Error(status_);
  viewedEntry_ = id;
  historyViewRevision_ = history_.revision();
  viewRequested_ = EvalClock::now();
  if (const ResultCache::Item* item = resultCache_.findFor(entry->contentKey, *doc, doc->baseDir, needsExtras(*doc))) {
    if (historyTicket_ && historyTicketEntry_ != id) {  // an older pick still evaluating: not needed now
      scheduler_.cancelAll();
      staleTicket_ = std::max(staleTicket_, historyTicket_);
      historyTicket_ = historyTicketEntry_ = 0;
      if (!terrainUpToDate()) evaluateAgain();  // submitted again afterwards
    }
    showHistoryItem(*item, *doc);
    return {};
  }
  if (historyTicket_ && historyTicketEntry_ == id) return {};  // already on its way
  if (heightsRead_ && heightsRead_->entry == id) return {};    // its heights are being read
  if (!needsExtras(*doc) && entry->contentKey != notOnDiskKey_ && terrainHistory_.mayHaveHeights(entry->contentKey)) {
    startHeightsRead(entry->contentKey, id, *doc, 0);  // shown by update() when read (historyLoading())
    return {};
  }
  evaluateHistoryEntry(*entry, *doc);
  return {};
}

void EditorModel::stopViewingHistory() {
  if (!viewedEntry_ && !viewTerrain_) return;
  viewedEntry_ = 0;
  if (historyTicket_ && !historyExport_) {  // its evaluation is no longer wanted
    scheduler_.cancelAll();
    staleTicket_ = std::max(staleTicket_, historyTicket_);
    historyTicket_ = historyTicketEntry_ = 0;
    if (!terrainUpToDate()) evaluateAgain();  // submitted again afterwards
  }
  if (viewTerrain_) {
    viewTerrain_.reset();
    terrain_.serial = nextSerial();  // the viewport takes the document's terrain again
    terrain_.requested = EvalClock::now();
  }
}

Status EditorModel::restoreHistoryEntry(std::uint64_t id) {
  const HistoryEntry* entry = terrainHistory_.find(id);
  if (!entry) return Error("no history entry " + std::to_string(id));
  std::optional<Document> doc = historyDocument(*entry);
  if (!doc) return Error(status_);
  if (*doc == document()) {
    stopViewingHistory();
    setStatus("History entry " + std::to_string(id) + " is the current document");
    return {};
  }
  OROGEN_TRY(execute(cmd::replaceDocument(std::move(*doc), "Restore history entry " + std::to_string(id))));
  stopViewingHistory();
  setStatus("Restored history entry " + std::to_string(id) + " (Undo goes back)");
  return {};
}

Status EditorModel::exportHistoryEntry(std::uint64_t id, const fs::path& path, const io::HeightExportOptions& options) {
  const HistoryEntry* entry = terrainHistory_.find(id);
  if (!entry) return Error("no history entry " + std::to_string(id));
  if (const ResultCache::Item* item = resultCache_.find(entry->contentKey)) return startExportOf(item->heightmap, path, options);
  if (export_.state().busy) return Error("an export is still running (" + export_.state().label + ")");
  if (auto f = io::exportFormatFor(path); !f) return std::move(f).error();
  std::optional<Document> doc = historyDocument(*entry);
  if (!doc) return Error(status_);
  historyExport_ = HistoryExport{id, path, options};
  if (!(historyTicket_ && historyTicketEntry_ == id)) evaluateHistoryEntry(*entry, *doc);
  setStatus("Evaluating history entry " + std::to_string(id) + " to export it...");
  return {};
}

Status EditorModel::clearHistory() {
  stopViewingHistory();
  historyExport_.reset();
  OROGEN_TRY(terrainHistory_.clear());
  setStatus("History cleared");
  return {};
}

}  // namespace orogen::ui
