// River channels carved where the drainage area passes a threshold, sized by hydraulic geometry.
//
// 1. The input is filled (hydrology/fill.hpp, with epsilon) and routed by D8 steepest descent on the filled
//    surface F (erosion/flow_routing.hpp); A = drainage area (cells * spacing^2). An input that already
//    drains (after the fill node) is not changed by the fill, so the channels follow the flow node's D8 flow.
// 2. Channel cells: A >= threshold, except on standing water: cells at most two float steps above their
//    receiver lie on a lake or flat that the fill's epsilon made drain (real ground falls far more), and drain
//    through each other to its outlet; where such a lake covers lakeArea or more, no channel is cut (depth 0,
//    no cross-section): a river ends at the shore and starts again at the outlet (the fill node's lakes port
//    shows the lake). Smaller flats (the puddles of raw noise) are cut through. Hydraulic geometry (Leopold
//    & Maddock 1953: width ~ Q^0.5, depth ~ Q^0.4, with discharge Q taken proportional to A): width
//    W = min(widthCoef * A^widthExp, maxWidth), depth D = depthCoef * A^depthExp, metres, A in km^2. The
//    receiver of a channel cell is a channel cell (its area is larger), so every channel runs on to the edge.
// 3. Bed, downstream (reverse stack order, each cell before its receiver):
//    bed(c) = max(base(c), min(F(c) - D(c), nextafter(bed(d), -inf) over the channel cells d draining into c)),
//    so the bed strictly descends from every source to the outlet; base(c), the base level, keeps a river
//    above the lake it runs into (one float step above the lake surface at the mouth, one more a cell
//    upstream; -inf for rivers that reach the map edge), so a mouth holds no closed hollow. On standing water
//    bed = F (the water surface, which strictly descends to the lake's outlet).
// 4. Cross-section: each channel cell c lowers the cells x around it to
//    profile_c(x) = bed(c) + (F(x) - bed(c)) * smoothstep(t), t = (dist(x, c) - W(c)/2) / bank, clamped 0..1
//    (dist in metres between sample centres; bank = 0: a vertical wall), so the bed is flat across the width and
//    the banks rise smoothly to the terrain over `bank` metres. carved(x) = min(F(x), min_c profile_c(x));
//    standing water is not carved.
// 5. The centre cells are taken down once more in downstream order, out(c) = max(base(c), min(carved(c),
//    nextafter(out(d), -inf))), so the output's channel beds strictly descend (into and across lakes too)
//    even where a neighbouring channel's cross-section cut deeper.
// Maps: rivers = max_c (1 - smoothstep(t_c(x))), 1 on the channel bed, falling to 0 across the banks, 0 beyond.
//       water  = the water surface where there is water, 0 elsewhere. Each channel cell c holds water up to
//       level(c) = bed(c) + waterFill * D(c) (normalised height), across the part of its cross-section below
//       that level; water(x) = the highest level(c) over the channel cells c with profile_c(x) < level(c),
//       0 where there is none (then out(x) < water(x) wherever water(x) != 0). Draw water where
//       water > height (the port is 0 where dry; for terrain below 0 a dry cell's 0 is above the ground, so
//       test water != 0 too).
// Resolution: the threshold is an area and widths, depths and banks are metres, so a 513² and a 2049²
// evaluation of the same terrain give the same network and channel sizes (a channel narrower than a
// sample still cuts its centre cell to the bed).
// Determinism: the passes along the receivers run per chunk of complete trees; the cross-sections are minima
// and maxima (order-free) over a fixed list, computed per row: bit-identical for any thread count.
#pragma once

#include <cstddef>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/parallel.hpp"

namespace orogen::hydrology {

struct RiverParams {
  double thresholdKm2 = 0.5;
  double widthCoef = 5.0;  // metres at 1 km^2
  double widthExp = 0.5;
  double depthCoef = 1.5;  // metres at 1 km^2
  double depthExp = 0.4;
  double bankMetres = 40.0;
  double maxWidthMetres = 300.0;
  double lakeAreaKm2 = 0.25;  // levelled lakes at least this large are standing water (not cut)
  double waterFill = 0.8;  // fraction of the depth that holds water
};

struct RiverMaps {
  Heightmap* mask = nullptr;   // `rivers`
  Heightmap* water = nullptr;  // `water`
};

struct RiverReport {
  std::size_t channelCells = 0;      // carved channel cells (not on standing water)
  double channelLengthMetres = 0.0;  // sum over them of the distance to the receiver
};

double riverWidthMetres(const RiverParams& p, double areaKm2);
double riverDepthMetres(const RiverParams& p, double areaKm2);

// Carves `height` in place (the result is filled as in step 1, then carved).
Result<RiverReport> carveRivers(const RiverParams& params, Heightmap& height, RiverMaps maps, RowRunner& rows);

}  // namespace orogen::hydrology
