#include "core/graph_layout.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/document.hpp"

namespace orogen {

namespace graph {

int portRows(const NodeType* type) {
  if (!type) return 1;
  return std::max<int>({1, int(type->inputs().size()), int(type->outputs().size())});
}

Vec2 boxSize(const NodeType* type) {
  return {kBoxWidth, kHeaderHeight + float(portRows(type)) * kPortRowHeight + kThumbnailSize + 2.0f * kPadding};
}

Vec2 inputPortOffset(int i) { return {0.0f, kHeaderHeight + (float(i) + 0.5f) * kPortRowHeight}; }
Vec2 outputPortOffset(int i) { return {kBoxWidth, kHeaderHeight + (float(i) + 0.5f) * kPortRowHeight}; }

Vec2 thumbnailOffset(const NodeType* type) {
  return {(kBoxWidth - kThumbnailSize) * 0.5f, kHeaderHeight + float(portRows(type)) * kPortRowHeight + kPadding};
}

}  // namespace graph

namespace {

struct Box {
  float x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

}  // namespace

int layoutGraph(Document& doc, std::string_view only) {
  const std::size_t n = doc.nodes.size();
  std::map<std::string, std::size_t, std::less<>> index;
  for (std::size_t i = 0; i < n; ++i) index.emplace(doc.nodes[i].id, i);

  // Longest path from a source, by memoised depth-first search over the links and the maps driving
  // parameters (a cycle, which documents refuse, would end the walk instead of looping: a node on the current
  // path counts as depth 0).
  std::vector<std::vector<PortRef>> upstream(n);
  for (std::size_t i = 0; i < n; ++i) upstream[i] = doc.nodes[i].upstream();
  std::vector<int> depth(n, -1);
  std::vector<char> onPath(n, 0);
  struct Frame {
    std::size_t node;
    std::size_t slot;
    int best;
  };
  for (std::size_t root = 0; root < n; ++root) {
    if (depth[root] >= 0) continue;
    std::vector<Frame> stack{{root, 0, 0}};
    onPath[root] = 1;
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.slot < upstream[f.node].size()) {
        const PortRef& link = upstream[f.node][f.slot++];
        const auto it = index.find(link.node);
        if (it == index.end() || onPath[it->second]) continue;
        if (depth[it->second] >= 0) {
          f.best = std::max(f.best, depth[it->second] + 1);
        } else {
          onPath[it->second] = 1;
          stack.push_back({it->second, 0, 0});
        }
        continue;
      }
      depth[f.node] = f.best;
      onPath[f.node] = 0;
      const int d = f.best;
      stack.pop_back();
      if (!stack.empty()) stack.back().best = std::max(stack.back().best, d + 1);
    }
  }

  std::vector<Box> boxes;
  boxes.reserve(n);
  for (const Node& node : doc.nodes)
    if (node.placed) {
      const Vec2 s = graph::boxSize(node.type);
      boxes.push_back({node.x, node.y, node.x + s.x, node.y + s.y});
    }
  std::map<int, float> columnTop;  // the next free y in each column
  int placed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Node& node = doc.nodes[i];
    if (node.placed || (!only.empty() && node.id != only)) continue;
    const Vec2 s = graph::boxSize(node.type);
    const float x = float(depth[i]) * (graph::kBoxWidth + graph::kColumnGap);
    float y = columnTop[depth[i]];
    for (bool moved = true; moved;) {  // below every box it would overlap (with a row gap between)
      moved = false;
      const Box me{x, y, x + s.x, y + s.y + graph::kRowGap};
      for (const Box& b : boxes)
        if (me.overlaps(b) || Box{x, y, x + s.x, y + s.y}.overlaps(b)) {
          y = std::ceil(b.y1 + graph::kRowGap);
          moved = true;
        }
    }
    node.x = x;
    node.y = y;
    node.placed = true;
    boxes.push_back({x, y, x + s.x, y + s.y});
    columnTop[depth[i]] = y + s.y + graph::kRowGap;
    ++placed;
  }
  return placed;
}

}  // namespace orogen
