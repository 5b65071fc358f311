// The list of every node type. Add a new node: write nodes/NAME.cpp defining a NodeType, declare its
// accessor here, and add it to allNodeTypes() in all_nodes.cpp. Menu order follows this list.
#pragma once

#include <vector>

namespace orogen {
class NodeType;
}

namespace orogen::nodes {

const NodeType& constantNode();

std::vector<const NodeType*> allNodeTypes();

}  // namespace orogen::nodes
