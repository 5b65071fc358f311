// The node stack: add, remove, duplicate, reorder (buttons or drag and drop), enable, rename.
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/node.hpp"
#include "ui/edit_commands.hpp"
#include "ui/graph_canvas.hpp"

namespace orogen::ui::panels {

namespace {

void drawAddMenu(EditorModel& m) {
  if (ImGui::Button("Add")) ImGui::OpenPopup("add-node");
  if (ImGui::BeginPopup("add-node")) {
    for (NodeCategory cat : {NodeCategory::Generator, NodeCategory::Filter, NodeCategory::Combiner}) {
      bool any = false;
      for (const NodeType* t : NodeRegistry::instance().all()) any |= t->category() == cat;
      if (!any) continue;
      ImGui::TextDisabled("%s", std::string(categoryName(cat)).c_str());
      for (const NodeType* t : NodeRegistry::instance().all()) {
        if (t->category() != cat) continue;
        const std::string label = std::string(t->label()) + "##" + std::string(t->type());
        if (ImGui::MenuItem(label.c_str())) {
          const std::string type(t->type());
          m.queue([&m, type] { (void)m.addNode(type); });
        }
        helpTooltip(std::string(t->help()).c_str());
      }
    }
    ImGui::EndPopup();
  }
}

// A picker of what an output reads: any node's output port, or none.
void drawOutputCombo(EditorModel& m, const std::string& name, const PortRef& current) {
  const Document& doc = m.document();
  const Node* cur = current.empty() ? nullptr : doc.findNode(current.node);
  std::string preview = cur ? nodeDisplay(*cur) : std::string("(none: flat)");
  if (cur && !current.port.empty()) preview += " : " + current.port;
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##source", preview.c_str())) {
    if (ImGui::Selectable("(none: flat)", current.empty())) m.queue(cmd::setOutput(name, {}));
    for (int i = 0; i < int(doc.nodes.size()); ++i) {
      const Node& o = doc.nodes[std::size_t(i)];
      for (const PortSpec& port : o.type->outputs()) {
        const PortRef ref = PortRef::to(o.id, port.name);
        std::string label = nodeDisplay(o) + (ref.port.empty() ? "" : " : " + ref.port);
        ImGui::PushID(i);
        if (ImGui::Selectable(label.c_str(), current == ref)) m.queue(cmd::setOutput(name, ref));
        ImGui::PopID();
      }
    }
    ImGui::EndCombo();
  }
}

// The document's outputs: the terrain and the named ones (--export outputs.NAME=FILE), each with what it
// reads; named outputs can be added and removed.
void drawOutputs(EditorModel& m, UiState& ui) {
  if (!ImGui::TreeNode("Outputs")) return;
  const Document& doc = m.document();
  ImGui::TextUnformatted("terrain");
  ImGui::SameLine(110.0f);
  ImGui::PushID("terrain");
  drawOutputCombo(m, {}, doc.output);
  ImGui::PopID();
  for (const NamedOutput& o : doc.namedOutputs) {
    ImGui::PushID(o.name.c_str());
    if (ImGui::SmallButton("x")) m.queue(cmd::removeNamedOutput(o.name));
    helpTooltip("Remove this output");
    ImGui::SameLine();
    ImGui::TextUnformatted(o.name.c_str());
    ImGui::SameLine(110.0f);
    drawOutputCombo(m, o.name, o.link);
    ImGui::PopID();
  }
  ImGui::SetNextItemWidth(120.0f);
  ImGui::InputTextWithHint("##new-output", "name", ui.outputNameBuffer, sizeof ui.outputNameBuffer);
  ImGui::SameLine();
  if (ImGui::Button("Add output") && ui.outputNameBuffer[0]) {
    const Node* sel = m.selectedNode();
    m.queue(cmd::addNamedOutput(ui.outputNameBuffer, sel ? PortRef{sel->id, {}} : PortRef{}));
    ui.outputNameBuffer[0] = '\0';
  }
  helpTooltip("A named output reading the selected node: --export outputs.NAME=FILE writes it");
  ImGui::TreePop();
}

}  // namespace

void drawStack(EditorModel& m, UiState& ui) {
  const Document& doc = m.document();
  drawAddMenu(m);
  ImGui::SameLine();
  const Node* sel = m.selectedNode();
  ImGui::BeginDisabled(!sel);
  if (ImGui::Button("Remove")) m.queue([&m] { (void)m.removeSelected(); });
  ImGui::SameLine();
  if (ImGui::Button("Duplicate")) m.queue([&m] { (void)m.duplicateSelected(); });
  ImGui::SameLine();
  // Up and down go to the row shown above or below (the list is in the graph's order, which can differ from
  // the document's): the node moves to that node's place in the order.
  const std::vector<std::size_t> order = canvas::stackOrder(doc);
  const auto moveToRow = [&](int step) {
    const int at = sel ? doc.indexOf(sel->id) : -1;
    const auto it = std::find(order.begin(), order.end(), std::size_t(at));
    if (it == order.end()) return;
    const std::ptrdiff_t row = (it - order.begin()) + step;
    if (row < 0 || row >= std::ptrdiff_t(order.size())) return;
    m.queue(cmd::moveNode(sel->id, int(order[std::size_t(row)]) - at));
  };
  if (ImGui::ArrowButton("##up", ImGuiDir_Up)) moveToRow(-1);
  helpTooltip("Move up");
  ImGui::SameLine();
  if (ImGui::ArrowButton("##down", ImGuiDir_Down)) moveToRow(+1);
  helpTooltip("Move down");
  ImGui::SameLine();
  if (ImGui::Button("Rename") && sel) {
    ui.renaming = sel->id;
    std::snprintf(ui.renameBuffer, sizeof ui.renameBuffer, "%s", sel->name.c_str());
  }
  ImGui::EndDisabled();

  const float rowH = ImGui::GetFrameHeightWithSpacing();
  const float listH = std::clamp(rowH * float(doc.nodes.size()) + 8.0f, rowH * 3.0f, rowH * 10.0f);
  ImGui::BeginChild("stack-list", ImVec2(0, listH), true);
  // In the graph's order (inputs above their consumers); the terrain's node is marked. Moves act on the
  // document order and never change which node is the terrain (Document::output).
  for (const std::size_t i : order) {
    const Node& n = doc.nodes[i];
    ImGui::PushID(n.id.c_str());
    bool enabled = n.enabled;
    if (ImGui::Checkbox("##on", &enabled)) m.queue(cmd::setEnabled(n.id, enabled));
    helpTooltip("Enabled");
    ImGui::SameLine();
    if (ui.renaming == n.id) {
      ImGui::SetNextItemWidth(-1);
      ImGui::SetKeyboardFocusHere();
      if (ImGui::InputText("##rename", ui.renameBuffer, sizeof ui.renameBuffer,
                           ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
        m.queue(cmd::renameNode(n.id, ui.renameBuffer));
        ui.renaming.clear();
      } else if (ImGui::IsItemDeactivated()) {
        ui.renaming.clear();
      }
    } else {
      const Error* err = m.evaluationError();
      const bool failed = err && err->context().node == n.id;  // this node stopped the evaluation
      const bool terrain = doc.output.node == n.id;
      const std::string label = (failed ? "(!) " : "") + nodeDisplay(n) + "  (" + std::string(n.typeName()) + ")" +
                                (terrain ? "  -> terrain" : "");
      if (failed) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
      const bool clicked =
          ImGui::Selectable(label.c_str(), m.selectedId() == n.id, ImGuiSelectableFlags_AllowDoubleClick);
      if (failed) ImGui::PopStyleColor();
      if (clicked) {
        const std::string id = n.id;
        m.queue([&m, id] { m.select(id); });
        if (ImGui::IsMouseDoubleClicked(0)) {
          ui.renaming = n.id;
          std::snprintf(ui.renameBuffer, sizeof ui.renameBuffer, "%s", n.name.c_str());
        }
      }
      // Drag a row onto another to move the node there (one undoable move).
      if (ImGui::BeginDragDropSource()) {
        const int from = int(i);
        ImGui::SetDragDropPayload("OROGEN_NODE", &from, sizeof from);
        ImGui::Text("Move %s", nodeDisplay(n).c_str());
        ImGui::EndDragDropSource();
      }
      if (ImGui::BeginDragDropTarget()) {
        if (const ImGuiPayload* p = ImGui::AcceptDragDropPayload("OROGEN_NODE")) {
          int from = 0;
          std::memcpy(&from, p->Data, sizeof from);
          if (from != int(i) && from >= 0 && from < int(doc.nodes.size()))
            m.queue(cmd::moveNode(doc.nodes[std::size_t(from)].id, int(i) - from));
        }
        ImGui::EndDragDropTarget();
      }
      if (failed && ImGui::GetDragDropPayload() == nullptr)
        helpTooltip(err->describe().c_str());
      else if (n.type && ImGui::GetDragDropPayload() == nullptr)
        helpTooltip((n.id + ": " + std::string(n.type->help())).c_str());
    }
    ImGui::PopID();
  }
  ImGui::EndChild();
  drawOutputs(m, ui);
}

}  // namespace orogen::ui::panels
