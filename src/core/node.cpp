#include "core/node.hpp"

#include "core/nodes/all_nodes.hpp"

namespace orogen {

std::string_view categoryName(NodeCategory c) {
  switch (c) {
    case NodeCategory::Generator: return "generator";
    case NodeCategory::Filter: return "filter";
    case NodeCategory::Combiner: return "combiner";
  }
  return "?";
}

std::span<const ParamSpec> NodeType::schema() const { return schema_; }

static std::vector<ParamSpec> commonParams(NodeCategory c) {
  std::vector<ParamSpec> out;
  if (c == NodeCategory::Generator) {
    out.push_back(enumParam(kBlendKey, "Blend", {"replace", "add", "subtract", "multiply", "max", "min"}, 0,
                            "How this generator combines with the node above it"));
    out.push_back(floatParam(kWeightKey, "Weight", 0.0, 2.0, 1.0, "",
                             "Strength of this node's contribution (0 = no effect)"));
  }
  return out;
}

NodeRegistry::NodeRegistry() {
  types_ = nodes::allNodeTypes();
  for (const NodeType* t : types_) {
    auto& schema = t->schema_;
    schema.assign(t->ownParams().begin(), t->ownParams().end());
    for (auto& p : commonParams(t->category())) schema.push_back(std::move(p));
  }
}

const NodeRegistry& NodeRegistry::instance() {
  static const NodeRegistry registry;  // thread-safe initialisation (C++11 magic statics)
  return registry;
}

const NodeType* NodeRegistry::find(std::string_view type) const {
  for (const NodeType* t : types_)
    if (t->type() == type) return t;
  return nullptr;
}

}  // namespace orogen
