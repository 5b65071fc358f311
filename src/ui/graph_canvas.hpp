// The graph canvas's pure logic (no ImGui, no window; tested by tests/ui/graph_canvas_test.cpp): the view
// transform (pan and zoom toward a point), hit tests of boxes, ports and links, box selection, and the rules
// of a port-to-port drag (which link it asks for, or why it is refused: output to output, input to input, a
// slot the node's type lacks, a cycle). src/ui/panel_graph.cpp draws the canvas and turns its input into
// these calls and into commands (edit_commands.hpp). Box geometry: core/graph_layout.hpp.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/document.hpp"
#include "core/graph_layout.hpp"

namespace orogen::ui::canvas {

inline constexpr float kMinZoom = 0.1f, kMaxZoom = 3.0f;

struct Rect {
  Vec2 min, max;
  bool contains(Vec2 p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
  bool overlaps(const Rect& o) const {
    return min.x <= o.max.x && o.min.x <= max.x && min.y <= o.max.y && o.min.y <= max.y;
  }
};
// The rectangle spanned by two corners in any order.
Rect spanned(Vec2 a, Vec2 b);

// Canvas units to screen pixels: screen = origin + pan + canvas * zoom (origin: the panel's top-left corner).
struct View {
  Vec2 pan;
  float zoom = 1.0f;

  Vec2 toScreen(Vec2 canvas, Vec2 origin) const;
  Vec2 toCanvas(Vec2 screen, Vec2 origin) const;
  // Multiplies the zoom by `factor` (clamped to [kMinZoom, kMaxZoom]) keeping the canvas point under the
  // screen point `at` where it is.
  void zoomAt(Vec2 at, Vec2 origin, float factor);
  // Fits `bounds` (canvas units) into a panel of `size` pixels with `margin` pixels around, at most zoom 1.
  void frame(const Rect& bounds, Vec2 size, float margin = 24.0f);
};

// A node's box on the canvas (Node::x/y and graph::boxSize).
Rect nodeBox(const Node& n);
// The box around every node's box; nullopt for an empty document.
std::optional<Rect> graphBounds(const Document& doc);

// One port of one node: an input slot, or an output port (index into its type's outputs()).
struct PortHit {
  int node = -1;  // index in Document::nodes
  bool output = false;
  std::string_view slot = kInputKey;  // inputs
  int port = 0;             // outputs
  bool operator==(const PortHit&) const = default;
};
// Where a port sits (canvas units); a slot the type lacks sits on row 0.
Vec2 portPosition(const Node& n, const PortHit& port);
// The output port a link names (PortRef::port, "" = height) as a PortHit; nullopt if the node or port is
// not in the document.
std::optional<PortHit> producerPort(const Document& doc, const PortRef& link);

// The output box (Document::output and the named outputs, issue 27): "Output" with one input socket per
// output, row 0 the terrain, row k named output k - 1. Its sockets are PortHits with node kOutputBox (an
// input, port: the row). At Document::outputX/Y when outputPlaced, else right of the graph at the height of
// the output's node.
inline constexpr int kOutputBox = -2;
Rect outputBox(const Document& doc);
Vec2 outputSocket(const Document& doc, int row);
// The link of output row `row` (Document::output, a named output's); null for a row there is not.
const PortRef* outputLink(const Document& doc, int row);

// The stack panel's order (issue 27): every node after the nodes it reads (inputs above their consumers),
// otherwise the document order (a stack built top to bottom shows as it is). Indices into Document::nodes.
std::vector<std::size_t> stackOrder(const Document& doc);

// The topmost node whose box contains `p` (the last in document order: drawn last); -1 if none.
int hitNode(const Document& doc, Vec2 p);
// The port nearest to `p` within `radius` (canvas units); nullopt if none.
std::optional<PortHit> hitPort(const Document& doc, Vec2 p, float radius);
// The ids of the nodes whose boxes overlap `r`, in document order.
std::vector<std::string> boxSelect(const Document& doc, const Rect& r);

// A link's curve: a cubic Bézier from an output port to an input port, leaving and entering horizontally.
std::array<Vec2, 4> linkCurve(Vec2 from, Vec2 to);
Vec2 bezierPoint(const std::array<Vec2, 4>& c, float t);
// The link nearest to `p` within `tolerance` (canvas units): which slot of which node.
struct LinkHit {
  int node = -1;
  std::string_view slot = kInputKey;
  bool operator==(const LinkHit&) const = default;
};
std::optional<LinkHit> hitLink(const Document& doc, Vec2 p, float tolerance);

// The nodes a link from `producer` into `consumer` would close a cycle through (consumer first, in the
// direction the data flows: "a -> b -> a"); nullopt when it would not (producer does not depend on consumer).
std::optional<std::string> cyclePath(const Document& doc, std::string_view consumer, std::string_view producer);

// What dragging from port `a` to port `b` (either order: an output to an input or an input to an output)
// asks for: set `slot` of node `consumer` to `link`. Refused with the message for the status bar: both
// outputs, both inputs, a slot the consumer's type lacks, a port the producer's type lacks, a link that
// would form a cycle (naming it).
struct LinkEdit {
  std::string consumer;
  std::string_view slot = kInputKey;
  PortRef link;
  int outputRow = -1;  // >= 0: into the output box's row instead (consumer empty): cmd::setOutput
};
Result<LinkEdit> connection(const Document& doc, const PortHit& a, const PortHit& b);

// Node positions snapped to the grid (graph::kGridStep).
Vec2 snapToGrid(Vec2 p);

// The canvas's state between frames (part of UiState; not in the document).
struct State {
  bool visible = true;
  View view;
  bool framed = false;  // the view was fitted to the graph once (on first show)
  bool frameRequested = false;
  bool focused = false;  // the canvas window has keyboard focus (F frames the graph, not the terrain)
  enum class Drag { None, Box, Nodes, Link, Output } drag = Drag::None;
  Vec2 dragStart;  // canvas units
  std::vector<std::pair<std::string, Vec2>> dragOrigins;  // Drag::Nodes: each node's position at the start
  Vec2 outputOrigin;  // Drag::Output: the Output box's corner at the start
  bool dragMoved = false;
  PortHit linkFrom;                // Drag::Link: the port the drag holds on to
  std::optional<LinkHit> detached;  // Drag::Link: the link being dragged off its input port
  std::vector<std::string> selection;  // node ids; EditorModel::selectedId() is the one the panels show
  std::string lastPrimary;             // EditorModel::selectedId() last frame
  std::string search;                  // the add menu's filter
  bool menuJustOpened = false;
  Vec2 menuAt;  // canvas units: where the add menu opened (the new node goes there)
  // A copy of the document with a layout for its unplaced nodes (a node added from the stack), for drawing
  // and hit tests; refreshed when the document's revision changes.
  std::uint64_t layoutRevision = ~std::uint64_t(0);
  bool usesLayoutCopy = false;
  Document layoutCopy;
};

}  // namespace orogen::ui::canvas
