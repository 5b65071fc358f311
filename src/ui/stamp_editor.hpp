// Moving and turning the selected `stamp` node in the 3D view (docs/sculpting.md, "Stamps", "The handle"):
//   - a ring on the terrain at the stamp's footprint (a circle for the round shapes, a square for the others,
//     the `aspect` applied; an image's own proportions are not known to the view: the ring shows size x aspect),
//     a handle at its centre and a rotation knob on its length's axis (core/stamp kKnobU);
//   - drag the centre: the stamp follows the terrain under the mouse (the pick follows the surface);
//   - drag the knob: the stamp turns to face the mouse.
// Every edit sets the node's x / y or rotation parameters with the command a slider uses (cmd::setParam), so
// undo, redo, saving and re-evaluation come from the document; the frames of one drag are one undo step.
#pragma once

#include <optional>
#include <string>

#include "core/stamp/stamp.hpp"
#include "ui/edit_commands.hpp"

namespace orogen {
struct ViewSettings;
}

namespace orogen::ui {

class EditorModel;
class Viewport3D;
struct UiState;

// The handle's edits without a window: what the StampEditor queues, and what tests/ui drive directly.
namespace stamp_edit {

// The stamp's placement and shape from a `stamp` node's parameters; nullopt for another type.
std::optional<stamp::Placement> placementOf(const Node& node);
std::optional<stamp::Shape> shapeOf(const Node& node);
// Moves the centre to (x, y) metres: x and y set with cmd::setParam's edit in one command. Merge::Drag: the
// frames of one drag (until EditorModel::endInteraction) are one undo step.
EditCommand move(const std::string& id, double x, double y, cmd::Merge merge = cmd::Merge::Drag);
// Turns the stamp to face world point (x, y) (core/stamp rotationTowards), as the rotation slider's command.
EditCommand turnTowards(const std::string& id, const stamp::Placement& p, double x, double y,
                        cmd::Merge merge = cmd::Merge::Drag);

}  // namespace stamp_edit

class StampEditor {
 public:
  // Once per frame, after the panels and before the camera (as PathEditor::update): returns true while it
  // owns the mouse (the centre or the knob is being dragged): the camera must not orbit then. A press away
  // from the two handles orbits as usual.
  bool update(EditorModel& m, const UiState& ui, const Viewport3D& vp, const ViewSettings& view);

  // The node being edited (empty: the selected node is not an enabled stamp).
  const std::string& nodeId() const { return nodeId_; }
  // Where the centre and the knob were drawn last frame (logical pixels; nullopt: not on screen): GUI tests
  // aim their drags with it (the editor's exit report).
  struct Screen {
    float centreX = 0, centreY = 0, knobX = 0, knobY = 0;
  };
  const std::optional<Screen>& lastScreen() const { return screen_; }

 private:
  enum class Grip { None, Centre, Knob };
  void reset();
  std::string nodeId_;
  Grip dragging_ = Grip::None;
  Grip hovered_ = Grip::None;
  double grabX_ = 0.0, grabY_ = 0.0;
  std::optional<Screen> screen_;  // centre minus the first pick of a centre drag (no jump on the press)
};

}  // namespace orogen::ui
