// Brushing the selected `sculpt` or `paint` node in the 3D view (docs/sculpting.md, "In the editor"):
//   - the cursor is a brush drawn on the terrain: a ring at the radius and one where the falloff begins;
//   - left drag paints one stroke (a point every radius / 4, in world metres); Shift held at the press inverts
//     (raise <-> lower, paint <-> erase), Ctrl smooths; `[` `]` change the radius, Alt + wheel the strength;
//   - while it is drawn, a sculpt stroke is applied to a copy of the shown terrain on its new part only
//     (LiveStroke, ui/brush_stroke.hpp) and that region re-uploaded and redrawn (Viewport3D::updateRegion);
//   - on release the stroke is appended to the node's `strokes` text (sculpt::appendStroke) through
//     cmd::setText: one undo step; the document re-evaluates the node and what follows it (previews first).
// The brush settings live in UiState::brush (the Parameters panel shows them: drawBrushSettings).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/parallel.hpp"
#include "ui/brush_stroke.hpp"

namespace orogen {
struct ViewSettings;
}

namespace orogen::ui {

class EditorModel;
class Viewport3D;
struct UiState;

// Speed of the strokes drawn so far (the editor's own figures; the scripted run prints them).
struct BrushStats {
  int strokes = 0;
  int frames = 0;             // frames presented while a stroke was drawn
  double strokeMs = 0.0;      // their time, first press to last release
  double maxFrameMs = 0.0;    // longest frame-to-frame interval while stroking
  int updates = 0;            // live regions that reached the screen
  double sumLatencyMs = 0.0, maxLatencyMs = 0.0;  // from the frame that took the mouse move to its present
  long long samplesApplied = 0;  // samples the live view recomputed
  double fps() const { return strokeMs > 0.0 ? 1000.0 * frames / strokeMs : 0.0; }
  double meanLatencyMs() const { return updates ? sumLatencyMs / updates : 0.0; }
};

class BrushEditor {
 public:
  using Clock = std::chrono::steady_clock;
  // Once per frame, after the panels and before the camera (beside PathEditor::update), with the time the frame
  // started (when it took the input). True while it owns the mouse (a stroke is drawn): the camera must not
  // orbit. Takes Alt + wheel from the camera (it sets ImGui's wheel to 0).
  bool update(EditorModel& m, UiState& ui, Viewport3D& vp, const ViewSettings& view, Clock::time_point frameStart);
  // After the frame was presented: the speed figures.
  void presented(Clock::time_point now);
  // The node being brushed (empty: the selected node is not a sculpt or paint node).
  const std::string& nodeId() const { return nodeId_; }
  bool stroking() const { return live_.active(); }
  const BrushStats& stats() const { return stats_; }
  std::string report() const;  // one line: strokes, fps, move-to-screen latency

 private:
  void finishStroke(EditorModel& m, Viewport3D& vp, const std::string& text);
  void drawCursor(const UiState& ui, const Viewport3D& vp, const ViewSettings& view, std::optional<sculpt::StrokePoint> at,
                  const sculpt::Stroke& brush) const;
  std::string nodeId_;
  LiveStroke live_;
  RowRunner rows_{0};
  sculpt::SampleRect pending_;  // applied to the copy, not yet uploaded
  int pendingStride_ = 1;       // ... at this stride (LiveStroke::stride())
  sculpt::SampleRect shown_;    // uploaded during this stroke (put back if the stroke is refused)
  int shownStride_ = 1;         // ... at most at this stride
  std::uint64_t tintRevision_ = 0;  // the document's revision before the last stroke (its tint waits for a later one)
  std::uint64_t liveTerrain_ = 0;  // the viewport's terrain version the stroke is drawn on
  bool uploadedThisFrame_ = false;
  bool tinted_ = false;         // the view shows a paint stroke's tint (Viewport3D::updateTint)
  bool strokeFrame_ = false;    // this frame belongs to a stroke
  Clock::time_point moveFrame_{}, strokeStart_{}, lastPresent_{};
  BrushStats stats_;
};

// The brush settings for a node of `set` on a terrain `widthMetres` wide (the Parameters panel's "Brush" part).
void drawBrushSettings(BrushSettings& s, sculpt::StrokeSet set, double widthMetres, const std::string& report);

}  // namespace orogen::ui
