#include "core/heightmap.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace orogen {

Heightmap::Heightmap(int width, int height, WorldExtent extent, float fill)
    : width_(width), height_(height), extent_(extent) {
  assert(width >= kMinSize && width <= kMaxSize && height >= kMinSize && height <= kMaxSize &&
         "Heightmap size out of range; validate sizes with parseTerrainSize() first");
  data_.assign(std::size_t(width) * std::size_t(height), fill);
}

Heightmap::Heightmap(int width, int height, WorldExtent extent, Uninitialised)
    : width_(width), height_(height), extent_(extent) {
  assert(width >= kMinSize && width <= kMaxSize && height >= kMinSize && height <= kMaxSize &&
         "Heightmap size out of range; validate sizes with parseTerrainSize() first");
  data_.resize(std::size_t(width) * std::size_t(height));
}

float Heightmap::sampleBilinear(double x, double y) const {
  x = std::clamp(x, 0.0, double(width_ - 1));
  y = std::clamp(y, 0.0, double(height_ - 1));
  const int x0 = std::min(int(x), width_ - 2);
  const int y0 = std::min(int(y), height_ - 2);
  const float fx = float(x - x0);
  const float fy = float(y - y0);
  const float a = at(x0, y0), b = at(x0 + 1, y0), c = at(x0, y0 + 1), d = at(x0 + 1, y0 + 1);
  const float top = a + (b - a) * fx;
  const float bottom = c + (d - c) * fx;
  return top + (bottom - top) * fy;
}

Heightmap Heightmap::resampled(int width, int height) const {
  Heightmap out(width, height, {widthMetres(), extent_.maxHeightMetres});
  const double sx = width > 1 ? double(width_ - 1) / double(width - 1) : 0.0;
  const double sy = height > 1 ? double(height_ - 1) / double(height - 1) : 0.0;
  for (int y = 0; y < height; ++y) {
    float* dst = out.row(y);
    for (int x = 0; x < width; ++x) dst[x] = sampleBilinear(x * sx, y * sy);
  }
  return out;
}

}  // namespace orogen
