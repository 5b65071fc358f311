// Synthetic terrains for the erosion and analysis tests (and the erosion bench): deterministic value-noise
// fBm, planes, cones. Heights are normalised (1.0 == extent.maxHeightMetres).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/heightmap.hpp"

namespace orogen::fixtures {

inline float hashUnit(std::int32_t x, std::int32_t y, std::uint32_t seed) {
  std::uint32_t h = std::uint32_t(x) * 0x8da6b343u ^ std::uint32_t(y) * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return float(h & 0xFFFFFF) / float(0xFFFFFF);
}

inline float valueNoise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int32_t(fx), iy = std::int32_t(fy);
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3.0 - 2.0 * tx);
  ty = ty * ty * (3.0 - 2.0 * ty);
  const double a = hashUnit(ix, iy, seed), b = hashUnit(ix + 1, iy, seed);
  const double c = hashUnit(ix, iy + 1, seed), d = hashUnit(ix + 1, iy + 1, seed);
  return float((a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty);
}

// fBm of value noise, 0..1, `cells` features across the map at the lowest octave.
inline Heightmap noiseTerrain(int size, std::uint32_t seed = 1, double cells = 4.0, int octaves = 6,
                              WorldExtent extent = {}) {
  Heightmap m(size, size, extent);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      double v = 0.0, amp = 0.5, f = cells / double(size - 1);
      for (int o = 0; o < octaves; ++o) {
        v += amp * valueNoise(x * f, y * f, seed + std::uint32_t(o));
        amp *= 0.5;
        f *= 2.0;
      }
      m.at(x, y) = float(v);
    }
  return m;
}

// Plane rising from north (row 0, height 0) to south: h = y / (size - 1) * top.
inline Heightmap tiltedPlane(int w, int h, float top = 1.0f, WorldExtent extent = {}) {
  Heightmap m(w, h, extent);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at(x, y) = top * float(y) / float(h - 1);
  return m;
}

// Cone: 1 at the centre, falling linearly with distance (in cells) to 0 at radius (size - 1) / 2.
inline Heightmap cone(int size, WorldExtent extent = {}) {
  Heightmap m(size, size, extent);
  const double c = 0.5 * (size - 1);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) m.at(x, y) = float(1.0 - std::hypot(x - c, y - c) / c);
  return m;
}

// A (c-1)*f+1 map downsampled by f to c samples a side with a tent filter (2f-1 taps each way, weights
// f-|d|; samples past the edge clamp to it): how a fine result is compared with a coarse one.
inline Heightmap tentDownsample(const Heightmap& fine, int f) {
  const int c = (fine.width() - 1) / f + 1;
  Heightmap d(c, c, fine.extent());
  for (int y = 0; y < c; ++y)
    for (int x = 0; x < c; ++x) {
      double s = 0.0, w = 0.0;
      for (int dy = -f + 1; dy < f; ++dy)
        for (int dx = -f + 1; dx < f; ++dx) {
          const int X = std::clamp(x * f + dx, 0, fine.width() - 1), Y = std::clamp(y * f + dy, 0, fine.height() - 1);
          const double wt = double(f - std::abs(dx)) * double(f - std::abs(dy));
          s += wt * double(fine.at(X, Y));
          w += wt;
        }
      d.at(x, y) = float(s / w);
    }
  return d;
}

}  // namespace orogen::fixtures
