#include "render/terrain_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include <glm/gtc/packing.hpp>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#include "core/shading.hpp"
#include "render/context.hpp"
#include "render/vk_check.hpp"

// SPIR-V compiled from shaders/ at build time (glslangValidator --vn).
#include <cstdint>
#include "sky_frag.spv.h"
#include "sky_vert.spv.h"
#include "terrain_frag.spv.h"
#include "terrain_frag_bary.spv.h"
#include "terrain_geom.spv.h"
#include "terrain_geom_bary.spv.h"
#include "terrain_vert.spv.h"

namespace orogen::render {
namespace {

// std140 twin of shaders/common.glsl's TerrainUniforms.
struct TerrainUniforms {
  glm::mat4 viewProj;
  glm::vec4 eye, terrain, grid, sun, fog, thresholds, misc;
  glm::vec4 rock, grass, dirt, sand, snow, background, wire;
  glm::vec4 sunColour, ambientColour, skyHorizon, skyZenith, skyGround;
  glm::mat4 invViewProj;
};
static_assert(sizeof(TerrainUniforms) % 16 == 0);

glm::vec4 rgb(const Rgb& c, float a = 1.0f) { return {c[0], c[1], c[2], a}; }

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

UniqueShaderModule makeModule(VkDevice d, const std::uint32_t* code, std::size_t bytes) {
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = bytes;
  info.pCode = code;
  return createDeviceHandle<UniqueShaderModule>(d, vkCreateShaderModule, info, "vkCreateShaderModule (terrain)");
}

}  // namespace

TerrainRenderer::TerrainRenderer(const Context& ctx) : ctx_(ctx) {
  const VkDevice d = ctx.device();
  VkDescriptorSetLayoutBinding bindings[5]{};
  bindings[0] = {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                 VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[1] = {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                 nullptr};
  bindings[2] = {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[3] = {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[4] = {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo sl{};
  sl.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  sl.bindingCount = 5;
  sl.pBindings = bindings;
  setLayout_ = createDeviceHandle<UniqueDescriptorSetLayout>(d, vkCreateDescriptorSetLayout, sl,
                                                             "vkCreateDescriptorSetLayout (terrain)");
  VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(std::int32_t)};
  VkPipelineLayoutCreateInfo pl{};
  pl.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  pl.setLayoutCount = 1;
  pl.pSetLayouts = setLayout_.address();
  pl.pushConstantRangeCount = 1;
  pl.pPushConstantRanges = &push;
  layout_ = createDeviceHandle<UniquePipelineLayout>(d, vkCreatePipelineLayout, pl, "vkCreatePipelineLayout (terrain)");
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}, {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4}};
  VkDescriptorPoolCreateInfo dp{};
  dp.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  dp.maxSets = 1;
  dp.poolSizeCount = 2;
  dp.pPoolSizes = sizes;
  pool_ = createDeviceHandle<UniqueDescriptorPool>(d, vkCreateDescriptorPool, dp, "vkCreateDescriptorPool (terrain)");
  VkDescriptorSetAllocateInfo da{};
  da.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  da.descriptorPool = pool_.get();
  da.descriptorSetCount = 1;
  da.pSetLayouts = setLayout_.address();
  const VkResult ar = tryCreate("vkAllocateDescriptorSets (terrain)", [&] { return vkAllocateDescriptorSets(d, &da, &set_); });
  if (ar != VK_SUCCESS) throw VulkanError(ar, "vkAllocateDescriptorSets (terrain)", __FILE__, __LINE__);
  VkSamplerCreateInfo si{};
  si.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  si.magFilter = VK_FILTER_NEAREST;
  si.minFilter = VK_FILTER_NEAREST;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  si.maxLod = 0.0f;
  sampler_ = createDeviceHandle<UniqueSampler>(d, vkCreateSampler, si, "vkCreateSampler (heights)");
  si.magFilter = VK_FILTER_LINEAR;
  si.minFilter = VK_FILTER_LINEAR;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  si.maxLod = VK_LOD_CLAMP_NONE;
  linearSampler_ = createDeviceHandle<UniqueSampler>(d, vkCreateSampler, si, "vkCreateSampler (gradients)");
  vert_ = makeModule(d, terrain_vert_spv, sizeof(terrain_vert_spv));
  if (ctx.deviceInfo().fillModeNonSolid) {  // wireframe as a polygonMode LINE pass
    geom_ = makeModule(d, terrain_geom_spv, sizeof(terrain_geom_spv));
    frag_ = makeModule(d, terrain_frag_spv, sizeof(terrain_frag_spv));
  } else {  // wireframe from barycentrics
    geom_ = makeModule(d, terrain_geom_bary_spv, sizeof(terrain_geom_bary_spv));
    frag_ = makeModule(d, terrain_frag_bary_spv, sizeof(terrain_frag_bary_spv));
  }
  skyVert_ = makeModule(d, sky_vert_spv, sizeof(sky_vert_spv));
  skyFrag_ = makeModule(d, sky_frag_spv, sizeof(sky_frag_spv));
  uniforms_ = GpuBuffer(ctx, sizeof(TerrainUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        false);
  setAlbedo(nullptr);  // the palette until layers come
  resetTint();  // no live paint stroke
}

TerrainRenderer::~TerrainRenderer() {
  vkDeviceWaitIdle(ctx_.device());  // then the members destroy themselves
}

UniquePipeline TerrainRenderer::createSkyPipeline(VkRenderPass pass) { return createPipeline(pass, false, true); }

UniquePipeline TerrainRenderer::createPipeline(VkRenderPass pass, bool lines, bool sky) {
  VkPipelineShaderStageCreateInfo stages[3]{};
  const VkShaderStageFlagBits bits[3] = {VK_SHADER_STAGE_VERTEX_BIT, VK_SHADER_STAGE_GEOMETRY_BIT, VK_SHADER_STAGE_FRAGMENT_BIT};
  const VkShaderModule mods[3] = {vert_.get(), geom_.get(), frag_.get()};
  const std::uint32_t stageCount = sky ? 2 : 3;
  for (int i = 0; i < 3; ++i) {
    stages[i].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[i].stage = bits[i];
    stages[i].module = mods[i];
    stages[i].pName = "main";
  }
  if (sky) {  // vertex + fragment only, no vertex input: a triangle over the target
    stages[0].module = skyVert_.get();
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = skyFrag_.get();
  }
  VkVertexInputBindingDescription binding{0, 2 * sizeof(std::uint16_t), VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription attr{0, 0, VK_FORMAT_R16G16_UINT, 0};
  VkPipelineVertexInputStateCreateInfo vi{};
  vi.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  vi.vertexBindingDescriptionCount = sky ? 0 : 1;
  vi.pVertexBindingDescriptions = &binding;
  vi.vertexAttributeDescriptionCount = sky ? 0 : 1;
  vi.pVertexAttributeDescriptions = &attr;
  VkPipelineInputAssemblyStateCreateInfo ia{};
  ia.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo vp{};
  vp.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{};
  rs.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
  rs.polygonMode = lines ? VK_POLYGON_MODE_LINE : VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  if (lines) {  // pull the lines towards the eye so they win against the solid surface they lie on
    rs.depthBiasEnable = VK_TRUE;
    rs.depthBiasConstantFactor = -2.0f;
    rs.depthBiasSlopeFactor = -1.0f;
  }
  VkPipelineMultisampleStateCreateInfo ms{};
  ms.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{};
  ds.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
  ds.depthTestEnable = VK_TRUE;
  ds.depthWriteEnable = lines || sky ? VK_FALSE : VK_TRUE;
  ds.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo cb{};
  cb.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
  cb.attachmentCount = 1;
  cb.pAttachments = &blend;
  const VkDynamicState dyn[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dy{};
  dy.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
  dy.dynamicStateCount = 2;
  dy.pDynamicStates = dyn;
  VkGraphicsPipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  info.stageCount = stageCount;
  info.pStages = stages;
  info.pVertexInputState = &vi;
  info.pInputAssemblyState = &ia;
  info.pViewportState = &vp;
  info.pRasterizationState = &rs;
  info.pMultisampleState = &ms;
  info.pDepthStencilState = &ds;
  info.pColorBlendState = &cb;
  info.pDynamicState = &dy;
  info.layout = layout_.get();
  info.renderPass = pass;
  const VkDevice d = ctx_.device();
  return createHandle<UniquePipeline>(d, sky ? "vkCreateGraphicsPipelines (sky)"
                                         : lines ? "vkCreateGraphicsPipelines (terrain lines)"
                                                 : "vkCreateGraphicsPipelines (terrain)",
                                      [&](VkPipeline* out) {
                                        return vkCreateGraphicsPipelines(d, VK_NULL_HANDLE, 1, &info, nullptr, out);
                                      });
}

const TerrainRenderer::Pipelines& TerrainRenderer::pipelinesFor(VkFormat color, VkFormat depth) {
  auto it = pipelines_.find({color, depth});
  if (it != pipelines_.end()) return it->second;
  Pipelines p;  // on a failure part-way its destructor releases what was made
  p.compatPass = createRenderPass(ctx_.device(), color, depth, true, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  p.solid = createPipeline(p.compatPass.get(), false);
  if (ctx_.deviceInfo().fillModeNonSolid) p.lines = createPipeline(p.compatPass.get(), true);
  p.sky = createSkyPipeline(p.compatPass.get());
  return pipelines_.emplace(std::make_pair(color, depth), std::move(p)).first->second;
}

TerrainBounds TerrainRenderer::bounds(float exaggeration) const {
  const float scale = float(extent_.maxHeightMetres) * exaggeration;
  float y0 = minHeight_ * scale, y1 = maxHeight_ * scale;
  if (y0 > y1) std::swap(y0, y1);
  if (y1 - y0 < 1e-3f) y1 = y0 + 1e-3f;
  const float spacing = mapWidth_ > 1 ? float(extent_.sizeMetres) / float(mapWidth_ - 1) : 1.0f;
  const float hx = 0.5f * float(extent_.sizeMetres), hz = 0.5f * spacing * float(std::max(mapHeight_ - 1, 1));
  TerrainBounds b{{-hx, y0, -hz}, {hx, y1, hz}, fitPoints_};
  for (glm::vec3& p : b.fitPoints) p.y *= scale;
  return b;
}

OrbitCamera TerrainRenderer::resolvedCamera(const ViewSettings& view, float aspect) const {
  return resolveCamera(view.camera, bounds(view.exaggeration), aspect);
}

TerrainUploadStats TerrainRenderer::setTerrain(const Heightmap& map, const MeshOptions& mesh, float exaggeration) {
  const auto t0 = std::chrono::steady_clock::now();
  MeshData data = buildTerrainMesh(map, mesh, exaggeration);
  const double meshMs = msSince(t0);
  TerrainUploadStats s = setTerrain(map, std::move(data));
  s.meshMs = meshMs;
  return s;
}

namespace {
// Converts n floats to IEEE half floats (round to nearest even): F16C where the CPU has it.
#if defined(__x86_64__) || defined(__i386__)
__attribute__((target("avx,f16c"))) void packHalvesF16C(const float* src, std::uint16_t* dst, std::size_t n) {
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8)
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), _mm256_cvtps_ph(_mm256_loadu_ps(src + i), _MM_FROUND_TO_NEAREST_INT));
  for (; i < n; ++i) dst[i] = std::uint16_t(glm::packHalf1x16(src[i]));
}
#endif
void packHalves(const float* src, std::uint16_t* dst, std::size_t n) {
#if defined(__x86_64__) || defined(__i386__)
  static const bool f16c = __builtin_cpu_supports("f16c");
  if (f16c) return packHalvesF16C(src, dst, n);
#endif
  for (std::size_t i = 0; i < n; ++i) dst[i] = std::uint16_t(glm::packHalf1x16(src[i]));
}

// Buffers grow with headroom: a slightly bigger mesh next time must not mean a fresh allocation (on a CPU
// device every fresh page of it is faulted in again on first use, ~10 ms per 10 MB here).
VkDeviceSize grown(VkDeviceSize bytes) { return bytes + bytes / 2; }

std::uint32_t mipCount(int w, int h) {
  std::uint32_t n = 1;
  while ((w > 1 || h > 1)) {
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
    ++n;
  }
  return n;
}
}  // namespace

VkDeviceSize TerrainRenderer::textureBytes(int w, int h) {
  VkDeviceSize bytes = 0;
  for (std::uint32_t l = 0, n = mipCount(w, h); l < n; ++l, w = std::max(1, w / 2), h = std::max(1, h / 2))
    bytes += VkDeviceSize(w) * VkDeviceSize(h) * 4;  // R16G16_SFLOAT gradients
  return bytes;
}

void TerrainRenderer::fillGradients(const Heightmap& map, std::uint16_t* out, std::vector<float>& level,
                                    std::vector<float>& next) {
  const int w = map.width(), h = map.height();
  auto* base = reinterpret_cast<std::uint8_t*>(out);
  // Level 0: central differences (one-sided at the edges, as core/normals.cpp) in metres per metre; each
  // further level is a 2x2 box average, so distant terrain is shaded with its filtered normal (no sparkle).
  level.resize(map.sampleCount() * 2);
  const float scale = float(map.extent().maxHeightMetres), spacing = float(map.spacingMetres());
  for (int y = 0; y < h; ++y) {
    const int y0 = std::max(0, y - 1), y1 = std::min(h - 1, y + 1);
    const float* r = map.row(y);
    const float* r0 = map.row(y0);
    const float* r1 = map.row(y1);
    const float invZ = scale / (float(y1 - y0) * spacing);
    const float invX = scale / (2.0f * spacing), invEdge = scale / spacing;
    float* out = level.data() + std::size_t(y) * std::size_t(w) * 2;
    if (w == 1) {
      out[0] = 0.0f;
      out[1] = (r1[0] - r0[0]) * invZ;
      continue;
    }
    out[0] = (r[1] - r[0]) * invEdge;
    for (int x = 1; x + 1 < w; ++x) out[2 * x] = (r[x + 1] - r[x - 1]) * invX;
    out[2 * (w - 1)] = (r[w - 1] - r[w - 2]) * invEdge;
    for (int x = 0; x < w; ++x) out[2 * x + 1] = (r1[x] - r0[x]) * invZ;
  }
  const std::uint32_t levels = mipCount(w, h);
  VkDeviceSize offset = 0;
  int lw = w, lh = h;
  for (std::uint32_t l = 0; l < levels; ++l) {
    packHalves(level.data(), reinterpret_cast<std::uint16_t*>(base + offset), std::size_t(lw) * std::size_t(lh) * 2);
    offset += VkDeviceSize(lw) * VkDeviceSize(lh) * 4;
    if (l + 1 == levels) break;
    const int nw = std::max(1, lw / 2), nh = std::max(1, lh / 2);
    next.resize(std::size_t(nw) * std::size_t(nh) * 2);
    for (int y = 0; y < nh; ++y) {
      // 2x2 boxes (the last row/column repeats where a side is 1 sample long).
      const float* ra = level.data() + std::size_t(std::min(2 * y, lh - 1)) * std::size_t(lw) * 2;
      const float* rb = level.data() + std::size_t(std::min(2 * y + 1, lh - 1)) * std::size_t(lw) * 2;
      float* o = next.data() + std::size_t(y) * std::size_t(nw) * 2;
      const std::size_t dx = lw > 1 ? 2 : 0;
      for (int x = 0; x < nw; ++x) {
        const std::size_t i = std::size_t(lw > 1 ? 2 * x : 0) * 2;
        o[2 * x] = 0.25f * (ra[i] + ra[i + dx] + rb[i] + rb[i + dx]);
        o[2 * x + 1] = 0.25f * (ra[i + 1] + ra[i + dx + 1] + rb[i + 1] + rb[i + dx + 1]);
      }
    }
    level.swap(next);
    lw = nw;
    lh = nh;
  }
}

void TerrainRenderer::recordTextureCopies(VkCommandBuffer cmd, int w, int h) {
  // staging_: the surface mip chain (gradients with the light, RGBA16F: writeSurface) from offset 0, then the
  // heights (with the water levels interleaved when the texture is RG32F: rows are tightly packed in the image's
  // format).
  const VkDeviceSize gradBytes = surfaceBytes(w, h);
  GpuBuffer& staging = staging_;
  recordMipChainCopy(cmd, staging.handle(), 0, gradients_, 8);
  transitionImage(cmd, heights_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  VkBufferImageCopy hr{};
  hr.bufferOffset = gradBytes;
  hr.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  hr.imageExtent = {std::uint32_t(w), std::uint32_t(h), 1};
  vkCmdCopyBufferToImage(cmd, staging.handle(), heights_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &hr);
  transitionImage(cmd, heights_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

void TerrainRenderer::uploadMesh(VkCommandBuffer cmd, const MeshData& mesh, VkDeviceSize offset) {
  // Callers make staging_ large enough: vertices at `offset`, indices after them (16-byte aligned).
  const VkDeviceSize vBytes = mesh.vertices.size() * sizeof(std::uint16_t);
  const VkDeviceSize iBytes = mesh.indices.size() * sizeof(std::uint32_t);
  const VkDeviceSize iOffset = (offset + vBytes + 15) & ~VkDeviceSize(15);
  std::memcpy(static_cast<std::uint8_t*>(staging_.mapped()) + offset, mesh.vertices.data(), vBytes);
  std::memcpy(static_cast<std::uint8_t*>(staging_.mapped()) + iOffset, mesh.indices.data(), iBytes);
  if (vertices_.size() < vBytes)
    vertices_ = GpuBuffer(ctx_, grown(vBytes), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
  if (indices_.size() < iBytes)
    indices_ = GpuBuffer(ctx_, grown(iBytes), VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
  VkBufferCopy v{offset, 0, vBytes}, i{iOffset, 0, iBytes};
  vkCmdCopyBuffer(cmd, staging_.handle(), vertices_.handle(), 1, &v);
  vkCmdCopyBuffer(cmd, staging_.handle(), indices_.handle(), 1, &i);
  bufferBarrier(cmd, vertices_.handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_VERTEX_INPUT_BIT);
  bufferBarrier(cmd, indices_.handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_INDEX_READ_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_VERTEX_INPUT_BIT);
}

TerrainUploadStats TerrainRenderer::updateMesh(MeshData mesh) {
  const auto t0 = std::chrono::steady_clock::now();
  TerrainUploadStats s;
  if (mesh.mapWidth != mapWidth_ || mesh.mapHeight != mapHeight_ || mesh.indices.empty()) {
    s.triangles = mesh_.triangleCount();
    return s;  // not for this heightmap: keep what is there
  }
  ctx_.waitIdle();
  const bool same = mesh.vertices == mesh_.vertices && mesh.indices == mesh_.indices;
  if (!same) {
    const VkDeviceSize bytes = mesh.vertices.size() * sizeof(std::uint16_t) + 16 + mesh.indices.size() * sizeof(std::uint32_t);
    if (staging_.size() < bytes) staging_ = GpuBuffer(ctx_, grown(bytes), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    ctx_.submitAndWait([&](VkCommandBuffer cmd) { uploadMesh(cmd, mesh, 0); });
    mesh_ = std::move(mesh);
  }
  s.meshUploaded = !same;
  s.triangles = mesh_.triangleCount();
  s.uploadMs = msSince(t0);
  return s;
}

TerrainTextures TerrainRenderer::prepareTextures(const Heightmap& map) {
  TerrainTextures t;
  t.width = map.width();
  t.height = map.height();
  t.gradients.resize(std::size_t(textureBytes(t.width, t.height) / sizeof(std::uint16_t)));
  thread_local std::vector<float> level, next;  // scratch reused across calls on this thread
  fillGradients(map, t.gradients.data(), level, next);
  describe(map, t);
  return t;
}

void TerrainRenderer::describe(const Heightmap& map, TerrainTextures& t) {
  const auto [mn, mx] = std::minmax_element(map.data().begin(), map.data().end());
  t.minHeight = *mn;
  t.maxHeight = *mx;
  t.fitPoints = terrainFitPoints(map);
}

TerrainUploadStats TerrainRenderer::setTerrain(const Heightmap& map, MeshData mesh) {
  return upload(map, &mesh, nullptr);
}

TerrainUploadStats TerrainRenderer::setTerrain(const Heightmap& map, MeshData mesh, const TerrainTextures& textures) {
  if (textures.width != map.width() || textures.height != map.height()) return upload(map, &mesh, nullptr);
  return upload(map, &mesh, &textures);
}

std::optional<TerrainUploadStats> TerrainRenderer::retexture(const Heightmap& map, const TerrainTextures& textures) {
  if (!hasTerrain() || map.width() != mapWidth_ || map.height() != mapHeight_ || textures.width != map.width() ||
      textures.height != map.height())
    return std::nullopt;
  return upload(map, nullptr, &textures);
}

TerrainUploadStats TerrainRenderer::upload(const Heightmap& map, MeshData* mesh, const TerrainTextures* prepared) {
  const auto t0 = std::chrono::steady_clock::now();
  TerrainUploadStats s;
  ctx_.waitIdle();
  const bool sizeChanged = map.width() != mapWidth_ || map.height() != mapHeight_;
  const Heightmap* water =
      water_ && water_->width() == map.width() && water_->height() == map.height() ? water_.get() : nullptr;
  if (sizeChanged || !heights_ || (water != nullptr) != heightsHaveWater_) {
    heights_ = GpuImage(ctx_, std::uint32_t(map.width()), std::uint32_t(map.height()),
                        water ? VK_FORMAT_R32G32_SFLOAT : VK_FORMAT_R32_SFLOAT,
                        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    heightsHaveWater_ = water != nullptr;
    gradients_ = GpuImage(ctx_, std::uint32_t(map.width()), std::uint32_t(map.height()), VK_FORMAT_R16G16B16A16_SFLOAT,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, mipCount(map.width(), map.height()));
  }
  mapWidth_ = map.width();
  mapHeight_ = map.height();
  extent_ = map.extent();
  TerrainTextures described;  // without the gradients: those go straight into staging_ below
  if (!prepared) describe(map, described);
  const TerrainTextures& d = prepared ? *prepared : described;
  minHeight_ = d.minHeight;
  maxHeight_ = d.maxHeight;
  fitPoints_ = d.fitPoints;

  const bool sameTopology =
      !mesh || (!sizeChanged && mesh->vertices == mesh_.vertices && mesh->indices == mesh_.indices);
  if (sizeChanged) {  // lighting and albedo of another size no longer fit
    lightTexels_.clear();
    lighting_ = {};
  }
  const VkDeviceSize texBytes =
      surfaceBytes(map.width(), map.height()) + map.sampleCount() * sizeof(float) * (water ? 2 : 1);
  const VkDeviceSize vBytes = sameTopology ? 0 : mesh->vertices.size() * sizeof(std::uint16_t);
  const VkDeviceSize iBytes = sameTopology ? 0 : mesh->indices.size() * sizeof(std::uint32_t);
  const VkDeviceSize vOffset = (texBytes + 15) & ~VkDeviceSize(15);
  const VkDeviceSize iOffset = (vOffset + vBytes + 15) & ~VkDeviceSize(15);
  if (staging_.size() < iOffset + iBytes)
    staging_ = GpuBuffer(ctx_, grown(iOffset + iBytes), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  auto* base = static_cast<std::uint8_t*>(staging_.mapped());
  const VkDeviceSize gradBytes = surfaceBytes(map.width(), map.height());
  if (prepared) {
    gradHalves_ = prepared->gradients;
  } else {
    gradHalves_.resize(std::size_t(textureBytes(map.width(), map.height()) / sizeof(std::uint16_t)));
    fillGradients(map, gradHalves_.data(), gradLevel_, gradNext_);
  }
  writeSurface(reinterpret_cast<std::uint16_t*>(base));
  if (water) {  // interleaved (height, water level)
    float* dst = reinterpret_cast<float*>(base + gradBytes);
    const float* h = map.data().data();
    const float* wl = water->data().data();
    for (std::size_t i = 0; i < map.sampleCount(); ++i) {
      dst[2 * i] = h[i];
      dst[2 * i + 1] = wl[i];
    }
  } else {
    std::memcpy(base + gradBytes, map.data().data(), map.sampleCount() * sizeof(float));
  }
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    recordTextureCopies(cmd, map.width(), map.height());
    if (!sameTopology) uploadMesh(cmd, *mesh, vOffset);
  });
  if (!sameTopology) mesh_ = std::move(*mesh);
  s.meshUploaded = !sameTopology;

  if (sizeChanged) setAlbedo(nullptr);  // another size no longer fits
  if (sizeChanged && hasTint()) resetTint();
  bindSet();
  s.triangles = mesh_.triangleCount();
  s.uploadMs = msSince(t0);
  return s;
}

void TerrainRenderer::recordUniforms(VkCommandBuffer cmd, const TargetPass& target, const ViewSettings& view) {
  const bool tile = target.picture.width > 0 && target.picture.height > 0;  // a tile of a larger picture
  const VkExtent2D picture = tile ? target.picture : target.extent;
  const float aspect = float(picture.width) / float(std::max(picture.height, 1u));
  const TerrainBounds b = bounds(view.exaggeration);
  const OrbitCamera cam = resolveCamera(view.camera, b, aspect);
  const CameraMatrices m = cameraMatrices(cam, b, aspect);
  const float spacing = float(extent_.sizeMetres) / float(std::max(mapWidth_ - 1, 1));
  const Normal sun = sunDirection(view);
  TerrainUniforms u{};
  u.viewProj = tile ? tileClip(picture.width, picture.height, target.tileOffset.x, target.tileOffset.y,
                               target.extent.width, target.extent.height) *
                          m.viewProj
                    : m.viewProj;
  u.eye = glm::vec4(m.eye, float(int(view.shading)));
  u.terrain = {float(extent_.sizeMetres), spacing * float(mapHeight_ - 1),
               float(extent_.maxHeightMetres) * view.exaggeration, view.exaggeration};
  u.grid = {float(mapWidth_), float(mapHeight_), spacing, view.smoothNormals ? 1.0f : 0.0f};
  u.sun = {sun[0], sun[1], sun[2], view.ambient};
  const bool baryWire = view.wireframe && !ctx_.deviceInfo().fillModeNonSolid;
  u.fog = {m.fogStart, m.fogEnd, view.fogDensity, baryWire ? 1.0f : 0.0f};
  const ShadingThresholds& t = view.thresholds;
  u.thresholds = {t.rockSlopeDegrees, t.slopeBlendDegrees, t.sandHeight, t.snowHeight};
  const float sea = seaLevelMetres_ ? float(*seaLevelMetres_ / extent_.maxHeightMetres) : -1e30f;
  u.misc = {t.heightBlend, 1.0f, 8.0f * spacing, sea};
  const Palette& p = view.palette;
  u.rock = rgb(p.rock);
  u.grass = rgb(p.grass);
  u.dirt = rgb(p.dirt);
  u.sand = rgb(p.sand);
  u.snow = rgb(p.snow);
  u.background = rgb(p.background);
  u.wire = {0.08f, 0.08f, 0.08f, 0.8f};
  const LightingParams want = LightingParams::of(view);
  u.sunColour = rgb(sunColour(view), lighting_.shadows && want.shadows ? 1.0f : 0.0f);
  u.ambientColour = rgb(ambientColour(view), lighting_.ambientOcclusion && want.ambientOcclusion ? 1.0f : 0.0f);
  u.skyHorizon = rgb(skyHorizonColour(view), hasAlbedo_ ? 1.0f : 0.0f);
  u.skyZenith = rgb(skyZenithColour(view), view.sky ? 1.0f : 0.0f);
  u.skyGround = rgb(skyGroundColour(view), heightsHaveWater_ ? 1.0f : 0.0f);
  u.invViewProj = glm::inverse(u.viewProj);  // of the tile's clip space (sky rays)
  bufferBarrier(cmd, uniforms_.handle(), VK_ACCESS_UNIFORM_READ_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  vkCmdUpdateBuffer(cmd, uniforms_.handle(), 0, sizeof(u), &u);
  bufferBarrier(cmd, uniforms_.handle(), VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_UNIFORM_READ_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT,
                VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_GEOMETRY_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
}

void TerrainRenderer::recordDraw(VkCommandBuffer cmd, const TargetPass& target, const ViewSettings& view, DrawRange range,
                                 const VkRect2D* region) {
  const std::uint32_t total = std::uint32_t(mesh_.triangleCount());
  if (range.firstTriangle >= total) return;
  const std::uint32_t count = std::min(range.triangleCount, total - range.firstTriangle);
  const Pipelines& p = pipelinesFor(target.colorFormat, target.depthFormat);
  VkViewport vp{0.0f, 0.0f, float(target.extent.width), float(target.extent.height), 0.0f, 1.0f};
  const VkRect2D scissor = region ? *region : VkRect2D{{0, 0}, target.extent};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set_, 0, nullptr);
  VkDeviceSize zero = 0;
  VkBuffer vb = vertices_.handle();
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
  vkCmdBindIndexBuffer(cmd, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
  std::int32_t lineMode = 0;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.solid.get());
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(lineMode), &lineMode);
  vkCmdDrawIndexed(cmd, count * 3, 1, range.firstTriangle * 3, 0, 0);
  if (view.wireframe && p.lines) {
    lineMode = 1;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.lines.get());
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(lineMode), &lineMode);
    vkCmdDrawIndexed(cmd, count * 3, 1, range.firstTriangle * 3, 0, 0);
  }
  if (view.sky && range.firstTriangle + count == total) {  // the picture's last chunk: the sky behind it
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.sky.get());
    vkCmdDraw(cmd, 3, 1, 0, 0);
  }
}

void TerrainRenderer::record(VkCommandBuffer cmd, const TargetPass& target, const ViewSettings& view, DrawRange range,
                             bool clear, const VkRect2D* region) {
  recordUniforms(cmd, target, view);
  VkClearValue clears[2]{};
  const Rgb& bg = view.palette.background;
  clears[0].color = {{bg[0], bg[1], bg[2], 1.0f}};
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  bi.renderPass = clear && !region ? target.clearPass : target.loadPass;
  bi.framebuffer = target.framebuffer;
  bi.renderArea = region ? *region : VkRect2D{{0, 0}, target.extent};
  bi.clearValueCount = 2;
  bi.pClearValues = clears;
  vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
  if (region && clear) {  // clear the region only: the rest of the picture stays
    VkClearAttachment ca[2]{};
    ca[0].aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
    ca[0].colorAttachment = 0;
    ca[0].clearValue = clears[0];
    ca[1].aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
    ca[1].clearValue = clears[1];
    VkClearRect cr{*region, 0, 1};
    vkCmdClearAttachments(cmd, 2, ca, 1, &cr);
  }
  recordDraw(cmd, target, view, range, region);
  vkCmdEndRenderPass(cmd);
}

}  // namespace orogen::render
