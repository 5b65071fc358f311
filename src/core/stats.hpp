// Summary statistics of a heightmap (normalised units; multiply by maxHeightMetres for metres).
#pragma once

#include <array>
#include <cstdint>

#include "core/heightmap.hpp"

namespace orogen {

class RowRunner;

struct HeightStats {
  static constexpr int kBins = 64;
  float min = 0.0f;
  float max = 0.0f;
  double mean = 0.0;
  double stddev = 0.0;
  std::array<std::uint32_t, kBins> histogram{};  // kBins equal bins over [min, max]
};

// Deterministic for any thread count (per-row partial sums are combined in row order). The histogram is a
// second pass over the map (about as long as the first); without `histogram` it stays all zero.
HeightStats computeStats(const Heightmap& map, RowRunner* rows = nullptr, bool histogram = true);

}  // namespace orogen
