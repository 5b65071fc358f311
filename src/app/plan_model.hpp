// orogen plan's model and the files of its runners (internal to src/app: cmd_plan.cpp builds the plan,
// plan_runners.cpp writes the scripts of GNU parallel, Slurm and Kubernetes for it; docs/tiles.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/tiling.hpp"
#include "io/tile_pack.hpp"

namespace orogen::app::plan {
namespace fs = std::filesystem;

// The resident memory of an `orogen generate` process before its maps, /usr/bin/time -f %M on the Debian 12
// build machine (3 runs each, 1 and 2 threads): `generate --preset fbm --size 33 -o x.r16` (or .png, .exr)
// peaked at 11.7-12.3 MiB; with `--geotiff -o x.tif`, which loads GDAL (and its drivers' libraries), at
// 51.1-52.0 MiB. A job that writes GeoTIFF tiles counts both.
constexpr std::uint64_t kBaseRssBytes = std::uint64_t(13) << 20;
constexpr std::uint64_t kGdalRssBytes = std::uint64_t(40) << 20;
// The request is the largest job's estimate (its window's evaluation or its tile's crop and encoding, the
// coarse range pass, the process's base) plus this margin, in percent (docs/tiles.md "Memory per job"):
// per-thread allocator arenas and stacks, the C library's and GDAL's caches the estimate does not model.
constexpr std::uint64_t kRequestMarginPercent = 25;
enum class Runner { Parallel, Slurm, K8s };

struct Job {
  int pass = 1;  // 1: the tile (or its overlap, with a seam pass); 2: the seam pass
  int i = 0, j = 0;
  TileRect rect, window;
  std::uint64_t memoryBytes = 0;  // the evaluation, the crop and the file (memoryNeed), without the base
  std::string output;             // the file it writes; empty for an overlap job
  std::string command;            // the exact shell command
};

struct Plan {
  fs::path dir;  // absolute
  std::string orogen;
  std::string name, format;
  io::TileEngine engine = io::TileEngine::None;  // --tile-naming: the engine names and encodes the tiles
  Runner runner = Runner::Parallel;
  int tileSize = 0, overlapArg = 0, threads = 0;
  TileGrid grid;
  TilingPlan tiling;
  std::string projectText;
  std::string rangesText;  // DIR/ranges.json (recordsRanges())
  std::uint64_t textHash = 0, contentKey = 0;
  std::vector<Job> pass1, pass2;
  std::uint64_t maxJobBytes = 0;
  std::uint64_t baseBytes = kBaseRssBytes;  // + kGdalRssBytes when the jobs write GeoTIFF
  std::uint64_t rangePassBytes = 0;          // a coarse range pass in every job (0: none, or recorded once)
  std::uint64_t estimateBytes() const { return maxJobBytes + baseBytes + rangePassBytes; }
  std::uint64_t requestBytes() const { return estimateBytes() + estimateBytes() * kRequestMarginPercent / 100; }
  std::uint64_t requestMiB() const { return (requestBytes() + (1u << 20) - 1) >> 20; }
  int jobsPerPass() const { return grid.tilesX * grid.tilesY; }
  fs::path projectFile() const { return dir / "project.xml"; }
  fs::path tilesDir() const { return dir / "tiles"; }
  fs::path overlapsDir() const { return dir / "overlaps"; }
  // The Range nodes' world ranges, computed once by orogen plan: every job reads them (--ranges) instead of
  // running the coarse range pass itself.
  fs::path rangesFile() const { return dir / "ranges.json"; }
  bool recordsRanges() const { return !tiling.rangeNodes.empty(); }
};

// ---- shell words (plan_runners.cpp) ------------------------------------------------------------------------
// The placeholders of a word whose tile the command computes (k8s): written as "${I}" and "${J}".
inline constexpr char kTileI = '\x01', kTileJ = '\x02';
// One word for sh: as it is when it needs no quotes, else in single quotes.
std::string shellQuote(std::string_view s);
// The words as one shell line; withTile: kTileI / kTileJ become "${I}" / "${J}".
std::string joinWords(const std::vector<std::string>& words, bool withTile);

// The words of one job after the executable (cmd_plan.cpp): generate on the plan's project, tile (i, j).
std::vector<std::string> jobWords(const Plan& p, int pass, const std::string& i, const std::string& j);

// ---- the runners' files (plan_runners.cpp) -----------------------------------------------------------------
// The jobs' commands (or, with outputs, the files they write), one per line.
std::string lines(const std::vector<Job>& jobs, bool outputs);
std::string parallelScript(const Plan& p);
std::string slurmBatch(const Plan& p);
std::string slurmSubmit(const Plan& p);
std::string k8sJob(const Plan& p, int pass);
std::string k8sSubmit(const Plan& p);

}  // namespace orogen::app::plan
