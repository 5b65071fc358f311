// Simplex noise (2D, skewed triangular lattice as in OpenSimplex2's 2D variant: patent-free) with the
// shared fractal options (fBm, billow, ridged), octaves and domain warp. SIMD: toolbox_noise_simd.cpp.
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"
#include "core/nodes/toolbox_noise.hpp"
#include "core/nodes/toolbox_params.hpp"
#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {

const NodeType& simplexNode() {
  static const auto type = [] {
    NodeTypeBuilder b("simplex", "Simplex noise", NodeCategory::Generator,
                      "Smooth gradient noise on a triangular lattice (fewer grid artefacts than Perlin), with fractal options");
    toolbox::NoiseParams p;
    p.basis = toolbox::Basis::Simplex;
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
    b.notes("2D simplex noise: the plane is skewed onto a triangular lattice, each sample sums the radially "
            "attenuated gradient contributions (0.5 - r²)⁴ of its three triangle corners (8 gradient directions "
            "from a seeded lattice hash), scaled by 70 and clamped to [-1, 1]. Fractal: `fbm` sums octaves "
            "weighted by `persistence`^k; `billow` uses 2|n| - 1 (puffy, rounded); `ridged` uses 2(1 - |n|)² - 1 "
            "(sharp crests). Output = `elevation` + `amplitude` × the weighted mean of the octaves. `warp` > 0 "
            "displaces every sample's position by a Perlin fBm field of that many metres (domain warp).");
    b.reach(Reach::Local);
    b.run([=](const NodeRun& r) { return toolbox::runNoise(r.context(), toolbox::noiseSettings(r, p), r.height()); });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
