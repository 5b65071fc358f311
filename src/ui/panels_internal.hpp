// The panels of the editor, one file each (panel_*.cpp), and the small helpers they share. Included only by
// the panel files and panels.cpp.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <imgui.h>

#include "core/thumbnail.hpp"
#include "ui/edit_commands.hpp"
#include "ui/panels.hpp"

namespace orogen::ui::panels {

// ---- shared helpers (panel_common.cpp)
void helpTooltip(const char* text);
// Draws `t` into [min, max] (stretched) as grey cells, at most `maxCells` on a side (fewer when the picture
// is small on screen: about one cell per 2 pixels), so many thumbnails stay cheap to draw.
void drawThumbnail(ImDrawList* dl, ImVec2 min, ImVec2 max, const Thumbnail& t, int maxCells = 64);
std::string nodeDisplay(const Node& n);
void openPathDialog(EditorModel& model, UiState& ui, UiState::Dialog d, const std::string& fileName);
void showError(UiState& ui, std::string title, std::string text);
void doUndo(EditorModel& m);
void doRedo(EditorModel& m);
void requestNew(EditorModel& m, UiState& ui, const std::function<Document()>& makeDefault);
void requestSave(EditorModel& m, UiState& ui);
// Call after a slider/drag widget: marks a held slider (previews) and ends the interaction on release.
void trackSlider(UiState& ui, EditorModel& m);

// Seeds: the whole range project files allow.
inline constexpr std::uint32_t kMaxSeed = 4294967295u;
std::uint32_t rollSeed();  // uniform over 0..kMaxSeed
struct SeedEdit {
  std::uint32_t value;
  cmd::Merge merge;  // Drag while typing into the field, Separate for a Dice roll
};
// A seed field (0..4294967295, typed) and a Dice button; returns the edit when the user made one.
std::optional<SeedEdit> seedControl(const char* label, const char* diceLabel, std::uint32_t value, UiState& ui,
                                    EditorModel& m);

// ---- the panels
void drawMenuBar(EditorModel& m, UiState& ui, UiRequests& req, const std::function<Document()>& makeDefault);
void handleShortcuts(EditorModel& m, UiState& ui, UiRequests& req, const std::function<Document()>& makeDefault);
void drawStack(EditorModel& m, UiState& ui);
void drawParameters(EditorModel& m, UiState& ui);
void drawTerrain(EditorModel& m, UiState& ui);
void drawMaterials(EditorModel& m, UiState& ui);
void drawView(EditorModel& m, UiState& ui);
void drawInfo(EditorModel& m, UiState& ui, const Viewport3D& vp);
// The graph canvas inside the current window (panel_graph.cpp).
void drawGraphCanvas(EditorModel& m, UiState& ui);
void drawModals(EditorModel& m, UiState& ui, UiRequests& req);
// The difference legend's place in the 3D view (pixels from its right and top edge) and size (GUI tests look
// for its colours there).
inline constexpr float kLegendRight = 120.0f, kLegendTop = 60.0f, kLegendWidth = 22.0f, kLegendHeight = 240.0f;
// The Compare window (panel_compare.cpp) and what it draws over the 3D view (labels, the difference's legend).
void drawCompare(EditorModel& m, UiState& ui, const ImVec2& viewPos);
void drawCompareOverlay(const UiState& ui, const ImVec2& viewPos, const ImVec2& viewSize);
// The History panel and, while an entry is viewed, the banner over the 3D view (panel_history.cpp).
void drawHistory(EditorModel& m, UiState& ui);
void drawHistoryBanner(EditorModel& m, ImVec2 pos);

}  // namespace orogen::ui::panels
