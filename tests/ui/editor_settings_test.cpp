#include "ui/editor_settings.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;

namespace orogen::ui {
namespace {

TEST(EditorSettings, RoundTripAndDefaultsForDamagedFiles) {
  const fs::path dir = fs::temp_directory_path() / ("orogen-settings-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path file = dir / "sub" / "editor.ini";
  EXPECT_EQ(EditorSettings::load(file), EditorSettings{});
  EditorSettings s;
  s.windowWidth = 800;
  s.windowHeight = 600;
  s.vsync = false;
  s.layout.sidebarWidth = 431.25f;
  s.layout.graphFraction = 0.3337f;
  s.layout.graphVisible = false;
  s.layout.graphPlace = GraphPlace::Beside;
  s.brush.sculptBrush = sculpt::Brush::Flatten;
  s.brush.paintBrush = sculpt::Brush::FillSlope;
  s.brush.radiusMetres = 123.456;
  s.brush.falloff = 0.3;
  s.brush.heightMetres = 7.25;
  s.brush.amount = 0.125;
  s.brush.typedHeight = true;
  s.brush.flattenHeight = -12.5;
  s.brush.low = 10.0;
  s.brush.high = 35.0;
  for (int i = 0; i < 12; ++i) s.addRecent("/x/f" + std::to_string(i) + ".xml");
  s.addRecent("/x/f5.xml");
  ASSERT_EQ(s.recentFiles.size(), EditorSettings::kMaxRecent);
  EXPECT_EQ(s.recentFiles[0], "/x/f5.xml");
  EXPECT_EQ(s.recentFiles[1], "/x/f11.xml");
  ASSERT_TRUE(s.save(file).ok());
  EXPECT_EQ(EditorSettings::load(file), s);

  std::ofstream(file) << "window_width=-5\nwindow_height=abc\ngarbage\nvsync=0\n";
  const EditorSettings d = EditorSettings::load(file);
  EXPECT_EQ(d.windowWidth, 1600);
  EXPECT_EQ(d.windowHeight, 900);
  EXPECT_FALSE(d.vsync);

  // Damaged layout values: each gives its default (or is clamped into its range), never a crash.
  std::ofstream(file) << "layout_sidebar_width=nan\nlayout_graph_fraction=0.5x\nlayout_graph=yes\n"
                         "layout_graph_place=left\n";
  EXPECT_EQ(EditorSettings::load(file).layout, LayoutSplits{});
  std::ofstream(file) << "layout_sidebar_width=1e30\nlayout_graph_fraction=-3\nlayout_graph=0\n"
                         "layout_graph_place=beside\nlayout_sidebar_width=\n";
  const LayoutSplits l = EditorSettings::load(file).layout;
  EXPECT_EQ(l.sidebarWidth, LayoutSplits::kMaxSidebarWidth);
  EXPECT_EQ(l.graphFraction, LayoutSplits::kMinGraphFraction);
  EXPECT_FALSE(l.graphVisible);
  EXPECT_EQ(l.graphPlace, GraphPlace::Beside);
  std::ofstream(file) << "layout_graph_fraction=inf\nlayout_sidebar_width=-inf\n";
  EXPECT_EQ(EditorSettings::load(file).layout, LayoutSplits{});
  // Damaged brush values: a brush the editor does not offer for the set (paint for sculpt) or no brush, numbers out of range or not numbers.
  std::ofstream(file) << "brush_sculpt=paint\nbrush_paint=raise\nbrush_radius_m=1e300\nbrush_falloff=2\n"
                         "brush_strength_m=-4\nbrush_amount=nan\nbrush_flatten_typed=yes\nbrush_flatten_m=x\n"
                         "brush_low=50\nbrush_high=20\n";
  const BrushSettings b = EditorSettings::load(file).brush;
  EXPECT_EQ(b.sculptBrush, BrushSettings{}.sculptBrush);
  EXPECT_EQ(b.paintBrush, BrushSettings{}.paintBrush);
  EXPECT_EQ(b.radiusMetres, sculpt::kMaxRadiusMetres);
  EXPECT_EQ(b.falloff, 1.0);
  EXPECT_EQ(b.heightMetres, 0.0);
  EXPECT_EQ(b.amount, BrushSettings{}.amount);
  EXPECT_FALSE(b.typedHeight);
  EXPECT_EQ(b.flattenHeight, BrushSettings{}.flattenHeight);
  EXPECT_EQ(b.low, 20.0);
  EXPECT_EQ(b.high, 50.0);
  fs::remove_all(dir);
}

TEST(AutosaveTimer, WaitsForQuietButNotForever) {
  using namespace std::chrono_literals;
  AutosaveTimer t(2s, 10s);
  const auto t0 = AutosaveTimer::Clock::now();
  EXPECT_FALSE(t.update(0, false, t0));
  EXPECT_FALSE(t.update(1, true, t0));
  EXPECT_FALSE(t.update(1, true, t0 + 1s));
  EXPECT_TRUE(t.update(1, true, t0 + 2s));
  EXPECT_FALSE(t.update(1, true, t0 + 5s));  // nothing new
  // Continuous edits every second: saved at the 10 s cap.
  bool saved = false;
  int at = 0;
  for (int s = 6; s <= 20 && !saved; ++s) {
    saved = t.update(std::uint64_t(s), true, t0 + std::chrono::seconds(s));
    at = s;
  }
  EXPECT_TRUE(saved);
  EXPECT_EQ(at, 16);
  EXPECT_FALSE(t.update(100, false, t0 + 30s));  // clean: nothing to save
}

}  // namespace
}  // namespace orogen::ui
