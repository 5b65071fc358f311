#include <bit>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/hash.hpp"
#include "core/noise/fractal.hpp"
#include "core/noise/fractal_kernel.hpp"

namespace orogen::noise {
namespace detail {
namespace {

// Same operations as Grad() in fractal_simd.cpp.
float grad(std::uint32_t h, float dx, float dy) {
  const std::uint32_t i = h >> 29;
  return kGradX[i] * dx + kGradY[i] * dy;
}

float minf(float a, float b) { return a < b ? a : b; }

// Integer part of a double as a lattice index modulo 2^32 (defined for any finite value).
std::uint32_t wrapIndex(double integral) {
  if (!std::isfinite(integral)) return 0;
  return std::uint32_t(std::int64_t(std::fmod(integral, 4294967296.0)));
}

}  // namespace

void fractalRowScalar(const RowJob& job) {
  for (int x = 0; x < job.width; ++x) {
    const int wx = job.x0 + x;  // the world column
    const float vx = float(wx);
    float sum = 0.0f, weight = 1.0f;
    for (int k = 0; k < job.octaves; ++k) {
      const OctaveRow& o = job.oct[k];
      const float t = o.frac0 + vx * o.dfrac;
      const float ft = std::floor(t);
      const float fx = t - ft;
      std::uint32_t xi = std::uint32_t(std::int32_t(ft)) + o.x0;
      if (o.dxInt != 0) xi = xi + std::uint32_t(wx) * o.dxInt;
      const std::uint32_t hx0 = xi * kPrimeX;
      const std::uint32_t hx1 = hx0 + kPrimeX;
      const std::uint32_t h00 = (hx0 ^ o.yh0) * kHashMul;
      const std::uint32_t h10 = (hx1 ^ o.yh0) * kHashMul;
      const std::uint32_t h01 = (hx0 ^ o.yh1) * kHashMul;
      const std::uint32_t h11 = (hx1 ^ o.yh1) * kHashMul;
      const float fx1 = fx - 1.0f;
      const float n00 = grad(h00, fx, o.fy);
      const float n10 = grad(h10, fx1, o.fy);
      const float n01 = grad(h01, fx, o.fy1);
      const float n11 = grad(h11, fx1, o.fy1);
      const float u = fade(fx);
      const float a = n00 + u * (n10 - n00);
      const float b = n01 + u * (n11 - n01);
      const float n = a + o.v * (b - a);
      if (job.kind == FractalKind::Fbm) {
        sum = sum + n * o.amp;
      } else {
        float s = job.ridgeOffset - std::fabs(n);
        s = s * s;
        s = s * weight;
        sum = sum + s * o.amp;
        weight = minf(s * job.ridgeGain, 1.0f);  // s >= 0 and gain >= 0: no lower clamp needed
      }
    }
    job.out[x] = (job.biasRow ? job.biasRow[x] : job.bias) + sum * (job.scaleRow ? job.scaleRow[x] : job.scale);
  }
}

// Splits a lattice coordinate into index (mod 2^32) and fraction.
void splitCoord(double c, std::uint32_t& index, float& frac) {
  if (!std::isfinite(c)) c = 0.0;
  const double f = std::floor(c);
  index = wrapIndex(f);
  frac = float(c - f);
  if (frac >= 1.0f) frac = std::nextafter(1.0f, 0.0f);  // c - f rounded up to 1 in float
}

std::uint32_t octaveSeed(std::uint64_t seed, int k) { return std::uint32_t(mix64(seed + std::uint64_t(k))); }

// Octave k > 0 is shifted by a seed-derived fraction of a cell, so the lattices of successive octaves do
// not all meet at the world origin (there every octave is 0, which would print a grid of equal spots).
double octaveShift(std::uint32_t octaveSeed, int k, int axis) {
  if (k == 0) return 0.0;  // octave 0 is the plain Perlin noise
  return double(mix64(std::uint64_t(octaveSeed) * 2 + std::uint64_t(axis)) >> 11) * 0x1.0p-53;
}

OctaveRow octaveRow(double freqPerMetre, double spacing, double ox, double oy, int y, std::uint32_t seed,
                    float amp, int k) {
  OctaveRow o;
  float frac0 = 0.0f, dfrac = 0.0f, fy = 0.0f;
  std::uint32_t yi = 0;
  splitCoord(ox * freqPerMetre + octaveShift(seed, k, 0), o.x0, frac0);
  splitCoord(spacing * freqPerMetre, o.dxInt, dfrac);
  splitCoord(oy * freqPerMetre + octaveShift(seed, k, 1) + double(y) * (spacing * freqPerMetre), yi, fy);
  o.frac0 = frac0;
  o.dfrac = dfrac;
  o.yh0 = (yi * kPrimeY) ^ seed;
  o.yh1 = ((yi + 1u) * kPrimeY) ^ seed;
  o.fy = fy;
  o.fy1 = fy - 1.0f;
  o.v = fade(fy);
  o.amp = amp;
  return o;
}

}  // namespace detail

void fractalRow(const FractalSettings& s, double spacingMetres, int y, int width, float* out, int x0,
                const float* amplitudeRow) {
  using namespace detail;
  const int octaves = s.octaves < 1 ? 1 : (s.octaves > kMaxOctaves ? kMaxOctaves : s.octaves);
  OctaveRow oct[kMaxOctaves];
  double freq = s.frequencyPerKm / 1000.0, amp = 1.0, ampSum = 0.0;
  for (int k = 0; k < octaves; ++k) {
    oct[k] = octaveRow(freq, spacingMetres, s.offsetXMetres, s.offsetYMetres, y, octaveSeed(s.seed, k),
                       float(amp), k);
    ampSum += double(float(amp));
    freq *= s.lacunarity;
    amp *= s.persistence;
  }
  RowJob job;
  job.kind = s.kind;
  job.octaves = octaves;
  job.oct = oct;
  job.ridgeOffset = float(s.ridgeOffset);
  job.ridgeGain = float(s.ridgeGain);
  job.width = width;
  job.x0 = x0;
  job.out = out;
  // The scale and bias of the amplitude (in double), or with amplitudeRow each sample's, the same expressions.
  const auto scaleOf = [&](double amplitude) {
    switch (s.kind) {
      case FractalKind::Fbm: return float(amplitude / ampSum);
      case FractalKind::Ridged: return float(amplitude / (s.ridgeOffset * s.ridgeOffset * ampSum));
      case FractalKind::InverseRidged: return float(-amplitude / (s.ridgeOffset * s.ridgeOffset * ampSum));
    }
    return 0.0f;
  };
  const auto biasOf = [&](double amplitude) {
    return s.kind == FractalKind::InverseRidged ? float(s.elevation + amplitude) : float(s.elevation);
  };
  job.scale = scaleOf(s.amplitude);
  job.bias = biasOf(s.amplitude);
  if (amplitudeRow) {
    thread_local std::vector<float> scale, bias;
    const std::size_t padded = std::size_t(width + kRowPad);
    if (scale.size() < padded) {
      scale.resize(padded);
      bias.resize(padded);
    }
    // scaleOf() and biasOf() with the kind hoisted out of the loop, so it vectorises (the same operations:
    // -a / d is -(a / d) exactly).
    const double den = s.kind == FractalKind::Fbm ? ampSum : s.ridgeOffset * s.ridgeOffset * ampSum;
    float* sc = scale.data();
    float* bi = bias.data();
    const bool inverse = s.kind == FractalKind::InverseRidged;
    if (scalarForced())
      for (int x = 0; x < width; ++x) sc[x] = float((inverse ? -1.0 : 1.0) * double(amplitudeRow[x]) / den);
    else
      scaleRowSimd(amplitudeRow, width, inverse ? -1.0 : 1.0, den, sc);
    job.scaleRow = sc;
    if (inverse) {  // only inverse ridged's bias depends on the amplitude
      for (int x = 0; x < width; ++x) bi[x] = float(s.elevation + double(amplitudeRow[x]));
      job.biasRow = bi;
    }
  }
  if (scalarForced())
    fractalRowScalar(job);
  else
    fractalRowSimd(job);
}

float perlin(double x, double y, std::uint32_t seed) {
  using namespace detail;
  OctaveRow o;
  float fx0 = 0.0f;
  splitCoord(x, o.x0, fx0);
  o.frac0 = fx0;
  std::uint32_t yi = 0;
  float fy = 0.0f;
  splitCoord(y, yi, fy);
  o.yh0 = (yi * kPrimeY) ^ seed;
  o.yh1 = ((yi + 1u) * kPrimeY) ^ seed;
  o.fy = fy;
  o.fy1 = fy - 1.0f;
  o.v = fade(fy);
  float out = 0.0f;
  RowJob job;
  job.oct = &o;
  job.width = 1;
  job.out = &out;
  fractalRowScalar(job);
  return out;
}

}  // namespace orogen::noise
