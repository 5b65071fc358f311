#include "core/nodes/all_nodes.hpp"

#include "core/node.hpp"

namespace orogen::nodes {

std::vector<const NodeType*> allNodeTypes() {
  return {
      &constantNode(),
      &perlinNode(),
      &fbmNode(),
      &ridgedNode(),
      &inverseRidgedNode(),
      &diamondSquareNode(),
      &midpointNode(),
      &terraceNode(),
      &radialNode(),
      &linearGradientNode(),
      &clampNode(),
      &remapNode(),
      &normaliseNode(),
      &invertNode(),
      &powerNode(),
      &curveNode(),
      &blurNode(),
      &sharpenNode(),
      &whiteNoiseNode(),
      &quantiseNode(),
      &heightMaskNode(),
      &slopeMaskNode(),
      &mixNode(),
      &lerpNode(),
      &addNode(),
      &subtractNode(),
      &multiplyNode(),
      &minNode(),
      &maxNode(),
      &joinNode(),
      &simplexNode(),
      &valueNoiseNode(),
      &worleyNode(),
      &voronoiNode(),
      &warpNode(),
      &imageNode(),
      &hydraulicNode(),
      &thermalNode(),
      &streamPowerNode(),
      &coastNode(),
      &lsystemNode(),
      &pathNode(),
      &stampNode(),
      &fillNode(),
      &flowNode(),
      &riversNode(),
      &sculptNode(),
      &paintNode(),
  };
}

}  // namespace orogen::nodes
