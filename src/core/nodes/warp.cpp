// Domain warp filter: resamples its input at positions displaced by a smooth noise field ("perturbation"),
// bending straight features into marble-like swirls. The displacement is the core's Perlin fBm
// (noise::fractalRow, SIMD) in world metres, so the result does not depend on the resolution.
#include <cmath>
#include <vector>

#include "core/hash.hpp"
#include "core/nodes/fractal_node.hpp"
#include "core/nodes/toolbox_util.hpp"
#include "core/noise/fractal.hpp"
#include "core/tiling.hpp"

namespace orogen::nodes {
namespace {

// Samples are displaced by at most `strength`, plus the bilinear neighbour.
int warpReach(const ParamSet& p, double spacingMetres) {
  return int(std::min(std::ceil(p.get("strength") / spacingMetres), double(kMaxWorldSize))) + 2;
}

Status runWarp(const NodeRunContext& ctx, Heightmap& out) {
  const Heightmap& in = *ctx.input;
  const int W = out.width(), H = out.height(), ox = out.originX(), oy = out.originY();
  const double sp = out.spacingMetres();
  noise::FractalSettings fx;
  fx.kind = noise::FractalKind::Fbm;
  fx.octaves = ctx.params.getInt("octaves");
  fx.frequencyPerKm = ctx.params.get("frequency");
  fx.amplitude = 1.0;
  fx.elevation = 0.0;
  noise::FractalSettings fy = fx;
  fx.seed = mix64(ctx.seed ^ 0x5857u);
  fy.seed = mix64(ctx.seed ^ 0x5957u);
  const float strengthPx = float(ctx.params.get("strength") / sp);
  return toolbox::forRows(ctx, H, [&](int y0, int y1) {
    std::vector<float> dx(static_cast<std::size_t>(W)), dy(static_cast<std::size_t>(W));
    for (int y = y0; y < y1; ++y) {
      noise::fractalRow(fx, sp, oy + y, W, dx.data(), ox);
      noise::fractalRow(fy, sp, oy + y, W, dy.data(), ox);
      float* o = out.row(y);
      // The displaced position in world samples, then in this map's (a window's origin is an exact shift).
      for (int x = 0; x < W; ++x)
        o[x] = in.sampleBilinear(double(float(ox + x) + dx[std::size_t(x)] * strengthPx) - double(ox),
                                 double(float(oy + y) + dy[std::size_t(x)] * strengthPx) - double(oy));
    }
  });
}

}  // namespace

const NodeType& warpNode() {
  static const toolbox::ToolboxNode node{
      "warp", "Domain warp", "Bends the terrain by moving where each point is sampled (marble-like swirls)",
      NodeCategory::Filter,
      {floatParam("strength", "Strength", 0.0, 100000.0, 300.0, "m", "Largest displacement of a sample"),
       floatParam("frequency", "Frequency", 0.01, 200.0, 0.5, "per km", "Frequency of the displacement noise"),
       intParam("octaves", "Octaves", 1, noise::kMaxOctaves, 3, "Detail of the displacement field"),
       seedParam()},
      &runWarp,
      "out(p) = in(p + strength × (n₁(p), n₂(p))) with n₁, n₂ two independent Perlin fBm fields in [-1, 1] "
      "(world coordinates), sampled bilinearly and clamped at the terrain's edges.", Reach::Radius, &warpReach};
  return node;
}

}  // namespace orogen::nodes
