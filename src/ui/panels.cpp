#include "ui/panels.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "core/node.hpp"
#include "core/terrain_size.hpp"
#include "io/export.hpp"
#include "ui/edit_commands.hpp"
#include "ui/platform.hpp"

namespace orogen::ui {

namespace {

void helpTooltip(const char* text) {
  if (text && *text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

std::string nodeDisplay(const Node& n) { return n.name.empty() ? n.id : n.name; }

void openPathDialog(EditorModel& model, UiState& ui, UiState::Dialog d, const std::string& fileName) {
  ui.dialog = d;
  ui.openDialogPopup = true;
  std::string folder = model.settings().lastFolder;
  if (folder.empty()) folder = std::filesystem::current_path().string();
  ui.pathBuffer = (std::filesystem::path(folder) / fileName).string();
}

void showError(UiState& ui, std::string title, std::string text) {
  ui.errorTitle = std::move(title);
  ui.errorText = std::move(text);
  ui.openErrorPopup = true;
}

// ---------------------------------------------------------------------------------------------- menu bar

void doUndo(EditorModel& m) { m.queue([&m] { m.undo(); }); }
void doRedo(EditorModel& m) { m.queue([&m] { m.redo(); }); }

void requestNew(EditorModel& m, UiState& ui, const std::function<Document()>& makeDefault) {
  confirmUnsaved(m, ui, [&m, makeDefault] {
    m.newDocument(makeDefault());
    m.setStatus("New terrain");
  });
}

void requestSave(EditorModel& m, UiState& ui) {
  if (m.projectPath().empty()) {
    openPathDialog(m, ui, UiState::Dialog::SaveAs, "terrain.xml");
    return;
  }
  m.queue([&m, &ui] {
    if (auto st = m.save(); !st) showError(ui, "Save failed", st.error().describe());
  });
}

void drawMenuBar(EditorModel& m, UiState& ui, UiRequests& req, const std::function<Document()>& makeDefault) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) requestNew(m, ui, makeDefault);
    if (ImGui::MenuItem("Open...", "Ctrl+O"))
      confirmUnsaved(m, ui, [&m, &ui] { openPathDialog(m, ui, UiState::Dialog::Open, ""); });
    if (ImGui::BeginMenu("Open Recent", !m.settings().recentFiles.empty())) {
      for (const std::string& r : m.settings().recentFiles) {
        if (ImGui::MenuItem(r.c_str())) {
          const std::string path = r;
          confirmUnsaved(m, ui, [&m, &ui, path] {
            if (auto st = m.open(path); !st) showError(ui, "Could not open the project", st.error().describe());
          });
        }
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) requestSave(m, ui);
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S"))
      openPathDialog(m, ui, UiState::Dialog::SaveAs,
                     m.projectPath().empty() ? "terrain.xml" : m.projectPath().filename().string());
    ImGui::Separator();
    if (ImGui::MenuItem("Export Heightmap...", nullptr, false, m.terrain().heightmap != nullptr))
      openPathDialog(m, ui, UiState::Dialog::ExportHeightmap, "heightmap.png");
    if (ImGui::MenuItem("Export Screenshot...", "F12"))
      openPathDialog(m, ui, UiState::Dialog::ExportScreenshot, "orogen-screenshot.png");
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) confirmUnsaved(m, ui, [&req] { req.quit = true; });
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string u = m.history().undoDescription(), r = m.history().redoDescription();
    if (ImGui::MenuItem(u.empty() ? "Undo" : ("Undo " + u).c_str(), "Ctrl+Z", false, !u.empty())) doUndo(m);
    if (ImGui::MenuItem(r.empty() ? "Redo" : ("Redo " + r).c_str(), "Ctrl+Shift+Z", false, !r.empty())) doRedo(m);
    ImGui::Separator();
    if (ImGui::MenuItem("Duplicate node", nullptr, false, m.selectedNode() != nullptr))
      m.queue([&m] { (void)m.duplicateSelected(); });
    if (ImGui::MenuItem("Remove node", nullptr, false, m.selectedNode() != nullptr))
      m.queue([&m] { (void)m.removeSelected(); });
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Frame terrain", "F")) req.frameTerrain = true;
    bool vsync = m.settings().vsync;
    if (ImGui::MenuItem("Vsync", nullptr, &vsync)) {
      m.settings().vsync = vsync;
      req.vsyncChanged = true;
    }
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

// ---------------------------------------------------------------------------------------------- stack

void drawAddMenu(EditorModel& m) {
  if (ImGui::Button("Add")) ImGui::OpenPopup("add-node");
  if (ImGui::BeginPopup("add-node")) {
    for (NodeCategory cat : {NodeCategory::Generator, NodeCategory::Filter, NodeCategory::Combiner}) {
      bool any = false;
      for (const NodeType* t : NodeRegistry::instance().all()) any |= t->category() == cat;
      if (!any) continue;
      ImGui::TextDisabled("%s", std::string(categoryName(cat)).c_str());
      for (const NodeType* t : NodeRegistry::instance().all()) {
        if (t->category() != cat) continue;
        const std::string label = std::string(t->label()) + "##" + std::string(t->type());
        if (ImGui::MenuItem(label.c_str())) {
          const std::string type(t->type());
          m.queue([&m, type] { (void)m.addNode(type); });
        }
        helpTooltip(std::string(t->help()).c_str());
      }
    }
    ImGui::EndPopup();
  }
}

void drawStack(EditorModel& m, UiState& ui) {
  const Document& doc = m.document();
  drawAddMenu(m);
  ImGui::SameLine();
  const Node* sel = m.selectedNode();
  ImGui::BeginDisabled(!sel);
  if (ImGui::Button("Remove")) m.queue([&m] { (void)m.removeSelected(); });
  ImGui::SameLine();
  if (ImGui::Button("Duplicate")) m.queue([&m] { (void)m.duplicateSelected(); });
  ImGui::SameLine();
  if (ImGui::ArrowButton("##up", ImGuiDir_Up) && sel) m.queue(cmd::moveNode(sel->id, -1));
  helpTooltip("Move up");
  ImGui::SameLine();
  if (ImGui::ArrowButton("##down", ImGuiDir_Down) && sel) m.queue(cmd::moveNode(sel->id, +1));
  helpTooltip("Move down");
  ImGui::SameLine();
  if (ImGui::Button("Rename") && sel) {
    ui.renaming = sel->id;
    std::snprintf(ui.renameBuffer, sizeof ui.renameBuffer, "%s", sel->name.c_str());
  }
  ImGui::EndDisabled();

  const float rowH = ImGui::GetFrameHeightWithSpacing();
  const float listH = std::clamp(rowH * float(doc.nodes.size()) + 8.0f, rowH * 3.0f, rowH * 10.0f);
  ImGui::BeginChild("stack-list", ImVec2(0, listH), true);
  for (std::size_t i = 0; i < doc.nodes.size(); ++i) {
    const Node& n = doc.nodes[i];
    ImGui::PushID(n.id.c_str());
    bool enabled = n.enabled;
    if (ImGui::Checkbox("##on", &enabled)) m.queue(cmd::setEnabled(n.id, enabled));
    helpTooltip("Enabled");
    ImGui::SameLine();
    if (ui.renaming == n.id) {
      ImGui::SetNextItemWidth(-1);
      ImGui::SetKeyboardFocusHere();
      if (ImGui::InputText("##rename", ui.renameBuffer, sizeof ui.renameBuffer,
                           ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
        m.queue(cmd::renameNode(n.id, ui.renameBuffer));
        ui.renaming.clear();
      } else if (ImGui::IsItemDeactivated()) {
        ui.renaming.clear();
      }
    } else {
      const std::string label = nodeDisplay(n) + "  (" + std::string(n.typeName()) + ")";
      if (ImGui::Selectable(label.c_str(), m.selectedId() == n.id, ImGuiSelectableFlags_AllowDoubleClick)) {
        const std::string id = n.id;
        m.queue([&m, id] { m.select(id); });
        if (ImGui::IsMouseDoubleClicked(0)) {
          ui.renaming = n.id;
          std::snprintf(ui.renameBuffer, sizeof ui.renameBuffer, "%s", n.name.c_str());
        }
      }
      // Drag a row onto another to move the node there (one undoable move).
      if (ImGui::BeginDragDropSource()) {
        const int from = int(i);
        ImGui::SetDragDropPayload("OROGEN_NODE", &from, sizeof from);
        ImGui::Text("Move %s", nodeDisplay(n).c_str());
        ImGui::EndDragDropSource();
      }
      if (ImGui::BeginDragDropTarget()) {
        if (const ImGuiPayload* p = ImGui::AcceptDragDropPayload("OROGEN_NODE")) {
          int from = 0;
          std::memcpy(&from, p->Data, sizeof from);
          if (from != int(i) && from >= 0 && from < int(doc.nodes.size()))
            m.queue(cmd::moveNode(doc.nodes[std::size_t(from)].id, int(i) - from));
        }
        ImGui::EndDragDropTarget();
      }
      if (n.type && ImGui::GetDragDropPayload() == nullptr) helpTooltip((n.id + ": " + std::string(n.type->help())).c_str());
    }
    ImGui::PopID();
  }
  ImGui::EndChild();
}

// ---------------------------------------------------------------------------------------------- parameters

std::mt19937& rng() {
  static std::mt19937 r{std::random_device{}()};
  return r;
}

void trackSlider(UiState& ui, EditorModel& m) {
  if (ImGui::IsItemActive()) ui.sliderActive = true;
  if (ImGui::IsItemDeactivated()) m.queue([&m] { m.endInteraction(); });
}

void drawLinkCombo(EditorModel& m, const Node& node, const char* label, const std::string& current,
                   const char* emptyName, int which) {
  const Document& doc = m.document();
  const int self = doc.indexOf(node.id);
  const Node* cur = current.empty() ? nullptr : doc.findNode(current);
  const std::string preview = cur ? nodeDisplay(*cur) + " (" + cur->id + ")" : std::string(emptyName);
  if (ImGui::BeginCombo(label, preview.c_str())) {
    const auto choose = [&](const std::string& id) {
      NodeInputs in = node.inputs;
      (which == 0 ? in.input : which == 1 ? in.input2 : in.mask) = id;
      m.queue(cmd::setInputs(node.id, in));
    };
    if (ImGui::Selectable(emptyName, current.empty())) choose("");
    for (int i = 0; i < self; ++i) {
      const Node& o = doc.nodes[std::size_t(i)];
      const std::string l = nodeDisplay(o) + " (" + o.id + ")";
      if (ImGui::Selectable(l.c_str(), current == o.id)) choose(o.id);
    }
    ImGui::EndCombo();
  }
}

void drawParameters(EditorModel& m, UiState& ui) {
  const Node* node = m.selectedNode();
  if (!node) {
    ImGui::TextDisabled("Select a node in the stack.");
    return;
  }
  ImGui::Text("%s", nodeDisplay(*node).c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("(%s, id %s)", std::string(node->typeName()).c_str(), node->id.c_str());
  if (node->type) ImGui::TextWrapped("%s", std::string(node->type->help()).c_str());
  const ParamSet& ps = node->params;
  const auto schema = ps.schema();
  ImGui::PushItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x - 150.0f * ImGui::GetIO().FontGlobalScale));
  for (std::size_t i = 0; i < schema.size(); ++i) {
    const ParamSpec& spec = schema[i];
    const std::string key(spec.key), label(spec.label);
    const std::string tip = std::string(spec.help) + (spec.help.empty() ? "" : "\n") + spec.allowedRange() +
                            (spec.type == ParamType::Float || spec.type == ParamType::Int ? "\nCtrl+click to type" : "");
    const double value = ps.values()[i];
    ImGui::PushID(key.c_str());
    switch (spec.type) {
      case ParamType::Float: {
        double v = value;
        std::string fmt = "%.3f";
        if (!spec.unit.empty()) fmt += " " + std::string(spec.unit);
        if (ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &v, &spec.min, &spec.max, fmt.c_str(),
                                ImGuiSliderFlags_AlwaysClamp) && v != value)
          m.queue(cmd::setParam(node->id, key, v));
        trackSlider(ui, m);
        break;
      }
      case ParamType::Int: {
        if (spec.isSeed) {
          double v = value;
          const double step = 1.0;
          if (ImGui::InputScalar(label.c_str(), ImGuiDataType_Double, &v, &step, nullptr, "%.0f") && v != value)
            m.queue(cmd::setParam(node->id, key, std::clamp(std::round(v), spec.min, spec.max)));
          ImGui::SameLine();
          if (ImGui::SmallButton("Dice")) {
            std::uniform_int_distribution<long long> d((long long)spec.min, (long long)spec.max);
            m.queue(cmd::setParam(node->id, key, double(d(rng()))));
          }
          helpTooltip("Random seed");
        } else {
          int v = int(value);
          if (ImGui::SliderInt(label.c_str(), &v, int(spec.min), int(spec.max), "%d", ImGuiSliderFlags_AlwaysClamp) &&
              v != int(value))
            m.queue(cmd::setParam(node->id, key, double(v)));
          trackSlider(ui, m);
        }
        break;
      }
      case ParamType::Bool: {
        bool v = value != 0.0;
        if (ImGui::Checkbox(label.c_str(), &v)) m.queue(cmd::setParam(node->id, key, v ? 1.0 : 0.0));
        break;
      }
      case ParamType::Enum: {
        const int cur = int(value);
        const std::string prev = cur >= 0 && cur < int(spec.choices.size()) ? std::string(spec.choices[std::size_t(cur)]) : "?";
        if (ImGui::BeginCombo(label.c_str(), prev.c_str())) {
          for (std::size_t c = 0; c < spec.choices.size(); ++c)
            if (ImGui::Selectable(std::string(spec.choices[c]).c_str(), int(c) == cur))
              m.queue(cmd::setParam(node->id, key, double(c)));
          ImGui::EndCombo();
        }
        break;
      }
      case ParamType::Text: {
        std::string text = ps.texts()[i];
        ImGui::InputText(label.c_str(), &text);
        if (ImGui::IsItemDeactivatedAfterEdit()) m.queue(cmd::setText(node->id, key, text));
        break;
      }
    }
    helpTooltip(tip.c_str());
    if (spec.type != ParamType::Text && value != spec.defaultValue) {
      ImGui::SameLine();
      if (ImGui::SmallButton("R")) m.queue(cmd::resetParam(node->id, key));
      helpTooltip("Reset to the default");
    }
    ImGui::PopID();
  }
  ImGui::PopItemWidth();

  if (ImGui::TreeNode("Inputs")) {
    const bool combiner = node->type && node->type->category() == NodeCategory::Combiner;
    drawLinkCombo(m, *node, "Input", node->inputs.input, "(node above)", 0);
    if (combiner) drawLinkCombo(m, *node, "Input 2", node->inputs.input2, "(none)", 1);
    drawLinkCombo(m, *node, "Mask", node->inputs.mask, "(none)", 2);
    ImGui::TreePop();
  }
}

// ---------------------------------------------------------------------------------------------- terrain

void drawTerrain(EditorModel& m, UiState& ui) {
  const TerrainSettings& t = m.document().terrain;
  TerrainSettings next = t;
  char sizeLabel[64];
  std::snprintf(sizeLabel, sizeof sizeLabel, "%d x %d", t.width, t.height);
  if (ImGui::BeginCombo("Resolution", sizeLabel)) {
    for (int s : {129, 257, 513, 1025, 2049, 4097}) {
      const std::string l = std::to_string(s) + " x " + std::to_string(s);
      if (ImGui::Selectable(l.c_str(), t.width == s && t.height == s)) next.width = next.height = s;
    }
    ImGui::Separator();
    for (const EnginePreset& p : enginePresets()) {
      const std::string l = std::string(p.name) + "  (" + std::to_string(p.size) + ")";
      if (ImGui::Selectable(l.c_str(), t.width == p.size && t.height == p.size)) next.width = next.height = p.size;
    }
    ImGui::EndCombo();
  }
  int wh[2] = {t.width, t.height};
  if (ImGui::InputInt2("Width x height", wh, ImGuiInputTextFlags_EnterReturnsTrue)) {
    next.width = std::clamp(wh[0], kMinSize, kMaxSize);
    next.height = std::clamp(wh[1], kMinSize, kMaxSize);
  }
  const std::string warning = engineSizeWarning({t.width, t.height});
  if (!warning.empty()) ImGui::TextDisabled("%s", warning.c_str());
  double km = t.sizeMetres / 1000.0;
  const double kmMin = 0.01, kmMax = 1000.0;
  if (ImGui::DragScalar("World size", ImGuiDataType_Double, &km, 0.05f, &kmMin, &kmMax, "%.2f km",
                        ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic))
    next.sizeMetres = km * 1000.0;
  trackSlider(ui, m);
  double mh = t.maxHeightMetres;
  const double mhMin = 1.0, mhMax = 20000.0;
  if (ImGui::DragScalar("Max height", ImGuiDataType_Double, &mh, 5.0f, &mhMin, &mhMax, "%.0f m",
                        ImGuiSliderFlags_AlwaysClamp))
    next.maxHeightMetres = mh;
  trackSlider(ui, m);
  int seed = int(t.seed);
  if (ImGui::InputInt("Global seed", &seed)) next.seed = std::uint32_t(std::max(seed, 0));
  ImGui::SameLine();
  if (ImGui::SmallButton("Dice##global")) next.seed = std::uniform_int_distribution<std::uint32_t>(0, 1u << 30)(rng());
  if (!(next == t)) m.queue(cmd::setTerrain(next, "settings"));

  const TerrainResult& r = m.terrain();
  const double mpp = t.sizeMetres / double(std::max(t.width - 1, 1));
  ImGui::Text("%.2f m per pixel", mpp);
  if (r.heightmap)
    ImGui::Text("Highest peak %.0f m, lowest %.0f m", double(r.stats.max) * t.maxHeightMetres,
                double(r.stats.min) * t.maxHeightMetres);
}

// ---------------------------------------------------------------------------------------------- view

void drawView(EditorModel& m, UiState& ui) {
  (void)ui;
  ViewSettings v = m.view();
  int shading = int(v.shading);
  const char* names[] = {"Slope", "Height", "Normals", "Flat"};
  ImGui::Combo("Shading", &shading, names, 4);
  v.shading = ShadingMode(shading);
  ImGui::Checkbox("Wireframe", &v.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("Smooth normals", &v.smoothNormals);
  ImGui::SliderFloat("Exaggeration", &v.exaggeration, 0.1f, 5.0f, "%.2fx", ImGuiSliderFlags_AlwaysClamp);
  ImGui::SliderFloat("Sun azimuth", &v.sunAzimuthDegrees, 0.0f, 360.0f, "%.0f deg");
  ImGui::SliderFloat("Sun elevation", &v.sunElevationDegrees, 1.0f, 90.0f, "%.0f deg");
  ImGui::SliderFloat("Ambient", &v.ambient, 0.0f, 1.0f);
  ImGui::SliderFloat("Fog", &v.fogDensity, 0.0f, 1.0f);
  if (ImGui::TreeNode("Palette and thresholds")) {
    ImGui::ColorEdit3("Rock", v.palette.rock.data());
    ImGui::ColorEdit3("Grass", v.palette.grass.data());
    ImGui::ColorEdit3("Dirt", v.palette.dirt.data());
    ImGui::ColorEdit3("Sand", v.palette.sand.data());
    ImGui::ColorEdit3("Snow", v.palette.snow.data());
    ImGui::ColorEdit3("Background", v.palette.background.data());
    ImGui::SliderFloat("Rock slope", &v.thresholds.rockSlopeDegrees, 0.0f, 90.0f, "%.0f deg");
    ImGui::SliderFloat("Slope blend", &v.thresholds.slopeBlendDegrees, 0.0f, 45.0f, "%.0f deg");
    ImGui::SliderFloat("Sand height", &v.thresholds.sandHeight, 0.0f, 1.0f);
    ImGui::SliderFloat("Snow height", &v.thresholds.snowHeight, 0.0f, 1.5f);
    ImGui::SliderFloat("Height blend", &v.thresholds.heightBlend, 0.0f, 0.5f);
    ImGui::TreePop();
  }
  if (ImGui::Button("Reset camera")) v.camera = OrbitCamera{};
  ImGui::SameLine();
  if (ImGui::Button("Reset view")) v = ViewSettings{};
  if (!(v == m.view())) m.queue([&m, v] { m.setView(v, true); });
}

// ---------------------------------------------------------------------------------------------- info

void drawHeightPreview(const TerrainResult& r, float side) {
  static std::uint64_t cachedSerial = 0;
  static std::vector<ImU32> colours;
  constexpr int N = 64;
  if (!r.heightmap) return;
  if (cachedSerial != r.serial) {
    cachedSerial = r.serial;
    colours.assign(N * N, 0);
    const Heightmap& h = *r.heightmap;
    const float lo = r.stats.min, span = std::max(r.stats.max - r.stats.min, 1e-6f);
    for (int y = 0; y < N; ++y)
      for (int x = 0; x < N; ++x) {
        const float v = h.sampleBilinear(double(x) * (h.width() - 1) / (N - 1), double(y) * (h.height() - 1) / (N - 1));
        const int g = std::clamp(int((v - lo) / span * 255.0f), 0, 255);
        colours[std::size_t(y * N + x)] = IM_COL32(g, g, g, 255);
      }
  }
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float c = side / N;
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x)
      dl->AddRectFilled(ImVec2(p.x + x * c, p.y + y * c), ImVec2(p.x + (x + 1) * c + 0.5f, p.y + (y + 1) * c + 0.5f),
                        colours[std::size_t(y * N + x)]);
  ImGui::Dummy(ImVec2(side, side));
  helpTooltip("Heightmap (north up), black = lowest, white = highest");
}

void drawInfo(EditorModel& m, UiState& ui, const Viewport3D& vp) {
  const TerrainResult& r = m.terrain();
  const double H = m.document().terrain.maxHeightMetres;
  ImGui::Text("Edit to screen: %.0f ms", m.lastLatencyMilliseconds());
  ImGui::Text("Evaluation: %.1f ms (%s, %dx%d)", r.evalMilliseconds,
              r.quality == EvalQuality::Preview ? "preview" : "full", r.heightmap ? r.heightmap->width() : 0,
              r.heightmap ? r.heightmap->height() : 0);
  if (ImGui::TreeNode("Per node")) {
    for (const NodeTiming& t : r.timings)
      ImGui::Text("%-20s %7.1f ms%s", t.nodeId.c_str(), t.milliseconds, t.cached ? " (cached)" : "");
    ImGui::TreePop();
  }
  const ViewportStats& s = vp.stats();
  ImGui::Text("Mesh %.1f ms, upload %.1f ms", s.meshMs, s.uploadMs);
  ImGui::Text("Triangles: %zu (quick view %zu)", s.fineTriangles, s.coarseTriangles);
  ImGui::Text("3D picture: %.0f ms over %d frames", s.lastPictureMs, s.lastPictureFrames);
  ImGui::Text("Frame %.1f ms (UI %.1f ms, GPU wait %.1f ms)", ui.frameMs, ui.cpuFrameMs, ui.gpuWaitMs);
  if (r.heightmap) {
    ImGui::Text("Height min %.0f m, max %.0f m, mean %.0f m", double(r.stats.min) * H, double(r.stats.max) * H,
                r.stats.mean * H);
    float hist[HeightStats::kBins];
    for (int i = 0; i < HeightStats::kBins; ++i) hist[i] = float(r.stats.histogram[std::size_t(i)]);
    ImGui::PlotHistogram("##hist", hist, HeightStats::kBins, 0, "height histogram", 0.0f, FLT_MAX,
                         ImVec2(ImGui::GetContentRegionAvail().x, 60));
    drawHeightPreview(r, std::min(ImGui::GetContentRegionAvail().x, 160.0f));
  }
}

// ---------------------------------------------------------------------------------------------- modals

void drawModals(EditorModel& m, UiState& ui, UiRequests& req) {
  if (ui.openConfirmPopup) {
    ImGui::OpenPopup("Unsaved changes");
    ui.openConfirmPopup = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", m.projectPath().empty() ? "The terrain" : m.projectPath().filename().c_str());
    if (ImGui::Button("Save")) {
      ImGui::CloseCurrentPopup();
      if (m.projectPath().empty()) {
        openPathDialog(m, ui, UiState::Dialog::SaveAs, "terrain.xml");  // the action is dropped: save first
        ui.afterConfirm = nullptr;
      } else {
        m.queue([&m, &ui] {
          if (auto st = m.save(); !st) {
            showError(ui, "Save failed", st.error().describe());
            ui.afterConfirm = nullptr;
          } else if (ui.afterConfirm) {
            auto a = std::move(ui.afterConfirm);
            ui.afterConfirm = nullptr;
            a();
          }
        });
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard changes")) {
      ImGui::CloseCurrentPopup();
      if (ui.afterConfirm) {
        auto a = std::move(ui.afterConfirm);
        ui.afterConfirm = nullptr;
        m.queue(std::move(a));
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      ImGui::CloseCurrentPopup();
      ui.afterConfirm = nullptr;
    }
    ImGui::EndPopup();
  }

  if (ui.openDialogPopup) {
    ImGui::OpenPopup("File");
    ui.openDialogPopup = false;
  }
  if (ImGui::BeginPopupModal("File", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const char* what = ui.dialog == UiState::Dialog::Open             ? "Open project"
                       : ui.dialog == UiState::Dialog::SaveAs         ? "Save project as"
                       : ui.dialog == UiState::Dialog::ExportHeightmap ? "Export heightmap (.png .tif .exr .r16 .raw .asc .obj .glb)"
                                                                       : "Export screenshot (.png)";
    ImGui::Text("%s", what);
    ImGui::SetNextItemWidth(560);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("##path", &ui.pathBuffer, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ui.dialog == UiState::Dialog::ExportHeightmap) {
      ImGui::RadioButton("16-bit", &ui.exportBits, 16);
      ImGui::SameLine();
      ImGui::RadioButton("8-bit", &ui.exportBits, 8);
      ImGui::SameLine();
      ImGui::RadioButton("32-bit float (TIFF)", &ui.exportBits, 32);
      ImGui::TextDisabled("A JSON sidecar (PATH.json) with the scale is written next to it.");
    }
    if (ui.dialog == UiState::Dialog::ExportScreenshot) {
      ImGui::RadioButton("Whole window (UI included)", &ui.shotMode, 0);
      ImGui::SameLine();
      ImGui::RadioButton("3D view at", &ui.shotMode, 1);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(160);
      ImGui::InputInt2("pixels", ui.shotSize);
      ui.shotSize[0] = std::clamp(ui.shotSize[0], 16, 8192);
      ui.shotSize[1] = std::clamp(ui.shotSize[1], 16, 8192);
    }
    if (ImGui::Button("OK") || enter) {
      ImGui::CloseCurrentPopup();
      const std::string path = ui.pathBuffer;
      const UiState::Dialog d = ui.dialog;
      ui.dialog = UiState::Dialog::None;
      if (d == UiState::Dialog::ExportScreenshot) {
        req.screenshot = true;
        req.screenshotPath = path;
        req.shotWidth = ui.shotMode == 1 ? ui.shotSize[0] : 0;
        req.shotHeight = ui.shotMode == 1 ? ui.shotSize[1] : 0;
        m.settings().lastFolder = std::filesystem::path(path).parent_path().string();
      } else {
        m.queue([&m, &ui, path, d] {
          if (d == UiState::Dialog::Open) {
            if (auto st = m.open(path); !st) showError(ui, "Could not open the project", st.error().describe());
          } else if (d == UiState::Dialog::SaveAs) {
            if (auto st = m.saveAs(path); !st) {
              showError(ui, "Save failed", st.error().describe());
            } else if (ui.afterConfirm) {
              auto a = std::move(ui.afterConfirm);
              ui.afterConfirm = nullptr;
              a();
            }
          } else if (d == UiState::Dialog::ExportHeightmap) {
            const auto map = m.terrain().heightmap;
            if (!map) return;
            io::HeightExportOptions o;
            o.bits = ui.exportBits;
            auto r = io::exportHeightmap(*map, path, o);
            if (!r) {
              showError(ui, "Export failed", r.error().describe());
            } else {
              m.settings().lastFolder = std::filesystem::path(path).parent_path().string();
              m.setStatus("Exported " + path + (r->sidecar.empty() ? "" : " (+ " + r->sidecar.filename().string() + ")"));
            }
          }
        });
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      ImGui::CloseCurrentPopup();
      ui.dialog = UiState::Dialog::None;
    }
    ImGui::EndPopup();
  }

  if (ui.openErrorPopup) {
    ImGui::OpenPopup("Error");
    ui.openErrorPopup = false;
  }
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s", ui.errorTitle.c_str());
    ImGui::PushTextWrapPos(600);
    ImGui::TextWrapped("%s", ui.errorText.c_str());
    ImGui::PopTextWrapPos();
    ImGui::TextDisabled("The current terrain was kept.");
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  if (ui.openRecoveryPopup) {
    ImGui::OpenPopup("Restore unsaved work?");
    ui.openRecoveryPopup = false;
  }
  if (ImGui::BeginPopupModal("Restore unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Orogen did not exit cleanly last time. Restore the unsaved terrain it autosaved?");
    if (ImGui::Button("Restore")) {
      ImGui::CloseCurrentPopup();
      m.queue([&m, &ui] {
        if (auto st = m.restoreRecovery(); !st) showError(ui, "Could not restore", st.error().describe());
      });
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      ImGui::CloseCurrentPopup();
      m.queue([&m] { m.discardRecovery(); });
    }
    ImGui::EndPopup();
  }
}

void drawStatusBar(EditorModel& m, const ImVec2& pos, const ImVec2& size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoFocusOnAppearing);
  const EvalStatus es = m.evalStatus();
  if (es.busy && es.runningMilliseconds > 150.0) {
    ImGui::ProgressBar(es.progress, ImVec2(160, 0), "Generating...");
  } else if (es.busy) {
    ImGui::Text("Generating%s", es.quality == EvalQuality::Preview ? " preview" : "");
  } else {
    ImGui::Text(m.terrainUpToDate() ? "Ready" : (m.terrain().quality == EvalQuality::Preview ? "Preview" : "Ready"));
  }
  ImGui::SameLine(190);
  ImGui::Text("eval %.0f ms | edit to screen %.0f ms", m.terrain().evalMilliseconds, m.lastLatencyMilliseconds());
  ImGui::SameLine();
  ImGui::Text("| %s", m.dirty() ? "unsaved changes *" : "saved");
  if (!m.statusMessage().empty()) {
    ImGui::SameLine();
    if (m.statusIsError())
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "| %s", m.statusMessage().c_str());
    else
      ImGui::Text("| %s", m.statusMessage().c_str());
  }
  ImGui::End();
}

void handleShortcuts(EditorModel& m, UiState& ui, UiRequests& req, const std::function<Document()>& makeDefault) {
  ImGuiIO& io = ImGui::GetIO();
  const bool anyPopup = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  if (anyPopup) return;
  if (ImGui::IsKeyPressed(key::kF12, false)) {
    req.screenshot = true;
    req.screenshotPath.clear();
    req.shotWidth = req.shotHeight = 0;
  }
  if (io.WantTextInput) return;
  if (io.KeyCtrl) {
    if (ImGui::IsKeyPressed(key::kZ) && !io.KeyShift) doUndo(m);
    if ((ImGui::IsKeyPressed(key::kZ) && io.KeyShift) || ImGui::IsKeyPressed(key::kY)) doRedo(m);
    if (ImGui::IsKeyPressed(key::kS, false)) {
      if (io.KeyShift)
        openPathDialog(m, ui, UiState::Dialog::SaveAs, m.projectPath().empty() ? "terrain.xml" : m.projectPath().filename().string());
      else
        requestSave(m, ui);
    }
    if (ImGui::IsKeyPressed(key::kN, false)) requestNew(m, ui, makeDefault);
    if (ImGui::IsKeyPressed(key::kO, false))
      confirmUnsaved(m, ui, [&m, &ui] { openPathDialog(m, ui, UiState::Dialog::Open, ""); });
    if (ImGui::IsKeyPressed(key::kQ, false)) confirmUnsaved(m, ui, [&req] { req.quit = true; });
  } else if (ImGui::IsKeyPressed(key::kF, false) && !io.WantCaptureKeyboard) {
    req.frameTerrain = true;
  }
}

}  // namespace

void confirmUnsaved(EditorModel& model, UiState& ui, std::function<void()> action) {
  if (!model.dirty()) {
    model.queue(std::move(action));
    return;
  }
  ui.afterConfirm = std::move(action);
  ui.openConfirmPopup = true;
}

void drawEditor(EditorModel& m, UiState& ui, UiRequests& req, const Viewport3D& vp,
                const std::function<Document()>& makeDefault) {
  ui.sliderActive = false;
  handleShortcuts(m, ui, req, makeDefault);
  drawMenuBar(m, ui, req, makeDefault);

  const ImGuiViewport* mv = ImGui::GetMainViewport();
  const float statusH = ImGui::GetFrameHeight() + ImGui::GetStyle().WindowPadding.y * 2.0f;
  const ImVec2 work = mv->WorkPos, size = mv->WorkSize;
  const float sideW = std::min(ui.sidebarWidth * ImGui::GetIO().FontGlobalScale, size.x * 0.5f);
  ImGui::SetNextWindowPos(work);
  ImGui::SetNextWindowSize(ImVec2(sideW, size.y - statusH));
  ImGui::Begin("Sidebar", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoCollapse);
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);
  if (ImGui::CollapsingHeader("Stack", ImGuiTreeNodeFlags_DefaultOpen)) drawStack(m, ui);
  if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) drawParameters(m, ui);
  if (ImGui::CollapsingHeader("Terrain", ImGuiTreeNodeFlags_DefaultOpen)) drawTerrain(m, ui);
  if (ImGui::CollapsingHeader("View")) drawView(m, ui);
  if (ImGui::CollapsingHeader("Info", ImGuiTreeNodeFlags_DefaultOpen)) drawInfo(m, ui, vp);
  ImGui::PopItemWidth();
  // Drag the sidebar's right edge to resize it.
  ui.sidebarWidth = std::clamp(ImGui::GetWindowWidth() / ImGui::GetIO().FontGlobalScale, 260.0f, 900.0f);
  ImGui::End();

  // The viewport: a transparent window; the 3D picture is blitted underneath the UI (window_renderer.hpp).
  const ImVec2 vpPos(work.x + sideW, work.y), vpSize(size.x - sideW, size.y - statusH);
  ImGui::SetNextWindowPos(vpPos);
  ImGui::SetNextWindowSize(vpSize);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##viewport", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::InvisibleButton("##view3d", ImVec2(std::max(vpSize.x, 1.0f), std::max(vpSize.y, 1.0f)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  ui.viewportActive = ImGui::IsItemActive();
  ui.viewportHovered = ImGui::IsItemHovered() || ui.viewportActive;
  if (!vp.hasTerrain()) {
    ImGui::SetCursorPos(ImVec2(20, 20));
    ImGui::TextDisabled("Generating terrain...");
  }
  ImGui::End();
  ImGui::PopStyleVar();
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  ui.viewX = vpPos.x * scale.x;
  ui.viewY = vpPos.y * scale.y;
  ui.viewW = vpSize.x * scale.x;
  ui.viewH = vpSize.y * scale.y;

  drawStatusBar(m, ImVec2(work.x, work.y + size.y - statusH), ImVec2(size.x, statusH));
  drawModals(m, ui, req);

  // A slider drag: previews while held, one undo step and a full-resolution result on release.
  m.setInteracting(ui.sliderActive);
  ui.wasSliderActive = ui.sliderActive;
}

}  // namespace orogen::ui
