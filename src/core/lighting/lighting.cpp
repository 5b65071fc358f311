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

// A row-major grid of floats: the map as it is, or transposed (rows = map columns).
struct Grid {
  int rows = 0;
  int cols = 0;
  const float* data = nullptr;
  const float* row(int r) const { return data + std::size_t(r) * std::size_t(cols); }
};

// dst (cols x rows) = (or += when `add`) transpose of src (rows x cols), in 32 x 32 tiles, parallel over
// tile columns.
template <bool add = false>
void transpose(const float* src, int rows, int cols, float* dst, RowRunner& runner) {
  constexpr int kTile = 32;
  const int tiles = (cols + kTile - 1) / kTile;
  runner.forRows(tiles, [&](int t0, int t1) {
    for (int t = t0; t < t1; ++t) {
      const int c0 = t * kTile, c1 = std::min(cols, c0 + kTile);
      for (int r0 = 0; r0 < rows; r0 += kTile) {
        const int r1 = std::min(rows, r0 + kTile);
        for (int c = c0; c < c1; ++c) {
          float* d = dst + std::size_t(c) * std::size_t(rows);
          for (int r = r0; r < r1; ++r) {
            const float v = src[std::size_t(r) * std::size_t(cols) + std::size_t(c)];
            if constexpr (add) {
              d[r] += v;
            } else {
              d[r] = v;
            }
          }
        }
      }
    }
  });
}

// The parallel lines of one direction, in the canonical grid (the map, or its transpose when the major axis
// is x). Lines march over canonical rows u = 0..rows-1 (grid row canonicalRow(u)); line j crosses row u at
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

// Heights of lines j0 .. j0 + n - 1 at canonical row `r` (linear across the row), kNoTerrain off the map.
void lineHeights(const Grid& g, int r, int j0, int n, int k, float phi, float* hl) {
  const float* row = g.row(r);
  const int qa = j0 + k;  // left sample of line j0
  const int iLo = std::clamp(-qa, 0, n);                 // first line with q >= 0
  const int iHi = std::clamp(g.cols - 1 - qa, iLo, n);   // first line with q >= cols - 1
  for (int i = 0; i < iLo; ++i) hl[i] = qa + i == -1 ? row[0] : kNoTerrain;
  for (int i = iLo; i < iHi; ++i) {
    const float a = row[qa + i];
    hl[i] = a + (row[qa + i + 1] - a) * phi;
  }
  for (int i = iHi; i < n; ++i) hl[i] = qa + i == g.cols - 1 ? row[g.cols - 1] : kNoTerrain;
}

// Samples of canonical row u from line values v[0 .. n] of lines j0 .. j0 + n: out (= the canonical output
// row) gets the interpolation of the two lines each sample lies between. Accumulates when `add`.
template <bool add>
void emitRow(int cols, int j0, int n, int k, float phi, const float* v, float* out) {
  const int c0 = j0 + k + 1;  // column of owner 0
  const int iLo = std::clamp(-c0, 0, n), iHi = std::clamp(cols - c0, iLo, n);
  for (int i = iLo; i < iHi; ++i) {
    const float value = v[i + 1] + (v[i] - v[i + 1]) * phi;
    if constexpr (add) {
      out[c0 + i] += value;
    } else {
      out[c0 + i] = value;
    }
  }
}

void shadowBlock(const Grid& g, const Frame& f, int j0, int n, double c, float* out) {
  std::vector<float> hl(std::size_t(n) + 1), best(std::size_t(n) + 1, kNoTerrain), vis(std::size_t(n) + 1);
  const float invC = float(1.0 / c);
  for (int u = 0; u < f.rows; ++u) {
    int k;
    float phi;
    f.at(u, k, phi);
    const int r = f.gridRow(u);
    lineHeights(g, r, j0, n + 1, k, phi, hl.data());
    const float along = float(double(u) * c);
    for (int i = 0; i <= n; ++i) {
      const float h = hl[i] + along;
      vis[i] = std::clamp(0.5f + (h - best[i]) * invC, 0.0f, 1.0f);
      best[i] = std::max(best[i], h);
    }
    emitRow<false>(f.cols, j0, n, k, phi, vis.data(), out + std::size_t(r) * std::size_t(f.cols));
  }
}

// Horizons of lines j0 .. j0 + n over `steps` steps: toward smaller u (`ahead`, the look direction) and, when
// `both`, toward larger u (the opposite direction). Each is turned into 1 / (1 + T^2) and added to `acc`.
template <bool both>
void aoBlock(const Grid& g, const Frame& f, int j0, int n, int steps, const float* invStep, float* acc) {
  const std::size_t w = std::size_t(n) + 1, ring = std::size_t(steps) + 1;
  std::vector<float> heights(w * ring), behind(both ? w * ring : 0), ahead(w), ao(w);
  const auto emit = [&](int u, const float* slope) {
    for (std::size_t i = 0; i < w; ++i) ao[i] = 1.0f / (1.0f + slope[i] * slope[i]);
    int k;
    float phi;
    f.at(u, k, phi);
    emitRow<true>(f.cols, j0, n, k, phi, ao.data(), acc + std::size_t(f.gridRow(u)) * std::size_t(f.cols));
  };
  for (int u = 0; u < f.rows; ++u) {
    int k;
    float phi;
    f.at(u, k, phi);
    const std::size_t slot = std::size_t(u) % ring;
    float* const hu = heights.data() + slot * w;
    lineHeights(g, f.gridRow(u), j0, int(w), k, phi, hu);
    std::fill(ahead.begin(), ahead.end(), 0.0f);
    if constexpr (both) std::fill_n(behind.data() + slot * w, w, 0.0f);
    for (int s = 1; s <= std::min(steps, u); ++s) {
      const std::size_t ps = std::size_t(u - s) % ring;
      const float* hp = heights.data() + ps * w;
      const float inv = invStep[s];
      if constexpr (both) {
        float* bp = behind.data() + ps * w;
        for (std::size_t i = 0; i < w; ++i) {
          const float d = (hp[i] - hu[i]) * inv;
          ahead[i] = std::max(ahead[i], d);
          bp[i] = std::max(bp[i], -d);
        }
      } else {
        for (std::size_t i = 0; i < w; ++i) ahead[i] = std::max(ahead[i], (hp[i] - hu[i]) * inv);
      }
    }
    emit(u, ahead.data());
    if constexpr (both) {
      if (u >= steps) emit(u - steps, behind.data() + (std::size_t(u - steps) % ring) * w);
    }
  }
  if constexpr (both) {
    for (int u = std::max(0, f.rows - steps); u < f.rows; ++u) emit(u, behind.data() + (std::size_t(u) % ring) * w);
  }
}

// The map, and its transpose made on first use.
class Grids {
 public:
  Grids(const Heightmap& map, RowRunner& runner) : map_(map), runner_(runner) {}
  Grid get(bool transposed) {
    if (!transposed) return {map_.height(), map_.width(), map_.data().data()};
    if (transposed_.empty()) {
      transposed_.resize(map_.sampleCount());
      transpose(map_.data().data(), map_.height(), map_.width(), transposed_.data(), runner_);
    }
    return {map_.width(), map_.height(), transposed_.data()};
  }

 private:
  const Heightmap& map_;
  RowRunner& runner_;
  HugeVector<float> transposed_;
};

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
  Grids grids(map, runner);
  // Sums of the directions' values: in the output for passes along y, in a transposed buffer along x.
  Heightmap out(map.width(), map.height(), map.extent(), 0.0f);
  HugeVector<float> accTransposed;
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
    if (f.transposed && accTransposed.empty()) accTransposed.assign(map.sampleCount(), 0.0f);
    float* acc = f.transposed ? accTransposed.data() : out.data().data();
    const Grid g = grids.get(f.transposed);
    forBlocks(f, runner, [&](int j0, int n) {
      if (paired) {
        aoBlock<true>(g, f, j0, n, steps, invStep.data(), acc);
      } else {
        aoBlock<false>(g, f, j0, n, steps, invStep.data(), acc);
      }
    });
  }
  if (!accTransposed.empty())
    transpose<true>(accTransposed.data(), map.width(), map.height(), out.data().data(), runner);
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
  Grids grids(map, runner);
  const Grid g = grids.get(f.transposed);
  Heightmap out(map.width(), map.height(), map.extent());
  HugeVector<float> canonical(f.transposed ? map.sampleCount() : 0);
  float* dst = f.transposed ? canonical.data() : out.data().data();
  forBlocks(f, runner, [&](int j0, int n) { shadowBlock(g, f, j0, n, c, dst); });
  if (f.transposed) transpose(canonical.data(), map.width(), map.height(), out.data().data(), runner);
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
