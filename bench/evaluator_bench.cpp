// Evaluator overhead: a flat constant stack measures the per-node cost of allocation, blending and stats.
#include <benchmark/benchmark.h>

#include "core/evaluator.hpp"

namespace {

void BM_EvaluateConstantStack(benchmark::State& state) {
  orogen::Document d;
  d.terrain.width = d.terrain.height = int(state.range(0));
  for (int i = 0; i < 3; ++i) (void)d.addNode("constant");
  orogen::EvalOptions opt;
  opt.threads = int(state.range(1));
  for (auto _ : state) {
    auto r = orogen::evaluate(d, opt);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_EvaluateConstantStack)->Args({1025, 1})->Args({1025, 2})->Unit(benchmark::kMillisecond);

}  // namespace
