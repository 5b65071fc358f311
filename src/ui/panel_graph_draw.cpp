// The graph canvas's drawing: the grid, links (and the maps driving parameters), node boxes with their ports
// and thumbnails, the Output box, drag overlays and the info line, on Dear ImGui's draw lists.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/graph_layout.hpp"
#include "core/node.hpp"
#include "ui/panel_graph_internal.hpp"
#include "ui/panels_internal.hpp"

namespace orogen::ui::panels::graphui {
namespace {

using canvas::PortHit;
using canvas::State;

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


}  // namespace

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

}  // namespace orogen::ui::panels::graphui
