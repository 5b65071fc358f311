// Diamond-square: Fournier-Fussell-Carpenter subdivision: square centres, then diamond centres, displaced by a shrinking random amount.
//
// Size handling: generated on the smallest (2^n + 1)^2 grid covering the requested W x H, then the
// top-left W x H samples are kept (cropped, never resampled), so any size works and 2^n + 1 sizes use the
// whole grid. Displacements are hashed from world-lattice positions: deterministic for any thread count.
// See core/noise/subdivision.hpp.
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/subdivision_node.hpp"

namespace orogen::nodes {

const NodeType& diamondSquareNode() {
  static const auto type = [] {
    NodeTypeBuilder b("diamond-square", "Diamond-square", NodeCategory::Generator,
                      "Fournier-Fussell-Carpenter subdivision: square centres, then diamond centres, displaced by a shrinking random amount");
    const SubdivisionParams p = declareSubdivisionParams(b);
    b.notes("Sizes: diamond-square needs a square grid of 2^n+1 samples. Any other W×H is generated at the smallest 2^n+1 ≥ max(W, H) and the top-left W×H samples are kept (cropped, not resampled, so roughness and spacing are what was asked for). The four corners get seeded random heights that the algorithm never changes. Displacements are hashed from positions on a fixed 16385-sample lattice, so the result does not depend on threads and a 2^n+1 map has the same landforms as the next finer map at their shared samples. `tileable` wraps neighbours and hashes: a 2^n+1 result joins seamlessly with copies of itself. Amplitude: the raw heights' actual range over the kept samples is mapped onto `elevation` ± `amplitude`, so the map's lowest sample is exactly `elevation` - `amplitude` and its highest `elevation` + `amplitude` (a swing of 2 × `amplitude` × max height) for every size, seed and roughness; roughness changes the texture, not the height. Each map is scaled by its own range, so a 2^n+1 map and a finer one agree at shared samples up to that scale (within 0.5% at roughness ≤ 0.6).");
    b.reach(Reach::Global);
    b.untileable(kSubdivisionUntileable);
    b.run([=](const NodeRun& r) { return runSubdivision(r, p, true); });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
