// Modals: unsaved changes, the file path dialog (open, save as, export), errors, crash recovery.
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "io/export.hpp"

namespace orogen::ui::panels {

void drawModals(EditorModel& m, UiState& ui, UiRequests& req) {
  if (ui.openConfirmPopup) {
    ImGui::OpenPopup("Unsaved changes");
    ui.openConfirmPopup = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", m.projectPath().empty() ? "The terrain" : m.projectPath().filename().c_str());
    if (ImGui::Button("Save")) {
      ImGui::CloseCurrentPopup();
      if (m.projectPath().empty()) {
        // Untitled: ask for a name first; the pending action (quit, open, new) stays in ui.afterConfirm and
        // runs after a successful Save As (below), or is dropped with the document untouched on Cancel.
        openPathDialog(m, ui, UiState::Dialog::SaveAs, "terrain.xml");
      } else {
        m.queue([&m, &ui] {
          if (auto st = m.save(); !st) {
            showError(ui, "Save failed", st.error().describe());
            ui.afterConfirm = nullptr;
          } else if (ui.afterConfirm) {
            auto a = std::move(ui.afterConfirm);
            ui.afterConfirm = nullptr;
            a();
          }
        });
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard changes")) {
      ImGui::CloseCurrentPopup();
      if (ui.afterConfirm) {
        auto a = std::move(ui.afterConfirm);
        ui.afterConfirm = nullptr;
        m.queue(std::move(a));
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      ImGui::CloseCurrentPopup();
      ui.afterConfirm = nullptr;
    }
    ImGui::EndPopup();
  }

  if (ui.openDialogPopup) {
    ImGui::OpenPopup("File");
    ui.openDialogPopup = false;
  }
  if (ImGui::BeginPopupModal("File", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const char* what = ui.dialog == UiState::Dialog::Open             ? "Open project"
                       : ui.dialog == UiState::Dialog::SaveAs         ? "Save project as"
                       : ui.dialog == UiState::Dialog::ExportHeightmap ? "Export heightmap (.png .tif .exr .r16 .raw .asc .obj .glb)"
                                                                       : "Export screenshot (.png)";
    ImGui::Text("%s", what);
    ImGui::SetNextItemWidth(560);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("##path", &ui.pathBuffer, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ui.dialog == UiState::Dialog::ExportHeightmap) {
      ImGui::RadioButton("16-bit", &ui.exportBits, 16);
      ImGui::SameLine();
      ImGui::RadioButton("8-bit", &ui.exportBits, 8);
      ImGui::SameLine();
      ImGui::RadioButton("32-bit float (TIFF)", &ui.exportBits, 32);
      ImGui::TextDisabled("A JSON sidecar (PATH.json) with the scale is written next to it.");
    }
    if (ui.dialog == UiState::Dialog::ExportScreenshot) {
      ImGui::RadioButton("Whole window (UI included)", &ui.shotMode, 0);
      ImGui::SameLine();
      ImGui::RadioButton("3D view at", &ui.shotMode, 1);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(160);
      ImGui::InputInt2("pixels", ui.shotSize);
      ui.shotSize[0] = std::clamp(ui.shotSize[0], 16, 8192);
      ui.shotSize[1] = std::clamp(ui.shotSize[1], 16, 8192);
    }
    if (ImGui::Button("OK") || enter) {
      ImGui::CloseCurrentPopup();
      const std::string path = ui.pathBuffer;
      const UiState::Dialog d = ui.dialog;
      ui.dialog = UiState::Dialog::None;
      if (d == UiState::Dialog::ExportScreenshot) {
        req.screenshot = true;
        req.screenshotPath = path;
        req.shotWidth = ui.shotMode == 1 ? ui.shotSize[0] : 0;
        req.shotHeight = ui.shotMode == 1 ? ui.shotSize[1] : 0;
        m.settings().lastFolder = std::filesystem::path(path).parent_path().string();
      } else {
        m.queue([&m, &ui, path, d] {
          if (d == UiState::Dialog::Open) {
            if (auto st = m.open(path); !st) showError(ui, "Could not open the project", st.error().describe());
          } else if (d == UiState::Dialog::SaveAs) {
            if (auto st = m.saveAs(path); !st) {
              showError(ui, "Save failed", st.error().describe());
              ui.afterConfirm = nullptr;  // the pending action waits for a save that did not happen
            } else if (ui.afterConfirm) {
              auto a = std::move(ui.afterConfirm);
              ui.afterConfirm = nullptr;
              a();
            }
          } else if (d == UiState::Dialog::ExportHeightmap) {
            io::HeightExportOptions o;
            o.bits = ui.exportBits;
            // On a worker: the status bar shows its progress, takeExportResult() its outcome.
            if (auto st = m.startExport(path, o); !st) showError(ui, "Export failed", st.error().describe());
          }
        });
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      ImGui::CloseCurrentPopup();
      ui.dialog = UiState::Dialog::None;
      ui.afterConfirm = nullptr;  // a quit/open waiting for this Save As does not happen; nothing is lost
    }
    ImGui::EndPopup();
  }

  if (ui.openErrorPopup) {
    ImGui::OpenPopup("Error");
    ui.openErrorPopup = false;
  }
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s", ui.errorTitle.c_str());
    ImGui::PushTextWrapPos(600);
    ImGui::TextWrapped("%s", ui.errorText.c_str());
    ImGui::PopTextWrapPos();
    ImGui::TextDisabled("The current terrain was kept.");
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  if (ui.openRecoveryPopup) {
    ImGui::OpenPopup("Restore unsaved work?");
    ui.openRecoveryPopup = false;
  }
  if (ImGui::BeginPopupModal("Restore unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Orogen did not exit cleanly last time. Restore the unsaved terrain it autosaved?");
    if (ImGui::Button("Restore")) {
      ImGui::CloseCurrentPopup();
      m.queue([&m, &ui] {
        if (auto st = m.restoreRecovery(); !st) showError(ui, "Could not restore", st.error().describe());
      });
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      ImGui::CloseCurrentPopup();
      m.queue([&m] { m.discardRecovery(); });
    }
    ImGui::EndPopup();
  }
}

}  // namespace orogen::ui::panels
