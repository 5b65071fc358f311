#include "core/evaluator.hpp"
#include "core/image_source.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

namespace orogen {
namespace {

Document twoConstants(double a, double b, const char* blend) {
  Document d;
  d.terrain.width = 65;
  d.terrain.height = 33;
  EXPECT_TRUE(d.addNode("constant"));
  EXPECT_TRUE(d.addNode("constant"));
  EXPECT_TRUE(d.nodes[0].params.set("height", a));
  EXPECT_TRUE(d.nodes[1].params.set("height", b));
  EXPECT_TRUE(d.nodes[1].params.setFromText("blend", blend));
  return d;
}

float evalAt(const Document& d, int x = 3, int y = 5) {
  auto r = evaluate(d);
  EXPECT_TRUE(r) << r.error().describe();
  return r->heightmap->at(x, y);
}

TEST(Evaluator, EmptyDocumentGivesFlatZeroAtDocumentSize) {
  Document d;
  d.terrain.width = 17;
  d.terrain.height = 9;
  auto r = evaluate(d);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->heightmap->width(), 17);
  EXPECT_EQ(r->heightmap->height(), 9);
  EXPECT_EQ(r->stats.max, 0.0f);
}

TEST(Evaluator, BlendModes) {
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "replace")), 0.25f);
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "add")), 0.75f);
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "subtract")), 0.25f);
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "multiply")), 0.125f);
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "max")), 0.5f);
  EXPECT_FLOAT_EQ(evalAt(twoConstants(0.5, 0.25, "min")), 0.25f);
}

TEST(Evaluator, WeightScalesContribution) {
  auto d = twoConstants(0.5, 0.25, "add");
  ASSERT_TRUE(d.nodes[1].params.set("weight", 0.5));
  EXPECT_FLOAT_EQ(evalAt(d), 0.625f);
  ASSERT_TRUE(d.nodes[1].params.set("weight", 0.0));
  EXPECT_FLOAT_EQ(evalAt(d), 0.5f);
}

TEST(Evaluator, DisabledNodesAreSkipped) {
  auto d = twoConstants(0.5, 0.25, "add");
  d.nodes[1].enabled = false;
  EXPECT_FLOAT_EQ(evalAt(d), 0.5f);
  auto r = evaluate(d);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->timings.size(), 1u);
}

// The graph: links name any node (inputs run first), a disabled node passes its input through, nodes
// nothing reads do not run, and the last node is the terrain.
TEST(EvaluatorGraph, InputsRunFirstWhateverTheOrderAndUnusedNodesDoNotRun) {
  Document d;
  d.terrain.width = d.terrain.height = 33;
  Node* add = *d.addNode("constant");  // a generator adding 0.25 to its input, which is further down
  ASSERT_TRUE(add->params.set("height", 0.25));
  ASSERT_TRUE(add->params.setFromText("blend", "add"));
  Node* unused = *d.addNode("constant");
  unused->link(kInputKey) = {};
  Node* base = *d.addNode("constant");
  base->link(kInputKey) = {};
  ASSERT_TRUE(base->params.set("height", 0.5));
  d.nodes[0].link(kInputKey) = PortRef{d.nodes[2].id, {}};
  Node* out = *d.addNode("blur");
  out->link(kInputKey) = PortRef{d.nodes[0].id, {}};
  ASSERT_TRUE(d.validate()) << d.validate().error().describe();
  auto r = evaluate(d);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_FLOAT_EQ(r->heightmap->at(5, 5), 0.75f);
  ASSERT_EQ(r->timings.size(), 3u) << "the unused node does not run";
  EXPECT_EQ(r->timings[0].nodeId, d.nodes[2].id);  // the base first, though it is third in the order
  EXPECT_EQ(r->timings[1].nodeId, d.nodes[0].id);
  EXPECT_EQ(r->timings[2].nodeId, d.nodes[3].id);
}

TEST(EvaluatorGraph, ADisabledNodePassesItsInputThroughAndADisabledLastNodeShowsWhatFeedsIt) {
  auto d = twoConstants(0.5, 0.25, "add");
  ASSERT_TRUE(d.addNode("constant"));  // a third: replace with 0.9
  ASSERT_TRUE(d.nodes[2].params.set("height", 0.9));
  EXPECT_FLOAT_EQ(evalAt(d), 0.9f);
  d.nodes[2].enabled = false;  // the last node: its input (the adder) is the terrain
  EXPECT_FLOAT_EQ(evalAt(d), 0.75f);
  d.nodes[1].enabled = false;  // and through the adder to the first
  EXPECT_FLOAT_EQ(evalAt(d), 0.5f);
}

TEST(EvaluatorGraph, ACycleIsRefusedNamingIt) {
  auto d = twoConstants(0.5, 0.25, "add");
  d.nodes[0].link(kInputKey) = PortRef{d.nodes[1].id, {}};
  const Status st = d.validate();
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("cycle (constant <- constant-2 <- constant)"), std::string::npos)
      << st.error().message();
  EXPECT_FALSE(evaluate(d));
  d.nodes[0].link(kInputKey) = PortRef{d.nodes[0].id, {}};
  EXPECT_NE(d.validate().error().message().find("cannot take its own output"), std::string::npos);
}

TEST(EvaluatorGraph, TheContentKeyFollowsTheHeightsNotNamesPositionsOrUnusedNodes) {
  auto d = twoConstants(0.5, 0.25, "add");
  auto r = evaluate(d);
  ASSERT_TRUE(r);
  const std::uint64_t key = *contentKey(d);
  EXPECT_EQ(r->contentKey, key);
  Document moved = d;
  moved.nodes[0].name = "renamed";
  moved.nodes[0].x = 300.0f;
  moved.nodes[0].placed = true;
  EXPECT_EQ(*contentKey(moved), key);
  Document extra = d;
  ASSERT_TRUE(extra.addNode("ridged"));
  std::swap(extra.nodes[1], extra.nodes[2]);  // the ridged node in the middle, read by nothing
  extra.nodes[1].link(kInputKey) = {};
  extra.output = PortRef{extra.nodes[2].id, {}};  // the adder stays the terrain
  EXPECT_EQ(*contentKey(extra), key);
  Document changed = d;
  ASSERT_TRUE(changed.nodes[0].params.set("height", 0.4));
  EXPECT_NE(*contentKey(changed), key);
  EXPECT_NE(*contentKey(d, 33, 33), key) << "the size counts";
  Document none;
  EXPECT_NE(*contentKey(none), key);
}

TEST(EvaluatorGraph, ThumbnailsOfEveryEvaluatedNodeComeFromTheCacheWhenItDidNotRun) {
  Document d;
  d.terrain.width = 129;
  d.terrain.height = 65;
  ASSERT_TRUE(d.addNode("linear-gradient"));
  ASSERT_TRUE(d.addNode("blur"));
  ASSERT_TRUE(d.addNode("constant"));
  d.nodes[1].enabled = false;
  EvalCache cache;
  EvalOptions opt;
  opt.cache = &cache;
  opt.thumbnailSize = 32;
  auto r = evaluate(d, opt);
  ASSERT_TRUE(r) << r.error().describe();
  ASSERT_EQ(r->thumbnails.size(), 3u);
  ASSERT_TRUE(r->thumbnails[0]);
  EXPECT_FALSE(r->thumbnails[1]) << "a disabled node runs nowhere";
  ASSERT_TRUE(r->thumbnails[2]);
  const Thumbnail& t = *r->thumbnails[0];
  EXPECT_EQ(t.width, 32);
  EXPECT_EQ(t.height, 16);  // the aspect kept
  // The gradient's thumbnail: its range from black to white (box-filtered cells).
  const Heightmap grad = [&] {
    Document g;
    g.terrain = d.terrain;
    g.nodes.push_back(d.nodes[0]);
    g.output = PortRef{g.nodes[0].id, {}};
    return *evaluate(g)->heightmap;
  }();
  EXPECT_EQ(*r->thumbnails[0], makeThumbnail(grad, 32));
  auto [lo, hi] = std::minmax_element(t.grey.begin(), t.grey.end());
  EXPECT_LT(*lo, 16);  // cell means: near black and white at the ends of the ramp
  EXPECT_GT(*hi, 239);
  ASSERT_TRUE(d.nodes[2].params.set("height", 0.3));
  auto again = evaluate(d, opt);
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->timings[0].cached);
  EXPECT_EQ(again->thumbnails[0], r->thumbnails[0]) << "the cached node keeps its thumbnail";
  EXPECT_NE(again->thumbnails[2], r->thumbnails[2]);
}

TEST(EvaluatorGraph, OnlyWaterTheTerrainReadsIsWater) {
  Document d;
  ASSERT_TRUE(d.addNode("ridged"));
  ASSERT_TRUE(d.addNode("fill"));     // reads the ridges; the blur below reads it: its lakes are the terrain's
  ASSERT_TRUE(d.addNode("blur"));
  ASSERT_EQ(d.waterSources(), std::vector<PortRef>{PortRef::parse("fill:water")});
  ASSERT_TRUE(d.addNode("fill"));     // a second fill off to the side: the terrain does not read it
  d.nodes.back().link(kInputKey) = PortRef::parse("ridged");
  std::swap(d.nodes[2], d.nodes[3]);  // order: ridged, fill, fill-2, blur (the terrain)
  d.output = PortRef::parse("blur");
  ASSERT_TRUE(d.validate());
  EXPECT_EQ(d.waterSources(), std::vector<PortRef>{PortRef::parse("fill:water")});
  d.nodes[3].link(kInputKey) = PortRef::parse("fill-2");  // now the terrain reads the second one only
  EXPECT_EQ(d.waterSources(), std::vector<PortRef>{PortRef::parse("fill-2:water")});
}

TEST(Thumbnail, BoxFilteredGreyOverTheMapsRange) {
  Heightmap m(4, 2);
  const float v[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  for (int i = 0; i < 8; ++i) m.at(i % 4, i / 4) = v[i];
  const Thumbnail t = makeThumbnail(m, 2);
  ASSERT_EQ(t.width, 2);
  ASSERT_EQ(t.height, 1);
  EXPECT_EQ(t.min, 0.0f);
  EXPECT_EQ(t.max, 7.0f);
  // Cell 0 averages 0, 1, 4, 5 (2.5 of 7: 91), cell 1 averages 2, 3, 6, 7 (4.5: 164).
  EXPECT_EQ(t.at(0, 0), 91);
  EXPECT_EQ(t.at(1, 0), 164);
  const Thumbnail flat = makeThumbnail(Heightmap(3, 3, {}, 0.5f), 8);
  EXPECT_EQ(flat.width, 3);
  EXPECT_EQ(flat.grey, std::vector<std::uint8_t>(9, 128));
}

TEST(Evaluator, MaskLimitsWhereANodeApplies) {
  Document d = twoConstants(0.5, 0.25, "add");
  ASSERT_TRUE(d.addNode("constant"));  // the mask: 0 everywhere
  std::swap(d.nodes[1], d.nodes[2]);  // order: base, mask, adder
  d.output = PortRef{d.nodes[2].id, {}};  // the adder is the terrain
  d.nodes[1].link(kInputKey) = {};  // the mask stands alone
  d.nodes[1].params = ParamSet(d.nodes[1].type->schema());
  ASSERT_TRUE(d.nodes[1].params.set("height", 0.0));
  d.nodes[2].link(kInputKey) = PortRef::parse(d.nodes[0].id);
  d.nodes[2].link(kMaskKey) = PortRef::parse(d.nodes[1].id);
  ASSERT_TRUE(d.validate());
  EXPECT_FLOAT_EQ(evalAt(d), 0.5f) << "mask 0: node has no effect";
  ASSERT_TRUE(d.nodes[1].params.set("height", 1.0));
  EXPECT_FLOAT_EQ(evalAt(d), 0.75f) << "mask 1: node applies fully";
  ASSERT_TRUE(d.nodes[1].params.set("height", 0.5));
  EXPECT_FLOAT_EQ(evalAt(d), 0.625f);
}

TEST(Evaluator, CacheReusesUnchangedPrefix) {
  auto d = twoConstants(0.5, 0.25, "add");
  EvalCache cache;
  EvalOptions opt;
  opt.cache = &cache;
  auto r1 = evaluate(d, opt);
  ASSERT_TRUE(r1);
  EXPECT_FALSE(r1->timings[0].cached);
  ASSERT_TRUE(d.nodes[1].params.set("height", 0.125));
  auto r2 = evaluate(d, opt);
  ASSERT_TRUE(r2);
  EXPECT_TRUE(r2->timings[0].cached);
  EXPECT_FALSE(r2->timings[1].cached);
  EXPECT_FLOAT_EQ(r2->heightmap->at(0, 0), 0.625f);
  EXPECT_EQ(cache.size(), 2u);
}

// The project folder (Document::baseDir) keys only the nodes that name files: moving a project (Save As
// elsewhere) re-reads its images but not the nodes that read nothing.
TEST(Evaluator, BaseFolderKeysOnlyNodesThatNameFiles) {
  setImageLoader([](const ImageLoadRequest& req) -> Result<Heightmap> {
    Heightmap m(5, 5, {1000.0, 0.0});
    for (float& v : m.data()) v = req.baseDir == "a" ? 0.25f : 0.5f;  // another folder, another file
    return m;
  });
  Document d;
  d.terrain.width = d.terrain.height = 17;
  ASSERT_TRUE(d.addNode("constant").ok());
  Node* img = *d.addNode("image");
  ASSERT_TRUE(img->params.setText("path", "dem.png"));
  ASSERT_TRUE(img->params.setFromText("blend", "add"));
  EvalCache cache;
  EvalOptions opt;
  opt.cache = &cache;
  d.baseDir = "a";
  auto r1 = evaluate(d, opt);
  d.baseDir = "b";
  auto r2 = evaluate(d, opt);
  setImageLoader({});
  ASSERT_TRUE(r1) << r1.error().describe();
  ASSERT_TRUE(r2) << r2.error().describe();
  EXPECT_TRUE(r2->timings[0].cached) << "the constant reads no file: the folder does not matter to it";
  EXPECT_FALSE(r2->timings[1].cached) << "the image node's file is another one in another folder";
  EXPECT_FLOAT_EQ(r1->heightmap->at(3, 3), 0.75f);
  EXPECT_FLOAT_EQ(r2->heightmap->at(3, 3), 1.0f);
}

TEST(Evaluator, CancelReturnsCancelled) {
  auto d = twoConstants(0.5, 0.25, "add");
  CancelToken token;
  token.cancel();
  EvalOptions opt;
  opt.cancel = &token;
  auto r = evaluate(d, opt);
  ASSERT_FALSE(r);
  EXPECT_TRUE(r.error().isCancelled());
}

// One log of what happened during an evaluation, in the order it happened: node runs starting and finishing
// (seen from inside the node) and progress reports.
struct EvalEvent {
  enum Kind { Start, Finish, Progress } kind;
  int node = -1;  // Start/Finish: which run (0 = the first node run)
  float progress = 0.0f;
};

class EventLog {
 public:
  void add(EvalEvent e) {
    std::lock_guard lock(mutex_);
    events_.push_back(e);
  }
  int nextRun() {
    std::lock_guard lock(mutex_);
    return runs_++;
  }
  std::vector<EvalEvent> events() const {
    std::lock_guard lock(mutex_);
    return events_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<EvalEvent> events_;
  int runs_ = 0;
};

// A filter (input + 0.125) that logs when its run starts and when it returns, and computes its rows in many
// blocks that take a little time each, so the runner reports progress while it runs.
class LoggingFilter final : public NodeType {
 public:
  explicit LoggingFilter(EventLog& log) : log_(log) {}
  std::string_view type() const override { return "test-logging-filter"; }
  std::string_view label() const override { return "Logging filter (test)"; }
  std::string_view help() const override { return "test only"; }
  NodeCategory category() const override { return NodeCategory::Filter; }
  std::span<const ParamSpec> ownParams() const override { return {}; }
  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> outputs) const override {
    Heightmap& out = *outputs[0];
    const int run = log_.nextRun();
    log_.add({EvalEvent::Start, run, 0.0f});
    const bool ok = ctx.rows.forRows(out.height(), [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = 0; x < out.width(); ++x) out.row(y)[x] = ctx.input->row(y)[x] + 0.125f;
      std::this_thread::sleep_for(std::chrono::microseconds(300));
    });
    log_.add({EvalEvent::Finish, run, 0.0f});
    return ok ? Status{} : Status(Error::cancelled());
  }

 private:
  EventLog& log_;
};

Document loggingStack(const NodeType& type, int nodes) {
  Document d;
  d.terrain.width = 65;
  d.terrain.height = 64;
  for (int i = 0; i < nodes; ++i) {
    Node n;
    n.id = "log" + std::to_string(i);
    n.name = n.id;
    n.type = &type;
    n.params = ParamSet(type.schema());
    if (i > 0) n.link(kInputKey) = PortRef{d.nodes.back().id, {}};  // a stack: each works on the one before
    d.nodes.push_back(std::move(n));
  }
  if (!d.nodes.empty()) d.output = PortRef{d.nodes.back().id, {}};
  return d;
}

TEST(Evaluator, ProgressRisesWhileNodesRunAndReachesOneOnlyAfterTheLastNode) {
  constexpr int kNodes = 3;
  for (const int threads : {1, 3}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    EventLog log;
    const LoggingFilter type(log);
    const Document d = loggingStack(type, kNodes);
    EvalOptions opt;
    opt.threads = threads;
    opt.progress = [&](float p) { log.add({EvalEvent::Progress, -1, p}); };
    auto r = evaluate(d, opt);
    ASSERT_TRUE(r) << r.error().describe();
    EXPECT_FLOAT_EQ(r->heightmap->at(7, 9), 0.375f) << "three filters ran";

    const std::vector<EvalEvent> events = log.events();
    int running = -1;        // the node run in progress, or -1
    int finished = 0;        // node runs finished so far
    float last = -1.0f;      // the last progress value reported
    int ones = 0;            // reports of 1.0
    std::vector<int> distinctPerNode(kNodes, 0);
    for (std::size_t i = 0; i < events.size(); ++i) {
      const EvalEvent& e = events[i];
      if (e.kind == EvalEvent::Start) {
        EXPECT_EQ(running, -1) << "event " << i << ": two node runs at once";
        EXPECT_EQ(e.node, finished) << "event " << i << ": nodes run in document order";
        running = e.node;
      } else if (e.kind == EvalEvent::Finish) {
        EXPECT_EQ(e.node, running) << "event " << i;
        running = -1;
        ++finished;
      } else {
        EXPECT_GE(e.progress, 0.0f) << "event " << i;
        EXPECT_LE(e.progress, 1.0f) << "event " << i;
        if (threads == 1) {
          EXPECT_GT(e.progress, last) << "event " << i << ": one thread: strictly increasing";
        }
        if (e.progress >= 1.0f) {
          ++ones;
          EXPECT_EQ(finished, kNodes) << "event " << i << ": progress reached 1 while node run " << running
                                      << " was still running (" << finished << " of " << kNodes << " finished)";
        } else if (running >= 0) {
          // While node k runs, progress lies within node k's share of the whole.
          EXPECT_GE(e.progress, float(running) / kNodes - 0.05f) << "event " << i << ", node " << running;
          EXPECT_LE(e.progress, float(running + 1) / kNodes) << "event " << i << ", node " << running;
          if (e.progress > last) ++distinctPerNode[std::size_t(running)];
        }
        last = std::max(last, e.progress);
      }
    }
    EXPECT_EQ(finished, kNodes);
    EXPECT_EQ(ones, 1) << "exactly one report of 1.0";
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back().kind, EvalEvent::Progress) << "the last event is the final progress report";
    EXPECT_EQ(events.back().progress, 1.0f);
    for (int k = 0; k < kNodes; ++k)
      EXPECT_GE(distinctPerNode[std::size_t(k)], 3) << "node " << k << ": progress rose while it ran";
  }
}

TEST(Evaluator, ResolutionOverride) {
  auto d = twoConstants(0.5, 0.25, "add");
  EvalOptions opt;
  opt.width = 9;
  opt.height = 5;
  auto r = evaluate(d, opt);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->heightmap->width(), 9);
  EXPECT_EQ(r->heightmap->height(), 5);
}

TEST(Stats, MeanStddevHistogram) {
  Heightmap m(4, 2);
  const float v[] = {0, 1, 2, 3, 4, 5, 6, 7};
  for (int i = 0; i < 8; ++i) m.data()[std::size_t(i)] = v[i];
  auto s = computeStats(m);
  EXPECT_EQ(s.min, 0.0f);
  EXPECT_EQ(s.max, 7.0f);
  EXPECT_DOUBLE_EQ(s.mean, 3.5);
  EXPECT_NEAR(s.stddev, 2.2913, 1e-4);
  std::uint32_t total = 0;
  for (auto c : s.histogram) total += c;
  EXPECT_EQ(total, 8u);
  EXPECT_EQ(s.histogram[0], 1u);
  EXPECT_EQ(s.histogram[HeightStats::kBins - 1], 1u);
}

TEST(Heightmap, ResampleKeepsCornersAndLinearRamps) {
  Heightmap m(5, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) m.at(x, y) = float(x) + 10.0f * float(y);
  auto r = m.resampled(9, 3);
  EXPECT_FLOAT_EQ(r.at(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(r.at(8, 2), 44.0f);
  EXPECT_FLOAT_EQ(r.at(1, 1), 0.5f + 20.0f);
}

}  // namespace
}  // namespace orogen
