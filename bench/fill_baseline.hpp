// The baseline for the fill benchmark (hydrology_bench.cpp) and the reference in hydrology_test.cpp: a plain
// Priority-Flood (+ epsilon) with a std::priority_queue, Barnes, Lehman & Mulla (2014), Algorithm 3: the
// edge cells seed the queue; the lowest open cell is taken next; a neighbour not above it (not above the
// float after it, with epsilon) is raised to it and explored first from a FIFO "pit" queue, any other
// neighbour goes into the priority queue. O(N log N), serial. (Orogen's fill, hydrology/fill.hpp, computes
// the same heights along the D8 basin graph instead.)
#pragma once

#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "core/heightmap.hpp"

namespace orogen::bench {

inline void priorityFloodFill(Heightmap& height, bool epsilon) {
  const int w = height.width(), hh = height.height();
  float* h = height.data().data();
  constexpr int kDx[8] = {0, 0, -1, 1, -1, 1, -1, 1};
  constexpr int kDy[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
  using Item = std::pair<float, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;  // ties: lower index first
  std::queue<std::int32_t, std::deque<std::int32_t>> pit;
  std::vector<char> closed(height.sampleCount(), 0);
  for (int y = 0; y < hh; ++y)
    for (int x = 0; x < w; ++x)
      if (x == 0 || y == 0 || x == w - 1 || y == hh - 1) {
        const std::int32_t i = y * w + x;
        closed[std::size_t(i)] = 1;
        open.push({h[i], i});
      }
  while (!open.empty() || !pit.empty()) {
    std::int32_t c;
    if (!pit.empty()) {
      c = pit.front();
      pit.pop();
    } else {
      c = open.top().second;
      open.pop();
    }
    const int x = c % w, y = c / w;
    const float level = epsilon ? std::nextafter(h[c], std::numeric_limits<float>::infinity()) : h[c];
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= hh) continue;
      const std::int32_t n = ny * w + nx;
      if (closed[std::size_t(n)]) continue;
      closed[std::size_t(n)] = 1;
      if (h[n] <= level) {
        h[n] = level;
        pit.push(n);
      } else {
        open.push({h[n], n});
      }
    }
  }
}

}  // namespace orogen::bench
