#include "core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/parallel.hpp"

namespace orogen {

HeightStats computeStats(const Heightmap& map, RowRunner* rows) {
  HeightStats s;
  if (map.empty()) return s;
  const int h = map.height(), w = map.width();
  struct RowSums {
    float min, max;
    double sum, sumSq;
  };
  std::vector<RowSums> per(static_cast<std::size_t>(h));
  const auto sums = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* r = map.row(y);
      float mn = std::numeric_limits<float>::infinity(), mx = -mn;
      double sm = 0.0, sq = 0.0;
      for (int x = 0; x < w; ++x) {
        mn = std::min(mn, r[x]);
        mx = std::max(mx, r[x]);
        sm += r[x];
        sq += double(r[x]) * r[x];
      }
      per[std::size_t(y)] = {mn, mx, sm, sq};
    }
  };
  if (rows)
    rows->forRows(h, sums);
  else
    sums(0, h);
  s.min = std::numeric_limits<float>::infinity();
  s.max = -s.min;
  double sum = 0.0, sumSq = 0.0;
  for (const auto& p : per) {
    s.min = std::min(s.min, p.min);
    s.max = std::max(s.max, p.max);
    sum += p.sum;
    sumSq += p.sumSq;
  }
  const double n = double(map.sampleCount());
  s.mean = sum / n;
  s.stddev = std::sqrt(std::max(0.0, sumSq / n - s.mean * s.mean));
  const float range = s.max - s.min;
  const float scale = range > 0.0f ? float(HeightStats::kBins) / range : 0.0f;
  for (float v : map.data()) {
    const int bin = std::min(HeightStats::kBins - 1, int((v - s.min) * scale));
    ++s.histogram[std::size_t(bin)];
  }
  return s;
}

}  // namespace orogen
