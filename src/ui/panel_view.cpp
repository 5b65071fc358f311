// View settings: shading, sun, fog, palette, camera reset.
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace orogen::ui::panels {

namespace {

// One widget for one field of the view table (core/view_settings.hpp): its label, range and format.
void drawViewField(const ViewField& f, ViewSettings& v) {
  const std::string label(f.label);
  switch (f.type) {
    case ViewFieldType::Float: {
      float& x = f.number(v);
      const std::string fmt(f.format);
      // The slider spans the field's usual values; a typed value (Ctrl+click) may use the whole allowed range,
      // and is clamped to it, so the project file saved from here always loads again.
      ImGuiSliderFlags flags = f.logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
      ImGui::SliderFloat(label.c_str(), &x, float(f.sliderMin), float(f.sliderMax), fmt.c_str(), flags);
      x = std::clamp(x, float(f.min), float(f.max));
      break;
    }
    case ViewFieldType::Bool: ImGui::Checkbox(label.c_str(), &f.flag(v)); break;
    case ViewFieldType::Colour: ImGui::ColorEdit3(label.c_str(), f.colour(v).data()); break;
    case ViewFieldType::Choice: {
      ShadingMode& mode = f.choice(v);
      if (ImGui::BeginCombo(label.c_str(), std::string(kShadingModeLabels[std::size_t(mode)]).c_str())) {
        for (std::size_t i = 0; i < kShadingModeLabels.size(); ++i)
          if (ImGui::Selectable(std::string(kShadingModeLabels[i]).c_str(), std::size_t(mode) == i))
            mode = ShadingMode(int(i));
        ImGui::EndCombo();
      }
      break;
    }
  }
  if (!f.help.empty()) helpTooltip((std::string(f.help) + "\n" + f.allowedRange()).c_str());
}

}  // namespace

void drawView(EditorModel& m, UiState& ui) {
  (void)ui;
  ViewSettings v = m.view();
  // The common fields first; the palette and thresholds folded away.
  for (const ViewField& f : viewFields())
    if (f.inPanel && f.group != "palette" && f.group != "thresholds") drawViewField(f, v);
  // The sun by the hour: moves it across the sky (east at 6, south at noon, west at 18) and, through its
  // elevation, warms its light at dawn and dusk.
  float hour = timeOfDay(v);
  if (ImGui::SliderFloat("Time of day", &hour, 6.0f, 18.0f, "%.1f h")) setTimeOfDay(v, hour);
  helpTooltip("moves the sun: sunrise in the east at 6, noon in the south, sunset in the west at 18; sets the sun's "
              "azimuth and elevation, and the light warms at a low sun");
  if (ImGui::TreeNode("Palette and thresholds")) {
    for (const ViewField& f : viewFields())
      if (f.inPanel && (f.group == "palette" || f.group == "thresholds")) drawViewField(f, v);
    ImGui::TreePop();
  }
  if (ImGui::Button("Reset camera")) v.camera = OrbitCamera{};
  ImGui::SameLine();
  if (ImGui::Button("Reset view")) v = ViewSettings{};
  if (!(v == m.view())) m.queue([&m, v] { m.setView(v, true); });
}

}  // namespace orogen::ui::panels
