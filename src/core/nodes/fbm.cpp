// fBm (octave Perlin): Fractal Brownian motion: octaves of Perlin noise, each finer and fainter.
// Thread-safe and const; the per-sample work is noise::fractalRow() (SIMD, see core/noise/fractal.hpp).
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"

namespace orogen::nodes {
namespace {

class FbmNode final : public NodeType {
 public:
  std::string_view type() const override { return "fbm"; }
  std::string_view label() const override { return "fBm (octave Perlin)"; }
  std::string_view help() const override { return "Fractal Brownian motion: octaves of Perlin noise, each finer and fainter"; }
  NodeCategory category() const override { return NodeCategory::Generator; }
  Reach reach() const override { return Reach::Local; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::string_view notes() const override {
    return "Sum of `octaves` Perlin layers; octave k has frequency `frequency` × `lacunarity`^k and weight `persistence`^k, each with its own seed. The sum is divided by the sum of the weights, so the output stays within `elevation` ± `amplitude`; with one octave it is exactly the `perlin` node.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> outputs) const override {
    Heightmap& out = *outputs[0];
    return runFractal(ctx, fractalSettings(ctx, noise::FractalKind::Fbm), out);
  }

 private:
  const std::vector<ParamSpec> params_ = {
      octavesParam(8), frequencyParam(0.3), lacunarityParam(), persistenceParam(), amplitudeParam(0.5),
      elevationParam(0.5), offsetXParam(), offsetYParam(), seedParam(),
  };
};

}  // namespace

const NodeType& fbmNode() {
  static const FbmNode node;
  return node;
}

}  // namespace orogen::nodes
