#include "render/headless.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/render_target.hpp"
#include "render/terrain_renderer.hpp"

namespace orogen::render {

RenderResult renderOffscreen(const Context& ctx, const Heightmap& map, const RenderRequest& request) {
  RenderResult result;
  TerrainRenderer renderer(ctx);
  renderer.setSeaLevel(request.seaLevelMetres);
  renderer.setWaterLevels(request.water);
  MeshOptions mesh = request.mesh;
  if (mesh.mode == MeshOptions::Mode::Adaptive && mesh.maxErrorMetres <= 0.0f) {
    const float aspect = float(request.width) / float(std::max(request.height, 1u));
    const TerrainBounds b = terrainBounds(map, request.view.exaggeration);
    mesh = viewMeshOptions(resolveCamera(request.view.camera, b, aspect), b, aspect, request.height,
                           request.maxErrorPixels);
  }
  result.meshErrorMetres = mesh.mode == MeshOptions::Mode::Adaptive ? mesh.maxErrorMetres : 0.0f;
  const TerrainUploadStats up = renderer.setTerrain(map, mesh, request.view.exaggeration);
  result.meshMs = up.meshMs;
  result.uploadMs = up.uploadMs;
  result.triangles = up.triangles;
  OffscreenTarget target(ctx, request.width, request.height);
  renderer.preparePipelines(target.target());  // shader compilation is not part of the frame time
  double best = 1e30;
  for (int i = 0; i < std::max(1, request.frames); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    ctx.submitAndWait([&](VkCommandBuffer cmd) { renderer.record(cmd, target.target(), request.view); });
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (i == 0) result.firstFrameMs = ms;
    best = std::min(best, ms);
  }
  result.renderMs = best;
  result.image.width = request.width;
  result.image.height = request.height;
  result.image.rgba = target.readback();
  return result;
}

double rmse(const Image& a, const Image& b) {
  assert(a.width == b.width && a.height == b.height && "rmse: images differ in size");
  double sum = 0.0;
  const std::size_t n = std::size_t(a.width) * a.height;
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const double d = double(a.rgba[i * 4 + std::size_t(c)]) - double(b.rgba[i * 4 + std::size_t(c)]);
      sum += d * d;
    }
  return n ? std::sqrt(sum / double(n * 3)) : 0.0;
}

}  // namespace orogen::render
