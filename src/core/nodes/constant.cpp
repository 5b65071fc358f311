// Constant: a flat field at a given height. Useful as a base to add onto, and in tests.
#include "core/node.hpp"
#include "core/parallel.hpp"

#include <algorithm>

namespace orogen::nodes {
namespace {

class ConstantNode final : public NodeType {
 public:
  std::string_view type() const override { return "constant"; }
  std::string_view label() const override { return "Constant"; }
  std::string_view help() const override { return "A flat field at one height"; }
  NodeCategory category() const override { return NodeCategory::Generator; }
  Reach reach() const override { return Reach::Local; }
  std::span<const ParamSpec> ownParams() const override { return params_; }

  Status run(const NodeRunContext& ctx, std::span<Heightmap* const> outputs) const override {
    Heightmap& out = *outputs[0];
    const float h = ctx.params.getFloat("height");
    const int w = out.width();
    if (!ctx.rows.forRows(out.height(), [&](int y0, int y1) {
          for (int y = y0; y < y1; ++y) std::fill_n(out.row(y), w, h);
        }))
      return Error::cancelled();
    return {};
  }

 private:
  const std::vector<ParamSpec> params_ = {
      floatParam("height", "Height", -1.0, 2.0, 0.5, "× max height", "Height of the field (1 = max height)"),
  };
};

}  // namespace

const NodeType& constantNode() {
  static const ConstantNode node;
  return node;
}

}  // namespace orogen::nodes
