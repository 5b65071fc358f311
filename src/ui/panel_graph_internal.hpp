// Internal to the graph canvas panel (panel_graph.cpp handles input, panel_graph_draw.cpp draws): the frame
// both work on, the colours, and the drawing entry point.
#pragma once

#include <imgui.h>

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "core/document.hpp"
#include "ui/editor_model.hpp"
#include "ui/graph_canvas.hpp"

namespace orogen::ui::panels::graphui {

inline ImVec2 im(Vec2 v) { return ImVec2(v.x, v.y); }
inline Vec2 vec(ImVec2 v) { return {v.x, v.y}; }
inline ImU32 rgba(int r, int g, int b, float a) { return IM_COL32(r, g, b, int(std::clamp(a, 0.0f, 1.0f) * 255.0f)); }
inline ImU32 headerColour(const NodeType* t, float a) {
  if (!t) return rgba(90, 90, 90, a);
  switch (t->category()) {
    case NodeCategory::Generator: return rgba(56, 104, 66, a);
    case NodeCategory::Filter: return rgba(52, 82, 128, a);
    case NodeCategory::Combiner: return rgba(128, 86, 46, a);
  }
  return rgba(90, 90, 90, a);
}
inline ImU32 slotColour(std::string_view s, float a) {
  if (s == kInput2Key) return rgba(235, 200, 110, a);
  if (s == kMaskKey) return rgba(190, 140, 230, a);
  if (s == kInputKey) return rgba(220, 220, 220, a);
  return rgba(140, 215, 150, a);  // a type's own inputs (uplift, erodibility...)
}
inline ImU32 portColour(int port, float a) { return port == 0 ? rgba(220, 220, 220, a) : rgba(110, 190, 240, a); }
inline bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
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

// Everything one frame of the canvas draws: grid, links, boxes with ports and thumbnails, the Output box,
// drag overlays and the info line.
void drawCanvas(EditorModel& m, const canvas::State& st, const ImGuiIO& io, const Frame& f);

}  // namespace orogen::ui::panels::graphui
