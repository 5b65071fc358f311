#include "core/nodes/all_nodes.hpp"

#include "core/node.hpp"

namespace orogen::nodes {

std::vector<const NodeType*> allNodeTypes() {
  return {
      &constantNode(),
  };
}

}  // namespace orogen::nodes
