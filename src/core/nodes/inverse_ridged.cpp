// Inverse ridged: Ridged multifractal turned upside down: sharp valleys and gullies between rounded highs.
// Thread-safe and const; the per-sample work is noise::fractalRow() (SIMD, see core/noise/fractal.hpp).
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"

namespace orogen::nodes {
namespace {

class InverseRidgedNode final : public NodeType {
 public:
  std::string_view type() const override { return "inverse-ridged"; }
  std::string_view label() const override { return "Inverse ridged"; }
  std::string_view help() const override { return "Ridged multifractal turned upside down: sharp valleys and gullies between rounded highs"; }
  NodeCategory category() const override { return NodeCategory::Generator; }
  Reach reach() const override { return Reach::Local; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::string_view notes() const override {
    return "The ridged multifractal flipped: output = `elevation` + `amplitude` × (1 - ridged), in [`elevation`, `elevation` + `amplitude`]. Same parameters as `ridged`.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> outputs) const override {
    Heightmap& out = *outputs[0];
    return runFractal(ctx, fractalSettings(ctx, noise::FractalKind::InverseRidged), out);
  }

 private:
  const std::vector<ParamSpec> params_ = {
      octavesParam(8), frequencyParam(0.3), lacunarityParam(), persistenceParam(), ridgeOffsetParam(),
      sharpnessParam(), amplitudeParam(1.0), elevationParam(0.0), offsetXParam(), offsetYParam(), seedParam(),
  };
};

}  // namespace

const NodeType& inverseRidgedNode() {
  static const InverseRidgedNode node;
  return node;
}

}  // namespace orogen::nodes
