#include "ui/path_editor.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/paths/path.hpp"
#include "ui/edit_commands.hpp"
#include "ui/editor_model.hpp"
#include "ui/panels.hpp"
#include "ui/viewport.hpp"

namespace orogen::ui {
namespace {

constexpr float kHandleRadius = 6.0f;   // logical pixels
constexpr float kGrabRadius = 10.0f;    // a press this close to a handle takes it
constexpr float kClickSlop = 4.0f;      // a press that moved less than this is a click, not an orbit

}  // namespace

bool PathEditor::update(EditorModel& m, const UiState& ui, const Viewport3D& vp, const ViewSettings& view) {
  const Node* node = m.selectedNode();
  const bool isPath = node && node->type && node->type->type() == "path" && node->enabled && vp.hasTerrain() &&
                      m.shownOutput().node.empty();
  if (!isPath) {
    nodeId_.clear();
    dragging_ = hovered_ = -1;
    pressOnView_ = false;
    return false;
  }
  if (nodeId_ != node->id) {
    nodeId_ = node->id;
    dragging_ = hovered_ = -1;
    pressOnView_ = false;
  }
  const std::string& text = node->params.getText("points");
  auto parsed = paths::parsePathPoints(text);
  if (!parsed) return false;  // the parameters panel shows the text and its error; nothing to draw
  const std::vector<paths::PathPoint>& pts = *parsed;

  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 fs = io.DisplayFramebufferScale;
  const float aspect = ui.viewW / std::max(ui.viewH, 1.0f);
  // Logical-pixel rectangle of the view and the mouse's place in it.
  const ImVec2 r0(ui.viewX / fs.x, ui.viewY / fs.y), r1((ui.viewX + ui.viewW) / fs.x, (ui.viewY + ui.viewH) / fs.y);
  const auto toScreen = [&](const glm::vec2& uv) { return ImVec2(r0.x + uv.x * (r1.x - r0.x), r0.y + uv.y * (r1.y - r0.y)); };
  const float u = (io.MousePos.x - r0.x) / std::max(r1.x - r0.x, 1.0f);
  const float w = (io.MousePos.y - r0.y) / std::max(r1.y - r0.y, 1.0f);

  std::vector<std::optional<ImVec2>> screen(pts.size());
  const glm::mat4 viewProj = vp.viewProjection(view, aspect);  // once a frame, not once a point
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (auto sp = vp.surfacePoint(view, pts[i].x, pts[i].y))
      if (auto uv = Viewport3D::project(viewProj, *sp)) screen[i] = toScreen(*uv);

  // The handle under the mouse.
  if (dragging_ < 0) {
    hovered_ = -1;
    float best = kGrabRadius * kGrabRadius;
    if (ui.viewportHovered)
      for (std::size_t i = 0; i < pts.size(); ++i) {
        if (!screen[i]) continue;
        const float dx = screen[i]->x - io.MousePos.x, dy = screen[i]->y - io.MousePos.y;
        if (dx * dx + dy * dy <= best) {
          best = dx * dx + dy * dy;
          hovered_ = int(i);
        }
      }
  }

  const auto pickWorld = [&]() -> std::optional<paths::PathPoint> {
    auto hit = vp.pick(view, aspect, u, w);
    if (!hit) return std::nullopt;
    const glm::dvec2 p = vp.worldMetres(*hit);
    return paths::PathPoint{p.x, p.y};
  };
  const auto store = [&](Result<std::string> next, cmd::Merge merge) {
    if (next && *next != text) m.queue(cmd::setText(nodeId_, "points", std::move(*next), merge));
  };

  if (ui.viewportHovered && ImGui::IsMouseClicked(0)) {
    if (hovered_ >= 0) dragging_ = hovered_;
    else pressOnView_ = true;
  }
  if (dragging_ >= 0 && std::size_t(dragging_) < pts.size() && ImGui::IsMouseDown(0) &&
      (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    if (auto p = pickWorld()) store(paths::movePathPoint(text, std::size_t(dragging_), *p), cmd::Merge::Drag);
  }
  const bool click = io.MouseDragMaxDistanceSqr[0] <= kClickSlop * kClickSlop;
  if (ImGui::IsMouseReleased(0)) {
    if (dragging_ >= 0) m.endInteraction();
    else if (pressOnView_ && click && ui.viewportHovered)
      if (auto p = pickWorld()) store(paths::insertPathPoint(text, paths::insertionIndexFor(pts, *p), *p), cmd::Merge::Separate);
    dragging_ = -1;
    pressOnView_ = false;
  }
  const bool rightClick = ImGui::IsMouseReleased(1) && io.MouseDragMaxDistanceSqr[1] <= kClickSlop * kClickSlop;
  if (hovered_ >= 0 && dragging_ < 0 &&
      (rightClick || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false)))
    store(paths::removePathPoint(text, std::size_t(hovered_)), cmd::Merge::Separate);

  // The control polygon and the handles, clipped to the view.
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  dl->PushClipRect(r0, r1, true);
  const ImU32 line = IM_COL32(255, 240, 120, 200), fill = IM_COL32(255, 200, 40, 255), hot = IM_COL32(255, 255, 255, 255),
              rim = IM_COL32(20, 20, 20, 255);
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (screen[i - 1] && screen[i]) dl->AddLine(*screen[i - 1], *screen[i], line, 1.5f);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!screen[i]) continue;
    const bool h = int(i) == hovered_ || int(i) == dragging_;
    dl->AddCircleFilled(*screen[i], kHandleRadius + (h ? 2.0f : 0.0f), h ? hot : fill);
    dl->AddCircle(*screen[i], kHandleRadius + (h ? 2.0f : 0.0f), rim, 0, 1.5f);
  }
  dl->PopClipRect();
  return dragging_ >= 0;
}

}  // namespace orogen::ui
