#include "core/eval_plan.hpp"

#include <algorithm>

#include "core/hash.hpp"

namespace orogen::evalplan {
namespace {

// An input as the node's key sees it: the producer's key and the port it reads.
struct InputKey {
  std::uint64_t key = 0;
  int port = 0;
};

// inputs: input, input2, mask (zero where the type has none: the keys of the three-slot model), the type's own
// inputs, then the maps driving parameters.
std::uint64_t nodeKey(const TerrainSettings& t, int width, int height, const TileRect& window, const Node& n,
                      const std::vector<InputKey>& inputs, const Document& doc, const std::pair<float, float>* range) {
  Hasher h;
  h.add(std::uint64_t(width)).add(std::uint64_t(height)).add(t.sizeMetres).add(t.maxHeightMetres);
  if (window.width > 0)  // a window of the world: where it is (the whole world's keys are unchanged)
    h.add(std::string_view("window")).add(std::uint64_t(window.x0)).add(std::uint64_t(window.y0))
        .add(std::uint64_t(window.width)).add(std::uint64_t(window.height));
  h.add(std::uint64_t(t.seed)).add(n.typeName());
  if (n.type && n.type->usesSeaLevel()) h.add(std::uint64_t(t.hasSea)).add(t.hasSea ? t.seaLevelMetres : 0.0);
  for (double v : n.params.values()) h.add(v);
  // A file parameter counts by the file it names (its canonical path), not by how the project spells it, so
  // "dem.png", "./dem.png" and "/abs/dem.png" give one key, and the same text in another folder another key.
  const auto schema = n.params.schema();
  for (std::size_t i = 0; i < schema.size(); ++i) {
    const std::string& s = n.params.texts()[i];
    h.add(std::string_view(schema[i].isFile && !s.empty() ? doc.documentPath(s) : s));
  }
  for (const InputKey& in : inputs) h.add(in.key).add(std::uint64_t(in.port));
  for (std::size_t i = 0; i < schema.size(); ++i)
    if (const ParamDriver* d = n.params.driver(i)) h.add(std::string_view("driver")).add(std::uint64_t(i)).add(d->min).add(d->max);
  if (range) h.add(std::string_view("world range")).add(double(range->first)).add(double(range->second));
  return h.value();
}

}  // namespace

Source resolve(const Document& doc, const PortRef& link) {
  for (PortRef ref = link;;) {
    if (ref.empty()) return {};
    const std::size_t k = std::size_t(doc.indexOf(ref.node));  // validate() guaranteed it exists, no cycle
    const Node& n = doc.nodes[k];
    const int port = n.type->outputIndex(ref.port);
    if (n.enabled) return {int(k), port};
    if (port != 0) return {};     // a disabled node's own ports: none
    ref = n.link(kInputKey);     // its height: what feeds it, passed through
  }
}

// The world range a Range node of a window evaluation uses (EvalOptions::worldRanges); null: its own.
const std::pair<float, float>* worldRangeOf(const Node& n, const TileRect& window, const RangeMap* ranges) {
  if (window.width <= 0 || !ranges || n.type->reach() != Reach::Range) return nullptr;
  const auto r = ranges->find(n.id);
  return r == ranges->end() ? nullptr : &r->second;
}

Result<Plan> makePlan(const Document& doc, const TerrainSettings& terrain, const std::vector<PortRef>& outputs,
                      const TileRect& window, const RangeMap* ranges) {
  const std::size_t n = doc.nodes.size();
  Plan plan;
  plan.inputs.resize(n);
  plan.drivers.resize(n);
  plan.wanted.resize(n);
  plan.keys.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    plan.wanted[i].assign(doc.nodes[i].type->outputs().size(), false);
    const Node& node = doc.nodes[i];
    plan.inputs[i].resize(node.type->inputs().size());
    for (std::size_t k = 0; k < node.links.size(); ++k) plan.inputs[i][k] = resolve(doc, node.links[k]);
    for (std::size_t p = 0; p < node.params.schema().size(); ++p)
      if (const ParamDriver* d = node.params.driver(p)) {
        // Unresolved (a disabled producer's own port, a chain ending in nothing): an empty source, so the
        // parameter keeps its value and the keys of the other drivers keep their places.
        plan.drivers[i].push_back(p);
        plan.inputs[i].push_back(resolve(doc, d->link));
      }
  }
  // Needed: what the terrain and the requested outputs read, transitively.
  std::vector<bool> needed(n, false);
  std::vector<std::size_t> todo;
  const auto need = [&](const Source& s) {
    if (s.node < 0) return;
    plan.wanted[std::size_t(s.node)][std::size_t(s.port)] = true;
    if (!needed[std::size_t(s.node)]) {
      needed[std::size_t(s.node)] = true;
      todo.push_back(std::size_t(s.node));
    }
  };
  plan.output = resolve(doc, doc.output);  // the output adds nothing to the key: old documents keep theirs
  need(plan.output);
  for (const PortRef& ref : outputs) {
    const int k = doc.indexOf(ref.node);
    if (k < 0) return Error::usage("no node '" + ref.node + "' to take output '" + ref.text() + "' from");
    const Node& node = doc.nodes[std::size_t(k)];
    if (!node.enabled) return Error::usage("output '" + ref.text() + "': the node is disabled").inNode(node.id);
    const int port = node.type->outputIndex(ref.port);
    if (port < 0) return noSuchPort(*node.type, ref.port).inNode(node.id);
    need({k, port});
  }
  while (!todo.empty()) {
    const std::size_t i = todo.back();
    todo.pop_back();
    for (const Source& s : plan.inputs[i]) need(s);
  }
  // Inputs first; among nodes that are ready, the document's order (a stack evaluates top to bottom).
  std::vector<int> waiting(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (needed[i])
      for (const Source& s : plan.inputs[i]) waiting[i] += s.node >= 0;
  std::vector<bool> done(n, false);
  for (std::size_t count = std::size_t(std::count(needed.begin(), needed.end(), true)); plan.order.size() < count;) {
    std::size_t next = n;
    for (std::size_t i = 0; i < n && next == n; ++i)
      if (needed[i] && !done[i] && waiting[i] == 0) next = i;
    if (next == n) return Error::usage("the links form a cycle");  // validate() refuses these first
    done[next] = true;
    plan.order.push_back(next);
    for (std::size_t i = 0; i < n; ++i)
      if (needed[i] && !done[i])
        for (const Source& s : plan.inputs[i]) waiting[i] -= s.node == int(next);
  }
  for (std::size_t i : plan.order) {
    const NodeType& type = *doc.nodes[i].type;
    const auto keyOf = [&](std::size_t k) {
      const Source& src = plan.inputs[i][k];
      return src.node >= 0 ? InputKey{plan.keys[std::size_t(src.node)], src.port} : InputKey{};
    };
    std::vector<InputKey> keys;
    for (std::string_view key : {kInputKey, kInput2Key, kMaskKey}) {
      const int k = type.inputIndex(key);
      keys.push_back(k < 0 ? InputKey{} : keyOf(std::size_t(k)));
    }
    for (std::size_t k = 0; k < plan.inputs[i].size(); ++k) {
      const std::string_view key = k < type.inputs().size() ? type.inputs()[k].key : std::string_view();
      if (key != kInputKey && key != kInput2Key && key != kMaskKey) keys.push_back(keyOf(k));
    }
    plan.keys[i] = nodeKey(terrain, terrain.width, terrain.height, window, doc.nodes[i], keys, doc,
                           worldRangeOf(doc.nodes[i], window, ranges));
  }
  Hasher flat;
  flat.add(std::string_view("flat")).add(std::uint64_t(terrain.width)).add(std::uint64_t(terrain.height));
  if (window.width > 0)
    flat.add(std::uint64_t(window.x0)).add(std::uint64_t(window.y0)).add(std::uint64_t(window.width)).add(std::uint64_t(window.height));
  plan.outputKey = plan.output.node >= 0
                       ? Hasher().add(plan.keys[std::size_t(plan.output.node)]).add(std::uint64_t(plan.output.port)).value()
                       : flat.value();
  return plan;
}

Result<TerrainSettings> evaluatedTerrain(const Document& doc, int width, int height, const TileRect& window) {
  if (window.width > 0 && (doc.terrain.width > kMaxSize || doc.terrain.height > kMaxSize)) {
    Document check = doc;  // a world past one map's size: the rest is checked as usual
    check.terrain.width = std::min(check.terrain.width, kMaxSize);
    check.terrain.height = std::min(check.terrain.height, kMaxSize);
    OROGEN_TRY(check.validate());
  } else {
    OROGEN_TRY(doc.validate());
  }
  TerrainSettings terrain = doc.terrain;
  if (width > 0) terrain.width = width;
  if (height > 0) terrain.height = height;
  if (window.width > 0) {
    // A window of a world up to kMaxWorldSize (its other settings were validated above).
    if (terrain.width > kMaxWorldSize || terrain.height > kMaxWorldSize)
      return Error::usage("world of " + std::to_string(terrain.width) + "x" + std::to_string(terrain.height) +
                          " samples: at most " + std::to_string(kMaxWorldSize) + " on a side");
    if (window.x0 < 0 || window.y0 < 0 || window.width < kMinSize || window.height < kMinSize ||
        window.width > kMaxSize || window.height > kMaxSize || window.x0 + window.width > terrain.width ||
        window.y0 + window.height > terrain.height)
      return Error::usage("window " + std::to_string(window.width) + "x" + std::to_string(window.height) + " at " +
                          std::to_string(window.x0) + "," + std::to_string(window.y0) + ": must lie within the " +
                          std::to_string(terrain.width) + "x" + std::to_string(terrain.height) +
                          " world, at most " + std::to_string(kMaxSize) + " a side");
    return terrain;
  }
  OROGEN_TRY(terrain.validate());
  return terrain;
}

// The extent of every map an evaluation makes: the world's, placed at the window (if any).
WorldExtent mapExtent(const TerrainSettings& terrain, const TileRect& window) {
  WorldExtent e = terrain.extent();
  if (window.width > 0) {
    e.worldWidth = terrain.width;
    e.worldHeight = terrain.height;
    e.originX = window.x0;
    e.originY = window.y0;
  }
  return e;
}

// For each node index: the position in plan.order of the last node that reads it, or order.size() for the
// maps that must outlive the nodes (the terrain, the requested outputs).
std::vector<std::size_t> lastUses(const Document& doc, const Plan& plan, const std::vector<PortRef>& outputs) {
  const std::size_t count = plan.order.size();
  std::vector<std::size_t> last(doc.nodes.size(), 0);
  for (std::size_t k = 0; k < count; ++k)
    for (const Source& s : plan.inputs[plan.order[k]])
      if (s.node >= 0) last[std::size_t(s.node)] = k;
  if (plan.output.node >= 0) last[std::size_t(plan.output.node)] = count;
  for (const PortRef& ref : outputs) last[std::size_t(doc.indexOf(ref.node))] = count;
  return last;
}

// Replace at full weight ignores the input: a generator without one then needs no flat map.
bool replacesInput(const Node& n) {
  return n.type->category() == NodeCategory::Generator && BlendMode(n.params.getInt(kBlendKey)) == BlendMode::Replace &&
         n.params.getFloat(kWeightKey) == 1.0f;
}

// The source of input `key` (a key the type has) among a node's resolved inputs.
const Source& inputSource(const Node& n, const std::vector<Source>& in, std::string_view key) {
  static const Source kNone;
  const int k = n.type->inputIndex(key);
  return k < 0 ? kNone : in[std::size_t(k)];
}

// A node without an input that still reads one (a filter, a blending generator, a mask) reads a flat map.
bool needsFlatInput(const Node& n, const std::vector<Source>& in) {
  return inputSource(n, in, kInputKey).node < 0 && (!replacesInput(n) || inputSource(n, in, kMaskKey).node >= 0);
}

// The maps node i's run gets: its height and the other wanted ports.
int portMaps(const Plan& plan, std::size_t i) {
  int maps = 0;
  for (std::size_t p = 0; p < plan.wanted[i].size(); ++p) maps += p == 0 || plan.wanted[i][p];
  return maps;
}

}  // namespace orogen::evalplan
