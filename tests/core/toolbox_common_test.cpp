// Properties every toolbox node shares: registered with a help line and a valid schema, finite output,
// bit-identical for 1, 2 and 3 threads through the evaluator, seed sensitivity for seeded nodes, and
// resolution independence for the world-coordinate ones.
#include <algorithm>

#include "toolbox_test_util.hpp"

namespace orogen {
namespace {

using namespace toolbox_test;

const std::vector<std::string> kToolboxTypes = {
    "radial", "linear-gradient", "clamp", "remap", "normalise", "invert", "power", "curve",
    "blur", "sharpen", "white-noise", "quantise", "height-mask", "slope-mask", "mix", "lerp",
    "add", "subtract", "multiply", "min", "max", "join", "simplex", "value-noise", "worley", "voronoi", "warp",
};
const std::vector<std::string> kSeededTypes = {"white-noise", "simplex", "value-noise", "worley", "voronoi", "warp"};

// base (cone) -> grain (white noise) -> gradient (second input) -> the node under test.
Document docFor(const std::string& type, int w, int h) {
  Document d;
  d.terrain.width = w;
  d.terrain.height = h;
  d.terrain.sizeMetres = 8000.0;
  Node* base = *d.addNode("radial");
  EXPECT_TRUE(base->params.setFromText("profile", "cone"));
  Node* grain = *d.addNode("white-noise");
  EXPECT_TRUE(grain->params.set("amplitude", 0.05));
  const std::string grainId = grain->id;
  Node* grad = *d.addNode("linear-gradient");  // (invalidates the pointers above)
  EXPECT_TRUE(grad->params.set("direction", 30.0));
  const std::string gradId = grad->id;
  auto n = d.addNode(type);
  EXPECT_TRUE(n) << n.error().describe();
  (*n)->link(kInputKey) = PortRef::parse(grainId);
  if ((*n)->type->category() == NodeCategory::Combiner) (*n)->link(kInput2Key) = PortRef::parse(gradId);
  return d;
}

Heightmap evalDoc(const Document& d, int threads) {
  EvalOptions opt;
  opt.threads = threads;
  auto r = evaluate(d, opt);
  EXPECT_TRUE(r) << r.error().describe();
  return r ? *r->heightmap : Heightmap(2, 2);
}

class ToolboxNodeTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ToolboxNodeTest, RegisteredWithHelpAndValidDefaults) {
  const NodeType& t = nodeType(GetParam());
  EXPECT_FALSE(t.help().empty());
  EXPECT_FALSE(t.label().empty());
  for (const ParamSpec& p : t.schema()) {
    EXPECT_FALSE(p.help.empty()) << p.key;
    EXPECT_TRUE(validateParam(p, p.defaultValue)) << GetParam() << "." << p.key;
  }
}

TEST_P(ToolboxNodeTest, FiniteAndIdenticalForAnyThreadCount) {
  const Document d = docFor(GetParam(), 97, 61);
  const Heightmap one = evalDoc(d, 1);
  EXPECT_TRUE(allFinite(one));
  EXPECT_EQ(one, evalDoc(d, 2));
  EXPECT_EQ(one, evalDoc(d, 3));
}

TEST(ToolboxSeeds, SeedChangesSeededNodes) {
  for (const std::string& type : kSeededTypes) {
    Document d = docFor(type, 65, 65);
    Node& n = d.nodes.back();
    ASSERT_GE(n.params.indexOf(kSeedKey), 0) << type;
    const Heightmap a = evalDoc(d, 2);
    ASSERT_TRUE(n.params.set(kSeedKey, 12345));
    EXPECT_NE(a, evalDoc(d, 2)) << type << ": node seed";
    ASSERT_TRUE(n.params.set(kSeedKey, 1));
    d.terrain.seed = 77;
    EXPECT_NE(a, evalDoc(d, 2)) << type << ": global seed";
  }
  for (const std::string& type : kToolboxTypes) {
    const bool seeded = std::find(kSeededTypes.begin(), kSeededTypes.end(), type) != kSeededTypes.end();
    EXPECT_EQ(nodeType(type).schema().size() > 0 && ParamSet(nodeType(type).schema()).indexOf(kSeedKey) >= 0, seeded)
        << type;
  }
}

INSTANTIATE_TEST_SUITE_P(All, ToolboxNodeTest, ::testing::ValuesIn(kToolboxTypes),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// World coordinates: the same document at 129² and 257² shows the same shapes (compare at 129² samples).
TEST(ToolboxResolution, WorldCoordinateNodesDoNotDependOnResolution) {
  for (const char* type : {"radial", "linear-gradient", "blur", "slope-mask", "height-mask", "join", "simplex",
                           "value-noise", "worley", "voronoi", "warp"}) {
    Document d;
    d.terrain.width = d.terrain.height = 129;
    Node* base = *d.addNode("radial");
    ASSERT_TRUE(base->params.set("radius", 6000.0));
    if (std::string_view(type) != "radial") {
      auto n = d.addNode(type);
      ASSERT_TRUE(n);
      if ((*n)->type->category() == NodeCategory::Combiner) {
        ASSERT_TRUE(d.addNode("linear-gradient"));
        std::swap(d.nodes[1], d.nodes[2]);  // radial, gradient, combiner
        d.nodes[1].link(kInputKey) = {};  // the gradient stands alone
        d.nodes[2].link(kInputKey) = PortRef::parse(d.nodes[0].id);
        d.nodes[2].link(kInput2Key) = PortRef::parse(d.nodes[1].id);
      }
      if (std::string_view(type) == "voronoi") { ASSERT_TRUE(d.nodes.back().params.setFromText("mode", "cones")); }
      if (std::string_view(type) == "worley") { ASSERT_TRUE(d.nodes.back().params.set("cell_size", 2000.0)); }
      if (std::string_view(type) == "height-mask") { ASSERT_TRUE(d.nodes.back().params.set("falloff", 400.0)); }
      if (std::string_view(type) == "slope-mask") {
        ASSERT_TRUE(d.nodes.back().params.set("low", 14.0));
        ASSERT_TRUE(d.nodes.back().params.set("falloff", 10.0));
      }
    }
    const Heightmap small = evalDoc(d, 2);
    d.terrain.width = d.terrain.height = 257;
    const Heightmap big = evalDoc(d, 2);
    double worst = 0.0;
    for (int y = 0; y < 129; ++y)
      for (int x = 0; x < 129; ++x) worst = std::max(worst, double(std::abs(small.at(x, y) - big.at(2 * x, 2 * y))));
    // Masks are 0..1; the slope's finite differences differ a little between resolutions.
    EXPECT_LT(worst, std::string_view(type) == "slope-mask" ? 0.05 : 0.02) << type;
    RecordProperty(type, std::to_string(worst));
  }
}

}  // namespace
}  // namespace orogen
