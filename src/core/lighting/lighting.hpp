// Heightfield lighting: sun shadows and ambient occlusion of a Heightmap, on the CPU (issue 14, "The look").
//
// Conventions (both functions):
//   - `map` holds normalised heights: metres = value * metresPerUnit; samples are spacingMetres apart; row 0 is
//     the north edge, x grows east (Heightmap's layout, data[y * width + x]).
//   - Azimuths are compass bearings in degrees (0 = north, 90 = east, 135 = south-east), exactly as
//     orogen::sunDirection() (src/core/shading.hpp: x east, y up, z south).
//   - The result has the input's size and extent; values in [0, 1].
//   - Terrain outside the map does not exist (it neither shadows nor occludes).
//   - Deterministic and bit-identical for any thread count: the work is split into fixed blocks of lines
//     that never depend on the thread count. threads <= 0: all hardware threads (a RowRunner on oneTBB).
//   - Thread safety: pure functions of their arguments; `map` is only read.
//
// Method: both functions walk straight lines across the map, stepped one sample at a time along the
// direction's major axis (x or y), the height at each step linearly interpolated across the minor axis.
// All lines of one direction are parallel and one sample apart, so every sample lies between two lines; its
// value is the two lines' values interpolated at its position (a one-sample soft edge across the direction,
// none along it). Lines along x read the map column-wise in blocks of 256 lines (no transposed copy).
// Cost: O(width * height) per direction, independent of shadow length; memory: the output only (plus a
// quarter-size-or-less coarse map for AO with a large radius).
#pragma once

#include "core/heightmap.hpp"

namespace orogen::lighting {

// Sun visibility per sample of `map`: 1 lit, 0 in the terrain's own shadow, for a sun at compass
// azimuthDegrees (the bearing the light comes FROM) and elevationDegrees.
//
// Each line runs away from the sun keeping the running maximum M of h + t * tan(elevation) over the points
// already passed (t = metres along the line). A point at height h, t is lit when h + t * tan(elevation)
// >= M: exact for the surface that is linear along the line between steps (a horizon test, no bias, no
// acne: a lit plane is exactly 1, also at a grazing sun, as the test runs in double). The edge is softened
// over one step along the line: visibility = clamp(0.5 + (h + t * tan - M) / (step * tan)), so a shadow's
// area is right to a fraction of a sample.
// Elevation >= 90: all 1. Elevation <= 0 (the sun at or below the horizon): all 0.
Heightmap sunShadow(const Heightmap& map, double spacingMetres, double metresPerUnit, double azimuthDegrees,
                    double elevationDegrees, int threads = 0);

// Ambient occlusion: 1 fully open sky (a flat plane is exactly 1 everywhere), lower in valleys and
// crevices. `directions` evenly spaced azimuths (from north, clockwise; at least 1), each with the horizon
// slope T = max(0, max over points within radiusMetres along that direction of rise / distance); the value
// is the mean over the directions of cos^2(horizon angle) = 1 / (1 + T^2), the open fraction of a
// cosine-weighted sky above that horizon. Opposite directions share their lines (one sweep serves both).
//
// The horizon search is exact over the line's steps within the radius (every step is tested, so the cost
// grows with the radius in samples). When radiusMetres spans more than kAoMaxSteps samples, AO is computed
// on a coarser grid (the map box-filtered and resampled by the smallest integer factor that brings the
// radius within kAoMaxSteps coarse samples) and bilinearly upsampled: the result is then smooth at the
// coarse spacing, detail finer than radiusMetres / kAoMaxSteps is not resolved.
// radiusMetres <= 0: all 1.
inline constexpr int kAoMaxSteps = 16;
Heightmap ambientOcclusion(const Heightmap& map, double spacingMetres, double metresPerUnit, double radiusMetres,
                           int directions = 8, int threads = 0);

}  // namespace orogen::lighting
