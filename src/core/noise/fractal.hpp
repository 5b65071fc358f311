// Gradient noise and its fractals (fBm, ridged multifractal), evaluated one row at a time with SIMD.
//
// Noise: Perlin's improved noise (2002) in 2D: quintic fade 6t^5 - 15t^4 + 10t^3, eight gradient
// directions (four diagonals (+-1, +-1) and four axes), and a seeded lattice hash. The hash replaces the
// classic 256-entry permutation table by a seeded integer hash of the lattice coordinates (x * P1 ^ y * P2 ^
// seed) * M: it is the same "seeded permutation of gradients" idea, but it needs no table gathers in the SIMD
// lanes and does not repeat every 256 cells. Range: [-1, 1]; exactly 0 at lattice points.
//
// Coordinates are world metres. For octave k the noise frequency is frequencyPerKm / 1000 * lacunarity^k
// cycles per metre; the lattice index and the fraction are split in double precision per row, so large
// offsets and high octaves keep their precision and the same document at 513^2 and 1025^2 gives the same
// landforms.
//
// Determinism: every target (AVX-512, AVX2, SSE4, SSSE3, EMU128) and the portable scalar reference path
// run the same IEEE float operations in the same order (no FMA: project code builds with
// -ffp-contract=off and the kernels never call MulAdd), so their output is bit-identical. Rows are
// independent, so any row split over threads gives the same result.
//
// Thread safety: all functions are pure; call them from any number of threads.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace orogen::noise {

enum class FractalKind { Fbm, Ridged, InverseRidged };

inline constexpr int kMaxOctaves = 16;

struct FractalSettings {
  FractalKind kind = FractalKind::Fbm;
  int octaves = 1;                 // 1..kMaxOctaves
  double frequencyPerKm = 1.0;     // base frequency: lattice cells per km
  double lacunarity = 2.0;         // frequency ratio between octaves
  double persistence = 0.5;        // amplitude ratio between octaves (gain)
  double ridgeOffset = 1.0;        // ridged: signal = (offset - |n|)^2
  double ridgeGain = 2.0;          // ridged: next octave's weight = clamp(signal * gain, 0, 1)
  double amplitude = 0.5;          // output = elevation + amplitude * normalised fractal
  double elevation = 0.5;
  double offsetXMetres = 0.0;      // world shift of the sampled window
  double offsetYMetres = 0.0;
  std::uint64_t seed = 0;
};

// Normalised fractal value ranges (before amplitude/elevation):
//   Fbm: sum(amp_k * n_k) / sum(amp_k), in [-1, 1]; with one octave exactly the Perlin noise value.
//   Ridged: Musgrave's ridged multifractal divided by offset^2 * sum(amp_k), in [0, 1].
//   InverseRidged: 1 - Ridged (valleys instead of ridges), in [0, 1].

// Fills out[0..width) for row `y` of a map whose samples are `spacingMetres` apart (row 0, column 0 at
// the world origin plus the settings' offset).
// x0: the world column of out[0] (a window of a larger world, a tile): the samples are those of columns
// x0 .. x0 + width - 1 of the whole row, bit for bit.
// amplitudeRow (optional, `width` values): each sample's own amplitude instead of s.amplitude (a map-driven
// amplitude, NodeRun::field); the same kernel runs either way.
void fractalRow(const FractalSettings& s, double spacingMetres, int y, int width, float* out, int x0 = 0,
                const float* amplitudeRow = nullptr);

// Single-sample Perlin noise at noise-space coordinates (cells), for tests and tools: scalar reference.
float perlin(double x, double y, std::uint32_t seed);

// SIMD target control, for tests and benchmarks. Not thread-safe: call only while nothing evaluates.
// Names of the targets this build has code for and this CPU supports, best first, then "scalar" (the
// portable C++ reference path).
std::vector<std::string> simdTargets();
// Makes later calls use `name` (one of simdTargets()); "" restores automatic dispatch. False if unknown.
bool forceSimdTarget(std::string_view name);
// The target the next fractalRow() call will use ("AVX3", "AVX2", ..., or "scalar").
std::string activeSimdTarget();

}  // namespace orogen::noise
