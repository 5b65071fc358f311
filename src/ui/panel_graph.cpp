// The graph canvas: the document's nodes as boxes (a thumbnail of each output, input and output ports) and
// its links as curves, on Dear ImGui's draw lists. Pan (middle/right drag), zoom (wheel, toward the
// cursor), box select, drag nodes, connect/detach links by dragging between ports, Delete, Ctrl+D, add a
// node from the right-click menu, F frames the graph. Every change is one command (edit_commands.hpp);
// the pure logic (transform, hit tests, link rules) is graph_canvas.hpp.
#include "ui/panel_graph_internal.hpp"
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/graph_layout.hpp"
#include "core/node.hpp"
#include "ui/edit_commands.hpp"
#include "ui/graph_canvas.hpp"
#include "ui/platform.hpp"

namespace orogen::ui::panels {

namespace {

using canvas::PortHit;
using canvas::State;
using namespace graphui;

bool matches(const NodeType& t, const std::string& filter) {
  if (filter.empty()) return true;
  const auto lower = [](std::string_view s) {
    std::string out(s);
    for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
  };
  const std::string f = lower(filter);
  return lower(t.type()).find(f) != std::string::npos || lower(t.label()).find(f) != std::string::npos;
}

// The document the canvas shows: the model's, or a copy with a layout for nodes that have no position yet.
const Document& shownDocument(EditorModel& m, State& st) {
  const std::uint64_t rev = m.history().revision();
  if (rev != st.layoutRevision) {
    st.layoutRevision = rev;
    const auto& nodes = m.document().nodes;
    st.usesLayoutCopy = std::any_of(nodes.begin(), nodes.end(), [](const Node& n) { return !n.placed; });
    if (st.usesLayoutCopy) {
      st.layoutCopy = m.document();
      layoutGraph(st.layoutCopy);
    } else {
      st.layoutCopy = Document{};
    }
  }
  return st.usesLayoutCopy ? st.layoutCopy : m.document();
}

// A canvas edit of a document with unplaced nodes (shown where the layout copy puts them) first places
// them there, in the same undo step, so they do not jump when the edit changes the layout's obstacles.
EditCommand withLayout(const State& st, const Document& doc, EditCommand command) {
  if (!st.usesLayoutCopy) return command;
  std::vector<std::pair<std::string, Vec2>> shown;
  for (const Node& n : doc.nodes)
    if (!n.placed)
      if (const Node* c = st.layoutCopy.findNode(n.id)) shown.emplace_back(n.id, Vec2{c->x, c->y});
  if (shown.empty()) return command;
  std::string description = command.description, mergeKey = command.mergeKey;
  EditCommand both = cmd::sequence(std::move(description), {cmd::moveNodes(std::move(shown)), std::move(command)});
  both.mergeKey = std::move(mergeKey);
  return both;
}

// The add menu: a search field and the matching node types by category; the new node goes where the menu
// opened, at the end of the order (the terrain output stays the same: Document::output names it).
void drawAddMenu(EditorModel& m, State& st) {
  ImGui::SetNextWindowSizeConstraints(ImVec2(240, 0), ImVec2(420, 380));  // a long list scrolls
  if (!ImGui::BeginPopup("graph-add")) return;
  if (st.menuJustOpened) {
    ImGui::SetKeyboardFocusHere();
    st.menuJustOpened = false;
  }
  const bool enter = ImGui::InputTextWithHint("##graph-search", "search node types", &st.search,
                                              ImGuiInputTextFlags_EnterReturnsTrue);
  const NodeType* pick = nullptr;
  const NodeType* first = nullptr;
  for (NodeCategory cat : {NodeCategory::Generator, NodeCategory::Filter, NodeCategory::Combiner}) {
    bool header = false;
    for (const NodeType* t : NodeRegistry::instance().all()) {
      if (t->category() != cat || !matches(*t, st.search)) continue;
      if (!header) {
        ImGui::TextDisabled("%s", std::string(categoryName(cat)).c_str());
        header = true;
      }
      if (!first) first = t;
      const std::string label = std::string(t->label()) + "##graph-" + std::string(t->type());
      if (ImGui::MenuItem(label.c_str())) pick = t;
      helpTooltip(std::string(t->help()).c_str());
    }
  }
  if (!first) ImGui::TextDisabled("no node type matches");
  if (enter && first) pick = first;
  if (pick) {
    auto node = m.document().makeNode(pick->type());
    if (node) {
      Node n = std::move(node).value();
      const Vec2 at = canvas::snapToGrid(st.menuAt);
      n.x = at.x;
      n.y = at.y;
      n.placed = true;
      EditCommand add = withLayout(st, m.document(), cmd::addNode(n, -1));
      m.queue([&m, &st, add, id = n.id] {
        if (m.execute(add)) {
          m.select(id);
          st.selection = {id};
        }
      });
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}


// The selection follows the stack's (EditorModel::select); ids that went away drop out.
void syncSelection(EditorModel& m, State& st, const Document& doc) {
  std::erase_if(st.selection, [&doc](const std::string& id) { return doc.findNode(id) == nullptr; });
  if (m.selectedId() != st.lastPrimary) {
    st.lastPrimary = m.selectedId();
    if (!contains(st.selection, m.selectedId()))
      st.selection = m.selectedId().empty() ? std::vector<std::string>{} : std::vector<std::string>{m.selectedId()};
  }
}

// Pan (middle or right drag) and zoom (wheel, toward the cursor); a right click that did not pan opens the
// add menu where it was.
void handlePanZoomAndMenu(State& st, const ImGuiIO& io, const Frame& f) {
  canvas::View& view = f.view;
  const Vec2 mouse = vec(io.MousePos);
  if (f.hovered && io.MouseWheel != 0.0f) view.zoomAt(mouse, f.origin, std::pow(1.15f, io.MouseWheel));
  if (f.active && (ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f) || ImGui::IsMouseDragging(ImGuiMouseButton_Right, 2.0f)))
    view.pan = {view.pan.x + io.MouseDelta.x, view.pan.y + io.MouseDelta.y};
  if (f.hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Right) && io.MouseDragMaxDistanceSqr[1] < 16.0f &&
      st.drag == State::Drag::None) {
    st.menuAt = f.mc;
    st.search.clear();
    st.menuJustOpened = true;
    ImGui::OpenPopup("graph-add");
  }
}

// A left press on a node: Ctrl toggles it in the selection, else it becomes the selection unless already in
// it; a selected node starts a drag of the whole selection.
void pressNode(EditorModel& m, State& st, const ImGuiIO& io, const Document& doc, int hit) {
  const std::string id = doc.nodes[std::size_t(hit)].id;
  if (io.KeyCtrl) {
    if (contains(st.selection, id))
      std::erase(st.selection, id);
    else
      st.selection.push_back(id);
  } else if (!contains(st.selection, id)) {
    st.selection = {id};
  }
  if (!contains(st.selection, id)) return;
  m.queue([&m, id] { m.select(id); });
  st.drag = State::Drag::Nodes;
  st.dragOrigins.clear();
  for (const std::string& s : st.selection)
    if (const Node* sn = doc.findNode(s)) st.dragOrigins.emplace_back(s, Vec2{sn->x, sn->y});
  // The clicked node first: its snapped position sets the offset of all.
  std::stable_partition(st.dragOrigins.begin(), st.dragOrigins.end(), [&id](const auto& o) { return o.first == id; });
}

// Left button pressed: on a port a link drag (off an input: the link detached, its producer's end fixed), on a
// node select/drag, on empty space a box selection.
void handleLeftPress(EditorModel& m, State& st, const ImGuiIO& io, const Frame& f) {
  if (!(f.hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && st.drag == State::Drag::None)) return;
  const Document& doc = f.doc;
  st.dragStart = f.mc;
  st.dragMoved = false;
  st.detached.reset();
  if (const auto port = canvas::hitPort(doc, f.mc, f.portRadius)) {
    st.drag = State::Drag::Link;
    st.linkFrom = *port;
    if (!port->output && port->node >= 0) {
      const Node& consumer = doc.nodes[std::size_t(port->node)];
      if (const auto from = canvas::producerPort(doc, consumer.link(port->slot))) {
        st.linkFrom = *from;  // dragging the link off its input: the producer's end stays
        st.detached = canvas::LinkHit{port->node, port->slot};
      }
    }
  } else if (const int hit = canvas::hitNode(doc, f.mc); hit >= 0) {
    pressNode(m, st, io, doc, hit);
  } else if (const canvas::Rect out = canvas::outputBox(doc);
             f.mc.x >= out.min.x && f.mc.x <= out.max.x && f.mc.y >= out.min.y && f.mc.y <= out.max.y) {
    st.drag = State::Drag::Output;  // the Output box moves like a node (cmd::moveOutput)
    st.outputOrigin = out.min;
  } else {
    st.drag = State::Drag::Box;
    if (!io.KeyCtrl) st.selection.clear();
  }
}

// Dragging the Output box: snapped to the grid like a node, one undo step for the drag.
void handleOutputDrag(EditorModel& m, State& st, const Frame& f) {
  if (!(st.drag == State::Drag::Output && ImGui::IsMouseDown(ImGuiMouseButton_Left))) return;
  const Vec2 mc = f.mc;
  if (std::hypot(mc.x - st.dragStart.x, mc.y - st.dragStart.y) * f.view.zoom > 3.0f) st.dragMoved = true;
  if (!st.dragMoved) return;
  const Vec2 to = canvas::snapToGrid({st.outputOrigin.x + mc.x - st.dragStart.x, st.outputOrigin.y + mc.y - st.dragStart.y});
  if (!f.doc.outputPlaced || f.doc.outputX != to.x || f.doc.outputY != to.y) m.queue(cmd::moveOutput(to));
}

// Dragging nodes: the selection moves by the snapped offset of the clicked node (one command per change).
void handleNodeDrag(EditorModel& m, State& st, const Frame& f) {
  if (!(st.drag == State::Drag::Nodes && ImGui::IsMouseDown(ImGuiMouseButton_Left) && !st.dragOrigins.empty())) return;
  const Vec2 mc = f.mc;
  if (std::hypot(mc.x - st.dragStart.x, mc.y - st.dragStart.y) * f.view.zoom > 3.0f) st.dragMoved = true;
  if (!st.dragMoved) return;
  const Vec2 first = st.dragOrigins.front().second;
  const Vec2 snapped = canvas::snapToGrid({first.x + mc.x - st.dragStart.x, first.y + mc.y - st.dragStart.y});
  const Vec2 d{snapped.x - first.x, snapped.y - first.y};
  std::vector<std::pair<std::string, Vec2>> positions;
  bool changed = false;
  for (const auto& [id, p] : st.dragOrigins) {
    positions.emplace_back(id, Vec2{p.x + d.x, p.y + d.y});
    const Node* cur = f.doc.findNode(id);
    changed |= !cur || cur->x != p.x + d.x || cur->y != p.y + d.y || !cur->placed;
  }
  if (changed) m.queue(withLayout(st, m.document(), cmd::moveNodes(std::move(positions))));
}

// A link dropped: on another port it connects (or moves the detached link there), refused links say why on
// the status line; dropped on nothing, a detached link is removed; back on its own input nothing changes.
void dropLink(EditorModel& m, State& st, const Frame& f) {
  const Document& doc = f.doc;
  const auto target = canvas::hitPort(doc, f.mc, f.portRadius);
  const bool sameInput = target && st.detached && !target->output && target->node == st.detached->node &&
                         target->slot == st.detached->slot;
  if (sameInput) return;
  if (target && !(*target == st.linkFrom)) {
    auto edit = canvas::connection(doc, st.linkFrom, *target);
    if (!edit) {
      m.setStatus("Link refused: " + edit.error().describe(), true);
    } else if (edit->outputRow >= 0) {  // into the output box: the terrain (row 0) or a named output
      const std::string name = edit->outputRow == 0 ? std::string() : doc.namedOutputs[std::size_t(edit->outputRow) - 1].name;
      m.queue(withLayout(st, m.document(), cmd::setOutput(name, edit->link)));
    } else if (st.detached) {
      const std::string from = doc.nodes[std::size_t(st.detached->node)].id;
      m.queue(withLayout(st, m.document(),
                         cmd::sequence("Move link to " + edit->consumer,
                                       {cmd::setLink(from, st.detached->slot, {}),
                                        cmd::setLink(edit->consumer, edit->slot, edit->link)})));
    } else {
      m.queue(withLayout(st, m.document(), cmd::setLink(edit->consumer, edit->slot, edit->link)));
    }
  } else if (!target && st.detached) {
    m.queue(withLayout(st, m.document(), cmd::setLink(doc.nodes[std::size_t(st.detached->node)].id, st.detached->slot, {})));
  }
}

// Left button released: ends a node drag (one undo step), a box selection or a link drag.
void handleRelease(EditorModel& m, State& st, const Frame& f) {
  if (st.drag == State::Drag::None || ImGui::IsMouseDown(ImGuiMouseButton_Left)) return;
  switch (st.drag) {
    case State::Drag::Nodes:
    case State::Drag::Output:
      if (st.dragMoved) m.queue([&m] { m.endInteraction(); });  // the drag is one undo step
      break;
    case State::Drag::Box: {
      const auto ids = canvas::boxSelect(f.doc, canvas::spanned(st.dragStart, f.mc));
      for (const std::string& id : ids)
        if (!contains(st.selection, id)) st.selection.push_back(id);
      if (!st.selection.empty() && !contains(st.selection, m.selectedId())) {
        const std::string id = st.selection.front();
        m.queue([&m, id] { m.select(id); });
      }
      break;
    }
    case State::Drag::Link: dropLink(m, st, f); break;
    case State::Drag::None: break;
  }
  st.drag = State::Drag::None;
  st.detached.reset();
}

// Keys while the canvas has focus: Delete, Ctrl+D (duplicate the selection), F (frame the graph).
void handleKeys(EditorModel& m, State& st, const ImGuiIO& io, const Frame& f, const std::optional<canvas::Rect>& bounds) {
  const Document& doc = f.doc;
  if (st.focused && !io.WantTextInput && !st.selection.empty()) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false)) {
      m.queue(withLayout(st, m.document(), cmd::removeNodes(st.selection)));
      st.selection.clear();
    } else if (io.KeyCtrl && ImGui::IsKeyPressed('D', false)) {
      std::vector<std::string> ids;
      for (const Node& node : doc.nodes)  // document order
        if (contains(st.selection, node.id)) ids.push_back(node.id);
      const std::vector<std::string> copies = cmd::duplicateIds(m.document(), ids);
      EditCommand dup = withLayout(st, m.document(), cmd::duplicateNodes(ids, copies));
      m.queue([&m, &st, dup, copies] {
        if (m.execute(dup)) {
          st.selection = copies;
          m.select(copies.back());
        }
      });
    }
  }
  if (st.focused && !io.WantTextInput && !io.KeyCtrl && ImGui::IsKeyPressed(key::kF, false) && bounds)
    f.view.frame(*bounds, f.size);
}

}  // namespace

void drawGraphCanvas(EditorModel& m, UiState& ui) {
  State& st = ui.graph;
  ImGuiIO& io = ImGui::GetIO();
  const Document& doc = shownDocument(m, st);
  st.focused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
  syncSelection(m, st, doc);

  const ImVec2 originI = ImGui::GetCursorScreenPos();
  const ImVec2 sizeI(std::max(ImGui::GetContentRegionAvail().x, 1.0f), std::max(ImGui::GetContentRegionAvail().y, 1.0f));
  ImGui::InvisibleButton("##graph-canvas", sizeI,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  Frame f{doc, st.view, vec(originI), vec(sizeI), {}, 0.0f, ImGui::IsItemHovered(), ImGui::IsItemActive()};
  // Framing shows the Output box too (it sits right of the nodes).
  auto bounds = canvas::graphBounds(doc);
  if (bounds) {
    const canvas::Rect out = canvas::outputBox(doc);
    bounds->min = {std::min(bounds->min.x, out.min.x), std::min(bounds->min.y, out.min.y)};
    bounds->max = {std::max(bounds->max.x, out.max.x), std::max(bounds->max.y, out.max.y)};
  }
  if ((!st.framed || st.frameRequested) && bounds) {
    f.view.frame(*bounds, f.size);
    st.framed = true;
  }
  st.frameRequested = false;
  f.mc = f.view.toCanvas(vec(io.MousePos), f.origin);
  f.portRadius = 9.0f / f.view.zoom;

  handlePanZoomAndMenu(st, io, f);
  handleLeftPress(m, st, io, f);
  handleNodeDrag(m, st, f);
  handleOutputDrag(m, st, f);
  handleRelease(m, st, f);
  handleKeys(m, st, io, f, bounds);
  drawAddMenu(m, st);
  drawCanvas(m, st, io, f);
}

}  // namespace orogen::ui::panels
