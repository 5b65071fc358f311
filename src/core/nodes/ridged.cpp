// Ridged multifractal: Musgrave ridged multifractal: sharp mountain ridges, 1 - |noise| sharpened and weighted by the previous octave.
// Thread-safe and const; the per-sample work is noise::fractalRow() (SIMD, see core/noise/fractal.hpp).
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"

namespace orogen::nodes {

const NodeType& ridgedNode() {
  static const auto type = [] {
    NodeTypeBuilder b("ridged", "Ridged multifractal", NodeCategory::Generator,
                      "Musgrave ridged multifractal: sharp mountain ridges, 1 - |noise| sharpened and weighted by the previous octave");
    FractalParams f;
    f.kind = noise::FractalKind::Ridged;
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
    b.notes("Musgrave's ridged multifractal: per octave signal = (`offset` - \\|noise\\|)², multiplied by a weight = clamp(previous signal × `sharpness`, 0, 1), weighted by `persistence`^k and summed; normalised by `offset`² × the sum of weights into [0, 1]. Output = `elevation` + `amplitude` × that, so it is never below `elevation`.");
    b.reach(Reach::Local);
    b.run([f](const NodeRun& r) { return runFractal(r, f); });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
