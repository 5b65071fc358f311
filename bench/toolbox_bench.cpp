#include <array>
// Toolbox node benchmarks at 1025² and 4097²: each node alone (run() on a prepared input, without the
// evaluator's allocation and stats), with 1 and 2 threads.
//   build-*/bench/toolbox_bench --benchmark_filter='Blur' --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "core/document.hpp"
#include "core/hash.hpp"
#include "core/node.hpp"
#include "core/parallel.hpp"

namespace {

using namespace orogen;

// A bumpy input in [0, 1] with a 10 km extent (2.44 m spacing at 4097², 9.77 m at 1025²).
const Heightmap& input(int size, int which = 0) {
  static std::map<std::pair<int, int>, std::unique_ptr<Heightmap>> cache;
  auto& slot = cache[{size, which}];
  if (!slot) {
    slot = std::make_unique<Heightmap>(size, size, WorldExtent{10000.0, 2000.0});
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const double u = double(x) / (size - 1), v = double(y) / (size - 1);
        const double g = double(mix64(std::uint64_t(which) * 7919u + std::uint64_t(y) * 100003u + std::uint64_t(x)) >> 40) /
                         16777216.0;
        slot->at(x, y) = float(0.5 + 0.3 * std::sin(9.0 * u + which) * std::cos(7.0 * v) + 0.05 * g);
      }
  }
  return *slot;
}

// Runs node `type` with its default parameters, then `key` = `value` if given.
void runType(benchmark::State& state, const char* type, const char* key = nullptr, double value = 0.0) {
  const int size = int(state.range(0));
  const int threads = int(state.range(1));
  const NodeType* t = NodeRegistry::instance().find(type);
  if (!t) {
    state.SkipWithError("node type not registered");
    return;
  }
  ParamSet params(t->schema());
  if (key && !params.set(key, value)) {
    state.SkipWithError("bad parameter");
    return;
  }
  TerrainSettings terrain;
  terrain.width = terrain.height = size;
  const Heightmap& a = input(size, 0);
  const Heightmap& b = input(size, 1);
  Heightmap out(size, size, a.extent());
  RowRunner rows(threads);
  NodeRunContext ctx{params, terrain, 1, &a, &b, rows};
  for (auto _ : state) {
    auto st = t->run(ctx, std::array<orogen::Heightmap*, 1>{&out});
    benchmark::DoNotOptimize(out.data().data());
    if (!st) state.SkipWithError("run failed");
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(size) * size);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int s : {1025, 4097})
    for (int th : {1, 2}) b->Args({s, th});
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

#define TOOLBOX_BENCH(NAME, ...)                                              \
  void BM_##NAME(benchmark::State& state) { runType(state, __VA_ARGS__); } \
  BENCHMARK(BM_##NAME)->Apply(sizes)

// Shapes
TOOLBOX_BENCH(Radial, "radial");
TOOLBOX_BENCH(LinearGradient, "linear-gradient");
// Filters
TOOLBOX_BENCH(Clamp, "clamp");
TOOLBOX_BENCH(Remap, "remap");
TOOLBOX_BENCH(Normalise, "normalise");
TOOLBOX_BENCH(Invert, "invert");
TOOLBOX_BENCH(Power, "power");
TOOLBOX_BENCH(Curve, "curve");
TOOLBOX_BENCH(WhiteNoise, "white-noise");
TOOLBOX_BENCH(Quantise, "quantise");
TOOLBOX_BENCH(HeightMask, "height-mask");
TOOLBOX_BENCH(SlopeMask, "slope-mask");
// Blur at radius 8 px: 8 * spacing metres (the target: 4097² at 8 px <= 80 ms with both cores).
void BM_Blur8px(benchmark::State& state) {
  const double spacing = 10000.0 / double(state.range(0) - 1);
  runType(state, "blur", "radius", 8.0 * spacing);
}
BENCHMARK(BM_Blur8px)->Apply(sizes);
TOOLBOX_BENCH(Blur100m, "blur", "radius", 100.0);
TOOLBOX_BENCH(Sharpen, "sharpen");
// Combiners
TOOLBOX_BENCH(Mix, "mix");
TOOLBOX_BENCH(Lerp, "lerp");
TOOLBOX_BENCH(Add, "add");
TOOLBOX_BENCH(Subtract, "subtract");
TOOLBOX_BENCH(Multiply, "multiply");
TOOLBOX_BENCH(Min, "min");
TOOLBOX_BENCH(Max, "max");
TOOLBOX_BENCH(Join, "join");

// Generators
TOOLBOX_BENCH(Simplex8, "simplex");
TOOLBOX_BENCH(Simplex1, "simplex", "octaves", 1);
TOOLBOX_BENCH(ValueNoise8, "value-noise");
TOOLBOX_BENCH(ValueNoise1, "value-noise", "octaves", 1);
TOOLBOX_BENCH(WorleyF1, "worley");
TOOLBOX_BENCH(WorleyF2MinusF1, "worley", "value", 2);
TOOLBOX_BENCH(Voronoi, "voronoi");
TOOLBOX_BENCH(VoronoiCones, "voronoi", "mode", 1);
TOOLBOX_BENCH(Warp, "warp");
// Reference in the same run: the core's fBm with one octave (issue 7: Worley F1 within 3x of it).
TOOLBOX_BENCH(FbmOctave1Reference, "fbm", "octaves", 1);

}  // namespace
