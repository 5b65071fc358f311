#include "core/analysis/geomorphometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/analysis/channels.hpp"
#include "core/erosion/flow_routing.hpp"
#include "core/hydrology/fill.hpp"

namespace orogen::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Depressions of `original`: connected regions (8 neighbours) of cells `filled` raised, their cells and the
// deepest fill in metres (z: metres per unit).
void countDepressions(const Heightmap& original, const Heightmap& filled, double z, TerrainReport& r) {
  const int w = original.width(), hh = original.height();
  const std::size_t n = original.sampleCount();
  const auto raised = [&](std::size_t i) { return filled.data()[i] > original.data()[i]; };
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<std::size_t> queue;
  for (std::size_t s = 0; s < n; ++s) {
    if (seen[s] || !raised(s)) continue;
    ++r.depressions;
    seen[s] = 1;
    queue.assign(1, s);
    while (!queue.empty()) {
      const std::size_t i = queue.back();
      queue.pop_back();
      ++r.depressionCells;
      r.deepestDepressionMetres =
          std::max(r.deepestDepressionMetres, (double(filled.data()[i]) - double(original.data()[i])) * z);
      const int x = int(i % std::size_t(w)), y = int(i / std::size_t(w));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= hh) continue;
          const std::size_t j = std::size_t(ny) * std::size_t(w) + std::size_t(nx);
          if (seen[j] || !raised(j)) continue;
          seen[j] = 1;
          queue.push_back(j);
        }
    }
  }
  r.depressionAreaFraction = double(r.depressionCells) / double(n);
}

}  // namespace

Result<TerrainReport> analyzeTerrain(const Heightmap& map, RowRunner& rows) {
  const WorldExtent& ext = map.extent();
  if (!(ext.maxHeightMetres > 0.0) || !(ext.sizeMetres > 0.0))
    return Error("analyze: the terrain needs a size and a maximum height in metres above 0");
  TerrainReport r;
  const int w = map.width(), hh = map.height();
  const std::size_t n = map.sampleCount();
  r.width = w;
  r.height = hh;
  r.spacingMetres = map.spacingMetres();
  r.maxHeightMetres = ext.maxHeightMetres;
  const double z = ext.maxHeightMetres, dx = r.spacingMetres;
  const auto metres = [&](int x, int y) { return double(map.at(x, y)) * z; };

  // Heights.
  r.minMetres = std::numeric_limits<double>::infinity();
  r.maxMetres = -r.minMetres;
  double sum = 0.0;
  for (float v : map.data()) {
    const double m = double(v) * z;
    r.minMetres = std::min(r.minMetres, m);
    r.maxMetres = std::max(r.maxMetres, m);
    sum += m;
  }
  r.meanMetres = sum / double(n);
  r.hypsometricIntegral = r.maxMetres > r.minMetres ? (r.meanMetres - r.minMetres) / (r.maxMetres - r.minMetres) : 0.0;
  r.heightHistogram = {r.minMetres, r.maxMetres, std::vector<std::uint64_t>(kHeightBins, 0)};
  const double hRange = r.maxMetres - r.minMetres;
  for (float v : map.data()) {
    const double t = hRange > 0.0 ? (double(v) * z - r.minMetres) / hRange : 0.0;
    ++r.heightHistogram.counts[std::size_t(std::clamp(int(t * kHeightBins), 0, kHeightBins - 1))];
  }
  if (rows.cancelled()) return Error::cancelled();

  // Slopes (per-row counts, summed in row order).
  std::vector<std::vector<std::uint64_t>> rowCounts(std::size_t(hh), std::vector<std::uint64_t>(kSlopeBins, 0));
  std::vector<double> rowSlopeSum(std::size_t(hh), 0.0);
  rows.forRows(hh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const int ya = std::max(0, y - 1), yb = std::min(hh - 1, y + 1);
      for (int x = 0; x < w; ++x) {
        const int xa = std::max(0, x - 1), xb = std::min(w - 1, x + 1);
        const double gx = (metres(xb, y) - metres(xa, y)) / (double(xb - xa) * dx);
        const double gy = (metres(x, yb) - metres(x, ya)) / (double(yb - ya) * dx);
        const double deg = std::atan(std::hypot(gx, gy)) * 180.0 / kPi;
        rowSlopeSum[std::size_t(y)] += deg;
        ++rowCounts[std::size_t(y)][std::size_t(std::clamp(int(deg / (90.0 / kSlopeBins)), 0, kSlopeBins - 1))];
      }
    }
  });
  if (rows.cancelled()) return Error::cancelled();
  r.slopeHistogram = {0.0, 90.0, std::vector<std::uint64_t>(kSlopeBins, 0)};
  double slopeSum = 0.0;
  for (int y = 0; y < hh; ++y) {
    slopeSum += rowSlopeSum[std::size_t(y)];
    for (int b = 0; b < kSlopeBins; ++b) r.slopeHistogram.counts[std::size_t(b)] += rowCounts[std::size_t(y)][std::size_t(b)];
  }
  r.meanSlopeDegrees = slopeSum / double(n);

  // Depressions: what filling raises.
  // One pooled graph for the fill's routing and the filled surface's (its buffers are reused, not cleared anew).
  erosion::FlowGraphLease lease;
  erosion::FlowGraph& g = *lease;
  Heightmap filled = map;
  OROGEN_TRY(hydrology::fillDepressions(filled, false, g, rows));
  countDepressions(map, filled, z, r);

  // Channels on the routing of the filled surface.
  OROGEN_TRY(erosion::routeFlow(filled, g, rows));
  r.flatsResolved = g.pitsResolved;
  std::vector<std::uint32_t> cells;
  erosion::drainageCells(g, cells, rows);
  if (rows.cancelled()) return Error::cancelled();
  std::vector<double> metresFilled(n);
  for (std::size_t i = 0; i < n; ++i) metresFilled[i] = double(filled.data()[i]) * z;
  measureChannels(metresFilled, g, cells, dx, r);
  std::vector<std::uint8_t> channel(n);
  for (std::size_t i = 0; i < n; ++i) channel[i] = double(cells[i]) * dx * dx >= r.channelThresholdM2 ? 1 : 0;
  auto realism = measureRealism(map, g, channel, rows);
  if (!realism) return std::move(realism).error();
  r.realism = std::move(*realism);
  return r;
}

}  // namespace orogen::analysis
