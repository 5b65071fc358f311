// Materials: the document's material layers (core/materials), bottom (the base) first. Every widget edits a
// copy of the list and queues one cmd::setMaterials; slider drags merge into one undo step per field.
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/materials/materials.hpp"
#include "ui/edit_commands.hpp"

namespace orogen::ui::panels {
namespace {

// Only the characters a layer name allows (it becomes part of the splat-map file names).
int nameFilter(ImGuiInputTextCallbackData* data) {
  const ImWchar c = data->EventChar;
  const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  return ok ? 0 : 1;
}

std::string freshName(const std::vector<MaterialLayer>& layers) {
  for (int n = static_cast<int>(layers.size()) + 1;; ++n) {
    std::string name = "layer-" + std::to_string(n);
    if (std::none_of(layers.begin(), layers.end(), [&](const MaterialLayer& l) { return l.name == name; }))
      return name;
  }
}

std::string portDisplay(const Node& n, std::string_view port) {
  std::string s = nodeDisplay(n) + " (" + n.id + ")";
  if (!port.empty() && port != kHeightPort) s += " : " + std::string(port);
  return s;
}

// Every output port of every node (a layer may read any of them, as --export does).
bool maskCombo(const Document& doc, MaterialLayer& layer) {
  const Node* cur = layer.mask.empty() ? nullptr : doc.findNode(layer.mask.node);
  const std::string preview = cur ? portDisplay(*cur, layer.mask.port) : std::string("(none)");
  bool changed = false;
  if (ImGui::BeginCombo("Mask", preview.c_str())) {
    if (ImGui::Selectable("(none)", layer.mask.empty())) {
      layer.mask = {};
      changed = true;
    }
    for (std::size_t i = 0; i < doc.nodes.size(); ++i) {
      const Node& o = doc.nodes[i];
      if (!o.type) continue;
      for (const PortSpec& port : o.type->outputs()) {
        const PortRef ref = PortRef::to(o.id, port.name);
        ImGui::PushID(int(i));
        if (ImGui::Selectable(portDisplay(o, port.name).c_str(), layer.mask == ref)) {
          layer.mask = ref;
          changed = true;
        }
        if (ImGui::IsItemHovered() && !port.help.empty()) ImGui::SetTooltip("%s", std::string(port.help).c_str());
        ImGui::PopID();
      }
    }
    ImGui::EndCombo();
  }
  helpTooltip("A node output (0..1) that multiplies the layer's coverage, e.g. erosion flow for wet river beds, "
              "deposition for scree, a path for roads. A disabled node: no mask.");
  return changed;
}

const MaterialField* field(std::string_view key) {
  for (const MaterialField& f : materialFields())
    if (f.key == key) return &f;
  return nullptr;
}

// One number field from the table: a drag with the field's range (Ctrl+click types any allowed value).
bool fieldDrag(MaterialLayer& layer, std::string_view key, float speed, const char* format, UiState& ui,
               EditorModel& m, std::string& dragKey, int index) {
  const MaterialField* f = field(key);
  if (!f) return false;
  float v = layer.*f->member;
  const std::string label(f->label);
  const bool changed = ImGui::DragFloat(label.c_str(), &v, speed, f->min, f->max, format, ImGuiSliderFlags_AlwaysClamp);
  trackSlider(ui, m);
  helpTooltip(std::string(f->help).c_str());
  if (changed) {
    layer.*f->member = v;
    dragKey = std::to_string(index) + ":" + std::string(key);
  }
  return changed;
}

}  // namespace

void drawMaterials(EditorModel& m, UiState& ui) {
  const Document& doc = m.document();
  const std::vector<MaterialLayer>& current = doc.materials;
  std::vector<MaterialLayer> next = current;
  std::string dragKey;  // non-empty while one field is dragged or typed into: its frames merge into one step
  bool structural = false;  // add, remove, move: a step of its own

  if (current.empty()) ImGui::TextDisabled("No layers: the view uses the palette (View panel).");
  int remove = -1, moveFrom = -1, moveBy = 0;
  for (std::size_t i = 0; i < current.size(); ++i) {
    const int index = int(i);
    MaterialLayer& layer = next[i];
    ImGui::PushID(index);
    ImGui::ColorButton("##swatch", ImVec4(layer.colour[0], layer.colour[1], layer.colour[2], 1.0f),
                       ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker, ImVec2(ImGui::GetFrameHeight(), ImGui::GetFrameHeight()));
    ImGui::SameLine();
    const std::string title = layer.name + (i == 0 ? "  (base)" : "") + "###layer";
    const bool open = ImGui::TreeNode(title.c_str());
    ImGui::SameLine();
    ImGui::BeginDisabled(i == 0);
    if (ImGui::SmallButton("Up")) moveFrom = index, moveBy = -1;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(i + 1 == current.size());
    if (ImGui::SmallButton("Down")) moveFrom = index, moveBy = 1;
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::SmallButton("Remove")) remove = index;
    if (open) {
      std::string name = layer.name;
      if (ImGui::InputText("Name", &name, ImGuiInputTextFlags_CallbackCharFilter, nameFilter)) {
        const bool unique = std::none_of(current.begin(), current.end(), [&](const MaterialLayer& o) {
          return &o != &current[i] && o.name == name;
        });
        if (isValidMaterialName(name) && unique) {
          layer.name = name;
          dragKey = std::to_string(index) + ":name";
        }
      }
      helpTooltip("1-40 letters, digits, '_' or '-', unique: the splat-map files are named after it");
      if (ImGui::ColorEdit3("Colour", layer.colour.data(), ImGuiColorEditFlags_Float)) dragKey = std::to_string(index) + ":colour";
      trackSlider(ui, m);
      fieldDrag(layer, "tint", 0.005f, "%.2f", ui, m, dragKey, index);
      if (i == 0) {
        ImGui::TextDisabled("The base layer takes whatever the layers above leave.");
      } else {
        ImGui::Separator();
        ImGui::TextDisabled("Height");
        fieldDrag(layer, "height-min-m", 5.0f, "%.0f m", ui, m, dragKey, index);
        fieldDrag(layer, "height-max-m", 5.0f, "%.0f m", ui, m, dragKey, index);
        fieldDrag(layer, "height-soft-m", 1.0f, "%.0f m", ui, m, dragKey, index);
        ImGui::Separator();
        ImGui::TextDisabled("Slope");
        fieldDrag(layer, "slope-min-deg", 0.2f, "%.1f deg", ui, m, dragKey, index);
        fieldDrag(layer, "slope-max-deg", 0.2f, "%.1f deg", ui, m, dragKey, index);
        fieldDrag(layer, "slope-soft-deg", 0.1f, "%.1f deg", ui, m, dragKey, index);
        ImGui::Separator();
        ImGui::TextDisabled("Mask and breakup");
        if (maskCombo(doc, layer)) structural = true;
        if (ImGui::Checkbox("Invert mask", &layer.invertMask)) structural = true;
        fieldDrag(layer, "noise", 0.005f, "%.2f", ui, m, dragKey, index);
        fieldDrag(layer, "noise-scale-m", 0.5f, "%.1f m", ui, m, dragKey, index);
        fieldDrag(layer, "opacity", 0.005f, "%.2f", ui, m, dragKey, index);
      }
      // Keep each range ordered while its ends are dragged past each other.
      if (layer.heightMinMetres > layer.heightMaxMetres) {
        if (dragKey.ends_with("height-min-m")) layer.heightMaxMetres = layer.heightMinMetres;
        else layer.heightMinMetres = layer.heightMaxMetres;
      }
      if (layer.slopeMinDegrees > layer.slopeMaxDegrees) {
        if (dragKey.ends_with("slope-min-deg")) layer.slopeMaxDegrees = layer.slopeMinDegrees;
        else layer.slopeMinDegrees = layer.slopeMaxDegrees;
      }
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
  if (remove >= 0) {
    next.erase(next.begin() + remove);
    structural = true;
  } else if (moveFrom >= 0) {
    std::swap(next[std::size_t(moveFrom)], next[std::size_t(moveFrom + moveBy)]);
    structural = true;
  }
  if (next.size() < kMaxMaterialLayers && ImGui::Button("Add layer")) {
    MaterialLayer layer;
    layer.name = freshName(next);
    if (!next.empty()) layer.slopeMinDegrees = 35.0f;  // a useful start: rock on steep ground
    next.push_back(std::move(layer));
    structural = true;
  }
  helpTooltip("A new layer on top: later layers cover earlier ones by their coverage");
  if (!(next == current)) m.queue(cmd::setMaterials(std::move(next), structural ? std::string() : dragKey));
}

}  // namespace orogen::ui::panels
