#include "core/tiling.hpp"

#include <algorithm>
#include <string>

#include "core/materials/materials.hpp"
#include "core/node.hpp"

namespace orogen {

namespace {
// First sample of part k of `parts` along an axis of `samples` (shared edges: part k ends where k+1 starts).
int partStart(int samples, int parts, int k) { return int(std::int64_t(samples - 1) * k / parts); }
// The smallest and largest part's samples (parts differ by at most one).
int smallestPart(int samples, int parts) { return (samples - 1) / parts + 1; }
int largestPart(int samples, int parts) { return int((std::int64_t(samples - 1) + parts - 1) / parts) + 1; }

// Global types without a bounded reach (NodeType::reachSamples() 0: drainage, filling, strokes and paths
// graded over the whole world): how far their seam-pass tiles were from the whole world at a quarter tile of
// overlap, the old default (bench/tile_closeness.sh, docs/tiles.md "How close to the whole world").
std::string measuredTileError(std::string_view type) {
  struct Measured {
    std::string_view type, rmse, max, where;
  };
  static constexpr Measured kMeasured[] = {
      {"stream-power", "12.6", "54", "river-valleys, 257², 2x2 tiles, overlap 32"},
      {"fill", "4.1", "25", "fbm, 257², 2x2 tiles, overlap 32"},
      {"rivers", "4.0", "25", "fbm, 257², 2x2 tiles, overlap 32"},
      {"lsystem", "8.5", "16", "fbm, 257², 2x2 tiles, overlap 32"},
      {"path", "1.5", "15", "fbm, 257², 2x2 tiles, overlap 32"},
  };
  if (type == "flow")
    return "its height passes through exactly, its flow port is off by RMSE 1.2 % of its range (fbm, 97x71, "
           "3x2 tiles, overlap 31)";
  for (const Measured& m : kMeasured)
    if (m.type == type)
      return "RMSE " + std::string(m.rmse) + " % of the relief, up to " + std::string(m.max) +
             " % at a sample (" + std::string(m.where) + ")";
  return "not measured";
}
}  // namespace

Result<TileGrid> makeTileGrid(const TerrainSettings& terrain, int tilesX, int tilesY, int tileSize) {
  if (tilesX < 1 || tilesY < 1)
    return Error::usage("--tiles " + std::to_string(tilesX) + "," + std::to_string(tilesY) +
                        ": must be at least 1,1 tiles");
  TileGrid g;
  g.tilesX = tilesX;
  g.tilesY = tilesY;
  if (tileSize != 0) {
    if (tileSize < kMinSize || tileSize > kMaxSize)
      return Error::usage("--tile-size " + std::to_string(tileSize) + ": must be between " +
                          std::to_string(kMinSize) + " and " + std::to_string(kMaxSize));
    const std::int64_t w = std::int64_t(tilesX) * (tileSize - 1) + 1, h = std::int64_t(tilesY) * (tileSize - 1) + 1;
    if (w > kMaxWorldSize || h > kMaxWorldSize)
      return Error::usage("--tiles " + std::to_string(tilesX) + "," + std::to_string(tilesY) + " of --tile-size " +
                          std::to_string(tileSize) + " make a world of " + std::to_string(w) + "x" +
                          std::to_string(h) + " samples: at most " + std::to_string(kMaxWorldSize) + " on a side");
    g.worldWidth = int(w);
    g.worldHeight = int(h);
  } else {
    g.worldWidth = terrain.width;
    g.worldHeight = terrain.height;
  }
  // Each tile needs at least 2 samples on a side: (W - 1) / N >= 1.
  if (tilesX > g.worldWidth - 1 || tilesY > g.worldHeight - 1)
    return Error::usage("--tiles " + std::to_string(tilesX) + "," + std::to_string(tilesY) + ": a world of " +
                        std::to_string(g.worldWidth) + "x" + std::to_string(g.worldHeight) +
                        " samples has room for at most " + std::to_string(g.worldWidth - 1) + "," +
                        std::to_string(g.worldHeight - 1) + " tiles");
  if (largestPart(g.worldWidth, tilesX) > kMaxSize || largestPart(g.worldHeight, tilesY) > kMaxSize)
    return Error::usage("--tiles " + std::to_string(tilesX) + "," + std::to_string(tilesY) + ": tiles of a " +
                        std::to_string(g.worldWidth) + "x" + std::to_string(g.worldHeight) +
                        " world would exceed " + std::to_string(kMaxSize) + " samples on a side: use more tiles");
  return g;
}

Document worldDocument(const Document& document, const TileGrid& grid) {
  Document world = document;
  world.terrain.width = grid.worldWidth;
  world.terrain.height = grid.worldHeight;
  return world;
}

Result<TileRect> tileRect(const TileGrid& grid, int i, int j) {
  if (i < 0 || i >= grid.tilesX || j < 0 || j >= grid.tilesY)
    return Error::usage("--tile " + std::to_string(i) + "," + std::to_string(j) + ": must be within 0,0 and " +
                        std::to_string(grid.tilesX - 1) + "," + std::to_string(grid.tilesY - 1));
  TileRect r;
  r.x0 = partStart(grid.worldWidth, grid.tilesX, i);
  r.y0 = partStart(grid.worldHeight, grid.tilesY, j);
  r.width = partStart(grid.worldWidth, grid.tilesX, i + 1) - r.x0 + 1;
  r.height = partStart(grid.worldHeight, grid.tilesY, j + 1) - r.y0 + 1;
  return r;
}

Result<TilingPlan> planTiling(const Document& document, const TileGrid& grid, int overlap,
                              std::span<const PortRef> outputs) {
  TilingPlan plan;
  // What the job evaluates: the terrain, every requested output and every material layer's mask source.
  std::vector<std::string> roots;
  if (const Node* terrainNode = document.outputNode()) roots.push_back(terrainNode->id);  // Document::output
  for (const PortRef& ref : outputs) {
    if (!document.findNode(ref.node))
      return Error::usage("output '" + ref.text() + "': no node '" + ref.node + "' in this document");
    roots.push_back(ref.node);
  }
  for (const PortRef& ref : materialMaskOutputs(document)) roots.push_back(ref.node);
  const auto used = [&](const Node& n) {
    for (const std::string& root : roots)
      if (n.id == root || document.dependsOn(root, n.id)) return true;
    return false;
  };
  const double spacing = document.terrain.sizeMetres / double(grid.worldWidth - 1);
  std::int64_t halo = 0, globalReach = 0;
  const Node* unbounded = nullptr;  // the first global node without a bounded reach
  for (const Node& n : document.nodes) {
    if (!n.enabled || !n.type || !used(n)) continue;
    if (const std::string_view why = n.type->untileable(); !why.empty())
      return Error::usage("node '" + n.id + "' (" + std::string(n.type->type()) + ") cannot be tiled: " +
                          std::string(why));
    switch (n.type->reach()) {
      case Reach::Local: break;
      case Reach::Radius: halo += n.type->reachSamples(n.params, spacing); break;
      case Reach::Range: plan.rangeNodes.push_back(n.id); break;
      case Reach::Global: {
        plan.globalNodes.push_back(n.id);
        const int reach = n.type->reachSamples(n.params, spacing);
        if (reach <= 0 && !unbounded) unbounded = &n;
        globalReach = std::max<std::int64_t>(globalReach, reach);
        break;
      }
    }
  }
  if (!plan.globalNodes.empty()) {
    plan.needsSeamPass = grid.tilesX * grid.tilesY > 1;
    // The smallest tile's side; the seam blend needs overlap <= side - 2 (only direct neighbours overlap).
    const int side = std::min(smallestPart(grid.worldWidth, grid.tilesX), smallestPart(grid.worldHeight, grid.tilesY));
    // A node whose reach has no bound is only approximated by any overlap: no default, the user opts in.
    if (unbounded && plan.needsSeamPass && overlap <= 0)
      return Error::usage(
          "node '" + unbounded->id + "' (" + std::string(unbounded->type->type()) +
          ") reaches the whole world, so its tiles differ from the whole world (measured: " +
          measuredTileError(unbounded->type->type()) + "; docs/tiles.md): give --overlap N (at most " +
          std::to_string(std::max(1, side - 2)) +
          " samples here; more is closer) to accept approximate tiles, or evaluate the world whole");
    // Default: the global nodes' direct reach (a droplet's path); at least 32. (A quarter tile when none has
    // one: only for a single tile, where no seam pass runs.)
    const std::int64_t fallback = globalReach > 0 ? globalReach : side / 4;
    const std::int64_t want = overlap > 0 ? overlap : std::max<std::int64_t>(32, fallback);
    plan.overlapSamples = int(std::max<std::int64_t>(0, std::min<std::int64_t>(want, side - 2)));
    halo += plan.overlapSamples;
  }
  // Material layers measure slopes one sample each way: a window one sample wider gives the tile's edge
  // samples the whole world's slopes (splat maps).
  if (!document.materials.empty()) halo += 1;
  plan.haloSamples = int(std::min<std::int64_t>(halo, kMaxWorldSize));
  return plan;
}

TileRect tileWindow(const TileGrid& grid, const TilingPlan& plan, const TileRect& tile) {
  const int h = plan.haloSamples;
  const int x0 = std::max(0, tile.x0 - h), y0 = std::max(0, tile.y0 - h);
  const int x1 = std::min(grid.worldWidth - 1, tile.x0 + tile.width - 1 + h);
  const int y1 = std::min(grid.worldHeight - 1, tile.y0 + tile.height - 1 + h);
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace orogen
