// Thumbnail: a tiny grey picture of a heightmap (a node's output on the graph canvas, a history entry).
// Box-filtered (every sample counts once), grey 0 = the map's lowest sample, 255 = its highest.
#pragma once

#include <cstdint>
#include <vector>

#include "core/heightmap.hpp"

namespace orogen {

struct Thumbnail {
  int width = 0, height = 0;        // at most `size` on the longer side; the map's aspect kept
  std::vector<std::uint8_t> grey;   // row-major, row 0 north, as the heightmap
  float min = 0.0f, max = 0.0f;     // the map's range the grey spans (a flat map: all 128)

  std::uint8_t at(int x, int y) const { return grey[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  bool operator==(const Thumbnail&) const = default;
};

// About width * height operations (1 ms at 1025²); `size` in [1, 256].
Thumbnail makeThumbnail(const Heightmap& map, int size);

}  // namespace orogen
