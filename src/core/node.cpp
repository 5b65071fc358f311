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
constexpr std::array<SlotSpec, kSlotCount> kSlots{{
    {Slot::Input, "input", "Input", "The node this one works on (empty: none, a flat map)"},
    {Slot::Input2, "input2", "Second input", "The other node a combiner combines with its input"},
    {Slot::Mask, "mask", "Mask", "Where this node applies: 0..1 (the node's height port is blended by it)"},
}};
constexpr std::array<SlotSpec, 2> kSingleInputSlots{{kSlots[0], kSlots[2]}};
constexpr PortSpec kHeightPortSpec{kHeightPort, "Height", "The node's terrain (normalised height)"};
}  // namespace

std::span<const SlotSpec> allSlots() { return kSlots; }
const SlotSpec& slotSpec(Slot slot) { return kSlots[std::size_t(slot)]; }
std::optional<Slot> findSlot(std::string_view key) {
  for (const SlotSpec& s : kSlots)
    if (s.key == key) return s.slot;
  return std::nullopt;
}

std::span<const SlotSpec> NodeType::inputSlots() const {
  if (category() == NodeCategory::Combiner) return kSlots;
  return kSingleInputSlots;
}

bool NodeType::hasSlot(Slot slot) const {
  for (const SlotSpec& s : inputSlots())
    if (s.slot == slot) return true;
  return false;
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

NodeRegistry::NodeRegistry() {
  types_ = nodes::allNodeTypes();
  for (const NodeType* t : types_) {
    auto& schema = t->schema_;
    schema.assign(t->ownParams().begin(), t->ownParams().end());
    for (auto& p : commonParams(t->category())) schema.push_back(std::move(p));
    t->outputs_.assign(1, kHeightPortSpec);
    t->outputs_.insert(t->outputs_.end(), t->ownOutputs().begin(), t->ownOutputs().end());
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
