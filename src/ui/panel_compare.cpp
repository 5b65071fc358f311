// The Compare window (View > Compare...): pick A and B (the current terrain, a project file or a history entry,
// re-evaluated from its document on a worker), the view (side
// by side, difference, A only, B only), the legend's range; the statistics of B - A; Exit. And what comparison
// mode draws over the 3D view: the sides' labels and the difference's legend in metres. The loop
// (editor_app.cpp) puts the terrains into the viewports.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>
#include <ctime>

#include "io/project.hpp"
#include "ui/panels_internal.hpp"

namespace orogen::ui::panels {
namespace {

using Mode = Comparison::Mode;

// The editor's current full-resolution final terrain as a side (nullopt while a preview or an older result is
// on screen).
std::optional<ComparisonSide> currentSide(const EditorModel& m) {
  const TerrainResult& t = m.terrain();
  if (!t.heightmap || t.quality != EvalQuality::Full || !m.terrainUpToDate()) return std::nullopt;
  ComparisonSide s;
  s.label = m.viewedHistoryEntry() != 0 ? "History #" + std::to_string(m.viewedHistoryEntry()) + " (viewed)"
            : m.dirty()                     ? "Current *"
                                            : "Current";
  s.heights = t.heightmap;
  s.terrain = t.terrainSettings;
  if (t.shownOutput.empty()) {
    s.water = t.water;
    s.materials = t.materials;
    s.materialMasks = t.materialMasks;
  }
  return s;
}

// A project file loaded and evaluated on the comparison's worker thread.
Comparison::SideJob fileSide(const std::string& path) {
  return [path](const CancelToken& cancel) -> Result<ComparisonSide> {
    if (path.empty()) return Error::usage("no project file given");
    auto p = io::loadProject(path);
    if (!p) return std::move(p).error();
    Document doc = std::move(p->document);
    doc.baseDir = std::filesystem::path(path).parent_path().string();
    return evaluateSide(doc, std::filesystem::path(path).filename().string(), 0, &cancel);
  };
}

std::string entryLabel(const HistoryEntry& e) {
  const std::time_t t = std::time_t(e.unixMilliseconds / 1000);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%H:%M:%S", &tm);
  return "History #" + std::to_string(e.id) + " " + buf;
}

// A history entry's terrain: its document (the project text it keeps) evaluated on the worker thread.
Comparison::SideJob historySide(const EditorModel& m, std::uint64_t id) {
  const HistoryEntry* e = m.terrainHistory().find(id);
  if (!e)
    return [id](const CancelToken&) -> Result<ComparisonSide> {
      return Error::usage("history entry #" + std::to_string(id) + " is not in the history");
    };
  std::string text = e->documentText, label = entryLabel(*e);
  std::string baseDir = m.projectPath().parent_path().string();
  return [text = std::move(text), label = std::move(label), baseDir](const CancelToken& cancel) -> Result<ComparisonSide> {
    auto p = io::parseProject(text, label);
    if (!p) return std::move(p).error();
    Document doc = std::move(p->document);
    doc.baseDir = baseDir;  // image paths resolve against the project's folder, as for the document
    return evaluateSide(doc, label, 0, &cancel);
  };
}

Comparison::SideJob sideFor(const EditorModel& m, const UiState& ui, int i) {
  return ui.compareSource[i] == 2 ? historySide(m, ui.compareEntry[i]) : fileSide(ui.comparePath[i]);
}

void startComparison(EditorModel& m, UiState& ui) {
  ui.compareError.clear();
  const auto cur = currentSide(m);
  if ((ui.compareSource[0] == 0 || ui.compareSource[1] == 0) && !cur) {
    ui.compareError = "the current terrain is not ready yet";
    return;
  }
  Comparison& c = *ui.compare;
  const bool fileA = ui.compareSource[0] != 0, fileB = ui.compareSource[1] != 0;  // a file or an entry
  ui.compareLive[0] = !fileA;
  ui.compareLive[1] = !fileB;
  ui.compareCurrentSerial = m.terrain().serial;
  // Everything (the sides' evaluations and B - A) on the comparison's worker; a request still running is
  // cancelled, not waited for.
  c.request(fileA ? sideFor(m, ui, 0) : Comparison::ready(*cur), fileB ? sideFor(m, ui, 1) : Comparison::ready(*cur));
}

void sourceRow(const char* side, int i, UiState& ui, const EditorModel& m) {
  ImGui::PushID(i);
  ImGui::TextUnformatted(side);
  ImGui::SameLine(30);
  ImGui::RadioButton("Current", &ui.compareSource[i], 0);
  helpTooltip("The terrain of the document being edited (its last full-resolution result)");
  ImGui::SameLine();
  ImGui::RadioButton("Project file", &ui.compareSource[i], 1);
  const std::vector<HistoryEntry>& entries = m.terrainHistory().entries();
  ImGui::SameLine();
  ImGui::BeginDisabled(entries.empty());
  ImGui::RadioButton("History", &ui.compareSource[i], 2);
  ImGui::EndDisabled();
  helpTooltip("A terrain from the history (its document evaluated again)");
  if (ui.compareSource[i] == 1) {
    ImGui::SetNextItemWidth(400);
    ImGui::InputText("##path", &ui.comparePath[i]);
    helpTooltip("A project file (.xml), evaluated at its own settings");
  } else if (ui.compareSource[i] == 2) {
    const HistoryEntry* chosen = m.terrainHistory().find(ui.compareEntry[i]);
    if (!chosen && !entries.empty()) {
      chosen = &entries.back();
      ui.compareEntry[i] = chosen->id;
    }
    ImGui::SetNextItemWidth(400);
    if (ImGui::BeginCombo("##entry", chosen ? entryLabel(*chosen).c_str() : "(no entries)")) {
      for (auto it = entries.rbegin(); it != entries.rend(); ++it) {  // newest first, as the History panel
        char text[96];
        std::snprintf(text, sizeof text, "%s  %dx%d", entryLabel(*it).c_str(), it->width, it->height);
        if (ImGui::Selectable(text, it->id == ui.compareEntry[i])) ui.compareEntry[i] = it->id;
      }
      ImGui::EndCombo();
    }
  }
  ImGui::PopID();
}

}  // namespace

void drawCompare(EditorModel& m, UiState& ui, const ImVec2& viewPos) {
  Comparison& c = *ui.compare;
  if (auto st = c.poll(); st && !*st) ui.compareError = st->error().describe();
  // A side that is the current terrain follows it: an edit while comparing shows its difference.
  if (c.active() && !c.loading() && (ui.compareLive[0] || ui.compareLive[1]) &&
      m.terrain().serial != ui.compareCurrentSerial) {
    if (auto cur = currentSide(m)) {
      ui.compareCurrentSerial = m.terrain().serial;
      // B - A of the new terrain on the worker (at 4097² it takes longer than a frame).
      c.request(Comparison::ready(ui.compareLive[0] ? *cur : c.a()), Comparison::ready(ui.compareLive[1] ? *cur : c.b()));
    }
  }
  if (!ui.compareOpen) return;
  if (!ui.compareInit) {  // what did my edits change: the saved project against the editor's terrain
    ui.compareInit = true;
    ui.comparePath[0] = ui.comparePath[1] = m.projectPath().string();
    ui.compareSource[0] = m.projectPath().empty() ? 0 : 1;
    ui.compareSource[1] = 0;
  }
  ImGui::SetNextWindowPos(ImVec2(viewPos.x + 10, viewPos.y + 10));
  ImGui::SetNextWindowSize(ImVec2(440, 0));  // height 0: fitted to the contents every frame
  bool open = true;
  ImGui::Begin("Compare", &open,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoCollapse);
  sourceRow("A", 0, ui, m);
  sourceRow("B", 1, ui, m);
  if (ImGui::Button(c.active() || c.loading() ? "Compare again" : "Compare")) startComparison(m, ui);
  helpTooltip("Evaluate A and B and show B - A (a comparison still loading is cancelled and started again)");
  if (c.loading()) {
    ImGui::SameLine();
    ImGui::TextUnformatted("Loading...");
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) c.cancel();
    helpTooltip("Stop loading; the comparison on screen (if any) stays");
  }
  if (c.active()) {
    ImGui::SameLine();
    if (ImGui::Button("Exit")) c.exit();
    helpTooltip("Back to the normal view");
  }
  int mode = int(c.mode());
  bool changed = false;
  for (Mode md : {Mode::SideBySide, Mode::Difference, Mode::AOnly, Mode::BOnly}) {
    if (md != Mode::SideBySide) ImGui::SameLine();
    changed |= ImGui::RadioButton(Comparison::modeName(md), &mode, int(md));
  }
  if (changed) c.setMode(Mode(mode));
  float range = float(c.userRange());
  ImGui::SetNextItemWidth(120);
  if (ImGui::InputFloat("legend +-m", &range, 0.0f, 0.0f, "%.6g", ImGuiInputTextFlags_EnterReturnsTrue))
    c.setLegendRange(double(range));
  helpTooltip("The difference colours' range in metres (0: max |B - A| rounded up)");
  if (c.active()) {
    const compare::DifferenceStats& s = c.stats();
    ImGui::Text("A: %s   B: %s", c.a().label.c_str(), c.b().label.c_str());
    ImGui::Text("B - A: mean %+.3f m, mean |d| %.3f m", s.meanMetres, s.meanAbsMetres);
    ImGui::Text("min %+.3f m, max %+.3f m", s.minMetres, s.maxMetres);
    ImGui::Text("max |d| %.3f m, RMSE %.3f m", s.maxAbsMetres, s.rmseMetres);
    ImGui::Text("%d x %d samples%s, legend +-%g m", s.width, s.height, c.bResampled() ? " (B resampled)" : "",
                c.legendRange());
  }
  if (!ui.compareError.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 420);
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", ui.compareError.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
  if (!open) {
    ui.compareOpen = false;
    c.exit();
  }
}

void drawCompareOverlay(const UiState& ui, const ImVec2& pos, const ImVec2& size) {
  const Comparison& c = *ui.compare;
  if (!c.active()) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const auto label = [&](float x, const std::string& text) {
    const ImVec2 ts = ImGui::CalcTextSize(text.c_str());
    const ImVec2 p(x - ts.x * 0.5f, pos.y + size.y - ts.y - 12);
    dl->AddRectFilled(ImVec2(p.x - 6, p.y - 3), ImVec2(p.x + ts.x + 6, p.y + ts.y + 3), IM_COL32(20, 20, 20, 200), 3);
    dl->AddText(p, IM_COL32(235, 235, 235, 255), text.c_str());
  };
  switch (c.mode()) {
    case Mode::SideBySide: {
      const float mid = std::floor(pos.x + size.x * 0.5f);
      dl->AddLine(ImVec2(mid, pos.y), ImVec2(mid, pos.y + size.y), IM_COL32(20, 20, 20, 255), 2.0f);
      label(pos.x + size.x * 0.25f, "A: " + c.a().label);
      label(pos.x + size.x * 0.75f, "B: " + c.b().label);
      break;
    }
    case Mode::AOnly: label(pos.x + size.x * 0.5f, "A: " + c.a().label); break;
    case Mode::BOnly: label(pos.x + size.x * 0.5f, "B: " + c.b().label); break;
    case Mode::Difference: {
      label(pos.x + size.x * 0.5f, "B - A: " + c.b().label + " - " + c.a().label);
      // The legend: the ramp from +range (top) through 0 to -range, linear in two halves as divergingColour().
      const double r = c.legendRange();
      const float x = pos.x + size.x - kLegendRight, y = pos.y + kLegendTop, w = kLegendWidth, h = kLegendHeight;
      dl->AddRectFilled(ImVec2(x - 10, y - 30), ImVec2(x + w + 88, y + h + 14), IM_COL32(20, 20, 20, 210), 4);
      dl->AddText(ImVec2(x - 2, y - 24), IM_COL32(235, 235, 235, 255), "B - A (m)");
      const auto col = [](const compare::Rgb8& c8) { return IM_COL32(c8[0], c8[1], c8[2], 255); };
      const ImU32 hi = col(compare::kRampHigh), zero = col(compare::kRampZero), lo = col(compare::kRampLow);
      dl->AddRectFilledMultiColor(ImVec2(x, y), ImVec2(x + w, y + h * 0.5f), hi, hi, zero, zero);
      dl->AddRectFilledMultiColor(ImVec2(x, y + h * 0.5f), ImVec2(x + w, y + h), zero, zero, lo, lo);
      for (int k = 0; k <= 4; ++k) {
        const float ty = y + h * float(k) / 4.0f;
        dl->AddLine(ImVec2(x + w, ty), ImVec2(x + w + 6, ty), IM_COL32(235, 235, 235, 255));
        const std::string t = compare::tickLabel(r * (1.0 - 0.5 * k)) + " m";
        dl->AddText(ImVec2(x + w + 10, ty - ImGui::GetTextLineHeight() * 0.5f), IM_COL32(235, 235, 235, 255), t.c_str());
      }
      break;
    }
  }
}

}  // namespace orogen::ui::panels
