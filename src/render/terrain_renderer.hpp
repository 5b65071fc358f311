// TerrainRenderer: draws one heightmap with the terrain pipeline (vertex -> geometry -> fragment shaders in
// shaders/) into any TargetPass (OffscreenTarget or Swapchain).
//
// Typical use (headless):
//   TerrainRenderer r(ctx);  r.setTerrain(map, MeshOptions{}, view.exaggeration);
//   OffscreenTarget t(ctx, 1280, 720);
//   ctx.submitAndWait([&](VkCommandBuffer cmd) { r.record(cmd, t.target(), view); });
//   auto rgba = t.readback();
// Editor: render on demand into an OffscreenTarget and show its colour image with ImGui::Image. To keep
// each UI frame short on a CPU renderer, split one picture across frames: frame 0 records
// record(cmd, target, view, {0, n}, /*clear=*/true), frame k records {k*n, n} with clear=false (same view!)
// until firstTriangle >= triangleCount(). Triangles are in a spatially coherent order (RTIN depth-first).
//
// Threads: the render thread only. setTerrain() waits for the queue to go idle (it replaces resources that
// earlier submissions may still read); record() only records, the caller submits.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "core/heightmap.hpp"
#include "core/view_settings.hpp"
#include "render/camera.hpp"
#include "render/gpu_resources.hpp"
#include "render/render_target.hpp"
#include "render/terrain_mesh.hpp"
#include "render/vk_handle.hpp"

namespace orogen::render {

class Context;

struct DrawRange {
  std::uint32_t firstTriangle = 0;
  std::uint32_t triangleCount = UINT32_MAX;  // clamped to what is left
};

struct TerrainUploadStats {
  double meshMs = 0.0;      // building the view mesh on the CPU
  double uploadMs = 0.0;    // normal/height textures + mesh buffers through staging, GPU copy included
  bool meshUploaded = false;  // false when the topology was unchanged (buffers reused)
  std::size_t triangles = 0;
};

// The CPU half of a terrain upload (gradient mip chain as half floats, height range, framing points), made
// by TerrainRenderer::prepareTextures on any thread so the render thread only copies it.
struct TerrainTextures {
  int width = 0, height = 0;
  std::vector<std::uint16_t> gradients;  // RG16F, all mip levels one after the other
  float minHeight = 0.0f, maxHeight = 0.0f;
  std::vector<glm::vec3> fitPoints;  // terrainFitPoints()
};

// What the lighting texture of a heightmap depends on (the sun only when shadows are on).
struct LightingParams {
  bool shadows = false, ambientOcclusion = false;
  float azimuthDegrees = 0.0f, elevationDegrees = 0.0f;  // shadows
  float aoRadiusMetres = 0.0f;                           // ambient occlusion
  float exaggeration = 1.0f;                             // heights as displayed
  bool any() const { return shadows || ambientOcclusion; }
  bool operator==(const LightingParams&) const = default;
  static LightingParams of(const ViewSettings& view);
};

// The CPU half of a lighting upload (core/lighting's sun shadow and ambient occlusion as an RG8 mip chain),
// made by TerrainRenderer::prepareLighting on any thread.
struct TerrainLighting {
  LightingParams params;
  int width = 0, height = 0;
  std::vector<std::uint8_t> texels;  // RG8, all mip levels one after the other; empty: none (lit, open sky)
};

// The material layers' colour (core/materials layerAlbedo) as an RGBA8 mip chain (TerrainRenderer::prepareAlbedo).
struct TerrainAlbedo {
  int width = 0, height = 0;
  std::vector<std::uint8_t> texels;
};

class TerrainRenderer {
 public:
  explicit TerrainRenderer(const Context& ctx);  // throws VulkanError (nothing leaks)
  ~TerrainRenderer();
  TerrainRenderer(const TerrainRenderer&) = delete;
  TerrainRenderer& operator=(const TerrainRenderer&) = delete;

  // Uploads the heightmap (height + gradient textures) and (re)builds the view mesh for `exaggeration`
  // (the adaptive mesh's error bound is in displayed metres). Index/vertex buffers are kept when the mesh
  // topology did not change (same size in Grid/Full modes; identical RTIN). Waits for the queue to be idle.
  TerrainUploadStats setTerrain(const Heightmap& map, const MeshOptions& mesh, float exaggeration);
  // Uploads a mesh built elsewhere (e.g. by buildTerrainMesh on a worker thread) with the heightmap.
  TerrainUploadStats setTerrain(const Heightmap& map, MeshData mesh);
  // The same with textures prepared on a worker thread (prepareTextures(map)): only copies here.
  TerrainUploadStats setTerrain(const Heightmap& map, MeshData mesh, const TerrainTextures& textures);
  // Thread-safe, pure CPU: what setTerrain would compute for `map`.
  static TerrainTextures prepareTextures(const Heightmap& map);

  // Replaces the heightmap's textures (prepareTextures(map) of a map of the current size) and keeps the mesh:
  // its vertices take the new heights from the texture and the fragment stage shades the new surface (its
  // ray correction covers the mesh's deviation from it, up to the correction limit), so an edit shows at full
  // resolution before a mesh for the new heights is built. nullopt (nothing changed) for another size or
  // before the first setTerrain(). Waits for the queue to be idle.
  std::optional<TerrainUploadStats> retexture(const Heightmap& map, const TerrainTextures& textures);
  // A brush stroke drawn live: takes `map`'s heights (a map of the current size) for samples [x0, x1) x [y0, y1)
  // and recomputes the gradient texels that depend on them, in place (terrain_region.cpp); the mesh, light,
  // albedo and height range stay. Its cost follows the region, not the map. The gradient mips above level 0 are
  // averaged from the kept half floats (a full upload averages floats: they may differ in the last bit). False
  // (nothing done) for another size or before the first setTerrain(). Waits for the queue to be idle.
  // stride > 1 (a power of two, the live preview of a big brush): the heights are still every sample's, but the
  // gradients are computed once per stride x stride block of the region grown to whole blocks (at the block's
  // first sample, from the samples a stride away) and the block filled with them, as are the mip levels up to
  // the stride's; the work that is per sample is then a copy. A later full upload restores the exact texels.
  bool updateRegion(const Heightmap& map, int x0, int y0, int x1, int y1, int stride = 1);
  // A paint stroke drawn live: the terrain is tinted red by `mask` (0..1, a map of the current size) over samples
  // [x0, x1) x [y0, y1) (terrain_region.cpp): an R8 texture of the map's size, made (cleared on the GPU) the first
  // time, then only the rectangle converted and copied, so the cost follows the region. clearTint() drops it for
  // the 1x1 "no tint" texture, which the fragment stage skips. A new heightmap size drops it too. False for
  // another size or before the first setTerrain(). Waits for the queue to be idle.
  bool updateTint(const Heightmap& mask, int x0, int y0, int x1, int y1);
  bool clearTint();  // true if a tint was there (the picture changes)
  bool hasTint() const { return tintImage_.width() > 1; }
  // Replaces only the mesh (same heightmap, e.g. a view-dependent mesh for a new camera): no texture upload.
  // Waits for the queue to be idle. Needs hasTerrain() and a mesh built for the current heightmap's size.
  TerrainUploadStats updateMesh(MeshData mesh);

  // Thread-safe, pure CPU: the lighting texture of `map` for `params` (empty texels when !params.any()).
  static TerrainLighting prepareLighting(const Heightmap& map, const LightingParams& params, int threads = 0);
  // Uploads lighting prepared for the current heightmap's size (waits for the queue to be idle): the surface
  // texture (gradients + light) is re-packed from the kept gradients; another size or empty texels: none (every
  // point lit, open sky). A new heightmap size drops it; a new heightmap of the same size keeps it (until
  // the caller gives the new one).
  void setLighting(const TerrainLighting& lighting);
  const LightingParams& lighting() const { return lighting_; }
  // Thread-safe, pure CPU: `rgb` (3 floats per sample, linear 0..1) of a width x height map as a texture.
  static TerrainAlbedo prepareAlbedo(int width, int height, std::span<const float> rgb);
  // Slope shading paints this albedo (the current heightmap's size; null or another size: the palette). A new
  // heightmap size drops it. Waits for the queue to be idle.
  void setAlbedo(const TerrainAlbedo* albedo);
  bool hasAlbedo() const { return hasAlbedo_; }

  // The terrain's sea (TerrainSettings::seaLevelMetres; nullopt: none), drawn as water where it is above
  // the surface. Takes effect with the next record().
  void setSeaLevel(std::optional<double> metres) { seaLevelMetres_ = metres; }
  // Lakes and rivers: a water-surface map (normalised heights, 0 where dry; waterSurface() of Document::waterSources()) of the
  // same size as the next setTerrain()'s heightmap, drawn as water where above the surface; null: none. Taken
  // with the next setTerrain() (a map of another size is ignored). The heights texture then holds it as a
  // second channel (RG32F instead of R32F).
  void setWaterLevels(std::shared_ptr<const Heightmap> water) { water_ = std::move(water); }

  bool hasTerrain() const { return triangleCount() > 0; }
  std::size_t triangleCount() const { return mesh_.triangleCount(); }
  const MeshData& mesh() const { return mesh_; }
  // Bounds of the current terrain displayed with `exaggeration`.
  TerrainBounds bounds(float exaggeration) const;
  // The camera the renderer will use for `view` at this aspect (fitted when view.camera.distance <= 0).
  OrbitCamera resolvedCamera(const ViewSettings& view, float aspect) const;

  // Records a whole pass: uniform update (outside any render pass), begin `clear ? clearPass : loadPass`
  // (clear colour = palette background, depth 1), the triangles of `range`, end. Needs hasTerrain().
  // `region` (within the target): only those pixels are cleared (if `clear`) and drawn; the rest of the
  // target keeps its colour and depth (a partial redraw where the terrain changed).
  void record(VkCommandBuffer cmd, const TargetPass& target, const ViewSettings& view, DrawRange range = {},
              bool clear = true, const VkRect2D* region = nullptr);
  // Creates (compiles) the pipelines for `target`'s formats now instead of in the first record().
  void preparePipelines(const TargetPass& target) { pipelinesFor(target.colorFormat, target.depthFormat); }
  void preparePipelines(VkFormat color, VkFormat depth) { pipelinesFor(color, depth); }
  // The two halves of record(), for callers that begin the render pass themselves (after recordUniforms).
  void recordUniforms(VkCommandBuffer cmd, const TargetPass& target, const ViewSettings& view);
  void recordDraw(VkCommandBuffer cmd, const TargetPass& target, const ViewSettings& view, DrawRange range = {},
                  const VkRect2D* region = nullptr);

 private:
  std::optional<double> seaLevelMetres_;
  std::shared_ptr<const Heightmap> water_;
  bool heightsHaveWater_ = false;  // heights_ is RG32F (height, water level)
  LightingParams lighting_;        // the light in the surface texture (none: lit, open sky)
  // CPU copies of the surface texture's two halves (RGBA16F: the gradients and the light), so a new light
  // re-packs it without recomputing the gradients: the RG16F gradient mip chain and the RG8 light chain.
  std::vector<std::uint16_t> gradHalves_;
  // updateRegion()'s stride > 1: the level-0 gradients of [x0, x1) x [y0, y1) (whole blocks) per block.
  void fillBlockGradients(const Heightmap& map, int x0, int y0, int x1, int y1, int stride, float scale, float spacing);
  std::vector<std::uint8_t> lightTexels_;
  static VkDeviceSize surfaceBytes(int width, int height);  // the RGBA16F chain
  // Records the copy of a whole mip chain (levels one after the other from `offset`, tightly packed) into
  // `image`, from UNDEFINED to SHADER_READ_ONLY_OPTIMAL.
  static void recordMipChainCopy(VkCommandBuffer cmd, VkBuffer buffer, VkDeviceSize offset, const GpuImage& image,
                                 int bytesPerTexel);
  void writeSurface(std::uint16_t* out) const;            // surfaceBytes() bytes
  bool hasAlbedo_ = false;
  GpuImage tintImage_;  // R8: the live paint stroke's mask (1x1: none)
  void copyTint(const Heightmap& mask, int x0, int y0, int x1, int y1);
  void resetTint();  // the 1x1 "no tint" texture
  // Uploads `texels` (a mip chain of `bytesPerTexel` texels) into `image` (made anew for another size or
  // format) and rebinds the set; empty texels: the 1x1 `fallback` texel.
  void uploadTexture(GpuImage& image, VkFormat format, int width, int height, int bytesPerTexel,
                     const std::vector<std::uint8_t>& texels, const std::uint8_t* fallback);
  void bindSet();  // writes every binding of set_ (after an image was replaced)
  UniquePipeline createSkyPipeline(VkRenderPass pass);
  struct Pipelines {
    UniqueRenderPass compatPass;
    UniquePipeline solid;
    UniquePipeline lines;  // polygonMode LINE overlay, if fillModeNonSolid
    UniquePipeline sky;    // the sky behind the terrain (a triangle at the far plane)
  };
  const Pipelines& pipelinesFor(VkFormat color, VkFormat depth);
  UniquePipeline createPipeline(VkRenderPass pass, bool lines, bool sky = false);
  // mesh: null keeps the current one.
  TerrainUploadStats upload(const Heightmap& map, MeshData* mesh, const TerrainTextures* prepared);
  // The height range and framing points of `map` into `t` (everything but the gradients).
  static void describe(const Heightmap& map, TerrainTextures& t);
  // Writes the gradient mip chain of `map` as half floats to `out` (textureBytes() bytes; scratch reused).
  static void fillGradients(const Heightmap& map, std::uint16_t* out, std::vector<float>& level,
                            std::vector<float>& next);
  // Records the copies of staging_ (gradient mips from offset 0, then the heights) into the textures.
  void recordTextureCopies(VkCommandBuffer cmd, int width, int height);
  static VkDeviceSize textureBytes(int width, int height);
  // Stages and records the copy of `mesh`'s buffers (growing them as needed) at `offset` in staging_.
  void uploadMesh(VkCommandBuffer cmd, const MeshData& mesh, VkDeviceSize offset);

  const Context& ctx_;
  // Owners: destroyed in reverse declaration order after ~TerrainRenderer waited for the device.
  UniqueDescriptorSetLayout setLayout_;
  UniquePipelineLayout layout_;
  UniqueDescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // freed with pool_
  UniqueSampler sampler_;        // nearest: heights (texelFetch)
  UniqueSampler linearSampler_;  // trilinear: the gradient mip chain
  UniqueShaderModule vert_, geom_, frag_, skyVert_, skyFrag_;
  std::map<std::pair<VkFormat, VkFormat>, Pipelines> pipelines_;
  GpuBuffer uniforms_;
  GpuImage heights_, gradients_, albedoImage_;  // gradients_: RGBA16F (dh/dx, dh/dz, sun, AO) mips
  GpuBuffer vertices_, indices_;
  GpuBuffer staging_;  // kept between uploads (grows)
  std::vector<float> gradLevel_, gradNext_;  // CPU scratch for the gradient mips (reused: no page faults)
  MeshData mesh_;
  WorldExtent extent_;
  int mapWidth_ = 0, mapHeight_ = 0;
  float minHeight_ = 0.0f, maxHeight_ = 0.0f;
  std::vector<glm::vec3> fitPoints_;  // normalised heights (terrainFitPoints)
};

}  // namespace orogen::render
