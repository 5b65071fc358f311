// Shared driver of the diamond-square and midpoint nodes: generates the (2^n + 1)^2 grid, crops it to the
// requested size and maps the kept samples' raw range onto elevation ± amplitude (see core/noise/subdivision.hpp for the size handling).
#pragma once

#include "core/node.hpp"
#include "core/node_builder.hpp"

namespace orogen::nodes {

// The parameters both types declare, in this order (roughness, tileable, amplitude, elevation, seed).
struct SubdivisionParams {
  ParamHandle<double> roughness, amplitude;
  ParamHandle<bool> tileable;
  ParamHandle<float> elevation;
};
SubdivisionParams declareSubdivisionParams(NodeTypeBuilder& b);
// Why neither can be tiled (NodeType::untileable()).
inline constexpr std::string_view kSubdivisionUntileable =
    "its lattice and its height range belong to one map, so tiles would not join; use fbm, ridged or simplex "
    "noise for tiled worlds";
Status runSubdivision(const NodeRun& r, const SubdivisionParams& p, bool diamondSquare);

}  // namespace orogen::nodes
