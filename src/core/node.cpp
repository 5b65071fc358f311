#include "core/node.hpp"

#include <algorithm>
#include <stdexcept>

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

std::string_view reachName(Reach r) {
  switch (r) {
    case Reach::Local: return "local";
    case Reach::Radius: return "radius";
    case Reach::Range: return "range";
    case Reach::Global: return "global";
  }
  return "?";
}

namespace {
constexpr InputSpec kInputSpec{kInputKey, "Input", "The node this one works on (a generator: what it blends onto)",
                               false, "a flat map at 0"};
constexpr InputSpec kInput2Spec{kInput2Key, "Second input", "The other node a combiner combines with its input", true,
                                ""};
constexpr InputSpec kMaskSpec{kMaskKey, "Mask", "Where this node applies: 0..1 (the node's height port is blended by it)",
                              false, "everywhere"};
constexpr std::array<InputSpec, 3> kCombinerInputs{{kInputSpec, kInput2Spec, kMaskSpec}};
constexpr std::array<InputSpec, 2> kSingleInputs{{kInputSpec, kMaskSpec}};
constexpr PortSpec kHeightPortSpec{kHeightPort, "Height", "The node's terrain (normalised height)"};

std::span<const InputSpec> categoryInputs(NodeCategory c) {
  if (c == NodeCategory::Combiner) return kCombinerInputs;
  return kSingleInputs;
}

// Input keys are attributes of <node> in project files: these are taken.
constexpr std::array<std::string_view, 6> kReservedKeys{"id", "type", "name", "enabled", "x", "y"};

bool validInputKey(std::string_view key) {
  if (key.empty() || !(key[0] >= 'a' && key[0] <= 'z')) return false;
  for (char c : key)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return std::find(kReservedKeys.begin(), kReservedKeys.end(), key) == kReservedKeys.end();
}
}  // namespace

std::span<const InputSpec> NodeType::inputs() const {
  if (inputs_.empty()) return categoryInputs(category());
  return inputs_;
}

int NodeType::inputIndex(std::string_view key) const {
  const auto in = inputs();
  for (std::size_t i = 0; i < in.size(); ++i)
    if (in[i].key == key) return int(i);
  return -1;
}

Error noSuchInput(const NodeType& type, std::string_view key) {
  std::string keys;
  for (const InputSpec& s : type.inputs()) keys += (keys.empty() ? "" : ", ") + std::string(s.key);
  return Error::usage("a " + std::string(type.type()) + " node has no input '" + std::string(key) + "' (inputs: " +
                      keys + ")");
}

std::span<const PortSpec> NodeType::outputs() const {
  if (outputs_.empty()) return {&kHeightPortSpec, 1};
  return outputs_;
}

int NodeType::outputIndex(std::string_view port) const {
  if (port.empty()) return 0;
  const auto ports = outputs();
  for (std::size_t i = 0; i < ports.size(); ++i)
    if (ports[i].name == port) return int(i);
  return -1;
}

Error noSuchPort(const NodeType& type, std::string_view port) {
  std::string ports;
  for (const PortSpec& p : type.outputs()) ports += (ports.empty() ? "" : ", ") + std::string(p.name);
  return Error::usage("a " + std::string(type.type()) + " node has no port '" + std::string(port) + "' (ports: " +
                      ports + ")");
}

std::span<const ParamSpec> NodeType::schema() const { return schema_; }

static std::vector<ParamSpec> commonParams(NodeCategory c) {
  std::vector<ParamSpec> out;
  if (c == NodeCategory::Generator) {
    out.push_back(enumParam(kBlendKey, "Blend", {"replace", "add", "subtract", "multiply", "max", "min"}, 0,
                            "How this generator combines with its input (the node it works on)"));
    out.push_back(floatParam(kWeightKey, "Weight", 0.0, 2.0, 1.0, "",
                             "Strength of this node's contribution (0 = no effect)"));
  }
  return out;
}

void NodeRegistry::prepare(const NodeType& type) {
  const NodeType* t = &type;
  auto& schema = t->schema_;
  schema.assign(t->ownParams().begin(), t->ownParams().end());
  for (auto& p : commonParams(t->category())) schema.push_back(std::move(p));
  t->outputs_.assign(1, kHeightPortSpec);
  t->outputs_.insert(t->outputs_.end(), t->ownOutputs().begin(), t->ownOutputs().end());
  // Inputs: the category's first input(s), the type's own, the mask last.
  const auto base = categoryInputs(t->category());
  t->inputs_.assign(base.begin(), base.end() - 1);
  t->inputs_.insert(t->inputs_.end(), t->ownInputs().begin(), t->ownInputs().end());
  t->inputs_.push_back(base.back());
  for (std::size_t i = 0; i < t->inputs_.size(); ++i) {
    const std::string_view key = t->inputs_[i].key;
    if (!validInputKey(key))
      throw std::logic_error("node type " + std::string(t->type()) + ": input key '" + std::string(key) +
                             "' is not [a-z][a-z0-9_]* or is a reserved <node> attribute");
    for (std::size_t j = 0; j < i; ++j)
      if (t->inputs_[j].key == key)
        throw std::logic_error("node type " + std::string(t->type()) + ": input '" + std::string(key) + "' twice");
    for (const ParamSpec& p : t->schema_)
      if (p.key == key)
        throw std::logic_error("node type " + std::string(t->type()) + ": '" + std::string(key) +
                               "' is both an input and a parameter");
  }
}

NodeRegistry::NodeRegistry() {
  types_ = nodes::allNodeTypes();
  for (const NodeType* t : types_) prepare(*t);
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
