// Ridged multifractal: Musgrave ridged multifractal: sharp mountain ridges, 1 - |noise| sharpened and weighted by the previous octave.
// Thread-safe and const; the per-sample work is noise::fractalRow() (SIMD, see core/noise/fractal.hpp).
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/fractal_node.hpp"

namespace orogen::nodes {
namespace {

class RidgedNode final : public NodeType {
 public:
  std::string_view type() const override { return "ridged"; }
  std::string_view label() const override { return "Ridged multifractal"; }
  std::string_view help() const override { return "Musgrave ridged multifractal: sharp mountain ridges, 1 - |noise| sharpened and weighted by the previous octave"; }
  NodeCategory category() const override { return NodeCategory::Generator; }
  Reach reach() const override { return Reach::Local; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::string_view notes() const override {
    return "Musgrave's ridged multifractal: per octave signal = (`offset` - \\|noise\\|)², multiplied by a weight = clamp(previous signal × `sharpness`, 0, 1), weighted by `persistence`^k and summed; normalised by `offset`² × the sum of weights into [0, 1]. Output = `elevation` + `amplitude` × that, so it is never below `elevation`.";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> outputs) const override {
    Heightmap& out = *outputs[0];
    return runFractal(ctx, fractalSettings(ctx, noise::FractalKind::Ridged), out);
  }

 private:
  const std::vector<ParamSpec> params_ = {
      octavesParam(8), frequencyParam(0.3), lacunarityParam(), persistenceParam(), ridgeOffsetParam(),
      sharpnessParam(), amplitudeParam(1.0), elevationParam(0.0), offsetXParam(), offsetYParam(), seedParam(),
  };
};

}  // namespace

const NodeType& ridgedNode() {
  static const RidgedNode node;
  return node;
}

}  // namespace orogen::nodes
