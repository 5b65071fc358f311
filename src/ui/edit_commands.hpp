// The editor's commands: one builder per kind of edit, each returning an EditCommand for CommandStack.
// The UI and the tests build commands only through these functions.
#pragma once

#include <string>
#include <string_view>

#include "core/document.hpp"
#include "core/graph_layout.hpp"
#include "ui/command_stack.hpp"

namespace orogen::ui::cmd {

// Inserts `node` (e.g. from Document::makeNode) at `index` (clamped; -1 = at the end) with the links it has
// (checked; none changes elsewhere; the output stays, but the first node of an empty document becomes the
// terrain): the graph canvas's add.
EditCommand addNode(Node node, int index = -1);
// Inserts `node` at `index` into the stack's chain: it works on the node above (its input), and the node
// below, if it worked on that one, now works on this one; likewise the document's output: if it read the
// node above, the new node becomes the terrain (adding below the output node, as Document::addNode does).
// The stack panel's add.
EditCommand insertNode(Node node, int index = -1);
// Removes the node. What read its height reads its input instead (as when it is disabled), what read its
// other ports reads nothing, and material layer masks that named it are cleared; the same for the document's
// output and named outputs (removing the terrain node makes what it read the terrain).
EditCommand removeNode(std::string id);
// Inserts a copy below the node with a fresh id (`newId`, from Document::uniqueId) and the name "NAME copy",
// into the stack's chain (insertNode): the copy works on the original, the node below on the copy.
EditCommand duplicateNode(std::string id, std::string newId);
EditCommand renameNode(std::string id, std::string name);
// Moves the node `delta` places up (negative) or down the stack, keeping the chain: the node below it now
// works on its input, and it works on its new neighbour above (the node below the new place on it, if that
// one worked on the neighbour). Fails (nothing changes) if that would form a cycle of links. Never changes
// Document::output: which node is the terrain does not depend on the order.
EditCommand moveNode(std::string id, int delta);
EditCommand setEnabled(std::string id, bool enabled);
// How an edit joins the undo history. Only the frames of one continuous drag of one control (a slider held,
// or a field being typed into) merge: a click, a toggle, a pick or a Dice roll is always its own step.
enum class Merge { Separate, Drag };
// Sets one parameter. With Merge::Drag, consecutive edits of the same parameter merge into one undo step until
// the drag ends (EditorModel::endInteraction / CommandStack::closeMerge).
EditCommand setParam(std::string id, std::string key, double value, Merge merge = Merge::Separate);
// Sets a text parameter (one undo step: the panel commits a text field when it loses focus). With
// Merge::Drag (a path point dragged in the viewport) the frames of the drag merge into one step.
EditCommand setText(std::string id, std::string key, std::string text, Merge merge = Merge::Separate);
EditCommand resetParam(std::string id, std::string key);
// Drives per-sample parameter `key` of node `id` by a map (ParamDriver; an empty link: its own value again),
// checked as Document::validateDriver() checks it. Merge::Drag merges a dragged range into one undo step.
EditCommand setDriver(std::string id, std::string key, ParamDriver driver, Merge merge = Merge::Separate);
// Replaces the terrain settings. `dragKey` (non-empty only while one field is dragged, e.g. "size") merges the
// frames of that drag into one undo step; empty: a step of its own.
EditCommand setTerrain(TerrainSettings settings, std::string dragKey = {});
// Replaces the material layers (core/materials). Refused (nothing changes) if a layer is invalid
// (validateMaterials) or its mask names no node or a port its type lacks. `dragKey` as for setTerrain (e.g.
// "2:opacity" while layer 2's opacity slider is dragged).
EditCommand setMaterials(std::vector<MaterialLayer> layers, std::string dragKey = {});
// Links one input slot of node `id` to NODE[:PORT] (an empty link: none). Refused (nothing changes) if the
// link names no node, a port the node's type lacks, a slot this node's type lacks, or would form a cycle.
EditCommand setLink(std::string id, std::string_view slot, PortRef link);
// Links the document's output (`name` empty: the terrain, Document::output) or named output `name` to
// NODE[:PORT] (empty: none, a flat terrain). Refused (nothing changes) if the link names no node or a port
// the node's type lacks, or there is no named output `name`. The graph canvas's link into the output box.
EditCommand setOutput(std::string name, PortRef link);
// Adds named output `name` ([a-z0-9-]+, not taken) reading `link` (may be empty), or removes it: one step each.
EditCommand addNamedOutput(std::string name, PortRef link);
EditCommand removeNamedOutput(std::string name);
// Moves the output's box on the graph canvas (Document::outputX/Y; frames of one drag merge).
EditCommand moveOutput(Vec2 position);
// "NODE.KEY=VALUE" (NODE: id or unique name; VALUE as in files) as a setParam/setText command.
Result<EditCommand> fromAssignment(const Document& doc, std::string_view assignment);

// ---- the graph canvas (src/ui/panel_graph.cpp)
// Moves nodes on the canvas (and marks them placed). The frames of one drag of the same nodes merge into one
// undo step (until EditorModel::endInteraction). Refused if a node is missing.
EditCommand moveNodes(std::vector<std::pair<std::string, Vec2>> positions);
// Removes the nodes, as removeNode() each (links to them and layer masks naming them are cleared): one step.
EditCommand removeNodes(std::vector<std::string> ids);
// The ids duplicateNodes(ids, ...) should get: fresh, from each node's type (Document::uniqueId), distinct.
std::vector<std::string> duplicateIds(const Document& doc, const std::vector<std::string>& ids);
// Copies the nodes as one step: copy k gets newIds[k] and the name "NAME copy", keeps its inputs, except
// that a link to another copied node names that node's copy; the copies sit one grid step (graph::kGridStep)
// right of and below their originals, and go after the last original in the document order (the output
// stays the same).
EditCommand duplicateNodes(std::vector<std::string> ids, std::vector<std::string> newIds);
// Several commands as one undo step (applied in order; any error leaves the document unchanged).
EditCommand sequence(std::string description, std::vector<EditCommand> commands);
// Replaces the whole document (terrain settings, nodes, material layers; baseDir stays the editor's) as one
// undo step: restoring a history entry (ui/history.hpp). Refused if `document` does not validate().
EditCommand replaceDocument(Document document, std::string description);

}  // namespace orogen::ui::cmd
