// The editor's panels driven headless: a Dear ImGui context without a window or a GPU (ImGui builds its
// draw lists; nothing renders them), buttons pressed through ImGui's own navigation (ActivateItem), text
// typed as characters. What the panels queue is applied to an EditorModel as in the editor loop.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cstring>
#include <functional>

#include "test_codec.hpp"
#include "ui/panels_internal.hpp"

namespace orogen::ui {
namespace {

class HeadlessImGui {
 public:
  HeadlessImGui() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 900);
    io.DeltaTime = 1.0f / 60.0f;
    io.KeyMap[ImGuiKey_Enter] = 257;  // GLFW's key codes, as the editor's backend maps them
    io.KeyMap[ImGuiKey_Tab] = 258;
    io.KeyMap[ImGuiKey_A] = 'A';
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  ~HeadlessImGui() { ImGui::DestroyContext(); }

  // One frame: `body` draws inside a window "test" (the panels' own popups open beside it).
  void frame(const std::function<void()>& body) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(700, 880));
    ImGui::Begin("test");
    body();
    ImGui::End();
    ImGui::Render();
  }
  // Presses the item `label` of window `window` on the next frame (as keyboard navigation would).
  void press(const char* window, const char* label) {
    ImGuiWindow* w = ImGui::FindWindowByName(window);
    ASSERT_NE(w, nullptr) << window;
    ImGui::ActivateItem(w->GetID(label));
  }
  void type(const char* text) {
    for (const char* c = text; *c; ++c) ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(*c));
  }
  // Holds `key` (with Ctrl) during the next frame drawn by `draw`, then releases it over another frame.
  void key(int key, bool ctrl, const std::function<void()>& draw) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeysDown[key] = true;
    io.KeyCtrl = ctrl;
    draw();
    io.KeysDown[key] = false;
    io.KeyCtrl = false;
    draw();
  }
  // Replaces the text of the focused text field with `text` and presses Enter, as a user would.
  void retype(const char* text, const std::function<void()>& draw) {
    key('A', true, draw);  // select all
    type(text);
    draw();
    key(257, false, draw);  // Enter
  }
};

Document seededDoc(std::uint32_t globalSeed) {
  Document d;
  d.terrain.width = d.terrain.height = 33;
  d.terrain.seed = globalSeed;
  EXPECT_TRUE(d.addNode("fbm").ok());
  return d;
}

// Regression (issue 11): the global seed went through `int`, so seeds above 2^31 showed as negative and an
// edit clamped them to 0; the Dice rolled 0..2^30; two Dice rolls merged into one undo step.
TEST(Panels, TerrainDiceRollsTheWholeSeedRangeOneUndoStepEach) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(seededDoc(1));
  UiState ui;
  HeadlessImGui gui;
  gui.frame([&] { panels::drawTerrain(m, ui); });
  bool above31 = false;
  constexpr int kRolls = 40;
  for (int i = 0; i < kRolls; ++i) {
    gui.press("test", "Dice##global");
    gui.frame([&] { panels::drawTerrain(m, ui); });  // the press lands on this frame
    gui.frame([&] { panels::drawTerrain(m, ui); });
    m.applyQueued();
    above31 |= m.document().terrain.seed >= 0x80000000u;
  }
  EXPECT_TRUE(above31) << "40 rolls over 0..4294967295 all stayed below 2^31";
  EXPECT_EQ(m.history().undoCount(), std::size_t(kRolls)) << "each roll is its own undo step";
}

TEST(Panels, MaterialsAddLayerIsOneUndoStepEachAndTheFirstIsTheBase) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(seededDoc(1));
  UiState ui;
  HeadlessImGui gui;
  gui.frame([&] { panels::drawMaterials(m, ui); });
  for (int i = 0; i < 2; ++i) {
    gui.press("test", "Add layer");
    gui.frame([&] { panels::drawMaterials(m, ui); });
    gui.frame([&] { panels::drawMaterials(m, ui); });
    m.applyQueued();
  }
  ASSERT_EQ(m.document().materials.size(), 2u);
  EXPECT_EQ(m.document().materials[0].name, "layer-1");
  EXPECT_EQ(m.document().materials[1].name, "layer-2");
  EXPECT_EQ(m.document().materials[0].slopeMinDegrees, 0.0f) << "the base";
  EXPECT_EQ(m.document().materials[1].slopeMinDegrees, 35.0f) << "a new layer on top starts as steep ground";
  EXPECT_EQ(m.history().undoCount(), 2u);
  m.undo();
  EXPECT_EQ(m.document().materials.size(), 1u);
}

TEST(Panels, SeedFieldTakesAndShowsSeedsAbove2To31) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(seededDoc(4000000000u));
  UiState ui;
  HeadlessImGui gui;
  std::uint32_t seed = 4000000000u;
  const auto draw = [&](bool focus) {
    gui.frame([&] {
      if (focus) ImGui::SetKeyboardFocusHere();
      if (auto e = panels::seedControl("Seed", "Dice", seed, ui, m)) seed = e->value;
    });
  };
  draw(false);
  // What the field shows: ImGui formats the value into its text buffer when editing starts.
  draw(true);
  draw(false);
  ImGuiInputTextState* state = ImGui::GetInputTextState(ImGui::GetActiveID());
  ASSERT_NE(state, nullptr) << "the seed field did not take keyboard focus";
  std::string shown(state->TextA.Data, state->TextA.Data ? std::strlen(state->TextA.Data) : 0);
  EXPECT_EQ(shown, "4000000000");
  gui.type("3000000001");  // replaces the selected text
  draw(false);
  draw(false);
  EXPECT_EQ(seed, 3000000001u);
  gui.type("9");  // 30000000019 is past the range: clamped to the top, never wrapped or negative
  draw(false);
  draw(false);
  EXPECT_EQ(seed, 4294967295u);
}

TEST(Panels, NodeSeedDiceIsOneUndoStepEach) {
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  m.newDocument(seededDoc(1));
  m.select("fbm");
  UiState ui;
  HeadlessImGui gui;
  gui.frame([&] { panels::drawParameters(m, ui); });
  const ImGuiID dice = [&] {
    ImGuiWindow* w = ImGui::FindWindowByName("test");
    w->IDStack.push_back(w->GetID("seed"));  // the panel's PushID(key)
    const ImGuiID id = w->GetID("Dice");
    w->IDStack.pop_back();
    return id;
  }();
  for (int i = 0; i < 3; ++i) {
    ImGui::ActivateItem(dice);
    gui.frame([&] { panels::drawParameters(m, ui); });
    gui.frame([&] { panels::drawParameters(m, ui); });
    m.applyQueued();
  }
  EXPECT_EQ(m.history().undoCount(), 3u);
}

// An untitled document with an unsaved edit (seed 7), a quit waiting on the unsaved-changes dialog, and Save
// chosen there: the Save As dialog is open.
struct UntitledQuit {
  testing::MemoryCodec mem;
  EditorModel m{mem.codec(), {}};
  UiState ui;
  UiRequests req;
  HeadlessImGui gui;
  bool quit = false;

  void draw() {
    gui.frame([&] { panels::drawModals(m, ui, req); });
    m.applyQueued();
  }
  std::function<void()> drawFn() {
    return [this] { draw(); };
  }
  void chooseSave() {
    m.newDocument(seededDoc(1));
    TerrainSettings t = m.document().terrain;
    t.seed = 7;
    ASSERT_TRUE(m.execute(cmd::setTerrain(t)).ok());
    ASSERT_TRUE(m.dirty());
    confirmUnsaved(m, ui, [this] { quit = true; });
    draw();  // the dialog opens
    gui.press("Unsaved changes", "Save");
    draw();
    draw();  // Save As opens
    ASSERT_EQ(ui.dialog, UiState::Dialog::SaveAs);
    EXPECT_FALSE(quit);
  }
};

// Regression (issue 11): choosing Save in the unsaved-changes dialog of an untitled document opened Save As
// and dropped the action (quit, open) that asked.
TEST(Panels, SaveOnAnUntitledDocumentContinuesThePendingActionAfterSaveAs) {
  UntitledQuit s;
  ASSERT_NO_FATAL_FAILURE(s.chooseSave());
  s.gui.retype("/p/saved.xml", s.drawFn());  // the path field has the focus: type the name, Enter
  s.draw();
  EXPECT_TRUE(s.mem.files.count("/p/saved.xml")) << "the document was saved";
  EXPECT_EQ(s.mem.files["/p/saved.xml"].document.terrain.seed, 7u);
  EXPECT_TRUE(s.quit) << "the quit that asked ran after the save";
  EXPECT_FALSE(s.m.dirty());
}

TEST(Panels, CancellingSaveAsKeepsTheDocumentAndDropsThePendingAction) {
  UntitledQuit s;
  ASSERT_NO_FATAL_FAILURE(s.chooseSave());
  s.gui.press("File", "Cancel");
  s.draw();
  s.draw();
  EXPECT_FALSE(s.quit);
  EXPECT_TRUE(s.m.dirty());
  EXPECT_EQ(s.m.document().terrain.seed, 7u);
  EXPECT_TRUE(s.mem.files.empty());
  // A later Save As from the menu does not run the cancelled quit.
  s.ui.dialog = UiState::Dialog::SaveAs;
  s.ui.openDialogPopup = true;
  s.draw();
  s.gui.retype("/p/later.xml", s.drawFn());
  s.draw();
  EXPECT_TRUE(s.mem.files.count("/p/later.xml"));
  EXPECT_FALSE(s.quit);
}

}  // namespace
}  // namespace orogen::ui
