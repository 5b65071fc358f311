// core/graph_layout: box sizes from the type's ports and the automatic layout of nodes without positions.
#include "core/graph_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/document.hpp"

namespace orogen {
namespace {

// A node without links (Document::addNode chains it to the node above; these tests link explicitly).
Node& add(Document& d, std::string_view type) {
  auto n = d.addNode(type);
  EXPECT_TRUE(n) << type;
  (*n)->links = {};
  return **n;
}

struct Box {
  float x0, y0, x1, y1;
};
Box box(const Node& n) {
  const Vec2 s = graph::boxSize(n.type);
  return {n.x, n.y, n.x + s.x, n.y + s.y};
}
bool overlap(const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

void expectNoOverlap(const Document& d) {
  for (std::size_t i = 0; i < d.nodes.size(); ++i)
    for (std::size_t j = i + 1; j < d.nodes.size(); ++j)
      EXPECT_FALSE(overlap(box(d.nodes[i]), box(d.nodes[j])))
          << d.nodes[i].id << " at " << d.nodes[i].x << "," << d.nodes[i].y << " overlaps " << d.nodes[j].id << " at "
          << d.nodes[j].x << "," << d.nodes[j].y;
}

TEST(GraphLayout, BoxHasARowPerPortAndRoomForTheThumbnail) {
  const NodeType* fbm = NodeRegistry::instance().find("fbm");
  const NodeType* hydraulic = NodeRegistry::instance().find("hydraulic");
  ASSERT_TRUE(fbm && hydraulic);
  const int fbmRows = std::max<int>(fbm->inputs().size(), fbm->outputs().size());
  const int hydRows = std::max<int>(hydraulic->inputs().size(), hydraulic->outputs().size());
  ASSERT_GT(hydRows, fbmRows) << "the erosion node has more ports (flow, erosion, ...)";
  EXPECT_EQ(graph::portRows(fbm), fbmRows);
  EXPECT_FLOAT_EQ(graph::boxSize(hydraulic).y - graph::boxSize(fbm).y, float(hydRows - fbmRows) * graph::kPortRowHeight);
  // The thumbnail sits below the last port row and inside the box.
  const Vec2 t = graph::thumbnailOffset(hydraulic);
  EXPECT_GE(t.y, graph::inputPortOffset(hydRows - 1).y + graph::kPortRowHeight * 0.5f);
  EXPECT_LE(t.y + graph::kThumbnailSize, graph::boxSize(hydraulic).y);
  EXPECT_FLOAT_EQ(graph::outputPortOffset(0).x, graph::boxSize(fbm).x);
  EXPECT_FLOAT_EQ(graph::inputPortOffset(0).x, 0.0f);
}

// A document as an old file gives it: no node has a position.
TEST(GraphLayout, PlacesEveryNodeInColumnsByDepthWithoutOverlap) {
  Document d;
  add(d, "fbm");                                   // source
  add(d, "ridged");                                // source
  Node& blend = add(d, "add");                     // fbm + ridged
  blend.link(kInputKey) = PortRef::to("fbm", "height");
  blend.link(kInput2Key) = PortRef::to("ridged", "height");
  Node& erode = add(d, "hydraulic");
  erode.link(kInputKey) = PortRef::to("add", "height");
  Node& terrace = add(d, "terrace");
  terrace.link(kInputKey) = PortRef::to("hydraulic", "height");
  terrace.link(kMaskKey) = PortRef::to("hydraulic", "flow");
  add(d, "perlin");  // another source, after the others in document order
  for (int k = 0; k < 12; ++k) add(d, "constant");  // a tall column of sources
  for (const Node& n : d.nodes) ASSERT_FALSE(n.placed);

  EXPECT_EQ(layoutGraph(d), int(d.nodes.size()));
  for (const Node& n : d.nodes) {
    EXPECT_TRUE(n.placed) << n.id;
    EXPECT_EQ(n.x, std::round(n.x)) << "whole canvas units (the file stores integers)";
    EXPECT_EQ(n.y, std::round(n.y));
  }
  expectNoOverlap(d);
  const auto col = [&](std::string_view id) { return d.findNode(id)->x; };
  EXPECT_EQ(col("fbm"), 0.0f);
  EXPECT_EQ(col("ridged"), 0.0f);
  EXPECT_EQ(col("perlin"), 0.0f);
  EXPECT_GT(col("add"), col("fbm"));
  EXPECT_GT(col("hydraulic"), col("add"));
  EXPECT_GT(col("terrace"), col("hydraulic"));
  EXPECT_EQ(col("add") - col("fbm"), graph::kBoxWidth + graph::kColumnGap);
  // Rows in document order within a column.
  EXPECT_LT(d.findNode("fbm")->y, d.findNode("ridged")->y);
  EXPECT_LT(d.findNode("ridged")->y, d.findNode("perlin")->y);
  EXPECT_EQ(layoutGraph(d), 0) << "nothing left to place";
}

TEST(GraphLayout, PlacedNodesStayAndNewOnesGoAroundThem) {
  Document d;
  add(d, "fbm");
  Node& t = add(d, "terrace");
  t.link(kInputKey) = PortRef::to("fbm", "height");
  // A node the user put exactly where the layout would put the first source.
  Node& p = add(d, "perlin");
  p.x = 0.0f;
  p.y = 0.0f;
  p.placed = true;
  Node& q = add(d, "ridged");  // and one in column 1's way
  q.x = graph::kBoxWidth + graph::kColumnGap + 10.0f;
  q.y = 5.0f;
  q.placed = true;
  EXPECT_EQ(layoutGraph(d), 2);
  EXPECT_EQ(d.findNode("perlin")->x, 0.0f);
  EXPECT_EQ(d.findNode("perlin")->y, 0.0f);
  EXPECT_EQ(d.findNode("ridged")->y, 5.0f);
  expectNoOverlap(d);
}

TEST(GraphLayout, OnlyOneNodeLeavesTheOthersUnplaced) {
  Document d;
  add(d, "fbm");
  add(d, "terrace").link(kInputKey) = PortRef::to("fbm", "height");
  add(d, "perlin");
  EXPECT_EQ(layoutGraph(d, "terrace"), 1);
  EXPECT_TRUE(d.findNode("terrace")->placed);
  EXPECT_EQ(d.findNode("terrace")->x, graph::kBoxWidth + graph::kColumnGap) << "its column from its depth";
  EXPECT_FALSE(d.findNode("fbm")->placed);
  EXPECT_FALSE(d.findNode("perlin")->placed);
  EXPECT_EQ(layoutGraph(d, "terrace"), 0) << "already placed";
  EXPECT_EQ(layoutGraph(d), 2);
  expectNoOverlap(d);
}

TEST(GraphLayout, ACycleDoesNotHangTheLayout) {
  Document d;  // documents refuse cycles; the layout still ends on one (a damaged file before validation)
  add(d, "terrace");
  add(d, "terrace");
  d.nodes[0].link(kInputKey) = PortRef::to(d.nodes[1].id, "height");
  d.nodes[1].link(kInputKey) = PortRef::to(d.nodes[0].id, "height");
  EXPECT_EQ(layoutGraph(d), 2);
  expectNoOverlap(d);
}

// A map driving a parameter is an edge too: the driven node goes right of its map.
TEST(GraphLayout, ADriverPutsTheDrivenNodeRightOfItsMap) {
  Document d;
  add(d, "radial");
  add(d, "fbm");
  ASSERT_TRUE(d.nodes[1].params.setDriver("amplitude", {PortRef{d.nodes[0].id, {}}, 0.0, 0.5}));
  EXPECT_EQ(layoutGraph(d), 2);
  EXPECT_GT(d.nodes[1].x, d.nodes[0].x);
  expectNoOverlap(d);
}

}  // namespace
}  // namespace orogen
