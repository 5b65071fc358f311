// Terrain analysis as geomorphologists measure it: hypsometry, slope, depressions, drainage density, the
// concavity of Flint's law and Hack's exponent. Used by `orogen analyze` (src/app/cmd_analyze.cpp); the
// methods and what they were tested on are in docs/erosion.md (Terrain analysis).
//
// Methods (all on the heightmap in metres: height * maxHeightMetres; spacing = sizeMetres / (width - 1)):
//   - height histogram: kHeightBins equal bins between the map's min and max (metres);
//   - slope: gradient by central differences (one-sided on the edges), degrees = atan(|grad h|);
//     histogram in kSlopeBins bins of 90 / kSlopeBins degrees;
//   - hypsometric integral HI = (mean - min) / (max - min) (Strahler 1952; = the area under the
//     hypsometric curve): 0.5 for a plane, 1/3 for a cone or pyramid;
//   - depressions: the map is filled (hydrology::fillDepressions, no epsilon: every cell rises to its
//     spill height, the map edge is the outlet); a depression is a connected region (8 neighbours) of raised
//     cells, so a flat-bottomed basin counts once, as does a single-cell pit; reported: their number, the
//     area they cover and the deepest fill;
//   - flow: D8 (erosion/flow_routing.hpp) over the *filled* surface (lakes are flats there, routed through
//     their outlets), so a depression changes no drainage area, length or channel;
//     channels = cells whose drainage area A >= channelThresholdM2 = max(1e5 m^2 (0.1 km^2), 25 cells);
//   - drainage density = channel length / map area, km per km^2; each channel cell contributes the distance
//     to its receiver (spacing or spacing * sqrt 2);
//   - concavity theta by the chi method (Perron & Royden 2013): for a trial theta, chi of a channel cell is
//     the sum over the cells c on its path down to the map edge of (A0 / A_c)^theta * d_c (d_c: the step to
//     c's receiver, A0 = 1 km^2); at steady state z - z_outlet = k * chi on every channel. Reported theta is
//     the trial value (0..1.5, refined to 0.002) whose straight line through the origin fits (z - z_outlet,
//     chi) over all channel cells best (least squares); r2 = 1 - SS_res / SS_tot of that fit over the cells.
//     Heights only, no slopes: a DEM rounded to whole metres still reads its theta;
//   - concavity theta by slope-area (Flint 1974, S = k_s A^-theta) as a second measure: S over a fixed
//     downstream reach (slopeReachMetres(spacing) = max(500 m, 3 cells): the drop from the cell to the first
//     cell at least that far down its flow path, over the path length), channel cells whose reach ends
//     before the map edge and drops (S > 0); least squares of log S on log A over those cells, unbinned
//     (exponent and r2 both of the cells, not of bin means);
//   - Hack's exponent h (Hack 1957, L = c A^h): every channel cell but outlets closes a sub-basin; L = length
//     of the longest flow path from the divide to it, A = its drainage area; line of log L on log A through
//     the bin means (0.1 decades of A, bins of >= kMinBinCells cells, so each decade weighs the same),
//     r2 of that line over the cells themselves.
// A fit with too little data (fewer than 3 bins or cells, no spread of A) gives NaN (JSON null).
#pragma once

#include <cstdint>
#include <vector>

#include "core/analysis/realism.hpp"
#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"

namespace orogen::analysis {

inline constexpr int kHeightBins = 20;
inline constexpr int kSlopeBins = 18;  // 5 degrees each
inline constexpr int kMinBinCells = 5;
inline constexpr double kChiReferenceAreaM2 = 1e6;
inline constexpr double kThetaMax = 1.5;  // the chi search covers 0..kThetaMax

// The reach of the slope-area fit: 500 m, at least 3 cells.
inline double slopeReachMetres(double spacingMetres) { return spacingMetres * 3.0 > 500.0 ? spacingMetres * 3.0 : 500.0; }

struct Histogram {
  double min = 0.0, max = 0.0;        // the range the bins cover (equal widths)
  std::vector<std::uint64_t> counts;  // cells per bin
};

struct LogFit {
  double exponent = 0.0;   // slope of the fitted line in log-log (NaN if not enough data)
  double r2 = 0.0;         // coefficient of determination over the cells (NaN if not enough data)
  int bins = 0;            // bins behind the line (0: fitted on the cells directly)
  std::uint64_t cells = 0; // cells behind it
};

// Least squares of y on x. binned: x in bins of 0.1 from its minimum, the line through the bin means of
// bins with >= kMinBinCells cells (NaN with fewer than 3 such bins); else through the points (NaN with fewer
// than 3). r2 is always that line's against the points themselves (the points of the bins used).
LogFit fitLine(const std::vector<double>& x, const std::vector<double>& y, bool binned);

struct ChiFit {
  double theta = 0.0;       // best trial concavity (NaN if no channel has a slope)
  double r2 = 0.0;          // of z - z_outlet = k chi over the channel cells
  double steepness = 0.0;   // k, metres of rise per metre of chi (k_sn for A0 = 1 km^2)
  std::uint64_t cells = 0;  // channel cells in the fit
};

struct TerrainReport {
  int width = 0, height = 0;
  double spacingMetres = 0.0, maxHeightMetres = 0.0;
  double minMetres = 0.0, maxMetres = 0.0, meanMetres = 0.0;
  Histogram heightHistogram;  // metres
  Histogram slopeHistogram;   // degrees, 0..90
  double meanSlopeDegrees = 0.0;
  double hypsometricIntegral = 0.0;
  std::uint64_t depressions = 0;       // connected regions that filling raises
  std::uint64_t depressionCells = 0;   // cells they cover
  double depressionAreaFraction = 0.0; // depressionCells / all cells
  double deepestDepressionMetres = 0.0;
  double channelThresholdM2 = 0.0;
  std::uint64_t channelCells = 0;
  double drainageDensityPerKm = 0.0;  // km of channel per km^2
  ChiFit concavity;                   // theta by chi
  LogFit slopeArea;                   // slope-area: exponent = theta (stored positive)
  double slopeReachMetres = 0.0;
  LogFit hack;                        // h
  int flatsResolved = 0;              // flat cells of the filled surface (lakes, plateaus) routed to outlets
  RealismReport realism;              // realism.hpp: slope spread, flats, hilltops, Rb, spectrum, alignment
};

// What analyzeTerrain holds beyond the map, per sample, for the caller's memory check (counted from the
// code, not measured): the filled copy (4), one FlowGraph (receiver, stack, receiver positions, basin labels,
// donor masks, chunk copies: 25), drainage counts (4), filled heights in metres (8), the chi pass's entry and
// outlet height (12), upstream lengths (8), and the channel cells' fit data (at most ~10 % of the cells
// are channels: ~8), rounded up; and the realism pass (realism.hpp), counted from its code: heights in metres
// (8), slopes and their sorted copy (8), masks and basin labels (~12), the FFT's buffers (16), with the
// flow buffers above still alive: 45 more. (A --reference adds its map and the low-pass copies, not counted.)
inline constexpr double kAnalysisBytesPerSample = 125.0;

// Needs extent().maxHeightMetres > 0 and sizeMetres > 0 (an imported integer image has no height unit:
// the caller sets the extent it means, as `orogen analyze` does). Errors: cancelled, or a bad extent.
Result<TerrainReport> analyzeTerrain(const Heightmap& height, RowRunner& rows);

}  // namespace orogen::analysis
