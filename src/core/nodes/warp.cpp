// Domain warp filter: resamples its input at positions displaced by a smooth noise field ("perturbation"),
// bending straight features into marble-like swirls. The displacement is the core's Perlin fBm
// (noise::fractalRow, SIMD) in world metres, so the result does not depend on the resolution.
#include <cmath>
#include <vector>

#include "core/hash.hpp"
#include "core/nodes/fractal_node.hpp"
#include "core/node_builder.hpp"
#include "core/noise/fractal.hpp"
#include "core/tiling.hpp"

namespace orogen::nodes {

const NodeType& warpNode() {
  static const auto type = [] {
    NodeTypeBuilder b("warp", "Domain warp", NodeCategory::Filter,
                      "Bends the terrain by moving where each point is sampled (marble-like swirls)");
    const FieldHandle strength = b.field("strength", "Strength", 0.0, 100000.0, 300.0, "m", "Largest displacement of a sample");
    const auto frequency = b.param("frequency", "Frequency", 0.01, 200.0, 0.5, "per km", "Frequency of the displacement noise");
    const auto octaves = b.intParam("octaves", "Octaves", 1, noise::kMaxOctaves, 3, "Detail of the displacement field");
    b.seed();
    b.notes("out(p) = in(p + strength × (n₁(p), n₂(p))) with n₁, n₂ two independent Perlin fBm fields in [-1, 1] "
            "(world coordinates), sampled bilinearly and clamped at the terrain's edges.");
    // Samples are displaced by at most the strength (its driver's largest value), plus the bilinear neighbour.
    b.reach(Reach::Radius, [=](const NodeValues& v, double spacingMetres) {
      return int(std::min(std::ceil(v.upper(strength) / spacingMetres), double(kMaxWorldSize))) + 2;
    });
    b.run([=](const NodeRun& r) {
      const Heightmap& in = r.input();
      Heightmap& out = r.height();
      const int W = r.width(), ox = r.worldX(0), oy = r.worldY(0);
      const double sp = r.spacing();
      noise::FractalSettings fx;
      fx.kind = noise::FractalKind::Fbm;
      fx.octaves = r[octaves];
      fx.frequencyPerKm = r[frequency];
      fx.amplitude = 1.0;
      fx.elevation = 0.0;
      noise::FractalSettings fy = fx;
      fx.seed = mix64(r.seed() ^ 0x5857u);
      fy.seed = mix64(r.seed() ^ 0x5957u);
      const RowField strengthField = r.field(strength);
      const float strengthPx = float(strengthField.value() / sp);
      return r.forEachRow([&](int y) {
        thread_local std::vector<float> dx, dy;
        dx.resize(std::size_t(W));
        dy.resize(std::size_t(W));
        noise::fractalRow(fx, sp, oy + y, W, dx.data(), ox);
        noise::fractalRow(fy, sp, oy + y, W, dy.data(), ox);
        const float* s = strengthField.row(y);
        float* o = out.row(y);
        // The displaced position in world samples, then in this map's (a window's origin is an exact shift). An
        // undriven strength is the constant's exact value in pixels; a driven one its float per sample.
        for (int x = 0; x < W; ++x) {
          const float px = strengthField.varies() ? float(double(s[x]) / sp) : strengthPx;
          o[x] = in.sampleBilinear(double(float(ox + x) + dx[std::size_t(x)] * px) - double(ox),
                                   double(float(oy + y) + dy[std::size_t(x)] * px) - double(oy));
        }
      });
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
