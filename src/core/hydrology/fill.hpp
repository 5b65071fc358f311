// Depression filling and breaching, on the D8 routing of erosion/flow_routing.hpp.
//
// Fill. The result of Priority-Flood (Barnes, Lehman & Mulla 2014), without its heap: routeFlow already
// finds every pit basin, links the basins through their lowest passes and keeps the minimum spanning tree
// rooted at the map edge (Cordonnier, Bovy & Braun 2019); following the carved receivers from the edge
// inward (stack order), each cell takes
//     filled(c) = max(h(c), filled(receiver(c)))
// i.e. the highest pass on its way out, which is the minimax ("spill") height Priority-Flood computes:
// without epsilon the two are identical, bit for bit (tested against the priority-queue baseline in bench/).
// With epsilon ("Priority-Flood + epsilon") a second pass in stack order lifts every cell to at least the
// float after its receiver's, and every lake (a connected set of raised cells) to one float step per
// breadth-first layer from its outlet (straight steps before diagonal ones; Priority-Flood's FIFO pit queue
// gives the same kind of surface), so flow crosses a lake straight to its outlet. Then every interior cell
// is strictly above a neighbour: no pits, no flats, a strictly descending path to the edge from everywhere.
// The steps are invisible (at height 0.5 one is 6e-8 of the max height; a lake 1000 cells across rises by
// 6e-5, 0.12 m at 2000 m).
// Cost: one routeFlow (parallel D8, then work in proportion to the pit basins' cells) and two parallel passes
// in stack order; O(N), no priority queue.
//
// Breach. Instead of raising a basin, the path out is lowered: in reverse stack order (every cell before its
// receiver) each cell pulls its receiver down to just below itself,
//     breached(receiver(c)) = min(breached(receiver(c)), nextafter(breached(c), -inf)),
// which changes only the carved spill paths (from each pit up its steepest-descent chain to the pass, over it
// and down the far side until the ground is lower than the pit) into channels that strictly descend; the
// "carve along the spill path" variant of breaching (compare Lindsay 2016, whose least-cost breaching picks
// the cheapest path rather than the lowest pass). Guarantees: breached <= original everywhere; every interior
// cell is strictly higher than its receiver (no pits, no flats); cells off the spill paths are unchanged.
//
// Determinism: routeFlow is deterministic and its chunks hold complete trees; both passes run per chunk and
// read only their own tree: bit-identical for any thread count.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

#include "core/erosion/flow_routing.hpp"
#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"

namespace orogen::hydrology {

// std::nextafter(x, +inf) and std::nextafter(x, -inf) for floats, inline (the fill and rivers passes take one
// a cell): the same values, NaN and infinities included.
inline float nextUp(float x) {
  if (!(x < std::numeric_limits<float>::infinity())) return x;  // +inf, NaN
  if (x == 0.0f) return std::numeric_limits<float>::denorm_min();
  const auto b = std::bit_cast<std::uint32_t>(x);
  return std::bit_cast<float>(b >> 31 ? b - 1u : b + 1u);  // negative: towards zero
}
inline float nextDown(float x) { return -nextUp(-x); }

// Fills `height` in place. `graph` (optional form) receives the routing of the input it flooded along (the
// carved D8 routing of the input: outside the lakes it descends on the result too; inside them it still
// leads to the old pits; routeFlow on the result routes the filled surface). Returns Error::cancelled() if
// cancelled (the map is then partly filled).
Status fillDepressions(Heightmap& height, bool epsilon, erosion::FlowGraph& graph, RowRunner& rows);
Status fillDepressions(Heightmap& height, bool epsilon, RowRunner& rows);

// Breaches `height` in place (see above); `graph` receives the routing the channels follow.
Status breachDepressions(Heightmap& height, erosion::FlowGraph& graph, RowRunner& rows);
Status breachDepressions(Heightmap& height, RowRunner& rows);

struct LakeParams {
  double lakeDepthMetres = 50.0;  // the depth that maps to 1
  double minDepthMetres = 0.0;    // lakes (connected raised areas) whose deepest point is shallower: 0
};

// The `lakes` port of the fill node: lakes = clamp((filled - original) * maxHeightMetres / lakeDepthMetres, 0, 1)
// (in double, rounded to float), except 0 on lakes shallower than minDepthMetres. A lake is a set of raised
// cells (filled > original) connected through the receivers of `graph` (the routing fillDepressions returned);
// its depth is its largest (filled - original) in metres. All maps the same size.
Status lakeMap(const Heightmap& original, const Heightmap& filled, const erosion::FlowGraph& graph,
               const LakeParams& params, Heightmap& lakes, RowRunner& rows);

}  // namespace orogen::hydrology
