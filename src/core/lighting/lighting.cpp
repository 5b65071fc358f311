#include "core/lighting/lighting.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/huge_pages.hpp"
#include "core/parallel.hpp"

namespace orogen::lighting {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Height of a line step outside the map: never an occluder (finite, so differences never make NaN).
constexpr float kNoTerrain = -1e30f;
// Lines per block: the fixed unit of parallel work (never depends on the thread count).
constexpr int kBlock = 256;

// The map in canonical coordinates: element (r, c) at data[r * rowStride + c * colStride]. Either the map as it
// is (rows = map rows), or transposed (rows = map columns: rowStride 1, colStride width) when lines run
// along x: no copy, and still cache-friendly, as a block of lines reads and writes the same few hundred
// cache lines for 16 steps in a row.
template <class T>
struct View {
  T* data = nullptr;
  std::ptrdiff_t rowStride = 0;
  std::ptrdiff_t colStride = 1;
  T* row(int r) const { return data + std::ptrdiff_t(r) * rowStride; }
};

template <class T>
View<T> viewOf(T* data, int width, bool transposed) {
  return transposed ? View<T>{data, 1, width} : View<T>{data, width, 1};
}

// The parallel lines of one direction, in the canonical grid (the map, or its transpose when the major axis
// is x). Lines march over canonical rows u = 0..rows-1 (grid row gridRow(u)); line j crosses row u at
// canonical column j + u * slope. All lines of a row share k = floor(u * slope) and phi = u * slope - k, so
// line j lies at column j + k + phi, and sample column c lies between lines c - k - 1 (weight phi) and
// c - k (weight 1 - phi): "owner" line j writes column j + k + 1.
struct Frame {
  bool transposed = false;
  bool flip = false;
  int rows = 0;
  int cols = 0;
  double slope = 0.0;       // canonical columns per row, in [-1, 1]
  double stepMetres = 0.0;  // horizontal metres per row stepped
  int firstLine = 0;        // owner lines firstLine .. firstLine + lineCount - 1 cover every sample
  int lineCount = 0;

  int gridRow(int u) const { return flip ? rows - 1 - u : u; }
  void at(int u, int& k, float& phi) const {
    const double p = double(u) * slope;
    const double f = std::floor(p);
    k = int(f);
    phi = float(p - f);
  }
};

// Lines marching in direction (east, south) = (mx, my) (any length), over a width x height map.
Frame makeFrame(int width, int height, double spacing, double mx, double my) {
  Frame f;
  if (std::abs(mx) > std::abs(my) * (1.0 + 1e-12)) {
    f.transposed = true;
    f.rows = width;
    f.cols = height;
    f.flip = mx < 0.0;
    f.slope = my / std::abs(mx);
  } else {
    f.rows = height;
    f.cols = width;
    f.flip = my < 0.0;
    f.slope = mx / std::abs(my);
  }
  // Axis and diagonal directions exactly: their lines run through the samples (no interpolation at all).
  for (double snap : {-1.0, 0.0, 1.0})
    if (std::abs(f.slope - snap) < 1e-9) f.slope = snap;
  f.stepMetres = spacing * std::sqrt(1.0 + f.slope * f.slope);
  const int kEnd = int(std::floor(double(f.rows - 1) * f.slope));
  const int kMin = std::min(0, kEnd), kMax = std::max(0, kEnd);
  f.firstLine = -kMax - 1;
  f.lineCount = f.cols + kMax - kMin;
  return f;
}

// Heights of lines j0 .. j0 + n - 1 at canonical row `r` (linear across the row, computed in T), kNoTerrain
// off the map.
template <class T>
void lineHeights(View<const float> g, int cols, int r, int j0, int n, int k, float phi, T* hl) {
  const float* row = g.row(r);
  const std::ptrdiff_t cs = g.colStride;
  const int qa = j0 + k;  // left sample of line j0
  const int iLo = std::clamp(-qa, 0, n);                // first line with q >= 0
  const int iHi = std::clamp(cols - 1 - qa, iLo, n);    // first line with q >= cols - 1
  const T first = row[0], last = row[std::ptrdiff_t(cols - 1) * cs], w = phi, none = kNoTerrain;
  for (int i = 0; i < iLo; ++i) hl[i] = qa + i == -1 ? first : none;
  if (cs == 1) {
    for (int i = iLo; i < iHi; ++i) {
      const T a = row[qa + i];
      hl[i] = a + (T(row[qa + i + 1]) - a) * w;
    }
  } else {
    for (int i = iLo; i < iHi; ++i) {
      const float* p = row + std::ptrdiff_t(qa + i) * cs;
      hl[i] = T(p[0]) + (T(p[cs]) - T(p[0])) * w;
    }
  }
  for (int i = iHi; i < n; ++i) hl[i] = qa + i == cols - 1 ? last : none;
}

// Samples of canonical row u from line values v[0 .. n] of lines j0 .. j0 + n: out (= the canonical output
// row) gets the interpolation of the two lines each sample lies between. Accumulates when `add`.
template <bool add>
void emitRow(View<float> out, int cols, int r, int j0, int n, int k, float phi, const float* v) {
  float* row = out.row(r);
  const std::ptrdiff_t cs = out.colStride;
  const int c0 = j0 + k + 1;  // column of owner 0
  const int iLo = std::clamp(-c0, 0, n), iHi = std::clamp(cols - c0, iLo, n);
  for (int i = iLo; i < iHi; ++i) {
    const float value = v[i + 1] + (v[i] - v[i + 1]) * phi;
    float& o = row[std::ptrdiff_t(c0 + i) * cs];
    if constexpr (add) {
      o += value;
    } else {
      o = value;
    }
  }
}

void shadowBlock(View<const float> g, const Frame& f, int j0, int n, double c, View<float> out) {
  // Heights and the running maximum in double: at a grazing sun the rise per step (c) can be far below a
  // float's resolution of the heights.
  std::vector<double> hl(std::size_t(n) + 1), best(std::size_t(n) + 1, double(kNoTerrain));
  std::vector<float> vis(std::size_t(n) + 1);
  const double invC = 1.0 / c;
  for (int u = 0; u < f.rows; ++u) {
    int k;
    float phi;
    f.at(u, k, phi);
    const int r = f.gridRow(u);
    lineHeights(g, f.cols, r, j0, n + 1, k, phi, hl.data());
    const double along = double(u) * c;
    double* const __restrict hr = hl.data();
    double* const __restrict br = best.data();
    for (int i = 0; i <= n; ++i) {  // two loops, so that each vectorises
      const double h = hr[i] + along;
      const double rise = (h - br[i]) * invC;
      br[i] = std::max(br[i], h);
      hr[i] = rise;
    }
    for (int i = 0; i <= n; ++i) vis[i] = float(std::min(1.0, std::max(0.0, 0.5 + hr[i])));
    emitRow<false>(out, f.cols, r, j0, n, k, phi, vis.data());
  }
}

// Horizons of lines j0 .. j0 + n over `steps` steps: toward smaller u (`ahead`, the look direction) and, when
// `both`, toward larger u (the opposite direction). Each is turned into 1 / (1 + T^2); their sum is added to
// `acc`.
template <bool both>
void aoBlock(View<const float> g, const Frame& f, int j0, int n, int steps, const float* invStep, View<float> acc) {
  const std::size_t w = std::size_t(n) + 1, ring = std::size_t(steps) + 1;
  // Per ring slot (row u % ring): heights, the horizon toward smaller u (complete once u is reached) and,
  // when `both`, toward larger u (complete `steps` rows later; the row is then emitted with both at once).
  std::vector<float> heights(w * ring), ahead(both ? w * ring : w), behind(both ? w * ring : 0), ao(w);
  const auto emit = [&](int u, const float* a, const float* b) {
    if constexpr (both) {
      for (std::size_t i = 0; i < w; ++i) ao[i] = 1.0f / (1.0f + a[i] * a[i]) + 1.0f / (1.0f + b[i] * b[i]);
    } else {
      for (std::size_t i = 0; i < w; ++i) ao[i] = 1.0f / (1.0f + a[i] * a[i]);
    }
    int k;
    float phi;
    f.at(u, k, phi);
    emitRow<true>(acc, f.cols, f.gridRow(u), j0, n, k, phi, ao.data());
  };
  const auto slotOf = [&](int u) { return std::size_t(u) % ring * w; };
  for (int u = 0; u < f.rows; ++u) {
    int k;
    float phi;
    f.at(u, k, phi);
    float* const hu = heights.data() + slotOf(u);
    float* const au = ahead.data() + (both ? slotOf(u) : 0);
    lineHeights(g, f.cols, f.gridRow(u), j0, int(w), k, phi, hu);
    std::fill_n(au, w, 0.0f);
    if constexpr (both) std::fill_n(behind.data() + slotOf(u), w, 0.0f);
    for (int s = 1; s <= std::min(steps, u); ++s) {
      const float* hp = heights.data() + slotOf(u - s);
      const float inv = invStep[s];
      if constexpr (both) {
        float* bp = behind.data() + slotOf(u - s);
        for (std::size_t i = 0; i < w; ++i) {
          const float d = (hp[i] - hu[i]) * inv;
          au[i] = std::max(au[i], d);
          bp[i] = std::max(bp[i], -d);
        }
      } else {
        for (std::size_t i = 0; i < w; ++i) au[i] = std::max(au[i], (hp[i] - hu[i]) * inv);
      }
    }
    if constexpr (both) {
      if (u >= steps) emit(u - steps, ahead.data() + slotOf(u - steps), behind.data() + slotOf(u - steps));
    } else {
      emit(u, au, nullptr);
    }
  }
  if constexpr (both) {
    for (int u = std::max(0, f.rows - steps); u < f.rows; ++u)
      emit(u, ahead.data() + slotOf(u), behind.data() + slotOf(u));
  }
}

int blockCount(const Frame& f) { return (f.lineCount + kBlock - 1) / kBlock; }

// Runs fn(j0, n) for each block of owner lines, in parallel.
template <class Fn>
void forBlocks(const Frame& f, RowRunner& runner, Fn&& fn) {
  runner.forRows(blockCount(f), [&](int b0, int b1) {
    for (int b = b0; b < b1; ++b) {
      const int j0 = f.firstLine + b * kBlock;
      fn(j0, std::min(kBlock, f.firstLine + f.lineCount - j0));
    }
  });
}

// Marching direction away from a compass bearing (the direction light or a horizon lies in): (east, south).
void awayFrom(double azimuthDegrees, double& mx, double& my) {
  const double az = azimuthDegrees * (kPi / 180.0);
  mx = -std::sin(az);
  my = std::cos(az);
}

// AO at the map's own resolution (radius within kAoMaxSteps steps or capped to them).
Heightmap occlusionAtLevel(const Heightmap& map, double spacing, double metresPerUnit, double radius,
                           int directions, RowRunner& runner) {
  // Sums of the directions' values.
  Heightmap out(map.width(), map.height(), map.extent(), 0.0f);
  const bool paired = directions % 2 == 0;
  const int passes = paired ? directions / 2 : directions;
  float open = 0.0f;  // directions without any step within the radius (an open horizon: 1 each)
  for (int d = 0; d < passes; ++d) {
    double mx, my;
    awayFrom(360.0 * double(d) / double(directions), mx, my);
    const Frame f = makeFrame(map.width(), map.height(), spacing, mx, my);
    const int steps = std::min(kAoMaxSteps, int(std::floor(radius / f.stepMetres + 1e-9)));
    if (steps < 1) {
      open += paired ? 2.0f : 1.0f;
      continue;
    }
    std::vector<float> invStep(std::size_t(steps) + 1, 0.0f);
    for (int s = 1; s <= steps; ++s) invStep[std::size_t(s)] = float(metresPerUnit / (double(s) * f.stepMetres));
    const View<const float> g = viewOf(map.data().data(), map.width(), f.transposed);
    const View<float> acc = viewOf(out.data().data(), map.width(), f.transposed);
    forBlocks(f, runner, [&](int j0, int n) {
      if (paired) {
        aoBlock<true>(g, f, j0, n, steps, invStep.data(), acc);
      } else {
        aoBlock<false>(g, f, j0, n, steps, invStep.data(), acc);
      }
    });
  }
  const float count = float(directions);
  runner.forRows(map.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* o = out.row(y);
      for (int x = 0; x < map.width(); ++x) o[x] = (o[x] + open) / count;
    }
  });
  return out;
}

// Box-filtered resample of `map` to width x height (each output sample the mean of the input samples within
// `half` of its position, per axis).
Heightmap downsample(const Heightmap& map, int width, int height, int half, RowRunner& runner) {
  const int w = map.width(), h = map.height();
  const double sx = double(w - 1) / double(width - 1), sy = double(h - 1) / double(height - 1);
  HugeVector<float> mid(std::size_t(h) * std::size_t(width));  // h rows x width columns
  runner.forRows(h, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* src = map.row(y);
      float* dst = mid.data() + std::size_t(y) * std::size_t(width);
      for (int i = 0; i < width; ++i) {
        const int c = int(std::lround(double(i) * sx));
        const int a = std::max(0, c - half), b = std::min(w - 1, c + half);
        double sum = 0.0;
        for (int x = a; x <= b; ++x) sum += src[x];
        dst[i] = float(sum / double(b - a + 1));
      }
    }
  });
  Heightmap out(width, height, map.extent());
  runner.forRows(height, [&](int j0, int j1) {
    std::vector<double> sum(static_cast<std::size_t>(width));
    for (int j = j0; j < j1; ++j) {
      const int c = int(std::lround(double(j) * sy));
      const int a = std::max(0, c - half), b = std::min(h - 1, c + half);
      std::fill(sum.begin(), sum.end(), 0.0);
      for (int y = a; y <= b; ++y) {
        const float* src = mid.data() + std::size_t(y) * std::size_t(width);
        for (int i = 0; i < width; ++i) sum[std::size_t(i)] += src[i];
      }
      float* dst = out.row(j);
      for (int i = 0; i < width; ++i) dst[i] = float(sum[std::size_t(i)] / double(b - a + 1));
    }
  });
  return out;
}

}  // namespace

Heightmap sunShadow(const Heightmap& map, double spacingMetres, double metresPerUnit, double azimuthDegrees,
                    double elevationDegrees, int threads) {
  assert(!map.empty() && spacingMetres > 0.0 && metresPerUnit > 0.0 && "sunShadow: empty map or bad units");
  if (elevationDegrees >= 90.0) return Heightmap(map.width(), map.height(), map.extent(), 1.0f);
  if (elevationDegrees <= 0.0) return Heightmap(map.width(), map.height(), map.extent(), 0.0f);
  RowRunner runner(threads);
  double mx, my;
  awayFrom(azimuthDegrees, mx, my);
  const Frame f = makeFrame(map.width(), map.height(), spacingMetres, mx, my);
  const double c = f.stepMetres * std::tan(elevationDegrees * (kPi / 180.0)) / metresPerUnit;
  const View<const float> g = viewOf(map.data().data(), map.width(), f.transposed);
  Heightmap out(map.width(), map.height(), map.extent());
  const View<float> dst = viewOf(out.data().data(), map.width(), f.transposed);
  forBlocks(f, runner, [&](int j0, int n) { shadowBlock(g, f, j0, n, c, dst); });
  return out;
}

Heightmap ambientOcclusion(const Heightmap& map, double spacingMetres, double metresPerUnit, double radiusMetres,
                           int directions, int threads) {
  assert(!map.empty() && spacingMetres > 0.0 && metresPerUnit > 0.0 && "ambientOcclusion: empty map or bad units");
  assert(directions >= 1 && "ambientOcclusion: directions must be at least 1");
  directions = std::max(1, directions);
  if (radiusMetres <= 0.0) return Heightmap(map.width(), map.height(), map.extent(), 1.0f);
  RowRunner runner(threads);
  const double radiusSamples = radiusMetres / spacingMetres;
  if (radiusSamples <= double(kAoMaxSteps))
    return occlusionAtLevel(map, spacingMetres, metresPerUnit, radiusMetres, directions, runner);
  // Coarse grid: the smallest factor that brings the radius within kAoMaxSteps samples.
  const int factor = int(std::ceil(radiusSamples / double(kAoMaxSteps)));
  const int w = std::max(kMinSize, int(std::ceil(double(map.width() - 1) / double(factor))) + 1);
  const int h = std::max(kMinSize, int(std::ceil(double(map.height() - 1) / double(factor))) + 1);
  const Heightmap coarse = downsample(map, w, h, factor / 2, runner);
  const double coarseSpacing = spacingMetres * double(map.width() - 1) / double(w - 1);
  const Heightmap ao = occlusionAtLevel(coarse, coarseSpacing, metresPerUnit, radiusMetres, directions, runner);
  Heightmap out(map.width(), map.height(), map.extent());
  // Bilinear upsampling (as Heightmap::sampleBilinear), separable: per column a coarse cell and weight.
  const double sx = double(w - 1) / double(map.width() - 1), sy = double(h - 1) / double(map.height() - 1);
  std::vector<int> cell(std::size_t(map.width()));
  std::vector<float> weight(std::size_t(map.width()));
  for (int x = 0; x < map.width(); ++x) {
    const double p = std::clamp(double(x) * sx, 0.0, double(w - 1));
    const int c = std::min(int(p), w - 2);
    cell[std::size_t(x)] = c;
    weight[std::size_t(x)] = float(p - c);
  }
  runner.forRows(map.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const double p = std::clamp(double(y) * sy, 0.0, double(h - 1));
      const int r = std::min(int(p), h - 2);
      const float fy = float(p - r);
      const float* top = ao.row(r);
      const float* bottom = ao.row(r + 1);
      float* o = out.row(y);
      for (int x = 0; x < map.width(); ++x) {
        const int c = cell[std::size_t(x)];
        const float fx = weight[std::size_t(x)];
        const float t = top[c] + (top[c + 1] - top[c]) * fx;
        const float b = bottom[c] + (bottom[c + 1] - bottom[c]) * fx;
        o[x] = t + (b - t) * fy;
      }
    }
  });
  return out;
}

}  // namespace orogen::lighting
