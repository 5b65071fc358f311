// fBm (octave Perlin): Fractal Brownian motion: octaves of Perlin noise, each finer and fainter.
// Thread-safe and const; the per-sample work is noise::fractalRow() (SIMD, see core/noise/fractal.hpp).
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"

namespace orogen::nodes {

const NodeType& fbmNode() {
  static const auto type = [] {
    NodeTypeBuilder b("fbm", "fBm (octave Perlin)", NodeCategory::Generator,
                      "Fractal Brownian motion: octaves of Perlin noise, each finer and fainter");
    FractalParams f;
    f.kind = noise::FractalKind::Fbm;
    f.octaves = b.spec<int>(octavesParam(8));
    f.frequency = b.spec<double>(frequencyParam(0.3));
    f.lacunarity = b.spec<double>(lacunarityParam());
    f.persistence = b.spec<double>(persistenceParam());
    f.amplitude = b.fieldSpec(amplitudeParam(0.5));
    f.elevation = b.spec<double>(elevationParam(0.5));
    f.offsetX = b.spec<double>(offsetXParam());
    f.offsetY = b.spec<double>(offsetYParam());
    b.seed();
    b.notes("Sum of `octaves` Perlin layers; octave k has frequency `frequency` × `lacunarity`^k and weight `persistence`^k, each with its own seed. The sum is divided by the sum of the weights, so the output stays within `elevation` ± `amplitude`; with one octave it is exactly the `perlin` node.");
    b.reach(Reach::Local);
    b.run([f](const NodeRun& r) { return runFractal(r, f); });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
