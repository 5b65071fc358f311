// Tiles (issue 17): a tile of the world evaluated on its own window must be what the whole world has there,
// as each node type's reach promises (core/tiling.hpp). Every registered type is checked at its defaults and
// at each of its modes: Local and Radius types bit for bit, Range types bit for bit given the world's range,
// and the seam pass of Global types gives neighbouring tiles identical shared edges and a world within each
// type's stated distance of the whole world's (docs/tiles.md).
#include "core/tile_eval.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/evaluator.hpp"
#include "core/image_source.hpp"
#include "core/node.hpp"
#include "core/tiling.hpp"
#include "node_variants.hpp"

namespace orogen {
namespace {

using testing::docFor;
using testing::variantsOf;

// Samples of `rect` (world coordinates) from a whole-world map.
std::vector<float> windowOf(const Heightmap& world, const TileRect& rect) {
  std::vector<float> out;
  for (int y = rect.y0; y < rect.y0 + rect.height; ++y)
    out.insert(out.end(), world.row(y) + rect.x0, world.row(y) + rect.x0 + rect.width);
  return out;
}

std::vector<float> samples(const Heightmap& m) { return {m.data().begin(), m.data().end()}; }

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Evaluates every tile of a tilesX x tilesY grid of `doc` and compares each output (height and every port of
// "subject") with the whole world's. Returns how many tiles differ; `detail` says where first.
int tilesDiffering(const Document& doc, const NodeType& type, int tilesX, int tilesY, const WorldRanges& ranges,
                   std::string* detail) {
  EvalOptions opt;
  opt.threads = 2;
  for (const PortSpec& p : type.outputs()) opt.outputs.push_back(PortRef{"subject", std::string(p.name)});
  auto whole = evaluate(doc, opt);
  auto grid = makeTileGrid(doc.terrain, tilesX, tilesY);
  EXPECT_TRUE(grid);
  auto plan = planTiling(doc, *grid);
  EXPECT_TRUE(plan);
  if (!whole) {  // a bad value: the tile gives the same error
    auto tile = evaluateTileWindow(doc, *grid, *plan, *tileRect(*grid, 0, 0), ranges, opt);
    if (!tile && tile.error().describe() == whole.error().describe()) return 0;
    *detail = "whole world: " + whole.error().describe();
    return -1;
  }
  int differing = 0;
  for (int j = 0; j < tilesY; ++j)
    for (int i = 0; i < tilesX; ++i) {
      auto rect = tileRect(*grid, i, j);
      auto tile = evaluateTileWindow(doc, *grid, *plan, *rect, ranges, opt);
      if (!tile) {
        *detail = "tile: " + tile.error().describe();
        return -1;
      }
      bool same = sameBits(samples(cropTo(*tile->heightmap, *rect)), windowOf(*whole->heightmap, *rect));
      for (std::size_t p = 0; p < whole->outputs.size(); ++p)
        same &= sameBits(samples(cropTo(*tile->outputs[p], *rect)), windowOf(*whole->outputs[p], *rect));
      if (!same && detail->empty())
        *detail = "tile " + std::to_string(i) + "," + std::to_string(j) + " differs from the whole world";
      differing += !same;
    }
  return differing;
}

TEST(TileGrid, TilesShareTheirEdgeSamples) {
  TerrainSettings t;
  t.width = 101;
  t.height = 51;
  auto g = makeTileGrid(t, 3, 2);
  ASSERT_TRUE(g);
  auto a = tileRect(*g, 0, 0), b = tileRect(*g, 1, 0), c = tileRect(*g, 2, 1);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->x0, 0);
  EXPECT_EQ(b->x0, a->x0 + a->width - 1);  // shared column
  EXPECT_EQ(c->x0 + c->width, 101);
  EXPECT_EQ(c->y0 + c->height, 51);
  EXPECT_EQ(a->height + c->height - 1, 51);
  // --tile-size: the world is N * (S - 1) + 1.
  auto s = makeTileGrid(t, 4, 4, 4097);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->worldWidth, 16385);
  auto big = makeTileGrid(t, 16, 16, 4097);
  ASSERT_TRUE(big);
  EXPECT_EQ(big->worldWidth, 65537);
}

TEST(TileGrid, BadRequestsNameWhatIsAllowed) {
  TerrainSettings t;
  t.width = t.height = 9;
  EXPECT_NE(makeTileGrid(t, 0, 1).error().message().find("at least 1,1"), std::string::npos);
  EXPECT_NE(makeTileGrid(t, 9, 1).error().message().find("at most 8,8 tiles"), std::string::npos);
  auto g = makeTileGrid(t, 2, 2);
  ASSERT_TRUE(g);
  EXPECT_NE(tileRect(*g, 2, 0).error().message().find("within 0,0 and 1,1"), std::string::npos);
  EXPECT_FALSE(makeTileGrid(t, 2, 2, 1));
  EXPECT_NE(makeTileGrid(t, 1000, 1000, 4097).error().message().find("at most"), std::string::npos);
  // 32770 samples in 2 tiles: tiles of 16385 and 16386 samples, the second past one map.
  TerrainSettings wide;
  wide.width = 32770;
  wide.height = 9;
  auto tooWide = makeTileGrid(wide, 2, 1);
  ASSERT_FALSE(tooWide);
  EXPECT_NE(tooWide.error().message().find("would exceed 16385 samples on a side"), std::string::npos);
  wide.width = 32769;  // two tiles of 16385
  EXPECT_TRUE(makeTileGrid(wide, 2, 1));
}

// The promise of every Local and Radius type: each tile is bit-identical to the whole world's window, for
// every port, at the defaults and at every mode.
TEST(TileEvaluation, LocalAndRadiusTypesMatchTheWholeWorldBitForBit) {
  // The image node reads a file: a loader that returns a pattern (at the world's size, the direct path, or
  // smaller, the resampled one).
  const ImageLoader previous = imageLoader();
  struct Restore {
    ImageLoader loader;
    ~Restore() { setImageLoader(loader); }
  } restore{previous};
  setImageLoader([](const ImageLoadRequest& r) -> Result<Heightmap> {
    const int w = r.path == "same.png" ? 97 : 40, h = r.path == "same.png" ? 71 : 33;
    Heightmap m(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) m.at(x, y) = float((x * 7 + y * 13) % 29) / 29.0f;
    return m;
  });
  int checked = 0;
  for (const NodeType* type : NodeRegistry::instance().all()) {
    if (type->reach() != Reach::Local && type->reach() != Reach::Radius) continue;
    auto variants = variantsOf(*type, 97, 71);
    if (type->reach() == Reach::Radius)  // a reach of several samples (the defaults may be under one at 97²)
      for (const char* key : {"radius", "strength"}) {
        Document d = docFor(*type, 97, 71);
        if (d.nodes.back().params.set(key, 900.0)) variants.emplace_back(std::string(key) + "=900", std::move(d));
      }
    for (auto [what, d] : variants) {
      for (const char* file : {"same.png", "small.png"}) {
        if (type->type() == "image") {
          ASSERT_TRUE(d.nodes.back().params.setText("path", file));
        } else if (file != std::string("same.png")) {
          continue;
        }
        SCOPED_TRACE(std::string(type->type()) + " with " + what + " " + file);
        std::string detail;
        EXPECT_EQ(tilesDiffering(d, *type, 3, 2, {}, &detail), 0) << detail;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 80);
}

// Range types (normalise, terrace, ...): given the world's input range, a tile is the whole world's window.
TEST(TileEvaluation, RangeTypesMatchTheWholeWorldGivenTheWorldsRange) {
  int checked = 0;
  for (const NodeType* type : NodeRegistry::instance().all()) {
    if (type->reach() != Reach::Range) continue;
    for (const auto& [what, d] : variantsOf(*type, 97, 71)) {
      SCOPED_TRACE(std::string(type->type()) + " with " + what);
      auto grid = makeTileGrid(d.terrain, 3, 2);
      ASSERT_TRUE(grid);
      auto plan = planTiling(d, *grid);
      ASSERT_TRUE(plan);
      ASSERT_EQ(plan->rangeNodes, std::vector<std::string>{"subject"});
      // The coarse pass at the world's own size is exact.
      auto ranges = worldRanges(d, *grid, *plan, 97);
      ASSERT_TRUE(ranges) << ranges.error().describe();
      ASSERT_EQ(ranges->size(), 1u);
      std::string detail;
      EXPECT_EQ(tilesDiffering(d, *type, 3, 2, *ranges, &detail), 0) << detail;
      // Without it, each tile normalises its own window: tiles differ (the test can fail).
      detail.clear();
      if (what == "defaults") {
        EXPECT_GT(tilesDiffering(d, *type, 3, 2, {}, &detail), 0);
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 4);
}

TEST(TileEvaluation, WindowsOfALargerWorldThanOneMap) {
  Document d;
  (void)d.addNode("fbm");
  d.terrain.width = d.terrain.height = 65537;  // 16 x 16 tiles of 4097
  auto grid = makeTileGrid(d.terrain, 16, 16);
  ASSERT_TRUE(grid);
  auto plan = planTiling(d, *grid);
  ASSERT_TRUE(plan);
  auto rect = tileRect(*grid, 15, 15);
  ASSERT_TRUE(rect);
  EXPECT_EQ(rect->x0, 61440);
  EXPECT_EQ(rect->width, 4097);
  // A small window far out in the world evaluates (a world past kMaxSize is fine in windows).
  EvalOptions opt;
  opt.window = {65000, 65000, 65, 33};
  auto r = evaluate(d, opt);
  ASSERT_TRUE(r) << r.error().describe();
  EXPECT_EQ(r->heightmap->width(), 65);
  EXPECT_EQ(r->heightmap->originX(), 65000);
  EXPECT_DOUBLE_EQ(r->heightmap->spacingMetres(), 10000.0 / 65536.0);
  // And its key is its own.
  auto k1 = contentKey(d, 0, 0, opt.window);
  auto k2 = contentKey(d, 0, 0, TileRect{65001, 65000, 65, 33});
  ASSERT_TRUE(k1 && k2);
  EXPECT_NE(*k1, *k2);
  EXPECT_EQ(*k1, r->contentKey);
}

// The seam pass's default overlap: a droplet's reach (lifetime + brush) for hydraulic, the value asked for
// otherwise. A node without a bound (stream power) has no default: refused, saying what was measured and how
// to opt in (issue 26 item 8), but tiled with an explicit overlap, and whole (1x1) without one.
TEST(TileGrid, DefaultOverlapFollowsTheGlobalNodesReach) {
  Document d;
  (void)d.addNode("fbm");
  (void)d.addNode("hydraulic");
  auto grid = makeTileGrid(d.terrain, 4, 4, 4097);  // 16385 samples over 10 km
  ASSERT_TRUE(grid);
  auto plan = planTiling(d, *grid);
  ASSERT_TRUE(plan);
  const double spacing = 10000.0 / 16384.0;
  EXPECT_EQ(plan->overlapSamples, int(std::ceil((300.0 + 30.0) / spacing)) + 1);
  EXPECT_EQ(plan->haloSamples, plan->overlapSamples);
  auto asked = planTiling(d, *grid, 100);
  ASSERT_TRUE(asked);
  EXPECT_EQ(asked->overlapSamples, 100);
  Document sp;
  (void)sp.addNode("fbm");
  (void)sp.addNode("stream-power");
  auto refused = planTiling(sp, *grid);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind(), Error::Kind::Usage);
  EXPECT_NE(
      refused.error().message().find("node 'stream-power' (stream-power) reaches the whole world, so its "
                                     "tiles differ from the whole world (measured: RMSE "),
      std::string::npos)
      << refused.error().message();
  EXPECT_NE(refused.error().message().find("give --overlap N (at most 4095 samples here"), std::string::npos)
      << refused.error().message();
  auto asked2 = planTiling(sp, *grid, 1024);
  ASSERT_TRUE(asked2) << asked2.error().describe();
  EXPECT_EQ(asked2->overlapSamples, 1024);
  auto one = makeTileGrid(sp.terrain, 1, 1);
  ASSERT_TRUE(one);
  EXPECT_TRUE(planTiling(sp, *one));
  // Every global type without a bounded reach is refused likewise; those with one (droplets, relaxation
  // steps, the coast's band) get it as their default.
  for (const NodeType* type : NodeRegistry::instance().all()) {
    if (type->reach() != Reach::Global || !type->untileable().empty()) continue;
    SCOPED_TRACE(std::string(type->type()));
    Document g = docFor(*type, 97, 71);
    auto small = makeTileGrid(g.terrain, 2, 2);
    ASSERT_TRUE(small);
    const bool bounded = type->reachSamples(g.nodes.back().params, 10000.0 / 96.0) > 0;
    auto p = planTiling(g, *small);
    EXPECT_EQ(bool(p), bounded);
    if (!p) {
      EXPECT_EQ(p.error().message().find("not measured"), std::string::npos) << p.error().message();
    }
    EXPECT_TRUE(planTiling(g, *small, 20));
  }
}

TEST(TileEvaluation, UntileableTypesAreRefusedByName) {
  Document d;
  (void)d.addNode("diamond-square");
  auto grid = makeTileGrid(d.terrain, 2, 2);
  ASSERT_TRUE(grid);
  auto plan = planTiling(d, *grid);
  ASSERT_FALSE(plan);
  EXPECT_NE(plan.error().message().find("cannot be tiled"), std::string::npos);
}

// A document whose terrain (the last node, a constant) reads nothing: fbm "base" feeds blur "soft" and
// diamond-square "lattice" stands alone. They run only when exported (or as a material mask).
Document sideOutputsDoc() {
  Document d;
  d.terrain.width = 97;
  d.terrain.height = 71;
  (void)d.addNode("fbm");
  d.nodes.back().id = "base";
  (void)d.addNode("blur");
  d.nodes.back().id = "soft";
  d.output = PortRef{"soft", {}};
  d.nodes.back().link(kInputKey) = PortRef{"base", {}};
  EXPECT_TRUE(d.nodes.back().params.set("radius", 900.0));
  (void)d.addNode("diamond-square");
  d.nodes.back().id = "lattice";
  d.output = PortRef{"lattice", {}};
  (void)d.addNode("constant");
  d.nodes.back().link(kInputKey) = PortRef{};
  return d;
}

// Issue 26 item 6: an exported node gets the plan the terrain would (its halo), an exported untileable
// node is refused, and so is a material layer's mask source, without being asked for.
TEST(TileEvaluation, ExportedOutputsArePlannedLikeTheTerrain) {
  const Document d = sideOutputsDoc();
  auto grid = makeTileGrid(d.terrain, 3, 2);
  ASSERT_TRUE(grid);
  const double spacing = d.terrain.sizeMetres / 96.0;
  const int blurReach = d.findNode("soft")->type->reachSamples(d.findNode("soft")->params, spacing);
  ASSERT_GT(blurReach, 4);
  auto terrainOnly = planTiling(d, *grid);
  ASSERT_TRUE(terrainOnly) << terrainOnly.error().describe();
  EXPECT_EQ(terrainOnly->haloSamples, 0);
  const std::vector<PortRef> soft{PortRef{"soft", {}}};
  auto plan = planTiling(d, *grid, 0, soft);
  ASSERT_TRUE(plan) << plan.error().describe();
  EXPECT_EQ(plan->haloSamples, blurReach);
  auto tile = tileRect(*grid, 1, 1);
  ASSERT_TRUE(tile);
  const TileRect w = tileWindow(*grid, *plan, *tile);
  EXPECT_EQ(w.x0, tile->x0 - blurReach);
  EXPECT_EQ(w.width, std::min(tile->width + 2 * blurReach, 97 - w.x0));

  // Tiled, the exported blur is the whole world's at every sample (within float rounding).
  EvalOptions opt;
  opt.threads = 2;
  opt.outputs = soft;
  auto whole = evaluate(d, opt);
  ASSERT_TRUE(whole) << whole.error().describe();
  const auto worstDifference = [&](const TilingPlan& p) {
    double worst = 0.0;
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        auto rect = tileRect(*grid, i, j);
        auto r = evaluateTileWindow(d, *grid, p, *rect, {}, opt);
        EXPECT_TRUE(r) << r.error().describe();
        if (!r) return double(INFINITY);
        const std::vector<float> got = samples(cropTo(*r->outputs[0], *rect));
        const std::vector<float> want = windowOf(*whole->outputs[0], *rect);
        for (std::size_t k = 0; k < got.size(); ++k)
          worst = std::max(worst, double(std::fabs(got[k] - want[k])));
      }
    return worst;
  };
  // (Heights are in units of the maximum height, 2000 m.)
  EXPECT_LE(worstDifference(*plan), 1e-6);
  // The terrain's plan (no halo) cuts the blur off at the tile edges: tens of metres off (what this guards).
  EXPECT_GT(worstDifference(*terrainOnly), 5e-3);

  // An exported diamond-square cannot be tiled: refused by name, as a terrain one is.
  const std::vector<PortRef> lattice{PortRef{"lattice", {}}};
  auto refused = planTiling(d, *grid, 0, lattice);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().kind(), Error::Kind::Usage);
  EXPECT_NE(refused.error().message().find("node 'lattice' (diamond-square) cannot be tiled"),
            std::string::npos)
      << refused.error().message();
  auto unknown = planTiling(d, *grid, 0, std::vector<PortRef>{PortRef{"nothing", {}}});
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message().find("no node 'nothing'"), std::string::npos);

  // A material layer's mask is planned without being asked for: its blur's halo (+1 for the slopes), and a
  // diamond-square mask is refused.
  Document masked = d;
  MaterialLayer layer;
  layer.name = "moss";
  layer.mask = PortRef{"soft", {}};
  masked.materials.push_back(layer);
  auto maskPlan = planTiling(masked, *grid);
  ASSERT_TRUE(maskPlan) << maskPlan.error().describe();
  EXPECT_EQ(maskPlan->haloSamples, blurReach + 1);
  masked.materials.back().mask = PortRef{"lattice", {}};
  EXPECT_FALSE(planTiling(masked, *grid));
}

// How close a tiled output is to the whole world's: over every sample of every tile.
struct Closeness {
  double rmse = 0.0, worst = 0.0;  // as fractions of the whole world's range of that output
};
Closeness closeness(const std::vector<Heightmap>& tiles, const Heightmap& whole) {
  const auto [lo, hi] = std::minmax_element(whole.data().begin(), whole.data().end());
  const double range = std::max(double(*hi - *lo), 1e-9);
  double sq = 0.0, worst = 0.0;
  std::size_t n = 0;
  for (const Heightmap& t : tiles)
    for (int y = 0; y < t.height(); ++y)
      for (int x = 0; x < t.width(); ++x) {
        const double d = double(t.at(x, y)) - double(whole.at(t.originX() + x, t.originY() + y));
        sq += d * d;
        worst = std::max(worst, std::fabs(d));
        ++n;
      }
  return {std::sqrt(sq / double(std::max<std::size_t>(n, 1))) / range, worst / range};
}

// A global type's document for the closeness test: docFor() at 97x71 over 10 km, with what the type needs to
// do something there (a sea for coast, strokes for lsystem, points for path).
Document globalDoc(const NodeType& type) {
  Document d = docFor(type, 97, 71);
  ParamSet& p = d.nodes.back().params;
  if (type.type() == "coast") {
    d.terrain.hasSea = true;
    d.terrain.seaLevelMetres = 600.0;
  } else if (type.type() == "lsystem") {
    EXPECT_TRUE(p.setText("axiom", "X"));
    EXPECT_TRUE(p.setText("rules", "X=F[+X]F[-X]+X"));
    EXPECT_TRUE(p.set("step", 900.0));
    EXPECT_TRUE(p.set("width", 200.0));
    EXPECT_TRUE(p.set("falloff", 300.0));
    EXPECT_TRUE(p.set("start_y", 9500.0));
    EXPECT_TRUE(p.set("depth", -150.0));
  } else if (type.type() == "path") {
    EXPECT_TRUE(p.setText("points", "800 900, 4000 6000, 9200 3500"));
    EXPECT_TRUE(p.set("width", 150.0));
    EXPECT_TRUE(p.set("bank", 300.0));
  }
  return d;
}

// What one global type's tiles give against the whole world: the height of the seam pass's world (pass 1's
// overlapping windows blended, as orogen plan runs it) and each port of a tile's own pass-1 window (what a
// single-pass tile exports).
struct GlobalTiles {
  Closeness height;
  std::vector<Closeness> ports;
  bool edgesEqual = true;
  std::string error;  // an evaluation failed
};
GlobalTiles tileGlobal(const Document& d, int tilesX, int tilesY, int overlap) {
  GlobalTiles out;
  const NodeType& type = *d.nodes.back().type;
  EvalOptions opt;
  opt.threads = 2;
  for (const PortSpec& p : type.outputs())
    if (p.name != std::string_view(kHeightPort))
      opt.outputs.push_back(PortRef{"subject", std::string(p.name)});
  auto whole = evaluate(d, opt);
  if (!whole) {
    out.error = "whole world: " + whole.error().describe();
    return out;
  }
  auto grid = makeTileGrid(d.terrain, tilesX, tilesY);
  auto plan = planTiling(d, *grid, overlap);
  if (!plan) {
    out.error = "plan: " + plan.error().describe();
    return out;
  }
  std::vector<Heightmap> windows;
  std::vector<TileRect> tiles;
  std::vector<std::vector<Heightmap>> ports(opt.outputs.size());
  for (int j = 0; j < tilesY; ++j)
    for (int i = 0; i < tilesX; ++i) {
      const TileRect rect = *tileRect(*grid, i, j);
      auto r = evaluateTileWindow(d, *grid, *plan, rect, {}, opt);
      if (!r) {
        out.error = "tile: " + r.error().describe();
        return out;
      }
      tiles.push_back(rect);
      windows.push_back(*r->heightmap);
      for (std::size_t k = 0; k < ports.size(); ++k) ports[k].push_back(cropTo(*r->outputs[k], rect));
    }
  std::vector<OverlapWindow> sources;
  for (std::size_t k = 0; k < windows.size(); ++k) {
    const Heightmap& w = windows[k];
    sources.push_back({tiles[k], TileRect{w.originX(), w.originY(), w.width(), w.height()},
                       [&w](int y, int x, int count, float* dst) -> Status {
                         std::memcpy(dst, w.row(y - w.originY()) + (x - w.originX()), std::size_t(count) * 4);
                         return {};
                       }});
  }
  std::vector<Heightmap> finals;
  for (const TileRect& t : tiles) {
    WorldExtent e = windows[0].extent();
    e.originX = t.x0;
    e.originY = t.y0;
    auto f = blendSeams(t, plan->overlapSamples, sources, e);
    if (!f) {
      out.error = "seam pass: " + f.error().describe();
      return out;
    }
    finals.push_back(std::move(*f));
  }
  // Shared columns (tile i, i+1) and rows (tile j, j+1) are identical.
  for (int j = 0; j < tilesY; ++j)
    for (int i = 0; i < tilesX; ++i) {
      const Heightmap& a = finals[std::size_t(j * tilesX + i)];
      if (i + 1 < tilesX) {
        const Heightmap& b = finals[std::size_t(j * tilesX + i + 1)];
        for (int y = 0; y < a.height(); ++y) out.edgesEqual &= a.at(a.width() - 1, y) == b.at(0, y);
      }
      if (j + 1 < tilesY) {
        const Heightmap& b = finals[std::size_t((j + 1) * tilesX + i)];
        for (int x = 0; x < a.width(); ++x) out.edgesEqual &= a.at(x, a.height() - 1) == b.at(x, 0);
      }
    }
  out.height = closeness(finals, *whole->heightmap);
  for (std::size_t k = 0; k < ports.size(); ++k) out.ports.push_back(closeness(ports[k], *whole->outputs[k]));
  return out;
}

// Global types (erosion, hydrology): pass 1 evaluates overlapping windows, the seam pass blends them. The
// tiles' shared edges are identical, and the world they make is close to the whole world's: within the
// figure docs/tiles.md states for the type (RMSE as a fraction of the output's range: the seam pass's height,
// and the worst port of a tile's own window). Every tileable global type is checked (one missing from the
// table fails), and each bound is below what the node itself changes in the world, so tiles that skipped the
// node (or most of its work) fail; a node that passes its height through unchanged must give it exactly.
TEST(TileEvaluation, GlobalTypesCloseToTheWholeWorld) {
  struct Bound {
    std::string_view type;
    double heightRmse, portRmse;  // fractions of the whole world's range
  };
  // 97x71 over 10 km, 3x2 tiles, overlap 31 (the most tiles of 33 samples allow); measured x ~1.3.
  constexpr std::array<Bound, 9> kBounds{{
      {"hydraulic", 0.0045, 0.040},
      {"thermal", 0.00005, 0.0065},
      {"stream-power", 0.085, 0.21},
      {"coast", 0.00001, 0.0},
      {"lsystem", 0.060, 0.0},
      {"path", 0.018, 0.29},
      {"fill", 0.012, 0.037},
      {"flow", 0.0, 0.016},
      {"rivers", 0.012, 0.016},
  }};
  int checked = 0;
  for (const NodeType* type : NodeRegistry::instance().all()) {
    if (type->reach() != Reach::Global || !type->untileable().empty()) continue;
    SCOPED_TRACE(std::string(type->type()));
    const auto bound =
        std::find_if(kBounds.begin(), kBounds.end(), [&](const Bound& b) { return b.type == type->type(); });
    ASSERT_NE(bound, kBounds.end()) << "no closeness bound for global type " << type->type()
                                    << " (docs/tiles.md)";
    const Document d = globalDoc(*type);
    const GlobalTiles t = tileGlobal(d, 3, 2, 31);
    ++checked;
    if (!t.error.empty()) {
      ADD_FAILURE() << t.error;
      continue;
    }
    EXPECT_TRUE(t.edgesEqual) << "the seam pass gives neighbouring tiles different shared edges";
    // What the node does to the world: its output against its input, both whole.
    Document without = d;
    without.nodes.back().enabled = false;
    auto before = evaluate(without), after = evaluate(d);
    ASSERT_TRUE(before && after);
    const Closeness effect = closeness({*before->heightmap}, *after->heightmap);
    std::printf("%-13s height rmse %.6f max %.6f (node's effect %.6f)", std::string(type->type()).c_str(),
                t.height.rmse, t.height.worst, effect.rmse);
    double worstPort = 0.0;
    for (const Closeness& c : t.ports) worstPort = std::max(worstPort, c.rmse);
    std::printf(", worst port rmse %.6f\n", worstPort);
    if (effect.rmse == 0.0) {
      EXPECT_EQ(t.height.worst, 0.0) << "a pass-through height must tile exactly";
    } else {
      EXPECT_LT(bound->heightRmse, effect.rmse) << "the bound could not see the node skipped";
    }
    EXPECT_LE(t.height.rmse, bound->heightRmse);
    EXPECT_LE(worstPort, bound->portRmse);
  }
  EXPECT_EQ(checked, int(kBounds.size()));
}

}  // namespace
}  // namespace orogen
