// L-systems (core/lsystem, nodes/lsystem.cpp): rule parsing and its errors, rewriting lengths against closed
// formulas, the size cap, turtle geometry, stroke rasterisation (profile, resolution, sign, threads, tiling)
// and the node through a Document.
#include "core/lsystem/lsystem.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/document.hpp"
#include "core/evaluator.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"

namespace orogen {
namespace {

using namespace orogen::lsystem;

RuleSet rulesOf(std::string_view text) {
  auto r = parseRules(text);
  EXPECT_TRUE(r) << r.error().describe();
  return r ? *r : RuleSet{};
}

std::string expanded(std::string_view axiom, std::string_view rules, int n, std::uint64_t seed = 0) {
  auto s = expand(axiom, rulesOf(rules), n, seed);
  EXPECT_TRUE(s) << s.error().describe();
  return s ? *s : std::string();
}

std::size_t countOf(const std::string& s, char c) { return std::size_t(std::count(s.begin(), s.end(), c)); }

std::string ruleError(std::string_view rules) {
  auto r = parseRules(rules);
  EXPECT_FALSE(r) << "rules '" << rules << "' were accepted";
  return r ? std::string() : r.error().message();
}

TEST(LSystem, AlgaeLengthsAreFibonacci) {
  // A -> AB, B -> A: length after n steps is Fib(n + 2) (Fib(1) = Fib(2) = 1), by Binet's formula.
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  for (int n = 0; n <= 20; ++n) {
    const std::string s = expanded("A", "A=AB; B=A", n);
    const auto fib = std::size_t(std::llround(std::pow(phi, n + 2) / std::sqrt(5.0)));
    EXPECT_EQ(s.size(), fib) << "n = " << n;
    // A's count is Fib(n + 1), B's Fib(n).
    EXPECT_EQ(countOf(s, 'A'), std::size_t(std::llround(std::pow(phi, n + 1) / std::sqrt(5.0)))) << n;
  }
  EXPECT_EQ(expanded("A", "A=AB\nB=A", 4), "ABAABABA");
}

TEST(LSystem, KochAndTreeLengthsFollowTheirFormulas) {
  for (int n = 0; n <= 7; ++n) {
    const auto p5 = std::size_t(std::llround(std::pow(5.0, n)));
    // Koch: each F -> 5 F + 4 turns: 5^n F, 5^n - 1 turns.
    const std::string koch = expanded("F", "F=F+F-F-F+F", n);
    EXPECT_EQ(countOf(koch, 'F'), p5) << n;
    EXPECT_EQ(koch.size(), 2 * p5 - 1) << n;
    // Tree F -> F[+F]F[-F]F: 5^n F and 6 other symbols per rewritten F: 6 (5^n - 1) / 4.
    const std::string tree = expanded("F", "F=F[+F]F[-F]F", n);
    EXPECT_EQ(countOf(tree, 'F'), p5) << n;
    EXPECT_EQ(tree.size(), p5 + 6 * (p5 - 1) / 4) << n;
    EXPECT_EQ(countOf(tree, '['), (p5 - 1) / 2) << n;
  }
  // The unicode minus sign reads as '-'; spaces are ignored.
  EXPECT_EQ(expanded("F", "F = F+F\xE2\x88\x92" "F", 1), "F+F-F");
}

TEST(LSystem, CapIsAOneLineErrorNamingTheCapAndIteration) {
  const auto t0 = std::chrono::steady_clock::now();
  // Ten F per F: 10^6 symbols after 6 iterations, 10^7 > 2,000,000 at the 7th.
  auto r = expand("F", rulesOf("F=FFFFFFFFFF"), 16, 0);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_FALSE(r);
  const std::string msg = r.error().message();
  EXPECT_NE(msg.find("cap of 2000000 symbols at iteration 7"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(10000000 symbols)"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  EXPECT_LT(ms, 2000.0);
  EXPECT_EQ(kMaxSymbols, 2000000u);
  // 6 iterations fit.
  auto six = expand("F", rulesOf("F=FFFFFFFFFF"), 6, 0);
  ASSERT_TRUE(six);
  EXPECT_EQ(six->size(), 1000000u);
  // The cap is exact: algae has 144 symbols after 10 iterations.
  EXPECT_TRUE(expand("A", rulesOf("A=AB;B=A"), 10, 0, 144));
  auto over = expand("A", rulesOf("A=AB;B=A"), 10, 0, 143);
  ASSERT_FALSE(over);
  EXPECT_NE(over.error().message().find("cap of 143 symbols at iteration 10 (144 symbols)"), std::string::npos)
      << over.error().message();
}

TEST(LSystem, BadRulesNameTheRuleAndCharacter) {
  EXPECT_EQ(ruleError("F=F; F=F[+F"), "rule 2 'F=F[+F': unbalanced '[' at character 4");
  EXPECT_EQ(ruleError("FF=F"), "rule 1 'FF=F': the left side must be one symbol (found 'F' at character 2)");
  EXPECT_EQ(ruleError("F=F]"), "rule 1 'F=F]': unmatched ']' at character 4");
  EXPECT_EQ(ruleError("A=B;;\n=F"), "rule 2 '=F': the left side is empty (expected one symbol before '=')");
  EXPECT_EQ(ruleError("F"), "rule 1 'F': missing '=' after 'F'");
  EXPECT_EQ(ruleError("F=(x)F"), "rule 1 'F=(x)F': weight '(x)' at character 3 is not a number (write e.g. F=(0.5)F[+F])");
  EXPECT_EQ(ruleError("F=(0.5F"), "rule 1 'F=(0.5F': weight at character 3: missing ')'");
  EXPECT_EQ(ruleError("F=(0)F"), "rule 1 'F=(0)F': weight '(0)' at character 3 must be a number above 0");
  EXPECT_EQ(ruleError("[=F"), "rule 1 '[=F': '[' at character 1 cannot be rewritten (the left side must be one symbol other than [ ] ( ))");
  EXPECT_NE(ruleError("F=F(0.5)F").find("unexpected '(' at character 4"), std::string::npos);
  EXPECT_NE(ruleError("F=F\xC3\xA9").find("byte 195 at character 4 is not an ASCII symbol"), std::string::npos);

  auto a = checkAxiom("F]F");
  ASSERT_FALSE(a);
  EXPECT_EQ(a.error().message(), "axiom 'F]F': unmatched ']' at character 2");
  auto b = checkAxiom("F[F[+F]");
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().message(), "axiom 'F[F[+F]': unbalanced '[' at character 2");
  EXPECT_FALSE(checkAxiom("  "));
  EXPECT_TRUE(checkAxiom("X[+F]"));
  EXPECT_TRUE(parseRules(""));  // no rules: the axiom as is
}

TEST(LSystem, StochasticRulesAreDeterministicPerSeedAndFollowTheWeights) {
  const std::string rules = "F=(3)A; F=(1)B";
  const std::string axiom(8000, 'F');
  const std::string s1 = expanded(axiom, rules, 1, 1);
  EXPECT_EQ(s1, expanded(axiom, rules, 1, 1));
  EXPECT_NE(s1, expanded(axiom, rules, 1, 2));
  EXPECT_EQ(countOf(s1, 'A') + countOf(s1, 'B'), 8000u);
  EXPECT_NEAR(double(countOf(s1, 'A')) / 8000.0, 0.75, 0.03);
  // A stochastic tree: same string for a seed, another for another seed.
  const std::string tree = "F=(0.5)F[+F]F; F=(0.5)F[-F]F";
  EXPECT_EQ(expanded("F", tree, 5, 7), expanded("F", tree, 5, 7));
  EXPECT_NE(expanded("F", tree, 5, 7), expanded("F", tree, 5, 8));
}

TEST(LSystem, TurtleSquareReturnsToItsStart) {
  TurtleParams t;
  t.startX = 100.0;
  t.startY = 200.0;
  t.headingDegrees = 0.0;
  t.angleDegrees = 90.0;
  t.step = 10.0;
  const auto segs = interpretStrokes("F+F+F+F", t);
  ASSERT_EQ(segs.size(), 4u);
  // East, then left (north = -y), west, south.
  const double want[4][4] = {{100, 200, 110, 200}, {110, 200, 110, 190}, {110, 190, 100, 190}, {100, 190, 100, 200}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(segs[std::size_t(i)].x0, want[i][0], 1e-9) << i;
    EXPECT_NEAR(segs[std::size_t(i)].y0, want[i][1], 1e-9) << i;
    EXPECT_NEAR(segs[std::size_t(i)].x1, want[i][2], 1e-9) << i;
    EXPECT_NEAR(segs[std::size_t(i)].y1, want[i][3], 1e-9) << i;
    EXPECT_EQ(segs[std::size_t(i)].level, 0);
  }
}

TEST(LSystem, TurtleMovesBranchesAndMerges) {
  TurtleParams t;
  t.startX = 0.0;
  t.startY = 0.0;
  t.headingDegrees = 90.0;  // north: -y
  t.angleDegrees = 90.0;
  t.step = 10.0;
  t.stepScale = 0.5;
  // Straight draws merge into one segment.
  auto straight = interpretStrokes("FFGF", t);
  ASSERT_EQ(straight.size(), 1u);
  EXPECT_NEAR(straight[0].y1, -40.0, 1e-9);
  // f moves without drawing; | turns back.
  auto gap = interpretStrokes("FfF|F", t);
  ASSERT_EQ(gap.size(), 3u);
  EXPECT_NEAR(gap[1].y0, -20.0, 1e-9);
  EXPECT_NEAR(gap[1].y1, -30.0, 1e-9);
  EXPECT_NEAR(gap[2].y1, -20.0, 1e-9);
  EXPECT_NEAR(gap[2].x1, 0.0, 1e-9);
  // A branch: half step at level 1 to the left (west), then the trunk goes on from the branch point.
  auto tree = interpretStrokes("F[+F]XF", t);
  ASSERT_EQ(tree.size(), 3u);
  EXPECT_EQ(tree[1].level, 1);
  EXPECT_NEAR(tree[1].x0, 0.0, 1e-9);
  EXPECT_NEAR(tree[1].y0, -10.0, 1e-9);
  EXPECT_NEAR(tree[1].x1, -5.0, 1e-9);
  EXPECT_NEAR(tree[1].y1, -10.0, 1e-9);
  EXPECT_EQ(tree[2].level, 0);
  EXPECT_NEAR(tree[2].y0, -10.0, 1e-9);
  EXPECT_NEAR(tree[2].y1, -20.0, 1e-9);
  EXPECT_NEAR(tree[2].x1, 0.0, 1e-9);
}

TEST(LSystem, ProfileShape) {
  EXPECT_EQ(strokeProfile(0.0f, 2.0f, 3.0f), 1.0f);
  EXPECT_EQ(strokeProfile(2.0f, 2.0f, 3.0f), 1.0f);
  EXPECT_NEAR(strokeProfile(3.5f, 2.0f, 3.0f), 0.5f, 1e-6);
  EXPECT_EQ(strokeProfile(5.0f, 2.0f, 3.0f), 0.0f);
  EXPECT_EQ(strokeProfile(9.0f, 2.0f, 3.0f), 0.0f);
  EXPECT_EQ(strokeProfile(2.5f, 2.0f, 0.0f), 0.0f);
}

// One east-west stroke at y = 2560 m across a 5120 m terrain of n x n samples, amplitude `a`.
Heightmap singleStroke(int n, float a, int threads = 1) {
  WorldExtent e;
  e.sizeMetres = 5120.0;
  Heightmap out(n, n, e);
  RowRunner rows(threads);
  StrokeStyle style;
  style.widthMetres = 200.0;
  style.falloffMetres = 300.0;
  const std::vector<Segment> segs = {{-1000.0, 2560.0, 6000.0, 2560.0, 0}};
  EXPECT_TRUE(rasteriseStrokes(segs, style, nullptr, a, out, rows));
  return out;
}

TEST(LSystem, SingleStrokeHasTheProfileInMetresAtAnyResolution) {
  const Heightmap lo = singleStroke(129, 0.25f), hi = singleStroke(513, 0.25f);
  // Along a column: a * profile(|y - 2560| m), core half-width 100 m, falloff 300 m.
  for (const Heightmap* m : {&lo, &hi}) {
    const double dx = m->spacingMetres();
    for (int y = 0; y < m->height(); ++y) {
      const double d = std::abs(double(y) * dx - 2560.0);
      const float want = 0.25f * strokeProfile(float(d), 100.0f, 300.0f);
      for (int x : {0, m->width() / 3, m->width() - 1}) EXPECT_NEAR(m->at(x, y), want, 1e-6) << m->width() << " y " << y;
      if (d > 400.0) { EXPECT_EQ(m->at(5, y), 0.0f); }
      if (d <= 100.0) { EXPECT_EQ(m->at(5, y), 0.25f); }
    }
  }
  EXPECT_EQ(lo.at(64, 64), 0.25f);  // the peak is the depth
  // The same metres: sample i of 129 is sample 4 i of 513.
  for (int y = 0; y < 129; ++y) EXPECT_NEAR(lo.at(10, y), hi.at(40, 4 * y), 1e-6) << y;
  // A stroke from far outside (a turtle with a huge step) is clipped exactly: the diagonal y = x + 1000 m.
  {
    WorldExtent e;
    e.sizeMetres = 5120.0;
    Heightmap far(129, 129, e);
    RowRunner rows(2);
    StrokeStyle style;
    style.widthMetres = 200.0;
    style.falloffMetres = 300.0;
    ASSERT_TRUE(rasteriseStrokes({{-1e9, -1e9 + 1000.0, 1e9, 1e9 + 1000.0, 0}, {1e12, 1e12, 2e12, 2e12, 0}}, style,
                                 nullptr, 0.25f, far, rows));
    int touched = 0;
    for (int y = 0; y < 129; ++y)
      for (int x = 0; x < 129; ++x) {
        const double d = std::abs(40.0 * y - 40.0 * x - 1000.0) / std::sqrt(2.0);
        ASSERT_NEAR(far.at(x, y), 0.25f * strokeProfile(float(d), 100.0f, 300.0f), 2e-4) << x << "," << y;
        touched += far.at(x, y) > 0.0f;
      }
    EXPECT_GT(touched, 1000);
  }
  // Carving: the same shape, negative.
  const Heightmap carve = singleStroke(129, -0.25f);
  for (int y = 0; y < 129; ++y) EXPECT_EQ(carve.at(7, y), -lo.at(7, y)) << y;
  EXPECT_EQ(*std::min_element(carve.data().begin(), carve.data().end()), -0.25f);
  EXPECT_EQ(*std::max_element(carve.data().begin(), carve.data().end()), 0.0f);
}

// A stochastic tree with thousands of segments of several levels, in a 4 km terrain.
std::vector<Segment> bigTree() {
  auto s = expand("X", rulesOf("X=(1)F[+X][-X]FX; X=(1)F[-X]F[+X]X; F=FF"), 7, 42);
  EXPECT_TRUE(s);
  TurtleParams t;
  t.startX = 2000.0;
  t.startY = 3900.0;
  t.headingDegrees = 90.0;
  t.angleDegrees = 25.0;
  t.step = 15.0;
  t.stepScale = 0.85;
  return interpretStrokes(s ? *s : "", t);
}

Heightmap rasterTree(const std::vector<Segment>& segs, int threads, const Heightmap* input = nullptr) {
  WorldExtent e;
  e.sizeMetres = 4000.0;
  Heightmap out(257, 257, e);
  RowRunner rows(threads);
  StrokeStyle style;
  style.widthMetres = 20.0;
  style.falloffMetres = 40.0;
  style.widthScale = 0.8;
  EXPECT_TRUE(rasteriseStrokes(segs, style, input, 0.1f, out, rows));
  return out;
}

TEST(LSystem, RasterIsBitIdenticalForAnyThreadCountAndMatchesBruteForce) {
  const std::vector<Segment> segs = bigTree();
  ASSERT_GT(segs.size(), 1000u);
  const Heightmap one = rasterTree(segs, 1);
  EXPECT_EQ(one, rasterTree(segs, 2));
  EXPECT_EQ(one, rasterTree(segs, 8));
  // The tiles lose no segment: every sample equals the max over all segments (double precision reference).
  const double inv = 1.0 / one.spacingMetres();
  int drawn = 0;
  for (int y = 0; y < one.height(); y += 3)
    for (int x = 0; x < one.width(); x += 3) {
      float best = 0.0f;
      for (const Segment& s : segs) {
        const double ax = s.x0 * inv, ay = s.y0 * inv, dx = s.x1 * inv - ax, dy = s.y1 * inv - ay;
        const double l2 = dx * dx + dy * dy;
        const double t = l2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / l2, 0.0, 1.0) : 0.0;
        const double d = std::hypot(x - ax - t * dx, y - ay - t * dy);
        const double sc = std::pow(0.8, s.level) * inv;
        best = std::max(best, strokeProfile(float(d), float(10.0 * sc), float(40.0 * sc)));
      }
      EXPECT_NEAR(one.at(x, y), 0.1f * best, 2e-4) << x << "," << y;
      drawn += best > 0.0f;
    }
  EXPECT_GT(drawn, 200);
  // With an input: input + strokes.
  WorldExtent e;
  e.sizeMetres = 4000.0;
  const Heightmap base(257, 257, e, 0.5f);
  const Heightmap added = rasterTree(segs, 2, &base);
  for (std::size_t i = 0; i < added.sampleCount(); ++i) ASSERT_EQ(added.data()[i], 0.5f + one.data()[i]) << i;
}

Document valleys() {
  Document d;
  d.terrain.width = d.terrain.height = 129;
  d.terrain.sizeMetres = 4000.0;
  d.terrain.maxHeightMetres = 1000.0;
  EXPECT_TRUE(d.addNode("fbm"));
  auto n = d.addNode("lsystem");
  EXPECT_TRUE(n) << n.error().describe();
  ParamSet& p = d.nodes[1].params;
  EXPECT_TRUE(p.setText("axiom", "X"));
  EXPECT_TRUE(p.setText("rules", "X=(1)F[+X]F[-X]X; X=(1)F[-X]FX; F=FF"));
  EXPECT_TRUE(p.set("iterations", 5));
  EXPECT_TRUE(p.set("step", 25.0));
  EXPECT_TRUE(p.set("start_x", 2000.0));
  EXPECT_TRUE(p.set("start_y", 3900.0));
  EXPECT_TRUE(p.set("depth", -100.0));
  EXPECT_TRUE(p.set("width", 30.0));
  EXPECT_TRUE(p.set("falloff", 60.0));
  return d;
}

TEST(LSystem, NodeCarvesValleysIntoItsInputThroughTheEvaluator) {
  const Document d = valleys();
  EvalOptions opt;
  opt.threads = 2;
  opt.outputs = {PortRef::parse("fbm")};
  auto r = evaluate(d, opt);
  ASSERT_TRUE(r) << r.error().describe();
  const Heightmap& in = *r->outputs[0];
  const Heightmap& out = *r->heightmap;
  int carved = 0, same = 0;
  for (std::size_t i = 0; i < out.sampleCount(); ++i) {
    const float drop = in.data()[i] - out.data()[i];
    ASSERT_GE(drop, 0.0f) << i;
    ASSERT_LE(drop, 0.1f + 1e-6f) << i;  // 100 m of 1000 m
    carved += drop > 0.099f;
    same += drop == 0.0f;
  }
  EXPECT_GT(carved, 50);
  EXPECT_GT(same, int(out.sampleCount()) / 4);
  // Another seed, another network; one thread gives the same map.
  EvalOptions one;
  one.threads = 1;
  auto r1 = evaluate(d, one);
  ASSERT_TRUE(r1);
  EXPECT_EQ(*r1->heightmap, out);
  Document other = d;
  ASSERT_TRUE(other.nodes[1].params.set("seed", 5));
  auto r2 = evaluate(other, one);
  ASSERT_TRUE(r2);
  EXPECT_NE(*r2->heightmap, out);
  // Without an input the strokes stand on a flat 0.
  Document alone = d;
  alone.nodes.erase(alone.nodes.begin());
  alone.nodes[0].link(kInputKey) = {};
  auto r3 = evaluate(alone, one);
  ASSERT_TRUE(r3) << r3.error().describe();
  const auto [lo, hi] = std::minmax_element(r3->heightmap->data().begin(), r3->heightmap->data().end());
  EXPECT_FLOAT_EQ(*lo, -0.1f);
  EXPECT_EQ(*hi, 0.0f);
}

TEST(LSystem, NodeErrorsNameTheNodeAndParameter) {
  Document d = valleys();
  ASSERT_TRUE(d.nodes[1].params.setText("rules", "X=F[+X"));
  auto r = evaluate(d);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().describe(), "node 'lsystem': parameter 'rules': rule 1 'X=F[+X': unbalanced '[' at character 4");
  d = valleys();
  ASSERT_TRUE(d.nodes[1].params.setText("rules", "X=XXXXXXXXXX"));
  ASSERT_TRUE(d.nodes[1].params.set("iterations", 16));
  const auto t0 = std::chrono::steady_clock::now();
  r = evaluate(d);
  ASSERT_FALSE(r);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  EXPECT_NE(r.error().describe().find("parameter 'iterations': the expanded string would exceed the cap of 2000000 "
                                      "symbols at iteration 7"),
            std::string::npos)
      << r.error().describe();
  d = valleys();
  ASSERT_TRUE(d.nodes[1].params.setText("axiom", ""));
  r = evaluate(d);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().describe().find("parameter 'axiom': the axiom is empty"), std::string::npos);
}

}  // namespace
}  // namespace orogen
