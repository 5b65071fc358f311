// orogen stitch DIR -o world.vrt|world.tif: a mosaic of the georeferenced GeoTIFF tiles in DIR (docs/gis.md).
//
//   .vrt: a GDAL VRT mosaic (GDALBuildVRT) that references the tiles (relative paths when they sit below the
//         VRT's folder); no samples are copied.
//   .tif: one float32 GeoTIFF (GDALTranslate of that mosaic; GDAL streams it, so memory stays small, and the
//         file is refused beforehand when its uncompressed size exceeds the free disk space).
//
// Tiles are DIR's *.tif/*.tiff files in name order; they must all be north-up and share one pixel size and one
// CRS (else one line naming the first two files that differ). Tiles that share their edge samples overlap by one
// pixel and agree there, so the mosaic is the whole world. Exit 0 ok, 1 runtime error (files), 2 bad usage.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/commands.hpp"
#include "core/system_memory.hpp"
#include "io/atomic_file.hpp"
#include "io/file_util.hpp"
#include "io/gdal_plugin.hpp"

namespace orogen::app {
namespace fs = std::filesystem;
namespace {

struct StitchArgs {
  std::string dir;
  std::string output;
};

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// "\rstitching  42%" on stderr, only on a terminal.
struct Progress {
  bool enabled = ::isatty(2) == 1;
  int last = -1;
  void update(double f) {
    const int pct = std::clamp(int(f * 100.0), 0, 100);
    if (!enabled || pct == last) return;
    last = pct;
    std::fprintf(stderr, "\rstitching %3d%%\033[K", pct);
    std::fflush(stderr);
  }
  ~Progress() {
    if (enabled && last >= 0) std::fprintf(stderr, "\r\033[K");
  }
};

Result<std::vector<fs::path>> listTiles(const fs::path& dir, const fs::path& output) {
  std::error_code ec;
  std::vector<fs::path> tiles;
  const fs::path outAbs = fs::absolute(output, ec).lexically_normal();
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = io::lowerExtension(e.path());
    if (ext != ".tif" && ext != ".tiff") continue;
    if (!e.is_regular_file(ec)) continue;
    if (fs::absolute(e.path(), ec).lexically_normal() == outAbs) continue;  // an earlier stitch into DIR
    tiles.push_back(e.path());
  }
  if (ec) return Error(dir.string() + ": cannot list the folder: " + ec.message());
  std::sort(tiles.begin(), tiles.end());
  return tiles;
}

// One pixel size, one CRS, north-up, for every tile.
Status checkTiles(const std::vector<fs::path>& tiles) {
  std::optional<io::GdalRasterInfo> first;
  for (const fs::path& t : tiles) {
    auto info = io::gdalInfo(t);
    if (!info) return std::move(info).error();
    const auto& gt = info->geoTransform;
    if (!info->hasGeoTransform) return Error(t.string() + ": not georeferenced (no geotransform)");
    if (gt[2] != 0.0 || gt[4] != 0.0 || gt[5] >= 0.0)
      return Error(t.string() + ": not a north-up raster (rotated or south-up geotransform)");
    if (!first) {
      first = std::move(*info);
      continue;
    }
    const auto& g0 = first->geoTransform;
    const auto differs = [](double a, double b) { return std::fabs(a - b) > 1e-9 * std::max(std::fabs(a), std::fabs(b)); };
    if (differs(gt[1], g0[1]) || differs(gt[5], g0[5]))
      return Error("tiles " + tiles.front().string() + " and " + t.string() + " have different pixel sizes (" +
                   number(g0[1]) + "x" + number(-g0[5]) + " and " + number(gt[1]) + "x" + number(-gt[5]) + ")");
    if (info->crsWkt != first->crsWkt)
      return Error("tiles " + tiles.front().string() + " and " + t.string() + " have different CRSs (" +
                   (first->crsName.empty() ? "none" : first->crsName) + " and " +
                   (info->crsName.empty() ? "none" : info->crsName) + ")");
  }
  return {};
}

int run(const StitchArgs& a) {
  const fs::path dir(a.dir), out(a.output);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return reportError(Error::usage(a.dir + ": not a folder"));
  if (a.output.empty()) return reportError(Error::usage("nothing to write: give -o WORLD.vrt or WORLD.tif"));
  const std::string ext = io::lowerExtension(out);
  const bool toTif = ext == ".tif" || ext == ".tiff";
  if (ext != ".vrt" && !toTif)
    return reportError(Error::usage("-o " + a.output + ": the mosaic is a .vrt (GDAL VRT) or a .tif (one GeoTIFF)"));
  const fs::path outDir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(outDir, ec))
    return reportError(Error("-o " + a.output + ": folder " + outDir.string() + " does not exist"));
  auto tiles = listTiles(dir, out);
  if (!tiles) return reportError(tiles.error());
  if (tiles->empty()) return reportError(Error::usage(a.dir + ": no .tif tiles in this folder"));
  if (auto st = checkTiles(*tiles); !st) return reportError(st.error());

  Progress progress;
  if (!toTif) {
    auto st = io::writePathAtomically(out, [&](const fs::path& tmp) { return io::gdalBuildVrt(tmp, *tiles); });
    if (!st) return reportError(st.error());
    return 0;
  }
  // The mosaic as a VRT beside the output (so its relative paths hold), streamed into one GeoTIFF.
  fs::path vrt = out;
  vrt += ".tmp-mosaic-" + std::to_string(::getpid()) + ".vrt";
  struct Remove {
    fs::path p;
    ~Remove() {
      std::error_code e;
      fs::remove(p, e);
    }
  } removeVrt{vrt};
  if (auto st = io::gdalBuildVrt(vrt, *tiles); !st) return reportError(st.error());
  auto info = io::gdalInfo(vrt);
  if (!info) return reportError(info.error());
  const std::uint64_t bytes = std::uint64_t(info->width) * std::uint64_t(info->height) * 4u;
  // GDAL streams the mosaic through its block cache: the file needs disk, not memory. Its uncompressed size is
  // the bound (deflate usually halves it). OROGEN_TEST_FREE_BYTES stands in for the free space in tests.
  std::uint64_t freeBytes = fs::space(outDir, ec).available;
  if (ec) freeBytes = UINT64_MAX;
  if (const char* t = std::getenv("OROGEN_TEST_FREE_BYTES")) freeBytes = std::strtoull(t, nullptr, 10);
  if (bytes > freeBytes)
    return reportError(Error("-o " + a.output + ": the mosaic is " + std::to_string(info->width) + "x" +
                             std::to_string(info->height) + " float32, " + std::to_string(bytes) + " bytes (" +
                             formatBytes(bytes) + ") uncompressed, and " + outDir.string() + " has " +
                             std::to_string(freeBytes) + " bytes free"));
  const int threads = int(std::max(1u, std::thread::hardware_concurrency()));
  auto st = io::writePathAtomically(out, [&](const fs::path& tmp) {
    return io::gdalTranslateToGeoTiff(vrt, tmp, threads, [&](double f) { progress.update(f); });
  });
  if (!st) return reportError(st.error());
  return 0;
}

}  // namespace

Subcommand addStitchCommand(CLI::App& root) {
  auto args = std::make_shared<StitchArgs>();
  CLI::App* cmd = root.add_subcommand(
      "stitch", "Mosaic the georeferenced GeoTIFF tiles of a folder into a GDAL VRT or one GeoTIFF (see docs/gis.md)");
  cmd->add_option("dir", args->dir, "Folder of GeoTIFF tiles (*.tif, same pixel size and CRS)")->required();
  cmd->add_option("-o,--output", args->output, "Output: WORLD.vrt (a VRT mosaic) or WORLD.tif (one float32 GeoTIFF)");
  return {cmd, [args]() -> int { return run(*args); }};
}

}  // namespace orogen::app
