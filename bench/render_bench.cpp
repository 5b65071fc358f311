// Renderer benchmarks on whatever Vulkan device is chosen (lavapipe here):
//   BM_BuildViewMesh       CPU RTIN build of the 1025² view mesh
//   BM_RebuildAndUpload    build + upload (textures, vertex/index buffers through staging), as on each edit
//   BM_Frame/adaptive|full one 1280x720 frame of the default view (counters: triangles; rmse vs full)
// Terrain: the default preset (io::kDefaultPreset, "alpine") at 1025², or a synthetic stand-in when
// OROGEN_BENCH_SYNTHETIC is set.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "core/evaluator.hpp"
#include "core/materials/materials.hpp"
#include "io/presets.hpp"
#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/headless.hpp"
#include "render/render_target.hpp"
#include "render/terrain_renderer.hpp"

namespace {
using namespace orogen;
using namespace orogen::render;

Heightmap syntheticTerrain(int size) {
  Heightmap map(size, size, WorldExtent{12000.0, 3000.0});
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double u = double(x) / (size - 1), v = double(y) / (size - 1);
      double h = 0.3, amp = 0.25, f = 3.0;
      for (int o = 0; o < 8; ++o, amp *= 0.5, f *= 2.03) h += amp * std::sin(u * f + o) * std::sin(v * f * 1.1 + 2 * o);
      map.at(x, y) = float(h);
    }
  return map;
}

const Heightmap& terrain() {
  static const Heightmap map = [] {
    auto project = std::getenv("OROGEN_BENCH_SYNTHETIC") ? Result<io::Project>(Error("synthetic requested"))
                                                         : io::loadPreset(io::kDefaultPreset);
    if (project.ok()) {
      project->document.terrain.width = project->document.terrain.height = 1025;
      auto r = evaluate(project->document);
      if (r.ok()) return Heightmap(*r->heightmap);
    }
    std::fprintf(stderr, "render_bench: default preset unavailable, using a synthetic terrain\n");
    return syntheticTerrain(1025);
  }();
  return map;
}

// The view mesh of the default 1280x720 view (as renderOffscreen / `orogen render` pick it).
MeshOptions defaultViewMesh(const Heightmap& map) {
  const ViewSettings view;
  const TerrainBounds b = terrainBounds(map, view.exaggeration);
  const float aspect = 1280.0f / 720.0f;
  return viewMeshOptions(resolveCamera(view.camera, b, aspect), b, aspect, 720, kDefaultMaxErrorPixels);
}

Context* context() {
  static std::unique_ptr<Context> ctx = [] {
    ContextOptions o;
    auto r = Context::create(o);
    if (!r) {
      std::fprintf(stderr, "render_bench: %s\n", r.error().describe().c_str());
      return std::unique_ptr<Context>();
    }
    return std::move(r.value());
  }();
  return ctx.get();
}

void BM_BuildViewMesh(benchmark::State& state) {
  const Heightmap& map = terrain();
  std::size_t tris = 0;
  for (auto _ : state) {
    MeshData m = buildTerrainMesh(map, defaultViewMesh(map));
    tris = m.triangleCount();
    benchmark::DoNotOptimize(m);
  }
  state.counters["triangles"] = double(tris);
}
BENCHMARK(BM_BuildViewMesh)->Unit(benchmark::kMillisecond);

void BM_RebuildAndUpload(benchmark::State& state) {
  Context* ctx = context();
  if (!ctx) return state.SkipWithError("no Vulkan device");
  const Heightmap& map = terrain();
  Heightmap other = map;  // alternate two terrains so the topology really changes every time
  for (float& h : other.data()) h *= 0.9f;
  TerrainRenderer r(*ctx);
  int i = 0;
  for (auto _ : state) {
    const TerrainUploadStats s = r.setTerrain((i++ & 1) ? other : map, defaultViewMesh(map), 1.0f);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_RebuildAndUpload)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Frame(benchmark::State& state) {
  Context* ctx = context();
  if (!ctx) return state.SkipWithError("no Vulkan device");
  const bool full = state.range(0) == 1;
  const Heightmap& map = terrain();
  TerrainRenderer r(*ctx);
  MeshOptions mesh = defaultViewMesh(map);
  if (full) mesh.mode = MeshOptions::Mode::Full;
  if (state.range(1) > 0) {  // a uniform bound in metres instead of the default view-dependent one
    mesh.maxErrorMetres = float(state.range(1));
    mesh.viewErrorPerMetre = 0.0f;
  }
  state.counters["error_m"] = mesh.maxErrorMetres;
  r.setTerrain(map, mesh, 1.0f);
  OffscreenTarget target(*ctx, 1280, 720);
  const ViewSettings view;
  for (auto _ : state) ctx->submitAndWait([&](VkCommandBuffer cmd) { r.record(cmd, target.target(), view); });
  state.counters["triangles"] = double(r.triangleCount());
  if (!full) {
    static Image reference;
    RenderRequest req;
    req.mesh.mode = MeshOptions::Mode::Full;
    if (reference.rgba.empty()) reference = renderOffscreen(*ctx, map, req).image;
    const Image mine{1280, 720, target.readback()};
    state.counters["rmse_vs_full"] = rmse(mine, reference);
  }
  state.SetLabel(full ? "full" : "adaptive");
}
BENCHMARK(BM_Frame)->Args({0, 0})->Args({1, 0})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

// The default view with the look the editor draws: sun shadows, ambient occlusion, the sky behind and as the
// haze, and four material layers' albedo (grass, rock, scree, snow, as alpine's). Arg: which parts are on (1
// shadows + AO, 2 sky, 4 layers; 7 all, 0 none: the palette without light textures, to compare in one run).
void BM_FrameLook(benchmark::State& state) {
  Context* ctx = context();
  if (!ctx) return state.SkipWithError("no Vulkan device");
  const Heightmap& map = terrain();
  TerrainRenderer r(*ctx);
  r.setTerrain(map, defaultViewMesh(map), 1.0f);
  ViewSettings view;
  const int parts = int(state.range(0));  // 1: shadows + AO, 2: sky, 4: layers
  const bool look = parts == 7;
  view.shadows = view.ambientOcclusion = (parts & 1) != 0;
  view.sky = (parts & 2) != 0;
  if (parts & 1) r.setLighting(TerrainRenderer::prepareLighting(map, LightingParams::of(view)));
  if (parts & 4) {
    std::vector<MaterialLayer> layers(4);
    layers[0].name = "grass", layers[0].colour = {0.28f, 0.42f, 0.18f};
    layers[1].name = "rock", layers[1].colour = {0.42f, 0.38f, 0.35f}, layers[1].slopeMinDegrees = 35.0f,
    layers[1].slopeSoftDegrees = 8.0f;
    layers[2].name = "scree", layers[2].colour = {0.55f, 0.52f, 0.48f}, layers[2].slopeMinDegrees = 25.0f,
    layers[2].slopeMaxDegrees = 35.0f, layers[2].slopeSoftDegrees = 5.0f, layers[2].noise = 0.5f;
    layers[3].name = "snow", layers[3].colour = {0.95f, 0.96f, 0.98f}, layers[3].heightMinMetres = 1800.0f,
    layers[3].heightSoftMetres = 200.0f;
    TerrainSettings t;
    t.maxHeightMetres = map.extent().maxHeightMetres;
    t.sizeMetres = map.extent().sizeMetres;
    const TerrainAlbedo a = TerrainRenderer::prepareAlbedo(map.width(), map.height(), materialAlbedo(layers, t, map, {}));
    r.setAlbedo(&a);
  }
  OffscreenTarget target(*ctx, 1280, 720);
  for (auto _ : state) ctx->submitAndWait([&](VkCommandBuffer cmd) { r.record(cmd, target.target(), view); });
  state.SetLabel(look ? "shadows+AO+sky+layers" : parts == 0 ? "palette, no light textures" : "part of the look");
}
BENCHMARK(BM_FrameLook)->Arg(0)->Arg(1)->Arg(2)->Arg(4)->Arg(7)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

// The light of a terrain change: sun shadows + ambient occlusion at the default view's settings (300 m AO
// radius), packed as the renderer's RG8 mip chain, on two threads.
void BM_PrepareLighting(benchmark::State& state) {
  const int n = int(state.range(0));
  static Heightmap big;
  const Heightmap& map = n == 1025 ? terrain() : (big.width() == n ? big : (big = terrain().resampled(n, n)));
  const LightingParams p = LightingParams::of(ViewSettings{});
  for (auto _ : state) benchmark::DoNotOptimize(TerrainRenderer::prepareLighting(map, p, 2).texels.data());
}
BENCHMARK(BM_PrepareLighting)->Arg(257)->Arg(1025)->Arg(4097)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

namespace {
// Fixed per-frame cost (fragment shading, clears) with a 2-triangle flat terrain filling about the same area.
void BM_FrameFlat(benchmark::State& state) {
  orogen::render::Context* ctx = context();
  if (!ctx) return state.SkipWithError("no Vulkan device");
  orogen::Heightmap map(1025, 1025, orogen::WorldExtent{12000.0, 3000.0}, 0.3f);
  orogen::render::TerrainRenderer r(*ctx);
  r.setTerrain(map, orogen::render::MeshOptions{}, 1.0f);
  orogen::render::OffscreenTarget target(*ctx, 1280, 720);
  orogen::ViewSettings view;
  view.smoothNormals = state.range(0) == 1;
  for (auto _ : state) ctx->submitAndWait([&](VkCommandBuffer cmd) { r.record(cmd, target.target(), view); });
}
BENCHMARK(BM_FrameFlat)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace
