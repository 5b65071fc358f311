// The editor's commands: one builder per kind of edit, each returning an EditCommand for CommandStack.
// The UI and the tests build commands only through these functions.
#pragma once

#include <string>
#include <string_view>

#include "core/document.hpp"
#include "ui/command_stack.hpp"

namespace orogen::ui::cmd {

// Inserts `node` (e.g. from Document::makeNode) at `index` (clamped; -1 = at the end).
EditCommand addNode(Node node, int index = -1);
// Removes the node; links of other nodes that named it fall back to their defaults (the stack / none).
EditCommand removeNode(std::string id);
// Inserts a copy below the node with a fresh id (`newId`, from Document::uniqueId) and the name "NAME copy".
EditCommand duplicateNode(std::string id, std::string newId);
EditCommand renameNode(std::string id, std::string name);
// Moves the node `delta` places up (negative) or down; fails if that would put an input below its user.
EditCommand moveNode(std::string id, int delta);
EditCommand setEnabled(std::string id, bool enabled);
// Sets one parameter. Consecutive edits of the same parameter merge into one undo step (a slider drag).
EditCommand setParam(std::string id, std::string key, double value);
EditCommand setText(std::string id, std::string key, std::string text);
EditCommand resetParam(std::string id, std::string key);
// Replaces the terrain settings; `mergeKey` lets a drag on one field merge ("terrain.size").
EditCommand setTerrain(TerrainSettings settings, std::string mergeKey = {});
EditCommand setInputs(std::string id, NodeInputs inputs);
// "NODE.KEY=VALUE" (NODE: id or unique name; VALUE as in files) as a setParam/setText command.
Result<EditCommand> fromAssignment(const Document& doc, std::string_view assignment);

}  // namespace orogen::ui::cmd
