// NodeTypeBuilder, map-driven parameters and the run context's window (issue 27): the example type of
// docs/architecture.md, drivers giving the plain value's bits, a gradient varying the result, and the errors.
#include "core/node_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/evaluator.hpp"
#include "core/noise/fractal.hpp"
#include "example_node.hpp"

namespace orogen {
namespace {

Heightmap evalOk(const Document& d, EvalOptions opt = {}) {
  auto r = evaluate(d, opt);
  EXPECT_TRUE(r) << r.error().describe();
  return r ? *r->heightmap : Heightmap();
}

bool sameBits(const Heightmap& a, const Heightmap& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.data().data(), b.data().data(), a.sampleCount() * sizeof(float)) == 0;
}

Document terrain(int w, int h) {
  Document d;
  d.terrain.width = w;
  d.terrain.height = h;
  d.terrain.sizeMetres = 4000.0;
  return d;
}

// A node of a type outside the registry (a test's), its input linked to `input`.
Node nodeOf(const NodeType& type, std::string id, std::string input = {}) {
  Node n;
  n.id = std::move(id);
  n.name = std::string(type.label());
  n.type = &type;
  n.params = ParamSet(type.schema());
  if (!input.empty()) n.link(kInputKey) = PortRef{std::move(input), {}};
  return n;
}

void set(Document& d, const std::string& s) {
  auto st = d.applySetting(s);
  ASSERT_TRUE(st) << st.error().describe();
}
void link(Document& d, const std::string& s) {
  auto st = d.applyLink(s);
  ASSERT_TRUE(st) << st.error().describe();
}

// A driver whose map is 1 everywhere over 0..v gives v itself: the undriven node's bits.
TEST(ParamDrivers, ALinkedConstantMapGivesThePlainValuesBits) {
  for (const char* type : {"fbm", "ridged", "inverse-ridged", "perlin"}) {
    Document plain = terrain(97, 61);
    ASSERT_TRUE(plain.addNode("constant"));
    set(plain, "constant.height=1");
    ASSERT_TRUE(plain.addNode(type));
    set(plain, std::string(type) + ".amplitude=0.375");
    Document driven = plain;
    link(driven, std::string(type) + ".amplitude=constant,0,0.375");
    ASSERT_NE(driven.nodes.back().params.driver("amplitude"), nullptr);
    EXPECT_TRUE(sameBits(evalOk(plain), evalOk(driven))) << type;
    // ... and the keys differ (a driven node is another computation), so caches never mix them.
    EXPECT_NE(*contentKey(plain), *contentKey(driven)) << type;
  }
  // A filter: warp's strength.
  Document plain = terrain(97, 61);
  ASSERT_TRUE(plain.addNode("fbm"));
  ASSERT_TRUE(plain.addNode("constant"));
  set(plain, "constant.height=1");
  plain.nodes[1].link(kInputKey) = {};
  ASSERT_TRUE(plain.addNode("warp"));
  plain.nodes[2].link(kInputKey) = PortRef{"fbm", {}};
  set(plain, "warp.strength=250");
  Document driven = plain;
  link(driven, "warp.strength=constant,0,250");
  EXPECT_TRUE(sameBits(evalOk(plain), evalOk(driven)));
}

// A gradient from 0 (west) to 1 (east) driving the amplitude: each column is the plain node at that column's
// amplitude, and the swing grows from west to east.
TEST(ParamDrivers, AGradientVariesTheResultMonotonically) {
  Document d = terrain(129, 65);
  ASSERT_TRUE(d.addNode("linear-gradient"));
  ASSERT_TRUE(d.addNode("fbm"));
  d.nodes[1].link(kInputKey) = {};
  set(d, "fbm.elevation=0");
  link(d, "fbm.amplitude=linear-gradient,0,1");
  const Heightmap h = evalOk(d);
  Document g = terrain(129, 65);
  ASSERT_TRUE(g.addNode("linear-gradient"));
  const Heightmap grad = evalOk(g);
  ASSERT_LT(grad.at(0, 10), grad.at(128, 10)) << "the gradient runs west to east";
  for (int x : {0, 17, 64, 100, 128}) {
    Document one = terrain(129, 65);
    ASSERT_TRUE(one.addNode("fbm"));
    set(one, "fbm.elevation=0");
    ASSERT_TRUE(one.nodes[0].params.set("amplitude", double(grad.at(x, 0))));
    const Heightmap p = evalOk(one);
    for (int y = 0; y < 65; ++y) ASSERT_EQ(h.at(x, y), p.at(x, y)) << "column " << x << " row " << y;
  }
  // The swing (largest |h|) over eight bands of columns rises from west to east.
  double previous = -1.0;
  for (int band = 0; band < 8; ++band) {
    double swing = 0.0;
    for (int y = 0; y < 65; ++y)
      for (int x = band * 16; x < band * 16 + 16; ++x) swing = std::max(swing, double(std::fabs(h.at(x, y))));
    EXPECT_GE(swing, previous) << "band " << band;
    previous = swing;
  }
  EXPECT_GT(previous, 0.05);
}

// A driven amplitude gives the same bits on every SIMD target and the scalar reference (odd width: tails).
TEST(ParamDrivers, ADrivenAmplitudeIsTheSameOnEverySimdTarget) {
  std::vector<Heightmap> reference;
  for (const std::string& target : noise::simdTargets()) {
    ASSERT_TRUE(noise::forceSimdTarget(target)) << target;
    std::size_t i = 0;
    for (const char* type : {"fbm", "ridged", "inverse-ridged"}) {
      Document d = terrain(203, 9);
      ASSERT_TRUE(d.addNode("linear-gradient"));
      ASSERT_TRUE(d.addNode(type));
      d.nodes[1].link(kInputKey) = {};
      link(d, std::string(type) + ".amplitude=linear-gradient,0.1,1.7");
      const Heightmap m = evalOk(d);
      if (reference.size() <= i)
        reference.push_back(m);
      else
        EXPECT_TRUE(sameBits(m, reference[i])) << target << " differs for " << type;
      ++i;
    }
  }
  ASSERT_TRUE(noise::forceSimdTarget(""));
}

// The map is clamped to 0..1: a map of 2 drives like a map of 1 (the driver's max), and a map reaching 20 keeps
// warp's strength within its driver's range, so warp's reach holds and tiles stay exact (a review found 510 m
// errors on tiles with the map unclamped).
TEST(ParamDrivers, AMapBeyondOneDrivesAtTheDriversMaxAndTilesStayExact) {
  Document one = terrain(97, 61);
  ASSERT_TRUE(one.addNode("fbm"));
  ASSERT_TRUE(one.addNode("constant"));
  one.nodes[1].link(kInputKey) = {};
  set(one, "constant.height=1");
  ASSERT_TRUE(one.addNode("warp"));
  one.nodes[2].link(kInputKey) = PortRef{"fbm", {}};
  link(one, "warp.strength=constant,0,250");
  Document two = one;
  set(two, "constant.height=2");
  EXPECT_TRUE(sameBits(evalOk(one), evalOk(two)));

  Document d = terrain(161, 97);
  ASSERT_TRUE(d.addNode("fbm"));
  ASSERT_TRUE(d.addNode("linear-gradient"));
  d.nodes[1].link(kInputKey) = {};
  ASSERT_TRUE(d.addNode("remap"));  // the gradient stretched to 0..20
  set(d, "remap.to_high=2");
  ASSERT_TRUE(d.addNode("remap"));
  d.nodes[3].link(kInputKey) = PortRef{"remap", {}};
  set(d, "remap-2.to_high=2");
  set(d, "remap-2.from_high=0.2");
  ASSERT_TRUE(d.addNode("warp"));
  d.nodes[4].link(kInputKey) = PortRef{"fbm", {}};
  link(d, "warp.strength=remap-2,0,200");
  const Heightmap whole = evalOk(d);
  const int reach = d.nodes[4].type->reachSamples(d.nodes[4].params, d.terrain.sizeMetres / 160.0);
  EvalOptions opt;
  const int x0 = 60, y0 = 30, w = 40, h = 40;  // a tile, and its window grown by warp's reach
  opt.window = TileRect{x0 - reach, y0 - reach, w + 2 * reach, h + 2 * reach};
  const Heightmap part = evalOk(d, opt);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) ASSERT_EQ(part.at(x + reach, y + reach), whole.at(x0 + x, y0 + y)) << x << "," << y;
}

TEST(ParamDrivers, ErrorsNameTheParameterAndWhatIsAllowed) {
  Document d = terrain(65, 65);
  ASSERT_TRUE(d.addNode("radial"));
  ASSERT_TRUE(d.addNode("fbm"));
  auto st = d.applyLink("fbm.octaves=radial");
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("no input or per-sample parameter 'octaves'"), std::string::npos)
      << st.error().message();
  EXPECT_NE(st.error().message().find("amplitude"), std::string::npos) << st.error().message();
  st = d.applyLink("fbm.amplitude=radial,0,9");
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("between 0 and 4"), std::string::npos) << st.error().message();
  st = d.applyLink("fbm.amplitude=nowhere");
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("nowhere"), std::string::npos) << st.error().message();
  st = d.applyLink("fbm.amplitude=radial:flow");
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("no port 'flow'"), std::string::npos) << st.error().message();
  // A driver that closes a cycle: radial's mask reads fbm, fbm's amplitude would read radial.
  d.nodes[0].link(kMaskKey) = PortRef{"fbm", {}};
  d.nodes[1].link(kInputKey) = {};
  st = d.applyLink("fbm.amplitude=radial");
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("cycle"), std::string::npos) << st.error().message();
  // validate() sees a driver's cycle too (set behind the checks' back).
  ASSERT_TRUE(d.nodes[1].params.setDriver("amplitude", {PortRef{"radial", {}}, 0.0, 1.0}));
  EXPECT_FALSE(d.validate());
  // Not a per-sample parameter, set directly.
  EXPECT_FALSE(d.nodes[1].params.setDriver("octaves", {PortRef{"radial", {}}, 1.0, 2.0}));
}

TEST(ParamDrivers, UnlinkingReturnsThePlainNodeAndItsKey) {
  Document d = terrain(65, 65);
  ASSERT_TRUE(d.addNode("radial"));
  ASSERT_TRUE(d.addNode("fbm"));
  const auto before = *contentKey(d);
  link(d, "fbm.amplitude=radial,0.1,0.6");
  const auto driven = *contentKey(d);
  link(d, "fbm.amplitude=radial,0.1,0.7");
  EXPECT_NE(*contentKey(d), driven) << "the range is part of the key";
  link(d, "fbm.amplitude=");
  EXPECT_EQ(*contentKey(d), before);
  EXPECT_FALSE(d.nodes[1].params.hasDrivers());
}

TEST(ParamDrivers, MemoryEstimateHoldsTheDrivingMap) {
  Document d = terrain(257, 257);
  ASSERT_TRUE(d.addNode("radial"));
  ASSERT_TRUE(d.addNode("fbm"));
  d.nodes[1].link(kInputKey) = {};
  const auto plain = estimateMemory(d);
  link(d, "fbm.amplitude=radial");
  const auto driven = estimateMemory(d);
  ASSERT_TRUE(plain && driven);
  resetMapPeak();
  (void)evalOk(d);
  EXPECT_EQ(plain->peakMaps, 1);   // fbm alone (nothing reads radial)
  EXPECT_EQ(driven->peakMaps, 2);  // radial (read row by row while fbm runs) and fbm's height
  EXPECT_EQ(mapCounters().peak, driven->peakMaps);
}

TEST(NodeTypeBuilder, DeclarationErrorsThrowNamingTheType) {
  const auto noRun = [] {
    NodeTypeBuilder b("t", "T", NodeCategory::Generator, "");
    b.reach(Reach::Local);
    return b.build();
  };
  EXPECT_THROW(noRun(), std::logic_error);
  const auto twice = [] {
    NodeTypeBuilder b("t", "T", NodeCategory::Generator, "");
    b.param("a", "A", 0, 1, 0, "", "");
    b.param("a", "A", 0, 1, 0, "", "");
    b.reach(Reach::Local);
    b.run([](const NodeRun&) { return Status{}; });
    return b.build();
  };
  try {
    twice();
    FAIL() << "a duplicate key must throw";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("node type t: parameter 'a' declared twice"), std::string::npos) << e.what();
  }
  const auto radiusWithoutSamples = [] {
    NodeTypeBuilder b("t", "T", NodeCategory::Filter, "");
    b.reach(Reach::Radius);
    b.run([](const NodeRun&) { return Status{}; });
    return b.build();
  };
  EXPECT_THROW(radiusWithoutSamples(), std::logic_error);
  const auto inputNamedLikeAParam = [] {
    NodeTypeBuilder b("t", "T", NodeCategory::Filter, "");
    b.param("uplift", "Uplift", 0, 1, 0, "", "");
    b.input({"uplift", "Uplift", "", false, ""});
    b.reach(Reach::Local);
    b.run([](const NodeRun&) { return Status{}; });
    return b.build();
  };
  EXPECT_THROW(inputNamedLikeAParam(), std::logic_error);
}

// The example of docs/architecture.md: a type outside the registry, its own input and port, a map-driven
// parameter, exact on a tile without any change to the evaluator.
TEST(NodeTypeBuilder, TheDocumentedExampleWorksAndIsTileExact) {
  const NodeType& ripples = example::ripplesNode();
  ASSERT_EQ(ripples.inputs().size(), 3u);
  EXPECT_EQ(ripples.inputs()[1].key, "damping");
  EXPECT_EQ(ripples.outputIndex("crests"), 1);
  EXPECT_TRUE(ripples.schema()[0].perSample);

  Document d = terrain(161, 97);
  ASSERT_TRUE(d.addNode("fbm"));
  ASSERT_TRUE(d.addNode("radial"));
  d.nodes[1].link(kInputKey) = {};
  d.nodes.push_back(nodeOf(ripples, "ripples", "fbm"));
  d.nodes.back().link("damping") = PortRef{"radial", {}};
  d.output = PortRef{"ripples", {}};
  ASSERT_TRUE(d.validate()) << d.validate().error().describe();
  const Heightmap base = evalOk(d);
  link(d, "ripples.height=radial,0,0.05");
  EvalOptions opt;
  opt.outputs = {PortRef{"ripples", "crests"}};
  auto whole = evaluate(d, opt);
  ASSERT_TRUE(whole) << whole.error().describe();
  EXPECT_FALSE(sameBits(base, *whole->heightmap)) << "the driven height changes the waves";
  // Crests run east to west: the crest port depends on the column only.
  const Heightmap& crests = *whole->outputs[0];
  EXPECT_EQ(crests.at(40, 3), crests.at(40, 90));
  EXPECT_NE(crests.at(40, 3), crests.at(45, 3));
  // A window of the world (a tile and its halo): the same samples, bit for bit.
  EvalOptions tile = opt;
  tile.window = TileRect{50, 20, 70, 40};
  auto part = evaluate(d, tile);
  ASSERT_TRUE(part) << part.error().describe();
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 70; ++x) {
      ASSERT_EQ(part->heightmap->at(x, y), whole->heightmap->at(x + 50, y + 20)) << x << "," << y;
      ASSERT_EQ(part->outputs[0]->at(x, y), crests.at(x + 50, y + 20)) << x << "," << y;
    }
}

// The example in docs/architecture.md is the one compiled here, line for line.
TEST(NodeTypeBuilder, ArchitectureDocShowsTheCompiledExample) {
  const char* src = std::getenv("OROGEN_SOURCE_DIR");
  if (!src) GTEST_SKIP() << "OROGEN_SOURCE_DIR not set";
  const auto read = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string header = read(std::string(src) + "/tests/core/example_node.hpp");
  const auto b = header.find("// BEGIN example\n"), e = header.find("// END example");
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  const std::string code = header.substr(b + 17, e - b - 17);
  const std::string doc = read(std::string(src) + "/docs/architecture.md");
  EXPECT_NE(doc.find("```cpp\n" + code + "```"), std::string::npos)
      << "docs/architecture.md must show tests/core/example_node.hpp's example exactly";
  int lines = 0;
  for (char c : code) lines += c == '\n';
  EXPECT_LE(lines, 60) << "the example stays under 60 lines";
}

}  // namespace
}  // namespace orogen

namespace orogen {
namespace {

// The world range a Range node gets on a tile is part of its cache key: one cache, two ranges, two results
// (with the range left out of the key the second evaluation reused the first's maps).
TEST(RunContext, WorldRangesArePartOfTheCacheKey) {
  Document d = terrain(129, 129);
  ASSERT_TRUE(d.addNode("fbm"));
  ASSERT_TRUE(d.addNode("normalise"));
  EvalCache cache;
  EvalOptions opt;
  opt.cache = &cache;
  opt.window = TileRect{32, 32, 48, 48};
  opt.worldRanges["normalise"] = {0.2f, 0.8f};
  const Heightmap a = evalOk(d, opt);
  const auto keyA = *contentKey(d, 0, 0, opt.window, &opt.worldRanges);
  opt.worldRanges["normalise"] = {0.1f, 0.9f};
  const Heightmap b = evalOk(d, opt);
  const auto keyB = *contentKey(d, 0, 0, opt.window, &opt.worldRanges);
  EXPECT_NE(keyA, keyB);
  EXPECT_FALSE(sameBits(a, b)) << "the second range must not reuse the first's cached maps";
  opt.cache = nullptr;
  EXPECT_TRUE(sameBits(b, evalOk(d, opt)));
}

}  // namespace
}  // namespace orogen
