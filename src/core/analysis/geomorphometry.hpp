// Terrain analysis as geomorphologists measure it: hypsometry, slope, pits, drainage density, the concavity
// of Flint's law and Hack's exponent. Used by `orogen analyze` (src/app/cmd_analyze.cpp).
//
// Methods (all on the heightmap in metres: height * maxHeightMetres; spacing = sizeMetres / (width - 1)):
//   - height histogram: kHeightBins equal bins between the map's min and max (metres);
//   - slope: gradient by central differences (one-sided on the edges), degrees = atan(|grad h|);
//     histogram in kSlopeBins bins of 90 / kSlopeBins degrees;
//   - hypsometric integral HI = (mean - min) / (max - min) (Strahler 1952; = the area under the
//     hypsometric curve): 0.5 for a plane, 1/3 for a cone or pyramid;
//   - pit fraction: interior cells strictly lower than all 8 neighbours on the raw surface / interior cells;
//   - flow: D8 with depressions carved through their passes (erosion/flow_routing.hpp);
//     channels = cells whose drainage area A >= channelThresholdM2 = max(1e5 m^2 (0.1 km^2), 25 cells);
//   - drainage density = channel length / map area, km per km^2; each channel cell contributes the distance
//     to its receiver (spacing or spacing * sqrt 2);
//   - concavity theta (Flint 1974, S = k_s A^-theta): least-squares line of log S against log A over
//     channel cells with S > 0 (S = drop to the receiver / distance), after averaging log S in bins of
//     0.1 decades of A (bins with >= kMinBinCells cells), the usual slope-area plot practice;
//   - Hack's exponent h (Hack 1957, L = c A^h): every channel cell closes a sub-basin; L = length of the
//     longest flow path from the divide to it, A = its drainage area; fit log L on log A over channel
//     cells, binned the same way.
// A fit with fewer than 3 bins gives NaN (JSON null).
#pragma once

#include <cstdint>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"

namespace orogen::analysis {

inline constexpr int kHeightBins = 20;
inline constexpr int kSlopeBins = 18;  // 5 degrees each
inline constexpr int kMinBinCells = 5;

struct Histogram {
  double min = 0.0, max = 0.0;        // the range the bins cover (equal widths)
  std::vector<std::uint64_t> counts;  // cells per bin
};

struct LogFit {
  double exponent = 0.0;   // slope of the fitted line in log-log (NaN if not enough data)
  double r2 = 0.0;         // coefficient of determination of the binned fit
  int bins = 0;            // bins used
  std::uint64_t cells = 0; // cells behind them
};

struct TerrainReport {
  int width = 0, height = 0;
  double spacingMetres = 0.0, maxHeightMetres = 0.0;
  double minMetres = 0.0, maxMetres = 0.0, meanMetres = 0.0;
  Histogram heightHistogram;  // metres
  Histogram slopeHistogram;   // degrees, 0..90
  double meanSlopeDegrees = 0.0;
  double hypsometricIntegral = 0.0;
  std::uint64_t pits = 0;
  double pitFraction = 0.0;
  double channelThresholdM2 = 0.0;
  std::uint64_t channelCells = 0;
  double drainageDensityPerKm = 0.0;  // km of channel per km^2
  LogFit concavity;                   // theta = -exponent of S(A), stored positive
  LogFit hack;                        // h
  int depressionsResolved = 0;        // pits and flats routed through passes
};

// Needs extent().maxHeightMetres > 0 and sizeMetres > 0 (an imported integer image has no height unit:
// the caller sets the extent it means, as `orogen analyze` does). Errors: cancelled, or a bad extent.
Result<TerrainReport> analyzeTerrain(const Heightmap& height, RowRunner& rows);

}  // namespace orogen::analysis
