// The `coast` node: a 0..1 mask of the band along the shoreline of the terrain's sea level.
//
// The shoreline is where the input crosses the sea level between two 4-neighbours; every sample's
// distance to it (metres) comes from an exact Euclidean distance transform (Felzenszwalb & Huttenlocher
// 2012: squared distances, one pass over the columns, then one over the rows; each column and row is
// independent, so the result is bit-identical for any thread count). The crossing is placed on the sample
// pair's segment by linear interpolation in the seeds, so the mask moves smoothly with the sea; the
// seed's offset along its pair adds to the distance in quadrature, so distances are exact to within one
// sample spacing.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/document.hpp"
#include "core/node_builder.hpp"
#include "core/parallel.hpp"
#include "core/nodes/all_nodes.hpp"

namespace orogen::nodes {
namespace {

constexpr double kFar = 1e30;

// Lower envelope of parabolas: d[q] = min_p (q - p)^2 + f[p], for one line of n values (f: squared
// distances, kFar where unknown). v, z: scratch of n and n + 1.
void distanceLine(const double* f, double* d, int n, int* v, double* z) {
  int k = 0;
  int first = -1;
  for (int q = 0; q < n; ++q)
    if (f[q] < kFar) {
      first = q;
      break;
    }
  if (first < 0) {
    for (int q = 0; q < n; ++q) d[q] = kFar;
    return;
  }
  v[0] = first;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  const auto cross = [&](int q, int p) {  // where the parabolas of q and p meet
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * double(q - p));
  };
  for (int q = first + 1; q < n; ++q) {
    if (!(f[q] < kFar)) continue;
    double s = cross(q, v[k]);
    while (s <= z[k]) s = cross(q, v[--k]);  // z[0] = -inf ends it
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < double(q)) ++k;
    const double dq = double(q - v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

const NodeType& coastNode() {
  static const auto type = [] {
    NodeTypeBuilder b("coast", "Coast mask", NodeCategory::Filter,
                      "A mask that is 1 on the shoreline of the terrain's sea level and falls to 0 over a band (metres)");
    const auto bandH = b.param("band", "Band", 1.0, 100000.0, 200.0, "m",
                               "Width of the band: the mask is 1 on the shoreline and 0 this far from it");
    const auto sideH = b.enumParam("side", "Side", {"both", "land", "sea"}, 0,
                                   "Which side of the shoreline the band covers (the other side is 0)");
    b.notes("mask = 1 - smoothstep(0, `band`, d) with d the distance in metres to the shoreline (where the input "
            "crosses the sea level between two neighbouring samples; a Euclidean distance transform, exact to "
            "within one sample spacing). "
            "`side` = land keeps the samples above the sea, sea those below. Needs a sea level in the terrain "
            "settings (`sea-level-m`, the editor's Terrain panel or `--sea-level`); without one the evaluation "
            "fails with a message saying so. Distances are in metres, so 513² and 2049² give the same band.");
    // The mask is 0 beyond `band` of the shoreline, and a crossing lies between two samples: a sample depends
    // on the input within band + 1 sample (the seam pass's default overlap, core/tiling.hpp).
    b.reach(Reach::Global, [=](const NodeValues& v, double spacingMetres) {
      return int(std::min(std::ceil(v[bandH] / spacingMetres), 1.0e6)) + 2;
    });
    b.usesSeaLevel();
    b.run([=](const NodeRun& r) -> Status {
      if (!r.terrain().hasSea)
        return Error::usage("the coast mask needs a sea level: set one in the terrain settings (sea-level-m, or "
                            "--sea-level on the command line)");
      const Heightmap& in = r.input();
      Heightmap& o = r.height();
      const int w = in.width(), h = in.height();
      const double spacing = in.spacingMetres();
      const double sea = r.terrain().seaLevelMetres / r.terrain().maxHeightMetres;  // normalised
      const double band = r[bandH];
      const int side = r[sideH];
      const auto at = [&](int x, int y) { return double(in.data()[std::size_t(y) * std::size_t(w) + std::size_t(x)]); };

      // Seeds: squared distance (in samples) from each sample to the shoreline crossings on its own four
      // sample-pair segments (fraction along the segment by linear interpolation); kFar elsewhere. NaN heights
      // count as land.
      std::vector<double> f(std::size_t(w) * std::size_t(h), kFar);
      r.rows().forRows(h, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y)
          for (int x = 0; x < w; ++x) {
            const double a = at(x, y) - sea;
            double best = kFar;
            const int nx[4] = {x - 1, x + 1, x, x};
            const int ny[4] = {y, y, y - 1, y + 1};
            for (int k = 0; k < 4; ++k) {
              if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
              const double b = at(nx[k], ny[k]) - sea;
              const bool wa = a < 0.0, wb = b < 0.0;  // under water (NaN: not)
              if (wa == wb) continue;
              const double t = std::isfinite(a) && std::isfinite(b) ? std::clamp(a / (a - b), 0.0, 1.0) : 0.5;
              best = std::min(best, t * t);
            }
            f[std::size_t(y) * std::size_t(w) + std::size_t(x)] = best;
          }
      });
      if (r.rows().cancelled()) return Error::cancelled();
      // Columns, then rows.
      std::vector<double> g(f.size());
      constexpr int kCols = 16;
      const int colBlocks = (w + kCols - 1) / kCols;
      r.rows().forRows(colBlocks, [&](int b0, int b1) {
        const std::size_t n = static_cast<std::size_t>(h);
        std::vector<double> line(n), res(n), z(n + 1);
        std::vector<int> v(n);
        for (int x = b0 * kCols; x < std::min(w, b1 * kCols); ++x) {
          for (int y = 0; y < h; ++y) line[std::size_t(y)] = f[std::size_t(y) * std::size_t(w) + std::size_t(x)];
          distanceLine(line.data(), res.data(), h, v.data(), z.data());
          for (int y = 0; y < h; ++y) g[std::size_t(y) * std::size_t(w) + std::size_t(x)] = res[std::size_t(y)];
        }
      });
      if (r.rows().cancelled()) return Error::cancelled();
      r.rows().forRows(h, [&](int y0, int y1) {
        const std::size_t n = static_cast<std::size_t>(w);
        std::vector<double> res(n), z(n + 1);
        std::vector<int> v(n);
        float* dst = o.data().data();
        for (int y = y0; y < y1; ++y) {
          const std::size_t row = std::size_t(y) * std::size_t(w);
          distanceLine(g.data() + row, res.data(), w, v.data(), z.data());
          for (int x = 0; x < w; ++x) {
            const double a = at(x, y) - sea;
            const bool water = a < 0.0;
            if ((side == 1 && water) || (side == 2 && !water)) {
              dst[row + std::size_t(x)] = 0.0f;
              continue;
            }
            const double d = res[std::size_t(x)] < kFar ? std::sqrt(res[std::size_t(x)]) * spacing : kFar;
            const double t = std::clamp(d / band, 0.0, 1.0);
            dst[row + std::size_t(x)] = float(1.0 - t * t * (3.0 - 2.0 * t));
          }
        }
      });
      if (r.rows().cancelled()) return Error::cancelled();
      return {};
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
