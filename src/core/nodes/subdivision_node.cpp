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
      floatParam("amplitude", "Amplitude", 0.0, 4.0, 0.5, "× max height",
                 "Half the height swing: the map spans exactly elevation ± amplitude (1 = max height)"),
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
  // `amplitude` is the half swing the user gets: the kept samples' raw range [lo, hi] maps exactly onto
  // elevation -/+ amplitude (the old divisor, the worst-case bound, gave about a third of that).
  noise::SubdivisionRange range;
  if (!noise::subdivisionRange(g, n, w, h, ctx.rows, range)) return Error::cancelled();
  const double span = double(range.hi) - double(range.lo);
  const float mid = float(0.5 * (double(range.lo) + double(range.hi)));
  const float scale = span > 0.0 ? float(2.0 * ctx.params.get("amplitude") / span) : 0.0f;
  const float bias = ctx.params.getFloat("elevation");
  if (!ctx.rows.forRows(h, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* src = g + std::size_t(y) * std::size_t(n);
          float* dst = out.row(y);
          for (int x = 0; x < w; ++x) dst[x] = bias + (src[x] - mid) * scale;
        }
      }))
    return Error::cancelled();
  return {};
}

}  // namespace orogen::nodes
