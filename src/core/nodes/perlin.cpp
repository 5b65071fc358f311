// Perlin noise: Improved gradient noise (Perlin 2002): smooth hills of one size.
// Thread-safe and const; the per-sample work is noise::fractalRow() (SIMD, see core/noise/fractal.hpp).
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"

namespace orogen::nodes {
namespace {

class PerlinNode final : public NodeType {
 public:
  std::string_view type() const override { return "perlin"; }
  std::string_view label() const override { return "Perlin noise"; }
  std::string_view help() const override { return "Improved gradient noise (Perlin 2002): smooth hills of one size"; }
  NodeCategory category() const override { return NodeCategory::Generator; }
  Reach reach() const override { return Reach::Local; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::string_view notes() const override {
    return "Improved gradient noise (Perlin 2002): quintic fade, eight gradient directions, gradients chosen by a seeded hash of the lattice cell (a seeded permutation without a table, so SIMD lanes need no gathers and nothing repeats every 256 cells). Output = `elevation` + `amplitude` × noise, noise in [-1, 1] and exactly 0 at lattice points. Sampled in world metres: `frequency` cells per km.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> outputs) const override {
    Heightmap& out = *outputs[0];
    return runFractal(ctx, fractalSettings(ctx, noise::FractalKind::Fbm), out);
  }

 private:
  const std::vector<ParamSpec> params_ = {
      frequencyParam(0.4), amplitudeParam(0.5), elevationParam(0.5), offsetXParam(), offsetYParam(), seedParam(),
  };
};

}  // namespace

const NodeType& perlinNode() {
  static const PerlinNode node;
  return node;
}

}  // namespace orogen::nodes
