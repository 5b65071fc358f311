// The editor loop (EditorSession::run). Per frame, each a named step:
//   1. waitForWork: wait for input (idle: glfwWaitEvents, nothing is drawn while nothing changes) or poll
//      while a 3D picture is being refined / an evaluation or export runs;
//   2. pollTerrain: pick up a finished heightmap from the worker (EvalScheduler) and upload it;
//   3. buildUi: the ImGui frame (panels queue commands), the camera;
//   4. applyRequests: the queued commands (after the UI pass: the UI never mutates the document while
//      drawing), quit, vsync; runScriptedEdits: the --drag / --edit test actions;
//   5. drawFrame: this frame's share of the 3D picture + the UI, present, screenshots; recordMetrics; autosave.
#include "ui/editor_app.hpp"

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>

#include <glm/glm.hpp>

#include "io/export.hpp"
#include "io/presets.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/headless.hpp"
#include "render/vk_check.hpp"
#include "ui/comparison.hpp"
#include "ui/edit_commands.hpp"
#include "ui/editor_model.hpp"
#include "ui/panels.hpp"
#include "ui/brush_editor.hpp"
#include "ui/path_editor.hpp"
#include "ui/platform.hpp"
#include "ui/project_codec.hpp"
#include "ui/stamp_editor.hpp"
#include "ui/viewport.hpp"
#include "ui/window_renderer.hpp"

namespace orogen::ui {

namespace {

using Clock = std::chrono::steady_clock;
double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

Document fallbackDocument() {
  Document d;
  d.terrain.width = d.terrain.height = 1025;
  if (!d.addNode("fbm").ok()) (void)d.addNode("constant");
  return d;
}

ProjectData defaultProject(const std::string& preset) {
  auto p = io::loadPreset(preset.empty() ? io::kDefaultPreset : std::string_view(preset));
  if (!p) return {fallbackDocument(), std::nullopt};
  return {std::move(p->document), p->view};
}

// Orbit / pan / zoom / pick on the 3D view, from ImGui's mouse state.
struct CameraController {
  // The camera is being dragged: a button held over the view has moved it since the press (a click that does
  // not move, e.g. one adding a path point, keeps the full-quality picture).
  bool dragging = false;
  bool held = false;

  // Returns the new view when the camera moved.
  // mouseTaken: the path editor holds the mouse (no orbit or pan); pathMode: a path is being edited (a
  // double-click adds points there, it does not move the orbit target).
  std::optional<ViewSettings> update(const ViewSettings& current, const UiState& ui, const Viewport3D& vp,
                                     bool frameRequested, bool mouseTaken, bool pathMode) {
    ImGuiIO& io = ImGui::GetIO();
    const float aspect = ui.viewW / std::max(ui.viewH, 1.0f);
    ViewSettings v = current;
    bool changed = false;
    const auto resolve = [&] {
      if (v.camera.distance <= 0.0f) v.camera = vp.resolvedCamera(v, aspect);
    };
    if (frameRequested) {
      v.camera.distance = 0.0f;  // refit
      changed = true;
    }
    const bool wasHeld = held;
    held = ui.viewportActive && !mouseTaken && (io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2]);
    const ImVec2 d = io.MouseDelta;
    const bool moves = held && (d.x != 0.0f || d.y != 0.0f) && vp.hasTerrain();
    dragging = held && (moves || (wasHeld && dragging));
    if (moves) {
      resolve();
      if (io.MouseDown[0] && !io.KeyShift) {
        v.camera.yawDegrees = std::fmod(v.camera.yawDegrees - d.x * 0.3f, 360.0f);
        v.camera.pitchDegrees = std::clamp(v.camera.pitchDegrees + d.y * 0.3f, 2.0f, 89.0f);
      } else {
        const glm::vec3 toEye = render::orbitDirection(v.camera.yawDegrees, v.camera.pitchDegrees);
        const glm::vec3 right = glm::normalize(glm::cross(-toEye, glm::vec3(0, 1, 0)));
        const glm::vec3 up = glm::cross(right, -toEye);
        const float k = 2.0f * v.camera.distance * std::tan(glm::radians(v.camera.fovYDegrees) * 0.5f) /
                        std::max(ui.viewH / io.DisplayFramebufferScale.y, 1.0f);
        const glm::vec3 t = glm::vec3(v.camera.targetX, v.camera.targetY, v.camera.targetZ) - right * d.x * k +
                            up * d.y * k;
        v.camera.targetX = t.x;
        v.camera.targetY = t.y;
        v.camera.targetZ = t.z;
      }
      changed = true;
    }
    const ImVec2 mouse = io.MousePos;
    const ImVec2 fs = io.DisplayFramebufferScale;
    const float u = (mouse.x * fs.x - ui.viewX) / std::max(ui.viewW, 1.0f);
    const float w = (mouse.y * fs.y - ui.viewY) / std::max(ui.viewH, 1.0f);
    if (ui.viewportHovered && io.MouseWheel != 0.0f && vp.hasTerrain()) {
      resolve();
      const float f = std::pow(0.85f, io.MouseWheel);
      if (auto hit = vp.pick(v, aspect, u, w)) {  // zoom toward the point under the cursor
        const glm::vec3 t = *hit + (glm::vec3(v.camera.targetX, v.camera.targetY, v.camera.targetZ) - *hit) * f;
        v.camera.targetX = t.x;
        v.camera.targetY = t.y;
        v.camera.targetZ = t.z;
      }
      v.camera.distance = std::max(v.camera.distance * f, 1.0f);
      changed = true;
    }
    if (ui.viewportHovered && !pathMode && ImGui::IsMouseDoubleClicked(0) && vp.hasTerrain()) {
      resolve();
      if (auto hit = vp.pick(v, aspect, u, w)) {
        v.camera.targetX = hit->x;
        v.camera.targetY = hit->y;
        v.camera.targetZ = hit->z;
        changed = true;
      }
    }
    if (!changed || v == current) return std::nullopt;
    return v;
  }
};

std::string defaultScreenshotPath(const EditorModel& m) {
  const std::filesystem::path dir = m.settings().lastFolder.empty() ? std::filesystem::current_path()
                                                                    : std::filesystem::path(m.settings().lastFolder);
  for (int i = 1;; ++i) {
    std::filesystem::path p = dir / ("orogen-screenshot-" + std::to_string(i) + ".png");
    if (!std::filesystem::exists(p)) return p.string();
  }
}

// --drag NODE.KEY=FROM:TO:FRAMES, parsed.
struct DragScript {
  std::string node, key;
  double from = 0, to = 0;
  int frames = 1;
};

Result<DragScript> parseDrag(const std::string& text) {
  const auto bad = [&] { return Error::usage("--drag " + text + ": expected NODE.KEY=FROM:TO:FRAMES"); };
  auto a = parseAssignment(text);
  if (!a) return bad();
  DragScript d;
  d.node = a->node;
  d.key = a->key;
  int n = 0;
  const std::string value(a->value);
  if (std::sscanf(value.c_str(), "%lf:%lf:%d%n", &d.from, &d.to, &d.frames, &n) != 3 || n != int(value.size()) ||
      d.frames < 1)
    return bad();
  return d;
}

// The numbers a scripted run (--frames) prints at the end.
struct ScriptMetrics {
  double dragMaxMs = 0, dragSumMs = 0;
  int dragFrames = 0, previewsShown = 0;
  double previewMaxMs = 0.0, previewSumMs = 0.0;  // from the edit a preview shows to its upload
  double maxFrameMsBusy = 0.0, sumFrameMsBusy = 0.0, maxFrameWorkMsBusy = 0.0;
  int busyFrames = 0;
  double maxCpuMs = 0.0;
  std::vector<double> latencies;
  double fineLatency = 0.0;   // ... until the full-resolution picture is on screen
  double exactLatency = 0.0;  // ... until it is drawn with a mesh built for the new heights
  double exportMaxMs = 0.0;
  int exportFrames = 0;  // frames drawn while an export ran
};

// One editor session: the window, the Vulkan context, the model and the per-frame steps of the loop.
class EditorSession {
 public:
  // `makeDefault` builds the document File > New starts from.
  EditorSession(const EditorLaunch& launch, EditorModel& model, Window& window, render::Context& ctx,
                std::function<Document()> makeDefault)
      : launch_(launch), scripted_(launch.frames > 0), model_(model), window_(window), ctx_(ctx),
        makeDefault_(std::move(makeDefault)), wr_(ctx, window, model.settings().vsync), vp_(ctx) {
    vp_.setColorFormat(wr_.colorFormat());
    ui_.graph.visible = model_.settings().layout.graphVisible;  // editor.ini's layout (drawEditor keeps it)
    ui_.brush = model_.settings().brush;  // editor.ini's brush (buildUi() keeps it there)
    model_.setWakeCallback([] { Window::postEmptyEvent(); });
    vp_.setWakeCallback([] { Window::postEmptyEvent(); });  // vp_ (and its jobs) end before the window
  }
  ~EditorSession() {
    // A clean exit removes the recovery file and saves the settings; after a device error (an exception out
    // of run()) the autosave of unsaved work stays for the next start to offer.
    if (cleanExit_)
      model_.shutdown();
    else
      model_.scheduler().cancelAll();
    model_.waitForExport();
    model_.setWakeCallback({});  // no glfwPostEmptyEvent after the window is gone
    model_.scheduler().waitIdle();
    (void)vkDeviceWaitIdle(ctx_.device());  // a destructor must not throw, whatever the device says
  }

  UiState& ui() { return ui_; }

  // --show NODE[:PORT] (NODE: an id or a unique name), checked as the Parameters panel's Show offers it.
  Status showFromLaunch() {
    auto ref = model_.document().findOutput(launch_.show);
    if (!ref) return std::move(ref).error();
    model_.showOutput(*ref);
    return {};
  }

  // Runs frames until the user quits or the script ends; returns the exit code.
  int run() {
    if (!launch_.drag.empty()) {
      auto d = parseDrag(launch_.drag);
      if (!d) {
        std::cerr << "error: " << d.error().describe() << "\n";
        return 2;
      }
      drag_ = *d;
    }
    if (!launch_.show.empty()) {
      if (auto st = showFromLaunch(); !st) {
        std::cerr << "error: --show " << launch_.show << ": " << st.error().describe() << "\n";
        return 2;
      }
    }
    scriptStart_ = lastFrame_ = Clock::now();
    while (true) {
      waitForWork();
      const auto frameStart = frameStart_ = Clock::now();
      if (window_.shouldClose()) {
        if (model_.dirty() && !scripted_) {
          window_.setShouldClose(false);
          confirmUnsaved(model_, ui_, [this] { req_.quit = true; });
        } else {
          break;
        }
      }
      int fbw = 0, fbh = 0;
      window_.framebufferSize(fbw, fbh);
      if ((fbw == 0 || fbh == 0) && !scripted_) {
        window_.waitEvents(-1.0);  // minimised: sleep until something happens
        continue;
      }
      pollTerrain();
      pollComparison();
      buildUi();
      if (!applyRequests()) break;
      const bool draggedThisFrame = runScriptedEdits();
      if (scripted_) runScriptedExport();
      if (exitCode_ != 0) break;
      pollTerrain();
      pollComparison();
      const bool last = scripted_ && framesDone_ + 1 >= launch_.frames && settled() && !window_.testInputPending();
      renderOffscreenShot();
      const auto cpuEnd = Clock::now();
      drawFrame(last);
      brush_.presented(Clock::now());
      if (brush_.stats().strokes) ui_.brushReport = brush_.report();
      recordMetrics(frameStart, cpuEnd, draggedThisFrame);
      (void)model_.autosave();
      if (scripted_ && scriptedStep(last)) break;
    }
    if (scripted_) printScriptReport();
    rememberWindowSize();
    cleanExit_ = true;
    return exitCode_;
  }

 private:
  // 1. Wait for input (idle: nothing is drawn while nothing changes) or poll while work is in progress.
  void waitForWork() {
    const EvalStatus es = model_.evalStatus();
    busyAtFrameStart_ = es.busy;
    // Scripted runs poll too, except while the worker evaluates (as an interactive session would wait).
    // A viewport waiting on its helper thread has nothing to draw: sleep until that thread wakes us (on a CPU
    // renderer drawing idle frames would take the CPU from it).
    const bool viewsBusy = (vp_.busy() && !vp_.waitingOnJob()) || (vpB_ && vpB_->busy() && !vpB_->waitingOnJob());
    const bool viewWaits = !viewsBusy && (vp_.waitingOnJob() || (vpB_ && vpB_->waitingOnJob()));
    // A scripted drag's frames stand in for the pointer's motion events, which wake an interactive editor
    // many times a second however busy the worker is: they never wait for the worker.
    const bool animating = (scripted_ && (!es.busy || dragFrame_ >= 0) && !viewWaits) || viewsBusy ||
                           presentPending_ != 0 || redraw_ || ui_.compare->loading();
    if (animating)
      window_.waitEvents(0.0);
    else if (viewWaits || ui_.compare->loading())
      window_.waitEvents(0.1);
    else if (es.busy || model_.exportState().busy)  // workers wake us when done; redraw only for progress bars
      window_.waitEvents(es.runningMilliseconds > 150.0 || model_.exportState().busy ? 0.1 : 0.2);
    else
      window_.waitEvents(model_.dirty() ? 2.5 : -1.0);  // idle; wake up for the autosave when needed
    redraw_ = false;
    // A slider held while its previews evaluate: the pointer's events would wake the UI as often as they come,
    // each frame taking the CPU that the preview needs. Pace those frames at kBusyDragFrameMs (40 fps).
    if (model_.interacting() && model_.evalStatus().busy) {  // read again: the worker may have woken us with a result
      const double since = msBetween(frameStart_, Clock::now());
      if (since < kBusyDragFrameMs)
        std::this_thread::sleep_for(std::chrono::microseconds(std::int64_t((kBusyDragFrameMs - since) * 1000.0)));
    }
  }
  static constexpr double kBusyDragFrameMs = 25.0;

  // 2. A finished heightmap from the worker goes to the viewport (and a changed document to the worker).
  void pollTerrain() {
    const bool changed = model_.update();
    if (ui_.compare->active()) return;  // the comparison's terrains are on screen (pollComparison)
    if ((!changed && !reupload_) || !model_.terrain().shown || model_.terrain().serial == uploadedSerial_) return;
    reupload_ = false;
    const auto t0 = Clock::now();
    const bool preview = model_.terrain().quality == EvalQuality::Preview;
    std::shared_ptr<const Viewport3D::Materials> materials;
    if (!model_.terrain().materials.empty() && model_.terrain().shownOutput.node.empty()) {
      auto m = std::make_shared<Viewport3D::Materials>();
      m->layers = model_.terrain().materials;
      m->masks = model_.terrain().materialMasks;
      m->terrain = model_.terrain().terrainSettings;
      materials = std::move(m);
    }
    vp_.setTerrain(model_.terrain().shown, model_.terrain().water, preview, model_.view().exaggeration, materials);
    uploadedSerial_ = model_.terrain().serial;
    shownSerial_ = model_.terrain().serial;
    shownVersion_ = vp_.terrainVersion();
    if (preview) {
      ++metrics_.previewsShown;
      const double age = msBetween(model_.terrain().requested, t0);  // the edit it shows, to its upload
      metrics_.previewMaxMs = std::max(metrics_.previewMaxMs, age);
      metrics_.previewSumMs += age;
    }
    finePendingVersion_ = exactPendingVersion_ = preview ? 0 : shownVersion_;
    if (trace_)
      std::fprintf(stderr, "terrain: eval %.1f ms, taken %.1f ms after the edit, quick upload %.1f ms\n",
                   model_.terrain().evalMilliseconds, msBetween(model_.terrain().requested, t0),
                   msBetween(t0, Clock::now()));
  }

  // 2b. Comparison mode (ui/comparison.hpp): A, B or the difference in the viewport, B also in a second
  // viewport (the right half) while side by side; exit puts the current terrain back.
  void pollComparison() {
    const Comparison& c = *ui_.compare;
    if (!c.active()) {
      if (compareShown_ != 0) {
        compareShown_ = 0;
        vpB_.reset();
        uploadedSerial_ = 0;
        reupload_ = true;
        pollTerrain();
      }
      return;
    }
    const float ex = model_.view().exaggeration;
    if (c.serial() == compareShown_ && ex == compareExaggeration_) return;
    compareShown_ = c.serial();
    compareExaggeration_ = ex;
    const auto materialsOf = [](const ComparisonSide& s) -> std::shared_ptr<const Viewport3D::Materials> {
      if (s.materials.empty()) return nullptr;
      auto m = std::make_shared<Viewport3D::Materials>();
      m->layers = s.materials;
      m->masks = s.materialMasks;
      m->terrain = s.terrain;
      return m;
    };
    const bool diff = c.mode() == Comparison::Mode::Difference;
    const ComparisonSide& main = c.mode() == Comparison::Mode::BOnly ? c.b() : c.a();
    std::shared_ptr<const Viewport3D::Materials> mats = materialsOf(main);
    if (diff) {  // A's heights painted with B - A (resampled to whichever map the viewport paints)
      auto m = std::make_shared<Viewport3D::Materials>();
      m->terrain = main.terrain;
      m->paint = [d = c.difference(), r = c.legendRange()](int w, int h) { return Comparison::albedoOf(*d, r, w, h); };
      mats = std::move(m);
    }
    vp_.setTerrain(main.heights, diff ? nullptr : main.water, false, ex, mats);
    shownVersion_ = vp_.terrainVersion();
    if (c.mode() == Comparison::Mode::SideBySide) {
      if (!vpB_) {  // its cost (pipelines, textures, pictures) only while side by side
        vpB_ = std::make_unique<Viewport3D>(ctx_);
        vpB_->setColorFormat(wr_.colorFormat());
        vpB_->setWakeCallback([] { Window::postEmptyEvent(); });
      }
      vpB_->setTerrain(c.b().heights, c.b().water, false, ex, materialsOf(c.b()));
    } else {
      vpB_.reset();
    }
  }

  // The sea of what the viewport shows: the document's, or while comparing the side's (none in the difference).
  std::optional<double> seaOf(const TerrainSettings& t) const {
    return t.hasSea ? std::optional<double>(t.seaLevelMetres) : std::nullopt;
  }

  // 3. The ImGui frame: panels queue commands; the camera follows the mouse.
  void buildUi() {
    ImGui_ImplVulkan_NewFrame();
    window_.newImGuiFrame();
    ImGui::NewFrame();
    drawEditor(model_, ui_, req_, vp_, makeDefault_);
    const bool comparing = ui_.compare->active();
    const bool pathHoldsMouse = !comparing && (paths_.update(model_, ui_, vp_, model_.view()) |
                                               stamps_.update(model_, ui_, vp_, model_.view()));
    const bool brushHoldsMouse = !comparing && brush_.update(model_, ui_, vp_, model_.view(), frameStart_);
    model_.settings().brush = ui_.brush;  // saved with editor.ini at exit
    std::optional<ViewSettings> moved;
    if (vpB_) {  // side by side: one camera for both halves (orbit either, both move); picks in the half under the mouse
      UiState half = ui_;
      half.viewW = std::floor(ui_.viewW * 0.5f);
      const bool right = ImGui::GetIO().MousePos.x * ImGui::GetIO().DisplayFramebufferScale.x >= ui_.viewX + half.viewW;
      if (right) {
        half.viewX += half.viewW;
        half.viewW = ui_.viewW - half.viewW;
      }
      moved = camera_.update(model_.view(), half, right ? *vpB_ : vp_, req_.frameTerrain, false, false);
    } else {
      moved = camera_.update(model_.view(), ui_, vp_, req_.frameTerrain, pathHoldsMouse || brushHoldsMouse,
                             !comparing && (!paths_.nodeId().empty() || !brush_.nodeId().empty()));
    }
    if (moved) model_.setView(*moved, false);
    req_.frameTerrain = false;
    ImGui::Render();
  }

  // 4. What the UI asked for: queued commands (after the UI pass), quit, vsync. False: quit.
  bool applyRequests() {
    model_.applyQueued();
    if (req_.quit) return false;
    if (req_.vsyncChanged) {
      wr_.setVsync(model_.settings().vsync);
      req_.vsyncChanged = false;
    }
    if (const std::string t = model_.windowTitle(); t != title_) {
      window_.setTitle(t);
      title_ = t;
    }
    return true;
  }

  // The terrain of the current document is on screen (or its evaluation failed, which the UI shows).
  bool firstShown() const {
    if (!model_.terrainSettled() || vp_.busy()) return false;
    return model_.evaluationError() || vp_.frontTerrainVersion() == shownVersion_;
  }

  // Nothing left to do for a scripted run's last frame.
  bool settled() const {
    if (!model_.terrainSettled() || model_.evalStatus().busy || vp_.busy() || !editsApplied_ ||
        (drag_ && !dragDone_) || dragFrame_ >= 0 || model_.exportState().busy || exportPending())
      return false;
    if (ui_.compare->loading() || (vpB_ && (vpB_->busy() || !vpB_->frontIsFine() ||
                                            vpB_->frontTerrainVersion() != vpB_->terrainVersion())))
      return false;
    if (model_.evaluationError() && !vp_.hasTerrain()) return true;  // nothing to refine: the error is shown
    return vp_.frontTerrainVersion() == shownVersion_ && vp_.frontIsFine();
  }

  // --export given and not yet handed to the worker, or its outcome not yet taken.
  bool exportPending() const { return !launch_.exportPath.empty() && !exportDone_; }

  // --export: once the edits are on screen, the heightmap export as File > Export starts it (on the worker);
  // the frames keep coming while it runs. The panels show its outcome; the run fails if it failed.
  void runScriptedExport() {
    if (launch_.exportPath.empty() || exportDone_) return;
    if (!exportStarted_) {
      if (!editsApplied_ || (drag_ && !dragDone_) || !model_.terrainUpToDate() || !firstShown() ||
          window_.testInputPending() || brush_.stroking())  // after the scripted input's strokes
        return;
      if (auto st = model_.startExport(launch_.exportPath, {}); !st) {
        std::cerr << "error: --export " << launch_.exportPath << ": " << st.error().describe() << "\n";
        exitCode_ = 1;
        exportDone_ = true;
        return;
      }
      exportStarted_ = true;
      return;
    }
    if (model_.exportState().busy) return;
    exportDone_ = true;
    (void)model_.takeExportResult();  // unless the panels took it this frame
    if (const auto& st = model_.lastExportResult(); !st || !*st) {
      std::cerr << "error: --export " << launch_.exportPath << ": "
                << (st ? st->error().describe() : std::string("no outcome")) << "\n";
      exitCode_ = 1;
    }
  }

  // Scripted test actions (--drag, then --edit) once the first terrain is shown. True: a drag frame.
  bool runScriptedEdits() {
    if (dragFrame_ >= 0 || (drag_ && dragFrame_ < 0 && !dragDone_ && firstShown())) {
      if (dragFrame_ < 0) dragFrame_ = 0;
      const double t = double(dragFrame_ + 1) / double(drag_->frames);
      const double v = drag_->from + (drag_->to - drag_->from) * t;
      model_.setInteracting(true);
      if (auto st = model_.execute(cmd::setParam(drag_->node, drag_->key, v, cmd::Merge::Drag)); !st) {
        std::cerr << "error: --drag: " << st.error().describe() << "\n";
        exitCode_ = 1;
        return true;
      }
      if (++dragFrame_ >= drag_->frames) {
        model_.endInteraction();
        dragFrame_ = -1;
        dragDone_ = true;
      }
      return true;
    }
    if (!editsApplied_ && (!drag_ || dragDone_) && firstShown()) {
      for (const std::string& e : launch_.edits) {
        auto c = cmd::fromAssignment(model_.document(), e);
        if (!c) {
          std::cerr << "error: --edit " << e << ": " << c.error().describe() << "\n";
          exitCode_ = 2;
          break;
        }
        if (auto st = model_.execute(*c); !st) {
          std::cerr << "error: --edit " << e << ": " << st.error().describe() << "\n";
          exitCode_ = 1;
        }
      }
      editsApplied_ = true;
    }
    return false;
  }

  // File > Export Screenshot at a chosen size: a separate offscreen render of the 3D view alone.
  void renderOffscreenShot() {
    if (!req_.screenshot || req_.shotWidth <= 0 || !model_.terrain().shown) return;
    render::RenderRequest rr;
    rr.width = std::uint32_t(req_.shotWidth);
    rr.height = std::uint32_t(req_.shotHeight);
    rr.view = model_.view();
    rr.seaLevelMetres = shownSea();
    rr.water = model_.terrain().water;
    // The layers' colours as the view paints them (its full-resolution albedo texture's level 0).
    if (const render::TerrainAlbedo* a = vp_.albedo(); a && a->width == model_.terrain().shown->width() &&
                                                       a->height == model_.terrain().shown->height()) {
      auto rgb = std::make_shared<std::vector<float>>(std::size_t(a->width) * std::size_t(a->height) * 3);
      for (std::size_t i = 0; i < rgb->size() / 3; ++i)
        for (int k = 0; k < 3; ++k) (*rgb)[3 * i + std::size_t(k)] = float(a->texels[4 * i + std::size_t(k)]) / 255.0f;
      rr.albedo = std::move(rgb);
    }
    const render::RenderResult res = render::renderOffscreen(ctx_, *model_.terrain().shown, rr);
    const std::string path = req_.screenshotPath.empty() ? defaultScreenshotPath(model_) : req_.screenshotPath;
    if (auto st = io::writeRgbaPng(path, int(res.image.width), int(res.image.height), res.image.rgba); !st)
      model_.setStatus("Screenshot failed: " + st.error().describe(), true);
    else
      model_.setStatus("Saved " + std::to_string(rr.width) + "x" + std::to_string(rr.height) + " view " + path);
    req_ = UiRequests{};
  }

  // The document's sea over the final terrain (none while another output is shown).
  std::optional<double> shownSea() const {
    const TerrainSettings& t = model_.document().terrain;
    if (!t.hasSea || !model_.terrain().shownOutput.node.empty()) return std::nullopt;
    return t.seaLevelMetres;
  }

  // 5. Record this frame's share of the 3D picture and the UI, present; the window screenshot if asked.
  void drawFrame(bool lastScripted) {
    const bool wantShot = req_.screenshot || (lastScripted && !launch_.screenshot.empty());
    auto tb = Clock::now();
    VkCommandBuffer cmd = wr_.beginFrame();
    if (!cmd) return;
    tAcquire_ = msBetween(tb, Clock::now());
    tb = Clock::now();
    if (presentPending_) {  // the frame that showed a new terrain has finished on the GPU
      model_.presented(presentPending_);
      metrics_.latencies.push_back(model_.lastLatencyMilliseconds());
      if (trace_) std::fprintf(stderr, "terrain: on screen %.1f ms after the edit\n", model_.lastLatencyMilliseconds());
      presentPending_ = 0;
    }
    // The viewport's whole-pixel rectangle (floor/ceil: the panels draw over the seams, so no pixel is left
    // undefined); the picture is rendered at exactly this size so it is copied, not scaled.
    const std::int32_t bx = std::int32_t(std::floor(ui_.viewX)), by = std::int32_t(std::floor(ui_.viewY));
    const std::int32_t bw = std::max(0, std::int32_t(std::ceil(ui_.viewX + ui_.viewW)) - bx);
    const std::int32_t bh = std::max(0, std::int32_t(std::ceil(ui_.viewY + ui_.viewH)) - by);
    const Comparison& cmp = *ui_.compare;
    if (!cmp.active())
      vp_.setSeaLevel(shownSea());
    else
      vp_.setSeaLevel(cmp.mode() == Comparison::Mode::Difference ? std::nullopt
                      : seaOf((cmp.mode() == Comparison::Mode::BOnly ? cmp.b() : cmp.a()).terrain));
    // Side by side: the left half shows A, the right half B (vpB_), with the same view.
    const std::int32_t bwA = vpB_ ? bw / 2 : bw;
    vp_.record(cmd, model_.view(), std::uint32_t(ui_.viewW > 0.0f ? bwA : 0), std::uint32_t(ui_.viewH > 0.0f ? bh : 0),
               camera_.dragging);
    if (vpB_) {
      vpB_->setSeaLevel(seaOf(cmp.b().terrain));
      vpB_->record(cmd, model_.view(), std::uint32_t(ui_.viewW > 0.0f ? bw - bwA : 0),
                   std::uint32_t(ui_.viewH > 0.0f ? bh : 0), camera_.dragging);
    }
    if (vp_.frontTerrainVersion() == shownVersion_ && shownSerial_ != 0 && shownSerial_ == model_.terrain().serial &&
        model_.terrain().quality == EvalQuality::Full) {
      presentPending_ = shownSerial_;
      shownSerial_ = 0;
    }
    if (finePendingVersion_ && vp_.frontTerrainVersion() == finePendingVersion_ && vp_.frontIsFine()) {
      metrics_.fineLatency = msBetween(model_.terrain().requested, Clock::now());
      finePendingVersion_ = 0;
    }
    if (exactPendingVersion_ && vp_.frontTerrainVersion() == exactPendingVersion_ && vp_.frontIsExact()) {
      metrics_.exactLatency = msBetween(model_.terrain().requested, Clock::now());
      exactPendingVersion_ = 0;
    }
    ViewportBlit blit{vp_.frontImage(), bx, by, bwA, bh, true};
    const ViewportBlit blitB{vpB_ ? vpB_->frontImage() : nullptr, bx + bwA, by, bw - bwA, bh, true};
    const Rgb& bg = model_.view().palette.background;
    const float clear[3] = {bg[0], bg[1], bg[2]};
    render::Image shot;
    tRecord_ = msBetween(tb, Clock::now());
    tb = Clock::now();
    wr_.endFrame(ImGui::GetDrawData(), blit, clear, wantShot ? &shot : nullptr, vpB_ ? &blitB : nullptr);
    tSubmit_ = msBetween(tb, Clock::now());
    if (wantShot) saveWindowShot(shot, lastScripted);
  }

  void saveWindowShot(const render::Image& shot, bool lastScripted) {
    const std::string path = !req_.screenshotPath.empty()                       ? req_.screenshotPath
                             : (lastScripted && !launch_.screenshot.empty()) ? launch_.screenshot
                                                                              : defaultScreenshotPath(model_);
    if (auto st = io::writeRgbaPng(path, int(shot.width), int(shot.height), shot.rgba); !st) {
      model_.setStatus("Screenshot failed: " + st.error().describe(), true);
      if (scripted_) {
        std::cerr << "error: " << st.error().describe() << "\n";
        exitCode_ = 1;
      }
    } else {
      model_.setStatus("Saved screenshot " + path);
    }
    req_.screenshot = false;
    req_.screenshotPath.clear();
    redraw_ = true;
  }

  // Frame-to-frame time while work is in progress (UI responsiveness) and the CPU time of the UI pass.
  void recordMetrics(Clock::time_point frameStart, Clock::time_point cpuEnd, bool draggedThisFrame) {
    const auto now = Clock::now();
    const double frameMs = msBetween(lastFrame_, now);
    lastFrame_ = now;
    ui_.frameMs = frameMs;
    ui_.cpuFrameMs = msBetween(frameStart, cpuEnd);
    ui_.gpuWaitMs = wr_.lastGpuMilliseconds();
    vp_.frameTime(frameMs);
    if (vpB_) vpB_->frameTime(frameMs);
    if (trace_)
      std::fprintf(stderr,
                   "frame: %.1f ms (ui %.1f, begin %.1f [gpu wait %.1f], record %.1f, submit+present %.1f) eval "
                   "busy %d view busy %d budget %u\n",
                   frameMs, ui_.cpuFrameMs, tAcquire_, ui_.gpuWaitMs, tRecord_, tSubmit_, int(model_.evalStatus().busy),
                   int(vp_.busy()), vp_.stats().triangleBudget);
    const bool measuring = scripted_ ? (editsApplied_ && !launch_.edits.empty()) || draggedThisFrame : true;
    const bool working = busyAtFrameStart_ || model_.evalStatus().busy || vp_.busy() || model_.exportState().busy;
    if (measuring && working) {
      metrics_.maxFrameMsBusy = std::max(metrics_.maxFrameMsBusy, frameMs);
      metrics_.sumFrameMsBusy += frameMs;
      ++metrics_.busyFrames;
      // What a frame costs once woken (without the wait for the next event or progress redraw): how fast
      // the editor answers input while the worker evaluates.
      metrics_.maxFrameWorkMsBusy = std::max(metrics_.maxFrameWorkMsBusy, msBetween(frameStart, now));
    }
    if (measuring) metrics_.maxCpuMs = std::max(metrics_.maxCpuMs, ui_.cpuFrameMs);
    if (model_.exportState().busy) {
      metrics_.exportMaxMs = std::max(metrics_.exportMaxMs, frameMs);
      ++metrics_.exportFrames;
    }
    if (draggedThisFrame) {
      metrics_.dragMaxMs = std::max(metrics_.dragMaxMs, frameMs);
      metrics_.dragSumMs += frameMs;
      ++metrics_.dragFrames;
    }
  }

  // Counts a scripted frame; true when the run is over (the last frame, or the 120 s limit).
  bool scriptedStep(bool last) {
    if (settled() || framesDone_ + 1 < launch_.frames) ++framesDone_;
    if (last) {
      if (const Error* e = model_.evaluationError()) {  // shown in the window; the run still fails
        std::cerr << "error: evaluation failed: " << e->describe() << "\n";
        if (exitCode_ == 0) exitCode_ = 1;
      }
      return true;
    }
    if (msBetween(scriptStart_, Clock::now()) > 120000.0) {
      std::cerr << "error: --frames: the terrain was not ready after 120 s\n";
      exitCode_ = 1;
      return true;
    }
    return false;
  }

  void printScriptReport() const {
    const ScriptMetrics& m = metrics_;
    if (drag_)
      std::fprintf(stderr,
                   "orogen: drag of %s.%s over %d frames: frame max %.1f ms avg %.1f ms, %d previews shown "
                   "(edit to preview max %.1f ms avg %.1f ms)\n",
                   drag_->node.c_str(), drag_->key.c_str(), m.dragFrames, m.dragMaxMs,
                   m.dragFrames ? m.dragSumMs / m.dragFrames : 0.0, m.previewsShown, m.previewMaxMs,
                   m.previewsShown ? m.previewSumMs / m.previewsShown : 0.0);
    if (!launch_.exportPath.empty())
      std::fprintf(stderr, "orogen: export of %s: %d frames drawn while it ran, frame max %.1f ms; %s\n",
                   launch_.exportPath.c_str(), m.exportFrames, m.exportMaxMs, model_.statusMessage().c_str());
    const double last = m.latencies.empty() ? 0.0 : m.latencies.back();
    std::fprintf(stderr,
                 "orogen: editor ran %d frames; edits %zu; undo steps %zu; last edit-to-screen %.1f ms (refined %.1f ms, exact mesh %.1f ms); "
                 "frames while working (after the edit) max %.1f ms avg %.1f ms over %d frames (work per frame max "
                 "%.1f ms); UI pass max %.1f ms; eval %.1f ms; 3D picture %.1f ms over %d frames, %zu triangles, %d retextured, %d redrawn in part (last %.0f %% of the picture)\n",
                 framesDone_, launch_.edits.size(), model_.history().undoCount(), last, m.fineLatency, m.exactLatency, m.maxFrameMsBusy,
                 m.busyFrames ? m.sumFrameMsBusy / m.busyFrames : 0.0, m.busyFrames, m.maxFrameWorkMsBusy, m.maxCpuMs,
                 model_.terrain().evalMilliseconds, vp_.stats().lastPictureMs, vp_.stats().lastPictureFrames,
                 vp_.stats().fineTriangles, vp_.stats().retextures, vp_.stats().partialRedraws,
                 100.0 * vp_.stats().lastPartialPixels);
    if (const Comparison& cmp = *ui_.compare; cmp.active()) {
      const compare::DifferenceStats& s = cmp.stats();
      std::fprintf(stderr,
                   "orogen: compare %s, A %s, B %s: mean %.4f m, max %.4f m, min %.4f m, rmse %.4f m, legend %g m, "
                   "%d x %d, second view %s\n",
                   Comparison::modeName(cmp.mode()), cmp.a().label.c_str(), cmp.b().label.c_str(), s.meanMetres,
                   s.maxMetres, s.minMetres, s.rmseMetres, cmp.legendRange(), s.width, s.height, vpB_ ? "on" : "off");
    } else {
      std::fprintf(stderr, "orogen: compare off, second view %s\n", vpB_ ? "on" : "off");
    }
    if (brush_.stats().strokes) std::fprintf(stderr, "orogen: brush: %s\n", brush_.report().c_str());
    std::fprintf(stderr, "orogen: window title %s\n", model_.windowTitle().c_str());
    std::fprintf(stderr, "orogen: layout %s\n", describeLayout(ui_.layout, model_.settings().layout).c_str());
    const OrbitCamera& c = model_.view().camera;
    std::fprintf(stderr, "orogen: camera yaw %.2f pitch %.2f distance %.1f target %.1f,%.1f,%.1f\n", c.yawDegrees,
                 c.pitchDegrees, c.distance, c.targetX, c.targetY, c.targetZ);
    for (const Node& n : model_.document().nodes)
      if (n.type && n.type->type() == "path")
        std::fprintf(stderr, "orogen: path %s points %s\n", n.id.c_str(), n.params.getText("points").c_str());
      else if (n.type && n.type->type() == "stamp")
        std::fprintf(stderr, "orogen: stamp %s x %.17g y %.17g rotation %.17g\n", n.id.c_str(), n.params.get("x"),
                     n.params.get("y"), n.params.get("rotation"));
      else if (n.type && (n.type->type() == "sculpt" || n.type->type() == "paint"))
        std::fprintf(stderr, "orogen: strokes %s %s\n", n.id.c_str(), n.params.getText("strokes").c_str());
    if (const auto& h = stamps_.lastScreen())
      std::fprintf(stderr, "orogen: stamp handle centre %.0f %.0f knob %.0f %.0f\n", h->centreX, h->centreY, h->knobX, h->knobY);
  }

  void rememberWindowSize() {
    int ww = 0, wh = 0;
    window_.windowSize(ww, wh);
    if (ww > 0 && wh > 0 && launch_.width <= 0) {
      model_.settings().windowWidth = ww;
      model_.settings().windowHeight = wh;
    }
  }

  const EditorLaunch& launch_;
  const bool scripted_;
  EditorModel& model_;
  Window& window_;
  render::Context& ctx_;
  const std::function<Document()> makeDefault_;
  WindowRenderer wr_;
  Viewport3D vp_;
  std::unique_ptr<Viewport3D> vpB_;  // comparison side by side: B in the right half (null otherwise)
  std::uint64_t compareShown_ = 0;   // Comparison::serial() the viewports show (0: the normal view)
  float compareExaggeration_ = 0.0f;
  bool reupload_ = false;            // put the current terrain back into the viewport (after a comparison)
  CameraController camera_;
  PathEditor paths_;
  StampEditor stamps_;  // the selected stamp node's handle (ui/stamp_editor.hpp)
  BrushEditor brush_;
  Clock::time_point frameStart_{};
  UiState ui_;
  UiRequests req_;
  std::string title_;
  int exitCode_ = 0;
  int framesDone_ = 0;
  bool editsApplied_ = launch_.edits.empty();
  std::optional<DragScript> drag_;
  int dragFrame_ = -1;
  bool dragDone_ = false;
  bool exportStarted_ = false, exportDone_ = false;
  bool cleanExit_ = false;  // run() returned (no exception)
  std::uint64_t uploadedSerial_ = 0;  // model terrain serial uploaded to the viewport
  std::uint64_t shownSerial_ = 0;     // ... waiting to be presented (edit-to-screen latency)
  std::uint64_t shownVersion_ = 0;    // viewport terrain version for it
  std::uint64_t presentPending_ = 0;
  std::uint64_t finePendingVersion_ = 0, exactPendingVersion_ = 0;
  bool busyAtFrameStart_ = false;
  bool redraw_ = true;
  const bool trace_ = std::getenv("OROGEN_EDITOR_TRACE") != nullptr;  // one line per frame on stderr
  double tAcquire_ = 0, tRecord_ = 0, tSubmit_ = 0;
  ScriptMetrics metrics_;
  Clock::time_point scriptStart_, lastFrame_;
};

int runLoop(const EditorLaunch& launch) {
  const bool scripted = launch.frames > 0;
  EditorModel::Options mo;
  mo.configDir = configDir();
  if (scripted && !std::getenv("OROGEN_CONFIG_DIR")) mo.configDir.clear();  // test runs leave no trace
  // ... nor a NAME.history/ beside the project (docs/history.md), unless a test asks for it.
  mo.historyOnDisk = !scripted || std::getenv("OROGEN_HISTORY_ON_DISK") != nullptr;
  EditorModel model(projectCodecFromIo(), mo);

  // Document first (a load error is shown in a modal over the default terrain).
  const ProjectData def = defaultProject(launch.preset);
  model.newDocument(def.document, def.view);
  const std::string preset = launch.preset;
  std::optional<Error> openError;
  if (!launch.project.empty()) {
    if (auto st = model.open(launch.project); !st) {
      std::cerr << "error: " << st.error().describe() << "\n";
      openError = st.error();
    }
  }
  // --size, --seed, --sea-level, --set: one undo step over the file's (or preset's) state; the title shows '*'.
  if (launch.document && !openError)
    if (auto st = model.execute(cmd::replaceDocument(*launch.document, "Command-line flags")); !st) {
      std::cerr << "error: " << st.error().describe() << "\n";
      return st.error().exitCode();
    }

  const int winW = launch.width > 0 ? launch.width : model.settings().windowWidth;
  const int winH = launch.height > 0 ? launch.height : model.settings().windowHeight;
  auto windowResult = Window::create(winW, winH, model.windowTitle());
  if (!windowResult) {
    std::cerr << "error: " << windowResult.error().describe() << "\n";
    return 1;
  }
  Window& window = **windowResult;

  render::ContextOptions co;
  co.validation = launch.validation;
  co.gpuIndex = launch.gpu;
  co.instanceExtensions = Window::requiredInstanceExtensions();
  co.createSurface = [&window](VkInstance inst, VkSurfaceKHR* s) { return window.createSurface(inst, s); };
  auto ctxResult = render::Context::create(co);
  if (!ctxResult) {
    std::cerr << "error: " << ctxResult.error().describe() << "\n";
    return ctxResult.error().exitCode();
  }
  render::Context& ctx = **ctxResult;

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // fixed layout; nothing to remember
  ImGui::StyleColorsDark();
  const float scale = std::clamp(window.contentScale(), 1.0f, 4.0f);
  if (scale > 1.0f) {
    ImGui::GetStyle().ScaleAllSizes(scale);
    io.FontGlobalScale = scale;
  }
  window.initImGui();
  int exitCode = 0;
  {
    EditorSession session(launch, model, window, ctx, [preset] { return defaultProject(preset).document; });
    if (openError) {
      session.ui().errorTitle = "Could not open the project";
      session.ui().errorText = openError->describe();
      session.ui().openErrorPopup = true;
    }
    if (!mo.configDir.empty() && model.recoveryAvailable()) session.ui().openRecoveryPopup = true;
    exitCode = session.run();
  }
  window.shutdownImGui();
  ImGui::DestroyContext();
  return exitCode;
}

}  // namespace

int runEditor(const EditorLaunch& launch) {
  if (!Window::displayAvailable()) {
    std::cerr << "orogen: no display (DISPLAY and WAYLAND_DISPLAY are unset): the editor needs a window; use "
                 "`orogen render` or `orogen generate` headless (see orogen --help)\n";
    return 1;
  }
  try {
    return runLoop(launch);
  } catch (const render::VulkanError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace orogen::ui
