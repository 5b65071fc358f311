// The graph canvas's geometry, shared by the editor's canvas (src/ui/graph_canvas.hpp) and the automatic
// layout: the size of a node's box from its type's input slots and output ports, where each port sits on
// it, and layoutGraph(), which places the nodes that have no position yet (Node::placed false: an old
// project file, a node added from the stack).
//
// Canvas units: +x right, +y down; at zoom 1 one unit is one screen pixel. A box:
//
//   +--------------------------+   header: the node's name (kHeaderHeight)
//   o input          height o  |   one row per port (kPortRowHeight): input slots on the left edge,
//   o mask             flow o  |   output ports on the right edge, in table order
//   |      [thumbnail]         |   the output's thumbnail (kThumbnailSize square, kPadding around)
//   +--------------------------+
#pragma once

#include <span>
#include <string_view>

namespace orogen {

class Document;
class NodeType;

struct Vec2 {
  float x = 0.0f, y = 0.0f;
  bool operator==(const Vec2&) const = default;
};

namespace graph {

inline constexpr float kBoxWidth = 160.0f;
inline constexpr float kHeaderHeight = 22.0f;
inline constexpr float kPortRowHeight = 18.0f;
inline constexpr float kThumbnailSize = 64.0f;
inline constexpr float kPadding = 6.0f;
inline constexpr float kGridStep = 20.0f;      // node positions snap to it; a duplicate is offset by one step
inline constexpr float kColumnGap = 60.0f;     // layoutGraph(): between the columns of boxes
inline constexpr float kRowGap = 20.0f;        // layoutGraph(): between boxes in a column

// Port rows of a box: max(input slots, output ports), at least one.
int portRows(const NodeType* type);
// Width and height of the box of a node of `type` (null: a box with one row, as for an unknown type).
Vec2 boxSize(const NodeType* type);
// Offsets from the box's top-left corner: input slot number `i` of type->inputs() (left edge), output
// port number `i` of type->outputs() (right edge).
Vec2 inputPortOffset(int i);
Vec2 outputPortOffset(int i);
// The square the thumbnail fills, as an offset from the box's top-left corner and its side.
Vec2 thumbnailOffset(const NodeType* type);

}  // namespace graph

// Gives every node with placed == false a position (and sets placed): columns by the longest path from the
// sources along the links (a node without inputs is in column 0, a node in column c + 1 of its deepest
// input), rows in document order within a column; a box that would overlap any other box (placed before
// or by this call) moves down below it. Positions are whole canvas units. Placed nodes do not move.
// Returns how many nodes it placed. With `only` (a node id), places that node alone (if unplaced), the
// other unplaced nodes neither move nor count as obstacles: a command that adds one node changes no other.
int layoutGraph(Document& doc, std::string_view only = {});

}  // namespace orogen
