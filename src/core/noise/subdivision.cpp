#include "core/noise/subdivision.hpp"

#include <cassert>
#include <cstddef>
#include <vector>

#include "core/hash.hpp"
#include "core/parallel.hpp"

namespace orogen::noise {

int subdivisionGridSize(int width, int height) {
  const int m = width > height ? width : height;
  int n = 2;
  while (n + 1 < m) n *= 2;
  return n + 1;
}

namespace {

constexpr std::uint32_t kPrimeX = 0x9E3779B1u;  // odd constants for the lattice hash
constexpr std::uint32_t kPrimeY = 0x85EBCA77u;

std::uint32_t seed32(std::uint64_t seed) { return std::uint32_t(mix64(seed)); }

// "lowbias32" finaliser, then the top 24 bits as a signed value: exact in float, uniform in [-1, 1).
inline float hashToUnit(std::uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return float(std::int32_t(h) >> 8) * (1.0f / 8388608.0f);
}

}  // namespace

float latticeRandom(std::uint32_t x, std::uint32_t y, std::uint64_t seed) {
  return hashToUnit((x * kPrimeX) ^ (y * kPrimeY) ^ seed32(seed));
}

double subdivisionBound(double roughness) {
  double sum = 0.0, a = 1.0;
  for (int l = 0; l <= 14; ++l) {
    sum += a;
    a *= roughness;
  }
  return sum;
}

bool subdivisionRange(const float* g, int stride, int w, int h, RowRunner& rows, SubdivisionRange& out) {
  assert(w >= 1 && h >= 1 && stride >= w && "subdivisionRange: bad extent");
  std::vector<SubdivisionRange> perRow(static_cast<std::size_t>(h));
  if (!rows.forRows(h, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* row = g + std::size_t(y) * std::size_t(stride);
          float lo = row[0], hi = row[0];
          for (int x = 1; x < w; ++x) {
            lo = row[x] < lo ? row[x] : lo;
            hi = row[x] > hi ? row[x] : hi;
          }
          perRow[std::size_t(y)] = {lo, hi};
        }
      }))
    return false;
  out = perRow[0];
  for (const SubdivisionRange& r : perRow) {
    out.lo = r.lo < out.lo ? r.lo : out.lo;
    out.hi = r.hi > out.hi ? r.hi : out.hi;
  }
  return true;
}

bool subdivide(const SubdivisionSettings& s, int n, float* g, RowRunner& rows) {
  assert(n >= 3 && ((n - 1) & (n - 2)) == 0 && "subdivide: grid size must be 2^k + 1");
  const int last = n - 1;
  const std::uint32_t unit = std::uint32_t(kReferenceLattice / last);
  const std::size_t stride = std::size_t(n);
  const bool tile = s.tileable;
  const std::uint32_t seed = seed32(s.seed);
  // Hash inputs of grid column x / row y (wrapped when tileable, so the last row/column repeats the first).
  const auto hx = [&](int x) { return (tile && x == last ? 0u : std::uint32_t(x) * unit) * kPrimeX; };
  const auto hy = [&](int y) { return ((tile && y == last ? 0u : std::uint32_t(y) * unit) * kPrimeY) ^ seed; };
  const auto rowPtr = [&](int y) { return g + std::size_t(y) * stride; };

  rowPtr(0)[0] = hashToUnit(hx(0) ^ hy(0));
  rowPtr(0)[last] = hashToUnit(hx(last) ^ hy(0));
  rowPtr(last)[0] = hashToUnit(hx(0) ^ hy(last));
  rowPtr(last)[last] = hashToUnit(hx(last) ^ hy(last));

  float amp = 1.0f;
  for (int step = last; step > 1; step /= 2) {
    const int half = step / 2;
    amp = float(double(amp) * s.roughness);
    const float a = amp;
    const std::uint32_t hStep = std::uint32_t(step) * unit * kPrimeX;
    // Centres of the squares: mean of the four corners.
    if (!rows.forRows(last / step, [&](int i0, int i1) {
          for (int i = i0; i < i1; ++i) {
            const int y = half + i * step;
            const float* up = rowPtr(y - half);
            const float* dn = rowPtr(y + half);
            float* row = rowPtr(y);
            const std::uint32_t yh = hy(y);
            std::uint32_t xh = hx(half);
            for (int x = half; x < last; x += step, xh += hStep)
              row[x] = (up[x - half] + up[x + half] + dn[x - half] + dn[x + half]) * 0.25f + hashToUnit(xh ^ yh) * a;
          }
        }))
      return false;
    // Edge midpoints: rows y = 0, half, 2 half, ...; even rows hold horizontal edges (x = half, half + step,
    // ...), odd rows vertical edges (x = 0, step, ...).
    if (!rows.forRows(last / half + 1, [&](int i0, int i1) {
          for (int i = i0; i < i1; ++i) {
            const int y = i * half;
            const bool horizontal = i % 2 == 0;
            float* row = rowPtr(y);
            const std::uint32_t yh = hy(y);
            const float* up = y - half >= 0 ? rowPtr(y - half) : (tile ? rowPtr(y - half + last) : nullptr);
            const float* dn = y + half <= last ? rowPtr(y + half) : (tile ? rowPtr(y + half - last) : nullptr);
            if (!s.diamondSquare) {  // midpoint displacement: the edge's two endpoints
              std::uint32_t xh = hx(horizontal ? half : 0);
              if (horizontal) {
                for (int x = half; x < last; x += step, xh += hStep)
                  row[x] = (row[x - half] + row[x + half]) * 0.5f + hashToUnit(xh ^ yh) * a;
              } else {
                for (int x = 0; x < last; x += step, xh += hStep)
                  row[x] = (up[x] + dn[x]) * 0.5f + hashToUnit(xh ^ yh) * a;
                row[last] = (up[last] + dn[last]) * 0.5f + hashToUnit(hx(last) ^ yh) * a;
              }
              continue;
            }
            // Diamond-square: mean of the diamond's (up to) four neighbours, wrapped when tileable.
            if (horizontal) {
              std::uint32_t xh = hx(half);
              if (up && dn) {
                for (int x = half; x < last; x += step, xh += hStep)
                  row[x] = (row[x - half] + row[x + half] + up[x] + dn[x]) * 0.25f + hashToUnit(xh ^ yh) * a;
              } else {
                const float* other = up ? up : dn;
                for (int x = half; x < last; x += step, xh += hStep)
                  row[x] = (row[x - half] + row[x + half] + other[x]) / 3.0f + hashToUnit(xh ^ yh) * a;
              }
            } else {
              const auto border = [&](int x, int inner, int wrapped) {
                row[x] = tile ? (row[wrapped] + row[inner] + up[x] + dn[x]) * 0.25f + hashToUnit(hx(x) ^ yh) * a
                              : (row[inner] + up[x] + dn[x]) / 3.0f + hashToUnit(hx(x) ^ yh) * a;
              };
              border(0, half, last - half);
              std::uint32_t xh = hx(step);
              for (int x = step; x < last; x += step, xh += hStep)
                row[x] = (row[x - half] + row[x + half] + up[x] + dn[x]) * 0.25f + hashToUnit(xh ^ yh) * a;
              border(last, last - half, half);
            }
          }
        }))
      return false;
  }
  return true;
}

}  // namespace orogen::noise
