#include "core/nodes/subdivision_node.hpp"

#include <algorithm>
#include <vector>

#include "core/noise/subdivision.hpp"
#include "core/nodes/fractal_node.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes {

std::vector<ParamSpec> subdivisionParams() {
  return {
      floatParam("roughness", "Roughness", 0.0, 1.0, 0.5, "",
                 "Displacement ratio between successive levels: low = smooth, high = rugged"),
      boolParam("tileable", "Tileable", false,
                "Seamless result: opposite edges match (exact for 2^n+1 sizes; other sizes are cropped)"),
      amplitudeParam(0.5),
      elevationParam(0.5),
      seedParam(),
  };
}

Status runSubdivision(const NodeRunContext& ctx, bool diamondSquare, Heightmap& out) {
  noise::SubdivisionSettings s;
  s.diamondSquare = diamondSquare;
  s.roughness = ctx.params.get("roughness");
  s.tileable = ctx.params.getBool("tileable");
  s.seed = ctx.seed;
  const int w = out.width(), h = out.height();
  const int n = noise::subdivisionGridSize(w, h);
  const bool direct = n == w && n == h;
  std::vector<float> grid;
  float* g = out.row(0);
  if (!direct) {
    grid.resize(std::size_t(n) * std::size_t(n));
    g = grid.data();
  }
  if (!noise::subdivide(s, n, g, ctx.rows)) return Error::cancelled();
  const float scale = float(ctx.params.get("amplitude") / noise::subdivisionBound(s.roughness));
  const float bias = ctx.params.getFloat("elevation");
  if (!ctx.rows.forRows(h, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* src = g + std::size_t(y) * std::size_t(n);
          float* dst = out.row(y);
          for (int x = 0; x < w; ++x) dst[x] = bias + src[x] * scale;
        }
      }))
    return Error::cancelled();
  return {};
}

}  // namespace orogen::nodes
