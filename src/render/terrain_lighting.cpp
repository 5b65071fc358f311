// TerrainRenderer's light and colour textures (the sun's shadow and ambient occlusion from core/lighting,
// the material layers' albedo), the descriptor set that binds every texture, and the sky pipeline.
#include <algorithm>
#include <cmath>
#include <array>
#include <cstring>

#include <glm/gtc/packing.hpp>

#include "core/lighting/lighting.hpp"
#include "render/context.hpp"
#include "render/terrain_renderer.hpp"
#include "render/vk_check.hpp"

namespace orogen::render {
namespace {

// A mip chain of 8-bit texels: level 0 is `level0` (w x h x channels), each next level the rounded 2x2 box
// average (the last row/column repeats where a side is 1 texel long), as the gradient chain is built.
std::vector<std::uint8_t> mipChain8(std::vector<std::uint8_t> level0, int w, int h, int channels) {
  std::vector<std::uint8_t> out = std::move(level0);
  std::size_t at = 0;
  while (w > 1 || h > 1) {
    const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
    const std::size_t next = out.size();
    out.resize(next + std::size_t(nw) * std::size_t(nh) * std::size_t(channels));
    const std::uint8_t* src = out.data() + at;
    std::uint8_t* dst = out.data() + next;
    for (int y = 0; y < nh; ++y) {
      const std::uint8_t* ra = src + std::size_t(std::min(2 * y, h - 1)) * std::size_t(w) * std::size_t(channels);
      const std::uint8_t* rb = src + std::size_t(std::min(2 * y + 1, h - 1)) * std::size_t(w) * std::size_t(channels);
      for (int x = 0; x < nw; ++x) {
        const std::size_t i0 = std::size_t(std::min(2 * x, w - 1)) * std::size_t(channels);
        const std::size_t i1 = std::size_t(std::min(2 * x + 1, w - 1)) * std::size_t(channels);
        for (int c = 0; c < channels; ++c)
          dst[(std::size_t(y) * std::size_t(nw) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)] =
              std::uint8_t((unsigned(ra[i0 + c]) + ra[i1 + c] + rb[i0 + c] + rb[i1 + c] + 2) / 4);
      }
    }
    at = next;
    w = nw;
    h = nh;
  }
  return out;
}

std::uint8_t unorm8(float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

std::uint32_t levelsOf(int w, int h) {
  std::uint32_t n = 1;
  while (w > 1 || h > 1) {
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
    ++n;
  }
  return n;
}

}  // namespace

LightingParams LightingParams::of(const ViewSettings& view) {
  LightingParams p;
  p.shadows = view.shadows && view.shading != ShadingMode::Normals;
  p.ambientOcclusion = view.ambientOcclusion && view.shading != ShadingMode::Normals;
  if (p.shadows) {
    p.azimuthDegrees = view.sunAzimuthDegrees;
    p.elevationDegrees = view.sunElevationDegrees;
  }
  if (p.ambientOcclusion) p.aoRadiusMetres = view.aoRadiusMetres;
  p.exaggeration = p.any() ? view.exaggeration : 1.0f;
  return p;
}

TerrainLighting TerrainRenderer::prepareLighting(const Heightmap& map, const LightingParams& params, int threads) {
  TerrainLighting t;
  t.params = params;
  t.width = map.width();
  t.height = map.height();
  if (!params.any()) return t;
  const double spacing = map.spacingMetres(), scale = map.extent().maxHeightMetres * double(params.exaggeration);
  Heightmap shadow, ao;
  if (params.shadows)
    shadow = lighting::sunShadow(map, spacing, scale, params.azimuthDegrees, params.elevationDegrees, threads);
  if (params.ambientOcclusion)
    ao = lighting::ambientOcclusion(map, spacing, scale, params.aoRadiusMetres, 8, threads);
  std::vector<std::uint8_t> level0(map.sampleCount() * 2);
  for (std::size_t i = 0; i < map.sampleCount(); ++i) {
    level0[2 * i] = params.shadows ? unorm8(shadow.data()[i]) : 255;
    level0[2 * i + 1] = params.ambientOcclusion ? unorm8(ao.data()[i]) : 255;
  }
  t.texels = mipChain8(std::move(level0), t.width, t.height, 2);
  return t;
}

TerrainAlbedo TerrainRenderer::prepareAlbedo(int width, int height, std::span<const float> rgb) {
  TerrainAlbedo a;
  a.width = width;
  a.height = height;
  const std::size_t n = std::size_t(width) * std::size_t(height);
  if (rgb.size() < 3 * n) return a;
  std::vector<std::uint8_t> level0(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    level0[4 * i] = unorm8(rgb[3 * i]);
    level0[4 * i + 1] = unorm8(rgb[3 * i + 1]);
    level0[4 * i + 2] = unorm8(rgb[3 * i + 2]);
    level0[4 * i + 3] = 255;
  }
  a.texels = mipChain8(std::move(level0), width, height, 4);
  return a;
}

void TerrainRenderer::setLighting(const TerrainLighting& lighting) {
  const bool fits = lighting.width == mapWidth_ && lighting.height == mapHeight_ && !lighting.texels.empty();
  lightTexels_ = fits ? lighting.texels : std::vector<std::uint8_t>{};
  lighting_ = fits ? lighting.params : LightingParams{};
  if (!gradients_ || gradHalves_.empty()) return;  // taken with the first heightmap
  // Only the surface texture changes: its gradients (kept) interleaved with the new light.
  const VkDeviceSize bytes = surfaceBytes(mapWidth_, mapHeight_);
  ctx_.waitIdle();
  if (staging_.size() < bytes) staging_ = GpuBuffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  writeSurface(static_cast<std::uint16_t*>(staging_.mapped()));
  ctx_.submitAndWait([&](VkCommandBuffer cmd) { recordMipChainCopy(cmd, staging_.handle(), 0, gradients_, 8); });
}

void TerrainRenderer::recordMipChainCopy(VkCommandBuffer cmd, VkBuffer buffer, VkDeviceSize offset,
                                         const GpuImage& image, int bytesPerTexel) {
  const std::uint32_t levels = image.mipLevels();
  std::vector<VkBufferImageCopy> regions;
  for (std::uint32_t l = 0, lw = image.width(), lh = image.height(); l < levels;
       ++l, lw = std::max(1u, lw / 2), lh = std::max(1u, lh / 2)) {
    VkBufferImageCopy r{};
    r.bufferOffset = offset;
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
    r.imageExtent = {lw, lh, 1};
    regions.push_back(r);
    offset += VkDeviceSize(lw) * lh * VkDeviceSize(bytesPerTexel);
  }
  transitionImage(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, levels);
  vkCmdCopyBufferToImage(cmd, buffer, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         std::uint32_t(regions.size()), regions.data());
  transitionImage(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, levels);
}

VkDeviceSize TerrainRenderer::surfaceBytes(int width, int height) { return 2 * textureBytes(width, height); }

void TerrainRenderer::writeSurface(std::uint16_t* out) const {
  // gradHalves_: (dh/dx, dh/dz) halves per texel, level after level; lightTexels_: (sun, AO) bytes in the same
  // order (or none: 1, 1). Out: (dh/dx, dh/dz, sun, AO) halves.
  static const std::array<std::uint16_t, 256> kHalfOfByte = [] {
    std::array<std::uint16_t, 256> t{};
    for (int i = 0; i < 256; ++i) t[std::size_t(i)] = std::uint16_t(glm::packHalf1x16(float(i) / 255.0f));
    return t;
  }();
  const std::size_t texels = gradHalves_.size() / 2;
  const bool lit = lightTexels_.size() == 2 * texels;
  const std::uint16_t one = kHalfOfByte[255];
  for (std::size_t i = 0; i < texels; ++i) {
    out[4 * i] = gradHalves_[2 * i];
    out[4 * i + 1] = gradHalves_[2 * i + 1];
    out[4 * i + 2] = lit ? kHalfOfByte[lightTexels_[2 * i]] : one;
    out[4 * i + 3] = lit ? kHalfOfByte[lightTexels_[2 * i + 1]] : one;
  }
}

void TerrainRenderer::setAlbedo(const TerrainAlbedo* albedo) {
  static const std::uint8_t kGrey[4] = {179, 179, 179, 255};
  const bool fits = albedo && albedo->width == mapWidth_ && albedo->height == mapHeight_ && !albedo->texels.empty();
  static const std::vector<std::uint8_t> kNone;
  uploadTexture(albedoImage_, VK_FORMAT_R8G8B8A8_UNORM, fits ? albedo->width : 1, fits ? albedo->height : 1, 4,
                fits ? albedo->texels : kNone, kGrey);
  hasAlbedo_ = fits;
}

void TerrainRenderer::uploadTexture(GpuImage& image, VkFormat format, int width, int height,
                                    int bytesPerTexel, const std::vector<std::uint8_t>& texels,
                                    const std::uint8_t* fallback) {
  const bool none = texels.empty();
  const int w = none ? 1 : width, h = none ? 1 : height;
  const std::uint32_t levels = levelsOf(w, h);
  const VkDeviceSize bytes = none ? VkDeviceSize(bytesPerTexel) : VkDeviceSize(texels.size());
  ctx_.waitIdle();  // the old image may still be read by an earlier submission
  if (!image || image.width() != std::uint32_t(w) || image.height() != std::uint32_t(h) || image.format() != format)
    image = GpuImage(ctx_, std::uint32_t(w), std::uint32_t(h), format,
                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, levels);
  if (staging_.size() < bytes) staging_ = GpuBuffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  std::memcpy(staging_.mapped(), none ? fallback : texels.data(), bytes);
  ctx_.submitAndWait([&](VkCommandBuffer cmd) { recordMipChainCopy(cmd, staging_.handle(), 0, image, bytesPerTexel); });
  bindSet();
}

void TerrainRenderer::bindSet() {
  VkDescriptorBufferInfo ub{uniforms_.handle(), 0, VK_WHOLE_SIZE};
  const GpuImage* images[4] = {&heights_, &gradients_, &albedoImage_, &tintImage_};
  VkDescriptorImageInfo info[4]{};
  VkWriteDescriptorSet w[5]{};
  std::uint32_t n = 0;
  w[n].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  w[n].dstSet = set_;
  w[n].dstBinding = 0;
  w[n].descriptorCount = 1;
  w[n].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  w[n].pBufferInfo = &ub;
  ++n;
  for (int i = 0; i < 4; ++i) {
    if (!*images[i]) continue;  // not made yet (bound once it is)
    info[i] = {i == 0 ? sampler_.get() : linearSampler_.get(), images[i]->view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    w[n].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    w[n].dstSet = set_;
    w[n].dstBinding = std::uint32_t(i + 1);
    w[n].descriptorCount = 1;
    w[n].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w[n].pImageInfo = &info[i];
    ++n;
  }
  vkUpdateDescriptorSets(ctx_.device(), n, w, 0, nullptr);
}

}  // namespace orogen::render
