// Helpers shared by the sculpt and paint tests (sculpt_test.cpp, paint_test.cpp): documents with a stroke node,
// the tiles-versus-whole-world comparison, random strokes.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/evaluator.hpp"
#include "core/sculpt/strokes.hpp"
#include "core/tile_eval.hpp"
#include "core/tiling.hpp"

namespace orogen::sculpttest {

// fbm (id "base") feeding a `type` node (id "subject") with these strokes, the terrain; w x h on 10 km.
inline Document strokeDoc(const char* type, const std::string& strokes, int w = 97, int h = 71) {
  Document d;
  d.terrain.width = w;
  d.terrain.height = h;
  EXPECT_TRUE(d.addNode("fbm"));
  d.nodes.back().id = "base";
  auto n = d.addNode(type);
  EXPECT_TRUE(n);
  (*n)->id = "subject";
  (*n)->link(kInputKey) = PortRef{"base", {}};
  EXPECT_TRUE((*n)->params.setText("strokes", strokes));
  d.output = PortRef{"subject", {}};
  return d;
}

inline bool sameBits(const Heightmap& a, const Heightmap& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.data().data(), b.data().data(), a.sampleCount() * sizeof(float)) == 0;
}

// Evaluates each tile of a tilesX x tilesY grid and compares the height and the requested outputs with the
// whole world's, bit for bit. Returns the number of tiles that differ.
inline int tilesDiffering(const Document& doc, const std::vector<PortRef>& outputs, int tilesX, int tilesY) {
  EvalOptions opt;
  opt.threads = 2;
  opt.outputs = outputs;
  auto whole = evaluate(doc, opt);
  EXPECT_TRUE(whole) << whole.error().describe();
  auto grid = makeTileGrid(doc.terrain, tilesX, tilesY);
  auto plan = planTiling(doc, *grid);
  EXPECT_TRUE(plan) << plan.error().describe();
  if (!whole || !plan) return -1;
  int differing = 0;
  for (int j = 0; j < tilesY; ++j)
    for (int i = 0; i < tilesX; ++i) {
      auto rect = tileRect(*grid, i, j);
      auto tile = evaluateTileWindow(doc, *grid, *plan, *rect, {}, opt);
      EXPECT_TRUE(tile) << tile.error().describe();
      if (!tile) return -1;
      const auto windowOf = [&](const Heightmap& m) {
        Heightmap out(rect->width, rect->height);
        for (int y = 0; y < rect->height; ++y)
          std::memcpy(out.row(y), m.row(rect->y0 + y) + rect->x0, std::size_t(rect->width) * sizeof(float));
        return out;
      };
      bool same = sameBits(cropTo(*tile->heightmap, *rect), windowOf(*whole->heightmap));
      for (std::size_t p = 0; p < outputs.size(); ++p)
        same &= sameBits(cropTo(*tile->outputs[p], *rect), windowOf(*whole->outputs[p]));
      differing += !same;
    }
  return differing;
}

// `count` strokes of `set`'s brushes at random over a world of `size` metres, 2..`maxPoints` points each.
inline std::vector<sculpt::Stroke> randomStrokes(sculpt::StrokeSet set, int count, double size, unsigned seed,
                                                 double maxRadius = 150.0, int maxPoints = 20) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<sculpt::Brush> brushes;
  for (int b = 0; b <= int(sculpt::Brush::FillSlope); ++b)
    if (sculpt::brushAllowed(set, sculpt::Brush(b))) brushes.push_back(sculpt::Brush(b));
  std::vector<sculpt::Stroke> out;
  for (int i = 0; i < count; ++i) {
    sculpt::Stroke s;
    s.brush = brushes[std::size_t(rng() % brushes.size())];
    s.radius = 20.0 + u(rng) * (maxRadius - 20.0);
    s.falloff = u(rng);
    s.strength = s.brush == sculpt::Brush::Raise ? (u(rng) - 0.5) * 40.0 : s.brush == sculpt::Brush::Roughen ? u(rng) * 10.0 : u(rng);
    if (s.brush == sculpt::Brush::Smooth || s.brush == sculpt::Brush::Roughen) s.scale = s.radius / 4.0;
    if (s.brush == sculpt::Brush::Flatten && (i & 1)) s.height = u(rng) * 1500.0;
    if (s.brush == sculpt::Brush::Ramp) s.height = u(rng) * 1000.0, s.height2 = u(rng) * 1000.0;
    if (s.brush == sculpt::Brush::FillHeight) s.low = 200.0, s.high = 900.0;
    if (s.brush == sculpt::Brush::FillSlope) s.low = 5.0, s.high = 30.0;
    const int n = 2 + int(rng() % unsigned(maxPoints - 1));
    sculpt::StrokePoint p{u(rng) * size, u(rng) * size};
    for (int k = 0; k < n; ++k) {
      s.points.push_back(p);
      p.x += (u(rng) - 0.5) * s.radius;
      p.y += (u(rng) - 0.5) * s.radius;
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace orogen::sculpttest
