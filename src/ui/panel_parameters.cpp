// The selected node's parameters (from its ParamSpec table) and its input/mask links.
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include "core/node.hpp"
#include "ui/brush_editor.hpp"
#include "ui/edit_commands.hpp"

namespace orogen::ui::panels {

namespace {

// "Name (id)" for a node's height, "Name (id) : port" for its other outputs.
std::string linkDisplay(const Node& n, std::string_view port) {
  std::string s = nodeDisplay(n) + " (" + n.id + ")";
  if (!port.empty() && port != kHeightPort) s += " : " + std::string(port);
  return s;
}

// A picker for one input slot: every output port of every other node that does not depend on this one (a
// link from those would form a cycle).
void drawLinkCombo(EditorModel& m, const Node& node, const InputSpec& slot) {
  const Document& doc = m.document();
  const PortRef& current = node.link(slot.key);
  const Node* cur = current.empty() ? nullptr : doc.findNode(current.node);
  const char* emptyName = "(none)";
  const std::string preview = cur ? linkDisplay(*cur, current.port) : std::string(emptyName);
  const std::string label(slot.label);
  if (ImGui::BeginCombo(label.c_str(), preview.c_str())) {
    if (ImGui::Selectable(emptyName, current.empty())) m.queue(cmd::setLink(node.id, slot.key, {}));
    for (int i = 0; i < int(doc.nodes.size()); ++i) {
      const Node& o = doc.nodes[std::size_t(i)];
      if (o.id == node.id || doc.dependsOn(o.id, node.id)) continue;
      for (const PortSpec& port : o.type->outputs()) {
        const PortRef ref = PortRef::to(o.id, port.name);
        ImGui::PushID(i);
        if (ImGui::Selectable(linkDisplay(o, port.name).c_str(), current == ref))
          m.queue(cmd::setLink(node.id, slot.key, ref));
        if (ImGui::IsItemHovered() && !port.help.empty()) ImGui::SetTooltip("%s", std::string(port.help).c_str());
        ImGui::PopID();
      }
    }
    ImGui::EndCombo();
  }
  helpTooltip(std::string(slot.help).c_str());
}

// The map driving a per-sample parameter (the "Map" popup beside its slider): a source picker like an input's,
// and the values where the map is 0 and 1.
void drawDriverEditor(EditorModel& m, const Node& node, const ParamSpec& spec) {
  const Document& doc = m.document();
  const std::string key(spec.key);
  const ParamDriver* cur = node.params.driver(key);
  ParamDriver d = cur ? *cur : ParamDriver{{}, spec.min, node.params.get(key)};
  const Node* src = d.empty() ? nullptr : doc.findNode(d.link.node);
  const std::string preview = src ? linkDisplay(*src, d.link.port) : std::string("(none: the slider's value)");
  if (ImGui::BeginCombo("Map", preview.c_str())) {
    if (ImGui::Selectable("(none: the slider's value)", d.empty())) m.queue(cmd::setDriver(node.id, key, {}));
    for (int i = 0; i < int(doc.nodes.size()); ++i) {
      const Node& o = doc.nodes[std::size_t(i)];
      if (o.id == node.id || doc.dependsOn(o.id, node.id)) continue;
      for (const PortSpec& port : o.type->outputs()) {
        ParamDriver next = d;
        next.link = PortRef::to(o.id, port.name);
        ImGui::PushID(i);
        if (ImGui::Selectable(linkDisplay(o, port.name).c_str(), d.link == next.link))
          m.queue(cmd::setDriver(node.id, key, next));
        ImGui::PopID();
      }
    }
    ImGui::EndCombo();
  }
  helpTooltip("Drive this parameter by a map: at each sample its value is\n"
              "the value at 0 + (the value at 1 - the value at 0) x the map");
  if (d.empty()) return;
  ParamDriver next = d;
  bool changed = ImGui::SliderScalar("Value at 0", ImGuiDataType_Double, &next.min, &spec.min, &spec.max, "%.3f",
                                     ImGuiSliderFlags_AlwaysClamp);
  changed |= ImGui::SliderScalar("Value at 1", ImGuiDataType_Double, &next.max, &spec.min, &spec.max, "%.3f",
                                 ImGuiSliderFlags_AlwaysClamp);
  if (changed && !(next == d)) m.queue(cmd::setDriver(node.id, key, next, cmd::Merge::Drag));
}

// Which of this node's outputs the viewport and the 2D preview show (or the final terrain).
void drawShowOutputCombo(EditorModel& m, const Node& node) {
  const PortRef& shown = m.shownOutput();
  const bool mine = !shown.empty() && shown.node == node.id;
  const std::string preview = mine ? std::string(node.type->outputs()[std::size_t(node.type->outputIndex(shown.port))].label)
                                   : std::string("(final terrain)");
  if (ImGui::BeginCombo("Show", preview.c_str())) {
    if (ImGui::Selectable("(final terrain)", !mine)) m.showOutput({});
    for (const PortSpec& port : node.type->outputs()) {
      const PortRef ref = PortRef::to(node.id, port.name);
      if (ImGui::Selectable(std::string(port.label).c_str(), mine && shown == ref)) m.showOutput(ref);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(port.help).c_str());
    }
    ImGui::EndCombo();
  }
  helpTooltip("Show one of this node's outputs in the 3D view and the 2D preview instead of the final terrain");
}

}  // namespace

void drawParameters(EditorModel& m, UiState& ui) {
  const Node* node = m.selectedNode();
  if (!node) {
    ImGui::TextDisabled("Select a node in the stack.");
    return;
  }
  ImGui::Text("%s", nodeDisplay(*node).c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("(%s, id %s)", std::string(node->typeName()).c_str(), node->id.c_str());
  if (node->type) ImGui::TextWrapped("%s", std::string(node->type->help()).c_str());
  if (const Error* err = m.evaluationError(); err && err->context().node == node->id) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", err->describe().c_str());
    ImGui::PopStyleColor();
  }
  if (node->type && (node->type->type() == "sculpt" || node->type->type() == "paint"))  // brushing in the 3D view
    drawBrushSettings(ui.brush, node->type->type() == "sculpt" ? sculpt::StrokeSet::Sculpt : sculpt::StrokeSet::Paint,
                      m.document().terrain.sizeMetres, ui.brushReport);
  const ParamSet& ps = node->params;
  const auto schema = ps.schema();
  ImGui::PushItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - 150.0f * ImGui::GetIO().FontGlobalScale));
  for (std::size_t i = 0; i < schema.size(); ++i) {
    const ParamSpec& spec = schema[i];
    const std::string key(spec.key), label(spec.label);
    const std::string tip = std::string(spec.help) + (spec.help.empty() ? "" : "\n") + spec.allowedRange() +
                            (spec.type == ParamType::Float || spec.type == ParamType::Int ? "\nCtrl+click to type" : "");
    const double value = ps.values()[i];
    ImGui::PushID(key.c_str());
    switch (spec.type) {
      case ParamType::Float: {
        double v = value;
        std::string fmt = "%.3f";
        if (!spec.unit.empty()) fmt += " " + std::string(spec.unit);
        if (ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &v, &spec.min, &spec.max, fmt.c_str(),
                                ImGuiSliderFlags_AlwaysClamp) && v != value)
          m.queue(cmd::setParam(node->id, key, v, cmd::Merge::Drag));
        trackSlider(ui, m);
        if (spec.perSample) {  // a map may drive it: the socket beside the slider
          ImGui::SameLine();
          if (ImGui::SmallButton(ps.driver(i) ? "Map*" : "Map")) ImGui::OpenPopup("driver");
          helpTooltip(ps.driver(i) ? "Driven by a map (click to change)" : "Drive this parameter by a map");
          if (ImGui::BeginPopup("driver")) {
            drawDriverEditor(m, *node, spec);
            if (ImGui::IsMouseReleased(0)) m.endInteraction();
            ImGui::EndPopup();
          }
        }
        break;
      }
      case ParamType::Int: {
        if (spec.isSeed) {
          // Seed parameters span the file's whole range (params.cpp seedParam: 0..4294967295).
          if (auto s = seedControl(label.c_str(), "Dice", std::uint32_t(value), ui, m))
            m.queue(cmd::setParam(node->id, key, double(s->value), s->merge));
        } else {
          int v = int(value);
          if (ImGui::SliderInt(label.c_str(), &v, int(spec.min), int(spec.max), "%d", ImGuiSliderFlags_AlwaysClamp) &&
              v != int(value))
            m.queue(cmd::setParam(node->id, key, double(v), cmd::Merge::Drag));
          trackSlider(ui, m);
        }
        break;
      }
      case ParamType::Bool: {
        bool v = value != 0.0;
        if (ImGui::Checkbox(label.c_str(), &v)) m.queue(cmd::setParam(node->id, key, v ? 1.0 : 0.0));
        break;
      }
      case ParamType::Enum: {
        const int cur = int(value);
        const std::string prev = cur >= 0 && cur < int(spec.choices.size()) ? std::string(spec.choices[std::size_t(cur)]) : "?";
        if (ImGui::BeginCombo(label.c_str(), prev.c_str())) {
          for (std::size_t c = 0; c < spec.choices.size(); ++c)
            if (ImGui::Selectable(std::string(spec.choices[c]).c_str(), int(c) == cur))
              m.queue(cmd::setParam(node->id, key, double(c)));
          ImGui::EndCombo();
        }
        break;
      }
      case ParamType::Text: {
        std::string text = ps.texts()[i];
        ImGui::InputText(label.c_str(), &text);
        if (ImGui::IsItemDeactivatedAfterEdit()) m.queue(cmd::setText(node->id, key, text));
        break;
      }
    }
    helpTooltip(tip.c_str());
    if (spec.type != ParamType::Text && value != spec.defaultValue) {
      ImGui::SameLine();
      if (ImGui::SmallButton("R")) m.queue(cmd::resetParam(node->id, key));
      helpTooltip("Reset to the default");
    }
    ImGui::PopID();
  }
  ImGui::PopItemWidth();

  if (node->type && node->enabled) drawShowOutputCombo(m, *node);

  if (ImGui::TreeNode("Inputs")) {
    if (node->type)
      for (const InputSpec& slot : node->type->inputs()) drawLinkCombo(m, *node, slot);
    ImGui::TreePop();
  }
}

}  // namespace orogen::ui::panels
