#include "core/thumbnail.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace orogen {

Thumbnail makeThumbnail(const Heightmap& map, int size) {
  assert(size >= 1 && size <= 256 && !map.empty());
  Thumbnail t;
  const int W = map.width(), H = map.height();
  const double scale = double(std::max(W, H)) / double(size);
  t.width = std::clamp(int(std::lround(W / scale)), 1, std::min(W, size));
  t.height = std::clamp(int(std::lround(H / scale)), 1, std::min(H, size));
  // Box filter: each output cell averages the samples whose column and row fall into it.
  std::vector<double> sum(std::size_t(t.width) * std::size_t(t.height), 0.0);
  std::vector<int> count(sum.size(), 0);
  std::vector<int> cellOfColumn(static_cast<std::size_t>(W));
  for (int x = 0; x < W; ++x) cellOfColumn[std::size_t(x)] = int(std::int64_t(x) * t.width / W);
  float lo = INFINITY, hi = -INFINITY;
  for (int y = 0; y < H; ++y) {
    const std::size_t cellRow = std::size_t(std::int64_t(y) * t.height / H) * std::size_t(t.width);
    const float* row = map.row(y);
    for (int x = 0; x < W; ++x) {
      const float v = std::isfinite(row[x]) ? row[x] : 0.0f;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      const std::size_t c = cellRow + std::size_t(cellOfColumn[std::size_t(x)]);
      sum[c] += v;
      count[c] += 1;
    }
  }
  if (lo > hi) lo = hi = 0.0f;
  t.min = lo;
  t.max = hi;
  t.grey.resize(sum.size());
  const double span = double(hi) - double(lo);
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double mean = count[i] ? sum[i] / count[i] : double(lo);
    t.grey[i] = span > 0.0 ? std::uint8_t(std::clamp(std::lround((mean - lo) / span * 255.0), 0L, 255L)) : 128;
  }
  return t;
}

}  // namespace orogen
