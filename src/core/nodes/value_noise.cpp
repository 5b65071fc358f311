// Value noise: seeded random values at lattice points, interpolated with smoothstep or quintic fade, with
// the shared fractal options and domain warp. SIMD: toolbox_noise_simd.cpp.
#include "core/nodes/fractal_node.hpp"
#include "core/nodes/toolbox_noise.hpp"
#include "core/nodes/toolbox_params.hpp"
#include "core/nodes/toolbox_util.hpp"

namespace orogen::nodes {
namespace {

Status runValueNoise(const NodeRunContext& ctx, Heightmap& out) {
  return toolbox::runNoise(ctx, toolbox::noiseSettings(ctx, toolbox::Basis::Value), out);
}

}  // namespace

const NodeType& valueNoiseNode() {
  static const toolbox::ToolboxNode node{
      "value-noise", "Value noise",
      "Random heights on a square lattice, smoothly interpolated; blockier than gradient noise",
      NodeCategory::Generator,
      {enumParam("interpolation", "Interpolation", {"smoothstep", "quintic"}, 1,
                 "smoothstep: 3t² - 2t³; quintic: 6t⁵ - 15t⁴ + 10t³ (smooth slopes across cells)"),
       toolbox::fractalParam(), octavesParam(8), frequencyParam(0.3), lacunarityParam(), persistenceParam(),
       amplitudeParam(0.5), elevationParam(0.5), toolbox::warpParam(), toolbox::warpFrequencyParam(),
       offsetXParam(), offsetYParam(), seedParam()},
      &runValueNoise,
      "Each lattice point gets a random value in [-1, 1] from a seeded hash; samples interpolate the four "
      "surrounding values bilinearly after fading the cell fractions (smoothstep or quintic). With one "
      "octave the node passes exactly through those values at lattice points. Fractal and warp options as "
      "for `simplex`.", Reach::Local};
  return node;
}

}  // namespace orogen::nodes
