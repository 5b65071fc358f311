// Small pieces the panels share: tooltips, path dialogs, error modals, undo/redo/new/save requests.
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

namespace orogen::ui::panels {

void helpTooltip(const char* text) {
  if (text && *text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

void drawThumbnail(ImDrawList* dl, ImVec2 min, ImVec2 max, const Thumbnail& t, int maxCells) {
  if (t.width < 1 || t.height < 1 || max.x <= min.x || max.y <= min.y) return;
  const float w = max.x - min.x, h = max.y - min.y;
  const int cx = std::clamp(std::min({t.width, maxCells, int(w / 2.0f)}), 1, t.width);
  const int cy = std::clamp(std::min({t.height, maxCells, int(h / 2.0f)}), 1, t.height);
  for (int y = 0; y < cy; ++y) {
    const float y0 = min.y + h * float(y) / float(cy), y1 = min.y + h * float(y + 1) / float(cy);
    const int ty = y * t.height / cy;
    for (int x = 0; x < cx; ++x) {
      const std::uint8_t g = t.at(x * t.width / cx, ty);
      dl->AddRectFilled(ImVec2(min.x + w * float(x) / float(cx), y0), ImVec2(min.x + w * float(x + 1) / float(cx), y1),
                        IM_COL32(g, g, g, 255));
    }
  }
}

std::string nodeDisplay(const Node& n) { return n.name.empty() ? n.id : n.name; }

void openPathDialog(EditorModel& model, UiState& ui, UiState::Dialog d, const std::string& fileName) {
  ui.dialog = d;
  ui.openDialogPopup = true;
  std::string folder = model.settings().lastFolder;
  if (folder.empty()) folder = std::filesystem::current_path().string();
  ui.pathBuffer = (std::filesystem::path(folder) / fileName).string();
}

void showError(UiState& ui, std::string title, std::string text) {
  ui.errorTitle = std::move(title);
  ui.errorText = std::move(text);
  ui.openErrorPopup = true;
}

void doUndo(EditorModel& m) { m.queue([&m] { m.undo(); }); }
void doRedo(EditorModel& m) { m.queue([&m] { m.redo(); }); }

void requestNew(EditorModel& m, UiState& ui, const std::function<Document()>& makeDefault) {
  confirmUnsaved(m, ui, [&m, makeDefault] {
    m.newDocument(makeDefault());
    m.setStatus("New terrain");
  });
}

void requestSave(EditorModel& m, UiState& ui) {
  if (m.projectPath().empty()) {
    openPathDialog(m, ui, UiState::Dialog::SaveAs, "terrain.xml");
    return;
  }
  m.queue([&m, &ui] {
    if (auto st = m.save(); !st) showError(ui, "Save failed", st.error().describe());
  });
}

namespace {
std::mt19937& rng() {
  static std::mt19937 r{std::random_device{}()};
  return r;
}
}  // namespace

void trackSlider(UiState& ui, EditorModel& m) {
  if (ImGui::IsItemActive()) ui.sliderActive = true;
  if (ImGui::IsItemDeactivated()) m.queue([&m] { m.endInteraction(); });
}

std::uint32_t rollSeed() { return std::uniform_int_distribution<std::uint32_t>(0, kMaxSeed)(rng()); }

std::optional<SeedEdit> seedControl(const char* label, const char* diceLabel, std::uint32_t value, UiState& ui,
                                    EditorModel& m) {
  std::optional<SeedEdit> out;
  // A 64-bit field: it shows 0..4294967295 as typed (an int showed large seeds as negative), and a number
  // typed past the top is clamped to it here instead of wrapping around as a 32-bit field would.
  std::uint64_t v = value;
  if (ImGui::InputScalar(label, ImGuiDataType_U64, &v, nullptr, nullptr, "%llu")) {
    const auto seed = std::uint32_t(std::min<std::uint64_t>(v, kMaxSeed));
    if (seed != value) out = SeedEdit{seed, cmd::Merge::Drag};  // typing: one undo step until focus leaves
  }
  trackSlider(ui, m);
  ImGui::SameLine();
  if (ImGui::SmallButton(diceLabel)) out = SeedEdit{rollSeed(), cmd::Merge::Separate};
  helpTooltip("Roll a random seed (0-4294967295)");
  return out;
}

}  // namespace orogen::ui::panels
