// The brushes (strokes.hpp): each stroke is swept over its footprint only, row by row.
//
// A row of the footprint first gets every sample's squared distance to the stroke's polyline (the minimum over
// the segments whose box, grown by the radius, covers the row: an order-free minimum), then the brush's
// per-sample formula with the weight brushWeight(distance). What a brush reads besides the sample itself (the
// smooth brush's blur, the flatten and ramp heights at the stroke's points) is computed from the surface before
// the stroke, before the rows are written. Rows are independent: bit-identical for any thread count.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/hash.hpp"
#include "core/parallel.hpp"
#include "core/sculpt/strokes.hpp"

namespace orogen::sculpt {
namespace {

constexpr long long kSerialArea = 1 << 14;  // footprints smaller than this run on the calling thread

// Where a map lies in its world.
struct Frame {
  double h;       // spacing, metres
  int ox, oy;     // the map's origin (world sample)
  int ww, wh;     // the world's samples on a side
  explicit Frame(const Heightmap& m)
      : h(m.spacingMetres()), ox(m.originX()), oy(m.originY()), ww(m.worldWidth()), wh(m.worldHeight()) {}
};

// d2[x - x0] = the squared distance from world sample (ox + x, oy + y) to the stroke, for x in [x0, x1).
void rowDistances(const Stroke& s, const Frame& f, int y, int x0, int x1, std::vector<double>& d2) {
  std::fill(d2.begin(), d2.begin() + (x1 - x0), INFINITY);
  const double py = double(f.oy + y) * f.h, r = s.radius;
  const auto& q = s.points;
  const std::size_t segments = q.size() == 1 ? 1 : q.size() - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const StrokePoint a = q[i], b = q[std::min(i + 1, q.size() - 1)];
    if (py <= std::min(a.y, b.y) - r || py >= std::max(a.y, b.y) + r) continue;
    const int lo = int(std::clamp(std::floor((std::min(a.x, b.x) - r) / f.h) + 1.0 - f.ox, double(x0), double(x1)));
    const int hi = int(std::clamp(std::ceil((std::max(a.x, b.x) + r) / f.h) - f.ox, double(x0), double(x1)));
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double inv = len2 > 0.0 ? 1.0 / len2 : 0.0;
    for (int x = lo; x < hi; ++x) {
      const double px = double(f.ox + x) * f.h;
      const double t = std::clamp(((px - a.x) * dx + (py - a.y) * dy) * inv, 0.0, 1.0);
      const double ex = a.x + t * dx - px, ey = a.y + t * dy - py;
      double& d = d2[std::size_t(x - x0)];
      d = std::min(d, ex * ex + ey * ey);
    }
  }
}

// Sweeps the stroke over `r`: out = fn(x, y, w, out) where the weight w > 0.
template <class Fn>
bool sweep(const Stroke& s, Heightmap& map, const SampleRect& r, RowRunner& rows, Fn&& fn) {
  if (r.empty()) return true;
  const Frame f(map);
  const int rw = r.x1 - r.x0;
  const auto doRows = [&](int y0, int y1) {
    std::vector<double> d2(static_cast<std::size_t>(rw));
    for (int y = y0; y < y1; ++y) {
      rowDistances(s, f, y, r.x0, r.x1, d2);
      float* out = map.row(y);
      for (int x = r.x0; x < r.x1; ++x) {
        const double w = brushWeight(s, std::sqrt(d2[std::size_t(x - r.x0)]));
        if (w > 0.0) out[x] = float(fn(x, y, w, double(out[x])));
      }
    }
  };
  if (r.area() < kSerialArea) {
    doRows(r.y0, r.y1);
    return !rows.cancelled();
  }
  return rows.forRows(r.y1 - r.y0, [&](int a, int b) { doRows(r.y0 + a, r.y0 + b); });
}

// The surface at a world point (clamped to the world), bilinear, in map units.
double sampleAt(const Heightmap& m, StrokePoint p) {
  const Frame f(m);
  const double gx = std::clamp(p.x / f.h, 0.0, double(f.ww - 1)), gy = std::clamp(p.y / f.h, 0.0, double(f.wh - 1));
  const int ix = std::min(int(gx), f.ww - 2), iy = std::min(int(gy), f.wh - 2);
  const double tx = gx - ix, ty = gy - iy;
  // On a tile the point lies in the window (the node's reach covers it); clamped only in a halo that is cut.
  const int lx = std::clamp(ix - f.ox, 0, m.width() - 2), ly = std::clamp(iy - f.oy, 0, m.height() - 2);
  const double a = m.at(lx, ly), b = m.at(lx + 1, ly), c = m.at(lx, ly + 1), d = m.at(lx + 1, ly + 1);
  return (a + (b - a) * tx) * (1.0 - ty) + (c + (d - c) * tx) * ty;
}

// A Gaussian blur (sigma metres, truncated at 3 sigma or kMaxBlurTaps samples, edges clamped to the map) of `m` over `r`: row-major,
// r's width. Reads up to 3 sigma beyond r.
bool blurRect(const Heightmap& m, const SampleRect& r, double sigma, RowRunner& rows, std::vector<float>& out) {
  const double h = m.spacingMetres();
  const int k = blurTaps(sigma, h);
  const int rw = r.x1 - r.x0, rh = r.y1 - r.y0;
  out.assign(std::size_t(rw) * std::size_t(rh), 0.0f);
  std::vector<double> g(std::size_t(2 * k + 1));
  double sum = 0.0;
  for (int i = -k; i <= k; ++i) sum += g[std::size_t(i + k)] = std::exp(-0.5 * (i * h / sigma) * (i * h / sigma));
  for (double& v : g) v /= sum;
  const int ya = std::max(0, r.y0 - k), yb = std::min(m.height(), r.y1 + k);
  std::vector<double> tmp(std::size_t(rw) * std::size_t(yb - ya));
  const auto run = [&](int n, auto&& body) {
    if ((long long)n * rw * (2 * k + 1) < kSerialArea * 8) {
      body(0, n);
      return !rows.cancelled();
    }
    return rows.forRows(n, body);
  };
  const bool ok = run(yb - ya, [&](int a, int b) {
    for (int y = ya + a; y < ya + b; ++y) {
      const float* in = m.row(y);
      for (int x = r.x0; x < r.x1; ++x) {
        double v = 0.0;
        for (int i = -k; i <= k; ++i) v += g[std::size_t(i + k)] * in[std::clamp(x + i, 0, m.width() - 1)];
        tmp[std::size_t(y - ya) * std::size_t(rw) + std::size_t(x - r.x0)] = v;
      }
    }
  });
  if (!ok) return false;
  return run(rh, [&](int a, int b) {
    for (int y = r.y0 + a; y < r.y0 + b; ++y)
      for (int x = 0; x < rw; ++x) {
        double v = 0.0;
        for (int i = -k; i <= k; ++i)
          v += g[std::size_t(i + k)] * tmp[std::size_t(std::clamp(y + i, ya, yb - 1) - ya) * std::size_t(rw) + std::size_t(x)];
        out[std::size_t(y - r.y0) * std::size_t(rw) + std::size_t(x)] = float(v);
      }
  });
}

// Gradient noise in -1..1 (Perlin's, eight gradients, quintic fade), unit feature size.
double gradientNoise(double x, double y, std::uint64_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = std::int64_t(fx), iy = std::int64_t(fy);
  const double tx = x - fx, ty = y - fy;
  const auto grad = [&](std::int64_t cx, std::int64_t cy, double dx, double dy) {
    const std::uint64_t hsh = mix64(seed ^ (std::uint64_t(cx) * 0x9e3779b97f4a7c15ull) ^ (std::uint64_t(cy) * 0xc2b2ae3d27d4eb4full));
    constexpr double s = std::numbers::sqrt2 / 2.0;
    constexpr double gx[8] = {1, -1, 0, 0, s, -s, s, -s}, gy[8] = {0, 0, 1, -1, s, s, -s, -s};
    const int g = int(hsh >> 61);
    return gx[g] * dx + gy[g] * dy;
  };
  const auto fade = [](double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); };
  const double u = fade(tx), v = fade(ty);
  const double n00 = grad(ix, iy, tx, ty), n10 = grad(ix + 1, iy, tx - 1.0, ty);
  const double n01 = grad(ix, iy + 1, tx, ty - 1.0), n11 = grad(ix + 1, iy + 1, tx - 1.0, ty - 1.0);
  const double n = (n00 + (n10 - n00) * u) * (1.0 - v) + (n01 + (n11 - n01) * u) * v;
  return std::clamp(n * std::numbers::sqrt2, -1.0, 1.0);
}

// Slope in degrees of `m` (normalised heights) at (x, y): central differences, one-sided at the map's edges.
double slopeDegrees(const Heightmap& m, int x, int y, double metresPerUnit) {
  const int xa = std::max(x - 1, 0), xb = std::min(x + 1, m.width() - 1);
  const int ya = std::max(y - 1, 0), yb = std::min(y + 1, m.height() - 1);
  const double h = m.spacingMetres();
  const double gx = (double(m.at(xb, y)) - m.at(xa, y)) * metresPerUnit / (double(xb - xa) * h);
  const double gy = (double(m.at(x, yb)) - m.at(x, ya)) * metresPerUnit / (double(yb - ya) * h);
  return std::atan(std::hypot(gx, gy)) * (180.0 / std::numbers::pi);
}

}  // namespace

bool applySculptStroke(const Stroke& s, const Heightmap& base, double maxH, Heightmap& map, RowRunner& rows) {
  const SampleRect r = strokeFootprint(s, map);
  if (r.empty()) return true;
  const double k = s.strength;
  const Frame f(map);
  switch (s.brush) {
    case Brush::Raise: {
      const double dz = s.strength / maxH;
      return sweep(s, map, r, rows, [&](int, int, double w, double v) { return v + w * dz; });
    }
    case Brush::Smooth: {
      std::vector<float> blur;
      if (!blurRect(map, r, s.scale, rows, blur)) return false;
      const std::size_t rw = std::size_t(r.x1 - r.x0);
      return sweep(s, map, r, rows, [&](int x, int y, double w, double v) {
        return std::lerp(v, double(blur[std::size_t(y - r.y0) * rw + std::size_t(x - r.x0)]), w * k);
      });
    }
    case Brush::Flatten: {
      const double target = s.height ? *s.height / maxH : sampleAt(map, s.points.front());
      return sweep(s, map, r, rows, [&](int, int, double w, double v) { return std::lerp(v, target, w * k); });
    }
    case Brush::Roughen: {
      const std::uint64_t seed = strokeSeed(s);
      const double amp = s.strength / maxH, inv = 1.0 / s.scale;
      return sweep(s, map, r, rows, [&](int x, int y, double w, double v) {
        return v + w * amp * gradientNoise(double(f.ox + x) * f.h * inv, double(f.oy + y) * f.h * inv, seed);
      });
    }
    case Brush::Ramp: {
      const StrokePoint a = s.points.front(), b = s.points.back();
      const double za = s.height ? *s.height / maxH : sampleAt(map, a);
      const double zb = s.height2 ? *s.height2 / maxH : sampleAt(map, b);
      const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
      const double inv = len2 > 0.0 ? 1.0 / len2 : 0.0;
      return sweep(s, map, r, rows, [&](int x, int y, double w, double v) {
        const double px = double(f.ox + x) * f.h, py = double(f.oy + y) * f.h;
        const double t = std::clamp(((px - a.x) * dx + (py - a.y) * dy) * inv, 0.0, 1.0);
        return std::lerp(v, za + (zb - za) * t, w * k);
      });
    }
    case Brush::Erase:
      return sweep(s, map, r, rows, [&](int x, int y, double w, double v) {
        return std::lerp(v, double(base.row(y)[x]), w * k);
      });
    default:
      return true;  // not a sculpt brush (validateStroke refuses it)
  }
}

bool applyPaintStroke(const Stroke& s, const Heightmap& base, double maxH, Heightmap& mask, RowRunner& rows) {
  const SampleRect r = strokeFootprint(s, mask);
  if (r.empty()) return true;
  const double k = s.strength;
  const auto clamp01 = [](double v) { return std::clamp(v, 0.0, 1.0); };
  switch (s.brush) {
    case Brush::Paint:
      return sweep(s, mask, r, rows, [&](int, int, double w, double v) { return clamp01(std::lerp(v, 1.0, w * k)); });
    case Brush::Erase:
      return sweep(s, mask, r, rows, [&](int, int, double w, double v) { return clamp01(std::lerp(v, 0.0, w * k)); });
    case Brush::Smooth: {
      std::vector<float> blur;
      if (!blurRect(mask, r, s.scale, rows, blur)) return false;
      const std::size_t rw = std::size_t(r.x1 - r.x0);
      return sweep(s, mask, r, rows, [&](int x, int y, double w, double v) {
        return clamp01(std::lerp(v, double(blur[std::size_t(y - r.y0) * rw + std::size_t(x - r.x0)]), w * k));
      });
    }
    case Brush::FillHeight:
      return sweep(s, mask, r, rows, [&](int x, int y, double w, double v) {
        const double z = double(base.row(y)[x]) * maxH;
        return z >= s.low && z <= s.high ? clamp01(std::lerp(v, 1.0, w * k)) : v;
      });
    case Brush::FillSlope:
      return sweep(s, mask, r, rows, [&](int x, int y, double w, double v) {
        const double a = slopeDegrees(base, x, y, maxH);
        return a >= s.low && a <= s.high ? clamp01(std::lerp(v, 1.0, w * k)) : v;
      });
    default:
      return true;  // not a paint brush
  }
}

bool applySculptStrokes(std::span<const Stroke> strokes, const Heightmap& base, double maxH, Heightmap& map,
                        RowRunner& rows) {
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (rows.cancelled() || !applySculptStroke(strokes[i], base, maxH, map, rows)) return false;
    if ((i & 63) == 63) rows.report(float(i + 1) / float(strokes.size()));
  }
  return true;
}

bool applyPaintStrokes(std::span<const Stroke> strokes, const Heightmap& base, double maxH, Heightmap& mask,
                       RowRunner& rows) {
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (rows.cancelled() || !applyPaintStroke(strokes[i], base, maxH, mask, rows)) return false;
    if ((i & 63) == 63) rows.report(float(i + 1) / float(strokes.size()));
  }
  return true;
}

}  // namespace orogen::sculpt
