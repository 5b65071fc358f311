// Lattice noises of the toolbox (value, simplex, Worley/cellular) with shared fractal options and domain
// warp. Internal to src/core/nodes (the nodes are simplex.cpp, value_noise.cpp, worley.cpp).
//
// Coordinates are world metres: sample (x, y) lies at (x * spacing + offset_x + warp_x, y * spacing +
// offset_y + warp_y) metres; octave k samples the basis at that position times frequency_k (cells per
// metre). Rows are processed in chunks of kChunk samples; each chunk is re-based on an integer lattice
// cell computed in double precision, so large offsets and fine octaves keep their precision.
//
// SIMD: the basis kernels are Google Highway code with runtime dispatch (toolbox_noise_simd.cpp). They use
// separate Mul/Add/Sub (never MulAdd), exact integer hashing and lanes that never mix, so every target
// gives bit-identical results; the scalar reference functions below apply the same float operations in the
// same order and are what the tests compare against. The domain warp field is the core's Perlin fBm
// (core/noise/fractal.hpp, its SIMD fractalRow()).
//
// Thread safety: everything here is pure; call it from any number of threads.
#pragma once

#include <cstdint>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/node.hpp"

namespace orogen::nodes::toolbox {

inline constexpr int kChunk = 256;

enum class Basis { Value, Simplex, Worley };
enum class Fractal { Fbm = 0, Billow, Ridged };
enum class Interp { Smoothstep = 0, Quintic };              // value noise
enum class Metric { Euclidean = 0, Manhattan, Chebyshev };  // Worley
enum class CellValue { F1 = 0, F2, F2MinusF1 };             // Worley

struct NoiseSettings {
  Basis basis = Basis::Value;
  Fractal fractal = Fractal::Fbm;
  int octaves = 1;
  double frequencyPerKm = 1.0;
  double lacunarity = 2.0;
  double persistence = 0.5;
  double amplitude = 0.5;  // output = elevation + amplitude * fractal value
  double elevation = 0.5;
  double offsetXMetres = 0.0;
  double offsetYMetres = 0.0;
  double warpStrengthMetres = 0.0;  // 0: no domain warp
  double warpFrequencyPerKm = 1.0;
  std::uint64_t seed = 0;
  Interp interp = Interp::Quintic;
  Metric metric = Metric::Euclidean;
  CellValue cell = CellValue::F1;
  float jitter = 1.0f;
};

// One basis call: n <= kChunk samples at lattice coordinates (baseX + u[i], baseY + v[i]) (for simplex:
// skewed coordinates). Writes the basis value: value/simplex in [-1, 1], Worley in [0, 1].
struct BasisJob {
  const NoiseSettings* s = nullptr;
  const float* u = nullptr;
  const float* v = nullptr;
  std::uint32_t baseX = 0, baseY = 0, seed = 0;
  int n = 0;
  float* out = nullptr;
};

void basisSimd(const BasisJob& job);    // dynamic dispatch
void basisScalar(const BasisJob& job);  // reference: same operations, one sample at a time

// Fills `out` with the fractal noise (all rows, in parallel on ctx.rows).
Status runNoise(const NodeRunContext& ctx, const NoiseSettings& s, Heightmap& out);

// Worley feature point of lattice cell (cx, cy) (two's complement cell indices; result in cells), for tests.
void worleyFeature(std::uint32_t cx, std::uint32_t cy, std::uint32_t seed, float jitter, float& px, float& py);

// Voronoi sites: up to `cells` points in [0, sizeX) x [0, sizeZ) metres, pairwise at least 2 * minRadius
// apart (dart throwing, seeded; fewer when they do not fit), each with a random height in [0, 1).
struct VoronoiSite {
  double x = 0.0, z = 0.0;
  float height = 0.0f;
};
std::vector<VoronoiSite> voronoiSites(double sizeX, double sizeZ, int cells, double minRadius, std::uint64_t seed);


}  // namespace orogen::nodes::toolbox
