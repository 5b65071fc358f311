// The History panel (panel_history.cpp) in a headless Dear ImGui context (as panels_test.cpp): Up/Down in the
// focused list move through the entries, newest first, each viewed without changing the document.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <cstring>
#include <functional>

#include "test_codec.hpp"
#include "ui/edit_commands.hpp"
#include "ui/panels_internal.hpp"

namespace orogen::ui {
namespace {

constexpr int kUp = 265, kDown = 264;  // GLFW's key codes, as the editor's backend maps them

struct HeadlessImGui {
  HeadlessImGui() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 900);
    io.DeltaTime = 1.0f / 60.0f;
    io.KeyMap[ImGuiKey_UpArrow] = kUp;
    io.KeyMap[ImGuiKey_DownArrow] = kDown;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  ~HeadlessImGui() { ImGui::DestroyContext(); }
  void frame(const std::function<void()>& body) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(700, 880));
    ImGui::Begin("test");
    body();
    ImGui::End();
    ImGui::Render();
  }
  // The list's child window gets the focus (as a click in it does).
  void focusList() {
    for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows)
      if (std::strstr(w->Name, "##historylist")) ImGui::FocusWindow(w);
  }
  void key(int key, const std::function<void()>& draw) {
    ImGui::GetIO().KeysDown[key] = true;
    draw();
    ImGui::GetIO().KeysDown[key] = false;
    draw();
  }
};

TEST(HistoryPanel, ArrowKeysMoveThroughTheEntriesNewestFirst) {
  HeadlessImGui gui;
  testing::MemoryCodec mem;
  EditorModel m(mem.codec(), {});
  Document d;
  d.terrain.width = d.terrain.height = 33;
  ASSERT_TRUE(d.addNode("fbm").ok());
  m.newDocument(d);
  m.waitForTerrain();
  for (double f : {1.5, 2.0}) {
    ASSERT_TRUE(m.execute(cmd::setParam("fbm", "frequency", f)).ok());
    m.waitForTerrain();
  }
  ASSERT_EQ(m.terrainHistory().entries().size(), 3u);
  const std::uint64_t rev = m.history().revision();
  UiState ui;
  const auto draw = [&] {
    gui.frame([&] { panels::drawHistory(m, ui); });
    m.applyQueued();
    (void)m.update();
  };
  draw();
  EXPECT_EQ(m.viewedHistoryEntry(), 0u);
  // Not focused: the keys do nothing.
  gui.key(kDown, draw);
  EXPECT_EQ(m.viewedHistoryEntry(), 0u);
  gui.focusList();
  gui.key(kDown, draw);  // nothing selected yet: the newest
  EXPECT_EQ(m.viewedHistoryEntry(), 3u);
  gui.key(kDown, draw);
  EXPECT_EQ(m.viewedHistoryEntry(), 2u);
  gui.key(kDown, draw);
  EXPECT_EQ(m.viewedHistoryEntry(), 1u);
  gui.key(kDown, draw);  // the oldest stays
  EXPECT_EQ(m.viewedHistoryEntry(), 1u);
  gui.key(kUp, draw);
  EXPECT_EQ(m.viewedHistoryEntry(), 2u);
  EXPECT_EQ(m.terrain().historyKey, m.terrainHistory().find(2)->contentKey);
  EXPECT_EQ(m.history().revision(), rev);  // viewing is no edit
}

}  // namespace
}  // namespace orogen::ui
