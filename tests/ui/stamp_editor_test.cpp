// The stamp handle's edits through the editor model (ui/stamp_editor.hpp, stamp_edit::): a centre drag and a
// knob drag are one undo step each, set x / y / rotation as the sliders do, and the terrain follows.
#include "ui/stamp_editor.hpp"

#include <gtest/gtest.h>

#include "test_codec.hpp"
#include "ui/editor_model.hpp"

namespace orogen::ui {
namespace {

Document stampDocument() {
  Document d;
  d.terrain.width = d.terrain.height = 65;
  d.terrain.sizeMetres = 640.0;  // 10 m a sample
  EXPECT_TRUE(d.addNode("stamp").ok());
  Node& n = d.nodes.back();
  EXPECT_TRUE(n.params.set("x", 200.0) && n.params.set("y", 300.0) && n.params.set("size", 100.0));
  EXPECT_TRUE(n.params.set("shape", 4.0));  // ridge: its rotation shows
  return d;
}

TEST(StampEditor, ACentreDragIsOneUndoStepAndTheStampFollows) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(stampDocument());
  const std::string id = m.document().nodes.back().id;
  m.select(id);
  m.waitForTerrain();
  EXPECT_GT(m.terrain().heightmap->at(20, 30), 0.2f);  // the ridge's crest at (200, 300)
  EXPECT_EQ(m.terrain().heightmap->at(40, 30), 0.0f);
  // A drag: one move per frame, queued while the UI draws, applied after it.
  m.setInteracting(true);
  for (int frame = 1; frame <= 10; ++frame) {
    m.queue(stamp_edit::move(id, 200.0 + 20.0 * frame, 300.0));
    m.applyQueued();
  }
  m.endInteraction();
  EXPECT_EQ(m.history().undoCount(), 1u);
  const Node& n = *m.document().findNode(id);
  EXPECT_EQ(n.params.get("x"), 400.0);
  EXPECT_EQ(n.params.get("y"), 300.0);
  m.waitForTerrain();
  EXPECT_EQ(m.terrain().heightmap->at(20, 30), 0.0f);
  EXPECT_GT(m.terrain().heightmap->at(40, 30), 0.2f);
  // A second drag is a second step; undo takes back one drag at a time, exactly.
  ASSERT_TRUE(m.execute(stamp_edit::move(id, 123.5, 456.25)).ok());
  m.endInteraction();
  EXPECT_EQ(m.history().undoCount(), 2u);
  ASSERT_TRUE(m.undo());
  EXPECT_EQ(m.document().findNode(id)->params.get("x"), 400.0);
  ASSERT_TRUE(m.undo());
  EXPECT_EQ(m.document().findNode(id)->params.get("x"), 200.0);
  EXPECT_EQ(m.document().findNode(id)->params.get("y"), 300.0);
  EXPECT_FALSE(m.history().canUndo());
}

TEST(StampEditor, AKnobDragTurnsTheStampToFaceThePointerInOneStep) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(stampDocument());
  const std::string id = m.document().nodes.back().id;
  const stamp::Placement p = *stamp_edit::placementOf(*m.document().findNode(id));
  // The knob dragged round from east to south (y grows southwards) to west.
  for (const auto& [x, y] : {std::pair{260.0, 300.0}, {250.0, 350.0}, {200.0, 360.0}, {140.0, 300.0}}) {
    m.queue(stamp_edit::turnTowards(id, p, x, y));
    m.applyQueued();
  }
  m.endInteraction();
  EXPECT_EQ(m.history().undoCount(), 1u);
  EXPECT_DOUBLE_EQ(m.document().findNode(id)->params.get("rotation"), 180.0);
  // The same command as the rotation slider's: the frames merge with it, not with the move.
  ASSERT_TRUE(m.execute(stamp_edit::turnTowards(id, p, 200.0, 360.0)).ok());
  ASSERT_TRUE(m.execute(cmd::setParam(id, "rotation", 45.0, cmd::Merge::Drag)).ok());
  m.endInteraction();
  EXPECT_EQ(m.history().undoCount(), 2u);
  ASSERT_TRUE(m.execute(stamp_edit::move(id, 10.0, 20.0)).ok());
  ASSERT_TRUE(m.execute(stamp_edit::turnTowards(id, p, 200.0, 360.0)).ok());
  m.endInteraction();
  EXPECT_EQ(m.history().undoCount(), 4u);  // a move, then a turn: two steps
  EXPECT_DOUBLE_EQ(m.document().findNode(id)->params.get("rotation"), 90.0);
  // Not a stamp: no placement.
  Document other;
  ASSERT_TRUE(other.addNode("constant").ok());
  EXPECT_FALSE(stamp_edit::placementOf(other.nodes.back()));
}

}  // namespace
}  // namespace orogen::ui
