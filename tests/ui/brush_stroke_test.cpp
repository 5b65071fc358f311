// The 3D view's brush without a window (ui/brush_stroke.hpp): the stroke a drag builds, the modifiers, and the
// live view's incremental application against the whole stroke applied once.
#include "ui/brush_stroke.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/parallel.hpp"

namespace orogen::ui {
namespace {

using sculpt::Brush;
using sculpt::StrokeSet;

std::shared_ptr<const Heightmap> hills(int n, double sizeMetres) {
  WorldExtent e;
  e.sizeMetres = sizeMetres;
  e.maxHeightMetres = 1000.0;
  auto m = std::make_shared<Heightmap>(n, n, e);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) m->at(x, y) = float(0.3 + 0.2 * std::sin(x * 0.05) * std::cos(y * 0.07));
  return m;
}

// A drag from (x0, y) to (x1, y) in `steps` mouse moves, applied after each move as the editor does.
LiveStroke drag(const BrushSettings& s, BrushModifiers mods, StrokeSet set, std::shared_ptr<const Heightmap> map,
                double x0, double x1, double y, int steps, RowRunner& rows) {
  LiveStroke live;
  live.begin(s, mods, set, {x0, y}, std::move(map));
  (void)live.applyNew(rows);
  for (int i = 1; i <= steps; ++i) {
    live.moveTo({x0 + (x1 - x0) * i / steps, y + 3.0 * std::sin(i * 0.7)});
    (void)live.applyNew(rows);
  }
  return live;
}

TEST(BrushStroke, ModifiersInvertAndSmooth) {
  BrushSettings s;
  s.radiusMetres = 40.0;
  s.heightMetres = 12.0;
  EXPECT_EQ(makeStroke(s, {}, StrokeSet::Sculpt, 1000).brush, Brush::Raise);
  EXPECT_EQ(makeStroke(s, {}, StrokeSet::Sculpt, 1000).strength, 12.0);
  EXPECT_EQ(makeStroke(s, {true, false}, StrokeSet::Sculpt, 1000).strength, -12.0);  // Shift lowers
  EXPECT_EQ(makeStroke(s, {false, true}, StrokeSet::Sculpt, 1000).brush, Brush::Smooth);  // Ctrl smooths
  EXPECT_EQ(makeStroke(s, {false, true}, StrokeSet::Sculpt, 1000).scale, 10.0);  // sigma radius / 4
  EXPECT_EQ(makeStroke(s, {}, StrokeSet::Paint, 1000).brush, Brush::Paint);
  EXPECT_EQ(makeStroke(s, {true, false}, StrokeSet::Paint, 1000).brush, Brush::Erase);  // Shift erases
  s.paintBrush = Brush::Erase;
  EXPECT_EQ(makeStroke(s, {true, false}, StrokeSet::Paint, 1000).brush, Brush::Paint);
  // The automatic radius (3 % of the width), [ ] steps and Alt+wheel strength steps stay in range.
  BrushSettings a;
  EXPECT_DOUBLE_EQ(makeStroke(a, {}, StrokeSet::Sculpt, 4000).radius, 120.0);
  EXPECT_DOUBLE_EQ(steppedRadius(100.0, 1), 125.0);
  EXPECT_DOUBLE_EQ(steppedRadius(100.0, -1), 80.0);
  EXPECT_DOUBLE_EQ(steppedRadius(0.5, -3), kMinBrushRadius);
  stepStrength(a, Brush::Smooth, 30.0f);
  EXPECT_EQ(a.amount, 1.0);
  stepStrength(a, Brush::Raise, 1.0f);
  EXPECT_DOUBLE_EQ(a.heightMetres, 22.0);
}

TEST(BrushStroke, PointsEveryQuarterRadiusRoundedToCentimetres) {
  BrushSettings s;
  s.radiusMetres = 40.0;
  LiveStroke live;
  live.begin(s, {}, StrokeSet::Paint, {100.004, 200.0}, hills(65, 640.0));
  EXPECT_EQ(live.surface(), nullptr);  // a mask is not shown on the terrain
  EXPECT_FALSE(live.moveTo({105.0, 200.0}));  // 5 m < 10 m
  EXPECT_TRUE(live.moveTo({111.0, 200.0}));
  EXPECT_TRUE(live.moveTo({144.170004, 1024.8}));  // n / 100, not n * 0.01: "144.17", not "144.17000000000002"
  ASSERT_EQ(live.stroke().points.size(), 3u);
  EXPECT_EQ(live.stroke().points[0].x, 100.0);
  auto text = sculpt::appendStroke(StrokeSet::Paint, "", live.stroke());
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(*text, "paint r=40 f=0.5 s=0.5: 100 200, 111 200, 144.17 1024.8");
}

// What the live view shows after every mouse move is what the node makes of the stored stroke, bit for bit,
// for the brushes whose samples depend on their distance to the polyline (and smooth's reach).
TEST(BrushStroke, LiveViewEqualsTheWholeStrokeAppliedOnce) {
  RowRunner rows(2);
  // Roughen too: its noise is seeded by the stroke's first point, so the pattern drawn first is the one stored;
  // and ramp, applied whole each time (its last point sets its grade).
  for (Brush b : {Brush::Raise, Brush::Smooth, Brush::Flatten, Brush::Roughen, Brush::Ramp}) {
    BrushSettings s;
    s.sculptBrush = b;
    s.radiusMetres = 60.0;
    s.heightMetres = 25.0;
    s.amount = 0.8;
    const auto map = hills(257, 2560.0);
    LiveStroke live = drag(s, {}, StrokeSet::Sculpt, map, 300.0, 2100.0, 1200.0, 40, rows);
    ASSERT_GT(live.stroke().points.size(), 20u);
    sculpt::Stroke whole = live.stroke();
    if (b == Brush::Flatten)  // the live view flattens to the shown surface's height at the first point
      whole.height = double(map->sampleBilinear(30.0, 120.0)) * 1000.0;
    Heightmap expect = *map;
    ASSERT_TRUE(sculpt::applySculptStroke(whole, *map, 1000.0, expect, rows));
    EXPECT_TRUE(expect == *live.surface()) << sculpt::brushName(b);
    EXPECT_FALSE(expect == *map) << sculpt::brushName(b);
  }
}

// A terrain that comes on screen mid-stroke (an evaluation landing): the stroke so far is drawn again on it.
TEST(BrushStroke, ANewTerrainMidStrokeIsDrawnOn) {
  RowRunner rows(2);
  BrushSettings s;
  s.radiusMetres = 60.0;
  s.heightMetres = 10.0;
  LiveStroke live = drag(s, {}, StrokeSet::Sculpt, hills(257, 2560.0), 300.0, 2100.0, 1200.0, 20, rows);
  const auto next = hills(513, 2560.0);  // another size too: a preview, then the full terrain
  live.rebase(next);
  const sculpt::SampleRect r = live.applyNew(rows);
  EXPECT_FALSE(r.empty());
  Heightmap expect = *next;
  ASSERT_TRUE(sculpt::applySculptStroke(live.stroke(), *next, 1000.0, expect, rows));
  EXPECT_TRUE(expect == *live.surface());
  EXPECT_EQ(live.original().get(), next.get());
}

// The live view's cost follows the brush: the same stroke on a map 4 x as wide (same spacing) recomputes the
// same number of samples.
TEST(BrushStroke, LiveCostFollowsTheFootprintNotTheMap) {
  RowRunner rows(1);
  BrushSettings s;
  s.radiusMetres = 50.0;
  const LiveStroke small = drag(s, {}, StrokeSet::Sculpt, hills(257, 2560.0), 500.0, 1500.0, 800.0, 30, rows);
  const LiveStroke big = drag(s, {}, StrokeSet::Sculpt, hills(1025, 10240.0), 500.0, 1500.0, 800.0, 30, rows);
  EXPECT_EQ(small.samplesApplied(), big.samplesApplied());
  EXPECT_LT(small.samplesApplied(), 257LL * 257LL);
}

// A brush much bigger than the budget (a quarter of the map) is previewed at a stride: each mouse move computes at
// most about the budget's samples, the preview stays close to the exact stroke (the change is interpolated, the
// terrain's own detail kept), nothing outside the footprint moves, and the stroke stored is the exact one's.
TEST(BrushStroke, BigBrushesArePreviewedAtAStrideWithinTheBudget) {
  RowRunner rows(2);
  EXPECT_EQ(liveStride(1000, 1000), 1);
  EXPECT_EQ(liveStride(1001, 1000), 2);
  EXPECT_EQ(liveStride(16000, 1000), 4);
  EXPECT_EQ(liveStride(1LL << 40, 1), kMaxLiveStride);
  for (Brush b : {Brush::Raise, Brush::Flatten, Brush::Smooth, Brush::Roughen}) {
    BrushSettings s;
    s.sculptBrush = b;
    s.radiusMetres = 2560.0;  // a quarter of the 10 km map: ~260k samples under it at 1025²
    s.heightMetres = 100.0;
    s.amount = 1.0;
    s.typedHeight = true;
    s.flattenHeight = 700.0;
    const auto map = hills(1025, 10240.0);
    const long long budget = 1 << 15;
    LiveStroke live, exact;
    live.setBudget(budget);
    exact.setBudget(1LL << 40);
    live.begin(s, {}, StrokeSet::Sculpt, {2000.0, 5000.0}, map);
    exact.begin(s, {}, StrokeSet::Sculpt, {2000.0, 5000.0}, map);
    sculpt::SampleRect all;
    long long most = 0;
    for (int i = 0; i <= 12; ++i) {
      const sculpt::StrokePoint p{2000.0 + 500.0 * i, 5000.0 + 200.0 * std::sin(i)};
      if (i) live.moveTo(p), exact.moveTo(p);
      const long long before = live.samplesApplied();
      const sculpt::SampleRect r = live.applyNew(rows);
      (void)exact.applyNew(rows);
      most = std::max(most, live.samplesApplied() - before);
      if (!r.empty()) all = all.empty() ? r : sculpt::SampleRect{std::min(all.x0, r.x0), std::min(all.y0, r.y0),
                                                                 std::max(all.x1, r.x1), std::max(all.y1, r.y1)};
    }
    const std::string name(sculpt::brushName(b));
    EXPECT_GE(live.stride(), 4) << name;
    EXPECT_EQ(exact.stride(), 1) << name;
    EXPECT_LE(most, 2 * budget) << name;  // the lattice: the footprint / stride², its reach and a neighbour
    EXPECT_TRUE(live.stroke() == exact.stroke()) << name;  // what is stored does not depend on the preview
    double worst = 0.0;
    bool outsideKept = true;
    for (int y = 0; y < map->height(); ++y)
      for (int x = 0; x < map->width(); ++x) {
        const bool inside = x >= all.x0 && x < all.x1 && y >= all.y0 && y < all.y1;
        if (!inside) outsideKept = outsideKept && live.surface()->at(x, y) == map->at(x, y);
        worst = std::max(worst, std::abs(double(live.surface()->at(x, y)) - exact.surface()->at(x, y)) * 1000.0);
      }
    EXPECT_TRUE(outsideKept) << name;
    // Raise and flatten: the weight's curvature over 4 samples; smooth and roughen: their detail at 4 samples.
    EXPECT_LT(worst, b == Brush::Raise ? 1.0 : 10.0) << name << ": the preview is " << worst << " m off";
    std::printf("%s: stride %d, at most %lld samples a move, %.3f m off\n", name.c_str(), live.stride(), most, worst);
    EXPECT_FALSE(*live.surface() == *map) << name;
  }
}

// The sculpt node's maps for a flatten or erase stroke: its input `hills`, its output the input with an earlier
// raise stroke; `shown`: what the view shows (the final terrain: the output, or the output with nodes after it).
struct SculptCase {
  std::shared_ptr<const Heightmap> input, output;
  sculpt::Stroke earlier;
};
SculptCase sculptCase(RowRunner& rows) {
  SculptCase c;
  c.input = hills(257, 2560.0);
  c.earlier.brush = Brush::Raise;
  c.earlier.radius = 300.0;
  c.earlier.strength = 120.0;
  c.earlier.points = {{600.0, 1200.0}, {1800.0, 1250.0}};
  auto out = std::make_shared<Heightmap>(*c.input);
  EXPECT_TRUE(sculpt::applySculptStroke(c.earlier, *c.input, 1000.0, *out, rows));
  c.output = out;
  return c;
}

// Flatten without a typed height: the live view flattens to the height the node will use (its output before the
// stroke at the first point), not the shown terrain's: with the sculpt node last the live surface is the node's
// evaluated output (within 1 cm; here bit for bit), and with a node after it that raises everything by 50 m the
// flattened core is still the node's height.
TEST(BrushStroke, FlattenLiveUsesTheNodesOwnHeight) {
  RowRunner rows(2);
  const SculptCase c = sculptCase(rows);
  BrushSettings s;
  s.sculptBrush = Brush::Flatten;
  s.radiusMetres = 120.0;
  s.falloff = 0.3;
  s.amount = 1.0;
  auto raised = std::make_shared<Heightmap>(*c.output);
  for (float& v : raised->data()) v += 0.05f;  // 50 m
  for (const auto& shown : {c.output, std::shared_ptr<const Heightmap>(raised)}) {
    LiveStroke live;
    live.begin(s, {}, StrokeSet::Sculpt, {700.0, 1000.0}, shown, {c.input, c.output});
    (void)live.applyNew(rows);
    for (int i = 1; i <= 20; ++i) {
      live.moveTo({700.0 + 60.0 * i, 1000.0 + 20.0 * i});
      (void)live.applyNew(rows);
    }
    ASSERT_EQ(live.stroke().height, std::nullopt);  // stored without a height: the node finds it
    const std::vector<sculpt::Stroke> strokes{c.earlier, live.stroke()};
    Heightmap node = *c.input;
    ASSERT_TRUE(sculpt::applySculptStrokes(strokes, *c.input, 1000.0, node, rows));
    double worst = 0.0, core = 0.0;
    for (int y = 0; y < node.height(); ++y)
      for (int x = 0; x < node.width(); ++x) {
        const double d = (double(live.surface()->at(x, y)) - node.at(x, y)) * 1000.0;
        if (shown == c.output) worst = std::max(worst, std::abs(d));
        const double dist = sculpt::distanceToStroke(live.stroke(), {x * 10.0, y * 10.0});
        if (dist <= 120.0 * 0.7) core = std::max(core, std::abs(d));  // the flattened core: the node's height
      }
    EXPECT_LT(worst, 0.01) << "the live surface is " << worst << " m off the node's output";
    EXPECT_LT(core, 0.01) << "the flattened core is " << core << " m off the node's height";
  }
}

// Erase shows the strokes it removes disappearing: (input - output) * weight added to the shown terrain, at once.
TEST(BrushStroke, EraseLiveShowsWhatItRemoves) {
  RowRunner rows(2);
  const SculptCase c = sculptCase(rows);
  BrushSettings s;
  s.sculptBrush = Brush::Erase;
  s.radiusMetres = 150.0;
  s.amount = 1.0;
  LiveStroke live = [&] {
    LiveStroke l;
    l.begin(s, {}, StrokeSet::Sculpt, {800.0, 1200.0}, c.output, {c.input, c.output});
    EXPECT_FALSE(l.applyNew(rows).empty());  // the first point shows at once
    for (int i = 1; i <= 16; ++i) {
      l.moveTo({800.0 + 50.0 * i, 1200.0});
      (void)l.applyNew(rows);
    }
    return l;
  }();
  ASSERT_NE(live.surface(), nullptr);
  const std::vector<sculpt::Stroke> strokes{c.earlier, live.stroke()};
  Heightmap node = *c.input;
  ASSERT_TRUE(sculpt::applySculptStrokes(strokes, *c.input, 1000.0, node, rows));
  double worst = 0.0;
  for (int y = 0; y < node.height(); ++y)
    for (int x = 0; x < node.width(); ++x)
      worst = std::max(worst, std::abs(double(live.surface()->at(x, y)) - node.at(x, y)) * 1000.0);
  EXPECT_LT(worst, 0.001) << "the live erase is " << worst << " m off the node's result";
  EXPECT_FALSE(node == *c.output);
  // Without the node's maps: only the path shows (nothing to restore to).
  LiveStroke bare;
  bare.begin(s, {}, StrokeSet::Sculpt, {800.0, 1200.0}, c.output);
  EXPECT_TRUE(bare.applyNew(rows).empty());
}

// A paint stroke is applied live to a copy of the node's mask (the view tints the terrain with it): what the node
// makes of the stored stroke, bit for bit, for paint and the fill brushes (which read the node's input).
TEST(BrushStroke, PaintLiveAppliesTheStrokeToTheNodesMask) {
  RowRunner rows(2);
  const auto input = hills(257, 2560.0);
  auto mask = std::make_shared<Heightmap>(257, 257, input->extent());
  sculpt::Stroke earlier;
  earlier.brush = Brush::Paint;
  earlier.radius = 200.0;
  earlier.strength = 0.6;
  earlier.points = {{500.0, 500.0}, {1500.0, 900.0}};
  ASSERT_TRUE(sculpt::applyPaintStroke(earlier, *input, 1000.0, *mask, rows));
  for (Brush b : {Brush::Paint, Brush::Erase, Brush::FillHeight}) {
    BrushSettings s;
    s.paintBrush = b;
    s.radiusMetres = 90.0;
    s.amount = 0.7;
    s.low = 250.0;
    s.high = 420.0;
    LiveStroke live = drag(s, {}, StrokeSet::Paint, input, 400.0, 1700.0, 700.0, 30, rows);
    EXPECT_EQ(live.mask(), nullptr);  // without the node's mask: only the path shows
    live.begin(s, {}, StrokeSet::Paint, {400.0, 700.0}, input, {input, mask});
    EXPECT_FALSE(live.applyNew(rows).empty());
    for (int i = 1; i <= 30; ++i) {
      live.moveTo({400.0 + 1300.0 * i / 30, 700.0 + 3.0 * std::sin(i * 0.7)});
      (void)live.applyNew(rows);
    }
    ASSERT_NE(live.mask(), nullptr) << sculpt::brushName(b);
    EXPECT_EQ(live.surface(), nullptr);  // the heights do not change
    Heightmap expect = *mask;
    ASSERT_TRUE(sculpt::applyPaintStroke(live.stroke(), *input, 1000.0, expect, rows));
    EXPECT_TRUE(expect == *live.mask()) << sculpt::brushName(b);
    EXPECT_FALSE(expect == *mask) << sculpt::brushName(b);
  }
}

}  // namespace
}  // namespace orogen::ui
