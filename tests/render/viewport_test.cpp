// The editor's 3D view (ui::Viewport3D) without a window: a full terrain of the same size as the one on
// screen (an edit such as a path point moved) is drawn first over the previous mesh with the new textures,
// redrawn only where it changed, and then with its own mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "render_test_util.hpp"
#include "ui/viewport.hpp"

namespace orogen::render::test {
namespace {

constexpr std::uint32_t kW = 200, kH = 120;

Image front(const ui::Viewport3D& vp) { return {kW, kH, vp.readFront()}; }

// Draws frames until `done` holds after one (or 600 frames / 60 s pass); returns whether it held.
template <class Done>
bool drawUntil(ui::Viewport3D& vp, const ViewSettings& view, Done done) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 600 && std::chrono::steady_clock::now() - start < std::chrono::seconds(60); ++i) {
    context().submitAndWait([&](VkCommandBuffer cmd) { vp.record(cmd, view, kW, kH, false); });
    if (done()) return true;
    if (vp.waitingOnJob()) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// A small square dug into the middle of `map` (a carved path's footprint).
std::shared_ptr<const Heightmap> dug(const Heightmap& map) {
  auto m = std::make_shared<Heightmap>(map);
  for (int y = 120; y < 132; ++y)
    for (int x = 100; x < 112; ++x) m->at(x, y) -= 0.06f;
  return m;
}

// The pictures of one viewport: the first terrain settled (exact), the edit's first full-resolution picture
// (over the old mesh), and its exact picture.
struct Pictures {
  Image before, retextured, exact;
  ui::ViewportStats stats;
};

Pictures edit(bool partial) {
  const auto a = std::make_shared<const Heightmap>(syntheticTerrain(257, 4000.0, 1000.0));
  const auto b = dug(*a);
  ViewSettings view;
  ui::Viewport3D vp(context());
  vp.setColorFormat(VK_FORMAT_R8G8B8A8_UNORM);
  vp.setPartialRedraws(partial);
  Pictures p;
  vp.setTerrain(a, false, 1.0f);
  EXPECT_TRUE(drawUntil(vp, view, [&] { return !vp.busy() && vp.frontIsExact(); }));
  p.before = front(vp);
  vp.setTerrain(b, false, 1.0f);
  const std::uint64_t v = vp.terrainVersion();
  EXPECT_TRUE(drawUntil(vp, view, [&] { return vp.frontTerrainVersion() == v && vp.frontIsFine(); }));
  EXPECT_FALSE(vp.frontIsExact()) << "the edit's first fine picture should be drawn over the previous mesh";
  p.retextured = front(vp);
  EXPECT_TRUE(drawUntil(vp, view, [&] { return !vp.busy() && vp.frontIsExact(); }));
  p.exact = front(vp);
  p.stats = vp.stats();
  return p;
}

// Pixels differing by more than `tol` in any channel.
int differing(const Image& x, const Image& y, int tol, bool report = true) {
  int n = 0;
  for (std::uint32_t j = 0; j < x.height; ++j)
    for (std::uint32_t i = 0; i < x.width; ++i)
      if (maxDiff(pixel(x, i, j), pixel(y, i, j)) > tol) {
        if (++n <= 5 && tol == 0 && report)
          ADD_FAILURE() << "pixel " << i << "," << j << " differs by " << maxDiff(pixel(x, i, j), pixel(y, i, j));
      }
  return n;
}

TEST(Viewport, AnEditIsRedrawnOnlyWhereItChangedAndMatchesAWholeRedraw) {
  const Pictures part = edit(true);
  const Pictures whole = edit(false);
  maybeSave(part.retextured, "viewport_partial");
  maybeSave(whole.retextured, "viewport_whole");
  EXPECT_EQ(part.stats.retextures, 1);
  EXPECT_EQ(part.stats.partialRedraws, 1);
  EXPECT_GT(part.stats.lastPartialPixels, 0.0);
  EXPECT_LT(part.stats.lastPartialPixels, 0.5);
  EXPECT_EQ(whole.stats.partialRedraws, 0);
  EXPECT_EQ(whole.stats.retextures, 1);
  // Both start from the same picture, and the edit shows.
  EXPECT_EQ(differing(part.before, whole.before, 0), 0);
  EXPECT_GT(differing(part.before, part.retextured, 8), 10) << "the dug square should change the picture";
  // The partial redraw is the whole redraw, pixel for pixel.
  EXPECT_EQ(differing(part.retextured, whole.retextured, 0), 0);
  EXPECT_EQ(differing(part.exact, whole.exact, 0), 0);
}

TEST(Viewport, TheCameraKeepsItsFramingWhenAnEditBarelyChangesTheTerrain) {
  const auto a = std::make_shared<const Heightmap>(syntheticTerrain(257, 4000.0, 1000.0));
  ui::Viewport3D vp(context());
  vp.setColorFormat(VK_FORMAT_R8G8B8A8_UNORM);
  vp.setTerrain(a, false, 1.0f);
  ViewSettings view;
  const OrbitCamera c0 = vp.resolvedCamera(view, float(kW) / float(kH));
  // An edit that raises the highest point by 0.5 % of the height span: a box that moved, within the 1 %.
  auto raised = std::make_shared<Heightmap>(*dug(*a));
  const auto [lo, hi] = std::minmax_element(raised->data().begin(), raised->data().end());
  *hi += 0.005f * (*hi - *lo);
  vp.setTerrain(raised, false, 1.0f);
  const OrbitCamera c1 = vp.resolvedCamera(view, float(kW) / float(kH));
  EXPECT_EQ(c0, c1);
  // A terrain twice as high is framed anew.
  auto high = std::make_shared<Heightmap>(*a);
  for (float& h : high->data()) h *= 2.0f;
  vp.setTerrain(high, false, 1.0f);
  EXPECT_NE(vp.resolvedCamera(view, float(kW) / float(kH)), c0);
}

// A new sun relights the terrain on screen (its shadows and the fine picture follow), to exactly the picture
// a view that started with that sun draws.
TEST(Viewport, ANewSunRelightsTheTerrainAsAFreshViewWould) {
  const auto a = std::make_shared<const Heightmap>(syntheticTerrain(257, 4000.0, 1000.0));
  ViewSettings morning, evening;
  morning.sunAzimuthDegrees = 100.0f;
  morning.sunElevationDegrees = 20.0f;
  evening.sunAzimuthDegrees = 260.0f;
  evening.sunElevationDegrees = 12.0f;
  ui::Viewport3D vp(context());
  vp.setColorFormat(VK_FORMAT_R8G8B8A8_UNORM);
  vp.setTerrain(a, false, 1.0f);
  ASSERT_TRUE(drawUntil(vp, morning, [&] { return !vp.busy() && vp.frontIsExact(); }));
  const Image before = front(vp);
  ASSERT_TRUE(drawUntil(vp, evening, [&] { return !vp.busy() && vp.frontIsExact(); }));
  const Image relit = front(vp);
  ui::Viewport3D fresh(context());
  fresh.setColorFormat(VK_FORMAT_R8G8B8A8_UNORM);
  fresh.setTerrain(a, false, 1.0f);
  ASSERT_TRUE(drawUntil(fresh, evening, [&] { return !fresh.busy() && fresh.frontIsExact(); }));
  maybeSave(relit, "viewport_relit");
  EXPECT_GT(differing(before, relit, 8, false), int(kW * kH / 10));
  EXPECT_EQ(differing(relit, front(fresh), 0), 0);
}

}  // namespace
}  // namespace orogen::render::test
