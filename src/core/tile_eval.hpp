// Evaluating tiles (core/tiling.hpp): a tile's window, the coarse pass that gives Range nodes the world's
// input range, cropping, and the seam pass that blends overlapping windows of global documents.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>

#include "core/evaluator.hpp"
#include "core/tiling.hpp"

namespace orogen {

using WorldRanges = std::unordered_map<std::string, std::pair<float, float>>;

// The default side of the coarse pass: the world is evaluated at most this many samples on its long side.
inline constexpr int kRangePassSize = 2049;

// The input range of every Range node of `plan`, from one evaluation of the whole world at most
// `coarseSize` samples on its long side (the world's own size when it is smaller: then exact). Every tile
// gets the same ranges, so their shared edges agree. Empty when the plan has no Range node.
Result<WorldRanges> worldRanges(const Document& document, const TileGrid& grid, const TilingPlan& plan,
                                int coarseSize = kRangePassSize, int threads = 0);

// What that pass holds at its worst moment (estimateMemory() of it; nothing without Range nodes). A tile job
// that runs it keeps those pages (the map pool, the allocator) while it evaluates its window.
Result<MemoryEstimate> worldRangesMemory(const Document& document, const TileGrid& grid, const TilingPlan& plan,
                                         int coarseSize = kRangePassSize);

// Evaluates tile (i, j)'s window (tileWindow()): `options` with its window and world ranges set. The result
// is the whole window; cropTo() cuts the tile out of it.
Result<EvalResult> evaluateTileWindow(const Document& document, const TileGrid& grid, const TilingPlan& plan,
                                      const TileRect& tile, const WorldRanges& ranges, EvalOptions options);

// The samples of world rect `rect` out of `map` (a window that contains it), placed in the world likewise.
Heightmap cropTo(const Heightmap& map, const TileRect& rect);

// The seam pass. One pass-1 window of a tile near the one being finished: its tile, its window, and a reader
// of `count` samples of world row `y` from world column `x` (inside the window).
struct OverlapWindow {
  TileRect tile;
  TileRect window;
  std::function<Status(int y, int x, int count, float* out)> readRow;
};
// Tile `tile` of the final world: at each sample the weighted mean of every window that overlaps it, each
// weighted 1 inside its own tile and falling linearly to 0 over `overlap` samples outside it (per axis,
// multiplied). The windows are summed in the order given (callers sort them by tile), so the job of either
// tile computes a shared edge sample from the same windows in the same order: bit-identical edges.
// `overlap` must be at most the smallest tile's side - 2 (seamOverlap()).
Result<Heightmap> blendSeams(const TileRect& tile, int overlap, std::span<const OverlapWindow> windows,
                             const WorldExtent& extent);

}  // namespace orogen
