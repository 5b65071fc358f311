// The stamp handle's edits (ui/stamp_editor.hpp, namespace stamp_edit): headless, in orogen_editor_model.
#include <utility>

#include "ui/stamp_editor.hpp"

namespace orogen::ui::stamp_edit {

std::optional<stamp::Placement> placementOf(const Node& node) {
  if (!node.type || node.type->type() != "stamp") return std::nullopt;
  const ParamSet& p = node.params;
  return stamp::Placement{p.get("x"), p.get("y"), p.get("rotation"), p.get("size"), p.get("aspect")};
}

std::optional<stamp::Shape> shapeOf(const Node& node) {
  if (!node.type || node.type->type() != "stamp") return std::nullopt;
  return stamp::Shape(node.params.getInt("shape"));
}

EditCommand move(const std::string& id, double x, double y, cmd::Merge merge) {
  EditCommand setX = cmd::setParam(id, "x", x), setY = cmd::setParam(id, "y", y);
  std::string key = merge == cmd::Merge::Drag ? "stamp-move:" + id : std::string();
  return {"Move " + id, std::move(key), [setX = std::move(setX), setY = std::move(setY)](Document& doc) -> Status {
            if (auto st = setX.apply(doc); !st) return st;
            return setY.apply(doc);
          }};
}

EditCommand turnTowards(const std::string& id, const stamp::Placement& p, double x, double y, cmd::Merge merge) {
  return cmd::setParam(id, "rotation", stamp::rotationTowards(p, x, y), merge);
}

}  // namespace orogen::ui::stamp_edit
