// The list of every node type. Add a new node: write nodes/NAME.cpp defining a NodeType, declare its
// accessor here, and add it to allNodeTypes() in all_nodes.cpp. Menu order follows this list.
#pragma once

#include <vector>

namespace orogen {
class NodeType;
}

namespace orogen::nodes {

const NodeType& constantNode();
// heightmap core (issue 3): noise, subdivision and terracing
const NodeType& perlinNode();
const NodeType& fbmNode();
const NodeType& ridgedNode();
const NodeType& inverseRidgedNode();
const NodeType& diamondSquareNode();
const NodeType& midpointNode();
const NodeType& terraceNode();
// toolbox (issue 7): shapes, filters, selectors, combiners
const NodeType& radialNode();
const NodeType& linearGradientNode();
const NodeType& clampNode();
const NodeType& remapNode();
const NodeType& normaliseNode();
const NodeType& invertNode();
const NodeType& powerNode();
const NodeType& curveNode();
const NodeType& blurNode();
const NodeType& sharpenNode();
const NodeType& whiteNoiseNode();
const NodeType& quantiseNode();
const NodeType& heightMaskNode();
const NodeType& slopeMaskNode();
const NodeType& mixNode();
const NodeType& lerpNode();
const NodeType& addNode();
const NodeType& subtractNode();
const NodeType& multiplyNode();
const NodeType& minNode();
const NodeType& maxNode();
const NodeType& joinNode();
const NodeType& simplexNode();
const NodeType& valueNoiseNode();
const NodeType& worleyNode();
const NodeType& voronoiNode();
const NodeType& warpNode();
// import (issue 4): a heightmap file, decoded by the loader src/io registers
const NodeType& imageNode();
// Erosion (erosion_nodes.cpp): filters with extra output ports (flow, erosion, deposition, talus).
const NodeType& hydraulicNode();
const NodeType& thermalNode();
const NodeType& streamPowerNode();
const NodeType& coastNode();
const NodeType& lsystemNode();
// Paths (path_node.cpp, core/paths/): a road or trail carved along a spline, with `path` and `banks` ports.
const NodeType& pathNode();
// Stamps (stamp.cpp, core/stamp/): a built-in shape or an image placed at a position, rotation and size.
const NodeType& stampNode();
// Hydrology (hydrology_nodes.cpp): depression filling, drainage area, river channels.
const NodeType& fillNode();
const NodeType& flowNode();
const NodeType& riversNode();
// Sculpt and paint (sculpt_nodes.cpp, core/sculpt/): strokes painted by hand, a surface and a 0..1 `mask` port.
const NodeType& sculptNode();
const NodeType& paintNode();

std::vector<const NodeType*> allNodeTypes();

}  // namespace orogen::nodes
