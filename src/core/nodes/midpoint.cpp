// Midpoint displacement: Square subdivision: each edge midpoint from its two endpoints and each centre from its four corners, displaced by a shrinking random amount.
//
// Size handling: generated on the smallest (2^n + 1)^2 grid covering the requested W x H, then the
// top-left W x H samples are kept (cropped, never resampled), so any size works and 2^n + 1 sizes use the
// whole grid. Displacements are hashed from world-lattice positions: deterministic for any thread count.
// See core/noise/subdivision.hpp.
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/subdivision_node.hpp"

namespace orogen::nodes {

const NodeType& midpointNode() {
  static const auto type = [] {
    NodeTypeBuilder b("midpoint", "Midpoint displacement", NodeCategory::Generator,
                      "Square subdivision: each edge midpoint from its two endpoints and each centre from its four corners, displaced by a shrinking random amount");
    const SubdivisionParams p = declareSubdivisionParams(b);
    b.notes("Like `diamond-square` but each edge midpoint averages only its edge's two endpoints (square subdivision), which shows the grid's axes more. Sizes: generated at the smallest 2^n+1 ≥ max(W, H) and cropped to the top-left W×H (not resampled). Corners keep their seeded raw heights; `tileable` makes 2^n+1 results seamless. Amplitude as for `diamond-square`: the map spans exactly `elevation` ± `amplitude` (its actual raw range is mapped onto it).");
    b.reach(Reach::Global);
    b.untileable(kSubdivisionUntileable);
    b.run([=](const NodeRun& r) { return runSubdivision(r, p, false); });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
