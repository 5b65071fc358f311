#include "ui/edit_commands.hpp"

#include <algorithm>

namespace orogen::ui::cmd {

namespace {

Result<Node*> find(Document& doc, const std::string& id) {
  Node* n = doc.findNode(id);
  if (!n) return Error("no node '" + id + "' (it was removed)");
  return n;
}

}  // namespace

EditCommand addNode(Node node, int index) {
  std::string desc = "Add " + node.name;
  return {std::move(desc), {}, [node = std::move(node), index](Document& doc) -> Status {
            if (doc.findNode(node.id)) return Error("a node with id '" + node.id + "' already exists");
            const int n = int(doc.nodes.size());
            const int at = index < 0 || index > n ? n : index;
            doc.nodes.insert(doc.nodes.begin() + at, node);
            if (n == 0 && doc.output.empty()) doc.output = PortRef{node.id, {}};  // the first node is the terrain
            for (const InputSpec& in : node.type->inputs())
              if (!node.link(in.key).empty()) OROGEN_TRY(doc.validateLink(node, in.key, node.link(in.key)));
            layoutGraph(doc, node.id);  // without a canvas position it gets one (no other node moves)
            return {};
          }};
}

namespace {

bool readsHeightOf(const Node& n, const std::string& id) {
  const PortRef& in = n.link(kInputKey);
  return in.node == id && in.port.empty();
}

// Puts the node at `at` into the stack's chain: it works on the node above (when its type has an input), and
// the node below, if it worked on that one, now works on this one. With `followOutput` the document's output
// is treated like a node below: if it read the node above (or was empty with nothing above), it now reads
// this one (adding below the terrain makes the new node the terrain, as Document::addNode does).
void spliceIn(Document& doc, std::size_t at, bool followOutput) {
  Node& n = doc.nodes[at];
  const std::string above = at > 0 ? doc.nodes[at - 1].id : std::string();
  if (n.type->hasInput(kInputKey)) n.link(kInputKey) = PortRef{above, {}};
  if (at + 1 < doc.nodes.size()) {
    Node& below = doc.nodes[at + 1];
    if (below.type->hasInput(kInputKey) && (above.empty() ? below.link(kInputKey).empty() : readsHeightOf(below, above)))
      below.link(kInputKey) = PortRef{doc.nodes[at].id, {}};
  }
  if (followOutput && (above.empty() ? doc.output.empty() : doc.output == PortRef{above, {}}))
    doc.output = PortRef{doc.nodes[at].id, {}};
}

// Takes node `id` out of every link: what read its height reads its input instead (as when it is disabled);
// what read its other ports reads nothing; a parameter it drove takes its own value again; material masks
// that named it are cleared.
void unlinkEverywhere(Document& doc, const std::string& id, const PortRef& input) {
  for (Node& n : doc.nodes) {
    for (PortRef& link : n.links)
      if (link.node == id) link = link.port.empty() ? input : PortRef{};
    const auto drivers = n.params.drivers();
    for (std::size_t p = 0; p < drivers.size(); ++p)
      if (drivers[p].link.node == id) {
        ParamDriver d = drivers[p];
        d.link = d.link.port.empty() ? input : PortRef{};
        (void)n.params.setDriver(n.params.schema()[p].key, d.empty() ? ParamDriver{} : d);  // range already valid
      }
  }
  for (MaterialLayer& m : doc.materials)
    if (m.mask.node == id) m.mask = {};
  doc.unlinkOutputs(id, input);
}

}  // namespace

EditCommand insertNode(Node node, int index) {
  std::string desc = "Add " + node.name;
  return {std::move(desc), {}, [node = std::move(node), index](Document& doc) -> Status {
            if (doc.findNode(node.id)) return Error("a node with id '" + node.id + "' already exists");
            const int n = int(doc.nodes.size());
            const std::size_t at = std::size_t(index < 0 || index > n ? n : index);
            doc.nodes.insert(doc.nodes.begin() + std::ptrdiff_t(at), node);
            spliceIn(doc, at, true);
            layoutGraph(doc, node.id);  // without a canvas position it gets one (no other node moves)
            return {};
          }};
}

EditCommand removeNode(std::string id) {
  return {"Remove " + id, {}, [id](Document& doc) -> Status {
            const int i = doc.indexOf(id);
            if (i < 0) return Error("no node '" + id + "' (it was removed)");
            const PortRef input = doc.nodes[std::size_t(i)].link(kInputKey);
            doc.nodes.erase(doc.nodes.begin() + i);
            unlinkEverywhere(doc, id, input);
            return {};
          }};
}

EditCommand duplicateNode(std::string id, std::string newId) {
  return {"Duplicate " + id, {}, [id, newId](Document& doc) -> Status {
            const int i = doc.indexOf(id);
            if (i < 0) return Error("no node '" + id + "' (it was removed)");
            if (doc.findNode(newId)) return Error("a node with id '" + newId + "' already exists");
            Node copy = doc.nodes[std::size_t(i)];
            copy.id = newId;
            copy.name += " copy";
            copy.placed = false;
            doc.nodes.insert(doc.nodes.begin() + i + 1, std::move(copy));
            spliceIn(doc, std::size_t(i) + 1, true);
            layoutGraph(doc, newId);  // the copy gets a canvas position of its own
            return {};
          }};
}

EditCommand renameNode(std::string id, std::string name) {
  return {"Rename " + id, {}, [id, name](Document& doc) -> Status {
            auto n = find(doc, id);
            if (!n) return std::move(n).error();
            (*n)->name = name;
            return {};
          }};
}

EditCommand moveNode(std::string id, int delta) {
  return {std::string(delta < 0 ? "Move up " : "Move down ") + id, {}, [id, delta](Document& doc) -> Status {
            const int i = doc.indexOf(id);
            if (i < 0) return Error("no node '" + id + "' (it was removed)");
            const int j = std::clamp(i + delta, 0, int(doc.nodes.size()) - 1);
            if (i == j) return {};
            // Out of the chain where it is (the node below works on its input instead), into the chain where
            // it goes (it works on its new neighbour above).
            Node moved = std::move(doc.nodes[std::size_t(i)]);
            doc.nodes.erase(doc.nodes.begin() + i);
            if (std::size_t(i) < doc.nodes.size() && readsHeightOf(doc.nodes[std::size_t(i)], id))
              doc.nodes[std::size_t(i)].link(kInputKey) = moved.link(kInputKey);
            doc.nodes.insert(doc.nodes.begin() + j, std::move(moved));
            spliceIn(doc, std::size_t(j), false);  // the output stays: moving never changes the terrain node
            if (auto st = doc.validate(); !st)
              return Error("cannot move '" + id + "' there: " + st.error().describe());
            return {};
          }};
}

EditCommand setEnabled(std::string id, bool enabled) {
  return {std::string(enabled ? "Enable " : "Disable ") + id, {}, [id, enabled](Document& doc) -> Status {
            auto n = find(doc, id);
            if (!n) return std::move(n).error();
            (*n)->enabled = enabled;
            return {};
          }};
}

EditCommand setParam(std::string id, std::string key, double value, Merge merge) {
  std::string desc = "Set " + id + "." + key;
  std::string mergeKey = merge == Merge::Drag ? "param:" + id + "." + key : std::string();
  return {std::move(desc), std::move(mergeKey), [id, key, value](Document& doc) -> Status {
            auto n = find(doc, id);
            if (!n) return std::move(n).error();
            auto st = (*n)->params.set(key, value);
            if (!st) return std::move(st.error().inNode(id));
            return {};
          }};
}

EditCommand setText(std::string id, std::string key, std::string text, Merge merge) {
  std::string mergeKey = merge == Merge::Drag ? "text:" + id + "." + key : std::string();
  return {"Set " + id + "." + key, std::move(mergeKey), [id, key, text](Document& doc) -> Status {
            auto n = find(doc, id);
            if (!n) return std::move(n).error();
            auto st = (*n)->params.setText(key, text);
            if (!st) return std::move(st.error().inNode(id));
            return {};
          }};
}

EditCommand resetParam(std::string id, std::string key) {
  return {"Reset " + id + "." + key, {}, [id, key](Document& doc) -> Status {
            auto n = find(doc, id);
            if (!n) return std::move(n).error();
            if ((*n)->params.indexOf(key) < 0) return Error("no parameter '" + key + "'").inNode(id);
            (*n)->params.resetToDefault(key);
            return {};
          }};
}

EditCommand setTerrain(TerrainSettings settings, std::string dragKey) {
  return {"Change terrain settings", dragKey.empty() ? std::string() : "terrain:" + dragKey,
          [settings](Document& doc) -> Status {
            OROGEN_TRY(settings.validate());
            doc.terrain = settings;
            return {};
          }};
}

EditCommand setMaterials(std::vector<MaterialLayer> layers, std::string dragKey) {
  return {"Change material layers", dragKey.empty() ? std::string() : "materials:" + dragKey,
          [layers = std::move(layers)](Document& doc) -> Status {
            OROGEN_TRY(validateMaterials(layers));
            for (const MaterialLayer& m : layers) OROGEN_TRY(doc.validateMaterialMask(m));
            doc.materials = layers;
            return {};
          }};
}

EditCommand setDriver(std::string id, std::string key, ParamDriver driver, Merge merge) {
  const std::string what = id + "." + key;
  std::string mergeKey = merge == Merge::Drag ? "driver:" + what : std::string();
  return {driver.empty() ? "Unlink the map of " + what : "Drive " + what + " by " + driver.link.text(),
          std::move(mergeKey), [id, key, driver](Document& doc) -> Status {
            auto n = find(doc, id);
            if (!n) return std::move(n).error();
            if (!driver.empty()) OROGEN_TRY(doc.validateDriver(**n, key, driver));
            auto st = (*n)->params.setDriver(key, driver);
            if (!st) return std::move(st.error().inNode(id));
            return {};
          }};
}

EditCommand setLink(std::string id, std::string_view input, PortRef link) {
  std::string slot(input);  // owned: the command outlives the caller's string
  const std::string what = slot + " of " + id;
  return {link.empty() ? "Unlink " + what : "Link " + what + " to " + link.text(), {},
          [id, slot, link](Document& doc) -> Status {
            const int i = doc.indexOf(id);
            if (i < 0) return Error("no node '" + id + "' (it was removed)");
            Node& n = doc.nodes[std::size_t(i)];
            if (!n.type || !n.type->hasInput(slot))
              return n.type ? noSuchInput(*n.type, slot) : Error("node '" + id + "' has no type");
            if (!link.empty()) OROGEN_TRY(doc.validateLink(n, slot, link));
            n.link(slot) = link;
            return {};
          }};
}

EditCommand addNamedOutput(std::string name, PortRef link) {
  return {"Add output 'outputs." + name + "'", {}, [name, link](Document& doc) -> Status {
            if (!isValidOutputName(name))
              return Error("output name '" + name + "': use 1-64 lower-case letters, digits or '-'");
            if (doc.findNamedOutput(name)) return Error("there is already an output 'outputs." + name + "'");
            OROGEN_TRY(doc.validateOutput("output 'outputs." + name + "'", link));
            doc.namedOutputs.push_back({name, link});
            return {};
          }};
}

EditCommand removeNamedOutput(std::string name) {
  return {"Remove output 'outputs." + name + "'", {}, [name](Document& doc) -> Status {
            const auto it = std::find_if(doc.namedOutputs.begin(), doc.namedOutputs.end(),
                                         [&](const NamedOutput& o) { return o.name == name; });
            if (it == doc.namedOutputs.end()) return Error("no output 'outputs." + name + "'");
            doc.namedOutputs.erase(it);
            return {};
          }};
}

EditCommand setOutput(std::string name, PortRef link) {
  const std::string what = name.empty() ? std::string("the terrain output") : "output 'outputs." + name + "'";
  return {link.empty() ? "Unlink " + what : "Link " + what + " to " + link.text(), {},
          [name, link](Document& doc) -> Status {
            PortRef* target = &doc.output;
            if (!name.empty()) {
              target = nullptr;
              for (NamedOutput& o : doc.namedOutputs)
                if (o.name == name) target = &o.link;
              if (!target) return Error("no output 'outputs." + name + "' (named outputs: " + doc.namedOutputList() + ")");
            }
            OROGEN_TRY(doc.validateOutput(name.empty() ? "output" : "output 'outputs." + name + "'", link));
            *target = link;
            return {};
          }};
}

EditCommand moveOutput(Vec2 position) {
  return {"Move the output", "output box: move", [position](Document& doc) -> Status {
            doc.outputX = position.x;
            doc.outputY = position.y;
            doc.outputPlaced = true;
            return {};
          }};
}

Result<EditCommand> fromAssignment(const Document& doc, std::string_view assignment) {
  auto a = parseAssignment(assignment);
  if (!a) return std::move(a).error();
  auto node = doc.findByIdOrName(a->node);
  if (!node) return std::move(node).error();
  const std::string param(a->key);
  const ParamSpec* spec = (*node)->params.spec(param);
  if (!spec) return Error::usage("no parameter '" + param + "'").inNode((*node)->id);
  const std::string_view text = a->value;
  if (spec->type == ParamType::Text) return setText((*node)->id, param, std::string(text));
  auto v = parseParamValue(*spec, text);
  if (!v) return std::move(v.error().inNode((*node)->id).forParameter(param));
  return setParam((*node)->id, param, *v);
}

// ---- the graph canvas

EditCommand moveNodes(std::vector<std::pair<std::string, Vec2>> positions) {
  std::string ids;
  for (const auto& [id, p] : positions) ids += (ids.empty() ? "" : ",") + id;
  std::string desc = positions.size() == 1 ? "Move " + ids : "Move " + std::to_string(positions.size()) + " nodes";
  return {std::move(desc), "move:" + ids, [positions = std::move(positions)](Document& doc) -> Status {
            for (const auto& [id, p] : positions) {
              auto n = find(doc, id);
              if (!n) return std::move(n).error();
              (*n)->x = p.x;
              (*n)->y = p.y;
              (*n)->placed = true;
            }
            return {};
          }};
}

EditCommand removeNodes(std::vector<std::string> ids) {
  std::string desc = ids.size() == 1 ? "Remove " + ids.front() : "Remove " + std::to_string(ids.size()) + " nodes";
  return {std::move(desc), {}, [ids = std::move(ids)](Document& doc) -> Status {
            for (const std::string& id : ids) OROGEN_TRY(removeNode(id).apply(doc));
            return {};
          }};
}

std::vector<std::string> duplicateIds(const Document& doc, const std::vector<std::string>& ids) {
  Document scratch;  // ids only: the document's and those handed out so far
  const auto take = [&scratch](std::string id) {
    Node n;
    n.id = std::move(id);
    scratch.nodes.push_back(std::move(n));
  };
  for (const Node& n : doc.nodes) take(n.id);
  std::vector<std::string> out;
  for (const std::string& id : ids) {
    const Node* n = doc.findNode(id);
    out.push_back(scratch.uniqueId(n ? n->typeName() : std::string_view("node")));
    take(out.back());
  }
  return out;
}

EditCommand duplicateNodes(std::vector<std::string> ids, std::vector<std::string> newIds) {
  std::string desc = ids.size() == 1 ? "Duplicate " + ids.front() : "Duplicate " + std::to_string(ids.size()) + " nodes";
  return {std::move(desc), {}, [ids = std::move(ids), newIds = std::move(newIds)](Document& doc) -> Status {
            if (ids.empty()) return {};
            if (newIds.size() != ids.size()) return Error("duplicate: one new id per node");
            std::vector<int> at;
            for (std::size_t k = 0; k < ids.size(); ++k) {
              const int i = doc.indexOf(ids[k]);
              if (i < 0) return Error("no node '" + ids[k] + "' (it was removed)");
              if (doc.findNode(newIds[k])) return Error("a node with id '" + newIds[k] + "' already exists");
              at.push_back(i);
            }
            // The copies in document order, so a copy's link to another copy names a node above it.
            std::vector<std::size_t> order(ids.size());
            for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
            std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return at[a] < at[b]; });
            std::vector<Node> copies;
            for (std::size_t k : order) {
              Node copy = doc.nodes[std::size_t(at[k])];
              copy.id = newIds[k];
              copy.name += " copy";
              for (PortRef& link : copy.links)
                for (std::size_t j = 0; j < ids.size(); ++j)
                  if (!link.empty() && link.node == ids[j]) link.node = newIds[j];
              for (ParamDriver& d : copy.params.drivers())
                for (std::size_t j = 0; j < ids.size(); ++j)
                  if (!d.empty() && d.link.node == ids[j]) d.link.node = newIds[j];
              copy.x += graph::kGridStep;
              copy.y += graph::kGridStep;
              copy.placed = true;
              copies.push_back(std::move(copy));
            }
            const int insertAt = *std::max_element(at.begin(), at.end()) + 1;  // the output stays as it is
            doc.nodes.insert(doc.nodes.begin() + insertAt, std::make_move_iterator(copies.begin()),
                             std::make_move_iterator(copies.end()));
            return {};
          }};
}

EditCommand sequence(std::string description, std::vector<EditCommand> commands) {
  return {std::move(description), {}, [commands = std::move(commands)](Document& doc) -> Status {
            for (const EditCommand& c : commands) OROGEN_TRY(c.apply(doc));
            return {};
          }};
}

EditCommand replaceDocument(Document document, std::string description) {
  return {std::move(description), {}, [document = std::move(document)](Document& doc) -> Status {
            OROGEN_TRY(document.validate());
            const std::string baseDir = doc.baseDir;
            doc = document;
            doc.baseDir = baseDir;
            return {};
          }};
}

}  // namespace orogen::ui::cmd
