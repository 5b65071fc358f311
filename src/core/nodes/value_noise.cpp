// Value noise: seeded random values at lattice points, interpolated with smoothstep or quintic fade, with
// the shared fractal options and domain warp. SIMD: toolbox_noise_simd.cpp.
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"
#include "core/nodes/toolbox_noise.hpp"
#include "core/nodes/toolbox_params.hpp"
#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {

const NodeType& valueNoiseNode() {
  static const auto type = [] {
    NodeTypeBuilder b("value-noise", "Value noise", NodeCategory::Generator,
                      "Random heights on a square lattice, smoothly interpolated; blockier than gradient noise");
    toolbox::NoiseParams p;
    p.basis = toolbox::Basis::Value;
    p.interpolation = b.enumParam<toolbox::Interp>(
        "interpolation", "Interpolation", {"smoothstep", "quintic"}, 1,
        "smoothstep: 3t² - 2t³; quintic: 6t⁵ - 15t⁴ + 10t³ (smooth slopes across cells)");
    p.fractal = b.spec<toolbox::Fractal>(toolbox::fractalParam());
    p.octaves = b.spec<int>(octavesParam(8));
    p.frequency = b.spec<double>(frequencyParam(0.3));
    p.lacunarity = b.spec<double>(lacunarityParam());
    p.persistence = b.spec<double>(persistenceParam());
    p.amplitude = b.spec<double>(amplitudeParam(0.5));
    p.elevation = b.spec<double>(elevationParam(0.5));
    p.warp = b.spec<double>(toolbox::warpParam());
    p.warpFrequency = b.spec<double>(toolbox::warpFrequencyParam());
    p.offsetX = b.spec<double>(offsetXParam());
    p.offsetY = b.spec<double>(offsetYParam());
    b.seed();
    b.notes("Each lattice point gets a random value in [-1, 1] from a seeded hash; samples interpolate the four "
            "surrounding values bilinearly after fading the cell fractions (smoothstep or quintic). With one "
            "octave the node passes exactly through those values at lattice points. Fractal and warp options as "
            "for `simplex`.");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) { return toolbox::runNoise(r.context(), toolbox::noiseSettings(r, p), r.height()); });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
