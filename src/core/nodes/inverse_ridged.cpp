// Inverse ridged: Ridged multifractal turned upside down: sharp valleys and gullies between rounded highs.
// Thread-safe and const; the per-sample work is noise::fractalRow() (SIMD, see core/noise/fractal.hpp).
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"

namespace orogen::nodes {

const NodeType& inverseRidgedNode() {
  static const auto type = [] {
    NodeTypeBuilder b("inverse-ridged", "Inverse ridged", NodeCategory::Generator,
                      "Ridged multifractal turned upside down: sharp valleys and gullies between rounded highs");
    FractalParams f;
    f.kind = noise::FractalKind::InverseRidged;
    f.octaves = b.spec<int>(octavesParam(8));
    f.frequency = b.spec<double>(frequencyParam(0.3));
    f.lacunarity = b.spec<double>(lacunarityParam());
    f.persistence = b.spec<double>(persistenceParam());
    f.ridgeOffset = b.spec<double>(ridgeOffsetParam());
    f.sharpness = b.spec<double>(sharpnessParam());
    f.amplitude = b.fieldSpec(amplitudeParam(1.0));
    f.elevation = b.spec<double>(elevationParam(0.0));
    f.offsetX = b.spec<double>(offsetXParam());
    f.offsetY = b.spec<double>(offsetYParam());
    b.seed();
    b.notes("The ridged multifractal flipped: output = `elevation` + `amplitude` × (1 - ridged), in [`elevation`, `elevation` + `amplitude`]. Same parameters as `ridged`.");
    b.reach(Reach::Local);
    b.run([f](const NodeRun& r) { return runFractal(r, f); });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
