// Document: the single source of truth for one terrain. Plain data: copyable (a snapshot for a worker is a
// copy), comparable and serialisable (src/io/project.hpp). The editor changes it only through commands.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/heightmap.hpp"
#include "core/materials/materials.hpp"
#include "core/node.hpp"
#include "core/params.hpp"
#include "core/port_ref.hpp"

namespace orogen {

// The allowed ranges of the terrain settings, stated once for validate(), the project file and the editor.
inline constexpr double kMinWorldMetres = 1.0, kMaxWorldMetres = 1.0e7;      // sizeMetres
inline constexpr double kMinMaxHeightMetres = 0.01, kMaxMaxHeightMetres = 1.0e5;  // maxHeightMetres
inline constexpr double kMaxCanvasCoordinate = 1.0e6;  // |Node::x|, |Node::y|
inline constexpr double kMinSeaLevelMetres = -1.0e5, kMaxSeaLevelMetres = 1.0e5;    // seaLevelMetres

struct TerrainSettings {
  int width = 1025;
  int height = 1025;
  double sizeMetres = 10000.0;      // X extent of the terrain
  double maxHeightMetres = 2000.0;  // metres that normalised height 1.0 stands for
  std::uint32_t seed = 1;           // global seed, mixed into every node's seed
  // Sea level (metres, same datum as the heights: 0 = normalised height 0). Off by default: no sea.
  bool hasSea = false;
  double seaLevelMetres = 0.0;

  WorldExtent extent() const { return {sizeMetres, maxHeightMetres}; }
  Status validate() const;  // sizes in [2, 16385], extents positive and finite
  bool operator==(const TerrainSettings&) const = default;
};

struct Node {
  std::string id;    // stable, unique within the document; [A-Za-z0-9_-]+
  std::string name;  // display name (free text)
  const NodeType* type = nullptr;
  bool enabled = true;
  ParamSet params;
  // The links of the type's inputs, by NodeType::inputs() index (empty: unlinked). link() reads and writes
  // one by key; the vector may be shorter than inputs() (the rest are empty).
  std::vector<PortRef> links;
  // Where the node's box sits on the graph canvas (canvas units, +y down). Not part of the evaluation (nor of
  // the content key); `placed` false: no position yet (core/graph_layout places it).
  float x = 0.0f, y = 0.0f;
  bool placed = false;

  // The link of input `key`: empty for a key the type lacks (reading); writing one the type lacks is a
  // programmer error (std::logic_error naming the type's inputs).
  const PortRef& link(std::string_view key) const;
  PortRef& link(std::string_view key);

  std::string_view typeName() const { return type ? type->type() : std::string_view("?"); }
  bool operator==(const Node& o) const {
    return id == o.id && name == o.name && type == o.type && enabled == o.enabled && params == o.params &&
           sameLinks(o) && x == o.x && y == o.y && placed == o.placed;
  }
  // Equal as far as the heights and ports are concerned: everything but the name and the canvas position.
  bool evaluatesLike(const Node& o) const {
    return id == o.id && type == o.type && enabled == o.enabled && params == o.params && sameLinks(o);
  }
  // Equal links, input by input (a missing trailing entry is an empty link).
  bool sameLinks(const Node& o) const;
  // Every map this node reads: its inputs' links, then the maps driving its parameters (empty ones skipped).
  std::vector<PortRef> upstream() const;
};

// A named output of the document (`outputs.NAME` for --export, engine packs): a link to one node's port.
struct NamedOutput {
  std::string name;  // [a-z0-9-]+, unique within the document
  PortRef link;
  bool operator==(const NamedOutput&) const = default;
};
// "rock-mask": 1-64 of [a-z0-9-].
bool isValidOutputName(std::string_view name);

class Document {
 public:
  TerrainSettings terrain;
  std::vector<Node> nodes;
  // The terrain: the port the document's output node reads (empty: a flat terrain). Explicit, so the
  // document order (the stack) never decides which node is the terrain. A disabled node it names passes its
  // input through, as for any link.
  PortRef output;
  // Further outputs by name (`outputs.NAME` on the command line, in engine packs), in the file's order.
  std::vector<NamedOutput> namedOutputs;
  // Where the output's box sits on the graph canvas (as Node::x/y/placed; not part of the evaluation).
  float outputX = 0.0f, outputY = 0.0f;
  bool outputPlaced = false;
  // Surface material layers, bottom (the base) first (core/materials/materials.hpp). They do not change the
  // heightmap and are not part of any node's cache key.
  std::vector<MaterialLayer> materials;
  // The folder relative file paths of the document (image nodes) resolve against: the project file's folder.
  // Not saved in the file; set by whoever knows where the document lives (the CLI from the project path,
  // the editor from its project path at each evaluation). Empty: the current folder.
  std::string baseDir;

  // A file a node of the document reads (a fileParam() of an enabled node): its canonical absolute path,
  // resolved against baseDir (documentPath()), whatever the project or the command line wrote.
  struct InputFile {
    std::string node;  // the node's id
    std::string key;   // its parameter
    std::string path;  // canonical, absolute
  };
  // Every input file of the enabled nodes, in document order.
  std::vector<InputFile> inputFiles() const;
  // `path` (a file parameter's text) as the absolute, canonical path a node reads (std::filesystem's
  // weakly_canonical: "./a.png", "b/../a.png" and "/abs/a.png" are one path; a missing file keeps its name).
  std::string documentPath(std::string_view path) const;

  // Appends a node of `type` with default parameters, a fresh id derived from the type name ("fbm",
  // "fbm-2", ...) and the type's label as name, its input linked to the current output (a stack: each
  // node works on the one before; for types with an input), and makes it the output. Fails for an unknown
  // type (naming the known ones).
  Result<Node*> addNode(std::string_view type);
  // A node built like addNode() but not inserted (for commands that insert it elsewhere).
  Result<Node> makeNode(std::string_view type) const;

  Node* findNode(std::string_view id);
  const Node* findNode(std::string_view id) const;
  // Where the terrain's lakes and rivers are: the `water` ports (normalised water-surface heights, 0 where
  // dry) of the enabled nodes whose type has one (the `fill` and `rivers` nodes) and that the terrain reads
  // (the output node or one it depends on: a node off to the side on the canvas floods nothing), in document order. The
  // renderer draws water where their maximum (waterSurface()) is above the ground, as below the sea level.
  std::vector<PortRef> waterSources() const;
  int indexOf(std::string_view id) const;  // -1 if absent
  // By id, else by a unique display name. Errors say which (unknown, or ambiguous name).
  Result<const Node*> findByIdOrName(std::string_view idOrName) const;

  // "NODE" or "NODE:PORT" (NODE: an id or a unique name) as a link by id, checked: the node exists and its
  // type has the port (errors name the allowed ones); "outputs.NAME": the named output's link (an unknown
  // name: an error listing the document's named outputs). For --export, the editor's --show.
  Result<PortRef> findOutput(std::string_view text) const;
  // The named output `name` (without "outputs."); null if none.
  const NamedOutput* findNamedOutput(std::string_view name) const;
  // "outputs.a, outputs.b" (or "none"): for messages.
  std::string namedOutputList() const;

  std::string uniqueId(std::string_view base) const;

  // Applies "NODE.KEY=VALUE" (NODE: id or unique name), validated against the schema.
  Status applySetting(std::string_view assignment);
  // Applies "NODE.KEY=OTHER[:PORT][,MIN,MAX]" (--link): KEY an input of NODE's type (links it; MIN, MAX not
  // allowed), or a per-sample parameter (driven by that map over MIN..MAX; default: the parameter's minimum
  // to its value). An empty OTHER unlinks. Checked as validateLink() does.
  Status applyLink(std::string_view assignment);

  // Structural checks: unique valid ids, every node has a type, links only in the type's slots, naming an
  // existing node and a port that node's type has, and no cycle of links; the output and the named outputs
  // (valid unique names, links as validateOutput() checks them); the material layers
  // (validateMaterials() and each mask through validateMaterialMask()).
  Status validate() const;
  // Checks one link of `consumer` (a node of this document, or one about to be added) as validate() does,
  // including that it would not close a cycle: for edits before they are applied, and for the project reader.
  Status validateLink(const Node& consumer, std::string_view input, const PortRef& link) const;
  // Checks an output's link (Document::output, a named output's) as validate() does: empty, or naming an
  // existing node and a port its type has. Errors start with `what` ("output", "output 'outputs.NAME'").
  Status validateOutput(std::string_view what, const PortRef& link) const;
  // True when node `id`'s inputs (all of them, transitively) include node `upstream`'s output.
  bool dependsOn(std::string_view id, std::string_view upstream) const;
  // The node `output` names (disabled nodes pass their input through, so a disabled output node shows what
  // feeds it). Null when the output is empty (a flat terrain) or names no node.
  const Node* outputNode() const { return output.empty() ? nullptr : findNode(output.node); }
  // Takes node `id` out of the outputs: one that read its height reads `input` instead (what the node read),
  // one that read another port of it reads nothing. For removing a node (as its consumers' links are).
  void unlinkOutputs(std::string_view id, const PortRef& input);
  // Checks a material layer's mask (when set) as findOutput() does: it names an existing node by id and a
  // port its type has. Errors name the layer. For validate(), the project reader and edits.
  Status validateMaterialMask(const MaterialLayer& layer) const;

 private:
  Status validateLink(const Node& consumer, std::string_view input, const PortRef& link, bool checkCycle) const;
  // What an input's and a driver's link have in common: the node exists (the error lists them), it has the
  // port, it is not `consumer` itself, and (checkCycle) it does not depend on `consumer`. `what` names the link.
  Status checkUpstream(const Node& consumer, const std::string& what, const PortRef& link, bool checkCycle) const;

 public:
  // Checks a map driving parameter `key` of `consumer` (a per-sample parameter, its range, and its link as
  // validateLink() checks an input's): for validate(), the project reader, --link and edits.
  Status validateDriver(const Node& consumer, std::string_view key, const ParamDriver& driver,
                        bool checkCycle = true) const;

 public:
  // Equal content (baseDir is where the document lives, not what it is).
  bool operator==(const Document& o) const {
    return terrain == o.terrain && nodes == o.nodes && materials == o.materials && output == o.output &&
           namedOutputs == o.namedOutputs && outputX == o.outputX && outputY == o.outputY &&
           outputPlaced == o.outputPlaced;
  }
  // Equal for evaluation and display: the same terrain, materials and nodes up to names and canvas positions
  // (Node::evaluatesLike). A move on the graph canvas changes the document but needs no new evaluation.
  bool evaluatesLike(const Document& o) const;
};

// "NODE.KEY=VALUE" split into its parts (NODE: an id or name, which may itself contain dots; KEY: the text
// after the last dot before '='). The one parser of this syntax: --set, the editor's --edit and --drag.
struct Assignment {
  std::string_view node, key, value;
};
Result<Assignment> parseAssignment(std::string_view text);

// "unknown node type 'x' (known: constant, perlin, ...)"
Error unknownNodeType(std::string_view type);
bool isValidNodeId(std::string_view id);

}  // namespace orogen
