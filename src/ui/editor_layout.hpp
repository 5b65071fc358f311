// The editor's frame layout: the panels' rectangles as non-overlapping splits of the window, computed each
// frame from the window's size and the user's splits (a pure function: no ImGui, tested headless).
//
//   +--------------------------------------------+        +---------------------------------------+
//   | menu bar                                   |        | menu bar                              |
//   +---------+-+--------------------------------+        +---------+-+-----------------+-+-------+
//   | sidebar |s| 3D view                        |        | sidebar |s| 3D view         |g| graph |
//   | (stack, |p|                                |        |         |p|                 |s|       |
//   | params, |l+--------------------------------+   or   |         |l|                 |p|       |
//   | ...)    |i| graph splitter (gsp)           |        |         |i|                 |l|       |
//   |         |t+--------------------------------+        |         |t|                 |i|       |
//   |         | | graph canvas (below)           |        |         | |                 |t|       |
//   +---------+-+--------------------------------+        +---------+-+-----------------+-+-------+
//   | status bar                                 |        | status bar                            |
//
// layoutEditor() splits the area between the menu and status bars (the `area` rectangle) into the sidebar, its
// splitter, the 3D view and, while the graph is shown, the graph's splitter and the graph canvas. The pieces
// tile `area` exactly: no two overlap, together they cover it, every edge is on a whole logical pixel. Minimum
// sizes hold wherever the area has room for them; a smaller area is shared in proportion (sizes never
// negative). Units: ImGui's logical pixels; `scale` (the UI scale, FontGlobalScale) multiplies the sidebar's
// width and the minimums.
#pragma once

#include <string>
#include <string_view>

namespace orogen::ui {

struct LayoutRect {
  float x = 0, y = 0, w = 0, h = 0;
  float right() const { return x + w; }
  float bottom() const { return y + h; }
  bool empty() const { return w <= 0.0f || h <= 0.0f; }
  bool contains(float px, float py) const { return px >= x && px < right() && py >= y && py < bottom(); }
  // The interiors intersect (touching edges do not count; an empty rect overlaps nothing).
  bool overlaps(const LayoutRect& o) const {
    return !empty() && !o.empty() && x < o.right() && o.x < right() && y < o.bottom() && o.y < bottom();
  }
  bool operator==(const LayoutRect&) const = default;
};

enum class GraphPlace { Below, Beside };  // the graph canvas under the 3D view, or right of it

// What the user chose (dragged splitters, View menu), kept in editor.ini (editor_settings.hpp).
struct LayoutSplits {
  static constexpr float kDefaultSidebarWidth = 390.0f, kMinSidebarWidth = 260.0f, kMaxSidebarWidth = 900.0f;
  static constexpr float kDefaultGraphFraction = 0.4f, kMinGraphFraction = 0.05f, kMaxGraphFraction = 0.95f;
  float sidebarWidth = kDefaultSidebarWidth;    // logical pixels at scale 1 (the panels' width, not a share)
  float graphFraction = kDefaultGraphFraction;  // the graph's share of the area right of the sidebar: its
                                                // height below the view, its width beside it
  bool graphVisible = true;
  GraphPlace graphPlace = GraphPlace::Below;
  bool operator==(const LayoutSplits&) const = default;
};

// `s` with values in range: a non-finite value gives the default, others are clamped to their range.
LayoutSplits sanitized(const LayoutSplits& s);

// Minimum sizes (logical pixels at scale 1) and the splitters' thickness. The sidebar's minimum is
// LayoutSplits::kMinSidebarWidth.
struct LayoutMinimums {
  float viewW = 160.0f, viewH = 120.0f;
  float graphW = 220.0f, graphH = 110.0f;
  float splitter = 5.0f;
};

struct EditorLayout {
  LayoutRect sidebar, sidebarSplitter, view;
  LayoutRect graphSplitter, graph;  // empty while the graph is hidden
  // The pieces in a fixed order (sidebar, sidebarSplitter, view, graphSplitter, graph), for checks.
  static constexpr int kPieces = 5;
  const LayoutRect& piece(int i) const;
};

// The panels' rectangles for `area` (the window below the menu bar and above the status bar).
EditorLayout layoutEditor(const LayoutRect& area, const LayoutSplits& splits, float scale = 1.0f,
                          const LayoutMinimums& minimums = {});

// The splits after dragging a splitter to `mouse` (logical pixels): the sidebar's edge follows mouse x, the
// graph's follows mouse y (below) or x (beside). The result is what layoutEditor() can honour for `area`
// (clamped to the minimums), so a drag past a limit does not leave a value the layout silently ignores.
LayoutSplits dragSidebarSplitter(const LayoutRect& area, const LayoutSplits& splits, float mouseX, float scale = 1.0f,
                                 const LayoutMinimums& minimums = {});
LayoutSplits dragGraphSplitter(const LayoutRect& area, const LayoutSplits& splits, float mouseX, float mouseY,
                               float scale = 1.0f, const LayoutMinimums& minimums = {});

// editor.ini's spelling of a placement ("below", "beside"); parseGraphPlace is false for another word.
std::string_view graphPlaceName(GraphPlace p);
bool parseGraphPlace(std::string_view text, GraphPlace& out);

// One line for scripted runs and tests: "sidebar X,Y WxH view X,Y WxH graph X,Y WxH (below|beside|hidden)".
std::string describeLayout(const EditorLayout& layout, const LayoutSplits& splits);

}  // namespace orogen::ui
