// Heightmap and mesh export (issue 26): a mesh export should take about as long as a heightmap export of the
// same terrain (OBJ as long as its text allows). Run (Release):
//   build/bench/io_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// Arguments: {size, threads}. The terrain is an 8-octave fBm over 10 km, 2000 m high (the default document).
// Each iteration is a whole exportHeightmap() call as `orogen generate -o x.EXT` makes it: the file and its
// sidecar, written atomically (temporary file, fsync, rename) into a temporary folder. BM_ExportGlbRtin is
// the error-bounded mesh (HeightExportOptions::meshErrorMetres = 1 m).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "core/heightmap.hpp"
#include "core/noise/fractal.hpp"
#include "core/parallel.hpp"
#include "io/export.hpp"

namespace {
namespace fs = std::filesystem;

const orogen::Heightmap& terrain(int n) {
  static std::map<int, orogen::Heightmap> maps;
  auto it = maps.find(n);
  if (it != maps.end()) return it->second;
  orogen::noise::FractalSettings s;
  s.kind = orogen::noise::FractalKind::Fbm;
  s.octaves = 8;
  s.frequencyPerKm = 0.3;
  s.seed = 1;
  orogen::Heightmap map(n, n, orogen::WorldExtent{10000.0, 2000.0});
  orogen::RowRunner rows(0);
  rows.forRows(n, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) orogen::noise::fractalRow(s, map.spacingMetres(), y, n, map.row(y));
  });
  return maps.emplace(n, std::move(map)).first->second;
}

fs::path folder() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / ("orogen-io-bench-" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

void exportAs(benchmark::State& state, const char* ext, double meshError = 0.0) {
  const orogen::Heightmap& map = terrain(int(state.range(0)));
  orogen::RowRunner rows(int(state.range(1)));
  orogen::io::HeightExportOptions opt;
  opt.meshErrorMetres = meshError;
  const fs::path file = folder() / (std::string("x.") + ext);
  for (auto _ : state) {
    auto r = orogen::io::exportHeightmap(map, file, opt, &rows);
    if (!r) state.SkipWithError(r.error().describe().c_str());
  }
  std::error_code ec;
  state.counters["MB"] = double(fs::file_size(file, ec)) / 1e6;
  fs::remove(file, ec);
  fs::remove(orogen::io::sidecarPath(file), ec);
}

void BM_ExportPng(benchmark::State& state) { exportAs(state, "png"); }
void BM_ExportGlb(benchmark::State& state) { exportAs(state, "glb"); }
void BM_ExportObj(benchmark::State& state) { exportAs(state, "obj"); }
void BM_ExportGlbRtin(benchmark::State& state) { exportAs(state, "glb", 1.0); }

void sizes(benchmark::internal::Benchmark* b) {
  b->Args({1025, 2})->Args({2049, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(BM_ExportPng)->Apply(sizes);
BENCHMARK(BM_ExportGlb)->Apply(sizes);
BENCHMARK(BM_ExportObj)->Args({1025, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ExportGlbRtin)->Apply(sizes);

}  // namespace
