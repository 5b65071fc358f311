#include "core/tile_eval.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace orogen {

namespace {
// The coarse pass: the range nodes and what feeds them (not, say, the erosion after a normalise), on the whole
// world at most coarseSize on its long side, the other side in proportion (both at least 2).
struct RangePass {
  Document upstream;
  EvalOptions options;
};
RangePass rangePass(const Document& document, const TileGrid& grid, const TilingPlan& plan, int coarseSize,
                    int threads) {
  const int longSide = std::max(grid.worldWidth, grid.worldHeight);
  const int target = std::max(kMinSize, std::min({coarseSize, longSide, kMaxSize}));
  RangePass pass{document, {}};
  Document& upstream = pass.upstream;
  upstream.nodes.clear();
  upstream.materials.clear();
  for (const Node& n : document.nodes)
    for (const std::string& id : plan.rangeNodes)
      if (n.id == id || document.dependsOn(id, n.id)) {
        upstream.nodes.push_back(n);
        break;
      }
  // Its terrain: the last node it keeps (a range node or one feeding one: needed anyway), as before the
  // output was explicit; the named outputs may name nodes it left out.
  upstream.output = upstream.nodes.empty() ? PortRef{} : PortRef{upstream.nodes.back().id, {}};
  upstream.namedOutputs.clear();
  EvalOptions& opt = pass.options;
  opt.threads = threads;
  opt.recordInputRanges = true;
  for (const std::string& id : plan.rangeNodes) opt.outputs.push_back(PortRef{id, {}});
  if (target == longSide) {
    opt.width = grid.worldWidth;
    opt.height = grid.worldHeight;
  } else {
    const double scale = double(target - 1) / double(longSide - 1);
    opt.width = std::max(kMinSize, int(std::lround(double(grid.worldWidth - 1) * scale)) + 1);
    opt.height = std::max(kMinSize, int(std::lround(double(grid.worldHeight - 1) * scale)) + 1);
  }
  return pass;
}
}  // namespace

Result<WorldRanges> worldRanges(const Document& document, const TileGrid& grid, const TilingPlan& plan,
                                int coarseSize, int threads) {
  WorldRanges ranges;
  if (plan.rangeNodes.empty()) return ranges;
  RangePass pass = rangePass(document, grid, plan, coarseSize, threads);
  auto r = evaluate(pass.upstream, pass.options);
  if (!r) return std::move(r).error();
  return std::move(r->inputRanges);
}

Result<MemoryEstimate> worldRangesMemory(const Document& document, const TileGrid& grid, const TilingPlan& plan,
                                         int coarseSize) {
  if (plan.rangeNodes.empty()) return MemoryEstimate{};
  RangePass pass = rangePass(document, grid, plan, coarseSize, 0);
  return estimateMemory(pass.upstream, pass.options);
}

Result<EvalResult> evaluateTileWindow(const Document& document, const TileGrid& grid, const TilingPlan& plan,
                                      const TileRect& tile, const WorldRanges& ranges, EvalOptions options) {
  options.width = options.height = 0;
  options.window = tileWindow(grid, plan, tile);
  options.worldRanges = ranges;
  return evaluate(worldDocument(document, grid), options);
}

Heightmap cropTo(const Heightmap& map, const TileRect& rect) {
  WorldExtent e = map.extent();
  e.worldWidth = map.worldWidth();
  e.worldHeight = map.worldHeight();
  e.originX = rect.x0;
  e.originY = rect.y0;
  Heightmap out(rect.width, rect.height, e, Heightmap::Uninitialised{});
  const int dx = rect.x0 - map.originX(), dy = rect.y0 - map.originY();
  for (int y = 0; y < rect.height; ++y)
    std::memcpy(out.row(y), map.row(y + dy) + dx, std::size_t(rect.width) * sizeof(float));
  return out;
}

namespace {
// 1 inside [lo, hi], falling linearly to 0 at `overlap` + 1 samples outside.
double axisWeight(int v, int lo, int hi, int overlap) {
  const int d = v < lo ? lo - v : (v > hi ? v - hi : 0);
  return std::max(0.0, 1.0 - double(d) / double(overlap + 1));
}
}  // namespace

Result<Heightmap> blendSeams(const TileRect& tile, int overlap, std::span<const OverlapWindow> windows,
                             const WorldExtent& extent) {
  Heightmap out(tile.width, tile.height, extent, Heightmap::Uninitialised{});
  std::vector<double> sum(std::size_t(tile.width)), weight(std::size_t(tile.width));
  std::vector<float> buf;
  for (int y = 0; y < tile.height; ++y) {
    const int wy = tile.y0 + y;
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(weight.begin(), weight.end(), 0.0);
    for (const OverlapWindow& w : windows) {
      const double ay = axisWeight(wy, w.tile.y0, w.tile.y0 + w.tile.height - 1, overlap);
      if (ay <= 0.0 || wy < w.window.y0 || wy >= w.window.y0 + w.window.height) continue;
      // The columns of this tile where the window has weight.
      const int x0 = std::max({tile.x0, w.window.x0, w.tile.x0 - overlap});
      const int x1 = std::min({tile.x0 + tile.width - 1, w.window.x0 + w.window.width - 1,
                               w.tile.x0 + w.tile.width - 1 + overlap});
      if (x1 < x0) continue;
      buf.resize(std::size_t(x1 - x0 + 1));
      OROGEN_TRY(w.readRow(wy, x0, x1 - x0 + 1, buf.data()));
      for (int x = x0; x <= x1; ++x) {
        const double a = ay * axisWeight(x, w.tile.x0, w.tile.x0 + w.tile.width - 1, overlap);
        if (a <= 0.0) continue;
        sum[std::size_t(x - tile.x0)] += a * double(buf[std::size_t(x - x0)]);
        weight[std::size_t(x - tile.x0)] += a;
      }
    }
    float* dst = out.row(y);
    for (int x = 0; x < tile.width; ++x) {
      if (weight[std::size_t(x)] <= 0.0)
        return Error("seam pass: no window covers world sample " + std::to_string(tile.x0 + x) + "," +
                     std::to_string(wy) + " (a neighbour's overlap is missing)");
      dst[x] = float(sum[std::size_t(x)] / weight[std::size_t(x)]);
    }
  }
  return out;
}

}  // namespace orogen
