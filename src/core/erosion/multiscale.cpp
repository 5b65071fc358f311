#include "core/erosion/multiscale.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace orogen::erosion {

GridSize evolutionGridSize(int width, int height, int longSide) {
  const int longest = std::max(width, height);
  if (longSide <= 1 || longSide >= longest) return {width, height};
  const double f = double(longest - 1) / double(longSide - 1);
  const GridSize g{int(std::lround(double(width - 1) / f)) + 1, int(std::lround(double(height - 1) / f)) + 1};
  // A narrow map's short side would be a handful of samples, its cells far from square: evolve it as it is.
  if (std::min(g.width, g.height) < kMinEvolutionSide) return {width, height};
  return g;
}

namespace {
// Tent weights of the fine samples around each coarse position along one axis.
struct Taps {
  std::vector<int> start, count;
  std::vector<double> weight;  // count[k] weights from offset[k]
  std::vector<std::size_t> offset;
};

Taps tentTaps(int fine, int coarse) {
  Taps t;
  const double step = coarse > 1 ? double(fine - 1) / double(coarse - 1) : 1.0;
  for (int k = 0; k < coarse; ++k) {
    const double centre = double(k) * step;
    const int a = std::max(0, int(std::ceil(centre - step + 1e-9)));
    const int b = std::min(fine - 1, int(std::floor(centre + step - 1e-9)));
    t.start.push_back(a);
    t.count.push_back(b - a + 1);
    t.offset.push_back(t.weight.size());
    double sum = 0.0;
    for (int i = a; i <= b; ++i) sum += std::max(0.0, 1.0 - std::abs(double(i) - centre) / step);
    for (int i = a; i <= b; ++i) t.weight.push_back(std::max(0.0, 1.0 - std::abs(double(i) - centre) / step) / sum);
  }
  return t;
}

// Catmull-Rom weights of the four coarse samples around position u (in coarse samples).
void cubicWeights(double u, int n, int idx[4], double w[4]) {
  const int i = std::clamp(int(std::floor(u)), 0, std::max(0, n - 2));
  const double t = u - double(i);
  const double t2 = t * t, t3 = t2 * t;
  w[0] = -0.5 * t3 + t2 - 0.5 * t;
  w[1] = 1.5 * t3 - 2.5 * t2 + 1.0;
  w[2] = -1.5 * t3 + 2.0 * t2 + 0.5 * t;
  w[3] = 0.5 * t3 - 0.5 * t2;
  for (int k = 0; k < 4; ++k) idx[k] = std::clamp(i - 1 + k, 0, n - 1);
}
}  // namespace

void downsampleGrid(std::span<const double> fine, int width, int height, std::span<double> coarse, GridSize c,
                    RowRunner& rows) {
  const Taps tx = tentTaps(width, c.width), ty = tentTaps(height, c.height);
  // Along x into a (height x c.width) buffer, then along y.
  std::vector<double> mid(std::size_t(height) * std::size_t(c.width));
  rows.forRows(height, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const double* src = fine.data() + std::size_t(y) * std::size_t(width);
      double* dst = mid.data() + std::size_t(y) * std::size_t(c.width);
      for (int k = 0; k < c.width; ++k) {
        double s = 0.0;
        const double* w = tx.weight.data() + tx.offset[std::size_t(k)];
        for (int j = 0; j < tx.count[std::size_t(k)]; ++j) s += w[j] * src[tx.start[std::size_t(k)] + j];
        dst[k] = s;
      }
    }
  });
  rows.forRows(c.height, [&](int y0, int y1) {
    for (int k = y0; k < y1; ++k) {
      double* dst = coarse.data() + std::size_t(k) * std::size_t(c.width);
      std::fill(dst, dst + c.width, 0.0);
      const double* w = ty.weight.data() + ty.offset[std::size_t(k)];
      for (int j = 0; j < ty.count[std::size_t(k)]; ++j) {
        const double* src = mid.data() + std::size_t(ty.start[std::size_t(k)] + j) * std::size_t(c.width);
        for (int x = 0; x < c.width; ++x) dst[x] += w[j] * src[x];
      }
    }
  });
}

void addUpsampledGrid(std::span<const double> coarse, GridSize c, std::span<double> fine, int width, int height,
                      RowRunner& rows) {
  const double sx = width > 1 ? double(c.width - 1) / double(width - 1) : 0.0;
  const double sy = height > 1 ? double(c.height - 1) / double(height - 1) : 0.0;
  std::vector<int> ix(std::size_t(width) * 4);
  std::vector<double> wx(std::size_t(width) * 4);
  for (int x = 0; x < width; ++x) cubicWeights(double(x) * sx, c.width, &ix[std::size_t(x) * 4], &wx[std::size_t(x) * 4]);
  rows.forRows(height, [&](int y0, int y1) {
    std::vector<double> row(std::size_t(c.width));
    for (int y = y0; y < y1; ++y) {
      int iy[4];
      double wy[4];
      cubicWeights(double(y) * sy, c.height, iy, wy);
      for (int x = 0; x < c.width; ++x) {
        double s = 0.0;
        for (int k = 0; k < 4; ++k) s += wy[k] * coarse[std::size_t(iy[k]) * std::size_t(c.width) + std::size_t(x)];
        row[std::size_t(x)] = s;
      }
      double* dst = fine.data() + std::size_t(y) * std::size_t(width);
      for (int x = 0; x < width; ++x) {
        const int* i = &ix[std::size_t(x) * 4];
        const double* w = &wx[std::size_t(x) * 4];
        dst[x] += w[0] * row[std::size_t(i[0])] + w[1] * row[std::size_t(i[1])] + w[2] * row[std::size_t(i[2])] +
                  w[3] * row[std::size_t(i[3])];
      }
    }
  });
}

}  // namespace orogen::erosion
