// Perlin noise: Improved gradient noise (Perlin 2002): smooth hills of one size.
// Thread-safe and const; the per-sample work is noise::fractalRow() (SIMD, see core/noise/fractal.hpp).
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"

namespace orogen::nodes {

const NodeType& perlinNode() {
  static const auto type = [] {
    NodeTypeBuilder b("perlin", "Perlin noise", NodeCategory::Generator,
                      "Improved gradient noise (Perlin 2002): smooth hills of one size");
    FractalParams f;
    f.kind = noise::FractalKind::Fbm;
    f.frequency = b.spec<double>(frequencyParam(0.4));
    f.amplitude = b.fieldSpec(amplitudeParam(0.5));
    f.elevation = b.spec<double>(elevationParam(0.5));
    f.offsetX = b.spec<double>(offsetXParam());
    f.offsetY = b.spec<double>(offsetYParam());
    b.seed();
    b.notes("Improved gradient noise (Perlin 2002): quintic fade, eight gradient directions, gradients chosen by a seeded hash of the lattice cell (a seeded permutation without a table, so SIMD lanes need no gathers and nothing repeats every 256 cells). Output = `elevation` + `amplitude` × noise, noise in [-1, 1] and exactly 0 at lattice points. Sampled in world metres: `frequency` cells per km.");
    b.reach(Reach::Local);
    b.run([f](const NodeRun& r) { return runFractal(r, f); });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
