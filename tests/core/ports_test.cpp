// Node ports: declared outputs, NODE:PORT links, requested outputs, the cache per port.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/document.hpp"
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
  EXPECT_FLOAT_EQ(*hi, 1.0f) << "a mask is 0..1 and something came to rest";
  // The radial node's height is the input of the erosion, not the eroded result.
  EXPECT_NE(*r->outputs[1], *r->heightmap);
  auto alone = evaluate([&] {
    Document one = d;
    one.nodes.pop_back();
    return one;
  }());
  ASSERT_TRUE(alone);
  EXPECT_EQ(*r->outputs[1], *alone->heightmap);
}

TEST(Ports, AMaskLinkedToAPortLimitsTheNode) {
  Document d = steepWithThermal();
  ASSERT_TRUE(d.addNode("constant"));
  ASSERT_TRUE(d.nodes[2].params.set("height", 1.0));
  d.nodes[2].link(Slot::Mask) = PortRef::parse("thermal:talus");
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
  d.nodes[2].link(Slot::Mask) = PortRef::parse("thermal");  // masked by the height
  EvalCache cache;
  EvalOptions o;
  o.cache = &cache;
  auto byHeight = evaluate(d, o);
  ASSERT_TRUE(byHeight);
  d.nodes[2].link(Slot::Mask) = PortRef::parse("thermal:talus");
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
  bad.nodes[2].link(Slot::Mask) = PortRef::parse("radial:talus");
  auto v = bad.validate();
  ASSERT_FALSE(v);
  EXPECT_NE(v.error().describe().find("a radial node has no port 'talus' (ports: height)"), std::string::npos)
      << v.error().describe();
}

}  // namespace
}  // namespace orogen
