#include <array>
// Heightmap core benchmarks (issue 3). Run (Release):
//   build-core/bench/core_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Compare ratios within one run: the baselines below run in the same binary, so the ratios hold on any
// machine.
//
// Baselines: a straightforward scalar double-precision Perlin fBm, as in the original student design:
// Ken Perlin's reference improved noise (permutation table, 3D, evaluated at z = 0), one call per sample
// and octave, one thread; and the same in a 2D double variant (4 corners instead of 8).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "core/evaluator.hpp"
#include "core/noise/fractal.hpp"
#include "core/parallel.hpp"
#include "core/stats.hpp"

namespace {

// ---- baseline: Perlin's reference ImprovedNoise (2002), double precision --------------------------------
struct ReferencePerlin {
  int p[512];
  ReferencePerlin() {
    static const int permutation[256] = {
        151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,  103, 30,
        69,  142, 8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,  0,   26,  197, 62,
        94,  252, 219, 203, 117, 35,  11,  32,  57,  177, 33,  88,  237, 149, 56,  87,  174, 20,  125, 136,
        171, 168, 68,  175, 74,  165, 71,  134, 139, 48,  27,  166, 77,  146, 158, 231, 83,  111, 229, 122,
        60,  211, 133, 230, 220, 105, 92,  41,  55,  46,  245, 40,  244, 102, 143, 54,  65,  25,  63,  161,
        1,   216, 80,  73,  209, 76,  132, 187, 208, 89,  18,  169, 200, 196, 135, 130, 116, 188, 159, 86,
        164, 100, 109, 198, 173, 186, 3,   64,  52,  217, 226, 250, 124, 123, 5,   202, 38,  147, 118, 126,
        255, 82,  85,  212, 207, 206, 59,  227, 47,  16,  58,  17,  182, 189, 28,  42,  223, 183, 170, 213,
        119, 248, 152, 2,   44,  154, 163, 70,  221, 153, 101, 155, 167, 43,  172, 9,   129, 22,  39,  253,
        19,  98,  108, 110, 79,  113, 224, 232, 178, 185, 112, 104, 218, 246, 97,  228, 251, 34,  242, 193,
        238, 210, 144, 12,  191, 179, 162, 241, 81,  51,  145, 235, 249, 14,  239, 107, 49,  192, 214, 31,
        181, 199, 106, 157, 184, 84,  204, 176, 115, 121, 50,  45,  127, 4,   150, 254, 138, 236, 205, 93,
        222, 114, 67,  29,  24,  72,  243, 141, 128, 195, 78,  66,  215, 61,  156, 180};
    for (int i = 0; i < 256; ++i) p[256 + i] = p[i] = permutation[i];
  }
  static double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
  static double lerp(double t, double a, double b) { return a + t * (b - a); }
  static double grad(int hash, double x, double y, double z) {
    const int h = hash & 15;
    const double u = h < 8 ? x : y, v = h < 4 ? y : h == 12 || h == 14 ? x : z;
    return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
  }
  double noise(double x, double y, double z) const {
    const int X = int(std::floor(x)) & 255, Y = int(std::floor(y)) & 255, Z = int(std::floor(z)) & 255;
    x -= std::floor(x);
    y -= std::floor(y);
    z -= std::floor(z);
    const double u = fade(x), v = fade(y), w = fade(z);
    const int A = p[X] + Y, AA = p[A] + Z, AB = p[A + 1] + Z, B = p[X + 1] + Y, BA = p[B] + Z, BB = p[B + 1] + Z;
    return lerp(w,
                lerp(v, lerp(u, grad(p[AA], x, y, z), grad(p[BA], x - 1, y, z)),
                     lerp(u, grad(p[AB], x, y - 1, z), grad(p[BB], x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(p[AA + 1], x, y, z - 1), grad(p[BA + 1], x - 1, y, z - 1)),
                     lerp(u, grad(p[AB + 1], x, y - 1, z - 1), grad(p[BB + 1], x - 1, y - 1, z - 1))));
  }
  double noise2(double x, double y) const {
    const int X = int(std::floor(x)) & 255, Y = int(std::floor(y)) & 255;
    x -= std::floor(x);
    y -= std::floor(y);
    const double u = fade(x), v = fade(y);
    const int A = p[X] + Y, B = p[X + 1] + Y;
    return lerp(v, lerp(u, grad(p[A], x, y, 0), grad(p[B], x - 1, y, 0)),
                lerp(u, grad(p[A + 1], x, y - 1, 0), grad(p[B + 1], x - 1, y - 1, 0)));
  }
};

template <bool k3D>
void baselineFbm(benchmark::State& state) {
  const int n = int(state.range(0));
  const ReferencePerlin perlin;
  std::vector<float> out(std::size_t(n) * std::size_t(n));
  const double spacing = 10000.0 / double(n - 1), baseFreq = 0.3 / 1000.0;
  for (auto _ : state) {
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        double sum = 0.0, amp = 1.0, freq = baseFreq, norm = 0.0;
        for (int o = 0; o < 8; ++o) {
          const double px = x * spacing * freq, py = y * spacing * freq;
          sum += amp * (k3D ? perlin.noise(px, py, 0.0) : perlin.noise2(px, py));
          norm += amp;
          amp *= 0.5;
          freq *= 2.0;
        }
        out[std::size_t(y) * std::size_t(n) + std::size_t(x)] = float(0.5 + 0.5 * sum / norm);
      }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
void BM_BaselineScalarDoubleFbm8(benchmark::State& state) { baselineFbm<true>(state); }
void BM_BaselineScalarDoubleFbm8_2D(benchmark::State& state) { baselineFbm<false>(state); }
BENCHMARK(BM_BaselineScalarDoubleFbm8)->Arg(1025)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BaselineScalarDoubleFbm8_2D)->Arg(1025)->Unit(benchmark::kMillisecond);

// ---- the core's kernels, without evaluator overhead ----------------------------------------------------
void noiseRows(benchmark::State& state, orogen::noise::FractalKind kind) {
  const int n = int(state.range(0));
  orogen::RowRunner rows(int(state.range(1)));
  orogen::noise::FractalSettings s;
  s.kind = kind;
  s.octaves = 8;
  s.frequencyPerKm = 0.3;
  s.seed = 1;
  orogen::Heightmap out(n, n);
  const double spacing = out.spacingMetres();
  for (auto _ : state) {
    rows.forRows(n, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) orogen::noise::fractalRow(s, spacing, y, n, out.row(y));
    });
    benchmark::DoNotOptimize(out.row(0));
    benchmark::ClobberMemory();
  }
  state.SetLabel(orogen::noise::activeSimdTarget());
}
void BM_Fbm8Rows(benchmark::State& state) { noiseRows(state, orogen::noise::FractalKind::Fbm); }
void BM_Ridged8Rows(benchmark::State& state) { noiseRows(state, orogen::noise::FractalKind::Ridged); }
// CPU column: process CPU time (all threads). On a busy shared machine wall time is not the work done;
// with two free cores the 2-thread wall time is about CPU / 2.
BENCHMARK(BM_Fbm8Rows)->Args({1025, 1})->Args({1025, 2})->Args({4097, 2})->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Ridged8Rows)->Args({1025, 1})->Args({1025, 2})->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

// The same through forced SIMD targets (0 = best available, then AVX2, SSE4, scalar reference).
void BM_Fbm8Target(benchmark::State& state) {
  const auto targets = orogen::noise::simdTargets();
  const std::size_t i = std::size_t(state.range(0));
  if (i >= targets.size()) {
    state.SkipWithError("no such target on this CPU");
    return;
  }
  orogen::noise::forceSimdTarget(targets[i]);
  state.SetLabel(targets[i]);
  orogen::noise::FractalSettings s;
  s.octaves = 8;
  s.frequencyPerKm = 0.3;
  orogen::Heightmap out(1025, 1025);
  for (auto _ : state) {
    for (int y = 0; y < 1025; ++y) orogen::noise::fractalRow(s, out.spacingMetres(), y, 1025, out.row(y));
    benchmark::DoNotOptimize(out.row(0));
  }
  orogen::noise::forceSimdTarget("");
}
BENCHMARK(BM_Fbm8Target)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

// ---- whole evaluations (allocation, blend, stats included) ---------------------------------------------
orogen::Document doc(int n, std::initializer_list<const char*> types) {
  orogen::Document d;
  d.terrain.width = d.terrain.height = n;
  for (const char* t : types) (void)d.addNode(t);
  return d;
}

void evaluateDoc(benchmark::State& state, orogen::Document d) {
  orogen::EvalOptions opt;
  opt.threads = int(state.range(1));
  double nodeMs = 0.0;
  for (auto _ : state) {
    auto r = orogen::evaluate(d, opt);
    if (!r) {
      state.SkipWithError(r.error().describe().c_str());
      return;
    }
    nodeMs += r->timings.back().milliseconds;
    benchmark::DoNotOptimize(r);
  }
  state.counters["last_node_ms"] = benchmark::Counter(nodeMs / double(state.iterations()));
}

void BM_EvaluateFbm8(benchmark::State& state) { evaluateDoc(state, doc(int(state.range(0)), {"fbm"})); }
void BM_EvaluateRidged8(benchmark::State& state) { evaluateDoc(state, doc(int(state.range(0)), {"ridged"})); }
void BM_EvaluateDiamondSquare(benchmark::State& state) {
  evaluateDoc(state, doc(int(state.range(0)), {"diamond-square"}));
}
void BM_EvaluateMidpoint(benchmark::State& state) { evaluateDoc(state, doc(int(state.range(0)), {"midpoint"})); }
// bench/cold_vs_warm.sh compares these (warm: maps recycled between iterations) with a fresh
// `orogen generate --stats` doing the same work.
BENCHMARK(BM_EvaluateFbm8)->Args({1025, 1})->Args({1025, 2})->Args({4097, 2})->Args({16385, 2})->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

// A map-driven amplitude against a constant one (issue 27: at most 10 % more): radial, then an 8-octave fBm
// reading it; last_node_ms is the fBm node's time with its amplitude driven by the radial map (third argument
// 1: the value map's fill included) or its own value (0). Both runs evaluate the radial node.
void BM_FbmDrivenAmplitude(benchmark::State& state) {
  orogen::Document d = doc(int(state.range(0)), {"radial", "fbm"});
  if (state.range(2) != 0 && !d.applyLink("fbm.amplitude=radial,0,0.5")) {
    state.SkipWithError("--link failed");
    return;
  }
  evaluateDoc(state, d);
}
BENCHMARK(BM_FbmDrivenAmplitude)->Args({1025, 2, 0})->Args({1025, 2, 1})->Args({1025, 1, 0})->Args({1025, 1, 1})->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);

// The evaluation's statistics of the final map (min, max, mean, stddev), and with the editor's histogram.
void BM_Stats(benchmark::State& state) {
  const int n = int(state.range(0));
  auto r = orogen::evaluate(doc(n, {"fbm"}));
  orogen::RowRunner rows(1);
  for (auto _ : state) benchmark::DoNotOptimize(orogen::computeStats(*r->heightmap, &rows, state.range(1) != 0));
}
BENCHMARK(BM_Stats)->Args({1025, 0})->Args({1025, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateRidged8)->Args({1025, 1})->Args({1025, 2})->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateDiamondSquare)->Args({1025, 2})->Args({4097, 1})->Args({4097, 2})->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EvaluateMidpoint)->Args({4097, 2})->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

// Terracing alone: the node's run() on a prepared 4097^2 input.
void BM_TerraceNode(benchmark::State& state) {
  const int n = int(state.range(0));
  auto input = orogen::evaluate(doc(n, {"fbm"}));
  const orogen::NodeType* type = orogen::NodeRegistry::instance().find("terrace");
  orogen::ParamSet params(type->schema());
  (void)params.set("uneven", double(state.range(2)) / 2.0);
  orogen::Document d = doc(n, {});
  orogen::RowRunner rows(int(state.range(1)));
  orogen::Heightmap out(n, n, d.terrain.extent());
  for (auto _ : state) {
    orogen::NodeRunContext ctx{params, d.terrain, 1, input->heightmap.get(), nullptr, rows};
    auto st = type->run(ctx, std::array<orogen::Heightmap*, 1>{&out});
    benchmark::DoNotOptimize(out.row(0));
  }
}
BENCHMARK(BM_TerraceNode)->Args({4097, 2, 0})->Args({4097, 2, 1})->Args({4097, 1, 0})->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

// A 3-node stack (fbm, ridged added, terrace): full evaluation vs. re-evaluation after changing only the
// last node with a cache (must cost about the terrace node alone, plus stats).
void BM_Stack3(benchmark::State& state) {
  const int n = int(state.range(0));
  const bool cached = state.range(1) != 0;
  orogen::Document d = doc(n, {"fbm", "ridged", "terrace"});
  (void)d.applySetting("ridged.blend=add");
  (void)d.applySetting("ridged.weight=0.3");
  orogen::EvalCache cache;
  orogen::EvalOptions opt;
  opt.threads = 2;
  if (cached) {
    opt.cache = &cache;
    (void)orogen::evaluate(d, opt);
  }
  int i = 0;
  double lastNode = 0.0;
  for (auto _ : state) {
    (void)d.applySetting(std::string("terrace.smoothness=") + ((++i & 1) ? "0.3" : "0.4"));
    auto r = orogen::evaluate(d, opt);
    lastNode += r->timings.back().milliseconds;
    benchmark::DoNotOptimize(r);
  }
  state.counters["terrace_ms"] = benchmark::Counter(lastNode / double(state.iterations()));
  state.SetLabel(cached ? "cached: only terrace re-runs" : "uncached: all three nodes");
}
BENCHMARK(BM_Stack3)->Args({1025, 0})->Args({1025, 1})->Args({4097, 1})->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

}  // namespace
