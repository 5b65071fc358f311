#include "ui/editor_model.hpp"

#include "ui/edit_commands.hpp"

namespace fs = std::filesystem;

namespace orogen::ui {

EditorModel::EditorModel(ProjectCodec codec, Options options)
    : codec_(std::move(codec)),
      options_(std::move(options)),
      autosave_(options_.autosaveQuiet),
      scheduler_([o = options_.eval]() mutable {
        o.finalThumbnailSize = kHistoryThumbnailSize;  // the history entries' thumbnails, made on the worker
        return o;
      }()) {
  if (!options_.configDir.empty()) {
    settings_ = EditorSettings::load(options_.configDir / "editor.ini");
    recovery_.emplace(options_.configDir);
    recoveryUndecided_ = recovery_->exists();
  }
  applyHistorySettings();
  terrainHistory_.setDeferredWrites(true);  // written by autosave() at the end of the frame (flushHistory())
  if (options_.historyWriteHook) terrainHistory_.setWriterHookForTesting(options_.historyWriteHook);
}

EditorModel::~EditorModel() {
  scheduler_.cancelAll();
  flushHistory();
  waitForRecoveryWrites();
}

void EditorModel::setStatus(std::string message, bool isError) {
  status_ = std::move(message);
  statusIsError_ = isError;
}

Status EditorModel::execute(const EditCommand& command) {
  auto st = history_.execute(command);
  if (!st) {
    setStatus(command.description + ": " + st.error().describe(), true);
    return st;
  }
  lastEdit_ = EvalClock::now();
  fixSelection();
  return {};
}

void EditorModel::applyQueued() {
  // Actions and commands may queue more; take the lists first.
  auto commands = std::move(queued_);
  queued_.clear();
  auto actions = std::move(queuedActions_);
  queuedActions_.clear();
  for (const EditCommand& c : commands) (void)execute(c);
  for (auto& a : actions) a();
}

bool EditorModel::undo() {
  const std::string what = history_.undoDescription();
  if (!history_.undo()) return false;
  lastEdit_ = EvalClock::now();
  fixSelection();
  setStatus("Undid " + what);
  return true;
}

bool EditorModel::redo() {
  const std::string what = history_.redoDescription();
  if (!history_.redo()) return false;
  lastEdit_ = EvalClock::now();
  fixSelection();
  setStatus("Redid " + what);
  return true;
}

void EditorModel::endInteraction() {
  history_.closeMerge();
  interacting_ = false;
  lastEdit_ = EvalClock::now();
}

void EditorModel::fixSelection() {
  if (!selected_.empty() && document().findNode(selected_)) return;
  selected_ = document().nodes.empty() ? std::string() : document().nodes.back().id;
}

Status EditorModel::addNode(std::string_view type) {
  auto node = document().makeNode(type);
  if (!node) return std::move(node).error();
  const int sel = document().indexOf(selected_);
  const std::string id = node->id;
  OROGEN_TRY(execute(cmd::insertNode(std::move(node).value(), sel < 0 ? -1 : sel + 1)));
  selected_ = id;
  return {};
}

Status EditorModel::removeSelected() {
  if (!selectedNode()) return Error("no node selected");
  const int i = document().indexOf(selected_);
  OROGEN_TRY(execute(cmd::removeNode(selected_)));
  const auto& nodes = document().nodes;
  if (!nodes.empty()) selected_ = nodes[std::size_t(std::min<int>(std::max(i - 1, 0), int(nodes.size()) - 1))].id;
  return {};
}

Status EditorModel::duplicateSelected() {
  if (!selectedNode()) return Error("no node selected");
  const std::string newId = document().uniqueId(selectedNode()->typeName());
  OROGEN_TRY(execute(cmd::duplicateNode(selected_, newId)));
  selected_ = newId;
  return {};
}

void EditorModel::setView(const ViewSettings& view, bool marksModified) {
  ViewSettings v = view;
  clampView(v);  // within the view table's ranges: what is saved always loads again
  if (v == view_) return;
  view_ = v;
  if (marksModified) {
    viewModified_ = true;
    ++viewRevision_;
  }
}

std::string EditorModel::windowTitle() const {
  const std::string name = projectPath_.empty() ? "untitled" : projectPath_.filename().string();
  return name + (dirty() ? "*" : "") + " - Orogen";
}

void EditorModel::newDocument(Document document, std::optional<ViewSettings> view) {
  history_.reset(std::move(document));
  view_ = view.value_or(ViewSettings{});
  viewModified_ = false;
  projectPath_.clear();
  selected_.clear();
  fixSelection();
  lastEdit_ = EvalClock::now();
  loadHistoryFor({});
}

Status EditorModel::open(const fs::path& path) {
  if (!codec_.load) return Error("this build cannot read project files");
  auto project = codec_.load(path);
  if (!project) {
    setStatus("Open failed: " + project.error().describe(), true);
    return std::move(project).error();
  }
  newDocument(std::move(project->document), project->view);
  projectPath_ = path;
  settings_.addRecent(path);
  setStatus("Opened " + path.string());
  loadHistoryFor(path);  // after the status: its one warning, if any, replaces it
  return {};
}

Status EditorModel::save() {
  if (projectPath_.empty()) return Error::usage("the project has no file name yet: use Save As");
  return saveAs(projectPath_);
}

Status EditorModel::saveAs(const fs::path& path) {
  if (!codec_.save) return Error("this build cannot write project files");
  if (auto st = codec_.save(path, document(), &view_); !st) {
    setStatus("Save failed: " + st.error().describe(), true);
    return st;
  }
  history_.markSaved();
  viewModified_ = false;
  if (auto st = terrainHistory_.moveTo(options_.historyOnDisk ? TerrainHistory::folderFor(path) : fs::path()); !st)
    setStatus("History not saved: " + st.error().describe(), true);
  projectPath_ = path;
  settings_.addRecent(path);
  if (recovery_) runRecoveryOp([r = *recovery_] { r.discard(); return Status{}; });
  recoveryWritten_ = false;
  setStatus("Saved " + path.string());
  return {};
}

Status EditorModel::saveSettings() const {
  if (options_.configDir.empty()) return {};
  return settings_.save(options_.configDir / "editor.ini");
}

bool EditorModel::recoveryAvailable() const { return recovery_ && recovery_->exists(); }

Status EditorModel::restoreRecovery() {
  if (!recovery_) return Error("no recovery file");
  if (!codec_.parse) return Error("this build cannot read project files");
  auto contents = recovery_->read();
  if (!contents) return std::move(contents).error();
  auto project = codec_.parse(contents->text, recovery_->projectFile().string());
  if (!project) return std::move(project).error();
  history_.reset(std::move(project->document), /*markClean=*/false);
  view_ = project->view.value_or(ViewSettings{});
  viewModified_ = false;
  projectPath_ = contents->originalPath;
  loadHistoryFor(projectPath_);
  selected_.clear();
  fixSelection();
  lastEdit_ = EvalClock::now();
  recoveryUndecided_ = false;
  recoveryWritten_ = true;  // it now holds this session's unsaved work
  setStatus("Restored unsaved work from the recovery file");
  return {};
}

void EditorModel::discardRecovery() {
  if (recovery_) runRecoveryOp([r = *recovery_] { r.discard(); return Status{}; });
  recoveryUndecided_ = false;
}

// The recovery file's writes and removals, in order, on recoveryWriter_'s thread: one at a time; what comes
// while one runs waits in recoveryNext_, replaced by anything newer (only the last state matters).
void EditorModel::runRecoveryOp(std::function<Status()> op) {
  pollRecoveryWriter();
  if (recoveryWriter_.state().busy) {
    recoveryNext_ = std::move(op);
    return;
  }
  (void)recoveryWriter_.start("Autosave", [op = std::move(op), hook = options_.recoveryWriteHook](RowRunner&) {
    if (hook) hook();
    return op();
  }, 1);
}

void EditorModel::pollRecoveryWriter() {
  if (std::optional<Status> st = recoveryWriter_.takeFinished(); st && !*st)
    setStatus("Autosave failed: " + st->error().describe(), true);
  if (recoveryNext_ && !recoveryWriter_.state().busy) {
    std::function<Status()> next = std::move(recoveryNext_);
    recoveryNext_ = nullptr;
    runRecoveryOp(std::move(next));
  }
}

void EditorModel::waitForRecoveryWrites() {
  while (true) {
    recoveryWriter_.wait();
    pollRecoveryWriter();
    if (!recoveryNext_ && !recoveryWriter_.state().busy) return;
  }
}

bool EditorModel::autosave(EvalClock::time_point now) {
  flushHistory();  // does not wait for the previous heights write
  pollRecoveryWriter();
  if (!recovery_ || !codec_.toText || recoveryUndecided_) return false;
  if (!dirty()) {
    if (recoveryWritten_) {
      runRecoveryOp([r = *recovery_] { r.discard(); return Status{}; });
      recoveryWritten_ = false;
    }
    return false;
  }
  if (!autosave_.update(history_.revision() + viewRevision_, dirty(), now)) return false;  // unchanged, or not quiet yet
  // The text here (a few kB of XML), the file on the writer thread.
  runRecoveryOp([r = *recovery_, text = codec_.toText(document(), &view_), path = projectPath_.string()] {
    return r.write(text, path);
  });
  recoveryWritten_ = true;
  return true;
}

void EditorModel::shutdown() {
  scheduler_.cancelAll();
  flushHistory();
  export_.wait();  // a running export finishes: the user asked for that file
  waitForRecoveryWrites();
  if (recovery_ && !recoveryUndecided_) recovery_->discard();  // an unanswered restore offer stays
  (void)saveSettings();
}

// A 0..1 port shown in the 3D view: as a low relief (kShownMaskRelief of the maximum height at 1), so the slope
// shading draws its pattern (a river network, scree fans) instead of 1 = a wall of the full maximum height.
// One pass over the map when a result arrives (about 1 ms at 1025²).
std::shared_ptr<const Heightmap> EditorModel::maskRelief(const Heightmap& mask) {
  auto out = std::make_shared<Heightmap>(mask);
  for (float& v : out->data()) v *= kShownMaskRelief;
  return out;
}

bool EditorModel::update() {
  if (viewedEntry_ && history_.revision() != historyViewRevision_) stopViewingHistory();  // an edit: back to the document
  // A history entry shown or left since the last call (viewHistoryEntry(), stopViewingHistory()).
  bool changed = terrain().serial != reportedSerial_;
  if (pollHeightsRead()) changed = true;
  std::optional<EvalOutput> out = scheduler_.takeResult();
  if (out && takeHistoryResult(*out)) {
    out.reset();
    changed = true;
  }
  if (out) {
    if (out->result.ok()) {
      EvalResult& r = out->result.value();
      terrain_.serial += 1;
      terrain_.revision = out->revision == evaluatedRevision_ ? submittedRevision_ : out->revision;
      terrain_.quality = out->quality;
      terrain_.heightmap = std::move(r.heightmap);
      const auto found = requestLayout_.find(out->ticket);
      const RequestLayout layout = found != requestLayout_.end() ? found->second : RequestLayout{};
      requestLayout_.erase(requestLayout_.begin(), requestLayout_.upper_bound(out->ticket));
      const bool hasShown = layout.shown;
      const std::size_t firstWater = hasShown ? 1 : 0;
      const std::size_t waterPorts = std::min(layout.waterPorts, r.outputs.size() - std::min(firstWater, r.outputs.size()));
      terrain_.shownOutput = hasShown ? out->outputs.front() : PortRef{};
      terrain_.shown = hasShown ? r.outputs.front() : terrain_.heightmap;
      terrain_.water = waterSurface(std::span(r.outputs).subspan(std::min(firstWater, r.outputs.size()), waterPorts));
      terrain_.materials = layout.document ? layout.document->materials : std::vector<MaterialLayer>{};
      if (layout.document) terrain_.terrainSettings = layout.document->terrain;
      terrain_.materialMasks.assign(terrain_.materials.size(), nullptr);
      if (layout.document && !hasShown) {
        const std::vector<const Heightmap*> masks = layerMasks(*layout.document, r.outputs, firstWater + waterPorts);
        for (std::size_t l = 0; l < masks.size(); ++l)
          for (const auto& o : r.outputs)
            if (o.get() == masks[l]) terrain_.materialMasks[l] = o;
      }
      if (!terrain_.shownOutput.port.empty()) terrain_.shown = maskRelief(*terrain_.shown);
      terrain_.stats = r.stats;
      terrain_.contentKey = r.contentKey;
      if (out->quality == EvalQuality::Full && layout.document) {
        terrain_.thumbnails.clear();
        for (std::size_t i = 0; i < r.thumbnails.size() && i < layout.document->nodes.size(); ++i)
          if (r.thumbnails[i]) terrain_.thumbnails[layout.document->nodes[i].id] = r.thumbnails[i];
      }
      terrain_.timings = std::move(r.timings);
      if (out->quality == EvalQuality::Full) terrain_.thumbnail = out->finalThumbnail;
      terrain_.evalMilliseconds = out->evalMilliseconds;
      terrain_.requested = out->requested;
      terrain_.fromCache = false;
      changed = true;
      if (statusIsError_ && status_.starts_with("Evaluation failed")) setStatus("");
      evalError_.reset();
      if (out->quality == EvalQuality::Full && layout.document) recordTerrain(layout, hasShown, out->evalMilliseconds);
    } else {
      // Shown on the status line, in the viewport and on the node in the stack; the last good terrain stays.
      evalError_ = EvalFailure{out->revision == evaluatedRevision_ ? submittedRevision_ : out->revision, out->quality,
                               submittedBaseDir_, out->result.error()};
      setStatus("Evaluation failed: " + out->result.error().describe(), true);
      changed = true;
    }
  }
  if (!shownOutput_.empty()) {
    const Node* n = document().findNode(shownOutput_.node);
    if (!n || !n->enabled || n->type->outputIndex(shownOutput_.port) < 0) {
      setStatus("Showing the final terrain: " + shownOutput_.text() + " is no longer there");
      shownOutput_ = {};
    }
  }
  const std::uint64_t rev = history_.revision();
  const EvalQuality quality = interacting_ ? EvalQuality::Preview : EvalQuality::Full;
  const std::string baseDir = documentFolder();
  // A move on the graph canvas or a rename changes the document, not its terrain: the submitted evaluation
  // stands for the new revision too.
  if (rev != submittedRevision_ && submittedDocument_ && baseDir == submittedBaseDir_ && shownOutput_ == submittedOutput_ &&
      !(quality == EvalQuality::Full && submittedQuality_ == EvalQuality::Preview) &&
      document().evaluatesLike(*submittedDocument_)) {
    if (terrain_.revision == submittedRevision_) terrain_.revision = rev;
    if (evalError_ && evalError_->revision == submittedRevision_) evalError_->revision = rev;
    submittedRevision_ = rev;
  }
  if (historyTicket_ == 0 &&  // a history entry's evaluation runs first (ui/history.hpp)
      (rev != submittedRevision_ || baseDir != submittedBaseDir_ || shownOutput_ != submittedOutput_ ||
       (quality == EvalQuality::Full && submittedQuality_ == EvalQuality::Preview))) {
    Document snapshot = document();
    snapshot.baseDir = baseDir;  // image paths resolve against the project's folder, as in `orogen generate`
    // What this revision's terrain comes from (a job, or the result cache), for the checks above.
    const auto markSubmitted = [&](std::shared_ptr<const Document> evaluated) {
      submittedDocument_ = std::move(evaluated);
      evaluatedRevision_ = rev;
      submittedRevision_ = rev;
      submittedQuality_ = quality;
      submittedBaseDir_ = baseDir;
      submittedOutput_ = shownOutput_;
      cancelled_ = false;
    };
    if (quality == EvalQuality::Full && shownOutput_.empty()) {
      const CacheLookup found = showFromResultCache(snapshot, rev);
      if (found != CacheLookup::Missing) {  // on screen, or its saved heights on their way (pollHeightsRead)
        markSubmitted(std::make_shared<const Document>(snapshot));
        reportedSerial_ = terrain().serial;
        return found == CacheLookup::Shown || changed;
      }
    }
    std::vector<PortRef> outputs;
    if (!shownOutput_.empty()) outputs.push_back(shownOutput_);
    const std::vector<PortRef> water = shownOutput_.empty() ? snapshot.waterSources() : std::vector<PortRef>{};
    outputs.insert(outputs.end(), water.begin(), water.end());
    // The material layers' masks, after the water (while the final terrain is shown).
    if (shownOutput_.empty())
      for (PortRef& mask : materialMaskOutputs(snapshot)) outputs.push_back(std::move(mask));
    auto evaluated = std::make_shared<const Document>(snapshot);
    const std::uint64_t ticket = scheduler_.submit(std::move(snapshot), rev, quality, lastEdit_, std::move(outputs));
    lastTicket_ = ticket;
    requestLayout_[ticket] = {!shownOutput_.empty(), water.size(), evaluated};
    markSubmitted(std::move(evaluated));
  }
  reportedSerial_ = terrain().serial;
  return changed;
}

void EditorModel::cancelEvaluation() {
  if (!scheduler_.status().busy) return;
  scheduler_.cancelAll();
  cancelled_ = true;
  setStatus("Evaluation cancelled: showing the last finished terrain (Generate runs it again)");
}

void EditorModel::evaluateAgain() {
  submittedRevision_ = ~std::uint64_t(0);  // the next update() submits
  submittedDocument_.reset();
  if (statusMessage().starts_with("Evaluation cancelled")) setStatus("");
}

void EditorModel::showOutput(PortRef output) { shownOutput_ = std::move(output); }

void EditorModel::waitForTerrain() {
  (void)update();
  // A history heights read that ends may submit an evaluation (a damaged file): one more round after it.
  bool reading = true;
  while (reading) {
    reading = heightsRead_ != nullptr;
    if (heightsRead_) heightsRead_->task.wait();
    scheduler_.waitIdle();
    (void)update();
    reading = reading || heightsRead_ != nullptr;
  }
}

std::string EditorModel::documentFolder() const {
  return projectPath_.empty() ? std::string() : projectPath_.parent_path().string();
}

const Error* EditorModel::evaluationError() const {
  if (!evalError_ || evalError_->revision != history_.revision() || evalError_->baseDir != documentFolder())
    return nullptr;  // an older document, or the project moved (Save As): its evaluation is still to come
  if (evalError_->quality == EvalQuality::Preview && !interacting_) return nullptr;  // a full run follows
  return &evalError_->error;
}

bool EditorModel::terrainSettled() const { return terrainUpToDate() || evaluationError() != nullptr; }

bool EditorModel::terrainUpToDate() const {
  return terrain_.serial > 0 && terrain_.revision == history_.revision() && terrain_.quality == EvalQuality::Full &&
         terrain_.shownOutput == shownOutput_;
}

void EditorModel::presented(std::uint64_t serial, EvalClock::time_point now) {
  if (serial <= presentedSerial_ || serial != terrain().serial) return;
  presentedSerial_ = serial;
  lastLatencyMs_ = std::chrono::duration<double, std::milli>(now - terrain().requested).count();
}

Status EditorModel::startExport(const std::filesystem::path& path, const io::HeightExportOptions& options) {
  std::shared_ptr<const Heightmap> map = terrain_.heightmap;
  if (!map) return Error("there is no terrain to export yet");
  if (!terrainUpToDate())
    return Error("the terrain is still being generated for the last edit; export when it is ready");
  return startExportOf(std::move(map), path, options);
}

Status EditorModel::startExportOf(std::shared_ptr<const Heightmap> map, const std::filesystem::path& path,
                                  const io::HeightExportOptions& options) {
  if (export_.state().busy) return Error("an export is still running (" + export_.state().label + ")");
  lastExport_.reset();
  if (auto f = io::exportFormatFor(path); !f) return std::move(f).error();
  exportPath_ = path;
  auto result = std::make_shared<io::ExportResult>();
  exportResult_ = result;
  const int threads = options_.eval.threads;
  (void)export_.start("Exporting " + path.filename().string(),  // not busy: checked above
                [map, path, options, result](RowRunner& rows) -> Status {
                  auto r = io::exportHeightmap(*map, path, options, &rows);
                  if (!r) return std::move(r).error();
                  *result = std::move(*r);
                  return {};
                },
                threads);
  setStatus("Exporting " + path.string() + "...");
  return {};
}

std::optional<Status> EditorModel::takeExportResult() {
  std::optional<Status> st = export_.takeFinished();
  if (!st) return st;
  lastExport_ = st;
  if (!*st) {
    setStatus("Export failed: " + st->error().describe(), true);
  } else {
    settings_.lastFolder = exportPath_.parent_path().string();
    std::string msg = "Exported " + exportPath_.string();
    if (exportResult_ && !exportResult_->sidecar.empty()) msg += " (+ " + exportResult_->sidecar.filename().string() + ")";
    if (exportResult_)
      for (const std::string& w : exportResult_->warnings) msg += "; warning: " + w;
    setStatus(std::move(msg));
  }
  return st;
}

void EditorModel::setWakeCallback(std::function<void()> wake) {
  scheduler_.setWakeCallback(wake);
  export_.setWakeCallback(std::move(wake));
}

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
