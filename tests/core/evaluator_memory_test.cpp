// estimateMemory() (issue 16: big worlds fail cleanly) predicts the maps an evaluation holds at its worst
// moment from the plan alone; these tests hold it to what the evaluator really holds (the map pool's count
// of maps handed out and not returned), for chains, branches, requested outputs, ports and a flat input.
//
// DeclaredScratchCoversWhatEachNodeAllocates holds every type's scratchBytesPerSample() to what its run()
// really allocates, counted by tests/common/counting_new.cpp (the core_tests binary's operator new/delete).
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/document.hpp"
#include "core/erosion/flow_routing.hpp"
#include "core/evaluator.hpp"
#include "core/hash.hpp"
#include "core/node.hpp"
#include "common/counting_new.hpp"
#include "core/parallel.hpp"
#include "node_variants.hpp"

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
  d.nodes[2].link(kInputKey) = PortRef{d.nodes[0].id, {}};
  (void)d.addNode("max");
  d.nodes[3].link(kInputKey) = PortRef{d.nodes[1].id, {}};
  d.nodes[3].link(kInput2Key) = PortRef{d.nodes[2].id, {}};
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
  // The node's own values decide (stream power's evolution grid and hillslopes change what it holds).
  const double scratch = sp.scratchBytesPerSample(d.nodes[1].params);
  EXPECT_GE(scratch, sp.scratchBytesPerSample());
  EXPECT_EQ(e->peakBytes, 2u * e->mapBytes + std::uint64_t(scratch * double(samples)));
  EXPECT_EQ(e->peakNode, d.nodes[1].id);
  EvalOptions small;
  small.width = small.height = 1025;
  auto s = estimateMemory(d, small);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->mapBytes, 1025u * 1025u * 4u);
}

struct RunPeak {
  std::string error;  // empty: ran
  long long bytes = 0;
};

// `type` at its defaults (testing::docFor: fbm and ridged inputs) at n x n on 10 km: the peak bytes its run()
// allocated beyond its outputs, every port asked for, on 2 threads, from an empty flow-graph pool.
RunPeak runPeak(const NodeType& type, int n) {
  Document d = testing::docFor(type, n, n);
  Node& node = d.nodes.back();
  if (type.type() == "hydraulic") {
    EXPECT_TRUE(node.params.set("droplets", 100.0));  // fewer droplets, the same buffers
  }
  if (type.type() == "path") {  // at its defaults (no points) the path passes its input through
    EXPECT_TRUE(node.params.setFromText("points", "500 700, 4000 6000, 9500 9000"));
  }
  Document inputs = d;
  inputs.nodes.pop_back();
  inputs.output = PortRef{"base", {}};
  EvalOptions io;
  io.threads = 2;
  io.outputs = {PortRef{"base", {}}, PortRef{"base2", {}}};
  auto in = evaluate(inputs, io);
  EXPECT_TRUE(in) << in.error().describe();
  if (!in) return {"inputs failed", 0};
  std::vector<Heightmap> maps;
  for (std::size_t p = 0; p < type.outputs().size(); ++p) maps.emplace_back(n, n, d.terrain.extent());
  std::vector<Heightmap*> out;
  for (Heightmap& m : maps) out.push_back(&m);
  RowRunner rows(2);
  const std::uint64_t seed = mixSeed(d.terrain.seed, 0);
  const Heightmap* input = type.category() == NodeCategory::Generator ? nullptr : in->outputs[0].get();
  const Heightmap* input2 = type.hasInput(kInput2Key) ? in->outputs[1].get() : nullptr;
  NodeRunContext ctx{node.params, d.terrain, seed, input, input2, rows, d.baseDir};
  erosion::FlowGraphLease::releaseIdle();
  RunPeak r;
  r.bytes = testing::peakBytesDuring([&] {
    auto st = type.run(ctx, out);
    if (!st) r.error = st.error().describe();
  });
  erosion::FlowGraphLease::releaseIdle();
  return r;
}

TEST(EvaluatorMemory, TheCountingAllocatorSeesHeapAndHugePageBuffers) {
  std::vector<char> small;
  HugeVector<std::int32_t> big;
  const long long peak = testing::peakBytesDuring([&] {
    small.resize(1000);
    big.resize(std::size_t(2) << 20);  // 8 MiB: on huge pages, through the aligned operator new
  });
  EXPECT_GE(peak, 1000 + (8ll << 20));
  EXPECT_LT(peak, (8ll << 20) + (4ll << 20));
}

// estimateMemory() adds scratchBytesPerSample() x samples at each node: that figure must cover what run()
// allocates, per sample, and not overstate it by much (or big worlds are refused for nothing). Measured as the
// growth of the peak from 257² to 513² over the growth in samples, so buffers of a fixed size (droplet batches,
// brushes) and of a few rows drop out, as they do at 2049², where the declared figures were measured.
TEST(EvaluatorMemory, DeclaredScratchCoversWhatEachNodeAllocates) {
  constexpr double kMaxOverstatement = 1.5;  // declared <= 1.5 x measured + 1 byte
  constexpr double kSlackBytes = 0.25;       // what a type declaring 0 may still allocate a sample (row buffers)
  int checked = 0;
  for (const NodeType* type : NodeRegistry::instance().all()) {
    SCOPED_TRACE(std::string(type->type()));
    // Stream power evolves on a fixed grid of 257² (plus its open edges' band) once the map is larger: at 257² the
    // map is that grid, so it is measured from 513² to 1025².
    const bool fixedGrid = type->type() == "stream-power";
    const int kSmall = fixedGrid ? 513 : 257, kLarge = fixedGrid ? 1025 : 513;
    const double samples = double(kLarge) * kLarge - double(kSmall) * kSmall;
    const RunPeak small = runPeak(*type, kSmall);
    const RunPeak large = runPeak(*type, kLarge);
    ASSERT_EQ(small.error, large.error);
    if (!small.error.empty()) continue;  // e.g. the image node without a file
    const double measured = std::max(0.0, double(large.bytes - small.bytes) / samples);
    const double declared = type->scratchBytesPerSample();
    std::printf("%-16s declared %5.1f B/sample, measured %6.2f (peak %lld B at %d², %lld B at %d²)\n",
                std::string(type->type()).c_str(), declared, measured, small.bytes, kSmall, large.bytes, kLarge);
    EXPECT_LE(measured, declared + kSlackBytes) << "run() allocates more than scratchBytesPerSample() declares";
    EXPECT_LE(declared, kMaxOverstatement * measured + 1.0) << "scratchBytesPerSample() overstates what run() allocates";
    ++checked;
  }
  EXPECT_GT(checked, 40) << "most types run at their defaults";
}

}  // namespace
}  // namespace orogen
