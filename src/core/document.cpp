#include "core/document.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace orogen {

const PortRef& Node::link(std::string_view key) const {
  static const PortRef kNone;
  const int i = type ? type->inputIndex(key) : -1;
  return i >= 0 && std::size_t(i) < links.size() ? links[std::size_t(i)] : kNone;
}

PortRef& Node::link(std::string_view key) {
  const int i = type ? type->inputIndex(key) : -1;
  if (i < 0) throw std::logic_error(type ? noSuchInput(*type, key).message() : "a node without a type has no inputs");
  if (links.size() <= std::size_t(i)) links.resize(type->inputs().size());
  return links[std::size_t(i)];
}

std::vector<PortRef> Node::upstream() const {
  std::vector<PortRef> out;
  for (const PortRef& l : links)
    if (!l.empty()) out.push_back(l);
  for (const ParamDriver& d : params.drivers())
    if (!d.empty()) out.push_back(d.link);
  return out;
}

bool Node::sameLinks(const Node& o) const {
  const std::size_t n = std::max(links.size(), o.links.size());
  static const PortRef kNone;
  for (std::size_t i = 0; i < n; ++i)
    if (!((i < links.size() ? links[i] : kNone) == (i < o.links.size() ? o.links[i] : kNone))) return false;
  return true;
}

std::string Document::documentPath(std::string_view path) const {
  namespace fs = std::filesystem;
  fs::path p{std::string(path)};
  std::error_code ec;
  if (p.is_relative()) p = fs::absolute(baseDir.empty() ? fs::path(".") : fs::path(baseDir), ec) / p;
  fs::path canonical = fs::weakly_canonical(p, ec);
  return (ec ? p.lexically_normal() : canonical).string();
}

std::vector<Document::InputFile> Document::inputFiles() const {
  std::vector<InputFile> files;
  for (const Node& n : nodes) {
    if (!n.enabled) continue;
    const auto schema = n.params.schema();
    for (std::size_t i = 0; i < schema.size(); ++i)
      if (schema[i].isFile && !n.params.texts()[i].empty())
        files.push_back({n.id, std::string(schema[i].key), documentPath(n.params.texts()[i])});
  }
  return files;
}

Status TerrainSettings::validate() const {
  const auto size = [](const char* what, int v) -> Status {
    if (v < kMinSize || v > kMaxSize)
      return Error::usage(std::string(what) + " " + std::to_string(v) + ": must be between " +
                          std::to_string(kMinSize) + " and " + std::to_string(kMaxSize));
    return {};
  };
  OROGEN_TRY(size("width", width));
  OROGEN_TRY(size("height", height));
  if (!std::isfinite(sizeMetres) || sizeMetres < kMinWorldMetres || sizeMetres > kMaxWorldMetres)
    return Error::usage("terrain size " + std::to_string(sizeMetres) + " m: must be between " +
                        std::to_string(int(kMinWorldMetres)) + " and " + std::to_string(int(kMaxWorldMetres)) + " m");
  if (!std::isfinite(maxHeightMetres) || maxHeightMetres < kMinMaxHeightMetres || maxHeightMetres > kMaxMaxHeightMetres)
    return Error::usage("max height " + std::to_string(maxHeightMetres) +
                        " m: must be between 0.01 and 100000 m");
  if (hasSea && (!std::isfinite(seaLevelMetres) || seaLevelMetres < kMinSeaLevelMetres || seaLevelMetres > kMaxSeaLevelMetres))
    return Error::usage("sea level " + std::to_string(seaLevelMetres) + " m: must be between -100000 and 100000 m");
  return {};
}

std::vector<PortRef> Document::waterSources() const {
  std::vector<PortRef> out;
  const Node* terrainNode = outputNode();
  if (!terrainNode) return out;
  for (const Node& n : nodes)
    if (n.enabled && n.type && n.type->outputIndex("water") > 0 &&
        (&n == terrainNode || dependsOn(terrainNode->id, n.id)))
      out.push_back(PortRef{n.id, "water"});
  return out;
}

bool Document::evaluatesLike(const Document& o) const {
  if (!(terrain == o.terrain) || !(materials == o.materials) || nodes.size() != o.nodes.size() ||
      !(output == o.output) || !(namedOutputs == o.namedOutputs))
    return false;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (!nodes[i].evaluatesLike(o.nodes[i])) return false;
  return true;
}

Error unknownNodeType(std::string_view type) {
  std::string known;
  for (const NodeType* t : NodeRegistry::instance().all()) {
    if (!known.empty()) known += ", ";
    known += t->type();
  }
  return Error::usage("unknown node type '" + std::string(type) + "' (known: " + known + ")");
}

bool isValidNodeId(std::string_view id) {
  if (id.empty() || id.size() > 64) return false;
  for (char c : id)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
      return false;
  return true;
}

std::string Document::uniqueId(std::string_view base) const {
  std::string id(base);
  for (int n = 2; findNode(id); ++n) id = std::string(base) + "-" + std::to_string(n);
  return id;
}

Result<Node> Document::makeNode(std::string_view type) const {
  const NodeType* t = NodeRegistry::instance().find(type);
  if (!t) return unknownNodeType(type);
  Node n;
  n.id = uniqueId(t->type());
  n.name = std::string(t->label());
  n.type = t;
  n.params = ParamSet(t->schema());
  return n;
}

Result<Node*> Document::addNode(std::string_view type) {
  auto n = makeNode(type);
  if (!n) return std::move(n).error();
  if (!output.empty() && n->type->hasInput(kInputKey)) n->link(kInputKey) = output;
  output = PortRef{n->id, {}};
  nodes.push_back(std::move(n).value());
  return &nodes.back();
}

int Document::indexOf(std::string_view id) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].id == id) return int(i);
  return -1;
}

Node* Document::findNode(std::string_view id) {
  const int i = indexOf(id);
  return i < 0 ? nullptr : &nodes[std::size_t(i)];
}

const Node* Document::findNode(std::string_view id) const {
  const int i = indexOf(id);
  return i < 0 ? nullptr : &nodes[std::size_t(i)];
}

Result<const Node*> Document::findByIdOrName(std::string_view idOrName) const {
  if (const Node* n = findNode(idOrName)) return n;
  const Node* found = nullptr;
  for (const Node& n : nodes) {
    if (n.name != idOrName) continue;
    if (found) return Error::usage("node name '" + std::string(idOrName) + "' is ambiguous; use the node id");
    found = &n;
  }
  if (!found) {
    std::string ids;
    for (const Node& n : nodes) ids += (ids.empty() ? "" : ", ") + n.id;
    return Error::usage("no node with id or name '" + std::string(idOrName) + "' (ids: " + ids + ")");
  }
  return found;
}

bool isValidOutputName(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
  return true;
}

const NamedOutput* Document::findNamedOutput(std::string_view name) const {
  for (const NamedOutput& o : namedOutputs)
    if (o.name == name) return &o;
  return nullptr;
}

std::string Document::namedOutputList() const {
  std::string list;
  for (const NamedOutput& o : namedOutputs) list += (list.empty() ? "outputs." : ", outputs.") + o.name;
  return list.empty() ? "none" : list;
}

void Document::unlinkOutputs(std::string_view id, const PortRef& input) {
  if (output.node == id) output = output.port.empty() ? input : PortRef{};
  for (NamedOutput& o : namedOutputs)
    if (o.link.node == id) o.link = o.link.port.empty() ? input : PortRef{};
}

Result<PortRef> Document::findOutput(std::string_view text) const {
  if (text.starts_with("outputs.") && !findNode(text.substr(0, text.find(':')))) {
    const std::string_view name = text.substr(8);
    if (const NamedOutput* o = findNamedOutput(name)) {
      if (o->link.empty()) return Error::usage("output 'outputs." + std::string(name) + "' is not linked to a node");
      return o->link;
    }
    return Error::usage("no output 'outputs." + std::string(name) + "' (named outputs: " + namedOutputList() + ")");
  }
  PortRef ref = PortRef::parse(text);
  auto node = findByIdOrName(ref.node);
  if (!node) return std::move(node).error();
  ref.node = (*node)->id;
  if ((*node)->type->outputIndex(ref.port) < 0) return noSuchPort(*(*node)->type, ref.port);
  return ref;
}

Result<Assignment> parseAssignment(std::string_view text) {
  const auto eq = text.find('=');
  const auto key = text.substr(0, eq);
  const auto dot = key.rfind('.');
  if (eq == std::string_view::npos || dot == std::string_view::npos || dot == 0 || dot + 1 == key.size())
    return Error::usage("setting '" + std::string(text) + "': expected NODE.KEY=VALUE");
  return Assignment{key.substr(0, dot), key.substr(dot + 1), text.substr(eq + 1)};
}

Status Document::applySetting(std::string_view assignment) {
  auto a = parseAssignment(assignment);
  if (!a) return std::move(a).error();
  auto found = findByIdOrName(a->node);
  if (!found) return std::move(found).error();
  Node& node = nodes[std::size_t(indexOf((*found)->id))];
  if (node.type->hasInput(a->key) && !node.params.spec(a->key))
    return Error::usage("'" + std::string(a->key) + "' is an input of this " + std::string(node.typeName()) +
                        " node, not a parameter: link it with --link " + std::string(a->node) + "." +
                        std::string(a->key) + "=OTHER[:PORT]").inNode(node.id);
  auto st = node.params.setFromText(a->key, a->value);
  if (!st) return std::move(st.error().inNode(node.id));
  return {};
}

Status Document::validate() const {
  OROGEN_TRY(terrain.validate());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Node& n = nodes[i];
    if (!isValidNodeId(n.id))
      return Error::usage("node id '" + n.id + "' is not valid: use 1-64 letters, digits, '_' or '-'");
    if (!n.type) return Error::usage("node has no type").inNode(n.id);
    for (std::size_t j = 0; j < i; ++j)
      if (nodes[j].id == n.id) return Error::usage("duplicate node id").inNode(n.id);
  }
  for (const Node& n : nodes) {
    if (n.links.size() > n.type->inputs().size())
      return Error::usage("more links than the type's inputs").inNode(n.id);
    for (std::size_t k = 0; k < n.links.size(); ++k)
      if (!n.links[k].empty()) OROGEN_TRY(validateLink(n, n.type->inputs()[k].key, n.links[k], false));
    const auto drivers = n.params.drivers();
    for (std::size_t p = 0; p < drivers.size(); ++p)
      if (!drivers[p].empty()) OROGEN_TRY(validateDriver(n, n.params.schema()[p].key, drivers[p], false));
  }
  // A cycle: depth-first search over the links, the path on the stack names it.
  enum class Mark { None, OnPath, Done };
  std::vector<Mark> mark(nodes.size(), Mark::None);
  std::vector<std::size_t> path;
  std::string cycle;
  const auto visit = [&](const auto& self, std::size_t i) -> bool {
    mark[i] = Mark::OnPath;
    path.push_back(i);
    for (const PortRef& link : nodes[i].upstream()) {
      const std::size_t k = std::size_t(indexOf(link.node));
      if (mark[k] == Mark::OnPath) {
        const auto from = std::find(path.begin(), path.end(), k);
        for (auto it = from; it != path.end(); ++it) cycle += nodes[*it].id + " <- ";
        cycle += nodes[k].id;
        return true;
      }
      if (mark[k] == Mark::None && self(self, k)) return true;
    }
    path.pop_back();
    mark[i] = Mark::Done;
    return false;
  };
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (mark[i] == Mark::None && visit(visit, i))
      return Error::usage("the links form a cycle (" + cycle + "): a node cannot depend on its own output")
          .inNode(nodes[path.front()].id);
  OROGEN_TRY(validateOutput("output", output));
  for (std::size_t i = 0; i < namedOutputs.size(); ++i) {
    const NamedOutput& o = namedOutputs[i];
    if (!isValidOutputName(o.name))
      return Error::usage("output name '" + o.name + "' is not valid: use 1-64 of a-z, 0-9 and '-'");
    for (std::size_t j = 0; j < i; ++j)
      if (namedOutputs[j].name == o.name) return Error::usage("duplicate output name 'outputs." + o.name + "'");
    OROGEN_TRY(validateOutput("output 'outputs." + o.name + "'", o.link));
  }
  OROGEN_TRY(validateMaterials(materials));
  for (const MaterialLayer& m : materials) OROGEN_TRY(validateMaterialMask(m));
  return {};
}

Status Document::validateOutput(std::string_view what, const PortRef& link) const {
  if (link.empty()) return {};
  const std::string text = std::string(what) + " '" + link.text() + "'";
  const Node* n = findNode(link.node);
  if (!n) {
    std::string ids;
    for (const Node& o : nodes) ids += (ids.empty() ? "" : ", ") + o.id;
    return Error::usage(text + " names no node (nodes: " + (ids.empty() ? "none" : ids) + ")");
  }
  if (n->type && n->type->outputIndex(link.port) < 0)
    return Error::usage(text + ": " + noSuchPort(*n->type, link.port).message());
  return {};
}

bool Document::dependsOn(std::string_view id, std::string_view upstream) const {
  std::vector<bool> seen(nodes.size(), false);
  std::vector<std::size_t> todo;
  const int start = indexOf(id);
  if (start < 0) return false;
  todo.push_back(std::size_t(start));
  while (!todo.empty()) {
    const Node& n = nodes[todo.back()];
    todo.pop_back();
    for (const PortRef& link : n.upstream()) {
      if (link.node == upstream) return true;
      const int k = indexOf(link.node);
      if (k >= 0 && !seen[std::size_t(k)]) {
        seen[std::size_t(k)] = true;
        todo.push_back(std::size_t(k));
      }
    }
  }
  return false;
}

Status Document::validateMaterialMask(const MaterialLayer& layer) const {
  if (layer.mask.empty()) return {};
  const std::string what = "material layer '" + layer.name + "': mask '" + layer.mask.text() + "'";
  auto ref = findOutput(layer.mask.text());
  if (!ref) return Error::usage(what + ": " + ref.error().message());
  if (ref->node != layer.mask.node)
    return Error::usage(what + ": name the node by its id ('" + ref->node + "')");
  return {};
}

Status Document::validateLink(const Node& n, std::string_view input, const PortRef& link) const {
  return validateLink(n, input, link, true);
}

Status Document::validateLink(const Node& n, std::string_view input, const PortRef& link, bool checkCycle) const {
  if (n.type && !n.type->hasInput(input)) return std::move(noSuchInput(*n.type, input).inNode(n.id));
  return checkUpstream(n, std::string(input) + " '" + link.text() + "'", link, checkCycle);
}

Status Document::checkUpstream(const Node& n, const std::string& what, const PortRef& link, bool checkCycle) const {
  const int k = indexOf(link.node);
  if (k < 0) {
    std::string ids;
    for (const Node& o : nodes)
      if (o.id != n.id) ids += (ids.empty() ? "" : ", ") + o.id;
    return Error::usage(what + " names no node (nodes: " + (ids.empty() ? "none" : ids) + ")").inNode(n.id);
  }
  const NodeType* producer = nodes[std::size_t(k)].type;
  if (producer && producer->outputIndex(link.port) < 0)
    return Error::usage(what + ": " + noSuchPort(*producer, link.port).message()).inNode(n.id);
  if (link.node == n.id) return Error::usage(what + ": a node cannot take its own output").inNode(n.id);
  if (checkCycle && dependsOn(link.node, n.id))
    return Error::usage(what + " would form a cycle: '" + link.node + "' already depends on this node's output")
        .inNode(n.id);
  return {};
}

Status Document::validateDriver(const Node& n, std::string_view key, const ParamDriver& d, bool checkCycle) const {
  if (auto st = n.params.checkDrivable(key); !st) return std::move(st.error().inNode(n.id));
  if (auto st = n.params.checkDriverRange(key, d.min, d.max); !st) return std::move(st.error().inNode(n.id));
  // The link itself as an input's would be (the node and port exist, no cycle), named by the parameter.
  return checkUpstream(n, "parameter " + std::string(key) + "'s map '" + d.link.text() + "'", d.link, checkCycle);
}

Status Document::applyLink(std::string_view assignment) {
  auto a = parseAssignment(assignment);
  if (!a) return Error::usage("link '" + std::string(assignment) + "': expected NODE.KEY=OTHER[:PORT][,MIN,MAX]");
  auto found = findByIdOrName(a->node);
  if (!found) return std::move(found).error();
  Node& node = nodes[std::size_t(indexOf((*found)->id))];
  std::string_view target = a->value, range;
  if (const auto comma = target.find(','); comma != std::string_view::npos) {
    range = target.substr(comma + 1);
    target = target.substr(0, comma);
  }
  PortRef link;
  if (!target.empty()) {
    auto ref = findOutput(target);
    if (!ref) return std::move(ref.error().inNode(node.id));
    link = *ref;
  }
  if (node.type->hasInput(a->key)) {
    if (!range.empty())
      return Error::usage("link '" + std::string(assignment) + "': " + std::string(a->key) +
                          " is an input: it takes no MIN,MAX").inNode(node.id);
    if (!link.empty()) OROGEN_TRY(validateLink(node, a->key, link));
    node.link(a->key) = link;
    return {};
  }
  const ParamSpec* spec = node.params.spec(a->key);
  if (!spec || !spec->perSample) {
    std::string keys;
    for (const InputSpec& in : node.type->inputs()) keys += (keys.empty() ? "" : ", ") + std::string(in.key);
    for (const ParamSpec& p : node.params.schema())
      if (p.perSample) keys += ", " + std::string(p.key);
    return Error::usage("link '" + std::string(assignment) + "': a " + std::string(node.typeName()) +
                        " node has no input or per-sample parameter '" + std::string(a->key) + "' (it has: " + keys +
                        ")").inNode(node.id);
  }
  ParamDriver d{link, spec->min, node.params.get(a->key)};
  if (!range.empty()) {
    const auto comma = range.find(',');
    // Any finite numbers here; the range check below names the allowed one.
    const ParamSpec rangeSpec = floatParam(spec->key, spec->label, -1.0e300, 1.0e300, 0.0, spec->unit, spec->help);
    auto lo = parseParamValue(rangeSpec, range.substr(0, comma));
    auto hi = comma == std::string_view::npos ? Result<double>(Error::usage("expected MIN,MAX"))
                                              : parseParamValue(rangeSpec, range.substr(comma + 1));
    if (!lo || !hi)
      return Error::usage("link '" + std::string(assignment) + "': MIN,MAX must be two numbers " +
                          spec->allowedRange()).inNode(node.id);
    if (auto st = node.params.checkDriverRange(a->key, *lo, *hi); !st) return std::move(st.error().inNode(node.id));
    d.min = *lo;
    d.max = *hi;
  }
  if (!link.empty()) OROGEN_TRY(validateDriver(node, a->key, d, true));
  auto st = node.params.setDriver(a->key, link.empty() ? ParamDriver{} : d);
  if (!st) return std::move(st.error().inNode(node.id));
  return {};
}

PortRef PortRef::to(std::string node, std::string_view port) {
  return {std::move(node), port == kHeightPort ? std::string() : std::string(port)};
}

PortRef PortRef::parse(std::string_view text) {
  const auto colon = text.find(':');
  const std::string_view port = colon == std::string_view::npos ? std::string_view() : text.substr(colon + 1);
  return to(std::string(text.substr(0, colon)), port);
}

}  // namespace orogen
