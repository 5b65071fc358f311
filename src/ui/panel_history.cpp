// The History panel (ui/history.hpp, docs/history.md): every full-resolution terrain, newest first, with its
// thumbnail, time and evaluation time. Up/Down (while the list has focus) or a click shows an entry's terrain
// in the 3D view without changing the document; the banner over the view offers Restore (one undo step) and
// Back. Export... writes the selected entry's heightmap; Clear forgets them all.
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <ctime>

#include "io/export.hpp"

namespace orogen::ui::panels {

namespace {

struct HistoryPanelState {
  std::uint64_t selected = 0;  // the entry the list shows as selected (0: none)
  bool openExport = false;
  std::uint64_t exportId = 0;
  std::string exportPath;
  int exportBits = 16;
};
HistoryPanelState& state() {
  static HistoryPanelState s;
  return s;
}

std::string clockText(std::int64_t unixMs) {
  const std::time_t t = std::time_t(unixMs / 1000);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%H:%M:%S", &tm);
  return buf;
}

void select(EditorModel& m, std::uint64_t id) {
  state().selected = id;
  m.queue([&m, id] { (void)m.viewHistoryEntry(id); });
}

}  // namespace

void drawHistory(EditorModel& m, UiState& ui) {
  HistoryPanelState& s = state();
  const TerrainHistory& h = m.terrainHistory();
  const auto& entries = h.entries();
  if (s.selected && !h.find(s.selected)) s.selected = 0;
  if (m.viewedHistoryEntry()) s.selected = m.viewedHistoryEntry();
  ImGui::Text("%zu terrains, cache %.0f of %zu MiB", entries.size(), double(m.resultCache().bytes()) / (1 << 20),
              m.resultCache().maxBytes() >> 20);
  helpTooltip(h.folder().empty() ? "Kept in memory until the project is saved (then in NAME.history/ beside it)"
                                 : ("Saved in " + h.folder().string()).c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("Clear")) m.queue([&m] { (void)m.clearHistory(); });
  helpTooltip("Forget every entry (and delete their files); the document and undo are untouched");

  const float rowH = 40.0f * ImGui::GetIO().FontGlobalScale;
  ImGui::BeginChild("##historylist", ImVec2(0, std::min(6.5f * rowH, std::max(rowH, float(entries.size()) * (rowH + 4.0f)) + 8.0f)),
                    true);
  // Up/Down move through the list (newest first) while it has focus.
  if (ImGui::IsWindowFocused() && !entries.empty()) {
    int at = -1;
    for (std::size_t i = 0; i < entries.size(); ++i)
      if (entries[i].id == s.selected) at = int(i);
    int to = at;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow))) to = at < 0 ? int(entries.size()) - 1 : std::min(at + 1, int(entries.size()) - 1);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow))) to = at < 0 ? int(entries.size()) - 1 : std::max(at - 1, 0);
    if (to != at && to >= 0) {
      select(m, entries[std::size_t(to)].id);
      ImGui::SetScrollY(float(int(entries.size()) - 1 - to) * (rowH + ImGui::GetStyle().ItemSpacing.y) -
                        ImGui::GetWindowHeight() * 0.5f + rowH);
    }
  }
  ImGuiListClipper clipper;
  clipper.Begin(int(entries.size()), rowH + ImGui::GetStyle().ItemSpacing.y);
  while (clipper.Step())
    for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
      const HistoryEntry& e = entries[entries.size() - 1 - std::size_t(row)];
      ImGui::PushID(int(e.id));
      const ImVec2 p = ImGui::GetCursorScreenPos();
      if (ImGui::Selectable("##entry", e.id == s.selected, ImGuiSelectableFlags_None, ImVec2(0, rowH)))
        select(m, e.id);
      ImDrawList* dl = ImGui::GetWindowDrawList();
      // At most 32 cells a side: a list of them stays cheap to draw.
      drawThumbnail(dl, ImVec2(p.x + 2, p.y + 2), ImVec2(p.x + rowH - 2, p.y + rowH - 2), e.thumbnail, 32);
      char line1[96], line2[96];
      std::snprintf(line1, sizeof line1, "#%llu  %s  %dx%d", static_cast<unsigned long long>(e.id),
                    clockText(e.unixMilliseconds).c_str(), e.width, e.height);
      std::snprintf(line2, sizeof line2, "eval %.0f ms%s", e.evalMilliseconds,
                    m.resultCache().contains(e.contentKey) ? "  (cached)" : "");
      const float lh = ImGui::GetTextLineHeight();
      dl->AddText(ImVec2(p.x + rowH + 6, p.y + rowH * 0.5f - lh - 1), ImGui::GetColorU32(ImGuiCol_Text), line1);
      dl->AddText(ImVec2(p.x + rowH + 6, p.y + rowH * 0.5f + 1), ImGui::GetColorU32(ImGuiCol_TextDisabled), line2);
      ImGui::PopID();
    }
  ImGui::EndChild();

  const HistoryEntry* sel = s.selected ? h.find(s.selected) : nullptr;
  ImGui::BeginDisabled(!sel);
  if (ImGui::Button("Restore") && sel) {
    const std::uint64_t id = sel->id;
    m.queue([&m, &ui, id] {
      if (auto st = m.restoreHistoryEntry(id); !st) showError(ui, "Could not restore", st.error().describe());
    });
  }
  helpTooltip("Make this entry's document the current one (one undo step)");
  ImGui::SameLine();
  if (ImGui::Button("Export...") && sel) {
    s.openExport = true;
    s.exportId = sel->id;
    std::string folder = m.settings().lastFolder.empty() ? std::filesystem::current_path().string() : m.settings().lastFolder;
    s.exportPath = (std::filesystem::path(folder) / ("history-" + std::to_string(sel->id) + ".png")).string();
  }
  helpTooltip("Write this entry's heightmap (evaluated first when it is not in the cache)");
  ImGui::EndDisabled();
  if (m.viewedHistoryEntry()) {
    ImGui::SameLine();
    if (ImGui::Button("Back")) {
      s.selected = 0;
      m.queue([&m] { m.stopViewingHistory(); });
    }
  }

  if (s.openExport) {
    ImGui::OpenPopup("Export history entry");
    s.openExport = false;
  }
  if (ImGui::BeginPopupModal("Export history entry", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Export entry #%llu's heightmap (.png .tif .exr .r16 .raw .asc .obj .glb)",
                static_cast<unsigned long long>(s.exportId));
    ImGui::SetNextItemWidth(560);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("##path", &s.exportPath, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::RadioButton("16-bit", &s.exportBits, 16);
    ImGui::SameLine();
    ImGui::RadioButton("8-bit", &s.exportBits, 8);
    ImGui::SameLine();
    ImGui::RadioButton("32-bit float (TIFF)", &s.exportBits, 32);
    if (ImGui::Button("OK") || enter) {
      ImGui::CloseCurrentPopup();
      const std::uint64_t id = s.exportId;
      const std::string path = s.exportPath;
      const int bits = s.exportBits;
      m.queue([&m, &ui, id, path, bits] {
        io::HeightExportOptions o;
        o.bits = bits;
        if (auto st = m.exportHistoryEntry(id, path, o); !st) showError(ui, "Export failed", st.error().describe());
      });
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void drawHistoryBanner(EditorModel& m, ImVec2 pos) {
  const std::uint64_t id = m.viewedHistoryEntry();
  if (!id) return;
  const HistoryEntry* e = m.terrainHistory().find(id);
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("##historybanner", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoFocusOnAppearing);
  ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.4f, 1.0f), "Viewing history entry %llu%s%s",
                     static_cast<unsigned long long>(id), e ? (" of " + clockText(e->unixMilliseconds)).c_str() : "",
                     m.historyLoading()       ? " (loading...)"
                     : m.historyViewPending() ? " (generating...)"
                                              : "");
  ImGui::SameLine();
  if (ImGui::SmallButton("Restore")) m.queue([&m, id] { (void)m.restoreHistoryEntry(id); });
  helpTooltip("Make it the current document (one undo step)");
  ImGui::SameLine();
  if (ImGui::SmallButton("Back")) {
    state().selected = 0;
    m.queue([&m] { m.stopViewingHistory(); });
  }
  helpTooltip("Show the current document's terrain again");
  ImGui::End();
}

}  // namespace orogen::ui::panels
