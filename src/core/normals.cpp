#include "core/normals.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"

namespace orogen {

Normal normalAt(const Heightmap& map, int x, int y, float exaggeration) {
  const int w = map.width(), h = map.height();
  const int x0 = std::max(0, x - 1), x1 = std::min(w - 1, x + 1);
  const int y0 = std::max(0, y - 1), y1 = std::min(h - 1, y + 1);
  const float scale = float(map.extent().maxHeightMetres) * exaggeration;
  const float spacing = float(map.spacingMetres());
  const float dhdx = (map.at(x1, y) - map.at(x0, y)) * scale / (float(x1 - x0) * spacing);
  const float dhdz = (map.at(x, y1) - map.at(x, y0)) * scale / (float(y1 - y0) * spacing);
  const float nx = -dhdx, ny = 1.0f, nz = -dhdz;
  const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
  return {nx / len, ny / len, nz / len};
}

std::vector<Normal> computeNormals(const Heightmap& map, float exaggeration, RowRunner* rows) {
  std::vector<Normal> out(map.sampleCount());
  const int w = map.width();
  const auto body = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < w; ++x) out[std::size_t(y) * std::size_t(w) + std::size_t(x)] = normalAt(map, x, y, exaggeration);
  };
  if (rows)
    rows->forRows(map.height(), body);
  else
    body(0, map.height());
  return out;
}

float slopeDegrees(const Normal& n) {
  return std::acos(std::clamp(n[1], -1.0f, 1.0f)) * (180.0f / 3.14159265358979f);
}

}  // namespace orogen
