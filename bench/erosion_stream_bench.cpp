// Stream-power erosion and flow routing (src/core/erosion). Run (Release):
//   ./build/bench/erosion_stream_bench --benchmark_filter='StreamPower|FlowRouting|RouteFlow' --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
// BM_StreamPowerStep/SIZE/THREADS/G: one implicit step (uplift, routing with pits, drainage area, incision,
// diffusion) on a 10 km x 2000 m noise terrain, 20 steps in (rivers formed), default parameters but the
// erosion-deposition G (0: detachment-limited; counter gs: Gauss-Seidel passes of the slowest chunk).
// BM_FlowRouting/SIZE/THREADS, BM_RouteFlowRandom/SIZE/THREADS: routeFlow on raw noise (8 401 pits at 1025²),
// D8 and randomised receivers.
// BM_NonlinearHillslopeStep/SIZE/THREADS: one nonlinear hillslope step (hillslope.hpp), dt 2e4 yr, defaults,
// on the same terrain.
// BM_RelaxSteepFaces/SIZE/THREADS: NonlinearHillslope::relaxSteepFaces at Sc 40°, a visit per sample, on the same
// terrain after one hillslope step (the stream-power finish): each iteration starts from that surface again.
// BM_StreamPowerBaselineStep/SIZE: the serial double-precision fastscapelib port (stream_power_baseline.hpp).
#include <benchmark/benchmark.h>

#include "../tests/core/terrain_fixtures.hpp"
#include "core/erosion/flow_routing.hpp"
#include "core/erosion/hillslope.hpp"
#include "core/erosion/stream_power.hpp"
#include "core/hydrology/fill.hpp"
#include "stream_power_baseline.hpp"

namespace {
using namespace orogen;

Heightmap terrain(int size) { return fixtures::noiseTerrain(size, 1, 4.0, 8); }

void BM_StreamPowerStep(benchmark::State& state) {
  const int size = int(state.range(0));
  RowRunner rows(int(state.range(1)));
  const Heightmap init = terrain(size);
  erosion::StreamPowerParams p;
  p.deposition = double(state.range(2));
  erosion::StreamPowerSolver s(p, size, size, init.spacingMetres());
  for (std::size_t i = 0; i < init.sampleCount(); ++i) s.metres()[i] = double(init.data()[i]) * init.extent().maxHeightMetres;
  for (int k = 0; k < 20; ++k) (void)s.step(rows);
  for (auto _ : state) {
    auto st = s.step(rows);
    benchmark::DoNotOptimize(st);
  }
  state.counters["pits"] = s.pitsResolvedLastStep();
  state.counters["substeps"] = s.diffusionSubsteps();
  state.counters["gs"] = s.depositionIterationsLastStep();
}
BENCHMARK(BM_StreamPowerStep)->Args({1025, 1, 0})->Args({1025, 2, 0})->Args({4097, 1, 0})->Args({4097, 2, 0})
    ->Args({1025, 1, 1})->Args({1025, 2, 1})->Args({4097, 1, 1})->Args({4097, 2, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_NonlinearHillslopeStep(benchmark::State& state) {
  const int size = int(state.range(0));
  RowRunner rows(int(state.range(1)));
  const Heightmap init = terrain(size);
  erosion::NonlinearHillslope s(size, size, init.spacingMetres());
  std::vector<double> h(init.sampleCount());
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = double(init.data()[i]) * init.extent().maxHeightMetres;
  for (auto _ : state) {
    auto st = s.step(h, erosion::HillslopeParams{}, 2.0e4, rows);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_NonlinearHillslopeStep)->Args({1025, 1})->Args({1025, 2})->Args({4097, 2})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RelaxSteepFaces(benchmark::State& state) {
  const int size = int(state.range(0));
  RowRunner rows(int(state.range(1)));
  const Heightmap init = terrain(size);
  erosion::NonlinearHillslope s(size, size, init.spacingMetres());
  std::vector<double> start(init.sampleCount());
  for (std::size_t i = 0; i < start.size(); ++i) start[i] = double(init.data()[i]) * init.extent().maxHeightMetres;
  const double sc = 0.8391;  // tan 40°
  (void)s.step(start, erosion::HillslopeParams{0.2, sc}, 2.0e4, rows);
  std::vector<double> h = start;
  for (auto _ : state) {
    state.PauseTiming();
    h = start;
    state.ResumeTiming();
    auto left = s.relaxSteepFaces(h, sc, h.size(), rows);
    benchmark::DoNotOptimize(left);
  }
}
BENCHMARK(BM_RelaxSteepFaces)->Args({1025, 2})->Args({4097, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StreamPowerBaselineStep(benchmark::State& state) {
  const int size = int(state.range(0));
  const Heightmap init = terrain(size);
  erosion::StreamPowerParams p;
  bench::FastscapeBaseline b(size, size, init.spacingMetres(), p.erodibility, p.m, p.n, p.upliftMetresPerYear);
  // Start from the filled surface (the baseline resolves no pits).
  Heightmap filled = init;
  RowRunner rows(1);
  (void)hydrology::fillDepressions(filled, true, rows);
  for (std::size_t i = 0; i < init.sampleCount(); ++i) b.elevation[i] = double(filled.data()[i]) * init.extent().maxHeightMetres;
  for (int k = 0; k < 3; ++k) b.step(p.timeStepYears);
  for (auto _ : state) b.step(p.timeStepYears);
}
BENCHMARK(BM_StreamPowerBaselineStep)->Arg(1025)->Arg(4097)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FlowRouting(benchmark::State& state) {
  const int size = int(state.range(0));
  RowRunner rows(int(state.range(1)));
  const Heightmap m = terrain(size);
  erosion::FlowGraph g;
  for (auto _ : state) {
    auto st = erosion::routeFlow(m, g, rows);
    benchmark::DoNotOptimize(st);
  }
  state.counters["pits"] = g.pitsResolved;
}
BENCHMARK(BM_FlowRouting)->Args({1025, 1})->Args({1025, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

// The same with randomised receivers (RouteOptions::randomReceivers), a new seed every call as a solver would.
void BM_RouteFlowRandom(benchmark::State& state) {
  const int size = int(state.range(0));
  RowRunner rows(int(state.range(1)));
  const Heightmap m = terrain(size);
  erosion::FlowGraph g;
  erosion::RouteOptions o;
  o.randomReceivers = true;
  for (auto _ : state) {
    ++o.randomSeed;
    auto st = erosion::routeFlow(m, g, rows, o);
    benchmark::DoNotOptimize(st);
  }
  state.counters["pits"] = g.pitsResolved;
}
BENCHMARK(BM_RouteFlowRandom)->Args({1025, 1})->Args({1025, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
