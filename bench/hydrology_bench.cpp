// Hydrology (src/core/hydrology): depression filling, drainage area, rivers. Run (Release):
//   ./build/bench/hydrology_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// On fixtures::noiseTerrain(SIZE, 1, 4, 8): 8 octaves of value noise, 10 km x 2000 m, full of closed pits.
// BM_FillFlow/SIZE/THREADS: what a fill node followed by a flow node (d8) computes: copy, fill with epsilon,
//   D8 routing of the filled surface, drainage area and the flow port.
// BM_FillPriorityQueueBaseline/SIZE: the plain std::priority_queue Priority-Flood + epsilon (fill_baseline.hpp).
// BM_Fill, BM_Breach, BM_FlowMfd, BM_Rivers: the single steps, for reference.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>

#include "../tests/core/terrain_fixtures.hpp"
#include "core/hydrology/fill.hpp"
#include "core/hydrology/flow.hpp"
#include "core/hydrology/rivers.hpp"
#include "fill_baseline.hpp"

namespace {
using namespace orogen;

const Heightmap& terrain(int size) {
  static std::map<int, Heightmap> cache;
  auto it = cache.find(size);
  if (it == cache.end()) it = cache.emplace(size, fixtures::noiseTerrain(size, 1, 4.0, 8)).first;
  return it->second;
}

void BM_FillFlow(benchmark::State& state) {
  const int size = int(state.range(0));
  RowRunner rows(int(state.range(1)));
  const Heightmap& input = terrain(size);
  // The maps come from the evaluator's pool in a document: allocated once here, as they would be recycled.
  Heightmap filled(size, size, input.extent()), flow(size, size, input.extent());
  int pits = 0;
  for (auto _ : state) {
    std::copy(input.data().begin(), input.data().end(), filled.data().begin());
    int st;
    {
      erosion::FlowGraphLease g;  // as the fill node does
      st = hydrology::fillDepressions(filled, true, *g, rows) ? 1 : 0;
      pits = g->pitsResolved;
    }
    HugeVector<double> cells;  // as the flow node does
    auto sf = hydrology::drainageCells(filled, {}, cells, rows);
    hydrology::flowMap(cells, flow, rows);
    benchmark::DoNotOptimize(st);
    benchmark::DoNotOptimize(sf);
    benchmark::DoNotOptimize(flow.data().data());
  }
  state.counters["pits"] = pits;
}
BENCHMARK(BM_FillFlow)->Args({1025, 1})->Args({1025, 2})->Args({4097, 1})->Args({4097, 2})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FillPriorityQueueBaseline(benchmark::State& state) {
  const Heightmap& input = terrain(int(state.range(0)));
  Heightmap filled(input.width(), input.height(), input.extent());
  for (auto _ : state) {
    std::copy(input.data().begin(), input.data().end(), filled.data().begin());
    bench::priorityFloodFill(filled, true);
    benchmark::DoNotOptimize(filled.data().data());
  }
}
BENCHMARK(BM_FillPriorityQueueBaseline)->Arg(1025)->Arg(4097)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Fill(benchmark::State& state) {
  RowRunner rows(int(state.range(1)));
  const Heightmap& input = terrain(int(state.range(0)));
  Heightmap filled(input.width(), input.height(), input.extent());  // a pooled map in a document
  for (auto _ : state) {
    std::copy(input.data().begin(), input.data().end(), filled.data().begin());
    auto st = hydrology::fillDepressions(filled, true, rows);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_Fill)->Args({4097, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Breach(benchmark::State& state) {
  RowRunner rows(int(state.range(1)));
  const Heightmap& input = terrain(int(state.range(0)));
  Heightmap breached(input.width(), input.height(), input.extent());
  for (auto _ : state) {
    std::copy(input.data().begin(), input.data().end(), breached.data().begin());
    auto st = hydrology::breachDepressions(breached, rows);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_Breach)->Args({4097, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FlowMfd(benchmark::State& state) {
  RowRunner rows(int(state.range(1)));
  const Heightmap& input = terrain(int(state.range(0)));
  hydrology::FlowParams p;
  p.method = hydrology::FlowMethod::Mfd;
  for (auto _ : state) {
    HugeVector<double> cells;
    auto st = hydrology::drainageCells(input, p, cells, rows);
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_FlowMfd)->Args({1025, 2})->Args({4097, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Rivers(benchmark::State& state) {
  RowRunner rows(int(state.range(1)));
  const Heightmap& input = terrain(int(state.range(0)));
  Heightmap mask(input.width(), input.height(), input.extent()), water = mask, h = mask;
  for (auto _ : state) {
    std::copy(input.data().begin(), input.data().end(), h.data().begin());
    auto r = hydrology::carveRivers({}, h, {&mask, &water}, rows);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Rivers)->Args({1025, 2})->Args({4097, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
