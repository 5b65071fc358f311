// The graph canvas: the document's nodes as boxes (a thumbnail of each output, input and output ports) and
// its links as curves, on Dear ImGui's draw lists. Pan (middle/right drag), zoom (wheel, toward the
// cursor), box select, drag nodes, connect/detach links by dragging between ports, Delete, Ctrl+D, add a
// node from the right-click menu, F frames the graph. Every change is one command (edit_commands.hpp);
// the pure logic (transform, hit tests, link rules) is graph_canvas.hpp.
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

ImVec2 im(Vec2 v) { return ImVec2(v.x, v.y); }
Vec2 vec(ImVec2 v) { return {v.x, v.y}; }

ImU32 rgba(int r, int g, int b, float a) { return IM_COL32(r, g, b, int(std::clamp(a, 0.0f, 1.0f) * 255.0f)); }

ImU32 headerColour(const NodeType* t, float a) {
  if (!t) return rgba(90, 90, 90, a);
  switch (t->category()) {
    case NodeCategory::Generator: return rgba(56, 104, 66, a);
    case NodeCategory::Filter: return rgba(52, 82, 128, a);
    case NodeCategory::Combiner: return rgba(128, 86, 46, a);
  }
  return rgba(90, 90, 90, a);
}

ImU32 slotColour(std::string_view s, float a) {
  if (s == kInput2Key) return rgba(235, 200, 110, a);
  if (s == kMaskKey) return rgba(190, 140, 230, a);
  if (s == kInputKey) return rgba(220, 220, 220, a);
  return rgba(140, 215, 150, a);  // a type's own inputs (uplift, erodibility...)
}

ImU32 portColour(int port, float a) { return port == 0 ? rgba(220, 220, 220, a) : rgba(110, 190, 240, a); }

bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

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

// What one frame of the canvas works with: the shown document, the canvas area and the mouse in canvas units.
struct Frame {
  const Document& doc;
  canvas::View& view;
  Vec2 origin, size;
  Vec2 mc;           // the mouse in canvas units
  float portRadius;  // canvas units: 9 screen pixels
  bool hovered, active;
};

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

// How the drawing is done this frame: what is visible (culling) and the level of detail. Small boxes (a
// zoomed-out graph of hundreds of nodes) are plain rectangles with square ports, links a few straight
// segments, all without anti-aliasing fringes (each fringe is more triangles for a software rasteriser to
// set up); tiny ones have no ports at all.
struct Look {
  canvas::Rect visible;  // what is on screen, in canvas units
  float z, thick;
  bool coarse, tiny;
};

// Grid: a line every 5 grid steps, while they are at least 16 px apart. (The background is the window's own,
// panels.cpp sets its colour: one fill of the area less per frame.)
void drawGrid(ImDrawList* dl, const Frame& f) {
  const Vec2 origin = f.origin, size = f.size;
  const float gridPx = graph::kGridStep * 5.0f * f.view.zoom;
  if (gridPx < 16.0f) return;
  for (float x = std::fmod(f.view.pan.x, gridPx); x < size.x; x += gridPx)
    dl->AddLine(ImVec2(origin.x + x, origin.y), ImVec2(origin.x + x, origin.y + size.y), IM_COL32(34, 37, 43, 255));
  for (float y = std::fmod(f.view.pan.y, gridPx); y < size.y; y += gridPx)
    dl->AddLine(ImVec2(origin.x, origin.y + y), ImVec2(origin.x + size.x, origin.y + y), IM_COL32(34, 37, 43, 255));
}

// Links under the boxes; the one under the mouse highlighted; the one being dragged off its input left out.
void drawLinks(ImDrawList* dl, const State& st, const Frame& f, const Look& look) {
  const Document& doc = f.doc;
  const canvas::View& view = f.view;
  const auto hoveredLink =
      f.hovered && st.drag == State::Drag::None ? canvas::hitLink(doc, f.mc, 6.0f / look.z) : std::nullopt;
  for (std::size_t i = 0; i < doc.nodes.size(); ++i) {
    const Node& c = doc.nodes[i];
    if (!c.type) continue;
    for (const InputSpec& s : c.type->inputs()) {
      const PortRef& link = c.link(s.key);
      if (link.empty()) continue;
      if (st.detached && st.detached->node == int(i) && st.detached->slot == s.key) continue;  // being dragged
      const auto from = canvas::producerPort(doc, link);
      if (!from) continue;
      const auto cv = canvas::linkCurve(canvas::portPosition(doc.nodes[std::size_t(from->node)], *from),
                                        canvas::portPosition(c, PortHit{int(i), false, s.key, 0}));
      const canvas::Rect hull{{std::min({cv[0].x, cv[1].x, cv[2].x, cv[3].x}), std::min({cv[0].y, cv[1].y, cv[2].y, cv[3].y})},
                              {std::max({cv[0].x, cv[1].x, cv[2].x, cv[3].x}), std::max({cv[0].y, cv[1].y, cv[2].y, cv[3].y})}};
      if (!hull.overlaps(look.visible)) continue;
      const bool hot = hoveredLink && hoveredLink->node == int(i) && hoveredLink->slot == s.key;
      const float a = c.enabled ? 0.85f : 0.35f;
      dl->AddBezierCubic(im(view.toScreen(cv[0], f.origin)), im(view.toScreen(cv[1], f.origin)),
                         im(view.toScreen(cv[2], f.origin)), im(view.toScreen(cv[3], f.origin)),
                         hot ? rgba(255, 210, 90, 1.0f) : (from->port == 0 ? slotColour(s.key, a) : portColour(1, a)),
                         hot ? look.thick + 1.5f : look.thick, look.tiny ? 6 : look.coarse ? 10 : 0);
    }
    // Maps driving parameters (edited in the Parameters panel): thin green curves into the box's header.
    for (const ParamDriver& d : c.params.drivers()) {
      if (d.empty()) continue;
      const auto from = canvas::producerPort(doc, d.link);
      if (!from) continue;
      const canvas::Rect box = canvas::nodeBox(c);
      const auto cv = canvas::linkCurve(canvas::portPosition(doc.nodes[std::size_t(from->node)], *from),
                                        {box.min.x, box.min.y + graph::kHeaderHeight * 0.5f});
      const float a = c.enabled ? 0.7f : 0.3f;
      dl->AddBezierCubic(im(view.toScreen(cv[0], f.origin)), im(view.toScreen(cv[1], f.origin)),
                         im(view.toScreen(cv[2], f.origin)), im(view.toScreen(cv[3], f.origin)),
                         rgba(140, 215, 150, a), std::max(1.0f, look.thick * 0.6f), look.tiny ? 6 : look.coarse ? 10 : 0);
    }
  }
}

// A node's input ports (left, with their slot names) and output ports (right, with their names).
void drawPorts(ImDrawList* dl, const Frame& f, const Look& look, const Node& node, std::size_t i, float a, float fontPx) {
  const float z = look.z;
  ImFont* font = ImGui::GetFont();
  const float r = std::max(4.5f * z, 2.0f);
  const auto dot = [&](ImVec2 q, ImU32 col, bool filled) {
    if (look.coarse)
      dl->AddRectFilled(ImVec2(q.x - r, q.y - r), ImVec2(q.x + r, q.y + r), col);
    else if (filled)
      dl->AddCircleFilled(q, r, col, 12);
    else
      dl->AddCircle(q, r, col, 12, 1.5f);
  };
  const bool labels = fontPx >= 9.0f;
  const float labelPx = fontPx * 0.85f;
  const auto slots = node.type->inputs();
  for (std::size_t k = 0; k < slots.size(); ++k) {
    const PortHit port{int(i), false, slots[k].key, 0};
    const ImVec2 q = im(f.view.toScreen(canvas::portPosition(node, port), f.origin));
    const bool linked = !node.link(slots[k].key).empty();
    dot(q, slotColour(slots[k].key, a), linked);
    if (labels)
      dl->AddText(font, labelPx, ImVec2(q.x + r + 3 * z, q.y - labelPx * 0.5f), rgba(190, 190, 195, a),
                  std::string(slots[k].key).c_str());
  }
  const auto outputs = node.type->outputs();
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const PortHit port{int(i), true, kInputKey, int(k)};
    const ImVec2 q = im(f.view.toScreen(canvas::portPosition(node, port), f.origin));
    dot(q, portColour(int(k), a), true);
    if (labels) {
      const std::string name(outputs[k].name);
      const float w = font->CalcTextSizeA(labelPx, 1e9f, 0.0f, name.c_str()).x;
      dl->AddText(font, labelPx, ImVec2(q.x - r - 3 * z - w, q.y - labelPx * 0.5f), rgba(190, 190, 195, a), name.c_str());
    }
  }
}

// One node's box: header (its category's colour, title), frames (the terrain output, selection, a failed
// evaluation), ports, and its output's thumbnail (from the worker; a grey square until the first result).
void drawNode(ImDrawList* dl, EditorModel& m, const State& st, const Frame& f, const Look& look, std::size_t i,
              bool isOutput, const Error* evalError) {
  const Node& node = f.doc.nodes[i];
  const canvas::Rect box = canvas::nodeBox(node);
  const float z = look.z;
  ImFont* font = ImGui::GetFont();
  const float fontPx = ImGui::GetFontSize() * std::min(z, 1.6f);
  const float a = node.enabled ? 1.0f : 0.4f;  // disabled nodes dimmed
  const ImVec2 p0 = im(f.view.toScreen(box.min, f.origin)), p1 = im(f.view.toScreen(box.max, f.origin));
  const float round = look.coarse ? 0.0f : std::min(4.0f * z, 4.0f);
  const float headerBottom = p0.y + graph::kHeaderHeight * z;
  dl->AddRectFilled(p0, p1, rgba(40, 43, 50, 0.95f * a), round);
  dl->AddRectFilled(p0, ImVec2(p1.x, headerBottom), headerColour(node.type, a), round, ImDrawFlags_RoundCornersTop);
  const bool selected = contains(st.selection, node.id);
  const bool failed = evalError && evalError->context().node == node.id;
  if (isOutput) {  // the terrain output: a second frame and a tag
    dl->AddRect(ImVec2(p0.x - 4 * z, p0.y - 4 * z), ImVec2(p1.x + 4 * z, p1.y + 4 * z), rgba(90, 200, 255, a), round, 0,
                std::max(1.5f * z, 1.0f));
    if (fontPx >= 6.0f) dl->AddText(font, fontPx, ImVec2(p0.x, p0.y - fontPx - 6 * z), rgba(90, 200, 255, a), "terrain output");
  }
  if (failed) dl->AddRect(p0, p1, rgba(255, 90, 80, 1.0f), round, 0, 2.0f);
  if (selected)
    dl->AddRect(p0, p1, node.id == m.selectedId() ? rgba(255, 205, 70, 1.0f) : rgba(230, 180, 60, 0.8f), round, 0,
                node.id == m.selectedId() ? 2.5f : 1.5f);
  else if (!failed && !look.coarse)
    dl->AddRect(p0, p1, rgba(70, 74, 84, a), round);
  if (fontPx >= 6.0f) {
    const std::string title = (failed ? "(!) " : "") + nodeDisplay(node) + (node.enabled ? "" : " (off)");
    const ImVec4 clip(p0.x, p0.y, p1.x - 4 * z, headerBottom);
    dl->AddText(font, fontPx, ImVec2(p0.x + 6 * z, p0.y + (graph::kHeaderHeight * z - fontPx) * 0.5f),
                rgba(240, 240, 240, a), title.c_str(), nullptr, 0.0f, &clip);
  }
  if (node.type && !look.tiny) drawPorts(dl, f, look, node, i, a, fontPx);
  const Vec2 to = graph::thumbnailOffset(node.type);
  const ImVec2 t0 = im(f.view.toScreen({node.x + to.x, node.y + to.y}, f.origin));
  const ImVec2 t1(t0.x + graph::kThumbnailSize * z, t0.y + graph::kThumbnailSize * z);
  const auto thumb = m.documentTerrain().thumbnails.find(node.id);
  if (thumb != m.documentTerrain().thumbnails.end() && thumb->second) {
    // About one cell per 4 pixels, at most 16 x 16: a zoomed-out graph of hundreds of nodes stays cheap.
    drawThumbnail(dl, t0, t1, *thumb->second, std::clamp(int((t1.x - t0.x) / 4.0f), 1, 16));
    if (!node.enabled) dl->AddRectFilled(t0, t1, rgba(40, 43, 50, 0.6f));
  } else {
    dl->AddRectFilled(t0, t1, rgba(60, 62, 68, a));
  }
}

// The link being dragged (from its fixed port to the cursor) and the selection box.
void drawDragOverlays(ImDrawList* dl, const State& st, const ImGuiIO& io, const Frame& f, const Look& look) {
  const canvas::View& view = f.view;
  if (st.drag == State::Drag::Link && st.linkFrom.node >= 0 && std::size_t(st.linkFrom.node) < f.doc.nodes.size()) {
    const Vec2 fixed = canvas::portPosition(f.doc.nodes[std::size_t(st.linkFrom.node)], st.linkFrom);
    const auto cv = st.linkFrom.output ? canvas::linkCurve(fixed, f.mc) : canvas::linkCurve(f.mc, fixed);
    dl->AddBezierCubic(im(view.toScreen(cv[0], f.origin)), im(view.toScreen(cv[1], f.origin)),
                       im(view.toScreen(cv[2], f.origin)), im(view.toScreen(cv[3], f.origin)), rgba(255, 210, 90, 1.0f),
                       look.thick + 0.5f, 0);
  }
  if (st.drag == State::Drag::Box) {
    const ImVec2 b0 = im(view.toScreen(st.dragStart, f.origin)), b1 = io.MousePos;
    dl->AddRectFilled(ImVec2(std::min(b0.x, b1.x), std::min(b0.y, b1.y)), ImVec2(std::max(b0.x, b1.x), std::max(b0.y, b1.y)),
                      IM_COL32(255, 205, 70, 40));
    dl->AddRect(ImVec2(std::min(b0.x, b1.x), std::min(b0.y, b1.y)), ImVec2(std::max(b0.x, b1.x), std::max(b0.y, b1.y)),
                IM_COL32(255, 205, 70, 160));
  }
}

// The info line at the bottom (nodes, how many were drawn, zoom, vertices, the keys) and the empty hint.
void drawInfoLine(ImDrawList* dl, const Frame& f, int drawn, int vertices) {
  const std::size_t n = f.doc.nodes.size();
  char info[160];
  std::snprintf(info, sizeof info,
                "%zu nodes (%d drawn), zoom %.0f%%, %d vertices  |  right-click: add  F: frame all  Del  Ctrl+D", n,
                drawn, double(f.view.zoom) * 100.0, vertices);
  const ImVec2 infoAt(f.origin.x + 8, f.origin.y + f.size.y - ImGui::GetFontSize() - 6);
  const ImVec2 infoSize = ImGui::CalcTextSize(info);
  dl->AddRectFilled(ImVec2(infoAt.x - 4, infoAt.y - 2), ImVec2(infoAt.x + infoSize.x + 4, infoAt.y + infoSize.y + 2),
                    IM_COL32(22, 24, 28, 220));
  dl->AddText(infoAt, IM_COL32(150, 150, 160, 255), info);
  if (n == 0)
    dl->AddText(ImVec2(f.origin.x + 20, f.origin.y + 20), IM_COL32(170, 170, 180, 255), "Empty: right-click to add a node");
}

// The output box: "Output" with one socket per output (the terrain, then the named outputs) and the links
// into them.
void drawOutputBox(ImDrawList* dl, const Frame& f, const Look& look) {
  const canvas::Rect box = canvas::outputBox(f.doc);
  if (!box.overlaps(look.visible)) return;
  const float z = look.z;
  ImFont* font = ImGui::GetFont();
  const float fontPx = ImGui::GetFontSize() * std::min(z, 1.6f);
  const ImVec2 p0 = im(f.view.toScreen(box.min, f.origin)), p1 = im(f.view.toScreen(box.max, f.origin));
  dl->AddRectFilled(p0, p1, rgba(40, 43, 50, 0.95f), 4.0f * std::min(z, 1.0f));
  dl->AddRectFilled(p0, ImVec2(p1.x, p0.y + graph::kHeaderHeight * z), rgba(50, 120, 160, 1.0f), 4.0f * std::min(z, 1.0f),
                    ImDrawFlags_RoundCornersTop);
  dl->AddRect(p0, p1, rgba(90, 200, 255, 1.0f), 4.0f * std::min(z, 1.0f), 0, std::max(1.5f * z, 1.0f));
  if (fontPx >= 6.0f)
    dl->AddText(font, fontPx, ImVec2(p0.x + 6 * z, p0.y + (graph::kHeaderHeight * z - fontPx) * 0.5f),
                rgba(240, 240, 240, 1.0f), "Output");
  for (int row = 0; row <= int(f.doc.namedOutputs.size()); ++row) {
    const Vec2 socket = canvas::outputSocket(f.doc, row);
    const ImVec2 s = im(f.view.toScreen(socket, f.origin));
    dl->AddCircleFilled(s, std::max(4.0f * z, 2.0f), rgba(200, 200, 210, 1.0f));
    if (fontPx >= 6.0f && !look.tiny) {
      const std::string label = row == 0 ? std::string("terrain") : f.doc.namedOutputs[std::size_t(row) - 1].name;
      dl->AddText(font, fontPx, ImVec2(s.x + 8 * z, s.y - fontPx * 0.5f), rgba(210, 210, 220, 1.0f), label.c_str());
    }
    const PortRef* link = canvas::outputLink(f.doc, row);
    if (!link || link->empty()) continue;
    const auto from = canvas::producerPort(f.doc, *link);
    if (!from) continue;
    const auto cv = canvas::linkCurve(canvas::portPosition(f.doc.nodes[std::size_t(from->node)], *from), socket);
    dl->AddBezierCubic(im(f.view.toScreen(cv[0], f.origin)), im(f.view.toScreen(cv[1], f.origin)),
                       im(f.view.toScreen(cv[2], f.origin)), im(f.view.toScreen(cv[3], f.origin)),
                       rgba(90, 200, 255, 1.0f), look.thick, 0);
  }
}

// All the drawing, clipped to the canvas.
void drawCanvas(EditorModel& m, const State& st, const ImGuiIO& io, const Frame& f) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 originI = im(f.origin), endI(f.origin.x + f.size.x, f.origin.y + f.size.y);
  dl->PushClipRect(originI, endI, true);
  const int vtxStart = dl->VtxBuffer.Size;
  drawGrid(dl, f);
  Look look;
  look.visible = {f.view.toCanvas(f.origin, f.origin), f.view.toCanvas({f.origin.x + f.size.x, f.origin.y + f.size.y}, f.origin)};
  look.z = f.view.zoom;
  look.thick = std::clamp(2.0f * look.z, 1.0f, 3.0f);
  look.coarse = look.z < 0.5f;
  look.tiny = look.z < 0.3f;
  const ImDrawListFlags savedFlags = dl->Flags;
  if (look.coarse)
    dl->Flags &= ~(ImDrawListFlags_AntiAliasedLines | ImDrawListFlags_AntiAliasedLinesUseTex | ImDrawListFlags_AntiAliasedFill);
  drawLinks(dl, st, f, look);
  drawOutputBox(dl, f, look);
  const Error* evalError = m.evaluationError();
  const std::string& outputId = f.doc.output.node;
  int drawn = 0;
  for (std::size_t i = 0; i < f.doc.nodes.size(); ++i) {
    if (!canvas::nodeBox(f.doc.nodes[i]).overlaps(look.visible)) continue;  // off screen
    ++drawn;
    drawNode(dl, m, st, f, look, i, f.doc.nodes[i].id == outputId, evalError);
  }
  drawDragOverlays(dl, st, io, f, look);
  dl->Flags = savedFlags;
  drawInfoLine(dl, f, drawn, dl->VtxBuffer.Size - vtxStart);
  dl->PopClipRect();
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
