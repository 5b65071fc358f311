// The editor's frame layout: the splits of editor_layout.hpp (sidebar | 3D view | graph below or beside, with
// draggable splitters between them), the status bar, modals.
// Each panel lives in its own file (panel_*.cpp, declared in panels_internal.hpp).
#include "ui/panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "ui/panels_internal.hpp"

namespace orogen::ui {

using namespace panels;

namespace {

void drawStatusBar(EditorModel& m, const ImVec2& pos, const ImVec2& size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing);
  const EvalStatus es = m.evalStatus();
  const BackgroundTask::State ex = m.exportState();
  if (ex.busy) {
    ImGui::ProgressBar(ex.progress, ImVec2(160, 0), "Exporting...");
  } else if (es.busy && es.runningMilliseconds > 150.0) {
    // Long work (an erosion node): which node, how far, and a way out.
    char label[96];
    std::snprintf(label, sizeof label, "%s %.0f%%", es.node.empty() ? "Generating" : es.node.c_str(),
                  double(es.progress) * 100.0);
    ImGui::ProgressBar(es.progress, ImVec2(160, 0), label);
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) m.cancelEvaluation();
    helpTooltip("Stop this evaluation; the last finished terrain stays on screen");
  } else if (es.busy) {
    ImGui::Text("Generating%s", es.quality == EvalQuality::Preview ? " preview" : "");
  } else if (m.evaluationCancelled()) {
    if (ImGui::SmallButton("Generate")) m.evaluateAgain();
    helpTooltip("The evaluation was cancelled: run it again");
  } else {
    ImGui::Text(m.terrainUpToDate() ? "Ready" : (m.terrain().quality == EvalQuality::Preview ? "Preview" : "Ready"));
  }
  if (!m.shownOutput().empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.5f, 0.8f, 1.0f, 1.0f), "showing %s", m.shownOutput().text().c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) m.showOutput({});
    helpTooltip("Show the final terrain again");
  }
  ImGui::SameLine(std::max(ImGui::GetCursorPosX() + 10.0f, 260.0f));
  ImGui::Text("eval %.0f ms | edit to screen %.0f ms", m.terrain().evalMilliseconds, m.lastLatencyMilliseconds());
  ImGui::SameLine();
  ImGui::Text("| %s", m.dirty() ? "unsaved changes *" : "saved");
  if (!m.statusMessage().empty()) {
    ImGui::SameLine();
    if (m.statusIsError())
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "| %s", m.statusMessage().c_str());
    else
      ImGui::Text("| %s", m.statusMessage().c_str());
  }
  ImGui::End();
}


// Places the next window exactly on `r` (a layout rect: no move, no resize; a window smaller than ImGui's
// minimum size is allowed, so the rects stay apart in a tiny window).
void placeNextWindow(const LayoutRect& r) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(std::max(r.w, 1.0f), std::max(r.h, 1.0f)));
}
constexpr ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse;

// A splitter bar over `r` (`betweenColumns`: it separates left from right and is dragged sideways); true
// while it is being dragged. `grab`: where the press fell from the bar's middle (set on the press), so the
// bar keeps its place under the mouse instead of jumping its middle there.
bool splitterBar(const char* id, const LayoutRect& r, bool betweenColumns, float& grab) {
  if (r.empty()) return false;
  placeNextWindow(r);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  ImGui::Begin(id, nullptr,
               kFixedWindow | ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoNav);
  ImGui::InvisibleButton("##bar", ImVec2(std::max(r.w, 1.0f), std::max(r.h, 1.0f)));
  const bool active = ImGui::IsItemActive(), hovered = ImGui::IsItemHovered();
  if (ImGui::IsItemActivated()) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    grab = betweenColumns ? mouse.x - (r.x + r.w * 0.5f) : mouse.y - (r.y + r.h * 0.5f);
  }
  if (active || hovered) ImGui::SetMouseCursor(betweenColumns ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
  const ImGuiCol col = active ? ImGuiCol_SeparatorActive : hovered ? ImGuiCol_SeparatorHovered : ImGuiCol_Separator;
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(r.x, r.y), ImVec2(r.right(), r.bottom()), ImGui::GetColorU32(col));
  ImGui::End();
  ImGui::PopStyleVar(3);
  return active;
}

// The sidebar: the stack, parameters and the other panels, one below the other.
void drawSidebar(EditorModel& m, UiState& ui, const Viewport3D& vp, const LayoutRect& r) {
  placeNextWindow(r);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  ImGui::Begin("Sidebar", nullptr, kFixedWindow | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PopStyleVar();
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  if (ImGui::CollapsingHeader("Stack", ImGuiTreeNodeFlags_DefaultOpen)) drawStack(m, ui);
  if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) drawParameters(m, ui);
  if (ImGui::CollapsingHeader("Terrain", ImGuiTreeNodeFlags_DefaultOpen)) drawTerrain(m, ui);
  if (ImGui::CollapsingHeader("Materials")) drawMaterials(m, ui);
  if (ImGui::CollapsingHeader("View")) drawView(m, ui);
  if (ImGui::CollapsingHeader("Info", ImGuiTreeNodeFlags_DefaultOpen)) drawInfo(m, ui, vp);
  if (ImGui::CollapsingHeader("History", ImGuiTreeNodeFlags_DefaultOpen)) drawHistory(m, ui);
  ImGui::PopItemWidth();
  ImGui::End();
}

// The 3D view's rect: a transparent window (the picture is blitted underneath the UI, window_renderer.hpp)
// whose button takes the mouse for the camera and the path editor; the error or wait text over it.
void drawViewWindow(EditorModel& m, UiState& ui, const Viewport3D& vp, const LayoutRect& r) {
  const ImVec2 vpPos(r.x, r.y), vpSize(r.w, r.h);
  placeNextWindow(r);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  ImGui::Begin("##viewport", nullptr,
               kFixedWindow | ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::InvisibleButton("##view3d", ImVec2(std::max(vpSize.x, 1.0f), std::max(vpSize.y, 1.0f)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  ui.viewportActive = ImGui::IsItemActive() && !r.empty();
  ui.viewportHovered = (ImGui::IsItemHovered() && !r.empty()) || ui.viewportActive;
  if (const Error* e = m.evaluationError()) {
    // A failing node (e.g. an image whose file is missing): say so over the last good terrain, or alone.
    ImGui::SetCursorPos(ImVec2(20, 20));
    ImGui::PushTextWrapPos(std::max(vpSize.x - 40.0f, 200.0f));
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "The terrain could not be generated:\n%s%s",
                       e->describe().c_str(), vp.hasTerrain() ? "\n(showing the last terrain that worked)" : "");
    ImGui::PopTextWrapPos();
  } else if (!vp.hasTerrain()) {
    ImGui::SetCursorPos(ImVec2(20, 20));
    ImGui::TextDisabled("Generating terrain...");
  }
  drawCompareOverlay(ui, vpPos, vpSize);
  ImGui::End();
  ImGui::PopStyleVar(2);
  drawCompare(m, ui, vpPos);
  drawHistoryBanner(m, ImVec2(vpPos.x + 10.0f, vpPos.y + 10.0f));
  const ImVec2 fs = ImGui::GetIO().DisplayFramebufferScale;
  ui.viewX = vpPos.x * fs.x;
  ui.viewY = vpPos.y * fs.y;
  ui.viewW = vpSize.x * fs.x;
  ui.viewH = vpSize.y * fs.y;
}

// The graph canvas in its own split (below or beside the 3D view, never over it); its title bar's x closes
// it (View > Graph canvas brings it back).
void drawGraphWindow(EditorModel& m, UiState& ui, const LayoutRect& r) {
  // Too small for its title bar and a canvas (a tiny main window): the split stays empty.
  if (r.h < ImGui::GetFrameHeight() * 2.0f || r.w < ImGui::GetFrameHeight() * 2.0f) {
    ui.graph.focused = false;
    return;
  }
  placeNextWindow(r);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(2, 2));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
  ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(22, 24, 28, 255));  // the canvas's background
  if (ImGui::Begin("Graph", &ui.graph.visible,
                   kFixedWindow | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                       ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoBringToFrontOnFocus))
    drawGraphCanvas(m, ui);
  else
    ui.graph.focused = false;
  ImGui::End();
  ImGui::PopStyleColor();
  ImGui::PopStyleVar(2);
}

}  // namespace

void confirmUnsaved(EditorModel& model, UiState& ui, std::function<void()> action) {
  if (!model.dirty()) {
    model.queue(std::move(action));
    return;
  }
  ui.afterConfirm = std::move(action);
  ui.openConfirmPopup = true;
}

void drawEditor(EditorModel& m, UiState& ui, UiRequests& req, const Viewport3D& vp,
                const std::function<Document()>& makeDefault) {
  ui.sliderActive = false;
  handleShortcuts(m, ui, req, makeDefault);
  drawMenuBar(m, ui, req, makeDefault);

  // The splits (editor_layout.hpp): sidebar | 3D view | graph below or beside, tiling the window between the
  // menu and status bars. The splitters are dragged first, so this frame's panels already use the new splits.
  const ImGuiViewport* mv = ImGui::GetMainViewport();
  const float statusH = ImGui::GetFrameHeight() + ImGui::GetStyle().WindowPadding.y * 2.0f;
  const ImVec2 work = mv->WorkPos, size = mv->WorkSize;
  const float scale = ImGui::GetIO().FontGlobalScale;
  LayoutSplits& splits = m.settings().layout;
  splits.graphVisible = ui.graph.visible;
  const LayoutRect area{work.x, work.y, size.x, std::max(size.y - statusH, 0.0f)};
  ui.layout = layoutEditor(area, splits, scale);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (splitterBar("##split-sidebar", ui.layout.sidebarSplitter, true, ui.splitterGrab[0]))
    splits = dragSidebarSplitter(area, splits, mouse.x - ui.splitterGrab[0], scale);
  const bool beside = splits.graphPlace == GraphPlace::Beside;
  if (splits.graphVisible && splitterBar("##split-graph", ui.layout.graphSplitter, beside, ui.splitterGrab[1]))
    splits = dragGraphSplitter(area, splits, mouse.x - (beside ? ui.splitterGrab[1] : 0.0f),
                               mouse.y - (beside ? 0.0f : ui.splitterGrab[1]), scale);
  ui.layout = layoutEditor(area, splits, scale);
  const EditorLayout& L = ui.layout;

  drawSidebar(m, ui, vp, L.sidebar);
  drawViewWindow(m, ui, vp, L.view);
  if (ui.graph.visible)
    drawGraphWindow(m, ui, L.graph);
  else
    ui.graph.focused = false;

  if (auto st = m.takeExportResult(); st && !*st) showError(ui, "Export failed", st->error().describe());
  drawStatusBar(m, ImVec2(work.x, work.y + size.y - statusH), ImVec2(size.x, statusH));
  drawModals(m, ui, req);

  // A slider drag: previews while held, one undo step and a full-resolution result on release.
  m.setInteracting(ui.sliderActive);
}

}  // namespace orogen::ui
