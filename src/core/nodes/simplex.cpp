// Simplex noise (2D, skewed triangular lattice as in OpenSimplex2's 2D variant: patent-free) with the
// shared fractal options (fBm, billow, ridged), octaves and domain warp. SIMD: toolbox_noise_simd.cpp.
#include "core/nodes/fractal_node.hpp"
#include "core/nodes/toolbox_noise.hpp"
#include "core/nodes/toolbox_params.hpp"
#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {
namespace {

Status runSimplex(const NodeRunContext& ctx, Heightmap& out) {
  return toolbox::runNoise(ctx, toolbox::noiseSettings(ctx, toolbox::Basis::Simplex), out);
}

}  // namespace

const NodeType& simplexNode() {
  static const toolbox::ToolboxNode node{
      "simplex", "Simplex noise",
      "Smooth gradient noise on a triangular lattice (fewer grid artefacts than Perlin), with fractal options",
      NodeCategory::Generator,
      {toolbox::fractalParam(), octavesParam(8), frequencyParam(0.3), lacunarityParam(), persistenceParam(),
       amplitudeParam(0.5), elevationParam(0.5), toolbox::warpParam(), toolbox::warpFrequencyParam(),
       offsetXParam(), offsetYParam(), seedParam()},
      &runSimplex,
      "2D simplex noise: the plane is skewed onto a triangular lattice, each sample sums the radially "
      "attenuated gradient contributions (0.5 - r²)⁴ of its three triangle corners (8 gradient directions "
      "from a seeded lattice hash), scaled by 70 and clamped to [-1, 1]. Fractal: `fbm` sums octaves "
      "weighted by `persistence`^k; `billow` uses 2|n| - 1 (puffy, rounded); `ridged` uses 2(1 - |n|)² - 1 "
      "(sharp crests). Output = `elevation` + `amplitude` × the weighted mean of the octaves. `warp` > 0 "
      "displaces every sample's position by a Perlin fBm field of that many metres (domain warp).", Reach::Local};
  return node;
}

}  // namespace orogen::nodes
