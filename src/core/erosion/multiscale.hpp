// Moving a double-precision grid between the full-resolution map and a coarser evolution grid with the same
// world extent (corner samples on corner samples). Used by stream power (stream_power.hpp): the landscape
// evolves on the coarse grid and its change comes back to the full map, so a 513² preview and a 2049² final
// share one evolution and differ only in the detail.
//
//   - down: each coarse sample is the tent-weighted mean of the fine samples within one coarse spacing
//     (weights 1 − |d| / spacing along each axis, renormalised at the edges): an area average without
//     the aliasing of point sampling;
//   - up: separable Catmull-Rom (bicubic) interpolation, edges clamped: smooth, through every coarse value.
// Both are row-parallel and bit-identical for any thread count.
#pragma once

#include <span>

#include "core/parallel.hpp"

namespace orogen::erosion {

struct GridSize {
  int width = 0, height = 0;
};

// The coarse grid for `longSide` samples on the map's long side (never more than the map's): the other side
// keeps the map's aspect (rounded), so the two spacings differ by up to half a coarse cell over the short side
// (under 1/(2 kMinEvolutionSide)). A grid whose short side would be under kMinEvolutionSide is the map's own.
inline constexpr int kMinEvolutionSide = 32;
GridSize evolutionGridSize(int width, int height, int longSide);

void downsampleGrid(std::span<const double> fine, int width, int height, std::span<double> coarse, GridSize c,
                    RowRunner& rows);
// fine[i] += the coarse grid interpolated at fine sample i.
void addUpsampledGrid(std::span<const double> coarse, GridSize c, std::span<double> fine, int width, int height,
                      RowRunner& rows);

}  // namespace orogen::erosion
