#include "ui/editor_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace orogen::ui {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// Every piece inside the area, none overlapping another, whole pixels, and their areas summing to the area's:
// they tile it exactly.
void expectTiles(const EditorLayout& l, const LayoutRect& area, const char* what) {
  SCOPED_TRACE(what);
  double sum = 0.0;
  for (int i = 0; i < EditorLayout::kPieces; ++i) {
    const LayoutRect& p = l.piece(i);
    ASSERT_GE(p.w, 0.0f) << "piece " << i;
    ASSERT_GE(p.h, 0.0f) << "piece " << i;
    for (float v : {p.x, p.y, p.w, p.h}) ASSERT_EQ(v, std::round(v)) << "piece " << i << " not on whole pixels";
    if (!p.empty()) {
      ASSERT_GE(p.x, area.x) << "piece " << i;
      ASSERT_GE(p.y, area.y) << "piece " << i;
      ASSERT_LE(p.right(), area.right()) << "piece " << i;
      ASSERT_LE(p.bottom(), area.bottom()) << "piece " << i;
    }
    sum += double(p.w) * double(p.h);
    for (int j = i + 1; j < EditorLayout::kPieces; ++j)
      ASSERT_FALSE(p.overlaps(l.piece(j))) << "pieces " << i << " and " << j << " overlap";
  }
  ASSERT_EQ(sum, double(area.w) * double(area.h)) << "the pieces do not cover the area";
}

TEST(EditorLayout, DefaultGraphBelowTheViewNeverOverTheView) {
  const LayoutRect area{0, 19, 1600, 846};
  const EditorLayout l = layoutEditor(area, LayoutSplits{});
  expectTiles(l, area, "default");
  EXPECT_EQ(l.sidebar, (LayoutRect{0, 19, 390, 846}));
  EXPECT_EQ(l.view.x, 395.0f);
  EXPECT_EQ(l.view.w, 1205.0f);
  EXPECT_EQ(l.graph.x, l.view.x);
  EXPECT_EQ(l.graph.w, l.view.w);
  EXPECT_EQ(l.graph.bottom(), area.bottom());
  EXPECT_NEAR(l.graph.h, 0.4f * 846.0f, 1.0f);
  EXPECT_LE(l.view.bottom(), l.graph.y);
  EXPECT_FALSE(l.view.overlaps(l.graph));
}

TEST(EditorLayout, GraphBesideAndHidden) {
  const LayoutRect area{0, 19, 1600, 846};
  LayoutSplits s;
  s.graphPlace = GraphPlace::Beside;
  s.graphFraction = 0.3f;
  const EditorLayout b = layoutEditor(area, s);
  expectTiles(b, area, "beside");
  EXPECT_EQ(b.view.h, 846.0f);
  EXPECT_EQ(b.graph.h, 846.0f);
  EXPECT_EQ(b.graph.right(), 1600.0f);
  EXPECT_NEAR(b.graph.w, 0.3f * 1205.0f, 1.0f);
  s.graphVisible = false;
  const EditorLayout hidden = layoutEditor(area, s);
  expectTiles(hidden, area, "hidden");
  EXPECT_TRUE(hidden.graph.empty());
  EXPECT_EQ(hidden.view, (LayoutRect{395, 19, 1205, 846}));
}

TEST(EditorLayout, MinimumSizesHoldWhereThereIsRoom) {
  const LayoutRect area{0, 20, 1000, 600};
  const LayoutMinimums mins;
  for (float f : {0.0f, 0.01f, 0.5f, 0.99f, 1.0f})
    for (float side : {0.0f, 100.0f, 5000.0f})
      for (GraphPlace place : {GraphPlace::Below, GraphPlace::Beside}) {
        LayoutSplits s;
        s.graphFraction = f;
        s.sidebarWidth = side;
        s.graphPlace = place;
        const EditorLayout l = layoutEditor(area, s);
        expectTiles(l, area, "minimums");
        EXPECT_GE(l.sidebar.w, LayoutSplits::kMinSidebarWidth);
        EXPECT_LE(l.sidebar.w, LayoutSplits::kMaxSidebarWidth);
        EXPECT_GE(l.view.w, mins.viewW);
        EXPECT_GE(l.view.h, mins.viewH);
        EXPECT_GE(place == GraphPlace::Below ? l.graph.h : l.graph.w,
                  place == GraphPlace::Below ? mins.graphH : mins.graphW);
      }
  // The UI scale multiplies the sidebar's width and the minimums.
  const EditorLayout l2 = layoutEditor({0, 0, 2400, 1400}, LayoutSplits{}, 2.0f);
  EXPECT_EQ(l2.sidebar.w, 780.0f);
  EXPECT_EQ(l2.sidebarSplitter.w, 10.0f);
}

TEST(EditorLayout, TinyWindowsAndOddValuesStillTile) {
  std::vector<LayoutRect> areas = {{0, 0, 0, 0},     {0, 0, 1, 1},        {0, 19, 3, 2},   {0, 19, 7, 300},
                                   {0, 19, 300, 7},  {0, 19, 420, 250},   {5, 19, 641, 333}, {0, 19, 1040, 666},
                                   {0, 19, 8192, 4000}, {0.4f, 19.6f, 1279.7f, 745.2f}, {0, 19, -50, -5}};
  const std::vector<float> fractions = {kNaN, kInf, -kInf, -1.0f, 0.0f, 1e-7f, 0.33333f, 0.999f, 1.0f, 7.0f};
  const std::vector<float> widths = {kNaN, -kInf, -3.0f, 0.0f, 259.9f, 390.0f, 1e9f};
  const std::vector<float> scales = {1.0f, 1.5f, 2.0f, kNaN, 0.0f};
  int cases = 0;
  for (LayoutRect a : areas) {
    const LayoutRect exact{std::round(a.x), std::round(a.y), std::max(0.0f, std::round(a.x + a.w) - std::round(a.x)),
                           std::max(0.0f, std::round(a.y + a.h) - std::round(a.y))};
    for (float f : fractions)
      for (float wd : widths)
        for (float k : scales)
          for (int mode = 0; mode < 3; ++mode) {
            LayoutSplits s;
            s.graphFraction = f;
            s.sidebarWidth = wd;
            s.graphVisible = mode != 2;
            s.graphPlace = mode == 1 ? GraphPlace::Beside : GraphPlace::Below;
            expectTiles(layoutEditor(a, s, k), exact, "odd");
            if (HasFatalFailure()) {
              ADD_FAILURE() << "area " << a.x << "," << a.y << " " << a.w << "x" << a.h << " fraction " << f
                            << " width " << wd << " scale " << k << " mode " << mode;
              return;
            }
            ++cases;
          }
  }
  EXPECT_EQ(cases, int(areas.size() * fractions.size() * widths.size() * scales.size() * 3));
}

TEST(EditorLayout, SanitizedGivesDefaultsForNonFiniteAndClampsTheRest) {
  LayoutSplits s;
  s.sidebarWidth = kNaN;
  s.graphFraction = kInf;
  EXPECT_EQ(sanitized(s), LayoutSplits{});
  s.sidebarWidth = 5.0f;
  s.graphFraction = 2.0f;
  const LayoutSplits c = sanitized(s);
  EXPECT_EQ(c.sidebarWidth, LayoutSplits::kMinSidebarWidth);
  EXPECT_EQ(c.graphFraction, LayoutSplits::kMaxGraphFraction);
}

TEST(EditorLayout, DraggedSplittersFollowTheMouseWithinTheMinimums) {
  const LayoutRect area{0, 19, 1600, 846};
  LayoutSplits s;
  // The sidebar's splitter centred under the mouse.
  LayoutSplits d = dragSidebarSplitter(area, s, 502.5f);
  EXPECT_EQ(d.sidebarWidth, 500.0f);
  EXPECT_EQ(layoutEditor(area, d).sidebar.w, 500.0f);
  // Past the end: the stored width is what the layout shows, not the mouse's.
  d = dragSidebarSplitter(area, s, 5000.0f);
  EXPECT_EQ(d.sidebarWidth, LayoutSplits::kMaxSidebarWidth);
  d = dragSidebarSplitter({0, 19, 700, 600}, s, 690.0f);
  EXPECT_EQ(d.sidebarWidth, 700.0f - 5.0f - 160.0f);
  // The graph's splitter, 100 px up: the graph 100 px taller, the view 100 px shorter.
  const EditorLayout before = layoutEditor(area, s);
  const float splitterMid = before.graphSplitter.y + before.graphSplitter.h * 0.5f;
  d = dragGraphSplitter(area, s, 800.0f, splitterMid - 100.0f);
  const EditorLayout after = layoutEditor(area, d);
  expectTiles(after, area, "dragged");
  EXPECT_EQ(after.graph.h, before.graph.h + 100.0f);
  EXPECT_EQ(after.view.h, before.view.h - 100.0f);
  // Far up: the view keeps its minimum height.
  d = dragGraphSplitter(area, s, 800.0f, -1000.0f);
  EXPECT_EQ(layoutEditor(area, d).view.h, LayoutMinimums{}.viewH);
  // Beside: the splitter follows mouse x.
  s.graphPlace = GraphPlace::Beside;
  d = dragGraphSplitter(area, s, 1000.0f, 0.0f);
  const EditorLayout beside = layoutEditor(area, d);
  EXPECT_NEAR(beside.graphSplitter.x + beside.graphSplitter.w * 0.5f, 1000.0f, 1.0f);
  EXPECT_EQ(dragGraphSplitter(area, s, kNaN, kNaN), sanitized(s));
}

TEST(EditorLayout, DescribedOnOneLine) {
  const LayoutRect area{0, 19, 1600, 846};
  LayoutSplits s;
  EXPECT_EQ(describeLayout(layoutEditor(area, s), s),
            "sidebar 0,19 390x846 view 395,19 1205x503 graph 395,527 1205x338 (below)");
  GraphPlace p = GraphPlace::Below;
  EXPECT_TRUE(parseGraphPlace("beside", p));
  EXPECT_EQ(p, GraphPlace::Beside);
  EXPECT_FALSE(parseGraphPlace("left", p));
  EXPECT_EQ(graphPlaceName(GraphPlace::Below), "below");
}

}  // namespace
}  // namespace orogen::ui
