// Constant: a flat field at a given height. Useful as a base to add onto, and in tests.
#include <algorithm>

#include "core/node_builder.hpp"
#include "core/nodes/all_nodes.hpp"

namespace orogen::nodes {

const NodeType& constantNode() {
  static const auto type = [] {
    NodeTypeBuilder b("constant", "Constant", NodeCategory::Generator, "A flat field at one height");
    const auto height = b.spec<float>(
        floatParam("height", "Height", -1.0, 2.0, 0.5, "× max height", "Height of the field (1 = max height)"));
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) {
      Heightmap& out = r.height();
      const float h = r[height];
      const int w = r.width();
      return r.forEachRow([&](int y) { std::fill_n(out.row(y), w, h); });
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
