// The main menu bar and the keyboard shortcuts.
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "ui/platform.hpp"

namespace orogen::ui::panels {

void drawMenuBar(EditorModel& m, UiState& ui, UiRequests& req, const std::function<Document()>& makeDefault) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) requestNew(m, ui, makeDefault);
    if (ImGui::MenuItem("Open...", "Ctrl+O"))
      confirmUnsaved(m, ui, [&m, &ui] { openPathDialog(m, ui, UiState::Dialog::Open, ""); });
    if (ImGui::BeginMenu("Open Recent", !m.settings().recentFiles.empty())) {
      for (const std::string& r : m.settings().recentFiles) {
        if (ImGui::MenuItem(r.c_str())) {
          const std::string path = r;
          confirmUnsaved(m, ui, [&m, &ui, path] {
            if (auto st = m.open(path); !st) showError(ui, "Could not open the project", st.error().describe());
          });
        }
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) requestSave(m, ui);
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S"))
      openPathDialog(m, ui, UiState::Dialog::SaveAs,
                     m.projectPath().empty() ? "terrain.xml" : m.projectPath().filename().string());
    ImGui::Separator();
    if (ImGui::MenuItem("Export Heightmap...", nullptr, false, m.terrain().heightmap != nullptr))
      openPathDialog(m, ui, UiState::Dialog::ExportHeightmap, "heightmap.png");
    if (ImGui::MenuItem("Export Screenshot...", "F12"))
      openPathDialog(m, ui, UiState::Dialog::ExportScreenshot, "orogen-screenshot.png");
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) confirmUnsaved(m, ui, [&req] { req.quit = true; });
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string u = m.history().undoDescription(), r = m.history().redoDescription();
    if (ImGui::MenuItem(u.empty() ? "Undo" : ("Undo " + u).c_str(), "Ctrl+Z", false, !u.empty())) doUndo(m);
    if (ImGui::MenuItem(r.empty() ? "Redo" : ("Redo " + r).c_str(), "Ctrl+Shift+Z", false, !r.empty())) doRedo(m);
    ImGui::Separator();
    if (ImGui::MenuItem("Duplicate node", nullptr, false, m.selectedNode() != nullptr))
      m.queue([&m] { (void)m.duplicateSelected(); });
    if (ImGui::MenuItem("Remove node", nullptr, false, m.selectedNode() != nullptr))
      m.queue([&m] { (void)m.removeSelected(); });
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Frame terrain", "F")) req.frameTerrain = true;
    if (ImGui::MenuItem("Compare...", nullptr, ui.compareOpen)) ui.compareOpen = !ui.compareOpen;
    ImGui::MenuItem("Graph canvas", nullptr, &ui.graph.visible);
    bool beside = m.settings().layout.graphPlace == GraphPlace::Beside;  // editor_layout.hpp
    if (ImGui::MenuItem("Graph beside the view", nullptr, &beside, ui.graph.visible))
      m.settings().layout.graphPlace = beside ? GraphPlace::Beside : GraphPlace::Below;
    bool vsync = m.settings().vsync;
    if (ImGui::MenuItem("Vsync", nullptr, &vsync)) {
      m.settings().vsync = vsync;
      req.vsyncChanged = true;
    }
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void handleShortcuts(EditorModel& m, UiState& ui, UiRequests& req, const std::function<Document()>& makeDefault) {
  ImGuiIO& io = ImGui::GetIO();
  const bool anyPopup = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  if (anyPopup) return;
  if (ImGui::IsKeyPressed(key::kF12, false)) {
    req.screenshot = true;
    req.screenshotPath.clear();
    req.shotWidth = req.shotHeight = 0;
  }
  if (io.WantTextInput) return;
  if (io.KeyCtrl) {
    if (ImGui::IsKeyPressed(key::kZ) && !io.KeyShift) doUndo(m);
    if ((ImGui::IsKeyPressed(key::kZ) && io.KeyShift) || ImGui::IsKeyPressed(key::kY)) doRedo(m);
    if (ImGui::IsKeyPressed(key::kS, false)) {
      if (io.KeyShift)
        openPathDialog(m, ui, UiState::Dialog::SaveAs, m.projectPath().empty() ? "terrain.xml" : m.projectPath().filename().string());
      else
        requestSave(m, ui);
    }
    if (ImGui::IsKeyPressed(key::kN, false)) requestNew(m, ui, makeDefault);
    if (ImGui::IsKeyPressed(key::kO, false))
      confirmUnsaved(m, ui, [&m, &ui] { openPathDialog(m, ui, UiState::Dialog::Open, ""); });
    if (ImGui::IsKeyPressed(key::kQ, false)) confirmUnsaved(m, ui, [&req] { req.quit = true; });
  } else if (ImGui::IsKeyPressed(key::kF, false) && !io.WantCaptureKeyboard && !ui.graph.focused) {
    req.frameTerrain = true;
  }
}

}  // namespace orogen::ui::panels
