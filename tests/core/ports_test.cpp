// Node ports: declared outputs, NODE:PORT links, requested outputs, the cache per port.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "core/document.hpp"
#include "core/erosion/port_scale.hpp"
#include "core/evaluator.hpp"

namespace orogen {
namespace {

// A steep cone on fBm, then thermal erosion (fast at 65²): its `talus` port is a real, non-trivial mask.
Document steepWithThermal() {
  Document d;
  d.terrain.width = d.terrain.height = 65;
  d.terrain.sizeMetres = 1000.0;
  d.terrain.maxHeightMetres = 1000.0;
  EXPECT_TRUE(d.addNode("radial"));
  EXPECT_TRUE(d.nodes[0].params.setFromText("profile", "cone"));
  EXPECT_TRUE(d.nodes[0].params.set("radius", 400.0));  // 1000 m over 400 m: far steeper than the talus angle
  EXPECT_TRUE(d.addNode("thermal"));
  EXPECT_TRUE(d.nodes[1].params.set("iterations", 20));
  return d;
}

TEST(Ports, TypesDeclareHeightFirstThenTheirOwn) {
  const NodeType* h = NodeRegistry::instance().find("hydraulic");
  ASSERT_NE(h, nullptr);
  std::vector<std::string_view> names;
  for (const PortSpec& p : h->outputs()) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string_view>{"height", "flow", "erosion", "deposition"}));
  EXPECT_EQ(h->outputIndex(""), 0);
  EXPECT_EQ(h->outputIndex("height"), 0);
  EXPECT_EQ(h->outputIndex("deposition"), 3);
  EXPECT_EQ(h->outputIndex("talus"), -1);
  EXPECT_EQ(NodeRegistry::instance().find("stream-power")->outputIndex("flow"), 1);
  EXPECT_EQ(NodeRegistry::instance().find("thermal")->outputIndex("talus"), 1);
  for (const NodeType* t : NodeRegistry::instance().all()) {
    ASSERT_FALSE(t->outputs().empty()) << t->type();
    EXPECT_EQ(t->outputs()[0].name, kHeightPort) << t->type();
    for (const PortSpec& p : t->outputs()) {
      EXPECT_EQ(p.name.find(':'), std::string_view::npos) << t->type();
      EXPECT_FALSE(p.help.empty()) << t->type() << ":" << p.name;
    }
  }
}

TEST(Ports, PortRefTextRoundTrips) {
  EXPECT_EQ(PortRef::parse("erode:flow"), (PortRef{"erode", "flow"}));
  EXPECT_EQ(PortRef::parse("erode"), (PortRef{"erode", ""}));
  EXPECT_EQ(PortRef::parse("erode:height"), PortRef::parse("erode"));
  EXPECT_EQ(PortRef::parse("erode:flow").text(), "erode:flow");
  EXPECT_EQ(PortRef::parse("erode:height").text(), "erode");
}

TEST(Ports, RequestedOutputIsTheNodesMask) {
  const Document d = steepWithThermal();
  EvalOptions o;
  o.outputs = {PortRef::parse("thermal:talus"), PortRef::parse("radial")};
  auto r = evaluate(d, o);
  ASSERT_TRUE(r) << r.error().describe();
  ASSERT_EQ(r->outputs.size(), 2u);
  const Heightmap& talus = *r->outputs[0];
  const auto [lo, hi] = std::minmax_element(talus.data().begin(), talus.data().end());
  EXPECT_GE(*lo, 0.0f);
  EXPECT_GT(*hi, 0.0f) << "something came to rest";
  EXPECT_LE(*hi, 1.0f) << "a mask is 0..1";
  // The radial node's height is the input of the erosion, not the eroded result.
  EXPECT_NE(*r->outputs[1], *r->heightmap);
  auto alone = evaluate([&] {
    Document one = d;
    one.nodes.pop_back();
    one.output = PortRef{one.nodes.back().id, {}};  // the terrain: the radial node
    return one;
  }());
  ASSERT_TRUE(alone);
  EXPECT_EQ(*r->outputs[1], *alone->heightmap);
}

TEST(Ports, AMaskLinkedToAPortLimitsTheNode) {
  Document d = steepWithThermal();
  ASSERT_TRUE(d.addNode("constant"));
  ASSERT_TRUE(d.nodes[2].params.set("height", 1.0));
  d.nodes[2].link(kMaskKey) = PortRef::parse("thermal:talus");
  ASSERT_TRUE(d.validate());
  EvalOptions o;
  o.outputs = {PortRef::parse("thermal:talus"), PortRef::parse("thermal")};
  auto r = evaluate(d, o);
  ASSERT_TRUE(r) << r.error().describe();
  const Heightmap& talus = *r->outputs[0];
  const Heightmap& eroded = *r->outputs[1];
  for (int y = 0; y < 65; y += 3)
    for (int x = 0; x < 65; x += 3) {
      const float in = eroded.at(x, y), m = talus.at(x, y);
      ASSERT_FLOAT_EQ(r->heightmap->at(x, y), in + (1.0f - in) * m) << x << "," << y;
    }
}

TEST(Ports, CacheIsKeyedByPortAndRunsAgainForAPortItSkipped) {
  Document d = steepWithThermal();
  ASSERT_TRUE(d.addNode("constant"));
  d.nodes[2].link(kMaskKey) = PortRef::parse("thermal");  // masked by the height
  EvalCache cache;
  EvalOptions o;
  o.cache = &cache;
  auto byHeight = evaluate(d, o);
  ASSERT_TRUE(byHeight);
  d.nodes[2].link(kMaskKey) = PortRef::parse("thermal:talus");
  auto byTalus = evaluate(d, o);
  ASSERT_TRUE(byTalus);
  EXPECT_NE(*byHeight->heightmap, *byTalus->heightmap) << "the port is part of the consumer's cache key";
  // Thermal ran again the second time (its first run skipped the talus port nobody asked for) ...
  EXPECT_FALSE(byTalus->timings[1].cached);
  // ... and is cached now that it has both.
  auto again = evaluate(d, o);
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->timings[1].cached);
  EXPECT_TRUE(again->timings[2].cached);
  EXPECT_EQ(*again->heightmap, *byTalus->heightmap);
}

TEST(Ports, NodesAfterAnErosionNodeReuseItsCachedResult) {
  Document d = steepWithThermal();
  ASSERT_TRUE(d.addNode("clamp"));
  EvalCache cache;
  EvalOptions o;
  o.cache = &cache;
  ASSERT_TRUE(evaluate(d, o));
  ASSERT_TRUE(d.nodes[2].params.set("high", 0.5));
  auto r = evaluate(d, o);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->timings[0].cached);
  EXPECT_TRUE(r->timings[1].cached) << "the erosion node ran again for an edit below it";
  EXPECT_FALSE(r->timings[2].cached);
}

TEST(Ports, BadOutputsAndLinksAreUsageErrorsNamingThePorts) {
  Document d = steepWithThermal();
  EvalOptions o;
  o.outputs = {PortRef::parse("thermal:flow")};
  auto r = evaluate(d, o);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind(), Error::Kind::Usage);
  EXPECT_NE(r.error().describe().find("no port 'flow' (ports: height, talus)"), std::string::npos)
      << r.error().describe();
  o.outputs = {PortRef::parse("nope")};
  EXPECT_FALSE(evaluate(d, o));
  d.nodes[1].enabled = false;
  o.outputs = {PortRef::parse("thermal:talus")};
  r = evaluate(d, o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().describe().find("disabled"), std::string::npos) << r.error().describe();

  Document bad = steepWithThermal();
  ASSERT_TRUE(bad.addNode("constant"));
  bad.nodes[2].link(kMaskKey) = PortRef::parse("radial:talus");
  auto v = bad.validate();
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().describe().find("a radial node has no port 'talus' (ports: height)"), std::string::npos)
      << v.error().describe();
}

// ---- erosion ports in world units (issue 26, item 9): a port is the same on a tile as on the whole world
// where the algorithm's reach allows, and the same at two resolutions where the erosion is.

// Two radial cones on flat ground: a steep, tall one on the east, a lower one on the west; `then` adds the
// erosion node under test.
Document twoCones(int w, int h, double sizeMetres, double eastRadius, double westRadius) {
  Document d;
  d.terrain.width = w;
  d.terrain.height = h;
  d.terrain.sizeMetres = sizeMetres;
  d.terrain.maxHeightMetres = 1000.0;
  EXPECT_TRUE(d.addNode("radial"));
  EXPECT_TRUE(d.nodes[0].params.setFromText("profile", "cone"));
  EXPECT_TRUE(d.nodes[0].params.set("center_x", 0.75));
  EXPECT_TRUE(d.nodes[0].params.set("radius", eastRadius));
  EXPECT_TRUE(d.addNode("radial"));
  EXPECT_TRUE(d.nodes[1].params.setFromText("profile", "cone"));
  EXPECT_TRUE(d.nodes[1].params.setFromText("blend", "max"));
  EXPECT_TRUE(d.nodes[1].params.set("center_x", 0.2));
  EXPECT_TRUE(d.nodes[1].params.set("radius", westRadius));
  EXPECT_TRUE(d.nodes[1].params.set("height", 0.4));
  return d;
}

// The port of the last node over the whole world and over the window [0, winW) x [0, h) (a west tile and
// its halo); calls check(x, y, world, window) at every sample of the window.
void compareWindow(const Document& d, const std::string& port, int winW,
                   const std::function<void(int, int, float, float)>& check) {
  EvalOptions o;
  o.outputs = {PortRef::parse(port)};
  auto whole = evaluate(d, o);
  ASSERT_TRUE(whole) << whole.error().describe();
  o.window = TileRect{0, 0, winW, d.terrain.height};
  auto tile = evaluate(d, o);
  ASSERT_TRUE(tile) << tile.error().describe();
  const Heightmap& a = *whole->outputs[0];
  const Heightmap& b = *tile->outputs[0];
  ASSERT_EQ(b.width(), winW);
  for (int y = 0; y < d.terrain.height; ++y)
    for (int x = 0; x < winW; ++x) check(x, y, a.at(x, y), b.at(x, y));
}

// Thermal relaxation reaches `iterations` samples (13 here): beyond that from the window's inner edge a
// tile's heights are the world's bit for bit, and so must its talus port be. Scaled by each map's maximum
// (before) the tile's mask, which does not hold the east cone's scree, read up to 3x the world's.
TEST(Ports, ThermalTalusOnATileIsTheWorldsAwayFromItsEdge) {
  Document d = twoCones(97, 65, 1500.0, 300.0, 250.0);  // 15.6 m spacing; 1000 m over 300 m: far past 35°
  ASSERT_TRUE(d.addNode("thermal"));
  ASSERT_TRUE(d.nodes[2].params.set("iterations", 20));  // 13 steps at 15.6 m
  const int winW = 49, reach = 14;
  int compared = 0, nonZero = 0;
  compareWindow(d, "thermal:talus", winW, [&](int x, int y, float world, float tile) {
    if (x >= winW - 1 - reach) return;
    ++compared;
    nonZero += world > 0.0f;
    ASSERT_EQ(world, tile) << x << "," << y;
  });
  EXPECT_GT(compared, 2000);
  EXPECT_GT(nonZero, 100) << "the west cone sheds scree inside the compared part";
}

// Drainage area on a cone's flanks comes from the flank above only: inside the window it is the world's
// (stream power with no time steps routes the input). The flat ground between the cones drains to the
// edges, a global reach: it is left out. Over log(window cells) (before) every tile sample differed.
TEST(Ports, StreamPowerFlowOnATileIsTheWorldsOnTheHillsItHoldsWhole) {
  Document d = twoCones(97, 65, 30000.0, 6000.0, 5000.0);  // 312 m spacing: every cell is over a hectare
  ASSERT_TRUE(d.addNode("stream-power"));
  ASSERT_TRUE(d.nodes[2].params.set("duration", 0.0));
  ASSERT_TRUE(d.nodes[2].params.set("amount", 0.0));  // run for `duration`: no steps
  auto input = evaluate([&] {
    Document cones = d;
    cones.nodes.pop_back();
    cones.output = PortRef{cones.nodes.back().id, {}};
    return cones;
  }());
  ASSERT_TRUE(input);
  const int winW = 49;
  int compared = 0;
  compareWindow(d, "stream-power:flow", winW, [&](int x, int y, float world, float tile) {
    if (x == 0 || y == 0 || y == 64 || x >= winW - 1 || !(input->heightmap->at(x, y) > 0.0f)) return;
    ++compared;
    ASSERT_GT(world, 0.0f) << x << "," << y;
    ASSERT_FLOAT_EQ(world, tile) << x << "," << y;
  });
  EXPECT_GT(compared, 500);
}

}  // namespace
}  // namespace orogen
