// One tile of a tiled world, as `orogen generate --tiles N,M --tile I,J` runs it (core/tiling.hpp, docs/tiles.md):
// the flags, the job they describe, and its passes. A document with only local, radius and range nodes needs
// one pass per tile. One with a global node (erosion, hydrology) needs two: pass 1 (`--pass overlap`) writes
// the tile's window with its overlap band to the overlap folder; pass 2 (`--pass seam`), once the tile's
// neighbours have run pass 1, blends the overlaps so shared edges agree exactly, and writes the tile.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/tile_eval.hpp"
#include "core/tiling.hpp"
#include "io/tile_pack.hpp"

namespace orogen::app {

struct TileArgs {
  std::string tiles;        // --tiles N,M
  std::string tile;         // --tile I,J
  int tileSize = 0;         // --tile-size S (0: the document's size is the world's)
  int overlap = 0;          // --overlap K (0: the default)
  std::string pass;         // --pass overlap|seam (empty: one pass)
  std::string overlapDir;   // --overlap-dir DIR
  int rangePassSize = kRangePassSize;  // --range-pass-size N
  std::string tileNaming;   // --tile-naming unreal|unity|godot (io/tile_pack.hpp)
  std::string rangesFile;   // --ranges FILE: the coarse range pass's result (orogen plan's DIR/ranges.json)
};
void addTileOptions(CLI::App& cmd, TileArgs& args);
// "A,B" as two integers (--tiles N,M, --tile I,J; generate and plan): a usage error "FLAG TEXT: expected FORM".
Result<std::pair<int, int>> parseIntPair(const std::string& flag, const std::string& text, const std::string& form);
bool tilesRequested(const TileArgs& args);

enum class TilePass { Single, Overlap, Seam };

struct TileJob {
  TileGrid grid;
  TilingPlan plan;
  int i = 0, j = 0;
  TileRect rect;    // the tile
  TileRect window;  // what pass 1 (or the single pass) evaluates
  TilePass pass = TilePass::Single;
  std::filesystem::path overlapDir;
  Document world;   // the document with the world's size
  std::uint64_t contentKey = 0;  // of this tile's samples (the window's key, the tile, the pass)
  int rangePassSize = kRangePassSize;
  io::TileEngine engine = io::TileEngine::None;  // --tile-naming
  // The Range nodes' world ranges: from --ranges FILE, else from the coarse range pass, run by prepareTileJob
  // (all cores); none for a document without Range nodes, or for a seam pass without --ranges (it evaluates
  // nothing). They are part of contentKey, so tiles of other ranges are stale.
  WorldRanges ranges;
  bool rangesKnown = false;
};

// The ranges file (`orogen plan` writes DIR/ranges.json once, every job reads it with --ranges): the ranges of
// every Range node, keyed to the world (its document, grid and range pass size), so a file of another
// document or grid is refused. JSON: {"kind": "world-ranges", "world_key", "range_pass_size",
// "ranges": {NODE: [MIN, MAX]}}, floats written so that they read back bit-identical.
std::uint64_t rangesWorldKey(const Document& world, const TileGrid& grid, int rangePassSize);
std::string rangesFileText(const Document& world, const TileGrid& grid, int rangePassSize, const WorldRanges& ranges);
// A usage error (exit 2) naming FILE for a missing, malformed or foreign file, or one whose nodes are not
// exactly `plan`'s Range nodes.
Result<WorldRanges> readRangesFile(const std::filesystem::path& file, const Document& world, const TileGrid& grid,
                                   const TilingPlan& plan, int rangePassSize);

// Checks the flags against the document (usage errors, exit 2: what is allowed) and describes the job.
// `outputs`: the ports the job exports besides the terrain (--export): the plan covers what they read too
// (planTiling()), so their windows get their halos and an untileable node feeding one is refused.
Result<TileJob> prepareTileJob(const TileArgs& args, const Document& document,
                               const std::vector<PortRef>& outputs = {});

// --tile-naming: `-o DIR/NAME` names the pack; the tile's file is DIR/ + the engine's name for it, written
// with the engine's options (format, bits, byte order, flip; the user's --bits, --flip-y, --big-endian and
// --normalise are refused with it), and DIR/NAME.pack.json describes the whole pack (every job writes the same).
struct EngineOutput {
  std::filesystem::path file;
  io::HeightExportOptions options;  // `base` with the engine's settings
};
Result<EngineOutput> engineOutput(const TileJob& job, const std::string& output, const io::HeightExportOptions& base);

// Evaluates the tile's window (with the job's world ranges when the plan has Range nodes).
Result<EvalResult> evaluateTileJob(const TileJob& job, EvalOptions options);

// What generate runs for the job: pass 2 blends the overlaps (no evaluation); pass 1 evaluates the window and
// writes it to the overlap folder; one pass evaluates and cuts the tile (and its requested ports) out of the
// window, which it keeps (the material layers' weights are computed over it).
struct TileRun {
  EvalResult result;  // the tile (pass 1: the window)
  std::shared_ptr<const Heightmap> window;  // one pass: the evaluated window
  std::vector<std::shared_ptr<const Heightmap>> windowOutputs;
};
Result<TileRun> runTileJob(const TileJob& job, const EvalOptions& options);

// Pass 1's file: DIR/overlap_I_J.f32 (the window's samples, float32 little-endian, rows north to south) and
// DIR/overlap_I_J.json (grid, tile, window, the job's content key), both written atomically.
std::filesystem::path overlapFile(const std::filesystem::path& dir, int i, int j);
Status writeOverlap(const TileJob& job, const Heightmap& window);

// Pass 2: the tile from its own and its neighbours' overlaps (runtime error naming a missing or stale one).
Result<Heightmap> seamTile(const TileJob& job);

}  // namespace orogen::app
