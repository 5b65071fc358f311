#include "core/analysis/geomorphometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/erosion/flow_routing.hpp"

namespace orogen::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Least squares of y on x over log-binned data: x is binned in steps of 0.1 (decades when x = log10),
// y averaged per bin; bins with fewer than kMinBinCells cells are dropped.
LogFit binnedFit(const std::vector<double>& x, const std::vector<double>& y) {
  LogFit f;
  f.exponent = std::numeric_limits<double>::quiet_NaN();
  if (x.empty()) return f;
  const double x0 = *std::min_element(x.begin(), x.end());
  const double x1 = *std::max_element(x.begin(), x.end());
  const int nb = std::max(1, int(std::floor((x1 - x0) / 0.1)) + 1);
  std::vector<double> sx(std::size_t(nb), 0.0), sy(std::size_t(nb), 0.0);
  std::vector<std::uint64_t> cnt(std::size_t(nb), 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t b = std::size_t(std::min(nb - 1, int((x[i] - x0) / 0.1)));
    sx[b] += x[i];
    sy[b] += y[i];
    ++cnt[b];
  }
  std::vector<double> bx, by;
  for (int b = 0; b < nb; ++b)
    if (cnt[std::size_t(b)] >= std::uint64_t(kMinBinCells)) {
      bx.push_back(sx[std::size_t(b)] / double(cnt[std::size_t(b)]));
      by.push_back(sy[std::size_t(b)] / double(cnt[std::size_t(b)]));
      f.cells += cnt[std::size_t(b)];
    }
  f.bins = int(bx.size());
  if (bx.size() < 3) return f;
  const double n = double(bx.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < bx.size(); ++i) {
    mx += bx[i];
    my += by[i];
  }
  mx /= n;
  my /= n;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < bx.size(); ++i) {
    sxx += (bx[i] - mx) * (bx[i] - mx);
    sxy += (bx[i] - mx) * (by[i] - my);
    syy += (by[i] - my) * (by[i] - my);
  }
  if (sxx <= 0.0) return f;
  f.exponent = sxy / sxx;
  f.r2 = syy > 0.0 ? (sxy * sxy) / (sxx * syy) : 1.0;
  return f;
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

  // Pits on the raw surface.
  r.pits = erosion::countPits(map);
  const double interior = double(std::max(0, w - 2)) * double(std::max(0, hh - 2));
  r.pitFraction = interior > 0.0 ? double(r.pits) / interior : 0.0;

  // Flow with depressions handled.
  erosion::FlowGraph g;
  OROGEN_TRY(erosion::routeFlow(map, g, rows));
  r.depressionsResolved = g.pitsResolved;
  std::vector<std::uint32_t> cells;
  erosion::drainageCells(g, cells, rows);
  const double cellArea = dx * dx;
  r.channelThresholdM2 = std::max(1.0e5, 25.0 * cellArea);
  // Longest upstream flow path to each cell (metres), in reverse stack order.
  std::vector<double> longest(n, 0.0);
  for (std::size_t k = n; k-- > 0;) {
    const std::int32_t i = g.stack[k];
    const std::int32_t rc = g.receiver[std::size_t(i)];
    if (rc == i) continue;
    const double l = longest[std::size_t(i)] + g.receiverDistance(i) * dx;
    if (l > longest[std::size_t(rc)]) longest[std::size_t(rc)] = l;
  }
  if (rows.cancelled()) return Error::cancelled();
  std::vector<double> la, ls, ll;
  double channelLength = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = double(cells[i]) * cellArea;
    if (a < r.channelThresholdM2) continue;
    ++r.channelCells;
    const std::int32_t rc = g.receiver[i];
    if (rc == std::int32_t(i)) continue;  // an outlet: no length beyond the map
    const double len = g.receiverDistance(std::int32_t(i)) * dx;
    channelLength += len;
    const double drop = (double(map.data()[i]) - double(map.data()[std::size_t(rc)])) * z;
    const double la10 = std::log10(a);
    if (drop > 0.0) {
      la.push_back(la10);
      ls.push_back(std::log10(drop / len));
    }
    if (longest[i] > 0.0) ll.push_back(std::log10(longest[i]));
    else ll.push_back(std::numeric_limits<double>::quiet_NaN());
  }
  const double mapAreaKm2 = double(w - 1) * double(hh - 1) * cellArea * 1e-6;
  r.drainageDensityPerKm = mapAreaKm2 > 0.0 ? channelLength * 1e-3 / mapAreaKm2 : 0.0;
  r.concavity = binnedFit(la, ls);
  r.concavity.exponent = -r.concavity.exponent;
  // Hack: every channel cell (not outlets) with a path upstream.
  std::vector<double> ha, hl;
  {
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double a = double(cells[i]) * cellArea;
      if (a < r.channelThresholdM2 || g.receiver[i] == std::int32_t(i)) continue;
      if (!std::isnan(ll[k])) {
        ha.push_back(std::log10(a));
        hl.push_back(ll[k]);
      }
      ++k;
    }
  }
  r.hack = binnedFit(ha, hl);
  return r;
}

}  // namespace orogen::analysis
