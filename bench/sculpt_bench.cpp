// Sculpt strokes (core/sculpt/strokes.hpp): 10,000 strokes parsed and applied at 1025² (the issue's "a project
// with 10,000 strokes evaluates in under a second"), and one in-progress stroke on maps of 1025² and 4097²
// (the editor's live stroke: its cost follows the brush, not the map).
//   build/bench/sculpt_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/heightmap.hpp"
#include "core/parallel.hpp"
#include "core/sculpt/strokes.hpp"

namespace {

using namespace orogen;

Heightmap base(int size) {
  Heightmap m(size, size, WorldExtent{10000.0, 2000.0});
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      m.at(x, y) = float(0.4 + 0.2 * std::sin(9.0 * x / (size - 1)) * std::cos(7.0 * y / (size - 1)));
  return m;
}

// 10,000 sculpt strokes of every brush: radius 20..150 m, 2..20 points a stroke, points on a 1 cm grid (as an
// editor would round them), flatten and ramp with typed heights half the time.
std::string tenThousandStrokes() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto cm = [](double v) { return std::round(v * 100.0) / 100.0; };
  const sculpt::Brush brushes[] = {sculpt::Brush::Raise,   sculpt::Brush::Smooth, sculpt::Brush::Flatten,
                                   sculpt::Brush::Roughen, sculpt::Brush::Ramp,   sculpt::Brush::Erase};
  std::vector<sculpt::Stroke> out;
  for (int i = 0; i < 10000; ++i) {
    sculpt::Stroke s;
    s.brush = brushes[rng() % 6];
    s.radius = cm(20.0 + u(rng) * 130.0);
    s.falloff = 0.5;
    s.strength = s.brush == sculpt::Brush::Raise ? cm((u(rng) - 0.5) * 40.0) : s.brush == sculpt::Brush::Roughen ? 5.0 : 0.8;
    if (s.brush == sculpt::Brush::Smooth || s.brush == sculpt::Brush::Roughen) s.scale = cm(s.radius / 4.0);
    if ((s.brush == sculpt::Brush::Flatten || s.brush == sculpt::Brush::Ramp) && (i & 1)) s.height = 800.0, s.height2 = 900.0;
    if (s.brush != sculpt::Brush::Ramp) s.height2.reset();
    sculpt::StrokePoint p{u(rng) * 10000.0, u(rng) * 10000.0};
    for (int k = 0, n = 2 + int(rng() % 19); k < n; ++k) {
      s.points.push_back({cm(p.x), cm(p.y)});
      p.x += (u(rng) - 0.5) * s.radius;
      p.y += (u(rng) - 0.5) * s.radius;
    }
    out.push_back(std::move(s));
  }
  return sculpt::formatStrokes(out);
}

void BM_TenThousandStrokes(benchmark::State& state) {
  const std::string text = tenThousandStrokes();
  const Heightmap in = base(1025);
  RowRunner rows(int(state.range(0)));
  Heightmap out = in;
  for (auto _ : state) {
    auto strokes = sculpt::parseStrokes(sculpt::StrokeSet::Sculpt, text);
    out = in;
    sculpt::applySculptStrokes(*strokes, in, 2000.0, out, rows);
    benchmark::DoNotOptimize(out.data().data());
  }
  state.counters["text_MB"] = double(text.size()) / 1e6;
}
BENCHMARK(BM_TenThousandStrokes)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ParseTenThousandStrokes(benchmark::State& state) {
  const std::string text = tenThousandStrokes();
  for (auto _ : state) benchmark::DoNotOptimize(sculpt::parseStrokes(sculpt::StrokeSet::Sculpt, text));
}
BENCHMARK(BM_ParseTenThousandStrokes)->Unit(benchmark::kMillisecond);

// One raise stroke of radius 250 m and 50 points on a 10 km map of 1025² or 4097² (at 4097² the stroke covers
// 16x the samples, 2.4 m apart: the cost follows the samples under the brush, not the map's 16.8 M).
void BM_OneStroke(benchmark::State& state) {
  const int size = int(state.range(0));
  Heightmap map = base(size);
  const Heightmap in = map;
  auto strokes = sculpt::parseStrokes(sculpt::StrokeSet::Sculpt, "raise r=250 s=0.01: 4000 4000");
  sculpt::Stroke s = (*strokes)[0];
  for (int k = 1; k < 50; ++k) s.points.push_back({4000.0 + 20.0 * k, 4000.0 + 10.0 * k});
  RowRunner rows(2);
  for (auto _ : state) {
    sculpt::applySculptStroke(s, in, 2000.0, map, rows);
    benchmark::DoNotOptimize(map.data().data());
  }
  state.counters["footprint"] = double(sculpt::strokeFootprint(s, map).area());
}
BENCHMARK(BM_OneStroke)->Arg(1025)->Arg(4097)->Unit(benchmark::kMicrosecond);

}  // namespace
