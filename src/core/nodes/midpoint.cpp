// Midpoint displacement: Square subdivision: each edge midpoint from its two endpoints and each centre from its four corners, displaced by a shrinking random amount.
//
// Size handling: generated on the smallest (2^n + 1)^2 grid covering the requested W x H, then the
// top-left W x H samples are kept (cropped, never resampled), so any size works and 2^n + 1 sizes use the
// whole grid. Displacements are hashed from world-lattice positions: deterministic for any thread count.
// See core/noise/subdivision.hpp.
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/subdivision_node.hpp"

namespace orogen::nodes {
namespace {

class MidpointNode final : public NodeType {
 public:
  std::string_view type() const override { return "midpoint"; }
  std::string_view label() const override { return "Midpoint displacement"; }
  std::string_view help() const override { return "Square subdivision: each edge midpoint from its two endpoints and each centre from its four corners, displaced by a shrinking random amount"; }
  NodeCategory category() const override { return NodeCategory::Generator; }
  std::string_view untileable() const override { return kSubdivisionUntileable; }
  std::span<const ParamSpec> ownParams() const override { return params_; }
  std::string_view notes() const override {
    return "Like `diamond-square` but each edge midpoint averages only its edge's two endpoints (square subdivision), which shows the grid's axes more. Sizes: generated at the smallest 2^n+1 ≥ max(W, H) and cropped to the top-left W×H (not resampled). Corners keep their seeded raw heights; `tileable` makes 2^n+1 results seamless. Amplitude as for `diamond-square`: the map spans exactly `elevation` ± `amplitude` (its actual raw range is mapped onto it).";
  }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> out) const override {
    return runSubdivision(ctx, false, *out[0]);
  }

 private:
  const std::vector<ParamSpec> params_ = subdivisionParams();
};

}  // namespace

const NodeType& midpointNode() {
  static const MidpointNode node;
  return node;
}

}  // namespace orogen::nodes
