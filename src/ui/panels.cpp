// The editor's frame layout: sidebar of panels, the transparent viewport window, status bar, modals.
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

  const ImGuiViewport* mv = ImGui::GetMainViewport();
  const float statusH = ImGui::GetFrameHeight() + ImGui::GetStyle().WindowPadding.y * 2.0f;
  const ImVec2 work = mv->WorkPos, size = mv->WorkSize;
  const float sideW = std::min(ui.sidebarWidth * ImGui::GetIO().FontGlobalScale, size.x * 0.5f);
  ImGui::SetNextWindowPos(work);
  ImGui::SetNextWindowSize(ImVec2(sideW, size.y - statusH));
  ImGui::Begin("Sidebar", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoCollapse);
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  if (ImGui::CollapsingHeader("Stack", ImGuiTreeNodeFlags_DefaultOpen)) drawStack(m, ui);
  if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) drawParameters(m, ui);
  if (ImGui::CollapsingHeader("Terrain", ImGuiTreeNodeFlags_DefaultOpen)) drawTerrain(m, ui);
  if (ImGui::CollapsingHeader("Materials")) drawMaterials(m, ui);
  if (ImGui::CollapsingHeader("View")) drawView(m, ui);
  if (ImGui::CollapsingHeader("Info", ImGuiTreeNodeFlags_DefaultOpen)) drawInfo(m, ui, vp);
  if (ImGui::CollapsingHeader("History", ImGuiTreeNodeFlags_DefaultOpen)) drawHistory(m, ui);
  ImGui::PopItemWidth();
  // Drag the sidebar's right edge to resize it.
  ui.sidebarWidth = std::clamp(ImGui::GetWindowWidth() / ImGui::GetIO().FontGlobalScale, 260.0f, 900.0f);
  ImGui::End();

  // The viewport: a transparent window; the 3D picture is blitted underneath the UI (window_renderer.hpp).
  const ImVec2 vpPos(work.x + sideW, work.y), vpSize(size.x - sideW, size.y - statusH);
  ImGui::SetNextWindowPos(vpPos);
  ImGui::SetNextWindowSize(vpSize);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##viewport", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::InvisibleButton("##view3d", ImVec2(std::max(vpSize.x, 1.0f), std::max(vpSize.y, 1.0f)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  ui.viewportActive = ImGui::IsItemActive();
  ui.viewportHovered = ImGui::IsItemHovered() || ui.viewportActive;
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
  ImGui::PopStyleVar();
  drawCompare(m, ui, vpPos);
  drawHistoryBanner(m, ImVec2(vpPos.x + 10.0f, vpPos.y + 10.0f));
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  ui.viewX = vpPos.x * scale.x;
  ui.viewY = vpPos.y * scale.y;
  ui.viewW = vpSize.x * scale.x;
  ui.viewH = vpSize.y * scale.y;

  // The graph canvas: a window over the lower part of the 3D view (moved, resized or closed at will; View >
  // Graph canvas brings it back), back at its place when the main window changes size.
  if (ui.graph.visible) {
    const bool relayout = ui.graph.laidOutFor.x != size.x || ui.graph.laidOutFor.y != size.y;
    ui.graph.laidOutFor = {size.x, size.y};
    const float h = std::round(vpSize.y * 0.4f);
    ImGui::SetNextWindowPos(ImVec2(vpPos.x + 6.0f, vpPos.y + vpSize.y - h - 6.0f), relayout ? ImGuiCond_Always : ImGuiCond_Appearing);
    ImGui::SetNextWindowSize(ImVec2(vpSize.x - 12.0f, h), relayout ? ImGuiCond_Always : ImGuiCond_Appearing);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(2, 2));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(22, 24, 28, 255));  // the canvas's background
    if (ImGui::Begin("Graph", &ui.graph.visible,
                     ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoSavedSettings |
                         ImGuiWindowFlags_NoFocusOnAppearing))
      drawGraphCanvas(m, ui);
    else
      ui.graph.focused = false;
    ImGui::End();
    ImGui::PopStyleColor();
    ImGui::PopStyleVar();
  } else {
    ui.graph.focused = false;
  }

  if (auto st = m.takeExportResult(); st && !*st) showError(ui, "Export failed", st->error().describe());
  drawStatusBar(m, ImVec2(work.x, work.y + size.y - statusH), ImVec2(size.x, statusH));
  drawModals(m, ui, req);

  // A slider drag: previews while held, one undo step and a full-resolution result on release.
  m.setInteracting(ui.sliderActive);
}

}  // namespace orogen::ui
