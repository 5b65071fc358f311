#include "core/hydrology/rivers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/erosion/flow_routing.hpp"
#include "core/hydrology/fill.hpp"

namespace orogen::hydrology {
namespace {

constexpr float kDown = -std::numeric_limits<float>::infinity();

struct Channel {
  std::int32_t x, y;
  float bed, level;       // normalised heights
  double halfWidth, reach;  // metres: half the width, half the width + the bank
};

}  // namespace

double riverWidthMetres(const RiverParams& p, double areaKm2) {
  return std::min(p.maxWidthMetres, p.widthCoef * std::pow(areaKm2, p.widthExp));
}

double riverDepthMetres(const RiverParams& p, double areaKm2) { return p.depthCoef * std::pow(areaKm2, p.depthExp); }

Result<RiverReport> carveRivers(const RiverParams& p, Heightmap& height, RiverMaps maps, RowRunner& rows) {
  const int w = height.width(), hh = height.height();
  const std::size_t n = height.sampleCount();
  erosion::FlowGraphLease lease;
  erosion::FlowGraph& g = *lease;
  OROGEN_TRY(fillDepressions(height, true, g, rows));
  if (g.pitsResolved > 0) OROGEN_TRY(erosion::routeFlow(height, g, rows, {true, false}));  // steepest descent on F
  HugeVector<std::uint32_t> cells(n);
  erosion::drainageCells(g, std::span<std::uint32_t>(cells), rows);
  if (rows.cancelled()) return Error::cancelled();

  const double dx = height.spacingMetres(), zScale = height.extent().maxHeightMetres;
  const double cellKm2 = dx * dx * 1.0e-6;
  const auto channel = [&](std::size_t i) { return double(cells[i]) * cellKm2 >= p.thresholdKm2; };
  const HugeVector<float> filled(height.data().begin(), height.data().end());
  const float* F = filled.data();
  float* out = height.data().data();
  const std::int32_t* rcv = g.receiver.data();
  const std::int32_t* st = g.stack.data();

  // Standing water: a lake the fill levelled. A cell at most two float steps above its receiver lies on a
  // lake or flat that the fill's epsilon made drain (real ground falls far more: two steps at height 0.5 are
  // 0.24 mm at 2000 m); such cells drain through each other to the lake's outlet, so each lake is a subtree of
  // the routing: count its cells towards the outlet, then hand the count back. Lakes of lakeAreaKm2 or more
  // are standing water, where no channel is cut: a river ends at the shore and starts again at the outlet.
  // Smaller flats (the puddles of raw noise) are cut through like any ground.
  const auto still = [&](std::size_t i) {
    const std::int32_t r = rcv[i];
    return r != std::int32_t(i) && F[i] <= nextUp(nextUp(F[r]));
  };
  HugeVector<std::uint8_t> standing(n, 0);
  {
    HugeVector<std::int32_t>& lakeCells = g.scratchLabel;  // the graph's scratch: 0 between calls
    const bool counted = erosion::forEachChunk(g.chunkOrder, rows, [&](int c) {
      const std::int32_t b = g.chunkStart[std::size_t(c)], e = g.chunkStart[std::size_t(c) + 1];
      for (std::int32_t k = e - 1; k >= b; --k) {
        const std::int32_t i = st[k], r = rcv[i];
        if (!still(std::size_t(i))) continue;
        lakeCells[std::size_t(i)] += 1;
        if (still(std::size_t(r))) lakeCells[std::size_t(r)] += lakeCells[std::size_t(i)];
      }
      for (std::int32_t k = b; k < e; ++k) {
        const std::int32_t i = st[k], r = rcv[i];
        if (!still(std::size_t(i))) continue;
        if (still(std::size_t(r))) lakeCells[std::size_t(i)] = lakeCells[std::size_t(r)];
        standing[std::size_t(i)] = double(lakeCells[std::size_t(i)]) * cellKm2 >= p.lakeAreaKm2 ? 1 : 0;
      }
    });
    std::fill(lakeCells.begin(), lakeCells.end(), 0);
    if (!counted) return Error::cancelled();
  }
  const auto lake = [&](std::size_t i) { return standing[i] != 0; };
  // Base level: a channel never cuts below the water it runs into. base(c) = one float step above the lake
  // surface at a mouth, one more step a cell upstream of it (-inf on rivers that reach the map edge).
  HugeVector<float> base(n, kDown);
  bool done = erosion::forEachChunk(g.chunkOrder, rows, [&](int c) {
    const std::int32_t b = g.chunkStart[std::size_t(c)], e = g.chunkStart[std::size_t(c) + 1];
    for (std::int32_t k = b; k < e; ++k) {
      const std::int32_t i = st[k], r = rcv[i];
      if (r == i || !channel(std::size_t(i)) || lake(std::size_t(i))) continue;
      if (lake(std::size_t(r))) {
        base[std::size_t(i)] = nextUp(F[r]);
      } else if (base[std::size_t(r)] != kDown) {
        base[std::size_t(i)] = nextUp(base[std::size_t(r)]);
      }
    }
  });
  if (!done) return Error::cancelled();
  // Beds: the terrain less the depth (on standing water, the water), then strictly descending downstream and
  // never below the base level; base <= F (F strictly descends along the receivers), so bed <= F.
  HugeVector<float> bed(n, 0.0f);
  if (!rows.forRows(hh, [&](int y0, int y1) {
        for (std::size_t i = std::size_t(y0) * std::size_t(w); i < std::size_t(y1) * std::size_t(w); ++i)
          if (channel(i))
            bed[i] = lake(i) ? F[i] : float(double(F[i]) - riverDepthMetres(p, double(cells[i]) * cellKm2) / zScale);
      }))
    return Error::cancelled();
  // Downstream (each cell after all that drain into it): v(c) = max(base(c), min(v(c), just below v(d) for
  // the channel cells d draining into c)); standing water keeps its own value.
  const auto descend = [&](float* v) {
    return erosion::forEachChunk(g.chunkOrder, rows, [&](int c) {
      const std::int32_t b = g.chunkStart[std::size_t(c)], e = g.chunkStart[std::size_t(c) + 1];
      for (std::int32_t k = e - 1; k >= b; --k) {
        const std::int32_t i = st[k], r = rcv[i];
        if (!channel(std::size_t(i))) continue;
        v[i] = std::max(v[i], base[std::size_t(i)]);
        if (r != i && !lake(std::size_t(r))) v[r] = std::min(v[r], nextDown(v[i]));
      }
    });
  };
  if (!descend(bed.data())) return Error::cancelled();

  // The channel cells in row order, with the first of each row (rowStart[y]).
  RiverReport report;
  std::vector<Channel> list;
  std::vector<std::int32_t> rowStart(std::size_t(hh) + 1, 0);
  double maxReach = 0.0;
  for (int y = 0; y < hh; ++y) {
    rowStart[std::size_t(y)] = std::int32_t(list.size());
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      if (!channel(i) || lake(i)) continue;
      const double a = double(cells[i]) * cellKm2;
      const double half = 0.5 * riverWidthMetres(p, a);
      const float level = float(double(bed[i]) + p.waterFill * riverDepthMetres(p, a) / zScale);
      list.push_back({x, y, bed[i], level, half, half + p.bankMetres});
      maxReach = std::max(maxReach, half + p.bankMetres);
      report.channelLengthMetres += g.receiverDistance(std::int32_t(i)) * dx;
    }
  }
  rowStart[std::size_t(hh)] = std::int32_t(list.size());
  report.channelCells = list.size();
  if (list.empty()) return report;
  if (rows.cancelled()) return Error::cancelled();

  // Cross-sections: every row takes the minimum of the profiles of the channel cells within reach.
  const int reachRows = int(std::ceil(maxReach / dx));
  HugeVector<float> level(maps.water ? n : 0, -std::numeric_limits<float>::infinity());  // highest water level
  float* mask = maps.mask ? maps.mask->data().data() : nullptr;
  if (!rows.forRows(hh, [&](int y0, int y1) {
        const int ya = std::max(0, y0 - reachRows), yb = std::min(hh - 1, y1 - 1 + reachRows);
        for (std::int32_t id = rowStart[std::size_t(ya)]; id < rowStart[std::size_t(yb) + 1]; ++id) {
          const Channel& ch = list[std::size_t(id)];
          const double r = ch.reach / dx;
          const int ry = int(std::floor(r));
          for (int y = std::max(y0, ch.y - ry); y <= std::min(y1 - 1, ch.y + ry); ++y) {
            const int dy = y - ch.y;
            const double rem = r * r - double(dy) * double(dy);
            if (rem < 0.0) continue;
            const int rx = int(std::floor(std::sqrt(rem)));
            for (int x = std::max(0, ch.x - rx); x <= std::min(w - 1, ch.x + rx); ++x) {
              const double d = std::hypot(double(x - ch.x), double(dy)) * dx;
              double t = p.bankMetres > 0.0 ? (d - ch.halfWidth) / p.bankMetres : (d <= ch.halfWidth ? 0.0 : 1.0);
              if (t >= 1.0) continue;
              t = std::max(t, 0.0);
              const double s = t * t * (3.0 - 2.0 * t);
              const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
              if (lake(i)) continue;  // standing water is not carved
              const float prof = float(double(ch.bed) + (double(F[i]) - double(ch.bed)) * s);
              out[i] = std::min(out[i], prof);
              if (mask) mask[i] = std::max(mask[i], float(1.0 - s));
              if (maps.water && prof < ch.level) level[i] = std::max(level[i], ch.level);
            }
          }
        }
      }))
    return Error::cancelled();

  // The centre cells once more, downstream: out strictly descends along every channel.
  if (!descend(out)) return Error::cancelled();

  if (maps.water) {
    float* water = maps.water->data().data();
    if (!rows.forRows(hh, [&](int y0, int y1) {
          for (std::size_t i = std::size_t(y0) * std::size_t(w); i < std::size_t(y1) * std::size_t(w); ++i)
            water[i] = out[i] < level[i] ? level[i] : 0.0f;
        }))
      return Error::cancelled();
  }
  return report;
}

}  // namespace orogen::hydrology
