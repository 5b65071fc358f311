// orogen render: render a terrain headless to a PNG (no display, no window system).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "app/commands.hpp"
#include "app/memory_check.hpp"
#include "app/document_args.hpp"
#include "core/evaluator.hpp"
#include "core/materials/materials.hpp"
#include "io/atomic_file.hpp"
#include "io/export.hpp"

#if defined(OROGEN_HAVE_RENDER)
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/headless.hpp"
#include "render/terrain_mesh.hpp"
#include "render/vk_check.hpp"
#include "tasks/render_document.hpp"
#endif

namespace orogen::app {
namespace {
namespace fs = std::filesystem;

struct RenderArgs {
  DocumentArgs doc;
  std::string output;
  int width = 1280;
  int height = 720;
  std::string camera;     // yaw,pitch,distance
  std::string shading;       // shading.mode (empty: the project's)
  bool wireframe = false;
  std::string exaggeration;  // shading.exaggeration (empty: the project's, or 1)
  std::vector<std::string> viewSets;  // --view GROUP.KEY=VALUE
  std::string heightmap;  // also write the heightmap here
  std::string meshResolution = "auto";
  bool stats = false;
  bool validate = false;
  int gpu = -1;
  int frames = -1;  // -1: 1, or 10 with --stats (the first frames compile shaders and warm memory on a CPU device)
  float meshErrorPixels = 0.0f;  // 0: render::kDefaultMaxErrorPixels
};

#if defined(OROGEN_HAVE_RENDER)
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

int run(const RenderArgs& a) {
  // The picture and --heightmap land together at the end, or neither does (a failed render keeps the files of
  // an earlier run).
  io::WriteBatch batch;
  // Check the flags before evaluating anything.
  if (a.output.empty()) return reportError(Error::usage("-o SHOT.png is required"));
  if (fs::path(a.output).extension() != ".png") return reportError(Error::usage("-o " + a.output + ": must be a .png file"));
  // Up to render::kMaxRenderSize (8192) a side; beyond the device's limits (or 2048) drawn in tiles.
  const int maxSize = int(render::kMaxRenderSize);
  if (a.width < 1 || a.width > maxSize)
    return reportError(Error::usage("--width " + std::to_string(a.width) + ": must be between 1 and " + std::to_string(maxSize)));
  if (a.height < 1 || a.height > maxSize)
    return reportError(Error::usage("--height " + std::to_string(a.height) + ": must be between 1 and " + std::to_string(maxSize)));
  // 0: the default (render::kDefaultMaxErrorPixels); NaN, infinities and negatives were taken as "default" or
  // as an infinitely coarse mesh.
  if (a.meshErrorPixels != 0.0f && !(a.meshErrorPixels > 0.0f && a.meshErrorPixels <= 1000.0f)) {
    char v[32];
    std::snprintf(v, sizeof v, "%g", double(a.meshErrorPixels));
    return reportError(Error::usage(std::string("--mesh-error ") + v + ": must be above 0 and at most 1000 (pixels; default 0.5)"));
  }
  const int frames = a.frames == -1 ? (a.stats ? 10 : 1) : a.frames;
  if (frames < 1 || frames > 1000) return reportError(Error::usage("--frames must be between 1 and 1000"));
  auto mesh = render::parseMeshResolution(a.meshResolution);
  if (!mesh) return reportError(Error::usage("--mesh-resolution " + mesh.error().message()));
  // View flags go through the view field table (core/view_settings.hpp), as the project file does.
  std::vector<std::pair<const ViewField*, std::string>> viewEdits;  // applied over the project's view below
  const auto viewFlag = [&](const std::string& flag, const char* field, const std::string& value) -> Status {
    const ViewField* f = findViewField(field);
    ViewSettings probe;
    if (auto st = setViewField(probe, *f, value); !st) return Error::usage(flag + " " + st.error().message());
    viewEdits.emplace_back(f, value);
    return {};
  };
  if (!a.shading.empty())
    if (auto st = viewFlag("--shading", "shading.mode", a.shading); !st) return reportError(st.error());
  if (!a.exaggeration.empty())
    if (auto st = viewFlag("--exaggeration", "shading.exaggeration", a.exaggeration); !st) return reportError(st.error());
  for (const std::string& s : a.viewSets) {
    const auto eq = s.find('=');
    const std::string name = s.substr(0, eq);
    if (eq == std::string::npos || !findViewField(name))
      return reportError(Error::usage("--view " + s + ": expected GROUP.KEY=VALUE with GROUP.KEY one of: " + viewFieldNames()));
    if (auto st = viewFlag("--view " + name + ":", name.c_str(), s.substr(eq + 1)); !st) return reportError(st.error());
  }
  if (!a.heightmap.empty()) {
    auto f = io::exportFormatFor(a.heightmap);
    if (!f) return reportError(Error::usage("--heightmap " + f.error().message()));
    if (auto st = checkWritable("--heightmap", a.heightmap); !st) return reportError(st.error());
  }
  // Before the device is chosen (its "using GPU" line): a folder that is not there is then the only line.
  if (auto st = checkWritable("-o", a.output); !st) return reportError(st.error());

  auto loaded = buildDocument(a.doc);
  if (!loaded) return reportError(loaded.error());
  printWarnings(*loaded);
  ViewSettings view = loaded->view ? *loaded->view : ViewSettings{};
  if (!a.camera.empty()) {
    if (auto st = tasks::parseCamera(a.camera, view.camera); !st) return reportError(st.error());
  }
  for (const auto& [field, value] : viewEdits) (void)setViewField(view, *field, value);  // checked above
  if (a.wireframe) view.wireframe = true;

  EvalOptions eo;
  eo.threads = loaded->threads;
  eo.outputs = tasks::renderOutputs(loaded->document);  // lakes and rivers, the layers' masks
  // The evaluation's own memory (app/memory_check.hpp); the mesh and textures come on top.
  if (auto st = checkMemory(loaded->document, eo, 0); !st) return reportError(st.error());
  const auto t0 = std::chrono::steady_clock::now();
  auto result = evaluate(loaded->document, eo);
  const double evaluateMs = msSince(t0);
  if (!result) return reportError(result.error());
  const Heightmap& map = *result->heightmap;
  if (!a.heightmap.empty()) {
    auto r = io::exportHeightmap(map, a.heightmap);
    if (!r) return reportError(r.error());
  }

  render::ContextOptions co;
  co.validation = a.validate;
  co.gpuIndex = a.gpu;
  auto ctx = render::Context::create(co);
  if (!ctx) return reportError(ctx.error());
  render::RenderRequest req =
      tasks::renderRequest(loaded->document, *result, 0, view, !a.camera.empty(), a.width, a.height, loaded->threads);
  req.mesh = *mesh;
  req.frames = frames;
  if (a.meshErrorPixels > 0.0f) req.maxErrorPixels = a.meshErrorPixels;
  const render::RenderResult rendered = render::renderOffscreen(**ctx, map, req);
  if (auto st = io::writeRgbaPng(a.output, int(rendered.image.width), int(rendered.image.height), rendered.image.rgba); !st) return reportError(st.error());
  if (a.stats) {
    std::ostringstream js;
    js.setf(std::ios::fixed);
    js.precision(2);
    js << "{\"evaluate_ms\":" << evaluateMs << ",\"mesh_ms\":" << rendered.meshMs << ",\"upload_ms\":" << rendered.uploadMs << ",\"lighting_ms\":" << rendered.lightingMs
       << ",\"render_ms\":" << rendered.renderMs << ",\"first_frame_ms\":" << rendered.firstFrameMs
       << ",\"frames\":" << frames << ",\"triangles\":" << rendered.triangles
       << ",\"mesh_error_m\":" << rendered.meshErrorMetres << ",\"tiles\":" << rendered.tiles << ",\"width\":" << a.width << ",\"height\":" << a.height
       << ",\"heightmap\":\"" << map.width() << "x" << map.height() << "\",\"device\":" << jsonString((*ctx)->deviceInfo().name)
       << "}";
    std::cout << js.str() << std::endl;
  }
  const bool validated = (*ctx)->validationEnabled();
  ctx->reset();  // destroy now so leak reports (if any) are counted below
  if (validated && render::Context::validationMessageCount() > 0)
    return reportError(Error(std::to_string(render::Context::validationMessageCount()) +
                             " Vulkan validation message(s) (see the 'vulkan:' lines above)"));
  if (auto st = batch.commit(); !st) return reportError(st.error());
  return 0;
}
#endif
}  // namespace

Subcommand addRenderCommand(CLI::App& root) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = root.add_subcommand("render", "Render a terrain headless to a PNG (no display needed)");
  addDocumentOptions(*cmd, args->doc);
  cmd->add_option("-o,--output", args->output, "Output PNG (exactly --width x --height pixels)");
  cmd->add_option("--width", args->width, "Image width in pixels (default 1280, at most 8192; drawn in tiles beyond 2048 or the GPU's limit)");
  cmd->add_option("--height", args->height, "Image height in pixels (default 720, at most 8192)");
  cmd->add_option("--camera", args->camera, "YAW,PITCH,DISTANCE: degrees, degrees, metres (0 = fit); default -45,35,0");
  cmd->add_option("--shading", args->shading, "Shading mode: " + findViewField("shading.mode")->allowedRange());
  cmd->add_flag("--wireframe", args->wireframe, "Overlay the drawn triangles");
  cmd->add_option("--exaggeration", args->exaggeration,
                  "Vertical exaggeration (default 1): " + findViewField("shading.exaggeration")->allowedRange());
  cmd->add_option("--view", args->viewSets,
                  "GROUP.KEY=VALUE: any view setting of the project file's <view> (e.g. sun.elevation=12, "
                  "shading.fog=0); repeatable. Fields: " + viewFieldNames())
      ->allow_extra_args(false);
  cmd->add_option("--heightmap", args->heightmap, "Also write the evaluated heightmap (any `generate -o` format)");
  cmd->add_option("--mesh-resolution", args->meshResolution,
                  "auto (error-bounded adaptive mesh, default), full (every sample) or N samples along X");
  cmd->add_flag("--stats", args->stats, "Print one JSON line: evaluate_ms, mesh_ms, render_ms, triangles, device");
  cmd->add_flag("--validate", args->validate, "Enable Vulkan validation (also OROGEN_VALIDATION=1); fails on any message");
  addGpuOption(*cmd, args->gpu);
  cmd->add_option("--frames", args->frames,
                  "Draw the frame N times and report the fastest render_ms (default 1; 10 with --stats, whose "
                  "first_frame_ms also counts shader compilation on a CPU device)");
  cmd->add_option("--mesh-error", args->meshErrorPixels,
                  "Adaptive mesh: max geometric error in pixels of the output at each point's distance (default 0.5)");
  return {cmd, [args]() -> int {
#if defined(OROGEN_HAVE_RENDER)
            try {
              return run(*args);
            } catch (const render::VulkanError& e) {
              return reportError(Error(e.what()));
            }
#else
            return reportError(Error("this orogen was built without the renderer (OROGEN_WITH_RENDER=OFF)"));
#endif
          }};
}

}  // namespace orogen::app
