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

// The resident memory of an `orogen generate` process before its maps: /usr/bin/time -f %M of
// `orogen generate --preset fbm --size 33 -o x.tif` on the Debian 12 build machine peaked at 11.6-11.9 MiB
// (5 runs, 1 and 2 threads); requests add 12 MiB to the evaluation's estimate. (GDAL, loaded on first use by
// --geotiff, is not counted: measure it again once GeoTIFF export is in.)
constexpr std::uint64_t kBaseRssBytes = std::uint64_t(12) << 20;
enum class Runner { Parallel, Slurm, K8s };

struct Job {
  int pass = 1;  // 1: the tile (or its overlap, with a seam pass); 2: the seam pass
  int i = 0, j = 0;
  TileRect rect, window;
  std::uint64_t memoryBytes = 0;  // the evaluation and the file (memoryNeed), without the process's base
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
  std::uint64_t textHash = 0, contentKey = 0;
  std::vector<Job> pass1, pass2;
  std::uint64_t maxJobBytes = 0;
  std::uint64_t requestBytes() const { return maxJobBytes + kBaseRssBytes; }
  std::uint64_t requestMiB() const { return (requestBytes() + (1u << 20) - 1) >> 20; }
  int jobsPerPass() const { return grid.tilesX * grid.tilesY; }
  fs::path projectFile() const { return dir / "project.xml"; }
  fs::path tilesDir() const { return dir / "tiles"; }
  fs::path overlapsDir() const { return dir / "overlaps"; }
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
