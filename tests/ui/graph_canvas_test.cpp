// The graph canvas's logic without a window (ui/graph_canvas.hpp) and its commands (edit_commands.hpp:
// moveNodes, removeNodes, duplicateNodes, links through setLink), undone and redone on a CommandStack.
#include "ui/graph_canvas.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/project.hpp"
#include "ui/command_stack.hpp"
#include "ui/edit_commands.hpp"

namespace orogen::ui {
namespace {

using canvas::PortHit;

void place(Node& n, float x, float y) {
  n.x = x;
  n.y = y;
  n.placed = true;
}

// fbm -> terrace -> hydraulic, and a perlin beside; in columns 300 units apart.
Document chain() {
  Document d;
  EXPECT_TRUE(d.addNode("fbm"));
  EXPECT_TRUE(d.addNode("terrace"));
  EXPECT_TRUE(d.addNode("hydraulic"));
  EXPECT_TRUE(d.addNode("perlin"));
  d.nodes[1].link(kInputKey) = PortRef::to("fbm", "height");
  d.nodes[2].link(kInputKey) = PortRef::to("terrace", "height");
  place(d.nodes[0], 0, 0);
  place(d.nodes[1], 300, 0);
  place(d.nodes[2], 600, 0);
  place(d.nodes[3], 0, 400);
  EXPECT_TRUE(d.validate());
  return d;
}

TEST(GraphCanvas, ViewTransformRoundTrips) {
  const Vec2 origin{390, 520};
  for (float zoom : {0.1f, 0.37f, 1.0f, 2.5f}) {
    canvas::View v;
    v.zoom = zoom;
    v.pan = {-123.5f, 77.25f};
    for (Vec2 p : {Vec2{0, 0}, Vec2{-500, 1200}, Vec2{333.3f, -44.4f}}) {
      const Vec2 s = v.toScreen(p, origin);
      const Vec2 back = v.toCanvas(s, origin);
      EXPECT_NEAR(back.x, p.x, 1e-3f);
      EXPECT_NEAR(back.y, p.y, 1e-3f);
    }
    EXPECT_NEAR(v.toScreen({10, 0}, origin).x - v.toScreen({0, 0}, origin).x, 10.0f * zoom, 1e-3f);
  }
}

TEST(GraphCanvas, ZoomKeepsThePointUnderTheCursor) {
  const Vec2 origin{400, 500}, cursor{731, 622};
  canvas::View v;
  v.pan = {40, -30};
  const Vec2 before = v.toCanvas(cursor, origin);
  v.zoomAt(cursor, origin, 1.15f);
  EXPECT_FLOAT_EQ(v.zoom, 1.15f);
  Vec2 after = v.toCanvas(cursor, origin);
  EXPECT_NEAR(after.x, before.x, 1e-3f);
  EXPECT_NEAR(after.y, before.y, 1e-3f);
  // Another point does move (it is a zoom, not a no-op).
  const Vec2 other = v.toScreen({before.x + 100, before.y}, origin);
  EXPECT_NEAR(other.x - cursor.x, 115.0f, 1e-2f);
  for (int i = 0; i < 60; ++i) v.zoomAt(cursor, origin, 0.8f);
  EXPECT_FLOAT_EQ(v.zoom, canvas::kMinZoom) << "clamped";
  after = v.toCanvas(cursor, origin);
  EXPECT_NEAR(after.x, before.x, 1e-2f);
  EXPECT_NEAR(after.y, before.y, 1e-2f);
}

TEST(GraphCanvas, FrameFitsEveryBoxIntoThePanel) {
  const Document d = chain();
  const auto b = canvas::graphBounds(d);
  ASSERT_TRUE(b);
  EXPECT_FLOAT_EQ(b->min.x, 0.0f);
  EXPECT_FLOAT_EQ(b->max.x, 600.0f + graph::kBoxWidth);
  canvas::View v;
  const Vec2 size{500, 300};
  v.frame(*b, size);
  EXPECT_LT(v.zoom, 1.0f);
  for (const Node& n : d.nodes) {
    const canvas::Rect r = canvas::nodeBox(n);
    const Vec2 a = v.toScreen(r.min, {0, 0}), c = v.toScreen(r.max, {0, 0});
    EXPECT_GE(a.x, 0.0f);
    EXPECT_GE(a.y, 0.0f);
    EXPECT_LE(c.x, size.x);
    EXPECT_LE(c.y, size.y);
  }
}

TEST(GraphCanvas, HitTestsFindNodesAndPorts) {
  Document d = chain();
  place(d.nodes[3], 310, 10);  // perlin over terrace: later in the order, drawn on top
  EXPECT_EQ(canvas::hitNode(d, {20, 20}), 0);
  EXPECT_EQ(canvas::hitNode(d, {320, 30}), 3) << "the topmost box";
  EXPECT_EQ(canvas::hitNode(d, {305, 5}), 1);
  EXPECT_EQ(canvas::hitNode(d, {250, 20}), -1);

  // terrace's input port on its left edge, hydraulic's second output (flow, ...) on its right edge.
  const Vec2 in = canvas::portPosition(d.nodes[1], PortHit{1, false, kInputKey, 0});
  EXPECT_FLOAT_EQ(in.x, 300.0f);
  auto h = canvas::hitPort(d, {in.x - 3, in.y + 2}, 8.0f);
  ASSERT_TRUE(h);
  EXPECT_EQ(*h, (PortHit{1, false, kInputKey, 0}));
  const Vec2 out1 = canvas::portPosition(d.nodes[2], PortHit{2, true, kInputKey, 1});
  h = canvas::hitPort(d, {out1.x + 1, out1.y}, 8.0f);
  ASSERT_TRUE(h);
  EXPECT_EQ(*h, (PortHit{2, true, kInputKey, 1}));
  EXPECT_FALSE(canvas::hitPort(d, {out1.x + 20, out1.y}, 8.0f));
  // terrace's mask port is the row below its input.
  const Vec2 mask = canvas::portPosition(d.nodes[1], PortHit{1, false, kMaskKey, 0});
  EXPECT_FLOAT_EQ(mask.y - in.y, graph::kPortRowHeight);
}

TEST(GraphCanvas, BoxSelectTakesTheBoxesItTouches) {
  const Document d = chain();
  EXPECT_EQ(canvas::boxSelect(d, canvas::spanned({-10, -10}, {310, 50})), (std::vector<std::string>{"fbm", "terrace"}));
  EXPECT_EQ(canvas::boxSelect(d, canvas::spanned({700, 500}, {-5, 390})), (std::vector<std::string>{"perlin"}))
      << "corners in any order";
  EXPECT_TRUE(canvas::boxSelect(d, canvas::spanned({200, 300}, {250, 350})).empty());
}

TEST(GraphCanvas, LinkHitFollowsTheCurve) {
  const Document d = chain();
  const Vec2 from = canvas::portPosition(d.nodes[0], PortHit{0, true, kInputKey, 0});
  const Vec2 to = canvas::portPosition(d.nodes[1], PortHit{1, false, kInputKey, 0});
  const auto c = canvas::linkCurve(from, to);
  const Vec2 mid = canvas::bezierPoint(c, 0.5f);
  auto hit = canvas::hitLink(d, {mid.x, mid.y + 2}, 5.0f);
  ASSERT_TRUE(hit);
  EXPECT_EQ(*hit, (canvas::LinkHit{1, kInputKey}));
  EXPECT_FALSE(canvas::hitLink(d, {mid.x, mid.y + 40}, 5.0f));
}

TEST(GraphCanvas, ConnectionRulesRefuseIncompatiblePortsAndCycles) {
  const Document d = chain();
  const PortHit fbmOut{0, true, kInputKey, 0}, terraceIn{1, false, kInputKey, 0};
  const PortHit hydFlow{2, true, kInputKey, 1}, perlinMask{3, false, kMaskKey, 0};
  // Either direction of the drag gives the same link.
  for (auto [a, b] : {std::pair{hydFlow, perlinMask}, std::pair{perlinMask, hydFlow}}) {
    auto e = canvas::connection(d, a, b);
    ASSERT_TRUE(e) << e.error().describe();
    EXPECT_EQ(e->consumer, "perlin");
    EXPECT_EQ(e->slot, kMaskKey);
    EXPECT_EQ(e->link.text(), "hydraulic:" + std::string(d.nodes[2].type->outputs()[1].name));
  }
  auto e = canvas::connection(d, fbmOut, hydFlow);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message().find("output to an output"), std::string::npos);
  e = canvas::connection(d, terraceIn, perlinMask);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message().find("input to an input"), std::string::npos);
  // fbm is a generator: it has no second input.
  ASSERT_FALSE(d.nodes[0].type->hasInput(kInput2Key));
  e = canvas::connection(d, hydFlow, PortHit{0, false, kInput2Key, 0});
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message().find("has no input 'input2'"), std::string::npos) << e.error().message();
  // hydraulic into fbm's input: fbm -> terrace -> hydraulic -> fbm.
  e = canvas::connection(d, PortHit{2, true, kInputKey, 0}, PortHit{0, false, kInputKey, 0});
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message().find("cycle fbm -> terrace -> hydraulic -> fbm"), std::string::npos)
      << e.error().message();
  e = canvas::connection(d, PortHit{1, true, kInputKey, 0}, PortHit{1, false, kMaskKey, 0});
  ASSERT_FALSE(e) << "a node into itself";
  EXPECT_NE(e.error().message().find("cycle"), std::string::npos);
  EXPECT_FALSE(canvas::cyclePath(d, "hydraulic", "fbm")) << "downstream of its producer: no cycle";
}

TEST(GraphCanvas, ConnectAndDisconnectAreOneUndoStepEach) {
  CommandStack s(chain());
  auto e = canvas::connection(s.document(), PortHit{2, true, kInputKey, 1}, PortHit{3, false, kMaskKey, 0});
  ASSERT_TRUE(e);
  ASSERT_TRUE(s.execute(cmd::setLink(e->consumer, e->slot, e->link)));
  EXPECT_EQ(s.document().nodes[3].link(kMaskKey), e->link);
  ASSERT_TRUE(s.execute(cmd::setLink("terrace", kInputKey, {})));  // dragged off and dropped
  EXPECT_TRUE(s.document().nodes[1].link(kInputKey).empty());
  EXPECT_EQ(s.undoCount(), 2u);
  s.undo();
  EXPECT_EQ(s.document().nodes[1].link(kInputKey).text(), "fbm");
  s.undo();
  EXPECT_TRUE(s.document().nodes[3].link(kMaskKey).empty());
  s.redo();
  EXPECT_EQ(s.document().nodes[3].link(kMaskKey), e->link);
}

TEST(GraphCanvas, MovingNodesMergesOneDragIntoOneStep) {
  CommandStack s(chain());
  for (int k = 1; k <= 5; ++k)
    ASSERT_TRUE(s.execute(cmd::moveNodes({{"fbm", Vec2{float(20 * k), 0}}, {"perlin", Vec2{float(20 * k), 400}}})));
  EXPECT_EQ(s.undoCount(), 1u) << "one drag, one step";
  EXPECT_EQ(s.document().nodes[0].x, 100.0f);
  EXPECT_EQ(s.document().nodes[3].x, 100.0f);
  s.closeMerge();  // the drag ended
  ASSERT_TRUE(s.execute(cmd::moveNodes({{"fbm", Vec2{140, 20}}, {"perlin", Vec2{140, 420}}})));
  EXPECT_EQ(s.undoCount(), 2u) << "the next drag is its own step";
  s.undo();
  EXPECT_EQ(s.document().nodes[0].x, 100.0f);
  s.undo();
  EXPECT_EQ(s.document().nodes[0].x, 0.0f);
  EXPECT_FALSE(s.execute(cmd::moveNodes({{"gone", Vec2{1, 1}}})));
  // An unplaced node becomes placed where it was dropped.
  Document d = chain();
  d.nodes[3].placed = false;
  CommandStack s2(d);
  ASSERT_TRUE(s2.execute(cmd::moveNodes({{"perlin", Vec2{40, 60}}})));
  EXPECT_TRUE(s2.document().nodes[3].placed);
}

TEST(GraphCanvas, RemoveNodesClearsLinksToThemInOneStep) {
  CommandStack s(chain());
  ASSERT_TRUE(s.execute(cmd::removeNodes({"fbm", "perlin"})));
  EXPECT_EQ(s.undoCount(), 1u);
  ASSERT_EQ(s.document().nodes.size(), 2u);
  EXPECT_TRUE(s.document().findNode("terrace")->link(kInputKey).empty());
  EXPECT_TRUE(s.document().validate());
  s.undo();
  EXPECT_EQ(s.document(), chain());
}

TEST(GraphCanvas, DuplicateKeepsInputsAndRewiresInternalLinks) {
  Document d = chain();
  CommandStack s(d);
  const std::vector<std::string> ids{"terrace", "hydraulic"};
  const auto copies = cmd::duplicateIds(s.document(), ids);
  ASSERT_EQ(copies, (std::vector<std::string>{"terrace-2", "hydraulic-2"}));
  ASSERT_TRUE(s.execute(cmd::duplicateNodes(ids, copies)));
  EXPECT_EQ(s.undoCount(), 1u);
  const Document& r = s.document();
  ASSERT_EQ(r.nodes.size(), 6u);
  const Node* t2 = r.findNode("terrace-2");
  const Node* h2 = r.findNode("hydraulic-2");
  ASSERT_TRUE(t2 && h2);
  EXPECT_EQ(t2->link(kInputKey).text(), "fbm") << "a copy keeps its input from outside the copied set";
  EXPECT_EQ(h2->link(kInputKey).text(), "terrace-2") << "a link inside the set names the copy";
  EXPECT_EQ(r.findNode("hydraulic")->link(kInputKey).text(), "terrace") << "the originals are untouched";
  EXPECT_EQ(t2->x, 300.0f + graph::kGridStep);
  EXPECT_EQ(t2->y, graph::kGridStep);
  EXPECT_EQ(t2->name, r.findNode("terrace")->name + " copy");
  EXPECT_LT(r.indexOf("terrace-2"), r.indexOf("hydraulic-2"));
  EXPECT_EQ(r.output, d.output) << "the terrain output stays the same";
  EXPECT_TRUE(r.validate()) << r.validate().error().describe();
  // Duplicating the output's node keeps the output where it was (the copy goes after it).
  ASSERT_TRUE(s.execute(cmd::duplicateNodes({d.output.node}, cmd::duplicateIds(s.document(), {d.output.node}))));
  EXPECT_EQ(s.document().output, d.output);
  EXPECT_EQ(s.document().indexOf(d.output.node + "-2"), s.document().indexOf(d.output.node) + 1);
  s.undo();
  s.undo();
  EXPECT_EQ(s.document(), d);
}

// Issue 27: the output box. Dragging a node's port onto its terrain socket (either way) asks for
// cmd::setOutput; the socket is hit where it is drawn; the edit is undoable and changes the terrain.
TEST(GraphCanvas, LinkingIntoTheOutputBoxSetsTheTerrain) {
  Document d = chain();  // the terrain: perlin (the last added)
  d.namedOutputs = {{"rock-mask", {}}};
  CommandStack s(d);
  const canvas::Rect box = canvas::outputBox(d);
  EXPECT_GT(box.min.x, canvas::graphBounds(d)->max.x) << "right of the graph";
  const Vec2 terrainSocket = canvas::outputSocket(d, 0);
  const auto hit = canvas::hitPort(d, terrainSocket, 4.0f);
  ASSERT_TRUE(hit);
  EXPECT_EQ(*hit, (canvas::PortHit{canvas::kOutputBox, false, kInputKey, 0}));
  const auto maskHit = canvas::hitPort(d, canvas::outputSocket(d, 1), 4.0f);
  ASSERT_TRUE(maskHit);
  EXPECT_EQ(maskHit->port, 1);
  const canvas::PortHit hydraulicHeight{d.indexOf("hydraulic"), true, kInputKey, 0};
  for (const bool reversed : {false, true}) {
    auto edit = reversed ? canvas::connection(d, *hit, hydraulicHeight) : canvas::connection(d, hydraulicHeight, *hit);
    ASSERT_TRUE(edit) << edit.error().describe();
    EXPECT_EQ(edit->outputRow, 0);
    EXPECT_EQ(edit->link, PortRef::parse("hydraulic"));
  }
  EXPECT_FALSE(canvas::connection(d, *hit, canvas::PortHit{d.indexOf("fbm"), false, kInputKey, 0}))
      << "an input to the output's input";
  ASSERT_TRUE(s.execute(cmd::setOutput("", canvas::connection(d, hydraulicHeight, *hit)->link)).ok());
  EXPECT_EQ(s.document().output, PortRef::parse("hydraulic"));
  EXPECT_EQ(s.document().outputNode()->id, "hydraulic");
  // A port into the named output's socket.
  const canvas::PortHit hydraulicPort1{d.indexOf("hydraulic"), true, kInputKey, 1};
  auto named = canvas::connection(d, hydraulicPort1, *maskHit);
  ASSERT_TRUE(named) << named.error().describe();
  EXPECT_EQ(named->outputRow, 1);
  ASSERT_TRUE(s.execute(cmd::setOutput("rock-mask", named->link)).ok());
  EXPECT_EQ(s.document().namedOutputs[0].link.node, "hydraulic");
  EXPECT_FALSE(s.document().namedOutputs[0].link.port.empty());
  s.undo();
  s.undo();
  EXPECT_EQ(s.document(), d);
  // A placed output box sits where the document says.
  Document placed = d;
  placed.outputX = -500.0f;
  placed.outputY = 80.0f;
  placed.outputPlaced = true;
  EXPECT_EQ(canvas::outputBox(placed).min, (Vec2{-500.0f, 80.0f}));
}

// The stack panel orders by the graph: a node reading one further down the document shows below it.
TEST(GraphCanvas, StackOrderPutsInputsAboveTheirConsumers) {
  Document d = chain();  // fbm, terrace(fbm), hydraulic(terrace), perlin
  EXPECT_EQ(canvas::stackOrder(d), (std::vector<std::size_t>{0, 1, 2, 3}));
  d.nodes[3].link(kInputKey) = {};  // perlin stands alone; the terrace's mask reads it (below in the document)
  d.nodes[1].link(kMaskKey) = PortRef::parse("perlin");
  ASSERT_TRUE(d.validate()) << d.validate().error().describe();
  EXPECT_EQ(canvas::stackOrder(d), (std::vector<std::size_t>{0, 3, 1, 2}));
}

TEST(GraphCanvas, AddNodeWithoutAPositionGetsOneThatOverlapsNothing) {
  CommandStack s(chain());
  auto n = s.document().makeNode("ridged");
  ASSERT_TRUE(n);
  ASSERT_FALSE(n->placed);
  ASSERT_TRUE(s.execute(cmd::addNode(std::move(n).value(), 0)));
  const Node* r = s.document().findNode("ridged");
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->placed);
  for (const Node& o : s.document().nodes) {
    if (o.id == "ridged") continue;
    EXPECT_FALSE(canvas::nodeBox(o).overlaps(canvas::nodeBox(*r))) << o.id;
  }
}

TEST(GraphCanvas, PositionsRoundTripThroughTheProjectFile) {
  const Document d = chain();
  auto back = io::parseProject(io::projectToXml(d), "chain.xml");
  ASSERT_TRUE(back) << back.error().describe();
  ASSERT_EQ(back->document.nodes.size(), d.nodes.size());
  for (std::size_t i = 0; i < d.nodes.size(); ++i) {
    EXPECT_TRUE(back->document.nodes[i].placed);
    EXPECT_EQ(back->document.nodes[i].x, d.nodes[i].x);
    EXPECT_EQ(back->document.nodes[i].y, d.nodes[i].y);
  }
  EXPECT_EQ(back->document, d);
}

// A file from before the canvas (version 2: no positions, an empty input is the node above) opens laid out.
TEST(GraphCanvas, AnOldFileGetsALayoutWithoutOverlaps) {
  std::string xml = "<?xml version=\"1.0\"?>\n<orogen-project version=\"2\">\n"
                    "  <terrain width=\"33\" height=\"33\"/>\n";
  for (const char* n : {"fbm", "terrace", "hydraulic", "perlin", "ridged", "blur", "clamp", "invert"})
    xml += std::string("  <node id=\"") + n + "\" type=\"" + n + "\"/>\n";
  xml += "  <node id=\"mix\" type=\"add\" input2=\"fbm\" mask=\"hydraulic:flow\"/>\n</orogen-project>\n";
  auto p = io::parseProject(xml, "old.xml");
  ASSERT_TRUE(p) << p.error().describe();
  const Document& d = p->document;
  ASSERT_EQ(d.nodes.size(), 9u);
  for (std::size_t i = 0; i < d.nodes.size(); ++i) {
    EXPECT_TRUE(d.nodes[i].placed) << d.nodes[i].id;
    for (std::size_t j = i + 1; j < d.nodes.size(); ++j)
      EXPECT_FALSE(canvas::nodeBox(d.nodes[i]).overlaps(canvas::nodeBox(d.nodes[j])))
          << d.nodes[i].id << " and " << d.nodes[j].id;
  }
  // The chain the old file meant (each input the node above) sets the columns.
  EXPECT_LT(d.findNode("fbm")->x, d.findNode("terrace")->x);
  EXPECT_LT(d.findNode("terrace")->x, d.findNode("hydraulic")->x);
  // Saved, the positions are in the file, and it reads back the same.
  auto again = io::parseProject(io::projectToXml(d), "new.xml");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->document, d);
}

// A cycle through a map driving a parameter is named like one through links.
TEST(GraphCanvas, CyclePathFollowsDrivers) {
  Document d;
  d.terrain.width = d.terrain.height = 33;
  ASSERT_TRUE(d.addNode("radial"));
  ASSERT_TRUE(d.addNode("fbm"));
  d.nodes[1].links = {};
  ASSERT_TRUE(d.nodes[1].params.setDriver("amplitude", {PortRef{"radial", {}}, 0.0, 1.0}));
  // Linking fbm into radial's mask: radial would read fbm, which reads radial through its amplitude.
  const auto cycle = canvas::cyclePath(d, "radial", "fbm");
  ASSERT_TRUE(cycle.has_value());
  EXPECT_EQ(*cycle, "radial -> fbm -> radial");
}

}  // namespace
}  // namespace orogen::ui
