#include "core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/parallel.hpp"

namespace orogen {
namespace {

struct RowSums {
  float min, max;
  double sum, sumSq;
};

// Eight independent accumulators in a fixed order: fast (no single dependency chain) and deterministic.
RowSums rowSums(const float* r, int w) {
  constexpr int kLanes = 8;
  float mn[kLanes], mx[kLanes];
  double sm[kLanes] = {}, sq[kLanes] = {};
  for (int j = 0; j < kLanes; ++j) {
    mn[j] = std::numeric_limits<float>::infinity();
    mx[j] = -std::numeric_limits<float>::infinity();
  }
  int x = 0;
  for (; x + kLanes <= w; x += kLanes) {
    for (int j = 0; j < kLanes; ++j) {
      const float v = r[x + j];
      mn[j] = std::min(mn[j], v);
      mx[j] = std::max(mx[j], v);
      const double d = double(v);
      sm[j] += d;
      sq[j] += d * d;
    }
  }
  for (int j = 0; x < w; ++x, ++j) {
    const float v = r[x];
    mn[j] = std::min(mn[j], v);
    mx[j] = std::max(mx[j], v);
    sm[j] += double(v);
    sq[j] += double(v) * double(v);
  }
  RowSums s{mn[0], mx[0], 0.0, 0.0};
  for (int j = 0; j < kLanes; ++j) {
    s.min = std::min(s.min, mn[j]);
    s.max = std::max(s.max, mx[j]);
    s.sum += sm[j];
    s.sumSq += sq[j];
  }
  return s;
}

}  // namespace

HeightStats computeStats(const Heightmap& map, RowRunner* rows, bool histogram) {
  HeightStats s;
  if (map.empty()) return s;
  const int h = map.height(), w = map.width();
  std::vector<RowSums> per(static_cast<std::size_t>(h));
  const auto sums = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) per[std::size_t(y)] = rowSums(map.row(y), w);
  };
  if (rows)
    rows->forRows(h, sums);
  else
    sums(0, h);
  s.min = std::numeric_limits<float>::infinity();
  s.max = -s.min;
  double sum = 0.0, sumSq = 0.0;
  for (const auto& p : per) {  // row order: the same for any thread count
    s.min = std::min(s.min, p.min);
    s.max = std::max(s.max, p.max);
    sum += p.sum;
    sumSq += p.sumSq;
  }
  const double n = double(map.sampleCount());
  s.mean = sum / n;
  s.stddev = std::sqrt(std::max(0.0, sumSq / n - s.mean * s.mean));
  if (!histogram) return s;

  // Histogram: integer counts per row, added up afterwards (exact, so order does not matter).
  const float mn = s.min;
  const float range = s.max - s.min;
  float scale = range > 0.0f ? float(HeightStats::kBins) / range : 0.0f;
  if (!std::isfinite(scale)) scale = 0.0f;  // a subnormal range
  using Hist = std::array<std::uint32_t, HeightStats::kBins>;
  std::vector<Hist> rowHist(static_cast<std::size_t>(h), Hist{});
  const auto hist = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* r = map.row(y);
      // Four interleaved sub-histograms: neighbouring samples usually share a bin, and one counter would
      // serialise every increment through memory. Bin indices are computed 16 at a time (vectorised).
      std::uint32_t sub[4][HeightStats::kBins] = {};
      constexpr int kChunk = 16;
      int bins[kChunk];
      for (int x0 = 0; x0 < w; x0 += kChunk) {
        const int n = std::min(kChunk, w - x0);
        for (int j = 0; j < n; ++j) {
          const int b = int((r[x0 + j] - mn) * scale);
          bins[j] = b < 0 ? 0 : (b < HeightStats::kBins - 1 ? b : HeightStats::kBins - 1);  // NaN -> 0
        }
        for (int j = 0; j < n; ++j) ++sub[j & 3][bins[j]];
      }
      Hist& hh = rowHist[std::size_t(y)];
      for (int b = 0; b < HeightStats::kBins; ++b) hh[std::size_t(b)] = sub[0][b] + sub[1][b] + sub[2][b] + sub[3][b];
    }
  };
  if (rows)
    rows->forRows(h, hist);
  else
    hist(0, h);
  for (const Hist& hh : rowHist)
    for (int b = 0; b < HeightStats::kBins; ++b) s.histogram[std::size_t(b)] += hh[std::size_t(b)];
  return s;
}

}  // namespace orogen
