// TerrainRenderer::updateRegion: a rectangle of the heightmap re-uploaded in place (the 3D view's live brush).
#include <algorithm>
#include <array>
#include <cstring>
#include <vector>

#include <glm/gtc/packing.hpp>

#include "render/context.hpp"
#include "render/terrain_renderer.hpp"

namespace orogen::render {
namespace {

struct TexelRect {  // [x0, x1) x [y0, y1)
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
};

std::uint16_t half(float v) { return std::uint16_t(glm::packHalf1x16(v)); }
float unhalf(std::uint16_t v) { return glm::unpackHalf1x16(v); }

}  // namespace

void TerrainRenderer::fillBlockGradients(const Heightmap& map, int x0, int y0, int x1, int y1, int s, float scale,
                                         float spacing) {
  const int w = mapWidth_, h = mapHeight_;
  for (int by = y0; by < y1; by += s) {
    const int ya = std::max(0, by - s), yb = std::min(h - 1, by + s);
    const float *ra = map.row(ya), *rb = map.row(yb);
    const float invZ = scale / (float(yb - ya) * spacing);
    std::uint16_t* row = gradHalves_.data() + 2 * std::size_t(by) * std::size_t(w);
    const float* r = map.row(by);
    for (int bx = x0; bx < x1; bx += s) {
      const int xa = std::max(0, bx - s), xb = std::min(w - 1, bx + s);
      const std::uint16_t gx = half((r[xb] - r[xa]) * scale / (float(xb - xa) * spacing));
      const std::uint16_t gz = half((rb[bx] - ra[bx]) * invZ);
      for (int x = bx; x < std::min(bx + s, x1); ++x) {
        row[2 * x] = gx;
        row[2 * x + 1] = gz;
      }
    }
    for (int y = by + 1; y < std::min(by + s, y1); ++y)
      std::memcpy(gradHalves_.data() + 2 * std::size_t(y) * std::size_t(w) + 2 * std::size_t(x0), row + 2 * x0,
                  sizeof(std::uint16_t) * 2 * std::size_t(x1 - x0));
  }
}

bool TerrainRenderer::updateRegion(const Heightmap& map, int x0, int y0, int x1, int y1, int stride) {
  const int w = mapWidth_, h = mapHeight_;
  if (!hasTerrain() || map.width() != w || map.height() != h || !heights_ || !gradients_ || gradHalves_.empty() ||
      w < 2 || h < 2)
    return false;
  x0 = std::clamp(x0, 0, w), x1 = std::clamp(x1, 0, w), y0 = std::clamp(y0, 0, h), y1 = std::clamp(y1, 0, h);
  if (x1 <= x0 || y1 <= y0) return true;
  const int s = std::max(1, stride);
  // Level 0: the central differences (as fillGradients) of the samples beside the changed ones too; with a
  // stride, over whole blocks, the heights with them.
  std::vector<TexelRect> rects;
  std::vector<std::size_t> offsets;  // texel offset of each level in gradHalves_ (2 halves a texel)
  TexelRect g{std::max(0, x0 - 1), std::max(0, y0 - 1), std::min(w, x1 + 1), std::min(h, y1 + 1)};
  if (s > 1) {
    g = {g.x0 / s * s, g.y0 / s * s, std::min(w, (g.x1 + s - 1) / s * s), std::min(h, (g.y1 + s - 1) / s * s)};
    x0 = g.x0, y0 = g.y0, x1 = g.x1, y1 = g.y1;
  }
  const float scale = float(map.extent().maxHeightMetres), spacing = float(map.spacingMetres());
  if (s > 1) {
    fillBlockGradients(map, g.x0, g.y0, g.x1, g.y1, s, scale, spacing);
  } else {
    for (int y = g.y0; y < g.y1; ++y) {
      const int ya = std::max(0, y - 1), yb = std::min(h - 1, y + 1);
      const float *r = map.row(y), *ra = map.row(ya), *rb = map.row(yb);
      const float invZ = scale / (float(yb - ya) * spacing);
      const float invX = scale / (2.0f * spacing), invEdge = scale / spacing;
      std::uint16_t* out = gradHalves_.data() + std::size_t(y) * std::size_t(w) * 2;
      for (int x = g.x0; x < g.x1; ++x) {
        const float dx = x == 0 ? (r[1] - r[0]) * invEdge
                         : x == w - 1 ? (r[w - 1] - r[w - 2]) * invEdge
                                      : (r[x + 1] - r[x - 1]) * invX;
        out[2 * x] = half(dx);
        out[2 * x + 1] = half((rb[x] - ra[x]) * invZ);
      }
    }
  }
  rects.push_back(g);
  offsets.push_back(0);
  // Each further level: the 2x2 box averages over the texels below that changed.
  for (int lw = w, lh = h; lw > 1 || lh > 1;) {
    const int nw = std::max(1, lw / 2), nh = std::max(1, lh / 2);
    const TexelRect& p = rects.back();
    const std::size_t below = offsets.back(), here = below + std::size_t(lw) * std::size_t(lh);
    TexelRect n{std::min(p.x0 / 2, nw - 1), std::min(p.y0 / 2, nh - 1), std::min(nw, (p.x1 - 1) / 2 + 1),
                std::min(nh, (p.y1 - 1) / 2 + 1)};
    const std::size_t dx = lw > 1 ? 2 : 0;
    const int level = int(rects.size());
    // Within the stride a texel's level-0 texels all lie in one block: its average is the block's value.
    if ((1 << level) <= s) {
      for (int y = n.y0; y < n.y1; ++y) {
        const std::uint16_t* src = gradHalves_.data() + 2 * std::size_t(std::min(y << level, h - 1)) * std::size_t(w);
        std::uint16_t* o = gradHalves_.data() + 2 * (here + std::size_t(y) * std::size_t(nw));
        for (int x = n.x0; x < n.x1; ++x) {
          const std::size_t i = 2 * std::size_t(std::min(x << level, w - 1));
          o[2 * x] = src[i];
          o[2 * x + 1] = src[i + 1];
        }
      }
      rects.push_back(n);
      offsets.push_back(here);
      lw = nw;
      lh = nh;
      continue;
    }
    for (int y = n.y0; y < n.y1; ++y) {
      const std::uint16_t* ra = gradHalves_.data() + 2 * (below + std::size_t(std::min(2 * y, lh - 1)) * std::size_t(lw));
      const std::uint16_t* rb = gradHalves_.data() + 2 * (below + std::size_t(std::min(2 * y + 1, lh - 1)) * std::size_t(lw));
      std::uint16_t* o = gradHalves_.data() + 2 * (here + std::size_t(y) * std::size_t(nw));
      for (int x = n.x0; x < n.x1; ++x) {
        const std::size_t i = std::size_t(lw > 1 ? 2 * x : 0) * 2;
        for (std::size_t c = 0; c < 2; ++c)
          o[2 * x + c] = half(0.25f * (unhalf(ra[i + c]) + unhalf(ra[i + dx + c]) + unhalf(rb[i + c]) + unhalf(rb[i + dx + c])));
      }
    }
    rects.push_back(n);
    offsets.push_back(here);
    lw = nw;
    lh = nh;
  }
  // Staging: each level's rectangle of RGBA16F texels (gradients and light, as writeSurface), then the heights.
  VkDeviceSize bytes = 0;
  for (const TexelRect& r : rects) bytes += VkDeviceSize(r.w()) * VkDeviceSize(r.h()) * 8;
  const VkDeviceSize heightsAt = bytes;
  const int heightFloats = heightsHaveWater_ ? 2 : 1;
  bytes += VkDeviceSize(x1 - x0) * VkDeviceSize(y1 - y0) * sizeof(float) * VkDeviceSize(heightFloats);
  ctx_.waitIdle();
  if (staging_.size() < bytes) staging_ = GpuBuffer(ctx_, bytes + bytes / 2, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  auto* base = static_cast<std::uint8_t*>(staging_.mapped());
  const bool lit = lightTexels_.size() == gradHalves_.size();
  const std::uint16_t one = half(1.0f);
  std::array<std::uint16_t, 256> light{};  // half(v / 255): the same bits, without a conversion a texel
  for (int v = 0; v < 256; ++v) light[std::size_t(v)] = half(float(v) / 255.0f);
  std::vector<VkBufferImageCopy> copies;
  VkDeviceSize at = 0;
  for (std::size_t l = 0; l < rects.size(); ++l) {
    const TexelRect& r = rects[l];
    const int lw = std::max(1, w >> l);
    auto* out = reinterpret_cast<std::uint16_t*>(base + at);
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x, out += 4) {
        const std::size_t t = offsets[l] + std::size_t(y) * std::size_t(lw) + std::size_t(x);
        out[0] = gradHalves_[2 * t];
        out[1] = gradHalves_[2 * t + 1];
        out[2] = lit ? light[lightTexels_[2 * t]] : one;
        out[3] = lit ? light[lightTexels_[2 * t + 1]] : one;
      }
    VkBufferImageCopy c{};
    c.bufferOffset = at;
    c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, std::uint32_t(l), 0, 1};
    c.imageOffset = {r.x0, r.y0, 0};
    c.imageExtent = {std::uint32_t(r.w()), std::uint32_t(r.h()), 1};
    copies.push_back(c);
    at += VkDeviceSize(r.w()) * VkDeviceSize(r.h()) * 8;
  }
  const Heightmap* water = water_ && water_->width() == w && water_->height() == h ? water_.get() : nullptr;
  auto* hs = reinterpret_cast<float*>(base + heightsAt);
  for (int y = y0; y < y1; ++y) {
    const float* r = map.row(y) + x0;
    if (!heightsHaveWater_) {
      std::memcpy(hs, r, sizeof(float) * std::size_t(x1 - x0));
      hs += x1 - x0;
      continue;
    }
    for (int x = x0; x < x1; ++x) {
      *hs++ = r[x - x0];
      *hs++ = water ? water->at(x, y) : 0.0f;
    }
  }
  VkBufferImageCopy hc{};
  hc.bufferOffset = heightsAt;
  hc.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  hc.imageOffset = {x0, y0, 0};
  hc.imageExtent = {std::uint32_t(x1 - x0), std::uint32_t(y1 - y0), 1};
  const std::uint32_t levels = gradients_.mipLevels();
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    transitionImage(cmd, gradients_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, levels);
    vkCmdCopyBufferToImage(cmd, staging_.handle(), gradients_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           std::uint32_t(copies.size()), copies.data());
    transitionImage(cmd, gradients_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, levels);
    transitionImage(cmd, heights_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1);
    vkCmdCopyBufferToImage(cmd, staging_.handle(), heights_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &hc);
    transitionImage(cmd, heights_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, 1);
  });
  return true;
}

void TerrainRenderer::copyTint(const Heightmap& mask, int x0, int y0, int x1, int y1) {
  const int w = mapWidth_, h = mapHeight_;
  x0 = std::clamp(x0, 0, w), x1 = std::clamp(x1, 0, w), y0 = std::clamp(y0, 0, h), y1 = std::clamp(y1, 0, h);
  if (x1 <= x0 || y1 <= y0) return;
  ctx_.waitIdle();
  const bool fresh = tintImage_.width() != std::uint32_t(w) || tintImage_.height() != std::uint32_t(h);
  if (fresh)
    tintImage_ = GpuImage(ctx_, std::uint32_t(w), std::uint32_t(h), VK_FORMAT_R8_UNORM,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1);
  const VkDeviceSize bytes = VkDeviceSize(x1 - x0) * VkDeviceSize(y1 - y0);
  if (staging_.size() < bytes) staging_ = GpuBuffer(ctx_, bytes + bytes / 2, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
  auto* out = static_cast<std::uint8_t*>(staging_.mapped());
  for (int y = y0; y < y1; ++y) {
    const float* r = mask.row(y);
    for (int x = x0; x < x1; ++x) *out++ = std::uint8_t(std::clamp(r[x], 0.0f, 1.0f) * 255.0f + 0.5f);
  }
  VkBufferImageCopy c{};
  c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  c.imageOffset = {x0, y0, 0};
  c.imageExtent = {std::uint32_t(x1 - x0), std::uint32_t(y1 - y0), 1};
  ctx_.submitAndWait([&](VkCommandBuffer cmd) {
    if (fresh) {  // zero on the GPU, then the rectangle
      transitionImage(cmd, tintImage_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1);
      const VkClearColorValue zero{};
      const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      vkCmdClearColorImage(cmd, tintImage_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &all);
      // The clear and the copy write the same image: the copy waits for the clear.
      transitionImage(cmd, tintImage_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1);
    } else {
      transitionImage(cmd, tintImage_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1);
    }
    vkCmdCopyBufferToImage(cmd, staging_.handle(), tintImage_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &c);
    transitionImage(cmd, tintImage_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, 1);
  });
  if (fresh) bindSet();
}

bool TerrainRenderer::updateTint(const Heightmap& mask, int x0, int y0, int x1, int y1) {
  if (!hasTerrain() || mask.width() != mapWidth_ || mask.height() != mapHeight_) return false;
  copyTint(mask, x0, y0, x1, y1);
  return true;
}

void TerrainRenderer::resetTint() {
  static const std::uint8_t kNoTint = 0;
  uploadTexture(tintImage_, VK_FORMAT_R8_UNORM, 1, 1, 1, {}, &kNoTint);
}

bool TerrainRenderer::clearTint() {
  if (!hasTint()) return false;
  // Back to the 1x1 "no tint" texture, which the fragment stage skips (a map-sized one costs a fetch a pixel).
  resetTint();
  return true;
}

}  // namespace orogen::render
