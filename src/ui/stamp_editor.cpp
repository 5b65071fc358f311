#include "ui/stamp_editor.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "ui/editor_model.hpp"
#include "ui/panels.hpp"
#include "ui/viewport.hpp"

namespace orogen::ui {
namespace {

constexpr float kHandleRadius = 7.0f;  // logical pixels
constexpr float kKnobRadius = 6.0f;
constexpr float kGrabRadius = 11.0f;   // a press this close to a handle takes it
constexpr int kRingPoints = 72;

}  // namespace

void StampEditor::reset() {
  dragging_ = hovered_ = Grip::None;
  grabX_ = grabY_ = 0.0;
}

bool StampEditor::update(EditorModel& m, const UiState& ui, const Viewport3D& vp, const ViewSettings& view) {
  const Node* node = m.selectedNode();
  const auto placement = node ? stamp_edit::placementOf(*node) : std::nullopt;
  if (!placement || !node->enabled || !vp.hasTerrain() || !m.shownOutput().node.empty()) {
    nodeId_.clear();
    reset();
    screen_.reset();
    return false;
  }
  if (nodeId_ != node->id) {
    nodeId_ = node->id;
    reset();
  }
  const stamp::Placement& p = *placement;
  const stamp::Shape shape = *stamp_edit::shapeOf(*node);
  const stamp::Frame frame = stamp::frameOf(p);

  ImGuiIO& io = ImGui::GetIO();
  const ImVec2 fs = io.DisplayFramebufferScale;
  const float aspect = ui.viewW / std::max(ui.viewH, 1.0f);
  const ImVec2 r0(ui.viewX / fs.x, ui.viewY / fs.y), r1((ui.viewX + ui.viewW) / fs.x, (ui.viewY + ui.viewH) / fs.y);
  const glm::mat4 viewProj = vp.viewProjection(view, aspect);
  const auto onScreen = [&](double x, double y) -> std::optional<ImVec2> {
    auto sp = vp.surfacePoint(view, x, y);
    if (!sp) return std::nullopt;
    auto uv = Viewport3D::project(viewProj, *sp);
    if (!uv) return std::nullopt;
    return ImVec2(r0.x + uv->x * (r1.x - r0.x), r0.y + uv->y * (r1.y - r0.y));
  };
  const auto knob = stamp::knobPosition(frame);
  const std::optional<ImVec2> centreAt = onScreen(p.x, p.y), knobAt = onScreen(knob[0], knob[1]);
  screen_.reset();
  if (centreAt && knobAt) screen_ = Screen{centreAt->x, centreAt->y, knobAt->x, knobAt->y};

  if (dragging_ == Grip::None) {
    hovered_ = Grip::None;
    const auto near = [&](const std::optional<ImVec2>& at, float& best) {
      if (!at) return false;
      const float dx = at->x - io.MousePos.x, dy = at->y - io.MousePos.y, d2 = dx * dx + dy * dy;
      if (d2 > best) return false;
      best = d2;
      return true;
    };
    float best = kGrabRadius * kGrabRadius;
    if (ui.viewportHovered) {
      if (near(centreAt, best)) hovered_ = Grip::Centre;
      if (near(knobAt, best)) hovered_ = Grip::Knob;
    }
  }

  const float u = (io.MousePos.x - r0.x) / std::max(r1.x - r0.x, 1.0f);
  const float w = (io.MousePos.y - r0.y) / std::max(r1.y - r0.y, 1.0f);
  const auto pickWorld = [&]() -> std::optional<glm::dvec2> {
    auto hit = vp.pick(view, aspect, u, w);
    if (!hit) return std::nullopt;
    return vp.worldMetres(*hit);
  };
  if (ui.viewportHovered && ImGui::IsMouseClicked(0) && hovered_ != Grip::None) {
    dragging_ = hovered_;
    if (dragging_ == Grip::Centre) {
      const auto at = pickWorld();
      grabX_ = at ? p.x - at->x : 0.0;
      grabY_ = at ? p.y - at->y : 0.0;
    }
  }
  if (dragging_ != Grip::None && ImGui::IsMouseDown(0) && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    if (const auto at = pickWorld()) {
      if (dragging_ == Grip::Centre) m.queue(stamp_edit::move(nodeId_, at->x + grabX_, at->y + grabY_));
      else m.queue(stamp_edit::turnTowards(nodeId_, p, at->x, at->y));
    }
  }
  if (ImGui::IsMouseReleased(0) && dragging_ != Grip::None) {
    m.endInteraction();
    dragging_ = Grip::None;
  }

  // The ring, the line to the knob and the two handles, clipped to the view.
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  dl->PushClipRect(r0, r1, true);
  const ImU32 ring = IM_COL32(120, 220, 255, 220), fill = IM_COL32(60, 180, 255, 255), hot = IM_COL32(255, 255, 255, 255),
              rim = IM_COL32(20, 20, 20, 255);
  std::vector<std::optional<ImVec2>> outline;
  for (const stamp::Local& l : stamp::outline(shape, kRingPoints)) {
    const auto q = stamp::toWorld(frame, l.u, l.v);
    outline.push_back(onScreen(q[0], q[1]));
  }
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const auto& a = outline[i];
    const auto& b = outline[(i + 1) % outline.size()];
    if (a && b) dl->AddLine(*a, *b, ring, 2.0f);
  }
  if (centreAt && knobAt) dl->AddLine(*centreAt, *knobAt, ring, 1.5f);
  const auto handle = [&](const std::optional<ImVec2>& at, Grip g, float radius) {
    if (!at) return;
    const bool h = hovered_ == g || dragging_ == g;
    dl->AddCircleFilled(*at, radius + (h ? 2.0f : 0.0f), h ? hot : fill);
    dl->AddCircle(*at, radius + (h ? 2.0f : 0.0f), rim, 0, 1.5f);
  };
  handle(centreAt, Grip::Centre, kHandleRadius);
  handle(knobAt, Grip::Knob, kKnobRadius);
  dl->PopClipRect();
  return dragging_ != Grip::None;
}

}  // namespace orogen::ui
