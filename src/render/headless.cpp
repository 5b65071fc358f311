#include "render/headless.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>

#include "render/camera.hpp"
#include "render/context.hpp"
#include "render/render_target.hpp"
#include "render/terrain_renderer.hpp"

namespace orogen::render {

namespace {

// The side of the tiles: the request's, or automatic (at most kAutoTileSize); never beyond what the device
// allows for an image and a framebuffer.
std::uint32_t tileSizeFor(const Context& ctx, std::uint32_t requested) {
  VkPhysicalDeviceProperties props{};
  vkGetPhysicalDeviceProperties(ctx.physicalDevice(), &props);
  const VkPhysicalDeviceLimits& l = props.limits;
  const std::uint32_t device = std::min({l.maxImageDimension2D, l.maxFramebufferWidth, l.maxFramebufferHeight});
  return std::max(1u, std::min(requested > 0 ? requested : kAutoTileSize, device));
}

}  // namespace

RenderResult renderOffscreen(const Context& ctx, const Heightmap& map, const RenderRequest& request) {
  assert(request.width >= 1 && request.height >= 1 && request.width <= kMaxRenderSize &&
         request.height <= kMaxRenderSize && "renderOffscreen: picture size out of range (1..kMaxRenderSize)");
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
  const auto tl = std::chrono::steady_clock::now();
  renderer.setLighting(TerrainRenderer::prepareLighting(map, LightingParams::of(request.view)));
  result.lightingMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tl).count();
  if (request.albedo) {
    const TerrainAlbedo a = TerrainRenderer::prepareAlbedo(map.width(), map.height(), *request.albedo);
    renderer.setAlbedo(&a);
  }
  result.meshMs = up.meshMs;
  result.uploadMs = up.uploadMs;
  result.triangles = up.triangles;
  const std::uint32_t tileLimit = tileSizeFor(ctx, request.maxTileSize);
  const std::uint32_t tileW = std::min(request.width, tileLimit), tileH = std::min(request.height, tileLimit);
  const bool tiled = tileW < request.width || tileH < request.height;
  OffscreenTarget target(ctx, tileW, tileH);
  renderer.preparePipelines(target.target());  // shader compilation is not part of the frame time
  result.image.width = request.width;
  result.image.height = request.height;
  if (tiled) result.image.rgba.resize(std::size_t(request.width) * request.height * 4);
  // A frame: every tile once (tiles are read back as they are drawn; readbacks are not timed).
  std::vector<std::uint8_t> pixels;
  const auto frame = [&] {
    double ms = 0.0;
    int tiles = 0;
    for (std::uint32_t oy = 0; oy < request.height; oy += tileH)
      for (std::uint32_t ox = 0; ox < request.width; ox += tileW) {
        TargetPass pass = target.target();
        if (tiled) {
          pass.picture = {request.width, request.height};
          pass.tileOffset = {std::int32_t(ox), std::int32_t(oy)};
        }
        const auto t0 = std::chrono::steady_clock::now();
        ctx.submitAndWait([&](VkCommandBuffer cmd) { renderer.record(cmd, pass, request.view); });
        ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        ++tiles;
        if (!tiled) continue;
        pixels = target.readback();
        const std::uint32_t w = std::min(tileW, request.width - ox), h = std::min(tileH, request.height - oy);
        for (std::uint32_t y = 0; y < h; ++y)
          std::memcpy(result.image.rgba.data() + (std::size_t(oy + y) * request.width + ox) * 4,
                      pixels.data() + std::size_t(y) * tileW * 4, std::size_t(w) * 4);
      }
    result.tiles = tiles;
    return ms;
  };
  double best = 1e30;
  for (int i = 0; i < std::max(1, request.frames); ++i) {
    const double ms = frame();
    if (i == 0) result.firstFrameMs = ms;
    best = std::min(best, ms);
  }
  result.renderMs = best;
  if (!tiled) result.image.rgba = target.readback();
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
