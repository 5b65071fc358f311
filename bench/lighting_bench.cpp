// Sun shadows and ambient occlusion (issue 14). Targets: shadow + AO together for 1025^2 <= 60 ms on two
// cores, 4097^2 <= 1 s. Run (Release):
//   build/bench/lighting_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// Arguments: {size, threads}. The terrain is an 8-octave fBm over 10 km, 2000 m high (the default document);
// the sun at azimuth 135, elevation 25; AO with 8 directions and a 200 m radius (20 samples at 1025: a
// coarse grid of factor 2; 82 samples at 4097: factor 6).
#include <benchmark/benchmark.h>

#include <map>
#include <utility>

#include "core/heightmap.hpp"
#include "core/lighting/lighting.hpp"
#include "core/noise/fractal.hpp"
#include "core/parallel.hpp"

namespace {

constexpr double kRadiusMetres = 200.0;
constexpr double kAzimuth = 135.0, kElevation = 25.0;

const orogen::Heightmap& terrain(int n) {
  static std::map<int, orogen::Heightmap> maps;
  auto it = maps.find(n);
  if (it != maps.end()) return it->second;
  orogen::noise::FractalSettings s;
  s.kind = orogen::noise::FractalKind::Fbm;
  s.octaves = 8;
  s.frequencyPerKm = 0.3;
  s.seed = 1;
  orogen::Heightmap map(n, n);
  orogen::RowRunner rows(0);
  rows.forRows(n, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) orogen::noise::fractalRow(s, map.spacingMetres(), y, n, map.row(y));
  });
  return maps.emplace(n, std::move(map)).first->second;
}

void BM_SunShadow(benchmark::State& state) {
  const orogen::Heightmap& map = terrain(int(state.range(0)));
  for (auto _ : state) {
    auto s = orogen::lighting::sunShadow(map, map.spacingMetres(), map.extent().maxHeightMetres, kAzimuth,
                                         kElevation, int(state.range(1)));
    benchmark::DoNotOptimize(s.data().data());
  }
}

void BM_AmbientOcclusion(benchmark::State& state) {
  const orogen::Heightmap& map = terrain(int(state.range(0)));
  for (auto _ : state) {
    auto a = orogen::lighting::ambientOcclusion(map, map.spacingMetres(), map.extent().maxHeightMetres,
                                                kRadiusMetres, 8, int(state.range(1)));
    benchmark::DoNotOptimize(a.data().data());
  }
}

void BM_ShadowAndAO(benchmark::State& state) {
  const orogen::Heightmap& map = terrain(int(state.range(0)));
  for (auto _ : state) {
    auto s = orogen::lighting::sunShadow(map, map.spacingMetres(), map.extent().maxHeightMetres, kAzimuth,
                                         kElevation, int(state.range(1)));
    auto a = orogen::lighting::ambientOcclusion(map, map.spacingMetres(), map.extent().maxHeightMetres,
                                                kRadiusMetres, 8, int(state.range(1)));
    benchmark::DoNotOptimize(s.data().data());
    benchmark::DoNotOptimize(a.data().data());
  }
}

// The most expensive radius at full resolution: kAoMaxSteps samples (150 m at 1025, 39 m at 4097).
// Arguments: {size, threads, radius in metres}.
void BM_AmbientOcclusionFullResolution(benchmark::State& state) {
  const orogen::Heightmap& map = terrain(int(state.range(0)));
  for (auto _ : state) {
    auto a = orogen::lighting::ambientOcclusion(map, map.spacingMetres(), map.extent().maxHeightMetres,
                                                double(state.range(2)), 8, int(state.range(1)));
    benchmark::DoNotOptimize(a.data().data());
  }
}
BENCHMARK(BM_AmbientOcclusionFullResolution)
    ->Args({1025, 1, 150})->Args({1025, 2, 150})->Args({4097, 2, 39})->UseRealTime()->Unit(benchmark::kMillisecond);

// Wall time (the targets are wall-clock on two cores).
#define OROGEN_LIGHTING_ARGS \
  ->Args({1025, 1})->Args({1025, 2})->Args({4097, 1})->Args({4097, 2})->UseRealTime()->Unit(benchmark::kMillisecond)
BENCHMARK(BM_SunShadow) OROGEN_LIGHTING_ARGS;
BENCHMARK(BM_AmbientOcclusion) OROGEN_LIGHTING_ARGS;
BENCHMARK(BM_ShadowAndAO) OROGEN_LIGHTING_ARGS;

}  // namespace
