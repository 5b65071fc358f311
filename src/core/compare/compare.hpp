// Comparing two terrains: the signed height difference B - A in metres, its statistics, and the diverging
// colour ramp that shows it (the `orogen compare` image and the editor's difference view use the same one).
//
// Both heightmaps are normalised (1.0 == maxHeightMetres, core/heightmap.hpp); differences are in metres.
// Terrains of different resolutions are compared on A's grid: B is resampled onto it bilinearly
// (Heightmap::resampled: corner samples on corner samples), see resampleOnto().
//
// Thread safety: pure functions of their arguments.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/heightmap.hpp"

namespace orogen::compare {

// Statistics of d = B - A (metres) over every sample.
struct DifferenceStats {
  double meanMetres = 0.0;     // mean of d
  double meanAbsMetres = 0.0;  // mean of |d|
  double minMetres = 0.0;      // most negative d (B below A)
  double maxMetres = 0.0;      // most positive d (B above A)
  double maxAbsMetres = 0.0;   // max |d|
  double rmseMetres = 0.0;     // sqrt(mean of d^2)
  std::size_t samples = 0;
  int width = 0, height = 0;
};

// Statistics of B - A in metres; the sizes must match ("A is 65x65 samples, B is 33x33: ..." otherwise).
// Sums in double, in row order (deterministic).
Result<DifferenceStats> differenceStats(const Heightmap& a, const Heightmap& b, double maxHeightMetres);

// The same over a difference field already in metres (differenceMetres()).
DifferenceStats statsOf(const Heightmap& differenceMetres);

// B - A in metres per sample (a Heightmap whose values are metres, A's extent); sizes must match.
Result<Heightmap> differenceMetres(const Heightmap& a, const Heightmap& b, double maxHeightMetres);

// B on A's grid: B itself when the sizes match, else B resampled bilinearly to A's width x height. Terrains
// must cover the same ground: the same aspect ((width-1):(height-1)) or the error names both sizes.
Result<Heightmap> resampleOnto(const Heightmap& a, const Heightmap& b);

// Whether two documents' terrains can be compared sample for sample in metres: the same size in metres and
// the same maximum height. Usage error naming both values otherwise.
Status checkComparable(const TerrainSettings& a, const TerrainSettings& b);

// The legend's symmetric range: max |d| rounded up to a "nice" number 1, 2, 2.5 or 5 x 10^k metres (1 m when
// max |d| is 0 or not finite). niceRange(0.3) = 0.5, niceRange(3.7) = 5, niceRange(21) = 25, niceRange(100) = 100.
double niceRange(double maxAbsMetres);

using Rgb8 = std::array<std::uint8_t, 3>;
// Ends and middle of the diverging ramp (sRGB): blue below, white at 0, red above.
inline constexpr Rgb8 kRampLow{33, 102, 172};
inline constexpr Rgb8 kRampZero{255, 255, 255};
inline constexpr Rgb8 kRampHigh{178, 24, 43};

// The ramp colour of a signed difference for a symmetric range +-rangeMetres (> 0): t = d / range clamped to
// [-1, 1]; linear in sRGB from kRampLow (t = -1) through kRampZero (0) to kRampHigh (+1), rounded to nearest.
// Not-a-number differences are kRampZero.
Rgb8 divergingColour(double differenceMetres, double rangeMetres);

// A tick label in metres: "+12.5", "-25", "0" (at most 6 significant digits, no trailing zeros, a sign
// except for 0).
std::string tickLabel(double metres);

}  // namespace orogen::compare
