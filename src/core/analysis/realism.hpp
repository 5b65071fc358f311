// The realism report of `orogen analyze` (issue 28 item 7): measures that tell eroded terrain from real land,
// computed by analyzeTerrain (geomorphometry.hpp) beside its other figures; the reference comparison
// (lowpassCorrelation) by the caller. docs/erosion.md (A realism report) gives each one's figures on a real
// 3" DEM and on the presets.
//
// All on heights in metres, spacing dx = the map's metres per sample, slopes as geomorphometry computes them
// (central differences, one-sided on the edges; degrees = atan |grad h|):
//   - slope spread: p25, p75 = the 25th and 75th percentiles of the slopes of all cells (linear interpolation
//     between order statistics: position q (n - 1) in the sorted slopes); slope_iqr = p75 - p25. The modal
//     slope is the centre of the most populated 1-degree bin [k, k + 1) (ties: the lower bin), the mode share
//     the fraction of cells with |slope - mode| <= kModeHalfWidthDegrees (2.5);
//   - flat share: the fraction of cells with slope < kFlatSlopeDegrees (2);
//   - steep share: the fraction of cells with slope > kSteepSlopeDegrees (60): walls no soil or scree holds;
//   - hilltop curvature (after Hurst et al. 2012): the Laplacian of z = a x^2 + b y^2 + c xy + d x + e y + f
//     fitted by least squares (x, y in metres) over every cell within R = hilltopRadiusMetres(dx) = max(100 m,
//     2 cells) of a hilltop cell: 2a + 2b, in 1/m, reported x 1000 (per km), the mean over the hilltop cells.
//     R is fixed in metres, so the fit sees the same hillslope scale at any cell size. A hilltop cell: no
//     D8 neighbour drains into it on the routing analyzeTerrain uses (the filled surface), it is not a
//     channel, it is a crest in at least one of the four lines through it (x, y, both diagonals: at least as
//     high as both neighbours on the line and higher than one), one of its 8 neighbours drains to another
//     channel link (a divide: a cell's basin is the last cell of the first channel link down its path, a
//     link ending where its receiver is a junction or the edge), and its whole window lies inside the map;
//   - Strahler orders on the D8 channel network (channel: drainage area >= the report's channel threshold):
//     a channel cell with no channel donor has order 1; else the largest order of its channel donors, plus 1
//     when two or more donors have that order. A stream of order k ends at a cell of order k whose receiver
//     has another order or which is an outlet; N_k counts them. bifurcation_ratio Rb = 10^-s, s the least-
//     squares slope of log10 N_k on k over the orders k = 1..K with N_k > 0 (NaN below 2 orders);
//   - spectral slope: heights minus their least-squares plane, times a 2-D Hann window (the product of
//     0.5 (1 - cos(2 pi i / (N - 1))) along x and y), FFT (FFTW, double, one thread); |F|^2 averaged in
//     kSpectrumBinsPerDecade log-spaced bins of radial frequency f = hypot(fx, fy) cycles/m; beta = minus the
//     least-squares slope of log10 (bin mean power) on log10 (bin mean f) over wavelengths from
//     kSpectrumMaxWavelengthMetres (1 km) down to 2 cells (frequencies 1/1000 .. 1/(2 dx)). NaN when the
//     map's shorter side is under 2 km, 2 cells are over 500 m, or fewer than 3 bins hold data;
//   - grid alignment: for every channel cell (not an outlet), the direction from it to the first cell at least
//     alignmentReachMetres(dx) = max(150 m, 5 cells) down its flow path (cells whose path reaches the map
//     edge sooner are skipped); aligned when that direction lies within kAlignmentToleranceDegrees (2.5) of
//     one of the 8 grid directions (multiples of 45 degrees). The share is the aligned cells' channel length
//     (each cell's step to its receiver) over all measured cells'. Directions spread uniformly would give
//     8 x 5 / 360 = 0.111; D8 paths over a few cells are quantised, so any D8 network reads somewhat more
//     (compare with a real DEM's figure, routed the same way);
//   - low-pass correlation (lowpassCorrelation): the reference resampled bilinearly onto this map's grid
//     (its corners on this map's corners), both in metres blurred by a Gaussian of sigma = 2000 m / (2 pi)
//     = 318.3 m (its response at 2 km wavelength is e^-1/2; the kernel is cut at 3 sigma and renormalised
//     at the map edges), then Pearson's r over all cells (NaN when either has no spread). Where sigma is 8
//     cells or more both maps are first averaged in blocks of floor(sigma / 4) cells and blurred there.
// Every pass is deterministic: the parallel ones write their own rows, the reductions run in row order.
#pragma once

#include <cstdint>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"

namespace orogen::erosion {
struct FlowGraph;
}

namespace orogen::analysis {

inline constexpr double kFlatSlopeDegrees = 2.0;
inline constexpr double kSteepSlopeDegrees = 60.0;  // steeper than any soil or scree slope stands
inline constexpr double kModeHalfWidthDegrees = 2.5;
inline constexpr double kHilltopRadiusMetres = 100.0;
inline constexpr double kSpectrumMaxWavelengthMetres = 1000.0;
inline constexpr int kSpectrumBinsPerDecade = 10;
inline constexpr double kAlignmentReachMetres = 150.0;
inline constexpr double kAlignmentToleranceDegrees = 2.5;
inline constexpr double kLowpassWavelengthMetres = 2000.0;

inline double hilltopRadiusMetres(double dx) { return dx * 2.0 > kHilltopRadiusMetres ? dx * 2.0 : kHilltopRadiusMetres; }
inline double alignmentReachMetres(double dx) { return dx * 5.0 > kAlignmentReachMetres ? dx * 5.0 : kAlignmentReachMetres; }

struct SlopeSpread {
  double p25 = 0.0, p75 = 0.0, iqr = 0.0;  // degrees
  double mode = 0.0;                        // degrees: the centre of the fullest 1-degree bin
  double modeShare = 0.0;                   // cells within +-2.5 degrees of the mode
  double flatShare = 0.0;                   // cells under 2 degrees
  double steepShare = 0.0;                  // cells over kSteepSlopeDegrees (walls, cliffs)
};

struct Spectrum {
  double beta = 0.0;  // P(f) ~ f^-beta (NaN: too small a map)
  double r2 = 0.0;
  double minWavelengthMetres = 0.0, maxWavelengthMetres = 0.0;  // the fitted range
  int bins = 0;
};

struct Alignment {
  double share = 0.0;         // of the measured channel length (NaN without channels)
  double reachMetres = 0.0;
  std::uint64_t cells = 0;    // channel cells measured
};

struct RealismReport {
  SlopeSpread slope;
  double hilltopCurvaturePerKm = 0.0;  // NaN without hilltops
  double hilltopRadiusMetres = 0.0;
  std::uint64_t hilltopCells = 0;
  std::vector<std::uint64_t> streamsPerOrder;  // N_1, N_2, ...
  double bifurcationRatio = 0.0;               // NaN below 2 orders
  Spectrum spectrum;
  Alignment alignment;
};

// Slopes in degrees of the map (metres: row-major heights in metres), as geomorphometry computes them.
std::vector<float> slopeDegrees(const std::vector<double>& metres, int w, int h, double dx, RowRunner& rows);
SlopeSpread slopeSpread(const std::vector<float>& slopes);

// The mean Laplacian (1/m) of the quadratic fit within `radius` metres of each marked cell whose window fits
// inside the map; `used`: how many. NaN if none.
double meanHilltopLaplacian(const std::vector<double>& metres, int w, int h, double dx, double radius,
                            const std::vector<std::uint8_t>& hilltop, std::uint64_t& used);
// Hilltop cells as the header defines them (channel: 1 for channel cells).
std::vector<std::uint8_t> hilltopCells(const std::vector<double>& metres, const erosion::FlowGraph& g,
                                       const std::vector<std::uint8_t>& channel, double dx, double radius);

// N_k of the channel cells' Strahler streams (index k - 1), and Rb from them.
std::vector<std::uint64_t> strahlerStreams(const erosion::FlowGraph& g, const std::vector<std::uint8_t>& channel);
double bifurcationRatio(const std::vector<std::uint64_t>& streamsPerOrder);

Spectrum spectralSlope(const std::vector<double>& metres, int w, int h, double dx);

Alignment gridAlignment(const erosion::FlowGraph& g, const std::vector<std::uint8_t>& channel, double dx);

// All of the above. `map`: the analysed heights; `g`: the routing of its filled surface; `channel`: 1 for
// channel cells. Errors: cancelled.
Result<RealismReport> measureRealism(const Heightmap& map, const erosion::FlowGraph& g,
                                     const std::vector<std::uint8_t>& channel, RowRunner& rows);

// Pearson's r of `map` and `reference` (resampled onto map's grid), both low-passed at 2 km (see above).
// Needs both extents' maxHeightMetres > 0. Errors: cancelled.
Result<double> lowpassCorrelation(const Heightmap& map, const Heightmap& reference, RowRunner& rows);

}  // namespace orogen::analysis
