#include "ui/editor_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace orogen::ui {

namespace {

// A finite value clamped to [lo, hi]; `fallback` for NaN or infinity.
float clampedOr(float v, float lo, float hi, float fallback) {
  return std::isfinite(v) ? std::clamp(v, lo, hi) : fallback;
}

// Whole pixels >= 0 (a non-finite or negative value gives 0).
float pixels(float v) { return std::isfinite(v) && v > 0.0f ? std::round(v) : 0.0f; }

// Splits `total` whole pixels into a first part, a splitter and a second part: the first part wants `want`
// pixels, needs at least `minFirst` and leaves the second at least `minSecond`. Where `total` cannot hold
// both minimums and the splitter, the room is shared in proportion to the minimums.
struct Split1D {
  float first = 0, splitter = 0, second = 0;
};
Split1D split1D(float total, float want, float minFirst, float minSecond, float splitter) {
  Split1D s;
  s.splitter = std::min(splitter, total);
  const float room = total - s.splitter;
  if (room >= minFirst + minSecond)
    s.first = std::clamp(std::round(want), minFirst, room - minSecond);
  else
    s.first = std::round(room * minFirst / std::max(minFirst + minSecond, 1.0f));
  s.first = std::clamp(s.first, 0.0f, room);
  s.second = room - s.first;
  return s;
}

}  // namespace

LayoutSplits sanitized(const LayoutSplits& s) {
  LayoutSplits r = s;
  r.sidebarWidth = clampedOr(s.sidebarWidth, LayoutSplits::kMinSidebarWidth, LayoutSplits::kMaxSidebarWidth,
                             LayoutSplits::kDefaultSidebarWidth);
  r.graphFraction = clampedOr(s.graphFraction, LayoutSplits::kMinGraphFraction, LayoutSplits::kMaxGraphFraction,
                              LayoutSplits::kDefaultGraphFraction);
  if (r.graphPlace != GraphPlace::Below && r.graphPlace != GraphPlace::Beside) r.graphPlace = GraphPlace::Below;
  return r;
}

const LayoutRect& EditorLayout::piece(int i) const {
  switch (i) {
    case 0: return sidebar;
    case 1: return sidebarSplitter;
    case 2: return view;
    case 3: return graphSplitter;
    default: return graph;
  }
}

EditorLayout layoutEditor(const LayoutRect& area, const LayoutSplits& splits, float scale,
                          const LayoutMinimums& minimums) {
  const LayoutSplits s = sanitized(splits);
  const float k = std::isfinite(scale) ? std::clamp(scale, 0.25f, 8.0f) : 1.0f;
  const float px = pixels(minimums.splitter * k);
  const float x0 = std::isfinite(area.x) ? std::round(area.x) : 0.0f;
  const float y0 = std::isfinite(area.y) ? std::round(area.y) : 0.0f;
  const float w = pixels(area.x + area.w - x0), h = pixels(area.y + area.h - y0);

  EditorLayout l;
  // What the area right of the sidebar needs: the view, and beside it the graph and its splitter.
  const bool beside = s.graphVisible && s.graphPlace == GraphPlace::Beside;
  const float minRight = pixels(minimums.viewW * k) + (beside ? pixels(minimums.graphW * k) + std::max(px, 1.0f) : 0.0f);
  const Split1D cols =
      split1D(w, s.sidebarWidth * k, pixels(LayoutSplits::kMinSidebarWidth * k), minRight, std::max(px, 1.0f));
  l.sidebar = {x0, y0, cols.first, h};
  l.sidebarSplitter = {x0 + cols.first, y0, cols.splitter, h};
  const LayoutRect right{x0 + cols.first + cols.splitter, y0, cols.second, h};
  if (!s.graphVisible) {
    l.view = right;
    l.graphSplitter = {right.right(), y0, 0, 0};
    l.graph = {right.right(), y0, 0, 0};
    return l;
  }
  if (s.graphPlace == GraphPlace::Below) {
    // Split the right area's height; split1D's first part is the graph (its minimum first), laid out from
    // the bottom up.
    const Split1D rows = split1D(right.h, s.graphFraction * right.h, pixels(minimums.graphH * k),
                                 pixels(minimums.viewH * k), std::max(px, 1.0f));
    l.view = {right.x, y0, right.w, rows.second};
    l.graphSplitter = {right.x, y0 + rows.second, right.w, rows.splitter};
    l.graph = {right.x, y0 + rows.second + rows.splitter, right.w, rows.first};
  } else {
    const Split1D gcols = split1D(right.w, s.graphFraction * right.w, pixels(minimums.graphW * k),
                                  pixels(minimums.viewW * k), std::max(px, 1.0f));
    l.view = {right.x, y0, gcols.second, h};
    l.graphSplitter = {right.x + gcols.second, y0, gcols.splitter, h};
    l.graph = {right.x + gcols.second + gcols.splitter, y0, gcols.first, h};
  }
  return l;
}

LayoutSplits dragSidebarSplitter(const LayoutRect& area, const LayoutSplits& splits, float mouseX, float scale,
                                 const LayoutMinimums& minimums) {
  const float k = std::isfinite(scale) ? std::clamp(scale, 0.25f, 8.0f) : 1.0f;
  LayoutSplits s = sanitized(splits);
  if (!std::isfinite(mouseX)) return s;
  const float half = std::max(pixels(minimums.splitter * k), 1.0f) * 0.5f;
  s.sidebarWidth = (mouseX - half - area.x) / k;
  s = sanitized(s);
  const EditorLayout l = layoutEditor(area, s, k, minimums);
  if (l.sidebar.w > 0.0f) s.sidebarWidth = l.sidebar.w / k;
  return sanitized(s);
}

LayoutSplits dragGraphSplitter(const LayoutRect& area, const LayoutSplits& splits, float mouseX, float mouseY,
                               float scale, const LayoutMinimums& minimums) {
  const float k = std::isfinite(scale) ? std::clamp(scale, 0.25f, 8.0f) : 1.0f;
  LayoutSplits s = sanitized(splits);
  if (!s.graphVisible || !std::isfinite(mouseX) || !std::isfinite(mouseY)) return s;
  const EditorLayout before = layoutEditor(area, s, k, minimums);
  const float half = before.graphSplitter.empty() ? 0.5f
                     : s.graphPlace == GraphPlace::Below ? before.graphSplitter.h * 0.5f
                                                         : before.graphSplitter.w * 0.5f;
  // The area right of the sidebar: the view, the graph's splitter and the graph.
  const float rx = before.view.x, ry = before.view.y;
  const float rw = before.graph.right() - rx, rh = before.graph.bottom() - ry;
  if (s.graphPlace == GraphPlace::Below) {
    if (rh <= 0.0f) return s;
    s.graphFraction = (ry + rh - (mouseY + half)) / rh;
  } else {
    if (rw <= 0.0f) return s;
    s.graphFraction = (rx + rw - (mouseX + half)) / rw;
  }
  s = sanitized(s);
  const EditorLayout after = layoutEditor(area, s, k, minimums);
  const float got = s.graphPlace == GraphPlace::Below ? after.graph.h / rh : after.graph.w / rw;
  if (got > 0.0f) s.graphFraction = got;
  return sanitized(s);
}

std::string_view graphPlaceName(GraphPlace p) { return p == GraphPlace::Beside ? "beside" : "below"; }

bool parseGraphPlace(std::string_view text, GraphPlace& out) {
  if (text == "below") out = GraphPlace::Below;
  else if (text == "beside") out = GraphPlace::Beside;
  else return false;
  return true;
}

std::string describeLayout(const EditorLayout& l, const LayoutSplits& splits) {
  const auto r = [](const LayoutRect& x) {
    char b[96];
    std::snprintf(b, sizeof b, "%.0f,%.0f %.0fx%.0f", double(x.x), double(x.y), double(x.w), double(x.h));
    return std::string(b);
  };
  const std::string place = splits.graphVisible ? std::string(graphPlaceName(splits.graphPlace)) : "hidden";
  return "sidebar " + r(l.sidebar) + " view " + r(l.view) + " graph " + r(l.graph) + " (" + place + ")";
}

}  // namespace orogen::ui
