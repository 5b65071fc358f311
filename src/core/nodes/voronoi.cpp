// Voronoi tessellation: a set number of cell sites scattered over the terrain with a minimum spacing
// (dart throwing in world metres), each sample taking its nearest site's random height (plateaus) or a
// cone from the site (1) down to the cell border (0).
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "core/hash.hpp"
#include "core/nodes/fractal_node.hpp"
#include "core/nodes/toolbox_noise.hpp"
#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {
namespace toolbox {

std::vector<VoronoiSite> voronoiSites(double sizeX, double sizeZ, int cells, double minRadius, std::uint64_t seed) {
  std::vector<VoronoiSite> sites;
  sites.reserve(std::size_t(cells));
  const double minDist2 = 4.0 * minRadius * minRadius;
  // Background grid for the spacing test: cell side <= 2 * minRadius, so a conflict is within 2 cells.
  const double g = std::max(2.0 * minRadius, std::sqrt(sizeX * sizeZ / std::max(cells, 1)) * 0.5);
  const int gw = std::max(1, int(std::ceil(sizeX / g))), gh = std::max(1, int(std::ceil(sizeZ / g)));
  std::vector<std::vector<int>> grid(std::size_t(gw) * std::size_t(gh));
  const int reach = int(std::ceil(2.0 * minRadius / g));
  std::uint64_t state = seed;
  const auto next = [&] {
    state = mix64(state);
    return double(state >> 11) * (1.0 / 9007199254740992.0);
  };
  const long maxTries = 40L * cells + 100;
  for (long t = 0; t < maxTries && int(sites.size()) < cells; ++t) {
    const double x = next() * sizeX, z = next() * sizeZ;
    const float h = float(next());
    const int gx = std::min(int(x / g), gw - 1), gz = std::min(int(z / g), gh - 1);
    bool ok = true;
    for (int j = std::max(0, gz - reach); ok && j <= std::min(gh - 1, gz + reach); ++j)
      for (int i = std::max(0, gx - reach); ok && i <= std::min(gw - 1, gx + reach); ++i)
        for (int s : grid[std::size_t(j) * std::size_t(gw) + std::size_t(i)]) {
          const double dx = sites[std::size_t(s)].x - x, dz = sites[std::size_t(s)].z - z;
          if (dx * dx + dz * dz < minDist2) {
            ok = false;
            break;
          }
        }
    if (!ok) continue;
    grid[std::size_t(gz) * std::size_t(gw) + std::size_t(gx)].push_back(int(sites.size()));
    sites.push_back({x, z, h});
  }
  return sites;
}

}  // namespace toolbox

namespace {

struct VoronoiParams {
  ParamHandle<int> mode, cells;
  ParamHandle<double> minRadius;
  ParamHandle<float> amplitude, elevation;
};

Status runVoronoi(const NodeRun& r, const VoronoiParams& p) {
  Heightmap& out = r.height();
  const int W = r.width(), H = r.rowCount();
  // Sites over the whole world and positions in world metres: a tile computes the world's samples.
  const double sp = r.spacing(), sizeX = out.extent().sizeMetres, sizeZ = out.worldDepthMetres();
  const int ox = r.worldX(0), oy = r.worldY(0);
  const bool cones = r[p.mode] == 1;
  const auto sites = toolbox::voronoiSites(sizeX, sizeZ, r[p.cells], r[p.minRadius], r.seed());
  const float amp = r[p.amplitude], elev = r[p.elevation];
  // Bucket grid of about one site per bucket. Each bucket gets the list of sites that can be the nearest
  // or second-nearest for some point inside it: F2 anywhere in the bucket is at most F2 at a corner plus
  // the bucket's diagonal, so every site farther than that from the bucket is skipped. Exact.
  const double b = std::sqrt(sizeX * sizeZ / double(sites.size()));
  const int bw = std::max(1, int(std::ceil(sizeX / b))), bh = std::max(1, int(std::ceil(sizeZ / b)));
  std::vector<std::vector<int>> buckets(std::size_t(bw) * std::size_t(bh));
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const int gx = std::clamp(int(sites[i].x / b), 0, bw - 1), gz = std::clamp(int(sites[i].z / b), 0, bh - 1);
    buckets[std::size_t(gz) * std::size_t(bw) + std::size_t(gx)].push_back(int(i));
  }
  const int maxRing = std::max(bw, bh);
  // Exact second-nearest squared distance at a point: rings of buckets outwards until no closer site exists.
  const auto secondNearest2 = [&](double px, double pz) {
    const int cx = std::clamp(int(px / b), 0, bw - 1), cz = std::clamp(int(pz / b), 0, bh - 1);
    double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
    for (int r = 0; r <= maxRing; ++r) {
      for (int j = cz - r; j <= cz + r; ++j) {
        if (j < 0 || j >= bh) continue;
        const bool edgeRow = (j == cz - r || j == cz + r);
        for (int i = cx - r; i <= cx + r; i += (edgeRow || r == 0 ? 1 : 2 * r)) {
          if (i < 0 || i >= bw) continue;
          for (int s : buckets[std::size_t(j) * std::size_t(bw) + std::size_t(i)]) {
            const double dx = sites[std::size_t(s)].x - px, dz = sites[std::size_t(s)].z - pz;
            const double d = dx * dx + dz * dz;
            if (d < d1) {
              d2 = d1;
              d1 = d;
            } else if (d < d2) {
              d2 = d;
            }
          }
        }
      }
      const double reach = double(r) * b;  // buckets of ring r+1 are at least this far away
      if (d2 <= reach * reach) break;
    }
    return d2;
  };
  // Candidate lists on a finer grid (up to 4x4 per bucket, at most ~1M cells): a small diagonal keeps the
  // bound tight, so a sample tests only a handful of sites.
  const int fine = std::clamp(int(std::sqrt(1048576.0 / double(bw * bh))), 1, 4);
  const double c = b / fine;
  const int cw = bw * fine, ch = bh * fine;
  std::vector<std::vector<int>> candidates(std::size_t(cw) * std::size_t(ch));
  OROGEN_TRY(toolbox::forRows(r, ch, [&](int j0, int j1) {
    for (int j = j0; j < j1; ++j)
      for (int i = 0; i < cw; ++i) {
        const double x0 = i * c, z0 = j * c, x1 = x0 + c, z1 = z0 + c;
        double f2 = std::numeric_limits<double>::infinity();
        for (const auto& [px, pz] : {std::pair{x0, z0}, std::pair{x1, z0}, std::pair{x0, z1}, std::pair{x1, z1}})
          f2 = std::min(f2, secondNearest2(px, pz));
        const double bound = std::sqrt(f2) + c * std::sqrt(2.0);
        auto& list = candidates[std::size_t(j) * std::size_t(cw) + std::size_t(i)];
        const int bi = i / fine, bj = j / fine;
        const int reachB = std::isfinite(bound) ? int(std::ceil(bound / b)) + 1 : maxRing;
        for (int jj = std::max(0, bj - reachB); jj <= std::min(bh - 1, bj + reachB); ++jj)
          for (int ii = std::max(0, bi - reachB); ii <= std::min(bw - 1, bi + reachB); ++ii)
            for (int s : buckets[std::size_t(jj) * std::size_t(bw) + std::size_t(ii)]) {
              const double dx = std::max({x0 - sites[std::size_t(s)].x, 0.0, sites[std::size_t(s)].x - x1});
              const double dz = std::max({z0 - sites[std::size_t(s)].z, 0.0, sites[std::size_t(s)].z - z1});
              if (dx * dx + dz * dz <= bound * bound) list.push_back(s);
            }
        std::sort(list.begin(), list.end());
      }
  }));
  return toolbox::forRows(r, H, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      const double pz = double(oy + y) * sp;
      const int cz = std::clamp(int(pz / c), 0, ch - 1);
      for (int x = 0; x < W; ++x) {
        const double px = double(ox + x) * sp;
        const int cx = std::clamp(int(px / c), 0, cw - 1);
        double d1 = std::numeric_limits<double>::infinity(), d2 = d1;
        int best = 0;
        for (int s : candidates[std::size_t(cz) * std::size_t(cw) + std::size_t(cx)]) {
          const double dx = sites[std::size_t(s)].x - px, dz = sites[std::size_t(s)].z - pz;
          const double d = dx * dx + dz * dz;
          if (d < d1) {
            d2 = d1;
            d1 = d;
            best = s;
          } else if (d < d2) {
            d2 = d;
          }
        }
        float v;
        if (cones) {
          const double f1 = std::sqrt(d1), f2 = std::isfinite(d2) ? std::sqrt(d2) : f1 + b;
          v = float(1.0 - 2.0 * f1 / std::max(f1 + f2, 1e-12));
        } else {
          v = sites[std::size_t(best)].height;
        }
        o[x] = elev + amp * v;
      }
    }
  });
}

}  // namespace

const NodeType& voronoiNode() {
  static const auto type = [] {
    NodeTypeBuilder b("voronoi", "Voronoi cells", NodeCategory::Generator,
                      "Scattered cells, each a flat plateau of random height or a cone");
    VoronoiParams p;
    p.mode = b.enumParam("mode", "Mode", {"plateaus", "cones"}, 0,
                         "plateaus: each cell one random height; cones: 1 at the cell's site falling to 0 at its border");
    p.cells = b.intParam("cells", "Cells", 1, 100000, 64, "Number of cells over the whole terrain");
    p.minRadius = b.param("min_radius", "Minimum cell radius", 0.0, 100000.0, 200.0, "m",
                          "Sites are at least twice this far apart, so every cell contains a disc of this radius");
    p.amplitude = b.spec<float>(amplitudeParam(1.0));
    p.elevation = b.spec<float>(elevationParam(0.0));
    b.seed();
    b.notes("Sites are placed by dart throwing over the terrain's world extent (seeded, at most 40 tries per cell): "
            "if `min_radius` is too large for `cells` to fit, fewer cells are made. Because the sites are in "
            "metres, the same document at any resolution has the same cells. Cones: 1 - 2·F1/(F1 + F2), exactly 0 "
            "on the borders between cells. Output = `elevation` + `amplitude` × value.");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) { return runVoronoi(r, p); });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
