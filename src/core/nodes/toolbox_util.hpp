// Shared helpers for the toolbox nodes (filters, combiners, shapes, cellular and simplex generators).
// Private to src/core/nodes: not part of the core's public API.
//
// The node types themselves are declared with NodeTypeBuilder (core/node_builder.hpp). Every helper here is
// deterministic for any thread count: row blocks write only their own rows.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "core/node_builder.hpp"
#include "core/nodes/toolbox_noise.hpp"
#include "core/parallel.hpp"

namespace orogen::nodes::toolbox {

// Runs fn(y0, y1) over blocks of `rows` rows in parallel; Error::cancelled() if the runner was cancelled.
template <class F>
Status forRows(const NodeRun& r, int rows, F&& fn) {
  if (!r.rows().forRows(rows, std::forward<F>(fn))) return Error::cancelled();
  return {};
}

// Applies f(in) sample by sample: height = f(primary input). f must be a pure function of its argument.
template <class F>
Status mapSamples(const NodeRun& r, F f) {
  const Heightmap& in = r.input();
  Heightmap& out = r.height();
  const int w = out.width();
  return forRows(r, out.height(), [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = in.row(y);
      float* o = out.row(y);
      for (int x = 0; x < w; ++x) o[x] = f(s[x]);
    }
  });
}

// 0 below e0, 1 above e1, smooth (Hermite) in between; a hard step at e0 when e1 <= e0.
inline float smoothstep(float e0, float e1, float v) {
  if (!(e1 > e0)) return v >= e0 ? 1.0f : 0.0f;
  float t = std::clamp((v - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// A 32-bit integer hash (lowbias32) that vectorises: uniform bits from a seed and a sample index.
inline std::uint32_t hash32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}
// Uniform float in [0, 1) from 24 hash bits.
inline float unitFloat(std::uint32_t bits) { return float(bits >> 8) * (1.0f / 16777216.0f); }

// Folds the 64-bit node seed into 32 bits.
inline std::uint32_t seed32(std::uint64_t seed) { return std::uint32_t(seed ^ (seed >> 32)); }

// The parameters of a toolbox noise node (simplex, value-noise, worley), as its builder declared them
// (index -1: the type has none; the NoiseSettings default then applies).
struct NoiseParams {
  Basis basis = Basis::Value;
  ParamHandle<double> amplitude, elevation, offsetX, offsetY, frequency, cellSize, lacunarity, persistence, warp,
      warpFrequency;
  ParamHandle<int> octaves;
  ParamHandle<Fractal> fractal;
  ParamHandle<Interp> interpolation;
  ParamHandle<Metric> metric;
  ParamHandle<CellValue> value;
  ParamHandle<float> jitter;
};

// The settings runNoise() takes, from the node's values.
inline NoiseSettings noiseSettings(const NodeRun& r, const NoiseParams& p) {
  NoiseSettings s;
  s.basis = p.basis;
  s.seed = r.seed();
  s.amplitude = r[p.amplitude];
  s.elevation = r[p.elevation];
  s.offsetXMetres = r[p.offsetX];
  s.offsetYMetres = r[p.offsetY];
  if (p.frequency.index >= 0) s.frequencyPerKm = r[p.frequency];
  if (p.cellSize.index >= 0) s.frequencyPerKm = 1000.0 / r[p.cellSize];
  if (p.octaves.index >= 0) s.octaves = r[p.octaves];
  if (p.lacunarity.index >= 0) s.lacunarity = r[p.lacunarity];
  if (p.persistence.index >= 0) s.persistence = r[p.persistence];
  if (p.fractal.index >= 0) s.fractal = r[p.fractal];
  if (p.warp.index >= 0) s.warpStrengthMetres = r[p.warp];
  if (p.warpFrequency.index >= 0) s.warpFrequencyPerKm = r[p.warpFrequency];
  if (p.interpolation.index >= 0) s.interp = r[p.interpolation];
  if (p.metric.index >= 0) s.metric = r[p.metric];
  if (p.value.index >= 0) s.cell = r[p.value];
  if (p.jitter.index >= 0) s.jitter = r[p.jitter];
  return s;
}

}  // namespace orogen::nodes::toolbox
