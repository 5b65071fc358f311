// Editing the selected `path` node's control points in the 3D view (docs/editor.md, "Paths"):
//   - click on the terrain: adds a point where it lengthens the path least (core/paths insertionIndexFor:
//     near an end it extends the path, near a segment it goes between its two points);
//   - drag a handle: moves the point over the terrain (the pick follows the surface), one undo step per drag;
//   - right-click a handle (or Delete while hovering it): removes the point.
// Every edit is the node's `points` text set through cmd::setText, so undo, redo, saving and re-evaluation
// (only the path node and what follows it re-run) come from the document. The selected path's control
// polygon and handles are drawn over the view; the hovered handle is highlighted.
#pragma once

#include <string>

namespace orogen {
struct ViewSettings;
}

namespace orogen::ui {

class EditorModel;
class Viewport3D;
struct UiState;

class PathEditor {
 public:
  // Once per frame, after the panels and before the camera: returns true while it owns the mouse (a handle is
  // being dragged): the camera must not orbit then. A left drag away from the handles still orbits; only a
  // click (less than 4 px of motion) adds a point. While a path is edited (nodeId() non-empty) the camera
  // does not take a double-click as a new orbit target (it is two clicks that add points).
  bool update(EditorModel& m, const UiState& ui, const Viewport3D& vp, const ViewSettings& view);

  // The node being edited (empty: the selected node is not a path).
  const std::string& nodeId() const { return nodeId_; }

 private:
  std::string nodeId_;
  int dragging_ = -1;          // point index held
  int hovered_ = -1;
  bool pressOnView_ = false;   // left button went down on the view away from a handle
};

}  // namespace orogen::ui
