// Node outputs are handed out unwritten (issue 16: no zero fill of maps a node overwrites whole). Every node
// type must then write every sample of every output it is given, or declare needsZeroedOutputs(). These
// tests evaluate each registered type with its outputs pre-filled three ways (0, NaN, a huge value) and
// require bit-identical results: a sample a node leaves alone, or reads before writing, shows as a
// difference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/document.hpp"
#include "core/evaluator.hpp"
#include "core/node.hpp"
#include "node_variants.hpp"

namespace orogen {
namespace {

using testing::variantsOf;

// Restores the default (unwritten maps stay unwritten) however a test ends.
struct FillGuard {
  ~FillGuard() { setUnwrittenMapFill(std::nullopt); }
};

struct Outcome {
  std::string error;                 // empty: evaluated
  std::vector<std::vector<float>> maps;  // height then every port
};

Outcome run(const Document& d, const NodeType& type, std::optional<float> fill) {
  setUnwrittenMapFill(fill);
  EvalOptions opt;
  opt.threads = 2;
  for (const PortSpec& p : type.outputs()) opt.outputs.push_back(PortRef{"subject", std::string(p.name)});
  auto r = evaluate(d, opt);
  Outcome o;
  if (!r) {
    o.error = r.error().describe();
    return o;
  }
  for (const auto& m : r->outputs) o.maps.emplace_back(m->data().begin(), m->data().end());
  return o;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(EvaluatorPoison, EveryNodeTypeWritesEveryOutputSample) {
  FillGuard guard;
  int checked = 0;
  for (const NodeType* type : NodeRegistry::instance().all()) {
    for (const auto& [what, d] : variantsOf(*type)) {
      SCOPED_TRACE(std::string(type->type()) + " with " + what);
      const Outcome zero = run(d, *type, 0.0f);
      const Outcome nan = run(d, *type, std::numeric_limits<float>::quiet_NaN());
      const Outcome huge = run(d, *type, 3.0e38f);
      ASSERT_EQ(zero.error, nan.error);
      ASSERT_EQ(zero.error, huge.error);
      if (!zero.error.empty()) continue;  // e.g. the image node without a file: the same error each time
      ASSERT_EQ(zero.maps.size(), type->outputs().size());
      for (std::size_t p = 0; p < zero.maps.size(); ++p) {
        SCOPED_TRACE("port " + std::string(type->outputs()[p].name));
        EXPECT_TRUE(sameBits(zero.maps[p], nan.maps[p])) << "an output sample depends on what the buffer held (NaN)";
        EXPECT_TRUE(sameBits(zero.maps[p], huge.maps[p])) << "an output sample depends on what the buffer held (3e38)";
        int nans = 0;
        for (float v : nan.maps[p]) nans += std::isnan(v);
        EXPECT_EQ(nans, 0);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 150) << "most variants evaluate (175 when this was written)";
}

// Without a test fill, maps are recycled with whatever the last node left in them: a second evaluation of
// the same document is still bit-identical, and so is one after another document ran at the same size.
TEST(EvaluatorPoison, RecycledMapsGiveBitIdenticalResults) {
  Document a;
  a.terrain.width = a.terrain.height = 129;
  (void)a.addNode("fbm");
  (void)a.addNode("terrace");
  Document b = a;
  (void)b.applySetting("fbm.octaves=2");
  auto first = evaluate(a);
  ASSERT_TRUE(first);
  const std::vector<float> want(first->heightmap->data().begin(), first->heightmap->data().end());
  first = Result<EvalResult>(Error("dropped"));  // its maps go back to the pool
  ASSERT_TRUE(evaluate(b));
  auto again = evaluate(a);
  ASSERT_TRUE(again);
  EXPECT_TRUE(sameBits(want, std::vector<float>(again->heightmap->data().begin(), again->heightmap->data().end())));
}

}  // namespace
}  // namespace orogen
