// The channel measures of analyzeTerrain (geomorphometry.hpp): drainage density, concavity by chi and by
// slope-area, Hack's exponent, all on one routing of the filled surface.
#pragma once

#include <cstdint>
#include <vector>

#include "core/analysis/geomorphometry.hpp"
#include "core/erosion/flow_routing.hpp"

namespace orogen::analysis {

// `metres`: the filled surface in metres (row-major); `cells`: drainage area in cells of `g`, its routing.
// Fills channelThresholdM2, channelCells, drainageDensityPerKm, concavity, slopeArea, slopeReachMetres, hack.
void measureChannels(const std::vector<double>& metres, const erosion::FlowGraph& g,
                     const std::vector<std::uint32_t>& cells, double spacing, TerrainReport& r);

}  // namespace orogen::analysis
