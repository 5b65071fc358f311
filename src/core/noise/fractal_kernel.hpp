// Internal to src/core/noise: the per-row job shared by the SIMD kernels (fractal_simd.cpp) and the
// scalar reference (fractal.cpp). Both must apply exactly the same float operations in the same order.
#pragma once

#include <cstdint>

#include "core/noise/fractal.hpp"

namespace orogen::noise::detail {

// Lattice hash constants: (x * kPrimeX ^ y * kPrimeY ^ seed) * kHashMul, gradient from the top 3 bits.
inline constexpr std::uint32_t kPrimeX = 501125321u;
inline constexpr std::uint32_t kPrimeY = 1136930381u;
inline constexpr std::uint32_t kHashMul = 0x27d4eb2du;
inline constexpr std::uint32_t kSignBit = 0x80000000u;
// The eight gradients, indexed by the hash's top three bits: four diagonals, then four axes.
inline constexpr float kGradX[8] = {1.0f, -1.0f, 1.0f, -1.0f, 1.0f, -1.0f, 0.0f, 0.0f};
inline constexpr float kGradY[8] = {1.0f, 1.0f, -1.0f, -1.0f, 0.0f, 0.0f, 1.0f, -1.0f};

// One octave of one row, prepared in double precision by the caller. Sample x of the row lies at lattice
// coordinate (x0 + x * dxInt + floor(t)) + frac(t) with t = frac0 + float(x) * dfrac (all integers mod 2^32).
struct OctaveRow {
  std::uint32_t x0 = 0;
  std::uint32_t dxInt = 0;
  float frac0 = 0.0f;
  float dfrac = 0.0f;
  std::uint32_t yh0 = 0;  // (yi * kPrimeY) ^ seed
  std::uint32_t yh1 = 0;  // ((yi + 1) * kPrimeY) ^ seed
  float fy = 0.0f;        // fraction in y
  float fy1 = 0.0f;       // fy - 1
  float v = 0.0f;         // fade(fy)
  float amp = 1.0f;       // this octave's amplitude
};

struct RowJob {
  FractalKind kind = FractalKind::Fbm;
  int octaves = 1;
  const OctaveRow* oct = nullptr;
  float ridgeOffset = 1.0f;
  float ridgeGain = 2.0f;
  // out[x] = bias + sum * scale: the constants, or with scaleRow (a varying amplitude) per sample,
  // bias[x] + sum * scale[x] (biasRow only where the bias varies too: inverse ridged; else the constant).
  // Rows hold at least width + kRowPad values (the SIMD kernel reads whole vectors).
  float scale = 1.0f;
  float bias = 0.0f;
  const float* scaleRow = nullptr;
  const float* biasRow = nullptr;
  int width = 0;
  int x0 = 0;  // world column of out[0]
  float* out = nullptr;
};

inline constexpr int kRowPad = 64;

inline float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

void fractalRowScalar(const RowJob& job);
void fractalRowSimd(const RowJob& job);  // dynamic dispatch
// out[x] = float(sign * double(amp[x]) / den) for x < width (a varying amplitude's scales; dynamic dispatch).
void scaleRowSimd(const float* amp, int width, double sign, double den, float* out);
bool scalarForced();

}  // namespace orogen::noise::detail
