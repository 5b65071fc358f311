#include "core/hydrology/flow.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/erosion/flow_routing.hpp"
#include "core/hydrology/fill.hpp"

namespace orogen::hydrology {
namespace {

constexpr double kInvSqrt2 = 0.70710678118654752440;

}  // namespace

Status mfdCells(const Heightmap& surface, double exponent, HugeVector<double>& area, RowRunner& rows) {
  const int w = surface.width(), hh = surface.height();
  const std::size_t n = surface.sampleCount();
  const float* h = surface.data().data();
  const std::int32_t off[8] = {-w, w, -1, 1, -w - 1, -w + 1, w - 1, w + 1};
  constexpr int kDx[8] = {0, 0, -1, 1, -1, 1, -1, 1};
  constexpr int kDy[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
  const auto interior = [&](int x, int y) { return x > 0 && y > 0 && x < w - 1 && y < hh - 1; };
  // In-degree: the interior neighbours strictly higher than the cell (each sends it a share).
  HugeVector<std::uint8_t> indeg(n);
  if (!rows.forRows(hh, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y)
          for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
            unsigned d = 0;
            for (int k = 0; k < 8; ++k) {
              const int nx = x + kDx[k], ny = y + kDy[k];
              if (!interior(nx, ny)) continue;
              d += h[std::ptrdiff_t(i) + off[k]] > h[i] ? 1u : 0u;
            }
            indeg[i] = std::uint8_t(d);
          }
      }))
    return Error::cancelled();
  // Kahn's algorithm with a FIFO queue seeded in row order: a cell passes its flow on once every cell above
  // it has. Serial: one fixed order of the floating-point sums. (A parallel layered variant, each cell pulling
  // from its senders, measured slower: twice the pow() calls and atomic counts for the same cache misses.)
  HugeVector<std::int32_t> queue;
  queue.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (indeg[i] == 0) queue.push_back(std::int32_t(i));
  area.assign(n, 1.0);
  const bool linear = exponent == 1.0;
  double share[8];
  for (std::size_t head = 0; head < queue.size(); ++head) {
    if ((head & 0xFFFFF) == 0xFFFFF && rows.cancelled()) return Error::cancelled();
    const std::int32_t c = queue[head];
    const int x = c % w, y = c / w;
    if (!interior(x, y)) continue;  // an outlet
    const double hc = double(h[c]);
    double sum = 0.0;
    for (int k = 0; k < 8; ++k) {
      const double drop = hc - double(h[c + off[k]]);
      double s = 0.0;
      if (drop > 0.0) {
        s = k < 4 ? drop : drop * kInvSqrt2;
        if (!linear) s = std::pow(s, exponent);
      }
      share[k] = s;
      sum += s;
    }
    if (!(sum > 0.0)) continue;  // a sink
    const double per = area[std::size_t(c)] / sum;
    for (int k = 0; k < 8; ++k) {
      if (!(share[k] > 0.0)) continue;
      const std::int32_t m = c + off[k];
      area[std::size_t(m)] += per * share[k];
      if (--indeg[std::size_t(m)] == 0) queue.push_back(m);
    }
  }
  return {};
}

Status drainageCells(const Heightmap& height, const FlowParams& params, HugeVector<double>& cells, RowRunner& rows) {
  if (params.method == FlowMethod::Mfd) {
    if (!params.depressions) return mfdCells(height, params.exponent, cells, rows);
    Heightmap filled = height;
    OROGEN_TRY(fillDepressions(filled, true, rows));
    return mfdCells(filled, params.exponent, cells, rows);
  }
  erosion::FlowGraphLease g;
  OROGEN_TRY(erosion::routeFlow(height, *g, rows, {params.depressions, false}));
  cells.resize(g->size());
  erosion::drainageCells(*g, std::span<double>(cells), rows);
  if (rows.cancelled()) return Error::cancelled();
  return {};
}

void flowMap(std::span<const double> cells, Heightmap& out, RowRunner& rows) {
  const int w = out.width();
  const double inv = 1.0 / std::log(double(out.sampleCount()));
  float* o = out.data().data();
  rows.forRows(out.height(), [&](int y0, int y1) {
    for (std::size_t i = std::size_t(y0) * std::size_t(w); i < std::size_t(y1) * std::size_t(w); ++i)
      o[i] = float(std::clamp(std::log(cells[i]) * inv, 0.0, 1.0));
  });
}

void wetnessMap(const Heightmap& height, std::span<const double> cells, Heightmap& out, RowRunner& rows) {
  const int w = height.width(), hh = height.height();
  const double dx = height.spacingMetres(), z = height.extent().maxHeightMetres;
  float* o = out.data().data();
  rows.forRows(hh, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const int ya = std::max(0, y - 1), yb = std::min(hh - 1, y + 1);
      for (int x = 0; x < w; ++x) {
        const int xa = std::max(0, x - 1), xb = std::min(w - 1, x + 1);
        const double gx = (double(height.at(xb, y)) - double(height.at(xa, y))) * z / (double(xb - xa) * dx);
        const double gy = (double(height.at(x, yb)) - double(height.at(x, ya))) * z / (double(yb - ya) * dx);
        const double tanBeta = std::max(std::hypot(gx, gy), kWetnessMinSlope);
        const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
        const double twi = std::log(cells[i] * dx / tanBeta);
        o[i] = float(std::clamp(twi / kWetnessRange, 0.0, 1.0));
      }
    }
  });
}

}  // namespace orogen::hydrology
