// Drainage area by single (D8) or multiple (MFD) flow direction, and the maps of the flow node.
//
// D8: erosion::routeFlow (steepest descent; depressions carved through their passes, or left as sinks) and
// erosion::drainageCells: every cell passes all it holds to one neighbour; areas are exact integers.
//
// MFD (Freeman 1991; Quinn et al. 1991): every interior cell passes what it holds to all its strictly lower
// neighbours k in proportion to S_k^p, S_k = (h - h_k) / d_k (d_k = 1 or sqrt 2 cells), p the exponent
// (Freeman: 1.1; larger p concentrates flow towards D8, p -> 0 spreads it evenly). A cell with no lower
// neighbour keeps its flow (a sink); edge cells are outlets. With `depressions` the routing runs on a copy of
// the input filled with epsilon (hydrology/fill.hpp), where every interior cell has a lower neighbour, so all
// flow reaches the edge (carving, as D8 does, cannot be used: a carved path runs uphill and MFD would send
// flow back down it). Order: Kahn's topological order of the "sends to" graph (a cell is processed once all
// its higher neighbours are), serial with a FIFO queue seeded in row order: one fixed order for a given map,
// so the floating-point sums are bit-identical for any thread count. Areas are doubles; the sum over the
// outlets (and sinks) is the number of cells up to rounding (about 1e-12 relative).
//
// Maps (each 0..1):
//   flow    = ln(cells) / ln(total cells): cells = drainage area in cells (self included, >= 1), as the
//             stream-power node's flow port: 0 on ridges, 1 where everything drains through one cell.
//   wetness = clamp(TWI / kWetnessRange, 0, 1), TWI = ln(a / tan(beta)) (Beven & Kirkby 1979): a = specific
//             catchment area = cells * spacing (area / contour width, metres), tan(beta) = the input's
//             gradient by central differences (one-sided on the edges), metres per metre, at least
//             kWetnessMinSlope. A fixed range (0..20), not the map's maximum, so a given wetness means the same
//             on every map; TWI depends on the cell size (a = cells * spacing), as it does in GIS tools.
#pragma once

#include <span>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/huge_pages.hpp"
#include "core/parallel.hpp"

namespace orogen::hydrology {

enum class FlowMethod { D8 = 0, Mfd = 1 };

struct FlowParams {
  FlowMethod method = FlowMethod::D8;
  double exponent = 1.1;    // MFD slope exponent p
  bool depressions = true;  // route through depressions (D8: carve; MFD: on the filled surface); false: sinks
};

inline constexpr double kWetnessMinSlope = 1.0e-3;  // tan(beta) floor (0.057 degrees): flats and lakes
inline constexpr double kWetnessRange = 20.0;       // TWI that maps to 1 (0 maps to 0)

// Drainage area in cells of every cell of `height` (self included).
Status drainageCells(const Heightmap& height, const FlowParams& params, HugeVector<double>& cells, RowRunner& rows);

// MFD drainage on `surface` as it is (no depression handling: cells without a lower neighbour are sinks).
Status mfdCells(const Heightmap& surface, double exponent, HugeVector<double>& cells, RowRunner& rows);

void flowMap(std::span<const double> cells, Heightmap& out, RowRunner& rows);
// `height`: the surface whose slope counts (the flow node's input).
void wetnessMap(const Heightmap& height, std::span<const double> cells, Heightmap& out, RowRunner& rows);

}  // namespace orogen::hydrology
