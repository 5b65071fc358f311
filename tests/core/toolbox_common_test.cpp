// Properties every toolbox node shares: registered with a help line and a valid schema, finite output,
// bit-identical for 1, 2 and 3 threads through the evaluator, seed sensitivity for seeded nodes, and
// resolution independence for the world-coordinate ones.
#include "toolbox_test_util.hpp"

namespace orogen {
namespace {

using namespace toolbox_test;

const std::vector<std::string> kToolboxTypes = {
    "radial", "linear_gradient", "clamp", "remap", "normalise", "invert", "power", "curve",
    "blur", "sharpen", "white_noise", "quantise", "height_mask", "slope_mask", "mix", "lerp",
    "add", "subtract", "multiply", "min", "max", "join",
};

// base (cone) -> grain (white noise) -> gradient (second input) -> the node under test.
Document docFor(const std::string& type, int w, int h) {
  Document d;
  d.terrain.width = w;
  d.terrain.height = h;
  d.terrain.sizeMetres = 8000.0;
  Node* base = *d.addNode("radial");
  EXPECT_TRUE(base->params.setFromText("profile", "cone"));
  Node* grain = *d.addNode("white_noise");
  EXPECT_TRUE(grain->params.set("amplitude", 0.05));
  const std::string grainId = grain->id;
  Node* grad = *d.addNode("linear_gradient");  // (invalidates the pointers above)
  EXPECT_TRUE(grad->params.set("direction", 30.0));
  const std::string gradId = grad->id;
  auto n = d.addNode(type);
  EXPECT_TRUE(n) << n.error().describe();
  (*n)->inputs.input = grainId;
  if ((*n)->type->category() == NodeCategory::Combiner) (*n)->inputs.input2 = gradId;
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

TEST_P(ToolboxNodeTest, SeedChangesSeededNodes) {
  Document d = docFor(GetParam(), 65, 65);
  Node& n = d.nodes.back();
  if (n.params.indexOf(kSeedKey) < 0) GTEST_SKIP() << "not seeded";
  const Heightmap a = evalDoc(d, 2);
  ASSERT_TRUE(n.params.set(kSeedKey, 12345));
  EXPECT_NE(a, evalDoc(d, 2));
}

INSTANTIATE_TEST_SUITE_P(All, ToolboxNodeTest, ::testing::ValuesIn(kToolboxTypes),
                         [](const auto& info) { return info.param; });

// World coordinates: the same document at 129² and 257² shows the same shapes (compare at 129² samples).
TEST(ToolboxResolution, WorldCoordinateNodesDoNotDependOnResolution) {
  for (const char* type : {"radial", "linear_gradient", "blur", "slope_mask", "height_mask", "join"}) {
    Document d;
    d.terrain.width = d.terrain.height = 129;
    Node* base = *d.addNode("radial");
    ASSERT_TRUE(base->params.set("radius", 6000.0));
    if (std::string_view(type) != "radial") {
      auto n = d.addNode(type);
      ASSERT_TRUE(n);
      if ((*n)->type->category() == NodeCategory::Combiner) {
        ASSERT_TRUE(d.addNode("linear_gradient"));
        std::swap(d.nodes[1], d.nodes[2]);  // radial, gradient, combiner
        d.nodes[2].inputs.input = d.nodes[0].id;
        d.nodes[2].inputs.input2 = d.nodes[1].id;
      }
      if (std::string_view(type) == "height_mask") { ASSERT_TRUE(d.nodes.back().params.set("falloff", 400.0)); }
      if (std::string_view(type) == "slope_mask") {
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
    EXPECT_LT(worst, std::string_view(type) == "slope_mask" ? 0.05 : 0.02) << type;
    RecordProperty(type, std::to_string(worst));
  }
}

}  // namespace
}  // namespace orogen
