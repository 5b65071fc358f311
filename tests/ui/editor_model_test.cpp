#include "ui/editor_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_codec.hpp"
#include "ui/edit_commands.hpp"

#ifdef OROGEN_HAVE_PROJECT_IO
#include "io/image_import.hpp"
#include "ui/project_codec.hpp"
#endif

namespace fs = std::filesystem;

namespace orogen::ui {
namespace {

fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("orogen-ui-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Document smallDoc() {
  Document d;
  d.terrain.width = d.terrain.height = 65;
  EXPECT_TRUE(d.addNode("constant").ok());
  return d;
}

TEST(EditorModel, TerrainResultCarriesTheMaterialLayersAndTheirEvaluatedMasks) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  Document d = smallDoc();
  ASSERT_TRUE(d.addNode("fbm").ok());
  ASSERT_TRUE(d.addNode("hydraulic").ok());
  d.terrain.hasSea = true;  // no water ports, but the layout must still line up
  MaterialLayer grass, scree, rock;
  grass.name = "grass";
  scree.name = "scree";
  scree.mask = PortRef::parse("hydraulic:deposition");
  rock.name = "rock";
  rock.slopeMinDegrees = 30.0f;
  d.materials = {grass, scree, rock};
  m.newDocument(d);
  m.waitForTerrain();
  ASSERT_TRUE(m.terrainUpToDate());
  const TerrainResult& t = m.terrain();
  ASSERT_EQ(t.materials, d.materials);
  ASSERT_EQ(t.materialMasks.size(), 3u);
  EXPECT_EQ(t.materialMasks[0], nullptr);
  ASSERT_NE(t.materialMasks[1], nullptr);
  EXPECT_EQ(t.materialMasks[1]->width(), t.heightmap->width());
  EXPECT_NE(t.materialMasks[1], t.heightmap);
  EXPECT_EQ(t.materialMasks[2], nullptr);
  // An edit of the layers alone reaches the next result.
  auto next = d.materials;
  next[2].opacity = 0.5f;
  ASSERT_TRUE(m.execute(cmd::setMaterials(next)).ok());
  m.waitForTerrain();
  EXPECT_EQ(m.terrain().materials[2].opacity, 0.5f);
}

TEST(EditorModel, AddSetUndoRedoDrivesTheHeightmap) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(smallDoc());
  m.waitForTerrain();
  ASSERT_TRUE(m.terrainUpToDate());
  EXPECT_FLOAT_EQ(m.terrain().heightmap->at(10, 10), 0.5f);
  EXPECT_EQ(m.terrain().heightmap->width(), 65);

  ASSERT_TRUE(m.addNode("constant").ok());
  EXPECT_EQ(m.selectedId(), "constant-2");
  ASSERT_TRUE(m.execute(cmd::setParam("constant-2", "blend", 1)).ok());  // add
  m.endInteraction();
  ASSERT_TRUE(m.execute(cmd::setParam("constant-2", "height", 0.25)).ok());
  m.waitForTerrain();
  ASSERT_TRUE(m.terrainUpToDate());
  EXPECT_FLOAT_EQ(m.terrain().heightmap->at(3, 7), 0.75f);
  EXPECT_FLOAT_EQ(m.terrain().stats.max, 0.75f);
  ASSERT_EQ(m.terrain().timings.size(), 2u);

  EXPECT_EQ(m.history().undoDescription(), "Set constant-2.height");
  ASSERT_TRUE(m.undo());
  m.waitForTerrain();
  EXPECT_FLOAT_EQ(m.terrain().heightmap->at(3, 7), 1.0f);  // 0.5 + 0.5 (default height)
  ASSERT_TRUE(m.redo());
  m.waitForTerrain();
  EXPECT_FLOAT_EQ(m.terrain().heightmap->at(3, 7), 0.75f);
  EXPECT_EQ(m.history().undoCount(), 3u);
}

TEST(EditorModel, MovingOrRenamingANodeChangesTheDocumentButNeedsNoEvaluation) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(smallDoc());
  m.waitForTerrain();
  const std::uint64_t jobs = m.evalStatus().jobsStarted;
  const std::uint64_t serial = m.terrain().serial;
  ASSERT_TRUE(m.terrain().thumbnails.count("constant")) << "each node's thumbnail reaches the editor";
  EditCommand move{"Move", {}, [](Document& d) -> Status {
                     d.nodes[0].x = 240.0f;
                     d.nodes[0].y = -60.0f;
                     d.nodes[0].placed = true;
                     return {};
                   }};
  ASSERT_TRUE(m.execute(move).ok());
  ASSERT_TRUE(m.execute(cmd::renameNode("constant", "Plateau")).ok());
  EXPECT_TRUE(m.dirty());
  m.waitForTerrain();
  EXPECT_EQ(m.evalStatus().jobsStarted, jobs) << "no evaluation for a move";
  EXPECT_EQ(m.terrain().serial, serial);
  EXPECT_TRUE(m.terrainUpToDate());
  EXPECT_TRUE(m.terrainSettled());
  ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", 0.25)).ok());  // a real change still evaluates
  m.waitForTerrain();
  EXPECT_EQ(m.evalStatus().jobsStarted, jobs + 1);
  EXPECT_FLOAT_EQ(m.terrain().heightmap->at(1, 1), 0.25f);
  ASSERT_TRUE(m.undo());  // undoing back to an evaluated state evaluates it again (the cache makes it cheap)
  m.waitForTerrain();
  EXPECT_FLOAT_EQ(m.terrain().heightmap->at(1, 1), 0.5f);
}

TEST(EditorModel, QueuedCommandsApplyOnlyAfterTheUiPass) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(smallDoc());
  m.queue(cmd::setParam("constant", "height", 0.2));
  m.queue(cmd::renameNode("constant", "Base"));
  EXPECT_DOUBLE_EQ(m.document().nodes[0].params.get("height"), 0.5);  // still drawing: unchanged
  m.applyQueued();
  EXPECT_DOUBLE_EQ(m.document().nodes[0].params.get("height"), 0.2);
  EXPECT_EQ(m.document().nodes[0].name, "Base");
}

TEST(EditorModel, FailedCommandShowsAnErrorAndKeepsTheDocument) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(smallDoc());
  m.queue(cmd::setParam("constant", "height", 7.0));
  m.applyQueued();
  EXPECT_TRUE(m.statusIsError());
  EXPECT_NE(m.statusMessage().find("height"), std::string::npos);
  EXPECT_FALSE(m.dirty());
}

TEST(EditorModel, PreviewWhileDraggingThenFullResolution) {
  testing::MemoryCodec mem;
  EditorModel::Options o;
  o.eval.previewMaxSide = 33;
  EditorModel m(mem.codec(), o);
  Document d = smallDoc();
  d.terrain.width = d.terrain.height = 257;
  m.newDocument(d);
  m.waitForTerrain();
  m.setInteracting(true);
  for (double v : {0.1, 0.2, 0.3})
    ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", v, cmd::Merge::Drag)).ok());
  m.waitForTerrain();
  EXPECT_EQ(m.terrain().quality, EvalQuality::Preview);
  EXPECT_EQ(m.terrain().heightmap->width(), 33);
  EXPECT_FLOAT_EQ(m.terrain().heightmap->at(0, 0), 0.3f);
  EXPECT_FALSE(m.terrainUpToDate());
  m.endInteraction();
  m.waitForTerrain();
  EXPECT_EQ(m.terrain().quality, EvalQuality::Full);
  EXPECT_EQ(m.terrain().heightmap->width(), 257);
  EXPECT_TRUE(m.terrainUpToDate());
  EXPECT_EQ(m.history().undoCount(), 1u);  // the drag was one step
}

TEST(EditorModel, SaveOpenDirtyAndTitle) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(smallDoc());
  EXPECT_EQ(m.windowTitle(), "untitled - Orogen");
  ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", 0.3)).ok());
  EXPECT_TRUE(m.dirty());
  EXPECT_EQ(m.windowTitle(), "untitled* - Orogen");
  EXPECT_FALSE(m.save().ok());  // no file name yet
  ASSERT_TRUE(m.saveAs("/p/terrain.xml").ok());
  EXPECT_FALSE(m.dirty());
  EXPECT_EQ(m.windowTitle(), "terrain.xml - Orogen");
  EXPECT_DOUBLE_EQ(mem.files["/p/terrain.xml"].document.nodes[0].params.get("height"), 0.3);
  EXPECT_EQ(m.settings().recentFiles.front(), "/p/terrain.xml");

  ViewSettings v = m.view();
  v.wireframe = true;
  m.setView(v);
  EXPECT_TRUE(m.dirty());
  ASSERT_TRUE(m.save().ok());
  EXPECT_TRUE(mem.files["/p/terrain.xml"].view->wireframe);

  mem.failSaves = true;
  ASSERT_TRUE(m.execute(cmd::renameNode("constant", "X")).ok());
  EXPECT_FALSE(m.save().ok());
  EXPECT_TRUE(m.dirty());
  EXPECT_TRUE(m.statusIsError());
  mem.failSaves = false;

  // A failed open keeps the current document.
  const Document before = m.document();
  EXPECT_FALSE(m.open("/p/missing.xml").ok());
  EXPECT_EQ(m.document(), before);
  EXPECT_TRUE(m.dirty());

  ASSERT_TRUE(m.open("/p/terrain.xml").ok());
  EXPECT_FALSE(m.dirty());
  EXPECT_FALSE(m.history().canUndo());
  EXPECT_EQ(m.document().nodes[0].name, "Constant");
  EXPECT_TRUE(m.view().wireframe);
}

TEST(EditorModel, AutosaveRecoveryAfterACrash) {
  const fs::path dir = freshDir("recovery");
  testing::MemoryCodec mem;
  EditorModel::Options o;
  o.configDir = dir;
  o.autosaveQuiet = std::chrono::milliseconds(0);
  {
    EditorModel m(mem.codec(), o);
    EXPECT_FALSE(m.recoveryAvailable());
    m.newDocument(smallDoc());
    EXPECT_FALSE(m.autosave());  // clean: nothing to save
    ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", 0.125)).ok());
    EXPECT_TRUE(m.autosave());
    EXPECT_FALSE(m.autosave());  // nothing new
    m.waitForRecoveryWrites();   // written on a thread of its own
    EXPECT_TRUE(fs::exists(dir / "recovery.xml"));
    // "Crash": no shutdown().
  }
  {
    EditorModel m(mem.codec(), o);
    ASSERT_TRUE(m.recoveryAvailable());
    ASSERT_TRUE(m.restoreRecovery().ok());
    EXPECT_TRUE(m.dirty());
    EXPECT_DOUBLE_EQ(m.document().nodes[0].params.get("height"), 0.125);
    m.shutdown();  // clean exit removes it
    EXPECT_FALSE(m.recoveryAvailable());
  }
  {
    EditorModel m(mem.codec(), o);
    m.newDocument(smallDoc());
    ASSERT_TRUE(m.execute(cmd::setEnabled("constant", false)).ok());
    EXPECT_TRUE(m.autosave());
    ASSERT_TRUE(m.saveAs((dir / "saved.xml").string()).ok());
    m.waitForRecoveryWrites();
    EXPECT_FALSE(m.recoveryAvailable());  // a save makes the recovery file pointless
  }
  fs::remove_all(dir);
}

TEST(EditorModel, SettingsPersistRecentFilesAndWindowSize) {
  const fs::path dir = freshDir("settings");
  testing::MemoryCodec mem;
  EditorModel::Options o;
  o.configDir = dir;
  {
    EditorModel m(mem.codec(), o);
    m.newDocument(smallDoc());
    ASSERT_TRUE(m.saveAs("/a/one.xml").ok());
    ASSERT_TRUE(m.saveAs("/a/two.xml").ok());
    m.settings().windowWidth = 1234;
    m.settings().windowHeight = 777;
    m.shutdown();
  }
  EditorModel m(mem.codec(), o);
  EXPECT_EQ(m.settings().windowWidth, 1234);
  EXPECT_EQ(m.settings().windowHeight, 777);
  ASSERT_EQ(m.settings().recentFiles.size(), 2u);
  EXPECT_EQ(m.settings().recentFiles[0], "/a/two.xml");
  EXPECT_EQ(m.settings().lastFolder, "/a");
  fs::remove_all(dir);
}

TEST(EditorModel, LatencyIsMeasuredFromTheEdit) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(smallDoc());
  ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", 0.2)).ok());
  m.waitForTerrain();
  const auto shown = m.terrain().requested + std::chrono::milliseconds(40);
  m.presented(m.terrain().serial, shown);
  EXPECT_NEAR(m.lastLatencyMilliseconds(), 40.0, 1e-6);
  m.presented(m.terrain().serial, shown + std::chrono::seconds(1));  // only the first presentation counts
  EXPECT_NEAR(m.lastLatencyMilliseconds(), 40.0, 1e-6);
}

#ifdef OROGEN_HAVE_PROJECT_IO
TEST(EditorModel, SavesRealProjectFilesThroughIo) {
  const fs::path dir = freshDir("io");
  EditorModel m(projectCodecFromIo(), {});
  m.newDocument(smallDoc());
  ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", 0.3)).ok());
  const fs::path file = dir / "t.xml";
  ASSERT_TRUE(m.saveAs(file).ok());
  EXPECT_TRUE(fs::exists(file));
  const Document saved = m.document();
  ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", 0.9)).ok());
  ASSERT_TRUE(m.open(file).ok());
  EXPECT_EQ(m.document(), saved);
  std::ofstream(dir / "bad.xml") << "<orogen><nodes>";
  EXPECT_FALSE(m.open(dir / "bad.xml").ok());
  EXPECT_EQ(m.document(), saved);
  m.waitForHistoryWrites();  // the history beside the project is written on a thread of its own
  fs::remove_all(dir);
}
#endif

}  // namespace
}  // namespace orogen::ui

namespace orogen::ui {
namespace {

TEST(EditorModel, UnansweredRestoreOfferKeepsTheRecoveryFile) {
  const fs::path dir = freshDir("undecided");
  testing::MemoryCodec mem;
  EditorModel::Options o;
  o.configDir = dir;
  o.autosaveQuiet = std::chrono::milliseconds(0);
  {
    EditorModel m(mem.codec(), o);
    m.newDocument(smallDoc());
    ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", 0.25)).ok());
    ASSERT_TRUE(m.autosave());
  }
  {
    EditorModel m(mem.codec(), o);
    ASSERT_TRUE(m.recoveryAvailable());
    m.newDocument(smallDoc());
    ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", 0.75)).ok());
    EXPECT_FALSE(m.autosave());  // must not overwrite the old work before the user decides
    m.shutdown();
    EXPECT_TRUE(m.recoveryAvailable());
  }
  {
    EditorModel m(mem.codec(), o);
    ASSERT_TRUE(m.restoreRecovery().ok());
    EXPECT_DOUBLE_EQ(m.document().nodes[0].params.get("height"), 0.25);
    m.discardRecovery();
    m.waitForRecoveryWrites();
    EXPECT_FALSE(m.recoveryAvailable());
  }
  fs::remove_all(dir);
}

// Regression (issue 11): File > Export Heightmap ran io::exportHeightmap on the UI thread (seconds for 4097^2).
// Now it runs on a worker: startExport() returns at once, the model keeps evaluating edits meanwhile, and
// the outcome arrives on the status line.
TEST(EditorModel, ExportRunsOnAWorkerWhileTheEditorKeepsWorking) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  Document d = smallDoc();
  d.terrain.width = d.terrain.height = 2049;
  m.newDocument(d);
  m.waitForTerrain();
  ASSERT_TRUE(m.terrainUpToDate());
  const fs::path dir = freshDir("export");
  EXPECT_FALSE(m.startExport(dir / "h.xyz", {}).ok()) << "an unknown format is refused at once";
  ASSERT_TRUE(m.startExport(dir / "h.tif", {}).ok());
  EXPECT_TRUE(m.exportState().busy) << "startExport() returned before the export finished";
  EXPECT_NE(m.exportState().label.find("h.tif"), std::string::npos);
  EXPECT_FALSE(m.startExport(dir / "other.png", {}).ok()) << "one export at a time";
  // The editor keeps working meanwhile: an edit is evaluated while the file is written.
  ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", 0.25)).ok());
  m.waitForTerrain();
  EXPECT_FLOAT_EQ(m.terrain().heightmap->at(7, 7), 0.25f);
  m.waitForExport();
  auto st = m.takeExportResult();
  ASSERT_TRUE(st.has_value());
  EXPECT_TRUE(st->ok()) << st->error().describe();
  EXPECT_FALSE(m.takeExportResult().has_value()) << "the outcome is handed over once";
  EXPECT_TRUE(fs::exists(dir / "h.tif"));
  EXPECT_TRUE(fs::exists(dir / "h.tif.json"));
  EXPECT_EQ(m.statusMessage().rfind("Exported " + (dir / "h.tif").string(), 0), 0u) << m.statusMessage();
  EXPECT_FALSE(m.statusIsError());
  EXPECT_FLOAT_EQ(m.exportState().progress, 1.0f);
  fs::remove_all(dir);
}

TEST(EditorModel, ExportErrorsReachTheStatusLine) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  EXPECT_FALSE(m.startExport("/tmp/x.png", {}).ok()) << "no terrain yet";
  m.newDocument(smallDoc());
  m.waitForTerrain();
  const fs::path dir = freshDir("export-error");
  std::ofstream(dir / "file") << "x";
  ASSERT_TRUE(m.startExport(dir / "file" / "h.png", {}).ok());  // the parent is a file: fails on the worker
  m.waitForExport();
  auto st = m.takeExportResult();
  ASSERT_TRUE(st.has_value());
  EXPECT_FALSE(st->ok());
  EXPECT_TRUE(m.statusIsError());
  EXPECT_NE(m.statusMessage().find("Export failed"), std::string::npos);
  fs::remove_all(dir);
}

// Regression (issue 11): an evaluation error (e.g. an image node whose file is missing) left the editor
// waiting for a terrain that never came. Now the error is the settled state of the document, naming the node.
TEST(EditorModel, FailingNodeIsASettledStateWithItsError) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  Document d;
  d.terrain.width = d.terrain.height = 33;
  ASSERT_TRUE(d.addNode("image").ok());  // no path chosen: the node fails
  m.newDocument(d);
  m.waitForTerrain();
  EXPECT_FALSE(m.terrainUpToDate());
  ASSERT_NE(m.evaluationError(), nullptr);
  EXPECT_TRUE(m.terrainSettled());
  EXPECT_EQ(m.evaluationError()->context().node, "image");
  EXPECT_TRUE(m.statusIsError());
  // Fixing the node clears it.
  ASSERT_TRUE(m.execute(cmd::setEnabled("image", false)).ok());
  m.waitForTerrain();
  EXPECT_EQ(m.evaluationError(), nullptr);
}

TEST(EditorModel, ShowsANodesOutputInsteadOfTheFinalTerrain) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  Document d;
  d.terrain.width = d.terrain.height = 33;
  ASSERT_TRUE(d.addNode("constant").ok());
  ASSERT_TRUE(d.addNode("constant").ok());
  ASSERT_TRUE(d.nodes[0].params.set("height", 0.25).ok());
  ASSERT_TRUE(d.nodes[1].params.set("height", 0.75).ok());
  m.newDocument(d);
  m.waitForTerrain();
  EXPECT_FLOAT_EQ(m.terrain().shown->at(3, 3), 0.75f);
  m.showOutput(PortRef::parse("constant"));
  EXPECT_FALSE(m.terrainUpToDate());
  m.waitForTerrain();
  EXPECT_TRUE(m.terrainUpToDate());
  EXPECT_FLOAT_EQ(m.terrain().shown->at(3, 3), 0.25f);      // the first node's height
  EXPECT_FLOAT_EQ(m.terrain().heightmap->at(3, 3), 0.75f);  // exports and stats still use the final terrain
  EXPECT_EQ(m.terrain().shownOutput, PortRef::parse("constant"));
  EXPECT_FALSE(m.history().canUndo()) << "choosing what to show is not an edit";
  // A port (a 0..1 mask) is shown as a low relief.
  ASSERT_TRUE(m.execute(cmd::insertNode(*m.document().makeNode("thermal"))).ok());
  m.showOutput(PortRef::parse("thermal:talus"));
  m.waitForTerrain();
  ASSERT_EQ(m.terrain().shownOutput, PortRef::parse("thermal:talus"));
  for (float v : m.terrain().shown->data()) ASSERT_TRUE(v >= 0.0f && v <= kShownMaskRelief) << v;
  m.showOutput(PortRef::parse("constant"));
  // The shown node goes away: back to the final terrain, with a note on the status line.
  ASSERT_TRUE(m.execute(cmd::setEnabled("constant", false)).ok());
  m.waitForTerrain();
  EXPECT_TRUE(m.shownOutput().empty());
  EXPECT_FLOAT_EQ(m.terrain().shown->at(3, 3), 0.75f);
  EXPECT_NE(m.statusMessage().find("no longer there"), std::string::npos) << m.statusMessage();
}

// A selected sculpt or paint node's own output and input come with the terrain (for the live brush), asked of the
// evaluation only while such a node is selected: the terrain itself and its content key do not change.
TEST(EditorModel, ASelectedSculptNodesOwnMapsComeWithTheTerrain) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  Document d;
  d.terrain.width = d.terrain.height = 33;
  ASSERT_TRUE(d.addNode("constant").ok());
  ASSERT_TRUE(d.nodes[0].params.set("height", 0.25).ok());
  ASSERT_TRUE(d.addNode("sculpt").ok());
  ASSERT_TRUE(d.nodes[1].params.setText("strokes", "raise r=2000 f=0 s=100: 5000 5000").ok());
  ASSERT_TRUE(d.addNode("paint").ok());
  m.newDocument(d);
  m.select("constant");
  m.waitForTerrain();
  EXPECT_TRUE(m.terrain().brushNode.empty());
  EXPECT_EQ(m.terrain().brushOutput, nullptr);
  const std::uint64_t key = m.terrain().contentKey;
  const float top = m.terrain().heightmap->at(16, 16);
  const std::uint64_t serial = m.terrain().serial;
  m.select("sculpt");
  EXPECT_FALSE(m.brushPorts().empty());
  m.waitForTerrain();
  EXPECT_EQ(m.terrain().serial, serial) << "selecting the node re-evaluated and re-showed the terrain";
  ASSERT_EQ(m.terrain().brushNode, "sculpt");
  ASSERT_NE(m.terrain().brushOutput, nullptr);
  ASSERT_NE(m.terrain().brushInput, nullptr);
  EXPECT_FLOAT_EQ(m.terrain().brushInput->at(16, 16), 0.25f);  // the constant
  EXPECT_FLOAT_EQ(m.terrain().brushOutput->at(16, 16), top);   // raised (the paint node passes it on)
  EXPECT_GT(top, 0.25f);
  EXPECT_EQ(m.terrain().contentKey, key);
  m.select("paint");
  m.waitForTerrain();
  ASSERT_EQ(m.terrain().brushNode, "paint");
  ASSERT_NE(m.terrain().brushOutput, nullptr);
  EXPECT_EQ(m.terrain().brushOutput->at(16, 16), 0.0f);  // its mask: nothing painted
  EXPECT_FLOAT_EQ(m.terrain().brushInput->at(16, 16), top);
  m.select("constant");
  m.waitForTerrain();
  EXPECT_TRUE(m.terrain().brushNode.empty());
  EXPECT_EQ(m.terrain().contentKey, key);
  EXPECT_EQ(m.terrain().serial, serial);
  // An edit and its undo with the node selected: the undo's terrain comes from the result cache, its maps after it,
  // and they are the current revision's.
  m.select("sculpt");
  m.waitForTerrain();
  ASSERT_TRUE(m.execute(cmd::setParam("constant", "height", 0.5, cmd::Merge::Separate)));
  m.waitForTerrain();
  ASSERT_NE(m.terrain().brushInput, nullptr);
  EXPECT_FLOAT_EQ(m.terrain().brushInput->at(16, 16), 0.5f);
  ASSERT_TRUE(m.undo());
  m.waitForTerrain();
  EXPECT_EQ(m.terrain().revision, m.history().revision());
  ASSERT_EQ(m.terrain().brushNode, "sculpt");
  ASSERT_NE(m.terrain().brushInput, nullptr);
  EXPECT_FLOAT_EQ(m.terrain().brushInput->at(16, 16), 0.25f) << "the maps of the terrain before the undo";
}

#ifdef OROGEN_HAVE_PROJECT_IO
// Regression (issue 11): the View panel let a typed value past the file's range into the view (e.g. an
// exaggeration of 500), and the project saved with it no longer opened. Views are clamped to the table's ranges.
TEST(EditorModel, AViewTheEditorSavesAlwaysLoadsAgain) {
  const fs::path dir = freshDir("view-range");
  EditorModel m(projectCodecFromIo(), {});
  m.newDocument(smallDoc());
  ViewSettings v;
  v.exaggeration = 500.0f;
  v.thresholds.sandHeight = -40.0f;
  m.setView(v);
  EXPECT_FLOAT_EQ(m.view().exaggeration, 100.0f);
  ASSERT_TRUE(m.saveAs(dir / "v.xml").ok());
  EditorModel other(projectCodecFromIo(), {});
  ASSERT_TRUE(other.open(dir / "v.xml").ok()) << other.statusMessage();
  EXPECT_FLOAT_EQ(other.view().exaggeration, 100.0f);
  EXPECT_FLOAT_EQ(other.view().thresholds.sandHeight, -10.0f);
  m.waitForHistoryWrites();  // the history beside the project is written on a thread of its own
  fs::remove_all(dir);
}
#endif

#ifdef OROGEN_HAVE_PROJECT_IO
// The editor resolves an image node's relative path against the project's folder, as `orogen generate` does.
TEST(EditorModel, ImageNodePathsResolveAgainstTheProjectFolder) {
  io::registerImageLoader();  // as app::runCli does for every command and the editor
  const fs::path dir = freshDir("image-folder");
  Heightmap h(9, 9, {1000.0, 100.0});
  for (float& v : h.data()) v = 0.75f;
  io::HeightExportOptions range;
  range.normalisation = io::Normalisation::Range;
  ASSERT_TRUE(io::exportHeightmap(h, dir / "dem.png", range));
  Document d;
  d.terrain.width = d.terrain.height = 9;
  Node* n = *d.addNode("image");
  ASSERT_TRUE(n->params.setText("path", "dem.png"));
  EditorModel m(projectCodecFromIo(), {});
  m.newDocument(d);
  ASSERT_TRUE(m.saveAs(dir / "p.xml").ok());
  m.waitForTerrain();
  ASSERT_TRUE(m.terrainUpToDate()) << (m.evaluationError() ? m.evaluationError()->describe() : "");
  EXPECT_NEAR(m.terrain().heightmap->at(4, 4), 0.75f, 1e-4);
  m.waitForHistoryWrites();  // the history beside the project is written on a thread of its own
  fs::remove_all(dir);
}
#endif

}  // namespace
}  // namespace orogen::ui
