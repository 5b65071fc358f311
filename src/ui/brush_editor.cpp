#include "ui/brush_editor.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "ui/edit_commands.hpp"
#include "ui/editor_model.hpp"
#include "ui/panels.hpp"
#include "ui/viewport.hpp"

namespace orogen::ui {
namespace {

constexpr int kRingSegments = 64;
constexpr std::size_t kMaxDrawnPoints = 4000;  // the stroke's path drawn over the view: its last points

double msBetween(BrushEditor::Clock::time_point a, BrushEditor::Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

sculpt::SampleRect unite(const sculpt::SampleRect& a, const sculpt::SampleRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

std::optional<sculpt::StrokeSet> strokeSetOf(const Node* node) {
  if (!node || !node->type || !node->enabled) return std::nullopt;
  if (node->type->type() == "sculpt") return sculpt::StrokeSet::Sculpt;
  if (node->type->type() == "paint") return sculpt::StrokeSet::Paint;
  return std::nullopt;
}

// The node's own maps from the evaluation on screen (null when it was not evaluated for this node, or is of an
// earlier revision: a stroke, an undo or a redo whose evaluation has not landed yet).
LiveNodeMaps nodeMaps(const EditorModel& m, const std::string& id) {
  const TerrainResult& t = m.terrain();
  if (t.brushNode != id || t.revision != m.history().revision()) return {};
  return {t.brushInput, t.brushOutput};
}

}  // namespace

bool BrushEditor::update(EditorModel& m, UiState& ui, Viewport3D& vp, const ViewSettings& view,
                         Clock::time_point frameStart) {
  uploadedThisFrame_ = false;
  strokeFrame_ = false;
  // A paint stroke's tint stays until the evaluation of its own revision (or a later one) is on screen (or the
  // stroke was refused).
  if (tinted_ && !live_.active() && m.terrain().revision > tintRevision_ && vp.terrainVersion() != liveTerrain_) {
    vp.clearTint();
    tinted_ = false;
  }
  const Node* node = m.selectedNode();
  const std::optional<sculpt::StrokeSet> set = strokeSetOf(node);
  if (!set || !vp.hasTerrain() || !m.shownOutput().node.empty() || !vp.shownMap() ||
      (live_.active() && nodeId_ != node->id)) {
    live_.end();  // a stroke whose node went away is dropped
    if (tinted_) vp.clearTint();
    tinted_ = false;
    nodeId_.clear();
    pending_ = {};
    pendingStride_ = 1;
    return false;
  }
  nodeId_ = node->id;
  ImGuiIO& io = ImGui::GetIO();
  BrushSettings& s = ui.brush;
  const double width = vp.shownMap()->widthMetres();
  if (s.radiusMetres <= 0.0) s.radiusMetres = steppedRadius(s.radiusFor(width), 0);
  const BrushModifiers mods{io.KeyShift, io.KeyCtrl};
  const sculpt::Brush brush = effectiveBrush(s, mods, *set);
  // [ ] (typed characters, whatever the keyboard layout) and Alt + wheel, over the view.
  if (ui.viewportHovered && !io.WantTextInput)
    for (int i = 0; i < io.InputQueueCharacters.Size; ++i) {
      if (io.InputQueueCharacters[i] == '[') s.radiusMetres = steppedRadius(s.radiusMetres, -1);
      if (io.InputQueueCharacters[i] == ']') s.radiusMetres = steppedRadius(s.radiusMetres, 1);
    }
  if (ui.viewportHovered && io.KeyAlt && io.MouseWheel != 0.0f) {
    stepStrength(s, brush, io.MouseWheel);
    io.MouseWheel = 0.0f;  // not a zoom
  }

  const float aspect = ui.viewW / std::max(ui.viewH, 1.0f);
  const ImVec2 fs = io.DisplayFramebufferScale;
  const float u = (io.MousePos.x * fs.x - ui.viewX) / std::max(ui.viewW, 1.0f);
  const float w = (io.MousePos.y * fs.y - ui.viewY) / std::max(ui.viewH, 1.0f);
  std::optional<sculpt::StrokePoint> at;
  if (ui.viewportHovered || live_.active())
    if (auto hit = vp.pick(view, aspect, u, w)) {
      const glm::dvec2 p = vp.worldMetres(*hit);
      at = sculpt::StrokePoint{p.x, p.y};
    }

  if (!live_.active() && ui.viewportHovered && ImGui::IsMouseClicked(0) && at && !io.KeyAlt) {
    live_.begin(s, mods, *set, *at, vp.shownMap(), nodeMaps(m, node->id));
    liveTerrain_ = vp.terrainVersion();
    pending_ = shown_ = {};
    pendingStride_ = shownStride_ = 1;
    if (stats_.strokes == 0 || msBetween(lastPresent_, frameStart) > 1000.0) lastPresent_ = frameStart;
    strokeStart_ = frameStart;
  }
  if (live_.active()) {
    strokeFrame_ = true;
    if (at && ImGui::IsMouseDown(0)) live_.moveTo(*at);
    if (vp.terrainVersion() != liveTerrain_) {  // an evaluation landed mid-stroke: draw on the new terrain
      live_.rebase(vp.shownMap(), nodeMaps(m, node->id));
      liveTerrain_ = vp.terrainVersion();
      pending_ = shown_ = {};
      pendingStride_ = shownStride_ = 1;
    }
    const sculpt::SampleRect r = live_.applyNew(rows_);
    if (!r.empty()) moveFrame_ = frameStart;
    pending_ = unite(pending_, r);
    if (!r.empty()) pendingStride_ = std::max(pendingStride_, live_.stride());
    const bool tint = !pending_.empty() && live_.mask() &&
                      vp.updateTint(*live_.mask(), pending_.x0, pending_.y0, pending_.x1, pending_.y1);
    tinted_ = tinted_ || tint;
    if (tint || (!pending_.empty() && live_.surface() &&
                 vp.updateRegion(live_.surface(), live_.original(), pending_.x0, pending_.y0, pending_.x1, pending_.y1,
                                 pendingStride_))) {
      shown_ = unite(shown_, pending_);
      shownStride_ = std::max(shownStride_, pendingStride_);
      pending_ = {};
      pendingStride_ = 1;
      uploadedThisFrame_ = true;
    }
    if (!ImGui::IsMouseDown(0)) finishStroke(m, vp, node->params.getText("strokes"));
  }
  drawCursor(ui, vp, view, at, live_.active() ? live_.stroke() : makeStroke(s, mods, *set, width));
  return live_.active();
}

void BrushEditor::finishStroke(EditorModel& m, Viewport3D& vp, const std::string& text) {
  auto next = sculpt::appendStroke(live_.set(), text, live_.stroke());
  if (!next) {
    m.setStatus("node '" + nodeId_ + "': parameter 'strokes': " + next.error().describe(), true);
    // Nothing re-evaluates: put the terrain from before the stroke back where the live view changed it.
    if (tinted_) vp.clearTint();
    tinted_ = false;
    // A strided upload wrote block gradients up to a stride beyond its samples: put those back too.
    if (!shown_.empty() && live_.surface() && live_.original()) {
      const int g = shownStride_ > 1 ? shownStride_ : 0, W = live_.original()->width(), H = live_.original()->height();
      vp.updateRegion(live_.original(), live_.surface(), std::max(0, shown_.x0 - g), std::max(0, shown_.y0 - g),
                      std::min(W, shown_.x1 + g), std::min(H, shown_.y1 + g));
    }
  } else {
    m.queue(cmd::setText(nodeId_, "strokes", std::move(*next), cmd::Merge::Separate));
  }
  tintRevision_ = m.history().revision();  // the stroke's own revision comes after it
  stats_.samplesApplied += live_.samplesApplied();
  ++stats_.strokes;
  live_.end();
}

void BrushEditor::presented(Clock::time_point now) {
  if (!strokeFrame_) return;
  const double frame = msBetween(lastPresent_, now);
  ++stats_.frames;
  stats_.strokeMs += msBetween(std::max(lastPresent_, strokeStart_), now);
  stats_.maxFrameMs = std::max(stats_.maxFrameMs, frame);
  lastPresent_ = now;
  if (uploadedThisFrame_) {
    const double lat = msBetween(moveFrame_, now);
    ++stats_.updates;
    stats_.sumLatencyMs += lat;
    stats_.maxLatencyMs = std::max(stats_.maxLatencyMs, lat);
  }
}

std::string BrushEditor::report() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%d strokes, %d frames, %.1f fps (frame max %.1f ms), move to screen mean %.1f ms max %.1f ms over %d "
                "updates, %lld samples applied",
                stats_.strokes, stats_.frames, stats_.fps(), stats_.maxFrameMs, stats_.meanLatencyMs(),
                stats_.maxLatencyMs, stats_.updates, stats_.samplesApplied);
  return buf;
}

void BrushEditor::drawCursor(const UiState& ui, const Viewport3D& vp, const ViewSettings& view,
                             std::optional<sculpt::StrokePoint> at, const sculpt::Stroke& brush) const {
  const ImVec2 fs = ImGui::GetIO().DisplayFramebufferScale;
  const ImVec2 r0(ui.viewX / fs.x, ui.viewY / fs.y), r1((ui.viewX + ui.viewW) / fs.x, (ui.viewY + ui.viewH) / fs.y);
  const float aspect = ui.viewW / std::max(ui.viewH, 1.0f);
  const glm::mat4 viewProj = vp.viewProjection(view, aspect);
  const auto screen = [&](double x, double y) -> std::optional<ImVec2> {
    const auto sp = vp.surfacePoint(view, x, y);
    if (!sp) return std::nullopt;
    const auto uv = Viewport3D::project(viewProj, *sp);
    if (!uv) return std::nullopt;
    return ImVec2(r0.x + uv->x * (r1.x - r0.x), r0.y + uv->y * (r1.y - r0.y));
  };
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  dl->PushClipRect(r0, r1, true);
  // The stroke so far: its path on the surface.
  const auto& pts = live_.active() ? live_.stroke().points : std::vector<sculpt::StrokePoint>{};
  std::vector<ImVec2> path;
  for (std::size_t i = pts.size() > kMaxDrawnPoints ? pts.size() - kMaxDrawnPoints : 0; i < pts.size(); ++i)
    if (auto p = screen(pts[i].x, pts[i].y)) path.push_back(*p);
  if (path.size() > 1) dl->AddPolyline(path.data(), int(path.size()), IM_COL32(255, 200, 40, 160), false, 2.0f);
  // The rings: the radius, and where the falloff begins (the full-strength core).
  if (at) {
    const bool lowers = brush.brush == sculpt::Brush::Raise && brush.strength < 0.0;
    const ImU32 colour = brush.brush == sculpt::Brush::Smooth ? IM_COL32(120, 200, 255, 230)
                         : lowers || brush.brush == sculpt::Brush::Erase ? IM_COL32(255, 120, 100, 230)
                                                                         : IM_COL32(255, 255, 255, 230);
    for (double radius : {brush.radius, brush.radius * (1.0 - brush.falloff)}) {
      if (radius <= 0.0) continue;
      std::vector<ImVec2> ring;
      for (int k = 0; k < kRingSegments; ++k) {
        const double a = 2.0 * 3.14159265358979 * k / kRingSegments;
        if (auto p = screen(at->x + radius * std::cos(a), at->y + radius * std::sin(a))) ring.push_back(*p);
      }
      if (ring.size() > 2) dl->AddPolyline(ring.data(), int(ring.size()), colour, true, radius == brush.radius ? 2.0f : 1.0f);
    }
  }
  dl->PopClipRect();
}

void drawBrushSettings(BrushSettings& s, sculpt::StrokeSet set, double widthMetres, const std::string& report) {
  if (!ImGui::CollapsingHeader("Brush (3D view)", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushID("brush");
  sculpt::Brush& b = set == sculpt::StrokeSet::Sculpt ? s.sculptBrush : s.paintBrush;
  const std::string cur(sculpt::brushName(b));
  if (ImGui::BeginCombo("Brush", cur.c_str())) {
    for (sculpt::Brush o : editorBrushes(set))
      if (ImGui::Selectable(std::string(sculpt::brushName(o)).c_str(), o == b)) b = o;
    ImGui::EndCombo();
  }
  if (s.radiusMetres <= 0.0) s.radiusMetres = steppedRadius(s.radiusFor(widthMetres), 0);
  const double rMin = kMinBrushRadius, rMax = std::max(widthMetres * 0.5, 2.0 * kMinBrushRadius);
  ImGui::SliderScalar("Radius", ImGuiDataType_Double, &s.radiusMetres, &rMin, &rMax, "%.1f m",
                      ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  const double zero = 0.0, one = 1.0, hMax = 1000.0;
  ImGui::SliderScalar("Falloff", ImGuiDataType_Double, &s.falloff, &zero, &one, "%.2f", ImGuiSliderFlags_AlwaysClamp);
  if (b == sculpt::Brush::Raise || b == sculpt::Brush::Roughen)
    ImGui::SliderScalar("Strength", ImGuiDataType_Double, &s.heightMetres, &zero, &hMax, "%.2f m",
                        ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
  else
    ImGui::SliderScalar("Strength", ImGuiDataType_Double, &s.amount, &zero, &one, "%.3f", ImGuiSliderFlags_AlwaysClamp);
  if (b == sculpt::Brush::Flatten) {
    ImGui::Checkbox("Typed height", &s.typedHeight);
    if (s.typedHeight && ImGui::InputDouble("Height (m)", &s.flattenHeight, 1.0, 10.0, "%.2f"))
      s.flattenHeight = std::clamp(s.flattenHeight, -sculpt::kMaxHeightValueMetres, sculpt::kMaxHeightValueMetres);
  }
  if (b == sculpt::Brush::FillHeight || b == sculpt::Brush::FillSlope) {
    ImGui::InputDouble(b == sculpt::Brush::FillSlope ? "Low (deg)" : "Low (m)", &s.low, 1.0, 10.0, "%.1f");
    ImGui::InputDouble(b == sculpt::Brush::FillSlope ? "High (deg)" : "High (m)", &s.high, 1.0, 10.0, "%.1f");
  }
  ImGui::TextDisabled("Drag on the terrain: a stroke (one undo step). Shift: %s, Ctrl: smooth,\n[ ]: radius, "
                      "Alt+wheel: strength.",
                      set == sculpt::StrokeSet::Sculpt ? "lower" : "erase");
  if (!report.empty()) ImGui::TextDisabled("%s", report.c_str());
  ImGui::PopID();
}

}  // namespace orogen::ui
