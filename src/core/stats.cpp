#include "core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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
// Lane j takes samples j, j + 8, j + 16, ... of the row, in GCC vector types (two or four SIMD operations
// per step; the compiler does not find this in the scalar loop). Compiled twice (function multiversioning,
// chosen once at load): the AVX2 clone holds eight floats or four doubles per register. Every clone does the
// same operations in the same order (-ffp-contract=off: no FMA), so the bits are the same everywhere.
using F8 = float __attribute__((vector_size(32)));
using F4 = float __attribute__((vector_size(16)));
using D4 = double __attribute__((vector_size(32)));

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
RowSums rowSums(const float* r, int w) {
  constexpr int kLanes = 8;
  constexpr float inf = std::numeric_limits<float>::infinity();
  F8 mn8 = {inf, inf, inf, inf, inf, inf, inf, inf};
  F8 mx8 = -mn8;
  D4 smLo = {}, smHi = {}, sqLo = {}, sqHi = {};
  int x = 0;
  for (; x + kLanes <= w; x += kLanes) {
    F8 v;
    std::memcpy(&v, r + x, sizeof v);
    mn8 = v < mn8 ? v : mn8;
    mx8 = v > mx8 ? v : mx8;
    const D4 lo = __builtin_convertvector(F4{v[0], v[1], v[2], v[3]}, D4);
    const D4 hi = __builtin_convertvector(F4{v[4], v[5], v[6], v[7]}, D4);
    smLo += lo;
    smHi += hi;
    sqLo += lo * lo;
    sqHi += hi * hi;
  }
  float mn[kLanes], mx[kLanes];
  double sm[kLanes], sq[kLanes];
  for (int j = 0; j < kLanes; ++j) {
    mn[j] = mn8[j];
    mx[j] = mx8[j];
    sm[j] = j < 4 ? smLo[j] : smHi[j - 4];
    sq[j] = j < 4 ? sqLo[j] : sqHi[j - 4];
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
