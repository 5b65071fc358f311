#include "ui/graph_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orogen::ui::canvas {

namespace {

// Index of `slot` in the type's slot table (its row on the box); -1 if the type lacks it.
int slotRow(const NodeType* type, std::string_view slot) {
  if (!type) return -1;
  const auto slots = type->inputs();
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (slots[i].key == slot) return int(i);
  return -1;
}

float distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len2 = dx * dx + dy * dy;
  float t = len2 > 0.0f ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0f;
  t = std::clamp(t, 0.0f, 1.0f);
  const float qx = a.x + t * dx - p.x, qy = a.y + t * dy - p.y;
  return std::sqrt(qx * qx + qy * qy);
}

}  // namespace

Rect spanned(Vec2 a, Vec2 b) {
  return {{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
}

Vec2 View::toScreen(Vec2 c, Vec2 origin) const {
  return {origin.x + pan.x + c.x * zoom, origin.y + pan.y + c.y * zoom};
}

Vec2 View::toCanvas(Vec2 s, Vec2 origin) const {
  return {(s.x - origin.x - pan.x) / zoom, (s.y - origin.y - pan.y) / zoom};
}

void View::zoomAt(Vec2 at, Vec2 origin, float factor) {
  const Vec2 c = toCanvas(at, origin);
  zoom = std::clamp(zoom * factor, kMinZoom, kMaxZoom);
  pan = {at.x - origin.x - c.x * zoom, at.y - origin.y - c.y * zoom};
}

void View::frame(const Rect& b, Vec2 size, float margin) {
  const float w = std::max(b.max.x - b.min.x, 1.0f), h = std::max(b.max.y - b.min.y, 1.0f);
  const float availW = std::max(size.x - 2.0f * margin, 1.0f), availH = std::max(size.y - 2.0f * margin, 1.0f);
  zoom = std::clamp(std::min({availW / w, availH / h, 1.0f}), kMinZoom, kMaxZoom);
  const Vec2 centre{(b.min.x + b.max.x) * 0.5f, (b.min.y + b.max.y) * 0.5f};
  pan = {size.x * 0.5f - centre.x * zoom, size.y * 0.5f - centre.y * zoom};
}

Rect nodeBox(const Node& n) {
  const Vec2 s = graph::boxSize(n.type);
  return {{n.x, n.y}, {n.x + s.x, n.y + s.y}};
}

std::optional<Rect> graphBounds(const Document& doc) {
  if (doc.nodes.empty()) return std::nullopt;
  Rect r = nodeBox(doc.nodes.front());
  for (const Node& n : doc.nodes) {
    const Rect b = nodeBox(n);
    r.min = {std::min(r.min.x, b.min.x), std::min(r.min.y, b.min.y)};
    r.max = {std::max(r.max.x, b.max.x), std::max(r.max.y, b.max.y)};
  }
  return r;
}

Vec2 portPosition(const Node& n, const PortHit& port) {
  const Vec2 off = port.output ? graph::outputPortOffset(port.port)
                               : graph::inputPortOffset(std::max(slotRow(n.type, port.slot), 0));
  return {n.x + off.x, n.y + off.y};
}

std::optional<PortHit> producerPort(const Document& doc, const PortRef& link) {
  const int i = doc.indexOf(link.node);
  if (i < 0 || !doc.nodes[std::size_t(i)].type) return std::nullopt;
  const int port = doc.nodes[std::size_t(i)].type->outputIndex(link.port);
  if (port < 0) return std::nullopt;
  return PortHit{i, true, kInputKey, port};
}

Rect outputBox(const Document& doc) {
  const float h = graph::kHeaderHeight + float(doc.namedOutputs.size() + 1) * graph::kPortRowHeight + graph::kPadding;
  const float w = graph::kBoxWidth * 0.75f;
  Vec2 at{doc.outputX, doc.outputY};
  if (!doc.outputPlaced) {
    const auto b = graphBounds(doc);
    const Node* out = doc.outputNode();
    at = {b ? b->max.x + graph::kColumnGap : 0.0f, out ? out->y : b ? b->min.y : 0.0f};
  }
  return {at, {at.x + w, at.y + h}};
}

Vec2 outputSocket(const Document& doc, int row) {
  const Rect b = outputBox(doc);
  const Vec2 off = graph::inputPortOffset(row);
  return {b.min.x + off.x, b.min.y + off.y};
}

const PortRef* outputLink(const Document& doc, int row) {
  if (row == 0) return &doc.output;
  if (row > 0 && std::size_t(row) <= doc.namedOutputs.size()) return &doc.namedOutputs[std::size_t(row) - 1].link;
  return nullptr;
}

std::vector<std::size_t> stackOrder(const Document& doc) {
  // Kahn's algorithm taking the first ready node in document order each time (a cycle, which validate()
  // refuses, leaves its nodes in document order at the end).
  const std::size_t n = doc.nodes.size();
  std::vector<int> waiting(n, 0);
  std::vector<std::vector<std::size_t>> readers(n);
  for (std::size_t i = 0; i < n; ++i)
    for (const PortRef& link : doc.nodes[i].upstream()) {
      const int k = link.empty() ? -1 : doc.indexOf(link.node);
      if (k < 0 || std::size_t(k) == i) continue;
      ++waiting[i];
      readers[std::size_t(k)].push_back(i);
    }
  std::vector<std::size_t> order;
  std::vector<char> done(n, 0);
  while (order.size() < n) {
    std::size_t next = n;
    for (std::size_t i = 0; i < n && next == n; ++i)
      if (!done[i] && waiting[i] == 0) next = i;
    if (next == n)
      for (std::size_t i = 0; i < n && next == n; ++i)
        if (!done[i]) next = i;
    done[next] = 1;
    order.push_back(next);
    for (std::size_t r : readers[next]) --waiting[r];
  }
  return order;
}

int hitNode(const Document& doc, Vec2 p) {
  for (int i = int(doc.nodes.size()) - 1; i >= 0; --i)
    if (nodeBox(doc.nodes[std::size_t(i)]).contains(p)) return i;
  return -1;
}

std::optional<PortHit> hitPort(const Document& doc, Vec2 p, float radius) {
  std::optional<PortHit> best;
  float bestD = radius;
  const auto consider = [&](const Node& n, const PortHit& h) {
    const Vec2 q = portPosition(n, h);
    const float d = std::hypot(q.x - p.x, q.y - p.y);
    if (d <= bestD) {
      bestD = d;
      best = h;
    }
  };
  for (std::size_t i = 0; i < doc.nodes.size(); ++i) {
    const Node& n = doc.nodes[i];
    if (!n.type) continue;
    const Rect b = nodeBox(n);
    if (p.x < b.min.x - radius || p.x > b.max.x + radius || p.y < b.min.y - radius || p.y > b.max.y + radius)
      continue;
    for (const InputSpec& s : n.type->inputs()) consider(n, PortHit{int(i), false, s.key, 0});
    for (std::size_t k = 0; k < n.type->outputs().size(); ++k)
      consider(n, PortHit{int(i), true, kInputKey, int(k)});
  }
  for (int row = 0; row <= int(doc.namedOutputs.size()); ++row) {  // the output box's sockets
    const Vec2 q = outputSocket(doc, row);
    const float d = std::hypot(q.x - p.x, q.y - p.y);
    if (d <= bestD) {
      bestD = d;
      best = PortHit{kOutputBox, false, kInputKey, row};
    }
  }
  return best;
}

std::vector<std::string> boxSelect(const Document& doc, const Rect& r) {
  std::vector<std::string> ids;
  for (const Node& n : doc.nodes)
    if (nodeBox(n).overlaps(r)) ids.push_back(n.id);
  return ids;
}

std::array<Vec2, 4> linkCurve(Vec2 from, Vec2 to) {
  const float d = std::max(std::abs(to.x - from.x) * 0.5f, 40.0f);
  return {from, Vec2{from.x + d, from.y}, Vec2{to.x - d, to.y}, to};
}

Vec2 bezierPoint(const std::array<Vec2, 4>& c, float t) {
  const float u = 1.0f - t;
  const float a = u * u * u, b = 3.0f * u * u * t, cc = 3.0f * u * t * t, d = t * t * t;
  return {a * c[0].x + b * c[1].x + cc * c[2].x + d * c[3].x, a * c[0].y + b * c[1].y + cc * c[2].y + d * c[3].y};
}

std::optional<LinkHit> hitLink(const Document& doc, Vec2 p, float tolerance) {
  std::optional<LinkHit> best;
  float bestD = tolerance;
  for (std::size_t i = 0; i < doc.nodes.size(); ++i) {
    const Node& n = doc.nodes[i];
    if (!n.type) continue;
    for (const InputSpec& s : n.type->inputs()) {
      const PortRef& link = n.link(s.key);
      if (link.empty()) continue;
      const auto from = producerPort(doc, link);
      if (!from) continue;
      const auto c = linkCurve(portPosition(doc.nodes[std::size_t(from->node)], *from),
                               portPosition(n, PortHit{int(i), false, s.key, 0}));
      // The curve lies inside its control points' box: skip it when `p` is far from that box.
      const Rect hull{{std::min({c[0].x, c[1].x, c[2].x, c[3].x}) - bestD, std::min({c[0].y, c[1].y, c[2].y, c[3].y}) - bestD},
                      {std::max({c[0].x, c[1].x, c[2].x, c[3].x}) + bestD, std::max({c[0].y, c[1].y, c[2].y, c[3].y}) + bestD}};
      if (!hull.contains(p)) continue;
      constexpr int kSegments = 32;
      Vec2 a = c[0];
      for (int k = 1; k <= kSegments; ++k) {
        const Vec2 b = bezierPoint(c, float(k) / float(kSegments));
        const float d = distanceToSegment(p, a, b);
        if (d <= bestD) {
          bestD = d;
          best = LinkHit{int(i), s.key};
        }
        a = b;
      }
    }
  }
  return best;
}

std::optional<std::string> cyclePath(const Document& doc, std::string_view consumer, std::string_view producer) {
  // Depth-first from the producer up its inputs and drivers; reaching the consumer means the producer depends
  // on it.
  if (consumer == producer) return std::string(consumer) + " -> " + std::string(consumer);
  struct Frame {
    int node;
    std::size_t slot;
    std::vector<PortRef> upstream;  // the node's links and drivers (Node::upstream)
  };
  const int start = doc.indexOf(producer);
  if (start < 0) return std::nullopt;
  std::vector<char> seen(doc.nodes.size(), 0);
  std::vector<Frame> stack;
  stack.push_back({start, 0, doc.nodes[std::size_t(start)].upstream()});
  seen[std::size_t(start)] = 1;
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (f.slot >= f.upstream.size()) {
      stack.pop_back();
      continue;
    }
    const PortRef link = f.upstream[f.slot++];
    const int j = doc.indexOf(link.node);
    if (j < 0 || seen[std::size_t(j)]) continue;
    seen[std::size_t(j)] = 1;
    stack.push_back({j, 0, doc.nodes[std::size_t(j)].upstream()});
    if (link.node == consumer) {
      // stack: producer <- ... <- consumer (each the input of the one before). Data flows the other way.
      std::string path;
      for (auto it = stack.rbegin(); it != stack.rend(); ++it) path += doc.nodes[std::size_t(it->node)].id + " -> ";
      return path + std::string(consumer);
    }
  }
  return std::nullopt;
}

Result<LinkEdit> connection(const Document& doc, const PortHit& a, const PortHit& b) {
  if (a.output && b.output) return Error("cannot link an output to an output: drag from an output to an input");
  if (!a.output && !b.output) return Error("cannot link an input to an input: drag from an input to an output");
  const PortHit& out = a.output ? a : b;
  const PortHit& in = a.output ? b : a;
  const auto valid = [&](int i) { return i >= 0 && std::size_t(i) < doc.nodes.size() && doc.nodes[std::size_t(i)].type; };
  if (in.node == kOutputBox) {  // into the output box: the terrain or a named output reads the port
    if (!valid(out.node) || !outputLink(doc, in.port)) return Error("cannot link: no such node or output");
    const Node& producer = doc.nodes[std::size_t(out.node)];
    const auto outputs = producer.type->outputs();
    if (out.port < 0 || std::size_t(out.port) >= outputs.size())
      return Error("a " + std::string(producer.typeName()) + " node has no output port " + std::to_string(out.port));
    return LinkEdit{{}, kInputKey, PortRef::to(producer.id, outputs[std::size_t(out.port)].name), in.port};
  }
  if (!valid(out.node) || !valid(in.node)) return Error("cannot link: no such node");
  const Node& producer = doc.nodes[std::size_t(out.node)];
  const Node& consumer = doc.nodes[std::size_t(in.node)];
  if (!consumer.type->hasInput(in.slot))
    return Error(noSuchInput(*consumer.type, in.slot).message());
  const auto outputs = producer.type->outputs();
  if (out.port < 0 || std::size_t(out.port) >= outputs.size())
    return Error("a " + std::string(producer.typeName()) + " node has no output port " + std::to_string(out.port));
  if (auto cycle = cyclePath(doc, consumer.id, producer.id))
    return Error("cannot link " + producer.id + " into " + consumer.id + ": it would make a cycle " + *cycle);
  return LinkEdit{consumer.id, in.slot, PortRef::to(producer.id, outputs[std::size_t(out.port)].name)};
}

Vec2 snapToGrid(Vec2 p) {
  return {std::round(p.x / graph::kGridStep) * graph::kGridStep, std::round(p.y / graph::kGridStep) * graph::kGridStep};
}

}  // namespace orogen::ui::canvas
