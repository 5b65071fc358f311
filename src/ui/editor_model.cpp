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
  const Node* out = document().outputNode();  // the terrain's node, else the last of the order
  selected_ = out ? out->id : document().nodes.empty() ? std::string() : document().nodes.back().id;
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
    if (const auto b = brushLayout_.find(out->ticket); b != brushLayout_.end() && b->second.mapsOnly) {
      const BrushLayout at = b->second;
      brushLayout_.erase(brushLayout_.begin(), brushLayout_.upper_bound(out->ticket));
      requestLayout_.erase(requestLayout_.begin(), requestLayout_.upper_bound(out->ticket));
      // The maps of the document on screen, else asked again (an edit replaced the job, or it failed: the
      // terrain's own evaluation shows any error).
      if (out->result.ok() && out->revision == terrain_.revision && takeBrushMaps(at, out->result.value().outputs))
        changed = true;
      else
        submittedBrush_.clear();
      out.reset();
    }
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
      const auto foundBrush = brushLayout_.find(out->ticket);
      const BrushLayout brushAt = foundBrush != brushLayout_.end() ? foundBrush->second : BrushLayout{};
      brushLayout_.erase(brushLayout_.begin(), brushLayout_.upper_bound(out->ticket));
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
      dropBrushMaps();
      (void)takeBrushMaps(brushAt, r.outputs);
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
  const std::vector<PortRef> brush = brushPorts();
  // A move on the graph canvas or a rename changes the document, not its terrain: the submitted evaluation
  // stands for the new revision too.
  if (rev != submittedRevision_ && submittedDocument_ && baseDir == submittedBaseDir_ && shownOutput_ == submittedOutput_ &&
      !(quality == EvalQuality::Full && submittedQuality_ == EvalQuality::Preview) &&
      document().evaluatesLike(*submittedDocument_)) {
    if (terrain_.revision == submittedRevision_) terrain_.revision = rev;
    if (evalError_ && evalError_->revision == submittedRevision_) evalError_->revision = rev;
    submittedRevision_ = rev;
  }
  const bool sameTerrain = rev == submittedRevision_ && baseDir == submittedBaseDir_ && shownOutput_ == submittedOutput_ &&
                           !(quality == EvalQuality::Full && submittedQuality_ == EvalQuality::Preview);
  // Only the brushed node changed (a sculpt or paint node selected or left): its maps come by a job of their own,
  // once the worker is idle, so the terrain's job is not restarted and the terrain not uploaded again.
  if (historyTicket_ == 0 && sameTerrain && brush != submittedBrush_) {
    if (brush.empty()) {
      submittedBrush_.clear();
      dropBrushMaps();
    } else if (!scheduler_.status().busy && terrain_.revision == rev && terrain_.quality == EvalQuality::Full) {
      submitBrushMaps(brush, baseDir);
    }
  }
  if (historyTicket_ == 0 && !sameTerrain) {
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
      submittedBrush_ = brush;
      if (brush.empty()) {  // no node is brushed: its maps are not kept
        dropBrushMaps();
      }
      cancelled_ = false;
    };
    if (quality == EvalQuality::Full && shownOutput_.empty()) {
      const CacheLookup found = showFromResultCache(snapshot, rev);
      if (found != CacheLookup::Missing) {  // on screen, or its saved heights on their way (pollHeightsRead)
        markSubmitted(std::make_shared<const Document>(snapshot));
        // A cached terrain comes without the brushed node's maps: a maps job follows once it is shown.
        submittedBrush_.clear();
        dropBrushMaps();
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
    const std::size_t brushFirst = outputs.size();
    outputs.insert(outputs.end(), brush.begin(), brush.end());
    auto evaluated = std::make_shared<const Document>(snapshot);
    const std::uint64_t ticket = scheduler_.submit(std::move(snapshot), rev, quality, lastEdit_, std::move(outputs));
    lastTicket_ = ticket;
    requestLayout_[ticket] = {!shownOutput_.empty(), water.size(), evaluated};
    if (!brush.empty()) brushLayout_[ticket] = {brushFirst, brush};
    markSubmitted(std::move(evaluated));
  }
  reportedSerial_ = terrain().serial;
  return changed;
}

void EditorModel::dropBrushMaps() {
  terrain_.brushNode.clear();
  terrain_.brushInput = terrain_.brushOutput = nullptr;
}

// The brushed node's maps from a result's outputs (BrushLayout::first on): false if they are not there.
bool EditorModel::takeBrushMaps(const BrushLayout& at, std::vector<std::shared_ptr<const Heightmap>>& outputs) {
  if (at.ports.empty() || at.first + at.ports.size() > outputs.size()) return false;
  terrain_.brushNode = at.ports.front().node;
  terrain_.brushOutput = outputs[at.first];
  terrain_.brushInput = at.ports.size() > 1 ? outputs[at.first + 1] : nullptr;
  return true;
}

void EditorModel::submitBrushMaps(const std::vector<PortRef>& brush, const std::string& baseDir) {
  Document snapshot = document();
  snapshot.baseDir = baseDir;
  // Full quality, as the terrain on screen: the upstream nodes come from the evaluation cache.
  const std::uint64_t ticket = scheduler_.submit(std::move(snapshot), history_.revision(), EvalQuality::Full, lastEdit_, brush);
  lastTicket_ = ticket;
  brushLayout_[ticket] = {0, brush, true};
  submittedBrush_ = brush;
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

std::vector<PortRef> EditorModel::brushPorts() const {
  const Node* n = selectedNode();
  if (!n || !n->type || !n->enabled || !shownOutput_.empty() || viewedEntry_) return {};
  const std::string_view type = n->type->type();
  if (type != "sculpt" && type != "paint") return {};
  std::vector<PortRef> ports{PortRef::to(n->id, type == "paint" ? "mask" : "height")};
  const PortRef in = n->links.empty() ? PortRef{} : n->links.front();
  if (const Node* from = in.empty() ? nullptr : document().findNode(in.node); from && from->enabled) ports.push_back(in);
  return ports;
}

void EditorModel::waitForTerrain() {
  (void)update();
  // A history heights read that ends may submit an evaluation (a damaged file), and a terrain shown may submit
  // the brushed node's maps: one more round after each.
  bool again = true;
  while (again) {
    const bool reading = heightsRead_ != nullptr;
    if (heightsRead_) heightsRead_->task.wait();
    scheduler_.waitIdle();
    (void)update();
    again = reading || heightsRead_ != nullptr || scheduler_.status().busy;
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

}  // namespace orogen::ui
