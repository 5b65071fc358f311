#include "core/terrain_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>

#include "core/parallel.hpp"

namespace orogen::mesh {
namespace {

// RTIN state for one build.
struct Rtin {
  const float* h = nullptr;
  int size = 0;  // grid size 2^n+1
  // Scratch reused across builds on this thread (fresh 4 MB buffers per build cost more in page faults
  // than the whole error pass).
  std::vector<float>& err;
  std::vector<std::uint32_t>& vertexOf;  // grid index -> vertex index + 1 (0 = none); all 0 between builds
  float threshold = 0.0f;  // least error bound, normalised height units
  MeshData* out = nullptr;
  // View-dependent bound (errorPerCell > 0): threshold(m) = max(threshold, errorPerCell * D(m)) with D a
  // lower bound of the eye's distance (in cells) to the terrain around midpoint m, shrunk by kLipschitz times
  // the triangle's leg. A split at m needs splits at the right-angle corners p of both triangles on that
  // hypotenuse (|p - m| = leg / sqrt 2, parent leg = leg * sqrt 2): E(p) >= E(m) by computeErrors, and the
  // shrink makes threshold(p) <= threshold(m) whenever kLipschitz >= (1/sqrt 2) / (sqrt 2 - 1) = 1.707, so
  // the RTIN stays conforming (no cracks) exactly as with one global threshold.
  static constexpr float kLipschitz = 1.75f;
  float errorPerCell = 0.0f;          // normalised height units per cell of distance
  float eyeX = 0.0f, eyeY = 0.0f;     // eye over the grid, in cells
  float eyeAbove = 0.0f;              // eye's height above the highest sample (below the lowest), cells, >= 0

  float thresholdAt(int mx, int my, float legCells) const {
    if (errorPerCell <= 0.0f) return threshold;
    const float dx = float(mx) - eyeX, dy = float(my) - eyeY;
    const float d = std::sqrt(dx * dx + dy * dy + eyeAbove * eyeAbove) - kLipschitz * legCells;
    return std::max(threshold, errorPerCell * d);
  }

  float H(int x, int y) const { return h[std::size_t(y) * std::size_t(size) + std::size_t(x)]; }
  float& E(int x, int y) { return err[std::size_t(y) * std::size_t(size) + std::size_t(x)]; }

  // Level-ordered error pass (finest first), equivalent to martini's reverse triangle order: every midpoint's
  // error is the max of its own interpolation error and those of the midpoints its children split.
  void computeErrors() {
    const int t = size - 1;
    // Every sample but the four corners is some triangle's midpoint and is written before it is read.
    err.resize(std::size_t(size) * std::size_t(size));
    E(0, 0) = E(t, 0) = E(0, t) = E(t, t) = 0.0f;
    for (int s = 2; s <= t; s *= 2) {
      const int hs = s / 2, q = hs / 2;
      // Edge midpoints of the s-grid: hypotenuses of length s along the axes; children: centres of hs-squares.
      for (int y = 0; y <= t; y += hs) {
        const bool horizontalRow = (y % s) == 0;
        for (int x = horizontalRow ? hs : 0; x <= t; x += s) {
          float e;
          if (horizontalRow) {
            e = std::fabs(0.5f * (H(x - hs, y) + H(x + hs, y)) - H(x, y));
            if (q >= 1) {
              if (y - q >= 0) e = std::max({e, E(x - q, y - q), E(x + q, y - q)});
              if (y + q <= t) e = std::max({e, E(x - q, y + q), E(x + q, y + q)});
            }
          } else {
            e = std::fabs(0.5f * (H(x, y - hs) + H(x, y + hs)) - H(x, y));
            if (q >= 1) {
              if (x - q >= 0) e = std::max({e, E(x - q, y - q), E(x - q, y + q)});
              if (x + q <= t) e = std::max({e, E(x + q, y - q), E(x + q, y + q)});
            }
          }
          E(x, y) = e;
        }
      }
      // Square centres of the s-grid: hypotenuse is the diagonal through the (odd, odd)·s corner.
      for (int y = hs; y < t; y += s) {
        const bool oddY = ((y - hs) / s) % 2 == 1;  // square row index parity
        for (int x = hs; x < t; x += s) {
          const bool oddX = ((x - hs) / s) % 2 == 1;
          // Corners: x0 = x-hs (index i), x1 = x+hs (index i+1). The odd-odd corner is at index parity odd.
          const bool mainDiagonal = (oddX == oddY);  // joins (x-hs, y-hs) and (x+hs, y+hs)
          const float interp = mainDiagonal ? 0.5f * (H(x - hs, y - hs) + H(x + hs, y + hs))
                                            : 0.5f * (H(x + hs, y - hs) + H(x - hs, y + hs));
          float e = std::fabs(interp - H(x, y));
          e = std::max({e, E(x - hs, y), E(x + hs, y), E(x, y - hs), E(x, y + hs)});
          E(x, y) = e;
        }
      }
    }
  }

  std::uint32_t vertex(int x, int y) {
    std::uint32_t& v = vertexOf[std::size_t(y) * std::size_t(size) + std::size_t(x)];
    if (v == 0) {
      out->vertices.push_back(std::uint16_t(x));
      out->vertices.push_back(std::uint16_t(y));
      v = std::uint32_t(out->vertices.size() / 2);
    }
    return v - 1;
  }

  // Triangle a, b, c with the right angle at c (hypotenuse a-b).
  void emit(int ax, int ay, int bx, int by, int cx, int cy) {
    const int mx = (ax + bx) / 2, my = (ay + by) / 2;
    const int lx = ax - cx, ly = ay - cy;
    if (std::abs(lx) + std::abs(ly) > 1 && E(mx, my) > thresholdAt(mx, my, std::sqrt(float(lx * lx + ly * ly)))) {
      emit(cx, cy, ax, ay, mx, my);
      emit(bx, by, cx, cy, mx, my);
    } else {
      out->indices.push_back(vertex(ax, ay));
      out->indices.push_back(vertex(bx, by));
      out->indices.push_back(vertex(cx, cy));
    }
  }
};

void buildGrid(const Heightmap& map, int nx, MeshData& out) {
  const int w = map.width(), h = map.height();
  nx = std::clamp(nx, 2, w);
  int ny = nx == w ? h : std::max(2, int(std::lround(double(h - 1) * double(nx - 1) / double(w - 1))) + 1);
  ny = std::min(ny, h);
  std::vector<int> xs(static_cast<std::size_t>(nx)), ys(static_cast<std::size_t>(ny));
  for (int i = 0; i < nx; ++i) xs[std::size_t(i)] = int(std::lround(double(i) * double(w - 1) / double(nx - 1)));
  for (int j = 0; j < ny; ++j) ys[std::size_t(j)] = int(std::lround(double(j) * double(h - 1) / double(ny - 1)));
  out.vertices.resize(std::size_t(nx) * std::size_t(ny) * 2);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = (std::size_t(j) * std::size_t(nx) + std::size_t(i)) * 2;
      out.vertices[k] = std::uint16_t(xs[std::size_t(i)]);
      out.vertices[k + 1] = std::uint16_t(ys[std::size_t(j)]);
    }
  out.indices.resize(std::size_t(nx - 1) * std::size_t(ny - 1) * 6);
  std::size_t k = 0;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const std::uint32_t v00 = std::uint32_t(j * nx + i), v10 = v00 + 1, v01 = v00 + std::uint32_t(nx), v11 = v01 + 1;
      // The diagonal joins the (odd, odd) corner to the (even, even) one.
      const bool main = ((i & 1) == (j & 1));  // corner (i, j) and (i+1, j+1) have equal parity sums
      if (main) {  // diagonal v00-v11
        for (std::uint32_t v : {v00, v11, v10, v00, v01, v11}) out.indices[k++] = v;
      } else {  // diagonal v10-v01
        for (std::uint32_t v : {v10, v01, v00, v10, v11, v01}) out.indices[k++] = v;
      }
    }
}

}  // namespace

bool isRtinSize(int width, int height) {
  if (width != height || width < 3) return false;
  const int t = width - 1;
  return (t & (t - 1)) == 0;
}

Result<MeshOptions> parseMeshResolution(const std::string& text) {
  MeshOptions o;
  if (text.empty() || text == "auto") return o;
  if (text == "full") {
    o.mode = MeshOptions::Mode::Full;
    return o;
  }
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || v < 2 || v > kMaxSize)
    return Error::usage(text + ": expected auto, full or a number of samples N in [2, 16385]");
  o.mode = MeshOptions::Mode::Grid;
  o.gridResolution = int(v);
  return o;
}

MeshData buildTerrainMesh(const Heightmap& map, const MeshOptions& options, float exaggeration) {
  MeshData out;
  out.mapWidth = map.width();
  out.mapHeight = map.height();
  switch (options.mode) {
    case MeshOptions::Mode::Full:
      buildGrid(map, map.width(), out);
      return out;
    case MeshOptions::Mode::Grid:
      buildGrid(map, options.gridResolution, out);
      return out;
    case MeshOptions::Mode::Adaptive:
      break;
  }
  if (!isRtinSize(map.width(), map.height())) {
    buildGrid(map, std::min(map.width(), 257), out);
    return out;
  }
  out.adaptive = true;
  thread_local std::vector<float> errScratch;
  thread_local std::vector<std::uint32_t> vertexScratch;
  Rtin r{nullptr, 0, errScratch, vertexScratch};
  r.h = map.data().data();
  r.size = map.width();
  r.out = &out;
  r.computeErrors();
  const float maxErr = options.maxErrorMetres > 0.0f ? options.maxErrorMetres : kDefaultMaxErrorMetres;
  const float metresPerUnit = float(map.extent().maxHeightMetres) * std::max(std::fabs(exaggeration), 1e-6f);
  r.threshold = maxErr / metresPerUnit;
  if (options.viewErrorPerMetre > 0.0f) {
    const float spacing = float(map.spacingMetres());
    r.errorPerCell = options.viewErrorPerMetre * spacing / metresPerUnit;
    r.eyeX = (options.eyeX + 0.5f * float(map.extent().sizeMetres)) / spacing;
    r.eyeY = (options.eyeZ + 0.5f * float(map.depthMetres())) / spacing;
    const auto [lo, hi] = std::minmax_element(map.data().begin(), map.data().end());
    const float scale = float(map.extent().maxHeightMetres) * exaggeration;  // world metres per unit (signed)
    const float y0 = std::min(*lo * scale, *hi * scale), y1 = std::max(*lo * scale, *hi * scale);
    r.eyeAbove = std::max({0.0f, options.eyeY - y1, y0 - options.eyeY}) / spacing;
  }
  if (r.vertexOf.size() != std::size_t(r.size) * std::size_t(r.size))
    r.vertexOf.assign(std::size_t(r.size) * std::size_t(r.size), 0u);
  out.vertices.reserve(1 << 16);
  out.indices.reserve(1 << 17);
  const int t = r.size - 1;
  r.emit(0, 0, t, t, t, 0);
  r.emit(t, t, 0, 0, 0, t);
  for (std::size_t v = 0; v < out.vertices.size(); v += 2)  // leave the scratch all-zero for the next build
    r.vertexOf[std::size_t(out.vertices[v + 1]) * std::size_t(r.size) + out.vertices[v]] = 0;
  return out;
}

double meshMaxErrorMetres(const Heightmap& map, const MeshData& mesh, RowRunner* rows) {
  const double mh = map.extent().maxHeightMetres;
  const std::size_t triangles = mesh.triangleCount();
  constexpr std::size_t kChunk = 4096;  // triangles per parallel block
  const int chunks = int((triangles + kChunk - 1) / kChunk);
  std::mutex mutex;
  double worst = 0.0;
  const auto body = [&](int c0, int c1) {
    double local = 0.0;
    const std::size_t t1 = std::min(triangles, std::size_t(c1) * kChunk);
    for (std::size_t t = std::size_t(c0) * kChunk; t < t1; ++t) {
      std::int64_t x[3], y[3];
      double hv[3];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = mesh.indices[t * 3 + std::size_t(k)];
        x[k] = mesh.vertices[std::size_t(v) * 2];
        y[k] = mesh.vertices[std::size_t(v) * 2 + 1];
        hv[k] = map.at(int(x[k]), int(y[k]));
      }
      // Barycentric weights n_k / det in exact integer arithmetic: a sample on an edge or a vertex is inside
      // (a vertex gets weights 1, 0, 0 exactly, so its height is exact).
      const std::int64_t det = (y[1] - y[2]) * (x[0] - x[2]) + (x[2] - x[1]) * (y[0] - y[2]);
      if (det == 0) continue;  // degenerate: holds no sample of its own
      const std::int64_t sign = det > 0 ? 1 : -1;
      const auto [xlo, xhi] = std::minmax({x[0], x[1], x[2]});
      const auto [ylo, yhi] = std::minmax({y[0], y[1], y[2]});
      for (std::int64_t sy = ylo; sy <= yhi; ++sy) {
        const float* row = map.row(int(sy));
        for (std::int64_t sx = xlo; sx <= xhi; ++sx) {
          const std::int64_t n0 = (y[1] - y[2]) * (sx - x[2]) + (x[2] - x[1]) * (sy - y[2]);
          const std::int64_t n1 = (y[2] - y[0]) * (sx - x[2]) + (x[0] - x[2]) * (sy - y[2]);
          const std::int64_t n2 = det - n0 - n1;
          if (n0 * sign < 0 || n1 * sign < 0 || n2 * sign < 0) continue;
          const double surface = (double(n0) * hv[0] + double(n1) * hv[1] + double(n2) * hv[2]) / double(det);
          local = std::max(local, std::fabs(double(row[sx]) - surface));
        }
      }
    }
    std::lock_guard lock(mutex);
    worst = std::max(worst, local);
  };
  if (rows)
    rows->forRows(chunks, body);
  else
    body(0, chunks);
  return worst * mh;
}

MeshData buildErrorBoundedMesh(const Heightmap& map, double maxErrorMetres, RowRunner* rows, double* measuredMetres) {
  const auto finish = [&](MeshData m, double measured) {
    if (measuredMetres) *measuredMetres = measured;
    return m;
  };
  if (!isRtinSize(map.width(), map.height()) || !(maxErrorMetres > 0.0)) {
    MeshOptions full;
    full.mode = MeshOptions::Mode::Full;
    MeshData m = buildTerrainMesh(map, full);
    const double measured = meshMaxErrorMetres(map, m, rows);
    return finish(std::move(m), measured);
  }
  // The RTIN's errors depend on the heights only: computed once; each threshold below only re-emits, exactly
  // as buildTerrainMesh(Adaptive, maxErrorMetres = threshold) would.
  thread_local std::vector<float> errScratch;
  thread_local std::vector<std::uint32_t> vertexScratch;
  Rtin r{nullptr, 0, errScratch, vertexScratch};
  r.h = map.data().data();
  r.size = map.width();
  r.computeErrors();
  if (r.vertexOf.size() != std::size_t(r.size) * std::size_t(r.size))
    r.vertexOf.assign(std::size_t(r.size) * std::size_t(r.size), 0u);
  const float metresPerUnit = float(map.extent().maxHeightMetres);
  const auto emitAt = [&](double thresholdMetres) {
    MeshData out;
    out.mapWidth = map.width();
    out.mapHeight = map.height();
    out.adaptive = true;
    r.out = &out;
    r.threshold = float(thresholdMetres) / metresPerUnit;
    const int t = r.size - 1;
    r.emit(0, 0, t, t, t, 0);
    r.emit(t, t, 0, 0, 0, t);
    for (std::size_t v = 0; v < out.vertices.size(); v += 2)  // leave the scratch all-zero again
      r.vertexOf[std::size_t(out.vertices[v + 1]) * std::size_t(r.size) + out.vertices[v]] = 0;
    r.out = nullptr;
    return out;
  };
  // The RTIN's own bound lets nested errors add up (see the header): halve its threshold until every sample
  // is within the bound, then bisect twice between that threshold and the failing one above it (fewer
  // vertices); the full grid (exact) as the last resort.
  double threshold = maxErrorMetres, failed = 0.0;
  for (int round = 0; round < 12 && float(threshold) > 0.0f; ++round) {
    MeshData m = emitAt(threshold);
    double measured = meshMaxErrorMetres(map, m, rows);
    if (measured > maxErrorMetres) {
      failed = threshold;
      threshold *= 0.5;
      continue;
    }
    for (int step = 0; step < 2 && failed > 0.0; ++step) {
      const double mid = 0.5 * (threshold + failed);
      MeshData looser = emitAt(mid);
      const double e = meshMaxErrorMetres(map, looser, rows);
      if (e <= maxErrorMetres) {
        threshold = mid;
        m = std::move(looser);
        measured = e;
      } else {
        failed = mid;
      }
    }
    return finish(std::move(m), measured);
  }
  MeshOptions full;
  full.mode = MeshOptions::Mode::Full;
  MeshData m = buildTerrainMesh(map, full);
  const double measured = meshMaxErrorMetres(map, m, rows);
  return finish(std::move(m), measured);
}

}  // namespace orogen::mesh
