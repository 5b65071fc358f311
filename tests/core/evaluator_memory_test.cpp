// estimateMemory() (issue 16: big worlds fail cleanly) predicts the maps an evaluation holds at its worst
// moment from the plan alone; these tests hold it to what the evaluator really holds (the map pool's count
// of maps handed out and not returned), for chains, branches, requested outputs, ports and a flat input.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/document.hpp"
#include "core/evaluator.hpp"
#include "core/node.hpp"

namespace orogen {
namespace {

Document chain(std::initializer_list<const char*> types, int n = 65) {
  Document d;
  d.terrain.width = d.terrain.height = n;
  for (const char* t : types) (void)d.addNode(t);
  return d;
}

// The maps evaluate(d, opt) held at once beyond those held before it, and what estimateMemory() said.
struct Peak {
  int measured = 0;
  MemoryEstimate estimate;
};
Peak measure(const Document& d, const EvalOptions& opt = {}) {
  Peak p;
  auto e = estimateMemory(d, opt);
  EXPECT_TRUE(e) << (e ? "" : e.error().describe());
  if (e) p.estimate = *e;
  const int before = mapCounters().live;
  resetMapPeak();
  auto r = evaluate(d, opt);
  EXPECT_TRUE(r) << (r ? "" : r.error().describe());
  p.measured = mapCounters().peak - before;
  return p;
}

TEST(EvaluatorMemory, AChainHoldsTwoMapsWhateverItsLength) {
  const Peak p = measure(chain({"fbm", "terrace", "clamp", "invert", "power", "blur"}));
  EXPECT_EQ(p.measured, 2) << "each node's input is dropped once the node has run";
  EXPECT_EQ(p.estimate.peakMaps, p.measured);
  EXPECT_EQ(p.estimate.mapBytes, 65u * 65u * sizeof(float));
  EXPECT_EQ(p.estimate.peakBytes, std::uint64_t(p.estimate.peakMaps) * p.estimate.mapBytes);
}

TEST(EvaluatorMemory, BranchesKeepAMapUntilItsLastReaderRan) {
  Document d = chain({"fbm", "terrace", "blur"});  // fbm feeds terrace and (below) blur
  d.nodes[2].link(Slot::Input) = PortRef{d.nodes[0].id, {}};
  (void)d.addNode("max");
  d.nodes[3].link(Slot::Input) = PortRef{d.nodes[1].id, {}};
  d.nodes[3].link(Slot::Input2) = PortRef{d.nodes[2].id, {}};
  const Peak p = measure(d);
  EXPECT_EQ(p.measured, 3) << "blur runs with fbm, terrace and its own output alive";
  EXPECT_EQ(p.estimate.peakMaps, p.measured);
  EXPECT_EQ(p.estimate.peakNode, d.nodes[2].id);
}

TEST(EvaluatorMemory, RequestedOutputsPortsAndAFlatInputCount) {
  Document d = chain({"fbm", "hydraulic", "terrace", "clamp"});
  EvalOptions opt;
  opt.outputs = {PortRef{d.nodes[0].id, {}}, PortRef::to(d.nodes[1].id, "flow")};
  const Peak p = measure(d, opt);
  EXPECT_EQ(p.measured, 5) << "fbm and both hydraulic maps stay for the caller while terrace and clamp run";
  EXPECT_EQ(p.estimate.peakMaps, p.measured);

  Document flat = chain({"blur", "terrace"});  // a filter first reads a flat map
  const Peak q = measure(flat);
  EXPECT_EQ(q.measured, 3);
  EXPECT_EQ(q.estimate.peakMaps, q.measured);
}

TEST(EvaluatorMemory, ScratchMemoryAndSizeScaleTheBytes) {
  const Document d = chain({"fbm", "stream-power"}, 16385);  // estimated only: nothing is allocated
  auto e = estimateMemory(d);
  ASSERT_TRUE(e);
  const NodeType& sp = *NodeRegistry::instance().find("stream-power");
  EXPECT_GT(sp.scratchBytesPerSample(), 0.0) << "erosion allocates flow graphs beside its output";
  const std::uint64_t samples = 16385ull * 16385ull;
  EXPECT_EQ(e->mapBytes, samples * 4u);
  EXPECT_EQ(e->peakBytes, 2u * e->mapBytes + std::uint64_t(sp.scratchBytesPerSample() * double(samples)));
  EXPECT_EQ(e->peakNode, d.nodes[1].id);
  EvalOptions small;
  small.width = small.height = 1025;
  auto s = estimateMemory(d, small);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->mapBytes, 1025u * 1025u * 4u);
}

}  // namespace
}  // namespace orogen
