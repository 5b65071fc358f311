// Particle hydraulic and thermal erosion benchmarks. Run (Release):
//   build/bench/erosion_particle_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// BM_Hydraulic1M/1025/T: 1,000,000 droplets on a 1025^2, 10 km x 2000 m analytic terrain, T threads, with
// the default parameters except maxLifetime = 30 samples and radius = 3 samples, which makes the work per
// droplet equal to the baseline's (Lague's defaults: 30 steps, radius 3).
// BM_HydraulicBaseline/1025: the faithful scalar port of Lague's Erosion.cs (bench/erosion_baseline.hpp),
// one thread, same map and droplet count (its brush tables are built once, outside the timing).
// BM_Thermal50/4097/T: 50 thermal iterations at 35 degrees on a 4097^2 version of the same terrain.
// The input copy before each run is not timed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>

#include "erosion_baseline.hpp"
#include "core/erosion/hydraulic.hpp"
#include "core/erosion/thermal.hpp"
#include "core/parallel.hpp"

namespace {

using orogen::Heightmap;

// Smooth ridges and valleys defined in world metres: 6 rotated octaves of sin * cos.
Heightmap terrain(int n) {
  Heightmap h(n, n, orogen::WorldExtent{10000.0, 2000.0});
  const double s = h.spacingMetres();
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double wx = x * s, wz = y * s;
      double v = 0.45, a = 0.22, lambda = 5000.0;
      for (int o = 0; o < 6; ++o) {
        const double ang = 0.7 * o, u = wx * std::cos(ang) - wz * std::sin(ang), w = wx * std::sin(ang) + wz * std::cos(ang);
        v += a * std::sin(6.283185307 * u / lambda + o) * std::cos(6.283185307 * w / lambda + 0.5 * o);
        a *= 0.45;
        lambda *= 0.5;
      }
      h.at(x, y) = float(v);
    }
  return h;
}

const Heightmap& cached(int n) {
  static Heightmap h1025 = terrain(1025);
  if (n == 1025) return h1025;
  static Heightmap h4097 = terrain(4097);
  return h4097;
}

void BM_Hydraulic1M(benchmark::State& state) {
  const int n = int(state.range(0));
  const Heightmap& src = cached(n);
  Heightmap h = src;
  orogen::erosion::HydraulicParams p;
  p.dropletsPerKm2 = 1e6 / (src.extent().sizeMetres * src.depthMetres() * 1e-6);
  p.maxLifetime = 30.0 * src.spacingMetres();
  p.radiusMetres = 3.0 * src.spacingMetres();
  orogen::RowRunner rows(int(state.range(1)));
  for (auto _ : state) {
    state.PauseTiming();
    std::memcpy(h.data().data(), src.data().data(), src.sampleCount() * sizeof(float));
    state.ResumeTiming();
    auto r = orogen::erosion::hydraulic(p, h, {}, rows);
    if (!r) state.SkipWithError(r.error().message().c_str());
    benchmark::DoNotOptimize(h.data().data());
  }
}
BENCHMARK(BM_Hydraulic1M)->Args({1025, 1})->Args({1025, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_HydraulicBaseline(benchmark::State& state) {
  const int n = int(state.range(0));
  const Heightmap& src = cached(n);
  Heightmap h = src;
  orogen::bench::LagueErosion e;
  e.initialize(n);
  for (auto _ : state) {
    state.PauseTiming();
    std::memcpy(h.data().data(), src.data().data(), src.sampleCount() * sizeof(float));
    e.reseed();
    state.ResumeTiming();
    e.erode(h.data().data(), n, 1000000);
    benchmark::DoNotOptimize(h.data().data());
  }
}
BENCHMARK(BM_HydraulicBaseline)->Arg(1025)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Thermal50(benchmark::State& state) {
  const int n = int(state.range(0));
  const Heightmap& src = cached(n);
  Heightmap h = src;
  orogen::RowRunner rows(int(state.range(1)));
  const orogen::erosion::ThermalParams p{35.0, 50, 0.5};
  for (auto _ : state) {
    state.PauseTiming();
    std::memcpy(h.data().data(), src.data().data(), src.sampleCount() * sizeof(float));
    state.ResumeTiming();
    auto r = orogen::erosion::thermal(p, h, nullptr, rows);
    if (!r) state.SkipWithError(r.error().message().c_str());
    benchmark::DoNotOptimize(h.data().data());
  }
}
BENCHMARK(BM_Thermal50)->Args({4097, 1})->Args({4097, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
