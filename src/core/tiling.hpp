// Tiles: one world, cut into N x M tiles that are evaluated as separate jobs (orogen generate --tiles N,M
// --tile I,J; orogen plan writes the jobs for GNU parallel, Slurm or Kubernetes). See docs/tiles.md.
//
// The world is the document's terrain: sizeMetres wide, worldWidth x worldHeight samples (the document's
// size, or N x (S - 1) + 1 samples with a tile size S). Adjacent tiles share their edge samples, as engines
// expect: tile (i, j) covers world columns [x0, x0 + width - 1] where x0 = floor(i * (W - 1) / N).
//
// Each node type declares its reach (NodeType::reach()): Local nodes depend on the sample's world position
// only; Radius nodes on samples within reachSamples(); Global nodes on the whole input. A tile is evaluated
// on its window: the tile grown by a halo (the sum of the plan's radii, plus overlapSamples when a global node
// runs), clipped to the world, then cropped. Without global nodes that is bit-identical to the same window of
// the whole-world evaluation. With them, tiles are evaluated with overlapping windows (pass 1) and a seam pass
// (pass 2) blends each tile with its neighbours' overlaps, so shared edges agree exactly. The plan covers
// every node a job evaluates: what the terrain, the exported ports and the material masks read.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/port_ref.hpp"

namespace orogen {

// The largest world a tile plan may describe (samples on a side); a single evaluated map stays within
// kMaxSize.
inline constexpr int kMaxWorldSize = 1048577;

struct TileGrid {
  int tilesX = 1, tilesY = 1;          // N, M
  int worldWidth = 0, worldHeight = 0;  // samples of the whole world
};

// A rectangle of world samples (a tile, or a tile's evaluated window).
struct TileRect {
  int x0 = 0, y0 = 0;
  int width = 0, height = 0;
  bool operator==(const TileRect&) const = default;
};

// The grid for `tilesX` x `tilesY` tiles of the document's world. tileSize > 0: every tile has that many
// samples on a side and the world N x (S - 1) + 1 by M x (S - 1) + 1 (the document's size is replaced).
// Usage errors name what is allowed: zero tiles, more tiles than samples, a world past kMaxWorldSize, a tile
// past kMaxSize.
Result<TileGrid> makeTileGrid(const TerrainSettings& terrain, int tilesX, int tilesY, int tileSize = 0);

// The document with the grid's world size (its terrain's width and height), the one tile jobs evaluate.
Document worldDocument(const Document& document, const TileGrid& grid);

// Tile (i, j): i counts west to east (0..N-1), j north to south (0..M-1). Usage error outside the grid.
Result<TileRect> tileRect(const TileGrid& grid, int i, int j);

// How a document's tiles are evaluated.
struct TilingPlan {
  int haloSamples = 0;        // samples the window extends past the tile on each side (before clipping)
  bool needsSeamPass = false;  // a global node runs: pass 1 (overlaps) then pass 2 (seam blend)
  int overlapSamples = 0;     // with a seam pass: the overlap band each side (part of haloSamples)
  std::vector<std::string> globalNodes;  // ids of the global nodes that run
  std::vector<std::string> rangeNodes;   // ids of the range nodes that run (they need the world's range)
};
// overlap <= 0: the default overlap for global nodes: the largest direct reach among them
// (NodeType::reachSamples(): a droplet's lifetime and brush, thermal's steps, the coast's band); at least 32
// samples, at most the smallest tile's side - 2. A global node without a bounded reach (reachSamples() 0:
// stream power, drainage, filling, rivers, paths, L-systems) has no default: with more than one tile, a usage
// error that gives the error measured for its type (docs/tiles.md) and asks for an explicit overlap, which
// accepts approximate tiles.
// The plan covers every node the job evaluates: what the terrain (the last node), each of `outputs` (the
// --export ports) and each material layer's mask reads, so an exported blur gets its halo and an exported
// diamond-square is refused like a terrain one.
// Usage error for a node type that cannot be tiled at all, naming it, or for an output naming no node.
Result<TilingPlan> planTiling(const Document& document, const TileGrid& grid, int overlap = 0,
                              std::span<const PortRef> outputs = {});

// The window tile (i, j) is evaluated on: its rect grown by plan.haloSamples, clipped to the world.
TileRect tileWindow(const TileGrid& grid, const TilingPlan& plan, const TileRect& tile);

}  // namespace orogen
