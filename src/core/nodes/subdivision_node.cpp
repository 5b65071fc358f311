#include "core/nodes/subdivision_node.hpp"

#include <algorithm>
#include <vector>

#include "core/noise/subdivision.hpp"
#include "core/nodes/fractal_node.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes {

SubdivisionParams declareSubdivisionParams(NodeTypeBuilder& b) {
  SubdivisionParams p;
  p.roughness = b.param("roughness", "Roughness", 0.0, 1.0, 0.5, "",
                        "Displacement ratio between successive levels: low = smooth, high = rugged");
  p.tileable = b.boolParam("tileable", "Tileable", false,
                           "Seamless result: opposite edges match (exact for 2^n+1 sizes; other sizes are cropped)");
  p.amplitude = b.param("amplitude", "Amplitude", 0.0, 4.0, 0.5, "× max height",
                        "Half the height swing: the map spans exactly elevation ± amplitude (1 = max height)");
  p.elevation = b.spec<float>(elevationParam(0.5));
  b.seed();
  return p;
}

Status runSubdivision(const NodeRun& r, const SubdivisionParams& p, bool diamondSquare) {
  Heightmap& out = r.height();
  RowRunner& rows = r.rows();
  noise::SubdivisionSettings s;
  s.diamondSquare = diamondSquare;
  s.roughness = r[p.roughness];
  s.tileable = r[p.tileable];
  s.seed = r.seed();
  const int w = out.width(), h = out.height();
  const int n = noise::subdivisionGridSize(w, h);
  const bool direct = n == w && n == h;
  std::vector<float> grid;
  float* g = out.row(0);
  if (!direct) {
    grid.resize(std::size_t(n) * std::size_t(n));
    g = grid.data();
  }
  if (!noise::subdivide(s, n, g, rows)) return Error::cancelled();
  // `amplitude` is the half swing the user gets: the kept samples' raw range [lo, hi] maps exactly onto
  // elevation -/+ amplitude (the old divisor, the worst-case bound, gave about a third of that).
  noise::SubdivisionRange range;
  if (!noise::subdivisionRange(g, n, w, h, rows, range)) return Error::cancelled();
  const double span = double(range.hi) - double(range.lo);
  const float mid = float(0.5 * (double(range.lo) + double(range.hi)));
  const float scale = span > 0.0 ? float(2.0 * r[p.amplitude] / span) : 0.0f;
  const float bias = r[p.elevation];
  if (!rows.forRows(h, [&](int y0, int y1) {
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
