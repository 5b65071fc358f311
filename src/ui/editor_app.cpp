// The editor loop. Per frame:
//   1. wait for input (idle: glfwWaitEvents, nothing is drawn while nothing changes) or poll while a 3D
//      picture is being refined / an evaluation runs;
//   2. pick up a finished heightmap from the worker (EvalScheduler) and upload it;
//   3. build the ImGui frame (panels queue commands), handle the camera;
//   4. apply the queued commands (after the UI pass: the UI never mutates the document while drawing);
//   5. record this frame's share of the 3D picture + the UI, present; autosave.
#include "ui/editor_app.hpp"

#include <imgui.h>
#include <backends/imgui_impl_vulkan.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <glm/glm.hpp>

#include "io/export.hpp"
#include "io/presets.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/headless.hpp"
#include "render/vk_check.hpp"
#include "ui/edit_commands.hpp"
#include "ui/editor_model.hpp"
#include "ui/panels.hpp"
#include "ui/platform.hpp"
#include "ui/project_codec.hpp"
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
  bool dragging = false;

  // Returns the new view when the camera moved.
  std::optional<ViewSettings> update(const ViewSettings& current, const UiState& ui, const Viewport3D& vp,
                                     bool frameRequested) {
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
    dragging = ui.viewportActive && (io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2]);
    const ImVec2 d = io.MouseDelta;
    if (dragging && (d.x != 0.0f || d.y != 0.0f) && vp.hasTerrain()) {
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
    if (ui.viewportHovered && ImGui::IsMouseDoubleClicked(0) && vp.hasTerrain()) {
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

int runLoop(const EditorLaunch& launch) {
  const bool scripted = launch.frames > 0;
  EditorModel::Options mo;
  mo.configDir = configDir();
  if (scripted && !std::getenv("OROGEN_CONFIG_DIR")) mo.configDir.clear();  // test runs leave no trace
  EditorModel model(projectCodecFromIo(), mo);
  UiState ui;
  UiRequests req;

  // Document first (a load error is shown in a modal over the default terrain).
  const ProjectData def = defaultProject(launch.preset);
  model.newDocument(def.document, def.view);
  const std::string preset = launch.preset;
  const std::function<Document()> makeDefault = [preset] { return defaultProject(preset).document; };
  if (!launch.project.empty()) {
    if (auto st = model.open(launch.project); !st) {
      std::cerr << "error: " << st.error().describe() << "\n";
      ui.errorTitle = "Could not open the project";
      ui.errorText = st.error().describe();
      ui.openErrorPopup = true;
    }
  }
  if (!mo.configDir.empty() && model.recoveryAvailable()) ui.openRecoveryPopup = true;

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
  co.instanceExtensions = Window::requiredInstanceExtensions();
  co.createSurface = [&window](VkInstance inst, VkSurfaceKHR* s) { return window.createSurface(inst, s); };
  auto ctxResult = render::Context::create(co);
  if (!ctxResult) {
    std::cerr << "error: " << ctxResult.error().describe() << "\n";
    return 1;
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
    WindowRenderer wr(ctx, window, model.settings().vsync);
    Viewport3D vp(ctx);
    vp.setColorFormat(wr.colorFormat());
    CameraController camera;
    model.scheduler().setWakeCallback([] { Window::postEmptyEvent(); });

    std::string title;
    int framesDone = 0;
    bool editsApplied = launch.edits.empty();
    struct Drag {
      std::string node, key;
      double from = 0, to = 0;
      int frames = 1;
    };
    std::optional<Drag> drag;
    int dragFrame = -1;
    bool dragDone = false;
    if (!launch.drag.empty()) {
      Drag d;
      const auto dot = launch.drag.find('.'), eq = launch.drag.find('=');
      int n = 0;
      if (dot == std::string::npos || eq == std::string::npos || eq < dot ||
          std::sscanf(launch.drag.c_str() + eq + 1, "%lf:%lf:%d%n", &d.from, &d.to, &d.frames, &n) != 3 ||
          d.frames < 1) {
        std::cerr << "error: --drag " << launch.drag << ": expected NODE.KEY=FROM:TO:FRAMES\n";
        return 2;
      }
      d.node = launch.drag.substr(0, dot);
      d.key = launch.drag.substr(dot + 1, eq - dot - 1);
      drag = d;
    }
    double dragMaxMs = 0, dragSumMs = 0;
    int dragFrames = 0, previewsShown = 0;
    std::uint64_t shownSerial = 0;   // model terrain serial uploaded to the viewport
    std::uint64_t shownVersion = 0;  // viewport terrain version for it
    std::uint64_t presentPending = 0;
    double maxFrameMsBusy = 0.0, sumFrameMsBusy = 0.0;
    int busyFrames = 0;
    double maxCpuMs = 0.0;
    std::vector<double> latencies;
    double fineLatency = 0.0;
    std::uint64_t finePendingVersion = 0;
    const auto scriptStart = Clock::now();
    auto lastFrame = Clock::now();
    bool redraw = true;
    const bool trace = std::getenv("OROGEN_EDITOR_TRACE") != nullptr;  // one line per frame on stderr
    // Submits new work (the document changed) and uploads a finished heightmap.
    const auto pollTerrain = [&] {
      if (!model.update() || !model.terrain().heightmap) return;
      const auto t0 = Clock::now();
      vp.setTerrain(model.terrain().heightmap, model.terrain().quality == EvalQuality::Preview,
                    model.view().exaggeration);
      shownSerial = model.terrain().serial;
      shownVersion = vp.terrainVersion();
      if (model.terrain().quality == EvalQuality::Preview) ++previewsShown;
      finePendingVersion = model.terrain().quality == EvalQuality::Full ? shownVersion : 0;
      if (trace)
        std::fprintf(stderr, "terrain: eval %.1f ms, taken %.1f ms after the edit, quick upload %.1f ms\n",
                     model.terrain().evalMilliseconds, msBetween(model.terrain().requested, t0),
                     msBetween(t0, Clock::now()));
    };

    while (true) {
      // 1. wait (idle) or poll (work in progress)
      const EvalStatus es = model.evalStatus();
      // Scripted runs poll too, except while the worker evaluates (as an interactive session would wait).
      const bool animating = (scripted && !es.busy) || vp.busy() || presentPending != 0 || redraw;
      if (animating)
        window.waitEvents(0.0);
      else if (es.busy)  // the worker wakes us when done; redraw the progress bar only for long work
        window.waitEvents(es.runningMilliseconds > 150.0 ? 0.1 : 0.2);
      else
        window.waitEvents(model.dirty() ? 2.5 : -1.0);  // idle; wake up for the autosave when needed
      redraw = false;
      const auto frameStart = Clock::now();

      if (window.shouldClose()) {
        if (model.dirty() && !scripted) {
          window.setShouldClose(false);
          confirmUnsaved(model, ui, [&req] { req.quit = true; });
        } else {
          break;
        }
      }
      int fbw = 0, fbh = 0;
      window.framebufferSize(fbw, fbh);
      if ((fbw == 0 || fbh == 0) && !scripted) {
        window.waitEvents(-1.0);  // minimised: sleep until something happens
        continue;
      }

      // 2. new terrain from the worker
      pollTerrain();

      // 3. UI
      ImGui_ImplVulkan_NewFrame();
      window.newImGuiFrame();
      ImGui::NewFrame();
      drawEditor(model, ui, req, vp, makeDefault);
      if (auto v = camera.update(model.view(), ui, vp, req.frameTerrain)) model.setView(*v, false);
      req.frameTerrain = false;
      ImGui::Render();

      // 4. apply what the UI asked for, and hand a changed document to the worker at once
      model.applyQueued();
      if (req.quit) break;
      if (req.vsyncChanged) {
        wr.setVsync(model.settings().vsync);
        req.vsyncChanged = false;
      }
      bool draggedThisFrame = false;
      const bool firstShown = model.terrainUpToDate() && vp.frontTerrainVersion() == shownVersion && !vp.busy();
      if (dragFrame >= 0 || (drag && dragFrame < 0 && !dragDone && firstShown)) {
        if (dragFrame < 0) dragFrame = 0;
        draggedThisFrame = true;
        const double t = double(dragFrame + 1) / double(drag->frames);
        const double v = drag->from + (drag->to - drag->from) * t;
        model.setInteracting(true);
        if (auto st = model.execute(cmd::setParam(drag->node, drag->key, v)); !st) {
          std::cerr << "error: --drag: " << st.error().describe() << "\n";
          exitCode = 1;
          break;
        }
        if (++dragFrame >= drag->frames) {
          model.endInteraction();
          dragFrame = -1;
          dragDone = true;
        }
      } else if (!editsApplied && (!drag || dragDone) && firstShown) {
        for (const std::string& e : launch.edits) {
          auto c = cmd::fromAssignment(model.document(), e);
          if (!c) {
            std::cerr << "error: --edit " << e << ": " << c.error().describe() << "\n";
            exitCode = 2;
            break;
          }
          if (auto st = model.execute(*c); !st) {
            std::cerr << "error: --edit " << e << ": " << st.error().describe() << "\n";
            exitCode = 1;
          }
        }
        editsApplied = true;
        if (exitCode != 0) break;
      }
      if (const std::string t = model.windowTitle(); t != title) {
        window.setTitle(t);
        title = t;
      }

      pollTerrain();

      // 5. draw
      const bool settled = model.terrainUpToDate() && !model.evalStatus().busy && !vp.busy() && editsApplied &&
                           (!drag || dragDone) && dragFrame < 0 &&
                           vp.frontTerrainVersion() == shownVersion && vp.frontIsFine();
      const bool lastScripted = scripted && framesDone + 1 >= launch.frames && settled && !window.testInputPending();
      if (req.screenshot && req.shotWidth > 0 && model.terrain().heightmap) {
        // The 3D view alone at a chosen size: a separate offscreen render of the full mesh.
        render::RenderRequest rr;
        rr.width = std::uint32_t(req.shotWidth);
        rr.height = std::uint32_t(req.shotHeight);
        rr.view = model.view();
        const render::RenderResult res = render::renderOffscreen(ctx, *model.terrain().heightmap, rr);
        const std::string path = req.screenshotPath.empty() ? defaultScreenshotPath(model) : req.screenshotPath;
        if (auto st = io::writeRgbaPng(path, int(res.image.width), int(res.image.height), res.image.rgba); !st)
          model.setStatus("Screenshot failed: " + st.error().describe(), true);
        else
          model.setStatus("Saved " + std::to_string(rr.width) + "x" + std::to_string(rr.height) + " view " + path);
        req = UiRequests{};
      }
      const bool wantShot = req.screenshot || (lastScripted && !launch.screenshot.empty());
      const auto cpuEnd = Clock::now();
      double tAcquire = 0, tRecord = 0, tSubmit = 0;
      auto tb = Clock::now();
      if (VkCommandBuffer cmd = wr.beginFrame()) {
        tAcquire = msBetween(tb, Clock::now());
        tb = Clock::now();
        if (presentPending) {  // the frame that showed a new terrain has finished on the GPU
          model.presented(presentPending);
          latencies.push_back(model.lastLatencyMilliseconds());
          if (trace) std::fprintf(stderr, "terrain: on screen %.1f ms after the edit\n", model.lastLatencyMilliseconds());
          presentPending = 0;
        }
        // The viewport's whole-pixel rectangle (floor/ceil: the panels draw over the seams, so no pixel is left
        // undefined); the picture is rendered at exactly this size so it is copied, not scaled.
        const std::int32_t bx = std::int32_t(std::floor(ui.viewX)), by = std::int32_t(std::floor(ui.viewY));
        const std::int32_t bw = std::max(0, std::int32_t(std::ceil(ui.viewX + ui.viewW)) - bx);
        const std::int32_t bh = std::max(0, std::int32_t(std::ceil(ui.viewY + ui.viewH)) - by);
        vp.record(cmd, model.view(), std::uint32_t(ui.viewW > 0.0f ? bw : 0), std::uint32_t(ui.viewH > 0.0f ? bh : 0),
                  camera.dragging);
        if (vp.frontTerrainVersion() == shownVersion && shownSerial != 0 && shownSerial == model.terrain().serial &&
            model.terrain().quality == EvalQuality::Full) {
          presentPending = shownSerial;
          shownSerial = 0;
        }
        if (finePendingVersion && vp.frontTerrainVersion() == finePendingVersion && vp.frontIsFine()) {
          fineLatency = msBetween(model.terrain().requested, Clock::now());
          finePendingVersion = 0;
        }
        ViewportBlit blit{vp.frontImage(), bx, by, bw, bh, true};
        const Rgb& bg = model.view().palette.background;
        const float clear[3] = {bg[0], bg[1], bg[2]};
        render::Image shot;
        tRecord = msBetween(tb, Clock::now());
        tb = Clock::now();
        wr.endFrame(ImGui::GetDrawData(), blit, clear, wantShot ? &shot : nullptr);
        tSubmit = msBetween(tb, Clock::now());
        if (wantShot) {
          const std::string path = !req.screenshotPath.empty() ? req.screenshotPath
                                   : (lastScripted && !launch.screenshot.empty()) ? launch.screenshot
                                                                                  : defaultScreenshotPath(model);
          if (auto st = io::writeRgbaPng(path, int(shot.width), int(shot.height), shot.rgba); !st) {
            model.setStatus("Screenshot failed: " + st.error().describe(), true);
            if (scripted) {
              std::cerr << "error: " << st.error().describe() << "\n";
              exitCode = 1;
            }
          } else {
            model.setStatus("Saved screenshot " + path);
          }
          req.screenshot = false;
          req.screenshotPath.clear();
          redraw = true;
        }
      }
      // Timing: frame-to-frame while work is in progress (UI responsiveness), CPU time of the UI pass.
      const auto now = Clock::now();
      const double frameMs = msBetween(lastFrame, now);
      lastFrame = now;
      ui.frameMs = frameMs;
      ui.cpuFrameMs = msBetween(frameStart, cpuEnd);
      ui.gpuWaitMs = wr.lastGpuMilliseconds();
      vp.frameTime(frameMs);
      if (trace)
        std::fprintf(stderr,
                     "frame: %.1f ms (ui %.1f, begin %.1f [gpu wait %.1f], record %.1f, submit+present %.1f) eval "
                     "busy %d view busy %d budget %u\n",
                     frameMs, ui.cpuFrameMs, tAcquire, ui.gpuWaitMs, tRecord, tSubmit, int(model.evalStatus().busy),
                     int(vp.busy()), vp.stats().triangleBudget);
      const bool measuring = scripted ? (editsApplied && !launch.edits.empty()) || draggedThisFrame : true;
      if (measuring && (es.busy || model.evalStatus().busy || vp.busy())) {
        maxFrameMsBusy = std::max(maxFrameMsBusy, frameMs);
        sumFrameMsBusy += frameMs;
        ++busyFrames;
      }
      if (measuring) maxCpuMs = std::max(maxCpuMs, ui.cpuFrameMs);
      if (draggedThisFrame) {
        dragMaxMs = std::max(dragMaxMs, frameMs);
        dragSumMs += frameMs;
        ++dragFrames;
      }
      (void)model.autosave();

      if (scripted) {
        if (settled || framesDone + 1 < launch.frames) ++framesDone;
        if (lastScripted) break;
        if (msBetween(scriptStart, Clock::now()) > 120000.0) {
          std::cerr << "error: --frames: the terrain was not ready after 120 s\n";
          exitCode = 1;
          break;
        }
      }
    }
    if (scripted && drag)
      std::fprintf(stderr,
                   "orogen: drag of %s.%s over %d frames: frame max %.1f ms avg %.1f ms, %d previews shown\n",
                   drag->node.c_str(), drag->key.c_str(), dragFrames, dragMaxMs,
                   dragFrames ? dragSumMs / dragFrames : 0.0, previewsShown);
    if (scripted) {
      double last = latencies.empty() ? 0.0 : latencies.back();
      std::fprintf(stderr,
                   "orogen: editor ran %d frames; edits %zu; undo steps %zu; last edit-to-screen %.1f ms (refined %.1f ms); "
                   "frames while working (after the edit) max %.1f ms avg %.1f ms over %d frames; UI pass max %.1f ms; "
                   "eval %.1f ms; 3D picture %.1f ms over %d frames, %zu triangles\n",
                   framesDone, launch.edits.size(), model.history().undoCount(), last, fineLatency, maxFrameMsBusy,
                   busyFrames ? sumFrameMsBusy / busyFrames : 0.0, busyFrames, maxCpuMs,
                   model.terrain().evalMilliseconds, vp.stats().lastPictureMs, vp.stats().lastPictureFrames,
                   vp.stats().fineTriangles);
      const OrbitCamera& c = model.view().camera;
      std::fprintf(stderr, "orogen: camera yaw %.2f pitch %.2f distance %.1f target %.1f,%.1f,%.1f\n", c.yawDegrees,
                   c.pitchDegrees, c.distance, c.targetX, c.targetY, c.targetZ);
    }
    int ww = 0, wh = 0;
    window.windowSize(ww, wh);
    if (ww > 0 && wh > 0 && launch.width <= 0) {
      model.settings().windowWidth = ww;
      model.settings().windowHeight = wh;
    }
    model.shutdown();
    model.scheduler().setWakeCallback({});  // no glfwPostEmptyEvent after the window is gone
    model.scheduler().waitIdle();
    ctx.waitIdle();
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
