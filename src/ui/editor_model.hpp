// EditorModel: everything the editor does, without a window. The ImGui panels only read it and queue
// commands; tests drive the same API.
//
//   - the document lives in a CommandStack (undo/redo, dirty flag against the last save);
//   - commands queued while the UI draws are applied by applyQueued() after the UI pass (the UI never
//     mutates the document while drawing);
//   - update() hands the document to the EvalScheduler whenever it changed (a low-resolution preview while a
//     slider is dragged, full resolution otherwise) and picks up finished heightmaps;
//   - file operations go through a ProjectCodec (io's XML format in the app; a stub in some tests);
//   - autosave writes a recovery file a little after each change, on a thread of its own (a write still
//     running is not waited for: the newest text is written after it); a clean exit removes it;
//   - the history's saved heights are read and checked on a thread of their own (viewing or restoring an
//     entry whose terrain is only on disk): the terrain appears when the read is done.
//
// Threads: UI thread only (the scheduler, the export, the recovery writer and the heights reader own their
// threads).
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/document.hpp"
#include "core/view_settings.hpp"
#include "io/export.hpp"
#include "ui/background_task.hpp"
#include "ui/command_stack.hpp"
#include "ui/editor_settings.hpp"
#include "ui/eval_scheduler.hpp"
#include "ui/history.hpp"

namespace orogen::ui {

struct ProjectData {
  Document document;
  std::optional<ViewSettings> view;
};

// How projects are read and written (io/project.hpp in the app: projectCodecFromIo()).
struct ProjectCodec {
  std::function<Result<ProjectData>(const std::filesystem::path&)> load;
  std::function<Result<ProjectData>(const std::string& text, const std::string& fileName)> parse;
  std::function<std::string(const Document&, const ViewSettings*)> toText;
  std::function<Status(const std::filesystem::path&, const Document&, const ViewSettings*)> save;
};

// The latest heightmap shown by the editor.
// A 0..1 port shown in the 3D view is drawn as a low relief: this fraction of the maximum height at 1.
inline constexpr float kShownMaskRelief = 0.05f;

struct TerrainResult {
  std::uint64_t serial = 0;  // increases with every new result
  std::uint64_t revision = 0;
  EvalQuality quality = EvalQuality::Full;
  std::shared_ptr<const Heightmap> heightmap;  // the final terrain
  // What the viewport and the 2D preview show: `heightmap`, or the output EditorModel::showOutput() named
  // (a 0..1 port as a low relief, kShownMaskRelief).
  std::shared_ptr<const Heightmap> shown;
  PortRef shownOutput;  // empty: the final terrain
  // The lakes' and rivers' water surface (waterSurface() of Document::waterSources(), normalised, 0 where
  // dry) while the final terrain is shown; null otherwise.
  std::shared_ptr<const Heightmap> water;
  // The evaluated document's material layers and, per layer, its evaluated mask (null where it has none, or
  // while a port is shown): the inputs of computeLayerWeights(materials, ..., *heightmap, masks).
  std::vector<MaterialLayer> materials;
  std::vector<std::shared_ptr<const Heightmap>> materialMasks;
  TerrainSettings terrainSettings;  // the evaluated document's (the layers' heights in metres, their seed)
  HeightStats stats;
  std::uint64_t contentKey = 0;  // EvalResult::contentKey: equal keys, equal heights
  // Each evaluated node's height as a thumbnail (EvalScheduler::Options::thumbnailSize), by node id: from
  // the newest full-resolution result (previews keep the previous ones).
  std::unordered_map<std::string, std::shared_ptr<const Thumbnail>> thumbnails;
  std::vector<NodeTiming> timings;
  // The final terrain's thumbnail (kHistoryThumbnailSize), made off the UI thread: by the worker with a
  // full-resolution result, or kept with a cached one; null if none was made.
  std::shared_ptr<const Thumbnail> thumbnail;
  double evalMilliseconds = 0.0;
  EvalClock::time_point requested;  // when the edit that asked for it happened
  // While a sculpt or paint node is selected for brushing (EditorModel::brushPorts()): that node's id, its input
  // height and its own output (sculpt: the height, paint: the `mask` port) from this evaluation, for the live
  // stroke (ui/brush_stroke.hpp LiveNodeMaps); empty and null otherwise (or where the input is unlinked).
  std::string brushNode;
  std::shared_ptr<const Heightmap> brushInput, brushOutput;
  // Terrain history (ui/history.hpp): the key of the history and the result cache (io::resultCacheKey(): the
  // content key, with the files image nodes read); fromCache: taken from the result cache, not evaluated
  // (evalMilliseconds is 0).
  std::uint64_t historyKey = 0;
  bool fromCache = false;
};

class EditorModel {
 public:
  struct Options {
    std::filesystem::path configDir;  // settings and recovery; empty = no persistence
    EvalScheduler::Options eval;
    std::chrono::milliseconds autosaveQuiet{2000};
    // The terrain history is saved beside the project (NAME.history/); false: in memory only (scripted runs,
    // which leave no trace unless OROGEN_HISTORY_ON_DISK is set).
    bool historyOnDisk = true;
    // Tests: called on the worker threads before they write the recovery file, write the history's heights
    // and read them (to hold the work at a gate while the test checks that the UI-thread calls returned).
    std::function<void()> recoveryWriteHook, historyWriteHook, heightsReadHook;
  };
  EditorModel(ProjectCodec codec, Options options);
  ~EditorModel();

  // ---- document and history
  const Document& document() const { return history_.document(); }
  const CommandStack& history() const { return history_; }
  // Applies now (tests, and applyQueued()). Errors also go to the status line.
  Status execute(const EditCommand& command);
  // Queues for applyQueued() (UI code while drawing).
  void queue(EditCommand command) { queued_.push_back(std::move(command)); }
  void queue(std::function<void()> action) { queuedActions_.push_back(std::move(action)); }
  void applyQueued();
  bool undo();
  bool redo();
  // A slider drag ended: the next edit is a new undo step, and the terrain refines to full resolution.
  void endInteraction();
  // True while a slider is held (evaluations are previews). The UI sets it each frame.
  void setInteracting(bool interacting) { interacting_ = interacting; }
  bool interacting() const { return interacting_; }

  // Adds a node of `type` below the selected one (or at the end) and selects it.
  Status addNode(std::string_view type);
  Status removeSelected();
  Status duplicateSelected();

  // ---- selection (not part of the document, not undoable)
  const std::string& selectedId() const { return selected_; }
  void select(std::string id) { selected_ = std::move(id); }
  const Node* selectedNode() const { return document().findNode(selected_); }

  // ---- view settings (saved in the project; a change marks the project modified but is not an undo step;
  //      numbers are clamped to the view table's ranges, core/view_settings.hpp)
  const ViewSettings& view() const { return view_; }
  void setView(const ViewSettings& view, bool marksModified = true);

  // ---- files
  const std::filesystem::path& projectPath() const { return projectPath_; }
  bool dirty() const { return history_.dirty() || viewModified_; }
  // "name* - Orogen" ("untitled" before the first save).
  std::string windowTitle() const;
  void newDocument(Document document, std::optional<ViewSettings> view = std::nullopt);
  // On error the current document is kept and the error returned (the UI shows it in a modal).
  Status open(const std::filesystem::path& path);
  Status save();  // to projectPath(); error if there is none
  Status saveAs(const std::filesystem::path& path);

  // ---- settings and recovery
  EditorSettings& settings() { return settings_; }
  const EditorSettings& settings() const { return settings_; }
  Status saveSettings() const;
  // True when the last session left a recovery file.
  bool recoveryAvailable() const;
  Status restoreRecovery();  // loads it as an unsaved document
  void discardRecovery();
  // Once a frame: hands the history's new entries to their writer (flushHistory()) and, when the autosave timer
  // says so (the document changed and stayed quiet), the project text to the recovery writer thread; returns
  // true if it started (or queued) a recovery write. Never waits for a write.
  bool autosave(EvalClock::time_point now = EvalClock::now());
  // Blocks until the recovery writer is idle (tests, shutdown).
  void waitForRecoveryWrites();
  // Clean exit: removes the recovery file (unless a restore offer is still unanswered), saves the settings.
  void shutdown();

  // ---- evaluation
  // Submits work if the document changed, picks up a finished result. Returns true if the terrain changed.
  bool update();
  // The terrain on screen: the document's, or a history entry's while one is viewed (viewHistoryEntry()).
  const TerrainResult& terrain() const { return viewTerrain_ ? *viewTerrain_ : terrain_; }
  // The document's own newest terrain, also while a history entry is viewed (the graph canvas's thumbnails:
  // it shows the document's nodes).
  const TerrainResult& documentTerrain() const { return terrain_; }
  EvalStatus evalStatus() const { return scheduler_.status(); }
  EvalScheduler& scheduler() { return scheduler_; }
  // Blocks until the scheduler is idle and picks up the result (tests, --frames).
  void waitForTerrain();
  // The newest full-resolution result matches the document (nothing left to do).
  bool terrainUpToDate() const;
  // The evaluation of the current document failed (e.g. an image node whose file is missing): the error,
  // naming the node and parameter; null when the last evaluation succeeded or one is still to come.
  const Error* evaluationError() const;
  // Nothing more will arrive for the current document: it is up to date, or its evaluation failed.
  bool terrainSettled() const;
  // Stops the running evaluation (the status bar's Cancel); nothing more runs for this document until it
  // changes or evaluateAgain() is called. The last finished terrain stays on screen.
  void cancelEvaluation();
  void evaluateAgain();
  bool evaluationCancelled() const { return cancelled_; }
  // The viewport and the 2D preview show a node's output (NODE or NODE:PORT, e.g. an erosion node's `flow`)
  // instead of the final terrain; an empty ref: the final terrain. Not an edit of the document (not undone,
  // not saved). If the node goes away or is disabled, the view falls back to the final terrain.
  void showOutput(PortRef output);
  const PortRef& shownOutput() const { return shownOutput_; }
  // The ports a live stroke reads (TerrainResult::brushInput / brushOutput), asked of the evaluation besides the
  // others while the selected node is an enabled sculpt or paint node and the final terrain is shown: its own
  // output (sculpt: height, paint: mask), then its input's link (when linked to an enabled node). Empty
  // otherwise, so other selections evaluate exactly as before.
  std::vector<PortRef> brushPorts() const;
  // The folder relative paths of the document resolve against (the project file's; "" when untitled).
  std::string documentFolder() const;
  // Edit-to-screen latency: the UI calls presented(serial) when a result first appears on screen.
  void presented(std::uint64_t serial, EvalClock::time_point now = EvalClock::now());
  double lastLatencyMilliseconds() const { return lastLatencyMs_; }

  // ---- heightmap export, on a worker thread (a 4097^2 export takes seconds; the UI keeps drawing)
  // Starts writing the current heightmap to `path` (format from the extension, JSON sidecar beside it).
  // Errors at once when there is no terrain yet or an export is still running.
  Status startExport(const std::filesystem::path& path, const io::HeightExportOptions& options);
  BackgroundTask::State exportState() const { return export_.state(); }
  // The finished export's outcome, once; it is also put on the status line ("Exported ..." or the error).
  std::optional<Status> takeExportResult();
  // The outcome of the last export taken by takeExportResult() (kept; scripted runs read it).
  const std::optional<Status>& lastExportResult() const { return lastExport_; }
  // Blocks until a running export has finished (tests, quitting).
  void waitForExport() { export_.wait(); }
  void setWakeCallback(std::function<void()> wake);

  // ---- terrain history (ui/history.hpp, docs/history.md): every full-resolution terrain, newest last, saved
  //      beside the project as NAME.history/ (in memory while untitled); their heightmaps in a result cache
  //      bounded by bytes, so going back to a recent one needs no evaluation.
  const TerrainHistory& terrainHistory() const { return terrainHistory_; }
  const ResultCache& resultCache() const { return resultCache_; }
  // The limits from settings() (history_max_entries, history_disk_mb, history_cache_mb).
  void applyHistorySettings();
  // Writes the entries recorded since the last call (autosave(), shutdown() and the destructor call it: the
  // files are not written while a new terrain is on its way to the screen).
  void flushHistory();
  // Blocks until the history's heights files are written (tests; the destructor waits too).
  void waitForHistoryWrites() { terrainHistory_.waitForWrites(); }
  // Shows entry `id`'s terrain without changing the document: at once from the result cache, else evaluated
  // on the worker (historyViewPending()). Any edit of the document goes back to the document's terrain.
  Status viewHistoryEntry(std::uint64_t id);
  void stopViewingHistory();                              // "Back": the document's terrain again
  std::uint64_t viewedHistoryEntry() const { return viewedEntry_; }  // 0: none
  bool historyViewPending() const { return historyTicket_ != 0 || historyLoading(); }
  // The viewed entry's heights are being read from NAME.history/heights/ (the banner says "loading").
  bool historyLoading() const { return heightsRead_ && heightsRead_->entry != 0 && heightsRead_->entry == viewedEntry_; }
  // A history heights read is running (for a viewed entry or for the document's terrain).
  bool heightsReadPending() const { return heightsRead_ != nullptr; }
  // Makes entry `id`'s document the current one as one undo step ("Restore history entry N").
  Status restoreHistoryEntry(std::uint64_t id);
  // Writes entry `id`'s heightmap as startExport() does; an entry not in the cache is evaluated first.
  Status exportHistoryEntry(std::uint64_t id, const std::filesystem::path& path, const io::HeightExportOptions& options);
  Status clearHistory();

  // ---- status line
  const std::string& statusMessage() const { return status_; }
  bool statusIsError() const { return statusIsError_; }
  void setStatus(std::string message, bool isError = false);

 private:
  void fixSelection();
  static std::shared_ptr<const Heightmap> maskRelief(const Heightmap& mask);

  ProjectCodec codec_;
  Options options_;
  CommandStack history_;
  std::vector<EditCommand> queued_;
  std::vector<std::function<void()>> queuedActions_;
  std::string selected_;
  ViewSettings view_;
  bool viewModified_ = false;
  std::uint64_t viewRevision_ = 0;
  bool recoveryWritten_ = false;
  bool recoveryUndecided_ = false;  // a previous session's recovery file awaits restore/discard
  std::filesystem::path projectPath_;
  EditorSettings settings_;
  std::optional<RecoveryFile> recovery_;
  AutosaveTimer autosave_;
  bool interacting_ = false;
  EvalScheduler scheduler_;
  std::uint64_t submittedRevision_ = ~std::uint64_t(0);  // the newest revision the submitted job stands for
  std::uint64_t evaluatedRevision_ = ~std::uint64_t(0);  // the revision it was submitted at
  std::shared_ptr<const Document> submittedDocument_;
  std::string submittedBaseDir_;
  struct EvalFailure {
    std::uint64_t revision;
    EvalQuality quality;
    std::string baseDir;  // the folder it was evaluated in
    Error error;
  };
  std::optional<EvalFailure> evalError_;
  EvalQuality submittedQuality_ = EvalQuality::Full;
  PortRef shownOutput_;
  PortRef submittedOutput_;
  // Per submitted ticket: whether its outputs hold the shown port (first), how many water ports follow, and
  // the evaluated document (for its material layers, whose mask ports come last).
  struct RequestLayout {
    bool shown = false;
    std::size_t waterPorts = 0;
    std::shared_ptr<const Document> document;
  };
  std::map<std::uint64_t, RequestLayout> requestLayout_;
  // Per ticket that asked for brushPorts(): where they start in its outputs (they come last), and the ports.
  struct BrushLayout {
    std::size_t first = 0;
    std::vector<PortRef> ports;
    // A job for the maps alone (the node selected after its terrain was shown): its result leaves the terrain
    // as it is (no new serial, nothing re-uploaded) and only fills in the brush maps.
    bool mapsOnly = false;
  };
  bool takeBrushMaps(const BrushLayout& at, std::vector<std::shared_ptr<const Heightmap>>& outputs);
  void dropBrushMaps();  // the terrain without the brushed node's maps
  void submitBrushMaps(const std::vector<PortRef>& brush, const std::string& baseDir);
  std::map<std::uint64_t, BrushLayout> brushLayout_;
  std::vector<PortRef> submittedBrush_;
  bool cancelled_ = false;
  EvalClock::time_point lastEdit_ = EvalClock::now();
  TerrainResult terrain_;
  std::uint64_t presentedSerial_ = 0;
  double lastLatencyMs_ = 0.0;
  std::string status_;
  bool statusIsError_ = false;
  // ---- terrain history
  std::optional<Document> historyDocument(const HistoryEntry& entry);
  enum class CacheLookup { Missing, Shown, Reading };
  CacheLookup showFromResultCache(const Document& snapshot, std::uint64_t revision);
  // Reads the heights of key `key` saved in the history on a worker; pollHeightsRead() puts them in the result
  // cache and shows them (entry != 0: viewing that entry; else the document's terrain at `revision`).
  void startHeightsRead(std::uint64_t key, std::uint64_t entry, const Document& document, std::uint64_t revision);
  bool pollHeightsRead();
  void runRecoveryOp(std::function<Status()> op);
  void pollRecoveryWriter();
  Thumbnail historyThumbnail(const RequestLayout& layout) const;
  void recordTerrain(const RequestLayout& layout, bool hasShown, double evalMilliseconds);
  bool takeHistoryResult(EvalOutput& out);
  void evaluateHistoryEntry(const HistoryEntry& entry, const Document& document);
  void showHistoryItem(const ResultCache::Item& item, const Document& document);
  std::uint64_t nextSerial();
  void loadHistoryFor(const std::filesystem::path& projectPath);
  Status startExportOf(std::shared_ptr<const Heightmap> map, const std::filesystem::path& path,
                       const io::HeightExportOptions& options);
  TerrainHistory terrainHistory_;
  ResultCache resultCache_;
  std::optional<TerrainResult> viewTerrain_;  // the viewed entry's terrain (terrain() returns it)
  std::uint64_t viewedEntry_ = 0;
  std::uint64_t historyViewRevision_ = 0;  // the document's revision when the viewing started
  EvalClock::time_point viewRequested_;
  std::uint64_t historyTicket_ = 0;    // the worker's evaluation of an entry not in the cache (0: none)
  std::uint64_t historyTicketEntry_ = 0;
  std::uint64_t lastTicket_ = 0;       // the newest ticket submitted
  std::uint64_t staleTicket_ = 0;      // results up to this ticket are dropped (a cached terrain replaced them)
  std::uint64_t serialFloor_ = 0;
  std::uint64_t reportedSerial_ = 0;   // terrain().serial when update() last returned      // the highest serial a history terrain was shown with
  struct HistoryExport {
    std::uint64_t id;
    std::filesystem::path path;
    io::HeightExportOptions options;
  };
  std::optional<HistoryExport> historyExport_;  // waits for the entry's evaluation
  struct HeightsRead {
    std::uint64_t key = 0, entry = 0, revision = 0;
    std::shared_ptr<const Document> document;
    std::shared_ptr<Result<std::optional<io::CachedResult>>> result;
    BackgroundTask task;
  };
  std::unique_ptr<HeightsRead> heightsRead_;                 // the wanted read (null: none)
  std::vector<std::unique_ptr<HeightsRead>> staleReads_;     // superseded, still reading: reaped when done
  std::uint64_t notOnDiskKey_ = 0;  // a read found no (good) file for it: evaluate instead
  BackgroundTask recoveryWriter_;
  std::function<Status()> recoveryNext_;  // written once the running write ended (coalesced: the newest)

  std::filesystem::path exportPath_;
  std::optional<Status> lastExport_;
  std::shared_ptr<io::ExportResult> exportResult_;  // written by the export job, read after it finished
  BackgroundTask export_;  // last: joined before the members its job reads are destroyed
};

}  // namespace orogen::ui
