#include "ui/command_stack.hpp"

#include <gtest/gtest.h>

#include "core/evaluator.hpp"
#include "ui/edit_commands.hpp"

namespace orogen::ui {
namespace {

Document oneConstant() {
  Document d;
  d.terrain.width = d.terrain.height = 33;
  EXPECT_TRUE(d.addNode("constant").ok());
  return d;
}

TEST(CommandStack, ExecuteUndoRedoRestoresExactDocuments) {
  CommandStack s(oneConstant());
  const Document before = s.document();
  ASSERT_TRUE(s.execute(cmd::setParam("constant", "height", 0.25)).ok());
  EXPECT_DOUBLE_EQ(s.document().nodes[0].params.get("height"), 0.25);
  EXPECT_EQ(s.undoDescription(), "Set constant.height");
  EXPECT_TRUE(s.dirty());
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), before);
  EXPECT_FALSE(s.dirty());
  EXPECT_EQ(s.redoDescription(), "Set constant.height");
  ASSERT_TRUE(s.redo());
  EXPECT_DOUBLE_EQ(s.document().nodes[0].params.get("height"), 0.25);
  EXPECT_FALSE(s.redo());
}

TEST(CommandStack, SliderDragMergesIntoOneStepUntilClosed) {
  CommandStack s(oneConstant());
  for (double v : {0.1, 0.2, 0.3, 0.4})
    ASSERT_TRUE(s.execute(cmd::setParam("constant", "height", v, cmd::Merge::Drag)).ok());
  EXPECT_EQ(s.undoCount(), 1u);
  s.closeMerge();
  ASSERT_TRUE(s.execute(cmd::setParam("constant", "height", 0.9, cmd::Merge::Drag)).ok());
  EXPECT_EQ(s.undoCount(), 2u);
  ASSERT_TRUE(s.undo());
  EXPECT_DOUBLE_EQ(s.document().nodes[0].params.get("height"), 0.4);
  ASSERT_TRUE(s.undo());
  EXPECT_DOUBLE_EQ(s.document().nodes[0].params.get("height"), 0.5);  // the default
}

TEST(CommandStack, DifferentParametersDoNotMerge) {
  CommandStack s(oneConstant());
  ASSERT_TRUE(s.execute(cmd::setParam("constant", "height", 0.1)).ok());
  ASSERT_TRUE(s.execute(cmd::setParam("constant", "weight", 0.5)).ok());
  EXPECT_EQ(s.undoCount(), 2u);
}

// Regression (issue 11): every setParam carried a merge key, so two Dice clicks, two checkbox toggles or two
// combo picks of one parameter became one undo step. Only a drag (Merge::Drag) may merge.
TEST(CommandStack, SeparateEditsOfOneControlAreSeparateSteps) {
  CommandStack s(oneConstant());
  ASSERT_TRUE(s.execute(cmd::setParam("constant", "height", 0.1)).ok());  // e.g. a Dice click
  ASSERT_TRUE(s.execute(cmd::setParam("constant", "height", 0.2)).ok());  // and another
  EXPECT_EQ(s.undoCount(), 2u);
  ASSERT_TRUE(s.execute(cmd::renameNode("constant", "a")).ok());
  ASSERT_TRUE(s.execute(cmd::renameNode("constant", "b")).ok());
  EXPECT_EQ(s.undoCount(), 4u);
  TerrainSettings t = s.document().terrain;
  t.seed = 5;
  ASSERT_TRUE(s.execute(cmd::setTerrain(t)).ok());  // two seed rolls
  t.seed = 6;
  ASSERT_TRUE(s.execute(cmd::setTerrain(t)).ok());
  EXPECT_EQ(s.undoCount(), 6u);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document().terrain.seed, 5u);
}

TEST(CommandStack, SeparateTextEditsAreSeparateSteps) {
  Document d;
  d.terrain.width = d.terrain.height = 33;
  ASSERT_TRUE(d.addNode("image").ok());
  CommandStack s(d);
  ASSERT_TRUE(s.execute(cmd::setText("image", "path", "a.png")).ok());
  ASSERT_TRUE(s.execute(cmd::setText("image", "path", "b.png")).ok());
  EXPECT_EQ(s.undoCount(), 2u);
}

TEST(CommandStack, DragBackToStartLeavesNoStep) {
  CommandStack s(oneConstant());
  ASSERT_TRUE(s.execute(cmd::setParam("constant", "height", 0.3, cmd::Merge::Drag)).ok());
  ASSERT_TRUE(s.execute(cmd::setParam("constant", "height", 0.5, cmd::Merge::Drag)).ok());
  EXPECT_EQ(s.undoCount(), 0u);
  EXPECT_FALSE(s.dirty());
}

TEST(CommandStack, FailedCommandChangesNothing) {
  CommandStack s(oneConstant());
  const Document before = s.document();
  const std::uint64_t rev = s.revision();
  auto st = s.execute(cmd::setParam("constant", "height", 99.0));  // out of range
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().describe().find("height"), std::string::npos);
  EXPECT_EQ(s.document(), before);
  EXPECT_EQ(s.revision(), rev);
  EXPECT_FALSE(s.canUndo());
  EXPECT_FALSE(s.execute(cmd::setParam("nope", "height", 0.1)).ok());
}

TEST(CommandStack, NoOpCommandRecordsNothing) {
  CommandStack s(oneConstant());
  ASSERT_TRUE(s.execute(cmd::setParam("constant", "height", 0.5)).ok());
  EXPECT_FALSE(s.canUndo());
}

TEST(CommandStack, NewEditDropsRedo) {
  CommandStack s(oneConstant());
  ASSERT_TRUE(s.execute(cmd::setEnabled("constant", false)).ok());
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.canRedo());
  ASSERT_TRUE(s.execute(cmd::renameNode("constant", "Base")).ok());
  EXPECT_FALSE(s.canRedo());
}

TEST(CommandStack, DirtyTracksTheSavedState) {
  CommandStack s(oneConstant());
  EXPECT_FALSE(s.dirty());
  ASSERT_TRUE(s.execute(cmd::setEnabled("constant", false)).ok());
  s.markSaved();
  EXPECT_FALSE(s.dirty());
  ASSERT_TRUE(s.undo());
  EXPECT_TRUE(s.dirty());
  ASSERT_TRUE(s.redo());
  EXPECT_FALSE(s.dirty());
  s.reset(oneConstant(), /*markClean=*/false);
  EXPECT_TRUE(s.dirty());
  EXPECT_FALSE(s.canUndo());
}

TEST(CommandStack, LimitDropsOldestSteps) {
  CommandStack s(oneConstant(), 3);
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(s.execute(cmd::setEnabled("constant", i % 2 == 0)).ok());
  }
  EXPECT_EQ(s.undoCount(), 3u);
}

TEST(EditCommands, AddRemoveDuplicateMoveRename) {
  CommandStack s(oneConstant());
  auto n = s.document().makeNode("constant");
  ASSERT_TRUE(n.ok());
  ASSERT_TRUE(s.execute(cmd::addNode(*n, 0)).ok());
  ASSERT_EQ(s.document().nodes.size(), 2u);
  EXPECT_EQ(s.document().nodes[0].id, "constant-2");
  ASSERT_TRUE(s.execute(cmd::moveNode("constant-2", +1)).ok());
  EXPECT_EQ(s.document().nodes[1].id, "constant-2");
  ASSERT_TRUE(s.execute(cmd::duplicateNode("constant", "constant-3")).ok());
  ASSERT_EQ(s.document().nodes.size(), 3u);
  EXPECT_EQ(s.document().nodes[1].id, "constant-3");
  EXPECT_EQ(s.document().nodes[1].name, "Constant copy");
  ASSERT_TRUE(s.execute(cmd::renameNode("constant-3", "Plateau")).ok());
  EXPECT_EQ(s.document().nodes[1].name, "Plateau");
  ASSERT_TRUE(s.execute(cmd::removeNode("constant")).ok());
  ASSERT_EQ(s.document().nodes.size(), 2u);
  EXPECT_EQ(s.document().nodes[0].id, "constant-3");
  EXPECT_EQ(s.undoCount(), 5u);
  while (s.undo()) {
  }
  EXPECT_EQ(s.document(), oneConstant());
}

// Three nodes as the graph canvas sees them: a and b generators, c a blur reading b.
Document threeNodes() {
  Document d;
  d.terrain.width = d.terrain.height = 33;
  EXPECT_TRUE(d.addNode("constant").ok());
  EXPECT_TRUE(d.addNode("ridged").ok());
  EXPECT_TRUE(d.addNode("blur").ok());
  return d;  // constant <- ridged <- blur (addNode chains)
}

TEST(EditCommands, ConnectDisconnectAndRefuseACycleEachUndoable) {
  CommandStack s(threeNodes());
  const Document start = s.document();
  // Connect: the blur's mask to the constant (a node two up), then its input to a node it did not read.
  ASSERT_TRUE(s.execute(cmd::setLink("blur", kMaskKey, PortRef::parse("constant"))).ok());
  EXPECT_EQ(s.document().findNode("blur")->link(kMaskKey).node, "constant");
  EXPECT_EQ(s.undoDescription(), "Link mask of blur to constant");
  // Disconnect.
  ASSERT_TRUE(s.execute(cmd::setLink("ridged", kInputKey, {})).ok());
  EXPECT_TRUE(s.document().findNode("ridged")->link(kInputKey).empty());
  EXPECT_EQ(s.undoDescription(), "Unlink input of ridged");
  // A cycle: the constant reading the blur, which reads (through its mask) the constant. Refused, nothing
  // changes, no step recorded.
  const Document before = s.document();
  const Status cycle = s.execute(cmd::setLink("constant", kInputKey, PortRef::parse("blur")));
  ASSERT_FALSE(cycle.ok());
  EXPECT_EQ(cycle.error().message(), "input 'blur' would form a cycle: 'blur' already depends on this node's output");
  EXPECT_EQ(s.document(), before);
  EXPECT_EQ(s.undoCount(), 2u);
  // Itself, a missing node, a port it lacks, a slot its type lacks: refused too.
  EXPECT_FALSE(s.execute(cmd::setLink("blur", kInputKey, PortRef::parse("blur"))).ok());
  EXPECT_FALSE(s.execute(cmd::setLink("blur", kInputKey, PortRef::parse("nothing"))).ok());
  EXPECT_FALSE(s.execute(cmd::setLink("blur", kInputKey, PortRef::parse("ridged:flow"))).ok());
  EXPECT_FALSE(s.execute(cmd::setLink("blur", kInput2Key, PortRef::parse("ridged"))).ok());
  EXPECT_EQ(s.undoCount(), 2u);
  // A link to a node further down the order is fine (no cycle): the constant now works on the blur...
  ASSERT_TRUE(s.execute(cmd::setLink("blur", kMaskKey, {})).ok());
  ASSERT_TRUE(s.execute(cmd::setLink("constant", kInputKey, PortRef::parse("blur"))).ok());
  EXPECT_TRUE(s.document().validate());
  // Undo and redo each step exactly.
  const Document after = s.document();
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), start);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.document(), after);
}

// A parameter driven by a map (issue 27): set, ranged by a drag (one step), refused where it cannot be, undone,
// and taken back to its own value when the driving node is removed.
TEST(EditCommands, DriveAParameterByAMapUndoably) {
  CommandStack s(threeNodes());
  const Document start = s.document();
  ASSERT_TRUE(s.execute(cmd::setDriver("ridged", "amplitude", {PortRef::parse("constant"), 0.0, 0.5})).ok());
  EXPECT_EQ(s.undoDescription(), "Drive ridged.amplitude by constant");
  ASSERT_NE(s.document().findNode("ridged")->params.driver("amplitude"), nullptr);
  // Dragging the range: the frames merge into one step.
  ASSERT_TRUE(s.execute(cmd::setDriver("ridged", "amplitude", {PortRef::parse("constant"), 0.1, 0.5}, cmd::Merge::Drag)).ok());
  ASSERT_TRUE(s.execute(cmd::setDriver("ridged", "amplitude", {PortRef::parse("constant"), 0.2, 0.5}, cmd::Merge::Drag)).ok());
  s.closeMerge();
  EXPECT_EQ(s.undoCount(), 2u);
  EXPECT_EQ(s.document().findNode("ridged")->params.driver("amplitude")->min, 0.2);
  // Refused: a parameter that cannot vary per sample, a range outside the parameter's, a cycle.
  EXPECT_FALSE(s.execute(cmd::setDriver("ridged", "octaves", {PortRef::parse("constant"), 1, 2})).ok());
  EXPECT_FALSE(s.execute(cmd::setDriver("ridged", "amplitude", {PortRef::parse("constant"), 0, 9})).ok());
  EXPECT_FALSE(s.execute(cmd::setDriver("ridged", "amplitude", {PortRef::parse("blur"), 0, 1})).ok());
  EXPECT_EQ(s.undoCount(), 2u);
  // Removing the driving node: the parameter takes its own value again (the constant had no input).
  ASSERT_TRUE(s.execute(cmd::removeNode("constant")).ok());
  EXPECT_EQ(s.document().findNode("ridged")->params.driver("amplitude"), nullptr);
  EXPECT_TRUE(s.document().findNode("ridged")->params.drivers().empty()) << "equal to a set that never had one";
  EXPECT_TRUE(s.document().validate());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), start);
}

// Named outputs from the editor (the Stack panel's Outputs): added, relinked, refused when bad, removed, undone.
TEST(EditCommands, NamedOutputsAreAddedLinkedAndRemovedUndoably) {
  CommandStack s(threeNodes());
  const Document start = s.document();
  ASSERT_TRUE(s.execute(cmd::addNamedOutput("rock-mask", PortRef::parse("ridged"))).ok());
  ASSERT_NE(s.document().findNamedOutput("rock-mask"), nullptr);
  EXPECT_EQ(s.document().findNamedOutput("rock-mask")->link.node, "ridged");
  ASSERT_TRUE(s.execute(cmd::setOutput("rock-mask", PortRef::parse("constant"))).ok());
  EXPECT_EQ(s.document().findNamedOutput("rock-mask")->link.node, "constant");
  EXPECT_FALSE(s.execute(cmd::addNamedOutput("rock-mask", {})).ok()) << "taken";
  EXPECT_FALSE(s.execute(cmd::addNamedOutput("Rock Mask", {})).ok()) << "not [a-z0-9-]";
  EXPECT_FALSE(s.execute(cmd::addNamedOutput("x", PortRef::parse("nothing"))).ok()) << "no such node";
  EXPECT_FALSE(s.execute(cmd::removeNamedOutput("nope")).ok());
  EXPECT_EQ(s.undoCount(), 2u);
  ASSERT_TRUE(s.execute(cmd::removeNamedOutput("rock-mask")).ok());
  EXPECT_TRUE(s.document().namedOutputs.empty());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), start);
}

TEST(EditCommands, StackEditsKeepTheChain) {
  CommandStack s(threeNodes());
  // Insert between the ridged and the blur: works on the ridged, the blur now works on it.
  auto n = s.document().makeNode("terrace");
  ASSERT_TRUE(n.ok());
  ASSERT_TRUE(s.execute(cmd::insertNode(*n, 2)).ok());
  EXPECT_EQ(s.document().findNode("terrace")->link(kInputKey).node, "ridged");
  EXPECT_EQ(s.document().findNode("blur")->link(kInputKey).node, "terrace");
  // Move it up one: out of the chain (the blur reads the ridged again), in above the ridged.
  ASSERT_TRUE(s.execute(cmd::moveNode("terrace", -1)).ok());
  EXPECT_EQ(s.document().nodes[1].id, "terrace");
  EXPECT_EQ(s.document().findNode("terrace")->link(kInputKey).node, "constant");
  EXPECT_EQ(s.document().findNode("ridged")->link(kInputKey).node, "terrace");
  EXPECT_EQ(s.document().findNode("blur")->link(kInputKey).node, "ridged");
  // Remove it: what read it reads its input.
  ASSERT_TRUE(s.execute(cmd::removeNode("terrace")).ok());
  EXPECT_EQ(s.document().findNode("ridged")->link(kInputKey).node, "constant");
  EXPECT_EQ(s.document(), threeNodes());
  // The canvas's add keeps the node's own links (none) and changes nothing else.
  auto lone = s.document().makeNode("terrace");
  ASSERT_TRUE(s.execute(cmd::addNode(*lone, 2)).ok());
  EXPECT_TRUE(s.document().findNode("terrace")->link(kInputKey).empty());
  EXPECT_EQ(s.document().findNode("blur")->link(kInputKey).node, "ridged");
  // Duplicate: the copy works on the original, the node below on the copy.
  ASSERT_TRUE(s.execute(cmd::duplicateNode("ridged", "ridged-2")).ok());
  EXPECT_EQ(s.document().findNode("ridged-2")->link(kInputKey).node, "ridged");
}

// Issue 27: the terrain is Document::output. Moving a node in the stack never changes which node it is:
// a side node moved below the terrain's node does not become the terrain, nor does the terrain's node moved
// above it stop being the terrain, and the heights stay the same.
TEST(EditCommands, MovingANodeInTheStackLeavesTheOutputAndTheTerrain) {
  Document d;
  d.terrain.width = d.terrain.height = 33;
  ASSERT_TRUE(d.addNode("fbm"));
  ASSERT_TRUE(d.addNode("terrace"));  // the terrain: terrace(fbm)
  auto side = d.makeNode("ridged");
  ASSERT_TRUE(side);
  CommandStack s(d);
  ASSERT_TRUE(s.execute(cmd::addNode(*side, 1)).ok());  // the canvas's add: no links, the output stays
  ASSERT_EQ(s.document().output, PortRef::parse("terrace"));
  const auto terrain = [&] {
    auto r = evaluate(s.document());
    EXPECT_TRUE(r) << r.error().describe();
    return r ? *r->heightmap : Heightmap();
  };
  const Heightmap before = terrain();
  ASSERT_TRUE(s.execute(cmd::moveNode("ridged", +1)).ok());  // fbm, terrace, ridged: ridged is last
  EXPECT_EQ(s.document().nodes.back().id, "ridged");
  EXPECT_EQ(s.document().output, PortRef::parse("terrace"));
  EXPECT_EQ(terrain(), before);
  ASSERT_TRUE(s.execute(cmd::moveNode("ridged", -1)).ok());   // fbm, ridged, terrace: the terrace reads it
  EXPECT_EQ(s.document().output, PortRef::parse("terrace"));
  ASSERT_TRUE(s.execute(cmd::moveNode("terrace", -1)).ok());  // fbm, terrace(fbm), ridged: ridged last again
  EXPECT_EQ(s.document().output, PortRef::parse("terrace"));
  EXPECT_EQ(s.document().findNode("terrace")->link(kInputKey), PortRef::parse("fbm"));
  EXPECT_EQ(terrain(), before);
}

// The output's link is an undoable edit (the graph canvas's link into the output box); removing the output's
// node makes what it read the terrain; adding on the terrain's node (the stack's add) makes the new node it.
TEST(EditCommands, SetOutputIsValidatedUndoableAndFollowsRemoveAndInsert) {
  CommandStack s(threeNodes());  // constant <- ridged <- blur (the output)
  const Document start = s.document();
  ASSERT_TRUE(s.execute(cmd::setOutput("", PortRef::parse("ridged"))).ok());
  EXPECT_EQ(s.document().output, PortRef::parse("ridged"));
  EXPECT_EQ(s.undoDescription(), "Link the terrain output to ridged");
  const Status bad = s.execute(cmd::setOutput("", PortRef::parse("nothing")));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message(), "output 'nothing' names no node (nodes: constant, ridged, blur)");
  EXPECT_FALSE(s.execute(cmd::setOutput("", PortRef::parse("ridged:flow"))).ok());
  EXPECT_FALSE(s.execute(cmd::setOutput("mask", PortRef::parse("ridged"))).ok()) << "no such named output";
  EXPECT_EQ(s.undoCount(), 1u);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), start);
  // Remove the output's node: its input becomes the terrain.
  ASSERT_TRUE(s.execute(cmd::removeNode("blur")).ok());
  EXPECT_EQ(s.document().output, PortRef::parse("ridged"));
  ASSERT_TRUE(s.undo());
  // Insert below the output's node: the new node is the terrain; inserted above it: not.
  auto t = s.document().makeNode("terrace");
  ASSERT_TRUE(s.execute(cmd::insertNode(*t, -1)).ok());
  EXPECT_EQ(s.document().output, PortRef::parse("terrace"));
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.execute(cmd::insertNode(*t, 1)).ok());
  EXPECT_EQ(s.document().output, PortRef::parse("blur"));
  ASSERT_TRUE(s.undo());
  // Named outputs: linked and unlinked by name.
  Document named = start;
  named.namedOutputs = {{"rock-mask", {}}};
  CommandStack n(named);
  ASSERT_TRUE(n.execute(cmd::setOutput("rock-mask", PortRef::parse("constant"))).ok());
  EXPECT_EQ(n.document().namedOutputs[0].link, PortRef::parse("constant"));
  EXPECT_EQ(*n.document().findOutput("outputs.rock-mask"), PortRef::parse("constant"));
}

TEST(EditCommands, MoveThatBreaksALinkIsRefusedAndRemoveClearsLinks) {
  Document d = oneConstant();
  ASSERT_TRUE(d.addNode("constant").ok());
  d.nodes[1].link(kMaskKey) = PortRef::parse("constant");
  CommandStack s(d);
  auto st = s.execute(cmd::moveNode("constant-2", -1));
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().describe().find("cannot move"), std::string::npos);
  ASSERT_TRUE(s.execute(cmd::removeNode("constant")).ok());
  EXPECT_EQ(s.document().nodes[0].link(kMaskKey).text(), "");
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document().nodes[1].link(kMaskKey).text(), "constant");
}

TEST(EditCommands, SetLinkIsValidated) {
  Document d = oneConstant();
  ASSERT_TRUE(d.addNode("constant").ok());
  ASSERT_TRUE(d.addNode("add").ok());
  CommandStack s(d);
  EXPECT_FALSE(s.execute(cmd::setLink("constant", kInputKey, PortRef::parse("constant-2"))).ok());  // below
  EXPECT_FALSE(s.execute(cmd::setLink("constant-2", kMaskKey, PortRef::parse("constant:flow"))).ok());  // no port
  EXPECT_FALSE(s.execute(cmd::setLink("constant-2", kInput2Key, PortRef::parse("constant"))).ok());  // no slot
  EXPECT_FALSE(s.canUndo());
  ASSERT_TRUE(s.execute(cmd::setLink("constant-2", kMaskKey, PortRef::parse("constant:height"))).ok());
  EXPECT_EQ(s.document().nodes[1].link(kMaskKey).text(), "constant");  // ":height" is the plain link
  ASSERT_TRUE(s.execute(cmd::setLink("add", kInput2Key, PortRef::parse("constant"))).ok());
  EXPECT_EQ(s.document().nodes[2].link(kInput2Key).text(), "constant");
  s.undo();
  EXPECT_TRUE(s.document().nodes[2].link(kInput2Key).empty());
}

TEST(EditCommands, TerrainSettingsValidatedAndMerged) {
  CommandStack s(oneConstant());
  TerrainSettings t = s.document().terrain;
  t.width = 0;
  EXPECT_FALSE(s.execute(cmd::setTerrain(t)).ok());
  t.width = 65;
  t.maxHeightMetres = 1000;
  ASSERT_TRUE(s.execute(cmd::setTerrain(t, "height")).ok());
  t.maxHeightMetres = 1500;
  ASSERT_TRUE(s.execute(cmd::setTerrain(t, "height")).ok());
  EXPECT_EQ(s.undoCount(), 1u);
  EXPECT_EQ(s.document().terrain.maxHeightMetres, 1500);
}

TEST(EditCommands, ResetParam) {
  CommandStack s(oneConstant());
  ASSERT_TRUE(s.execute(cmd::setParam("constant", "height", 0.1)).ok());
  s.closeMerge();
  ASSERT_TRUE(s.execute(cmd::resetParam("constant", "height")).ok());
  EXPECT_DOUBLE_EQ(s.document().nodes[0].params.get("height"), 0.5);
  EXPECT_FALSE(s.execute(cmd::resetParam("constant", "bogus")).ok());
}

}  // namespace
}  // namespace orogen::ui

namespace orogen::ui {
namespace {

TEST(EditCommands, FromAssignment) {
  CommandStack s(oneConstant());
  auto c = cmd::fromAssignment(s.document(), "constant.height=0.75");
  ASSERT_TRUE(c.ok());
  ASSERT_TRUE(s.execute(*c).ok());
  EXPECT_DOUBLE_EQ(s.document().nodes[0].params.get("height"), 0.75);
  EXPECT_FALSE(cmd::fromAssignment(s.document(), "constant.nope=1").ok());
  EXPECT_FALSE(cmd::fromAssignment(s.document(), "ghost.height=1").ok());
  EXPECT_FALSE(cmd::fromAssignment(s.document(), "constant.height").ok());
  EXPECT_FALSE(cmd::fromAssignment(s.document(), "constant.height=abc").ok());
}

TEST(EditCommands, MaterialsValidatedMergedAndMasksClearedWithTheirNode) {
  Document d = oneConstant();
  ASSERT_TRUE(d.addNode("hydraulic").ok());
  CommandStack s(d);
  MaterialLayer grass, wet;
  grass.name = "grass";
  wet.name = "wet";
  wet.mask = PortRef::parse("hydraulic:flow");
  ASSERT_TRUE(s.execute(cmd::setMaterials({grass, wet})).ok());
  EXPECT_EQ(s.document().materials.size(), 2u);
  // Refused: a bad name, a mask naming no node or a missing port; nothing changes.
  auto bad = s.document().materials;
  bad[1].name = "wet beds";
  EXPECT_FALSE(s.execute(cmd::setMaterials(bad)).ok());
  bad = s.document().materials;
  bad[1].mask = PortRef::parse("nosuch:flow");
  EXPECT_FALSE(s.execute(cmd::setMaterials(bad)).ok());
  bad[1].mask = PortRef::parse("constant:flow");
  EXPECT_FALSE(s.execute(cmd::setMaterials(bad)).ok());
  EXPECT_EQ(s.document().materials[1].mask.text(), "hydraulic:flow");
  EXPECT_EQ(s.undoCount(), 1u);
  // Frames of one drag merge into one step; a new drag key is a new step.
  auto next = s.document().materials;
  next[1].opacity = 0.5f;
  ASSERT_TRUE(s.execute(cmd::setMaterials(next, "1:opacity")).ok());
  next[1].opacity = 0.25f;
  ASSERT_TRUE(s.execute(cmd::setMaterials(next, "1:opacity")).ok());
  EXPECT_EQ(s.undoCount(), 2u);
  EXPECT_EQ(s.document().materials[1].opacity, 0.25f);
  s.undo();
  EXPECT_EQ(s.document().materials[1].opacity, 1.0f);
  s.redo();
  // Removing the mask's node clears the mask (the document stays valid).
  ASSERT_TRUE(s.execute(cmd::removeNode("hydraulic")).ok());
  EXPECT_TRUE(s.document().materials[1].mask.empty());
  EXPECT_TRUE(s.document().validate().ok());
  s.undo();
  EXPECT_EQ(s.document().materials[1].mask.text(), "hydraulic:flow");
}

}  // namespace
}  // namespace orogen::ui
