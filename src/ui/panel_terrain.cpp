// Terrain settings: resolution, world size, max height, global seed.
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include "core/terrain_size.hpp"
#include "ui/edit_commands.hpp"

namespace orogen::ui::panels {

void drawTerrain(EditorModel& m, UiState& ui) {
  const TerrainSettings& t = m.document().terrain;
  TerrainSettings next = t;
  char sizeLabel[64];
  std::snprintf(sizeLabel, sizeof sizeLabel, "%d x %d", t.width, t.height);
  if (ImGui::BeginCombo("Resolution", sizeLabel)) {
    for (int s : {129, 257, 513, 1025, 2049, 4097}) {
      const std::string l = std::to_string(s) + " x " + std::to_string(s);
      if (ImGui::Selectable(l.c_str(), t.width == s && t.height == s)) next.width = next.height = s;
    }
    ImGui::Separator();
    for (const EnginePreset& p : enginePresets()) {
      const std::string l = std::string(p.name) + "  (" + std::to_string(p.size) + ")";
      if (ImGui::Selectable(l.c_str(), t.width == p.size && t.height == p.size)) next.width = next.height = p.size;
    }
    ImGui::EndCombo();
  }
  int wh[2] = {t.width, t.height};
  if (ImGui::InputInt2("Width x height", wh, ImGuiInputTextFlags_EnterReturnsTrue)) {
    next.width = std::clamp(wh[0], kMinSize, kMaxSize);
    next.height = std::clamp(wh[1], kMinSize, kMaxSize);
  }
  const std::string warning = engineSizeWarning({t.width, t.height});
  if (!warning.empty()) ImGui::TextDisabled("%s", warning.c_str());
  double km = t.sizeMetres / 1000.0;
  const double kmMin = kMinWorldMetres / 1000.0, kmMax = kMaxWorldMetres / 1000.0;  // the file's range
  std::string dragKey;  // non-empty while one field is dragged or typed into: its frames merge into one step
  if (ImGui::DragScalar("World size", ImGuiDataType_Double, &km, 0.05f, &kmMin, &kmMax, "%.2f km",
                        ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic)) {
    next.sizeMetres = km * 1000.0;
    dragKey = "size";
  }
  trackSlider(ui, m);
  double mh = t.maxHeightMetres;
  const double mhMin = kMinMaxHeightMetres, mhMax = kMaxMaxHeightMetres;
  if (ImGui::DragScalar("Max height", ImGuiDataType_Double, &mh, 5.0f, &mhMin, &mhMax, "%.0f m",
                        ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic)) {
    next.maxHeightMetres = mh;
    dragKey = "height";
  }
  trackSlider(ui, m);
  bool sea = t.hasSea;
  if (ImGui::Checkbox("Sea", &sea)) {
    next.hasSea = sea;
    if (sea && !t.hasSea) next.seaLevelMetres = std::clamp(t.seaLevelMetres, 0.0, t.maxHeightMetres);
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Water up to the sea level: drawn in the view, in the sidecar, read by the coast mask");
  if (t.hasSea) {
    ImGui::SameLine();
    double level = t.seaLevelMetres;
    const double lo = kMinSeaLevelMetres, hi = kMaxSeaLevelMetres;
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::DragScalar("##sea-level", ImGuiDataType_Double, &level, 1.0f, &lo, &hi, "sea level %.1f m",
                          ImGuiSliderFlags_AlwaysClamp)) {
      next.seaLevelMetres = level;
      dragKey = "sea";
    }
    trackSlider(ui, m);
  }
  if (auto s = seedControl("Global seed", "Dice##global", t.seed, ui, m)) {
    next.seed = s->value;
    dragKey = s->merge == cmd::Merge::Drag ? "seed" : "";
  }
  if (!(next == t)) m.queue(cmd::setTerrain(next, dragKey));

  const TerrainResult& r = m.terrain();
  const double mpp = t.sizeMetres / double(std::max(t.width - 1, 1));
  ImGui::Text("%.2f m per pixel", mpp);
  if (r.heightmap)
    ImGui::Text("Highest peak %.0f m, lowest %.0f m", double(r.stats.max) * t.maxHeightMetres,
                double(r.stats.min) * t.maxHeightMetres);
}

}  // namespace orogen::ui::panels
