// The D8 steepest-descent rule of flow_routing.hpp written out in scalar code: the reference the routing tests
// compare the vectorised (and the default, non-random) receivers with.
#pragma once

#include <cstdint>
#include <vector>

#include "core/heightmap.hpp"

namespace orogen::fixtures {

// Each interior cell's receiver: the steepest drop / distance among the 8 neighbours (N, S, W, E, NW, NE, SW,
// SE; the first of equals), itself when none is lower; edge cells are their own.
inline std::vector<std::int32_t> d8Receivers(const Heightmap& m) {
  const int w = m.width(), h = m.height();
  std::vector<std::int32_t> r(m.sampleCount());
  const int dx[8] = {0, 0, -1, 1, -1, 1, -1, 1}, dy[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::int32_t i = y * w + x;
      r[std::size_t(i)] = i;
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) continue;
      double best = 0.0;
      for (int k = 0; k < 8; ++k) {
        const double drop = double(m.at(x, y)) - double(m.at(x + dx[k], y + dy[k]));
        const double s = k < 4 ? drop : drop * 0.70710678118654752440;
        if (s > best) {
          best = s;
          r[std::size_t(i)] = (y + dy[k]) * w + x + dx[k];
        }
      }
    }
  return r;
}

}  // namespace orogen::fixtures
