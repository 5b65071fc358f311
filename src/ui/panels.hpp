// The editor's ImGui panels. They read the EditorModel and queue commands/actions on it; they never change
// the document while drawing (EditorModel::applyQueued() runs after the UI pass).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "ui/brush_stroke.hpp"
#include "ui/comparison.hpp"
#include "ui/editor_layout.hpp"
#include "ui/editor_model.hpp"
#include "ui/graph_canvas.hpp"
#include "ui/viewport.hpp"

namespace orogen::ui {

// Application requests the panels make (the loop in editor_app.cpp carries them out).
struct UiRequests {
  bool quit = false;
  bool screenshot = false;        // F12 / File > Export screenshot with an empty path: next frame
  std::string screenshotPath;     // where to save the window screenshot
  int shotWidth = 0, shotHeight = 0;  // > 0: render only the 3D view at this size (offscreen) instead
  bool frameTerrain = false;      // F / View > Frame terrain
  bool vsyncChanged = false;
};

// State of the panels that is not part of the document (kept between frames).
struct UiState {
  // Pending file dialog / confirmation.
  enum class Dialog { None, Open, SaveAs, ExportHeightmap, ExportScreenshot };
  Dialog dialog = Dialog::None;
  bool openDialogPopup = false;
  std::string pathBuffer;
  std::function<void()> afterConfirm;  // what to do once unsaved changes are dealt with
  bool openConfirmPopup = false;
  std::string errorTitle, errorText;   // shown in a modal (load errors)
  bool openErrorPopup = false;
  bool openRecoveryPopup = false;
  bool sliderActive = false;           // a parameter slider is held this frame
  char renameBuffer[128] = {};
  char outputNameBuffer[65] = {};  // the Stack panel's "Add output" name
  std::string renaming;                // node id being renamed
  // This frame's panel rects (logical pixels; editor_layout.hpp), from the window's size and the splits in
  // EditorModel::settings().layout, computed by drawEditor().
  EditorLayout layout;
  float splitterGrab[2] = {0, 0};  // the sidebar's and the graph's splitter: the press's offset from its middle
  // The 3D view's rectangle (framebuffer pixels): layout.view times the framebuffer scale.
  float viewX = 0, viewY = 0, viewW = 0, viewH = 0;
  bool viewportHovered = false;
  bool viewportActive = false;  // a mouse button went down on the 3D view and is held
  // Info panel numbers provided by the loop.
  double frameMs = 0.0, cpuFrameMs = 0.0, gpuWaitMs = 0.0;
  int exportBits = 16;
  int shotMode = 0;                    // 0: whole window, 1: 3D view at shotSize
  int shotSize[2] = {1920, 1080};
  canvas::State graph;  // the graph canvas (panel_graph.cpp): view, drags, selection, add menu
  // Comparison mode (View > Compare..., the Compare window of panel_compare.cpp; the loop shows it).
  std::shared_ptr<Comparison> compare = std::make_shared<Comparison>();
  bool compareOpen = false;
  bool compareInit = false;           // sources filled in from the document
  int compareSource[2] = {0, 0};      // A, B: 0 the current terrain, 1 a project file, 2 a history entry
  std::uint64_t compareEntry[2] = {0, 0};  // ... its id (TerrainHistory)
  std::string comparePath[2];
  std::string compareError;
  bool compareLive[2] = {false, false};  // A, B are the current terrain: they follow its new results
  std::uint64_t compareCurrentSerial = 0;  // TerrainResult::serial they show
  // The 3D view's brush (ui/brush_editor.hpp): its settings, shown with a sculpt or paint node's parameters, and
  // the strokes' speed so far.
  BrushSettings brush;
  std::string brushReport;
};

// Draws the whole UI for one frame. `makeDefault` builds the document File > New starts from.
void drawEditor(EditorModel& model, UiState& ui, UiRequests& requests, const Viewport3D& viewport,
                const std::function<Document()>& makeDefault);

// Runs `action` now if the document is saved, else after asking (Save / Discard / Cancel).
void confirmUnsaved(EditorModel& model, UiState& ui, std::function<void()> action);

}  // namespace orogen::ui
